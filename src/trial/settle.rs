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
    near_equilibrium(model, &last.state, &eq).then_some((eq, 0.5 * (hi - lo)))
}

/// The exact equilibrium (u̇ = v̇ = ṙ = 0) at the controls of a settled sample,
/// by Newton's method from it. Newton's answer is taken only when it lies close
/// to the simulated state (|Δr'| and |Δv'| ≤ 0.01, |Δu|/U ≤ 0.01): near the
/// fold of an instability loop it could otherwise land on the unstable branch,
/// which no trial can reach. Otherwise the simulated state is returned.
pub fn steady_state(model: &ShipModel, s: &Sample) -> State {
    let Some(eq) = model.steady_turn(&s.state, &s.controls()) else {
        return s.state;
    };
    if near_equilibrium(model, &s.state, &eq) {
        eq
    } else {
        s.state
    }
}

/// The steady state of a turn that [`Attraction`] showed settling onto `shown` at the sample `s`
/// (the run's last): that equilibrium as it is (Newton's answer at `s`'s controls, converged),
/// with `s`'s position and heading; [`steady_state`] when `shown` is not near `s` (it always is
/// when the rule ended the run there).
pub fn steady_state_shown(model: &ShipModel, s: &Sample, shown: State) -> State {
    if near_equilibrium(model, &s.state, &shown) {
        State {
            x: s.state.x,
            y: s.state.y,
            psi: s.state.psi,
            ..shown
        }
    } else {
        steady_state(model, s)
    }
}

/// Whether a simulated state lies within [`NEAR_EQUILIBRIUM`] of an equilibrium in each
/// nondimensional distance (|Δr|·L/U, |Δv|/U, |Δu|/U, U the state's speed).
fn near_equilibrium(model: &ShipModel, s: &State, eq: &State) -> bool {
    let u = s.speed();
    ((eq.r - s.r) * model.length_m() / u).abs() <= NEAR_EQUILIBRIUM
        && ((eq.v - s.v) / u).abs() <= NEAR_EQUILIBRIUM
        && ((eq.u - s.u) / u).abs() <= NEAR_EQUILIBRIUM
}

/// Bound on each nondimensional distance of a simulated state from an equilibrium turn
/// (|Δu|/U, |Δv|/U, |Δr|·L/U): within it [`steady_state`] and [`steady_of_rolling`] accept
/// Newton's answer, and [`Attraction`] may call the turn settled.
pub const NEAR_EQUILIBRIUM: f64 = 0.01;

/// Bound on the linearisation's relative error at the state for [`Attraction`]: the
/// accelerations predicted by the Jacobian at the equilibrium from the state's distance to it
/// must match the simulated ones to this fraction.
pub const ATTRACTION_LINEARITY: f64 = 0.1;

/// A settling rule for a planar ship in still air, shown rather than waited for: the turn has
/// settled once its state lies close to the equilibrium turn at the held controls
/// ([`NEAR_EQUILIBRIUM`]), that equilibrium is linearly stable (every eigenvalue of the
/// Jacobian ∂(u̇, v̇, ṙ)/∂(u, v, r) there has a negative real part) and the linearisation holds
/// at the state (the simulated accelerations are the Jacobian's prediction within
/// [`ATTRACTION_LINEARITY`]). From there the motion decays onto the equilibrium; the steady
/// figures are that equilibrium's whichever rule ends the run.
///
/// The equilibrium is found once, by Newton from the first state fed; a sample at other
/// controls (an engine at its torque limit moving the revolutions) or a Newton that fails or
/// lands on an unstable equilibrium gives the rule up ([`Attraction::update`] returns `None`),
/// and the run is left to [`Settle`].
#[derive(Debug, Clone)]
pub struct Attraction<'a> {
    model: &'a ShipModel,
    found: Option<(State, nalgebra::Matrix3<f64>, crate::physics::Controls)>,
    shown: bool,
}

impl<'a> Attraction<'a> {
    /// The rule for `model`, or `None` where it does not apply: a rolling ship (its largest
    /// heel is read from the simulated approach) or a ship in wind (no steady turn exists).
    pub fn new(model: &'a ShipModel) -> Option<Attraction<'a>> {
        (!model.rolls() && !model.feels_wind()).then_some(Attraction {
            model,
            found: None,
            shown: false,
        })
    }

    /// The equilibrium turn, once the rule has shown the turn settling onto it.
    pub fn equilibrium(&self) -> Option<State> {
        self.found.filter(|_| self.shown).map(|(eq, _, _)| eq)
    }

    /// Feed the newest sample: `Some(true)` once the turn is shown to settle, `Some(false)`
    /// while it is not yet close enough, `None` when the rule has given up.
    pub fn update(&mut self, s: &Sample) -> Option<bool> {
        let c = s.controls();
        let (eq, jac, at) = match self.found {
            Some(f) => f,
            None => {
                let (eq, jac) = self.model.planar_steady_turn(&s.state, &c)?;
                let stable = jac.complex_eigenvalues().iter().all(|z| z.re < 0.0);
                if !stable {
                    return None;
                }
                *self.found.insert((eq, jac, c))
            }
        };
        if at != c {
            return None;
        }
        if !near_equilibrium(self.model, &s.state, &eq) {
            return Some(false);
        }
        let u = s.state.speed();
        let l = self.model.length_m();
        let d = nalgebra::Vector3::new(s.state.u - eq.u, s.state.v - eq.v, s.state.r - eq.r);
        let predicted = jac * d;
        let simulated = nalgebra::Vector3::new(s.deriv.u, s.deriv.v, s.deriv.r);
        // Nondimensional accelerations: u̇·L/U², v̇·L/U², ṙ·L²/U².
        let nd = nalgebra::Vector3::new(l / (u * u), l / (u * u), l * l / (u * u));
        let error = (simulated - predicted).component_mul(&nd).amax();
        self.shown = error <= ATTRACTION_LINEARITY * predicted.component_mul(&nd).amax();
        Some(self.shown)
    }
}
