//! CSV track: one row per integration step (and per fired order).
//!
//! Columns: `t_s, x_m (north), y_m (east), heading_deg, u_m_s, v_m_s, r_deg_s,
//! speed_kn, drift_deg, rudder_deg, rudder_order_deg, propeller_rps, sog_kn`
//! (`speed_kn` through the water, `sog_kn` over ground). When the two shafts of a twin
//! screw were ordered apart (a spin), `propeller_rps` is the starboard shaft and a last
//! column `propeller_rps_port` follows.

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
    let apart = track.samples.iter().any(|s| s.propeller_rps_port != s.propeller_rps);
    let mut header: Vec<&str> = COLUMNS.to_vec();
    if apart {
        header.push("propeller_rps_port");
    }
    w.write_record(&header)?;
    for s in &track.samples {
        let st = &s.state;
        let mut row = vec![
            format!("{:.4}", s.t),
            format!("{:.4}", st.x),
            format!("{:.4}", st.y),
            format!("{:.5}", to_deg(st.psi)),
            format!("{:.6}", st.u),
            format!("{:.6}", st.v),
            format!("{:.6}", to_deg(st.r)),
            format!("{:.5}", to_kn(st.speed())),
            // No drift angle at rest (and no "-0"): atan2(±0, 0) is a sign, not an angle.
            format!(
                "{:.5}",
                if st.speed() > 0.0 {
                    to_deg(st.drift()) + 0.0
                } else {
                    0.0
                }
            ),
            format!("{:.4}", to_deg(s.rudder_rad)),
            format!("{:.4}", to_deg(s.rudder_order_rad)),
            format!("{:.5}", s.propeller_rps),
            format!("{:.5}", to_kn(s.deriv.x.hypot(s.deriv.y))),
        ];
        if apart {
            row.push(format!("{:.5}", s.propeller_rps_port));
        }
        w.write_record(&row)?;
    }
    w.into_inner().map_err(|e| e.into_error().into())
}
