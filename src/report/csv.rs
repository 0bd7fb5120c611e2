//! CSV track: one row per integration step (and per fired order).
//!
//! Columns: `t_s, x_m (north), y_m (east), heading_deg, u_m_s, v_m_s, r_deg_s,
//! speed_kn, drift_deg, rudder_deg, rudder_order_deg, propeller_rps, sog_kn`
//! (`speed_kn` through the water, `sog_kn` over ground).

use crate::sim::track::Track;
use crate::units::{to_deg, to_kn};

/// Column names, in order.
pub const COLUMNS: [&str; 13] = [
    "t_s",
    "x_m",
    "y_m",
    "heading_deg",
    "u_m_s",
    "v_m_s",
    "r_deg_s",
    "speed_kn",
    "drift_deg",
    "rudder_deg",
    "rudder_order_deg",
    "propeller_rps",
    "sog_kn",
];

/// The track as CSV bytes (fixed decimals, so files diff cleanly).
pub fn track_csv(track: &Track) -> Result<Vec<u8>, ::csv::Error> {
    let mut w = ::csv::Writer::from_writer(Vec::with_capacity(track.samples.len() * 120));
    w.write_record(COLUMNS)?;
    for s in &track.samples {
        let st = &s.state;
        w.write_record([
            format!("{:.4}", s.t),
            format!("{:.4}", st.x),
            format!("{:.4}", st.y),
            format!("{:.5}", to_deg(st.psi)),
            format!("{:.6}", st.u),
            format!("{:.6}", st.v),
            format!("{:.6}", to_deg(st.r)),
            format!("{:.5}", to_kn(st.speed())),
            format!("{:.5}", to_deg(st.drift())),
            format!("{:.4}", to_deg(s.rudder_rad)),
            format!("{:.4}", to_deg(s.rudder_order_rad)),
            format!("{:.5}", s.propeller_rps),
            format!("{:.5}", to_kn(s.deriv.x.hypot(s.deriv.y))),
        ])?;
    }
    w.into_inner().map_err(|e| e.into_error().into())
}
