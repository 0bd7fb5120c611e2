//! `seatrial man`: the manual page (roff).

use super::*;

pub(super) fn man() -> u8 {
    use clap::CommandFactory;
    let mut out = Vec::new();
    match clap_mangen::Man::new(Cli::command()).render(&mut out) {
        Ok(()) => raw_status(&out),
        Err(e) => {
            crate::errln!("error: {e}");
            EXIT_ERROR
        }
    }
}
