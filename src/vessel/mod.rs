//! Vessels: the TOML schema, validation, and the validated SI description the
//! physics is built from.

pub mod schema;
mod validate;

use crate::error::Error;
use crate::input::Source;
use std::path::Path;

pub use schema::VesselFile;
pub use validate::{Bound, Checker};

/// Nondimensional MMG hull coefficients (Yasukawa & Yoshimura 2015 notation).
#[allow(non_snake_case, missing_docs)]
#[derive(Debug, Clone, PartialEq)]
pub struct MmgHull {
    /// m'_x
    pub m_x: f64,
    /// m'_y
    pub m_y: f64,
    /// J'_z
    pub j_z: f64,
    /// R'_0
    pub r0: f64,
    pub X_vv: f64,
    pub X_vr: f64,
    pub X_rr: f64,
    pub X_vvvv: f64,
    pub Y_v: f64,
    pub Y_r: f64,
    pub Y_vvv: f64,
    pub Y_vvr: f64,
    pub Y_vrr: f64,
    pub Y_rrr: f64,
    pub N_v: f64,
    pub N_r: f64,
    pub N_vvv: f64,
    pub N_vvr: f64,
    pub N_vrr: f64,
    pub N_rrr: f64,
}

/// A propeller (first-quadrant MMG description).
#[derive(Debug, Clone, PartialEq)]
pub struct Propeller {
    /// D_P [m]
    pub diameter_m: f64,
    /// x'_P (fraction of L, negative aft)
    pub x_l: f64,
    /// t_P
    pub thrust_deduction: f64,
    /// w_P0
    pub wake_fraction: f64,
    /// C1
    pub wake_c1: f64,
    /// C2 for β_P > 0
    pub wake_c2_plus: f64,
    /// C2 for β_P ≤ 0
    pub wake_c2_minus: f64,
    /// K_T(J) = k0 + k1 J + k2 J²
    pub kt: [f64; 3],
}

/// A rudder behind the propeller.
#[derive(Debug, Clone, PartialEq)]
pub struct Rudder {
    /// A_R [m²]
    pub area_m2: f64,
    /// H_R [m]
    pub span_m: f64,
    /// f_α
    pub lift_slope: f64,
    /// x'_R
    pub x_l: f64,
    /// t_R
    pub t_r: f64,
    /// a_H
    pub a_h: f64,
    /// x'_H
    pub x_h_l: f64,
    /// γ_R for β_R < 0
    pub gamma_minus: f64,
    /// γ_R for β_R ≥ 0
    pub gamma_plus: f64,
    /// l'_R
    pub l_r_l: f64,
    /// ε
    pub epsilon: f64,
    /// κ
    pub kappa: f64,
    /// Maximum rudder angle [rad]
    pub max_rad: f64,
    /// Steering gear rate [rad/s]
    pub rate_rad_s: f64,
}

/// A validated vessel in SI units and radians, at the scale of its file.
#[derive(Debug, Clone, PartialEq)]
pub struct Vessel {
    /// Display name.
    pub name: String,
    /// Free-text source of the data.
    pub source: String,
    /// The file it came from, as shown to the user.
    pub file: String,
    /// Model scale λ (1 = full scale).
    pub scale_ratio: f64,
    /// L_pp [m]
    pub length_pp_m: f64,
    /// B [m]
    pub beam_m: f64,
    /// d [m]
    pub draught_m: f64,
    /// ∇ [m³]
    pub displacement_m3: f64,
    /// x_G [m], positive forward of midship.
    pub lcg_m: f64,
    /// k_zz / L
    pub yaw_radius_of_gyration_l: f64,
    /// ρ [kg/m³]
    pub water_density_kg_m3: f64,
    /// Test speed [m/s] at the scale of this file.
    pub test_speed_m_s: f64,
    /// Hull coefficients.
    pub hull: MmgHull,
    /// The propeller.
    pub propeller: Propeller,
    /// The rudder.
    pub rudder: Rudder,
}

impl Vessel {
    /// Block coefficient C_b = ∇ / (L B d).
    pub fn block_coefficient(&self) -> f64 {
        self.displacement_m3 / (self.length_pp_m * self.beam_m * self.draught_m)
    }

    /// L/V at ship scale [s], as the IMO L/V-dependent limits use it:
    /// √λ · L/V at the scale of the file.
    pub fn ship_l_over_v_s(&self, speed_m_s: f64) -> f64 {
        self.scale_ratio.sqrt() * self.length_pp_m / speed_m_s
    }

    /// Ship-scale length between perpendiculars [m].
    pub fn ship_length_m(&self) -> f64 {
        self.length_pp_m * self.scale_ratio
    }

    /// An exact Froude-scaled copy: lengths × k, areas × k², volume × k³, speeds × √k,
    /// rudder rate ÷ √k; nondimensional coefficients unchanged. The scale ratio is
    /// divided by k, so the copy describes the same ship.
    pub fn froude_scaled(&self, k: f64) -> Vessel {
        let mut v = self.clone();
        let sk = k.sqrt();
        v.scale_ratio = self.scale_ratio / k;
        v.length_pp_m *= k;
        v.beam_m *= k;
        v.draught_m *= k;
        v.displacement_m3 *= k * k * k;
        v.lcg_m *= k;
        v.test_speed_m_s *= sk;
        v.propeller.diameter_m *= k;
        v.rudder.area_m2 *= k * k;
        v.rudder.span_m *= k;
        v.rudder.rate_rad_s /= sk;
        v
    }

    /// Load and validate a vessel file.
    pub fn load(path: &Path) -> Result<Vessel, Error> {
        let src = Source::read(path)?;
        Vessel::from_source(&src)
    }

    /// Validate an already-read vessel file.
    pub fn from_source(src: &Source) -> Result<Vessel, Error> {
        let file: VesselFile = src.parse()?;
        let mut c = Checker::new(src);
        let v = validate::vessel(&file, &mut c);
        c.finish()?;
        Ok(v.expect("validated vessel"))
    }
}
