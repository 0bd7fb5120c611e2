//! MMG hull forces (Yasukawa & Yoshimura 2015, eq. 7–9): polynomials in the
//! nondimensional sway velocity v' = v_m/U and yaw rate r' = rL/U at midship.
//! Valid ahead at moderate drift; not defined as U → 0 or astern.

use crate::vessel::MmgHull;

/// Nondimensional hull forces X'_H, Y'_H, N'_H at (v', r').
#[inline]
pub fn forces_nd(h: &MmgHull, v: f64, r: f64) -> (f64, f64, f64) {
    let v2 = v * v;
    let r2 = r * r;
    let x = -h.r0 + h.X_vv * v2 + h.X_vr * v * r + h.X_rr * r2 + h.X_vvvv * v2 * v2;
    let y = h.Y_v * v + h.Y_r * r + h.Y_vvv * v2 * v + h.Y_vvr * v2 * r + h.Y_vrr * v * r2 + h.Y_rrr * r2 * r;
    let n = h.N_v * v + h.N_r * r + h.N_vvv * v2 * v + h.N_vvr * v2 * r + h.N_vrr * v * r2 + h.N_rrr * r2 * r;
    (x, y, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hull() -> MmgHull {
        MmgHull {
            m_x: 0.022,
            m_y: 0.223,
            j_z: 0.011,
            r0: 0.022,
            X_vv: -0.040,
            X_vr: 0.002,
            X_rr: 0.011,
            X_vvvv: 0.771,
            Y_v: -0.315,
            Y_r: 0.083,
            Y_vvv: -1.607,
            Y_vvr: 0.379,
            Y_vrr: -0.391,
            Y_rrr: 0.008,
            N_v: -0.137,
            N_r: -0.049,
            N_vvv: -0.030,
            N_vvr: -0.294,
            N_vrr: 0.055,
            N_rrr: -0.013,
        }
    }

    #[test]
    fn straight_running_is_resistance_only() {
        let (x, y, n) = forces_nd(&hull(), 0.0, 0.0);
        assert_eq!((x, y, n), (-0.022, 0.0, 0.0));
    }

    #[test]
    fn mirror_symmetry() {
        let h = hull();
        let (x1, y1, n1) = forces_nd(&h, 0.1, -0.3);
        let (x2, y2, n2) = forces_nd(&h, -0.1, 0.3);
        assert_eq!(x1, x2);
        assert_eq!(y1, -y2);
        assert_eq!(n1, -n2);
    }
}
