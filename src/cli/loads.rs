//! `seatrial loads anchor`: the textbook's anchor holding force.

use super::*;

pub(super) fn anchor(vessel: &Path, wind_m_s: f64, current_m_s: f64) -> u8 {
    for (flag, v) in [("--wind-m-s", wind_m_s), ("--current-m-s", current_m_s)] {
        if !(v.is_finite() && (0.0..=100.0).contains(&v)) {
            crate::errln!("error: {flag}: expected a speed ≥ 0 and ≤ 100 m/s, found {v}");
            return EXIT_ERROR;
        }
    }
    match crate::loads::load(vessel) {
        Ok(f) => {
            let r = crate::loads::anchor(&f, wind_m_s, current_m_s);
            print_status(&crate::loads::report(&f, wind_m_s, current_m_s, &r), EXIT_PASS)
        }
        Err(e) => {
            print_error(&e);
            EXIT_ERROR
        }
    }
}
