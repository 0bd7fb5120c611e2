//! Shallow-water corrections (reference page `low-speed-astern-twin-wind.md`
//! §8; Kijima et al. 1990 factors as compiled by Taimuri et al. 2020, coded in
//! nikpau/mmgdynamics): with τ = T/H,
//! Y'_v ×= −τ + (1 − τ)^−(0.4 C_b B/T), N'_r ×= −τ + (1 − τ)^−(1.5 − 14.28 T/L),
//! w_P0 ×= 1 + (−4.932 + 0.6425 C_b L/T − 0.0165 (C_b L/T)²) τ^1.655.
//! Used for H/T < 4 only: deeper is IMO deep water, where the vessel's own
//! coefficients apply unchanged. The nonlinear terms (Ankudinov's K0–K2) are not
//! corrected: the reference gives the factors' building blocks, not the factors.

use crate::vessel::Vessel;

/// Depth-to-draught ratio from which the water counts as deep.
pub const DEEP_WATER_H_OVER_T: f64 = 4.0;

/// The correction factors (Y'_v, N'_r, w_P0) at depth `h` [m]; all 1 in deep water.
pub fn factors(v: &Vessel, h: f64) -> (f64, f64, f64) {
    let t = v.draught_m;
    if h / t >= DEEP_WATER_H_OVER_T {
        return (1.0, 1.0, 1.0);
    }
    let tau = t / h;
    let cb = v.block_coefficient();
    let fy = -tau + (1.0 - tau).powf(-(0.4 * cb * v.beam_m / t));
    let fn_ = -tau + (1.0 - tau).powf(-(1.5 - 14.28 * t / v.length_pp_m));
    let clt = cb * v.length_pp_m / t;
    let fw = 1.0 + (-4.932 + 0.6425 * clt - 0.0165 * clt * clt) * tau.powf(1.655);
    (fy, fn_, fw)
}

/// The vessel in water of depth `h` [m] (> draught): linear derivatives and the
/// straight-running wake corrected, in both the MMG and the low-speed hull.
pub fn apply(v: &Vessel, h: f64) -> Vessel {
    let (fy, fn_, fw) = factors(v, h);
    let mut s = v.clone();
    s.hull.Y_v *= fy;
    s.hull.N_r *= fn_;
    s.low_speed.Y_v *= fy;
    s.low_speed.N_r *= fn_;
    s.propeller.wake_fraction *= fw;
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    // "Test this" values of the reference page §8: KVLCC2, H/T 1.5.
    #[test]
    fn kvlcc2_at_h_over_t_1_5() {
        let v = Vessel::load(Path::new("trials/vessels/kvlcc2.toml")).unwrap();
        let (fy, fn_, fw) = factors(&v, 1.5 * v.draught_m);
        assert!((fy - 2.03).abs() < 0.01, "{fy}");
        assert!((fn_ - 1.21).abs() < 0.01, "{fn_}");
        assert!((fw - 1.26).abs() < 0.01, "{fw}");
        assert_eq!(factors(&v, 4.0 * v.draught_m), (1.0, 1.0, 1.0));
        // The fit itself tends to 1 in deep water (checked just below the cut-off it is near 1).
        let (a, b, c) = factors(&v, 3.99 * v.draught_m);
        assert!(
            (a - 1.0).abs() < 0.15 && (b - 1.0).abs() < 0.1 && (c - 1.0).abs() < 0.15,
            "{a} {b} {c}"
        );
    }
}
