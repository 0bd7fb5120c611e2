//! The settling rule shared by manoeuvres that end in a steady state.
//!
//! A run has settled when the nondimensional yaw and surge accelerations
//! |ṙ|·L²/U² and |u̇|·L/U² both stay below [`SETTLED_ACCELERATION`] for one
//! `window_s` (one L/U of the approach) without interruption.

use crate::physics::{ShipModel, State};
use crate::sim::track::Sample;

/// Bound on the nondimensional accelerations for a settled state.
pub const SETTLED_ACCELERATION: f64 = 1e-3;

/// Tracks whether the run has been steady for a whole window.
#[derive(Debug, Clone)]
pub struct Settle {
    length_m: f64,
    window_s: f64,
    tolerance: f64,
    since: Option<f64>,
}

impl Settle {
    /// A rule for a ship of length `length_m` with a window of `window_s`.
    pub fn new(length_m: f64, window_s: f64) -> Settle {
        Settle::with_tolerance(length_m, window_s, SETTLED_ACCELERATION)
    }

    /// A rule with its own bound on the nondimensional accelerations.
    pub fn with_tolerance(length_m: f64, window_s: f64, tolerance: f64) -> Settle {
        Settle {
            length_m,
            window_s,
            tolerance,
            since: None,
        }
    }

    /// Feed the newest sample; true once the run has been steady for the window.
    pub fn update(&mut self, s: &Sample) -> bool {
        let u2 = s.state.u * s.state.u + s.state.v * s.state.v;
        let l = self.length_m;
        let r_acc = s.deriv.r.abs() * l * l / u2;
        let u_acc = s.deriv.u.abs() * l / u2;
        if r_acc < self.tolerance && u_acc < self.tolerance {
            let t0 = *self.since.get_or_insert(s.t);
            s.t - t0 >= self.window_s
        } else {
            self.since = None;
            false
        }
    }
}

/// Bound for course-stability trials, whose approach to a steady state can be
/// slow near the edges of an instability loop.
pub const SETTLED_ACCELERATION_FINE: f64 = 1e-5;

/// The exact equilibrium (u̇ = v̇ = ṙ = 0) at the controls of a settled sample,
/// by Newton's method from it. Newton's answer is taken only when it lies close
/// to the simulated state (|Δr'| and |Δv'| ≤ 0.01, |Δu|/U ≤ 0.01): near the
/// fold of an instability loop it could otherwise land on the unstable branch,
/// which no trial can reach. Otherwise the simulated state is returned.
pub fn steady_state(model: &ShipModel, s: &Sample) -> State {
    let c = s.controls();
    let Some(eq) = model.steady_turn(&s.state, &c) else {
        return s.state;
    };
    let u = s.state.speed();
    let l = model.length_m();
    let close = ((eq.r - s.state.r) * l / u).abs() <= 0.01
        && ((eq.v - s.state.v) / u).abs() <= 0.01
        && ((eq.u - s.state.u) / u).abs() <= 0.01;
    if close { eq } else { s.state }
}
