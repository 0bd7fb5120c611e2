//! `seatrial estimate`: a vessel file with every estimated coefficient written in.

use super::*;

pub(super) fn estimate(vessel: &Path) -> u8 {
    match crate::vessel::estimate_toml(vessel) {
        Ok((text, warnings)) => {
            for w in warnings {
                crate::errln!("warning: {w}");
            }
            print_status(&text, EXIT_PASS)
        }
        Err(e) => {
            print_error(&e);
            EXIT_ERROR
        }
    }
}
