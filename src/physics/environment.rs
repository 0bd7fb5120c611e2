//! Wind and uniform current (method notes (docs/methods.md)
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

/// Isherwood (1972) coefficients by apparent wind angle (docs/methods.md §6, as in MSS
/// `isherwood72.m`): [γ°, A0…A6, B0…B6, C0…C5], one row per 10°.
#[allow(clippy::approx_constant)] // 3.14 is a table value (A1 at 150°), not π
pub const ISHERWOOD: [[f64; 21]; 19] = [
    [
        0.0, 2.152, -5.0, 0.243, -0.164, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        10.0, 1.714, -3.33, 0.145, -0.121, 0.0, 0.0, 0.0, 0.096, 0.22, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0596, 0.061, 0.0,
        0.0, 0.0, -0.074,
    ],
    [
        20.0, 1.818, -3.97, 0.211, -0.143, 0.0, 0.0, 0.033, 0.176, 0.71, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1106, 0.204, 0.0,
        0.0, 0.0, -0.17,
    ],
    [
        30.0, 1.965, -4.81, 0.243, -0.154, 0.0, 0.0, 0.041, 0.225, 1.38, 0.0, 0.023, 0.0, -0.29, 0.0, 0.2258, 0.245,
        0.0, 0.0, 0.0, -0.38,
    ],
    [
        40.0, 2.333, -5.99, 0.247, -0.19, 0.0, 0.0, 0.042, 0.329, 1.82, 0.0, 0.043, 0.0, -0.59, 0.0, 0.2017, 0.457,
        0.0, 0.0067, 0.0, -0.472,
    ],
    [
        50.0, 1.726, -6.54, 0.189, -0.173, 0.348, 0.0, 0.048, 1.164, 1.26, 0.121, 0.0, -0.242, -0.95, 0.0, 0.1759,
        0.573, 0.0, 0.0118, 0.0, -0.523,
    ],
    [
        60.0, 0.913, -4.68, 0.0, -0.104, 0.482, 0.0, 0.052, 1.163, 0.96, 0.101, 0.0, -0.177, -0.88, 0.0, 0.1925, 0.48,
        0.0, 0.0115, 0.0, -0.546,
    ],
    [
        70.0, 0.457, -2.88, 0.0, -0.068, 0.346, 0.0, 0.043, 0.916, 0.53, 0.069, 0.0, 0.0, -0.65, 0.0, 0.2133, 0.315,
        0.0, 0.0081, 0.0, -0.526,
    ],
    [
        80.0, 0.341, -0.91, 0.0, -0.031, 0.0, 0.0, 0.032, 0.844, 0.55, 0.082, 0.0, 0.0, -0.54, 0.0, 0.1827, 0.254, 0.0,
        0.0053, 0.0, -0.443,
    ],
    [
        90.0, 0.355, 0.0, 0.0, 0.0, -0.247, 0.0, 0.018, 0.889, 0.0, 0.138, 0.0, 0.0, -0.66, 0.0, 0.2627, 0.0, 0.0, 0.0,
        0.0, -0.508,
    ],
    [
        100.0, 0.601, 0.0, 0.0, 0.0, -0.372, 0.0, -0.02, 0.799, 0.0, 0.155, 0.0, 0.0, -0.55, 0.0, 0.2102, 0.0, -0.0195,
        0.0, 0.0335, -0.492,
    ],
    [
        110.0, 0.651, 1.29, 0.0, 0.0, -0.582, 0.0, -0.031, 0.797, 0.0, 0.151, 0.0, 0.0, -0.55, 0.0, 0.1567, 0.0,
        -0.0258, 0.0, 0.0497, -0.457,
    ],
    [
        120.0, 0.564, 2.54, 0.0, 0.0, -0.748, 0.0, -0.024, 0.996, 0.0, 0.184, 0.0, -0.212, -0.66, 0.34, 0.0801, 0.0,
        -0.0311, 0.0, 0.074, -0.396,
    ],
    [
        130.0, -0.142, 3.58, 0.0, 0.047, -0.7, 0.0, -0.028, 1.014, 0.0, 0.191, 0.0, -0.28, -0.69, 0.44, -0.0189, 0.0,
        -0.0488, 0.0101, 0.1128, -0.42,
    ],
    [
        140.0, -0.677, 3.64, 0.0, 0.069, -0.529, 0.0, -0.032, 0.784, 0.0, 0.166, 0.0, -0.209, -0.53, 0.38, 0.0256, 0.0,
        -0.0422, 0.01, 0.0889, -0.463,
    ],
    [
        150.0, -0.723, 3.14, 0.0, 0.064, -0.475, 0.0, -0.032, 0.536, 0.0, 0.176, -0.029, -0.163, 0.0, 0.27, 0.0552,
        0.0, -0.0381, 0.0109, 0.0689, -0.476,
    ],
    [
        160.0, -2.148, 2.56, 0.0, 0.081, 0.0, 1.27, -0.027, 0.251, 0.0, 0.106, -0.022, 0.0, 0.0, 0.0, 0.0881, 0.0,
        -0.0306, 0.0091, 0.0366, -0.415,
    ],
    [
        170.0, -2.707, 3.97, -0.175, 0.126, 0.0, 1.81, 0.0, 0.125, 0.0, 0.046, -0.012, 0.0, 0.0, 0.0, 0.0851, 0.0,
        -0.0122, 0.0025, 0.0, -0.22,
    ],
    [
        180.0, -2.529, 3.76, -0.174, 0.128, 0.0, 1.55, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        0.0,
    ],
];

