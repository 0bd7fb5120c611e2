//! Roll added to the MMG model, after the practical method of Yasukawa, Sakuno & Yoshimura
//! (2019) (method notes, docs/methods.md §A2): the 3-DOF MMG hull, propeller and rudder forces
//! unchanged, and a roll equation about the longitudinal axis through G,
//!
//! (I_xx + J_xx) ṗ = −z_H Y_H − z_R Y_R − B₁ p − B₂ p|p| − W GZ(φ),
//!
//! with the hull's lateral force Y_H acting z_H below G and the rudders' Y_R acting z_R below G
//! (a force to starboard below G heels the ship to port). The heel acts back on sway and yaw
//! through the heel derivatives Y'_φ and N'_φ when the file gives them (else only through the
//! kinematics), and the heading turns at r cos φ. The paper's own regression for the roll
//! derivatives and z_H could not be obtained here: they are inputs, with z_H at half the
//! draught below the waterline by default (as the paper's framework suggests and marked as
//! assumed on the form).
//!
//! Damping from the roll-extinction curve Δφ = a φ_m + b φ_m² (decrement per half swing, φ in
//! radians) by equal energy loss per half cycle: B₁ = 2aω_φ(I_xx + J_xx)/π,
//! B₂ = 3b(I_xx + J_xx)/4, with ω_φ = √(W GM/(I_xx + J_xx)); or a fraction ζ of critical
//! damping, B₁ = 2ζ√((I_xx + J_xx) W GM).

use super::State;

/// Standard gravity \[m/s²\] (ISO 80000-3).
pub const GRAVITY_M_S2: f64 = 9.80665;

/// The righting lever of the roll equation.
#[derive(Debug, Clone, PartialEq)]
pub enum Restoring {
    /// A GZ curve, (heel rad, GZ m) from (0, 0), mirrored for negative heel.
    Curve(Vec<(f64, f64)>),
    /// Wall-sided: GZ = sin φ (GM + ½BM tan²φ).
    WallSided {
        /// GM \[m\].
        gm_m: f64,
        /// BM \[m\].
        bm_m: f64,
    },
    /// GZ = GM sin φ.
    Upright {
        /// GM \[m\].
        gm_m: f64,
    },
}

impl Restoring {
    /// GZ \[m\] at heel `phi` \[rad\] (odd in φ).
    pub fn gz_m(&self, phi: f64) -> f64 {
        match self {
            Restoring::Curve(c) => {
                let a = phi.abs();
                let last = c[c.len() - 1];
                let v = if a >= last.0 {
                    last.1
                } else {
                    let k = c.iter().position(|q| q.0 > a).unwrap_or(c.len() - 1).max(1);
                    let (p, q) = (c[k - 1], c[k]);
                    p.1 + (q.1 - p.1) * (a - p.0) / (q.0 - p.0)
                };
                v.copysign(phi)
            }
            Restoring::WallSided { gm_m, bm_m } => {
                let t = phi.tan();
                phi.sin() * (gm_m + 0.5 * bm_m * t * t)
            }
            Restoring::Upright { gm_m } => gm_m * phi.sin(),
        }
    }

    /// The upright GM \[m\] (the slope at φ = 0).
    pub fn gm_m(&self) -> f64 {
        match self {
            Restoring::Curve(c) => c[1].1 / c[1].0,
            Restoring::WallSided { gm_m, .. } | Restoring::Upright { gm_m } => *gm_m,
        }
    }
}

/// The roll equation's data, dimensional.
#[derive(Debug, Clone, PartialEq)]
pub struct MmgRoll {
    /// I_xx + J_xx about G \[kg·m²\].
    pub inertia_kg_m2: f64,
    /// B₁ \[N·m·s\].
    pub linear_damping: f64,
    /// B₂ \[N·m·s²\].
    pub quadratic_damping: f64,
    /// W = ρg∇ \[N\].
    pub weight_n: f64,
    /// The righting lever.
    pub restoring: Restoring,
    /// z_H, depth of the hull's lateral force below G \[m\].
    pub hull_depth_below_g_m: f64,
    /// z_R, depth of the rudders' lateral force below G \[m\].
    pub rudder_depth_below_g_m: f64,
    /// Y'_φ (by ½ρLdU² per radian), 0 when not given.
    pub y_phi: f64,
    /// N'_φ (by ½ρL²dU² per radian), 0 when not given.
    pub n_phi: f64,
}

impl MmgRoll {
    /// The damping coefficients (B₁, B₂) from the extinction coefficients a, b.
    pub fn damping_from_extinction(a: f64, b: f64, inertia_kg_m2: f64, weight_n: f64, gm_m: f64) -> (f64, f64) {
        let omega = (weight_n * gm_m / inertia_kg_m2).sqrt();
        (
            2.0 * a * omega * inertia_kg_m2 / std::f64::consts::PI,
            3.0 * b * inertia_kg_m2 / 4.0,
        )
    }

    /// B₁ for a fraction ζ of critical damping.
    pub fn damping_from_fraction(zeta: f64, inertia_kg_m2: f64, weight_n: f64, gm_m: f64) -> f64 {
        2.0 * zeta * (inertia_kg_m2 * weight_n * gm_m).sqrt()
    }

    /// Natural roll period T_φ = 2π √((I_xx + J_xx)/(W GM)) \[s\].
    pub fn roll_period_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * (self.inertia_kg_m2 / (self.weight_n * self.restoring.gm_m())).sqrt()
    }

    /// Roll acceleration ṗ \[rad/s²\] with the hull's and the rudders' lateral forces \[N\].
    #[inline]
    pub fn roll_acceleration(&self, s: &State, hull_y_n: f64, rudder_y_n: f64) -> f64 {
        let k = -self.hull_depth_below_g_m * hull_y_n
            - self.rudder_depth_below_g_m * rudder_y_n
            - self.linear_damping * s.p
            - self.quadratic_damping * s.p * s.p.abs()
            - self.weight_n * self.restoring.gz_m(s.phi);
        k / self.inertia_kg_m2
    }
}
