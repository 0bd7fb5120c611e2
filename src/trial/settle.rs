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

/// A rolling ship's turn that ends in a small, undamped roll oscillation never meets the settling
/// rule, although its turn has long been steady. Over the last two natural roll periods of a
/// track that ran to its time limit: when the yaw rate has stayed within 1 % of its mean and the
/// equilibrium turn (Newton, as [`steady_state`]) lies close to the last state, the equilibrium
/// and the oscillation's amplitude (half the heel's range there \[rad\]).
pub fn steady_of_rolling(model: &ShipModel, track: &crate::sim::track::Track) -> Option<(State, f64)> {
    let period = model.roll_period_s()?;
    let last = track.last();
    let from = last.t - 2.0 * period;
    let window: Vec<&Sample> = track.samples.iter().filter(|s| s.t >= from).collect();
    if from <= 0.0 || window.len() < 8 {
        return None;
    }
    let mean_r = window.iter().map(|s| s.state.r).sum::<f64>() / window.len() as f64;
    if window.iter().any(|s| (s.state.r - mean_r).abs() > 0.01 * mean_r.abs()) {
        return None;
    }
    let (lo, hi) = window
        .iter()
        .map(|s| s.state.phi)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    let eq = model.steady_turn(&last.state, &last.controls())?;
    let u = last.state.speed();
    let close = ((eq.r - last.state.r) * model.length_m() / u).abs() <= 0.01
        && ((eq.v - last.state.v) / u).abs() <= 0.01
        && ((eq.u - last.state.u) / u).abs() <= 0.01;
    close.then_some((eq, 0.5 * (hi - lo)))
}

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