/// Inputs of Isherwood's regression besides A_F, A_L and L_oa.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsherwoodInputs {
    /// Beam B \[m\].
    pub beam_m: f64,
    /// Lateral area of the superstructure A_SS \[m²\].
    pub superstructure_lateral_area_m2: f64,
    /// Perimeter S of the lateral projection less waterline and masts \[m\].
    pub perimeter_m: f64,
    /// Distance C from the bow to the centroid of A_L \[m\].
    pub centroid_from_bow_m: f64,
    /// Number M of distinct groups of masts or kingposts.
    pub mast_groups: f64,
}

/// Isherwood's C_X, C_Y, C_N at each 10° row for one ship.
pub fn isherwood_rows(a_f: f64, a_l: f64, l_oa: f64, i: &IsherwoodInputs) -> [[f64; 3]; 19] {
    let terms = [
        1.0,
        2.0 * a_l / (l_oa * l_oa),
        2.0 * a_f / (i.beam_m * i.beam_m),
        l_oa / i.beam_m,
        i.perimeter_m / l_oa,
        i.centroid_from_bow_m / l_oa,
    ];
    let mut out = [[0.0; 3]; 19];
    for (k, row) in ISHERWOOD.iter().enumerate() {
        let a = &row[1..8];
        let b = &row[8..15];
        let c = &row[15..21];
        let dot = |coef: &[f64]| coef.iter().zip(terms.iter()).map(|(x, y)| x * y).sum::<f64>();
        out[k] = [
            dot(&a[..6]) + a[6] * i.mast_groups,
            dot(&b[..6]) + b[6] * i.superstructure_lateral_area_m2 / a_l,
            dot(c),
        ];
    }
    out
}

/// The published wind-coefficient method of a windage description.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per vessel, read in place on the hot path
pub enum WindMethod {
    /// Blendermann (1994): (CD_t, CD_lAF bow, CD_lAF stern, δ_B).
    Blendermann([f64; 4]),
    /// Isherwood (1972): C_X, C_Y, C_N at γ = 0°, 10°, …, 180° for this ship.
    Isherwood([[f64; 3]; 19]),
}

/// A vessel's windage (validated, SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Windage {
    /// Frontal projected area A_F \[m²\].
    pub frontal_area_m2: f64,
    /// Lateral projected area A_L \[m²\].
    pub lateral_area_m2: f64,
    /// Centroid of A_L forward of midship s_L \[m\].
    pub lateral_centroid_m: f64,
    /// Length overall L_oa \[m\].
    pub length_overall_m: f64,
    /// Air density \[kg/m³\].
    pub air_density_kg_m3: f64,
    /// The coefficient method.
    pub method: WindMethod,
}

impl Windage {
    /// C_X, C_Y, C_N at the apparent wind angle γ (0 head wind), in the sign
    /// convention of Blendermann (C_X < 0 is drag); Isherwood's C_X (> 0 drag)
    /// is negated, linear in γ between its 10° rows.
    pub fn coefficients(&self, gamma: f64) -> (f64, f64, f64) {
        let [cd_t, bow, stern, delta] = match self.method {
            WindMethod::Blendermann(c) => c,
            WindMethod::Isherwood(rows) => {
                let g = gamma.abs().to_degrees().min(180.0);
                let k = ((g / 10.0).floor() as usize).min(17);
                let w = (g - 10.0 * k as f64) / 10.0;
                let at = |j: usize| rows[k][j] + w * (rows[k + 1][j] - rows[k][j]);
                return (-at(0), at(1), at(2));
            }
        };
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
    /// True wind speed \[m/s\] and the direction it comes from [rad, clockwise from north].
    pub wind: Option<(f64, f64)>,
    /// Current velocity over ground (north, east) \[m/s\].
    pub current_m_s: (f64, f64),
    /// Water depth \[m\]; `None` for deep water.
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
            method: WindMethod::Blendermann(BLENDERMANN[1].1),
        }
    }

    // "Test this" values of the docs/methods.md §6 (Blendermann, container, A_F/A_L = 1/3, s_L = 0).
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

    // Isherwood, the MSS example ship (reference §6 "Test this").
    #[test]
    fn isherwood_reference_values() {
        let inputs = IsherwoodInputs {
            beam_m: 30.0,
            superstructure_lateral_area_m2: 100.0,
            perimeter_m: 100.0,
            centroid_from_bow_m: 50.0,
            mast_groups: 2.0,
        };
        let w = Windage {
            frontal_area_m2: 300.0,
            lateral_area_m2: 900.0,
            lateral_centroid_m: 0.0,
            length_overall_m: 100.0,
            air_density_kg_m3: 1.225,
            method: WindMethod::Isherwood(isherwood_rows(300.0, 900.0, 100.0, &inputs)),
        };
        let (cx0, _, _) = w.coefficients(0.0);
        let (_, cy90, _) = w.coefficients(PI / 2.0);
        let (_, _, cn30) = w.coefficients(PI / 6.0);
        let (cx180, _, _) = w.coefficients(PI);
        assert!((-cx0 - 0.867).abs() < 5e-4, "{cx0}");
        assert!((cy90 - 0.651).abs() < 5e-4, "{cy90}");
        assert!((cn30 - 0.0799).abs() < 5e-5, "{cn30}");
        assert!((-cx180 - -0.767).abs() < 5e-4, "{cx180}");
        // Interpolated between rows; symmetric in the sign of γ.
        let (a, b, c) = w.coefficients(-0.3);
        let (d, e, f) = w.coefficients(0.3);
        assert_eq!((a, b, c), (d, e, f));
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
