//! CSV track: one row per integration step (and per fired order).
//!
//! Columns: `t_s, x_m (north), y_m (east), heading_deg, u_m_s, v_m_s, r_deg_s,
//! speed_kn, drift_deg, rudder_deg, rudder_order_deg, propeller_rps, sog_kn`
//! (`speed_kn` through the water, `sog_kn` over ground). When the two shafts of a twin
//! screw were ordered apart (a spin), `propeller_rps` is the starboard shaft and a last
//! column `propeller_rps_port` follows. A roll-coupled ship's track ends with `heel_deg`
//! (positive to starboard) and `roll_rate_deg_s`.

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

/// Append `x` with `decimals` digits after the point, byte for byte as
/// `format!("{x:.decimals$}")` writes it (correctly rounded, ties to even, the sign
/// of a negative value kept even when it rounds to zero), without the general
/// formatter's slow exact path: the binary value m·2^e is scaled by 10^decimals
/// in 128-bit integers and rounded exactly. Values of 10^15 and more, and
/// non-finite ones, go through `format!`.
pub fn push_fixed(buf: &mut Vec<u8>, x: f64, decimals: u32) {
    debug_assert!(decimals <= 9);
    if !x.is_finite() || x.abs() >= 1e15 {
        buf.extend_from_slice(format!("{x:.*}", decimals as usize).as_bytes());
        return;
    }
    let bits = x.to_bits();
    let exp_bits = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    // x = m · 2^e exactly.
    let (m, e) = if exp_bits == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp_bits - 1075)
    };
    let scale = 10u128.pow(decimals);
    let n = m as u128 * scale; // < 2^53 · 10^9 < 2^83
    let q: u128 = if e >= 0 {
        n << e // an integer (only for x ≥ 2^52, above the 10^15 cut: kept for completeness)
    } else if -e >= 120 {
        0 // n < 2^83 ≤ half of 2^-e: rounds to zero
    } else {
        let sh = (-e) as u32;
        let q = n >> sh;
        let r = n & ((1u128 << sh) - 1);
        let half = 1u128 << (sh - 1);
        if r > half || (r == half && q & 1 == 1) {
            q + 1
        } else {
            q
        }
    };
    if x.is_sign_negative() {
        buf.push(b'-');
    }
    // The digits of q, with the point `decimals` places from the right and at least one
    // digit before it.
    let mut digits = [0u8; 48];
    let mut len = 0;
    let (mut hi, mut lo) = (q / 10_000_000_000_000_000_000, (q % 10_000_000_000_000_000_000) as u64);
    // Nineteen digits at a time in 64-bit arithmetic (128-bit division is slow).
    loop {
        let stop = if hi == 0 { 0 } else { 19 };
        let mut k = 0;
        while lo > 0 || k < stop || (hi == 0 && len <= decimals as usize) {
            digits[len] = b'0' + (lo % 10) as u8;
            lo /= 10;
            len += 1;
            k += 1;
        }
        if hi == 0 {
            break;
        }
        lo = (hi % 10_000_000_000_000_000_000) as u64;
        hi /= 10_000_000_000_000_000_000;
    }
    for k in (0..len).rev() {
        buf.push(digits[k]);
        if k == decimals as usize && k > 0 {
            buf.push(b'.');
        }
    }
}

/// The track as CSV bytes (fixed decimals, so files diff cleanly).
pub fn track_csv(track: &Track) -> Result<Vec<u8>, ::csv::Error> {
    let mut w = ::csv::Writer::from_writer(Vec::with_capacity(track.samples.len() * 120));
    let apart = track.samples.iter().any(|s| s.propeller_rps_port != s.propeller_rps);
    let mut header: Vec<&str> = COLUMNS.to_vec();
    if apart {
        header.push("propeller_rps_port");
    }
    if track.roll {
        header.extend(["heel_deg", "roll_rate_deg_s"]);
    }
    w.write_record(&header)?;
    let mut field = Vec::with_capacity(32);
    for s in &track.samples {
        let st = &s.state;
        let speed = st.speed();
        let mut row = [
            (s.t, 4),
            (st.x, 4),
            (st.y, 4),
            (to_deg(st.psi), 5),
            (st.u, 6),
            (st.v, 6),
            (to_deg(st.r), 6),
            (to_kn(speed), 5),
            // No drift angle at rest (and no "-0"): atan2(±0, 0) is a sign, not an angle.
            (if speed > 0.0 { to_deg(st.drift()) + 0.0 } else { 0.0 }, 5),
            (to_deg(s.rudder_rad), 4),
            (to_deg(s.rudder_order_rad), 4),
            (s.propeller_rps, 5),
            (to_kn(s.deriv.x.hypot(s.deriv.y)), 5),
            (s.propeller_rps_port, 5),
        ];
        let n = if apart { row.len() } else { row.len() - 1 };
        for (x, d) in &mut row[..n] {
            field.clear();
            push_fixed(&mut field, *x, *d);
            w.write_field(&field)?;
        }
        if track.roll {
            for (x, d) in [(to_deg(st.phi), 5), (to_deg(st.p), 6)] {
                field.clear();
                push_fixed(&mut field, x, d);
                w.write_field(&field)?;
            }
        }
        w.write_record(None::<&[u8]>)?;
    }
    w.into_inner().map_err(|e| e.into_error().into())
}

#[cfg(test)]
mod tests {
    use super::push_fixed;

    fn fixed(x: f64, d: u32) -> String {
        let mut b = Vec::new();
        push_fixed(&mut b, x, d);
        String::from_utf8(b).unwrap()
    }

    #[test]
    fn same_bytes_as_format_on_hard_cases() {
        let cases = [
            0.0,
            -0.0,
            0.5,
            1.5,
            2.5,
            -2.5,
            0.25,
            0.125,
            0.00005,
            -0.00004,
            1e-300,
            -1e-300,
            5e-324,
            123456.78905,
            0.1,
            0.7,
            1.0 / 3.0,
            99999.99999,
            9.99995,
            1e14,
            -1e14,
            999_999_999_999_999.0,
            1e15,
            1e300,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            2.675,
            1.0005,
            1.00005,
        ];
        for x in cases {
            for d in 0..=9 {
                assert_eq!(fixed(x, d), format!("{x:.*}", d as usize), "{x:e} at {d}");
            }
        }
    }

    #[test]
    fn same_bytes_as_format_on_many_values() {
        // A deterministic spread over magnitudes and signs (xorshift), and values at exact ties.
        let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
        for i in 0..200_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let mantissa = (s >> 11) as f64 / (1u64 << 53) as f64;
            let mag = 10f64.powi((s % 24) as i32 - 10);
            let sign = if s & 1 == 0 { 1.0 } else { -1.0 };
            let x = if i % 10 == 0 {
                sign * ((s >> 20) % 100_000) as f64 / 2f64.powi((s % 12) as i32) // ties
            } else {
                sign * mantissa * mag
            };
            let d = (s % 10) as u32;
            assert_eq!(fixed(x, d), format!("{x:.*}", d as usize), "{x:e} at {d}");
        }
    }
}
