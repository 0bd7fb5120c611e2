//! The numeric limits of MSC.137(76) §5.3 and A.751(18), with the L/V-dependent
//! zig-zag limits (L/V at ship scale, in seconds).

/// Advance ≤ 4.5 L (§5.3.1).
pub const ADVANCE_L: f64 = 4.5;
/// Tactical diameter ≤ 5 L (§5.3.1).
pub const TACTICAL_DIAMETER_L: f64 = 5.0;
/// Initial turning: distance to 10° heading change with 10° rudder ≤ 2.5 L (§5.3.2).
pub const INITIAL_TURNING_L: f64 = 2.5;
/// 20°/20° zig-zag first overshoot ≤ 25° (§5.3.3.3).
pub const FIRST_OVERSHOOT_20_DEG: f64 = 25.0;
/// Stopping track reach ≤ 15 L (§5.3.4), the Administration may allow up to 20 L.
pub const TRACK_REACH_L: f64 = 15.0;

/// 10°/10° first overshoot limit \[deg\] (§5.3.3.1; the same in A.751).
pub fn first_overshoot_10(l_over_v_s: f64) -> f64 {
    if l_over_v_s < 10.0 {
        10.0
    } else if l_over_v_s < 30.0 {
        5.0 + 0.5 * l_over_v_s
    } else {
        20.0
    }
}

/// 10°/10° second overshoot limit \[deg\], MSC.137(76) §5.3.3.2.
pub fn second_overshoot_10_msc137(l_over_v_s: f64) -> f64 {
    if l_over_v_s < 10.0 {
        25.0
    } else if l_over_v_s < 30.0 {
        17.5 + 0.75 * l_over_v_s
    } else {
        40.0
    }
}

/// 10°/10° second overshoot limit \[deg\], A.751(18) as cited: the first-overshoot
/// limit + 15°.
pub fn second_overshoot_10_a751(l_over_v_s: f64) -> f64 {
    first_overshoot_10(l_over_v_s) + 15.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn l_over_v_dependent_limits() {
        let cases = [
            (5.0, 10.0, 25.0, 25.0),
            (10.0, 10.0, 25.0, 25.0),
            (20.0, 15.0, 32.5, 30.0),
            (29.9, 19.95, 39.925, 34.95),
            (30.0, 20.0, 40.0, 35.0),
            (45.0, 20.0, 40.0, 35.0),
        ];
        for (lv, first, second, second_a751) in cases {
            assert!((first_overshoot_10(lv) - first).abs() < 1e-12, "L/V {lv}");
            assert!((second_overshoot_10_msc137(lv) - second).abs() < 1e-12, "L/V {lv}");
            assert!((second_overshoot_10_a751(lv) - second_a751).abs() < 1e-12, "L/V {lv}");
        }
    }
}
