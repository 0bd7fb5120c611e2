//! Wind and uniform current (reference page `low-speed-astern-twin-wind.md`
//! §6, §7).
//!
//! Current: for a current uniform in space and constant in time the MMG
//! equations hold unchanged in the water-relative velocities (u_r, v_r, r),
//! which are the integrated state; the current enters the kinematics only
//! (positions are over ground). Wind: the apparent wind comes from the velocity
//! over ground; forces by Blendermann (1994).

/// Blendermann (1994) coefficients by ship type (J. Wind Eng. Ind. Aerodyn. 51,
/// as in MSS `blendermann94.m`): (CD_t, CD_lAF bow, CD_lAF stern, δ_B).
pub const BLENDERMANN: [(&str, [f64; 4]); 7] = [
    ("cargo-loaded", [0.85, 0.65, 0.55, 0.40]),
    ("container-loaded", [0.90, 0.55, 0.55, 0.40]),
    ("ferry", [0.90, 0.45, 0.50, 0.80]),
    ("lng", [0.70, 0.60, 0.65, 0.50]),
    ("passenger-liner", [0.90, 0.40, 0.40, 0.80]),
    ("tanker-loaded", [0.70, 0.90, 0.55, 0.40]),
    ("tanker-ballast", [0.70, 0.75, 0.55, 0.40]),
];

/// A vessel's windage (validated, SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Windage {
    /// Frontal projected area A_F [m²].
    pub frontal_area_m2: f64,
    /// Lateral projected area A_L [m²].
    pub lateral_area_m2: f64,
    /// Centroid of A_L forward of midship s_L [m].
    pub lateral_centroid_m: f64,
    /// Length overall L_oa [m].
    pub length_overall_m: f64,
    /// Air density [kg/m³].
    pub air_density_kg_m3: f64,
    /// Blendermann's (CD_t, CD_lAF bow, CD_lAF stern, δ_B).
    pub coefficients: [f64; 4],
}

impl Windage {
    /// Blendermann's C_X, C_Y, C_N at the apparent wind angle γ (0 head wind).
    pub fn coefficients(&self, gamma: f64) -> (f64, f64, f64) {
        let [cd_t, bow, stern, delta] = self.coefficients;
        let g = gamma.abs();
        let cd_laf = if g <= std::f64::consts::FRAC_PI_2 { bow } else { stern };
        let cd_l = cd_laf * self.frontal_area_m2 / self.lateral_area_m2;
        let s2 = (2.0 * g).sin();
        let den = 1.0 - 0.5 * delta * (1.0 - cd_l / cd_t) * s2 * s2;
        let cx = -cd_laf * g.cos() / den;
        let cy = cd_t * g.sin() / den;
        let cn = (self.lateral_centroid_m / self.length_overall_m - 0.18 * (g - std::f64::consts::FRAC_PI_2)) * cy;
        (cx, cy, cn)
    }

    /// Wind forces [N, N·m] about midship from the apparent wind (u_A, v_A),
    /// the components of the air's velocity relative to the ship "coming from"
    /// ahead and from starboard.
    pub fn forces(&self, u_a: f64, v_a: f64) -> (f64, f64, f64) {
        let gamma = v_a.atan2(u_a);
        let q = 0.5 * self.air_density_kg_m3 * (u_a * u_a + v_a * v_a);
        let (cx, cy, cn) = self.coefficients(gamma);
        let sg = if gamma > 0.0 {
            1.0
        } else if gamma < 0.0 {
            -1.0
        } else {
            0.0
        };
        (
            q * self.frontal_area_m2 * cx,
            -sg * q * self.lateral_area_m2 * cy,
            -sg * q * self.lateral_area_m2 * self.length_overall_m * cn,
        )
    }
}

/// Wind and current of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Environment {
    /// True wind speed [m/s] and the direction it comes from [rad, clockwise from north].
    pub wind: Option<(f64, f64)>,
    /// Current velocity over ground (north, east) [m/s].
    pub current_m_s: (f64, f64),
    /// Water depth [m]; `None` for deep water.
    pub water_depth_m: Option<f64>,
}

impl Environment {
    /// A current of `speed_m_s` flowing towards `towards_rad` (clockwise from north).
    pub fn current(speed_m_s: f64, towards_rad: f64) -> (f64, f64) {
        (speed_m_s * towards_rad.cos(), speed_m_s * towards_rad.sin())
    }

    /// Whether there is neither wind nor current.
    pub fn is_calm(&self) -> bool {
        self.wind.is_none() && self.current_m_s == (0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn container() -> Windage {
        Windage {
            frontal_area_m2: 1.0,
            lateral_area_m2: 3.0,
            lateral_centroid_m: 0.0,
            length_overall_m: 100.0,
            air_density_kg_m3: 1.225,
            coefficients: BLENDERMANN[1].1,
        }
    }

    // "Test this" values of the reference page §6 (Blendermann, container, A_F/A_L = 1/3, s_L = 0).
    #[test]
    fn blendermann_reference_values() {
        let w = container();
        let (_, cy, _) = w.coefficients(PI / 2.0);
        assert!((cy - 0.90).abs() < 1e-12);
        let (cx, cy, cn) = w.coefficients(PI / 4.0);
        assert!((cx - -0.463).abs() < 5e-4, "{cx}");
        assert!((cy - 0.757).abs() < 5e-4, "{cy}");
        assert!((cn - 0.107).abs() < 5e-4, "{cn}");
        let (cx0, _, _) = w.coefficients(0.0);
        let (cx180, cy180, _) = w.coefficients(PI);
        assert!((cx0 - -0.55).abs() < 1e-12 && (cx180 - 0.55).abs() < 1e-12 && cy180.abs() < 1e-12);
    }

    #[test]
    fn wind_from_starboard_pushes_to_port_and_turns_the_bow_to_leeward() {
        let w = container();
        let (_, y, _) = w.forces(0.0, 10.0);
        assert!(y < 0.0);
        let (_, _, n) = w.forces(10.0, 10.0);
        assert!(n < 0.0, "from the starboard bow the bow goes to port");
        let (x, y, n) = w.forces(10.0, 0.0);
        assert!(x < 0.0 && y == 0.0 && n == 0.0);
    }
}
