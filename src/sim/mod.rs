//! The simulator: one generic loop that runs any [`Program`] on a [`ShipModel`].
//!
//! Classical fixed-step RK4. The rudder is not an integrated state: the steering
//! gear moves it linearly in time, so each RK4 stage evaluates it exactly, and a
//! step is split at the instant the rudder reaches its order (the only kink in
//! the controls). Heading triggers are located inside the step on the cubic
//! Hermite interpolant of ψ (with ψ̇ = r at both ends) and the step is redone up
//! to that instant, so an order fires at its heading, not at the next sample.

pub mod actuator;
pub mod program;
pub mod roots;
pub mod track;

use crate::error::Error;
use crate::physics::{Controls, ShipModel, State};
use actuator::RateLimited;
use program::{Action, Program, Trigger};
use track::{End, Fired, Sample, Track};

/// Default time step as a fraction of L/U. Chosen by the convergence study in
/// `tests/validation.rs`: halving it changes the KVLCC2 advance and tactical
/// diameter by far less than 0.001 L.
pub const DEFAULT_STEP_L_OVER_U: f64 = 0.2;

/// Settings of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Time step [s].
    pub dt_s: f64,
    /// The run ends here if the stop rule has not ended it before [s].
    pub time_limit_s: f64,
    /// Approach speed [m/s], for divergence checks.
    pub approach_speed_m_s: f64,
}

/// The state a run starts from: the ship's motion and the controls in force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Start {
    /// Motion and position at t = 0.
    pub state: State,
    /// Rudder angle at t = 0 [rad] (the order is the same until a program changes it).
    pub rudder_rad: f64,
    /// Propeller revolutions [1/s].
    pub propeller_rps: f64,
}

impl Start {
    /// Straight steady approach at `speed_m_s` on heading 0 at the origin, rudder amidships.
    pub fn approach(speed_m_s: f64, propeller_rps: f64) -> Start {
        Start {
            state: State {
                u: speed_m_s,
                ..State::default()
            },
            rudder_rad: 0.0,
            propeller_rps,
        }
    }
}

/// Decides when a manoeuvre is complete, looking at the track so far.
pub trait StopRule {
    /// True when the run may end.
    fn done(&mut self, track: &Track) -> bool;
}

impl<F: FnMut(&Track) -> bool> StopRule for F {
    fn done(&mut self, track: &Track) -> bool {
        self(track)
    }
}

/// One RK4 step of length `h` from `s` (whose derivative is `k1`), with the
/// rudder moving as `rudder` says and the propeller at `rps`.
#[inline]
fn rk4(model: &ShipModel, s: &State, k1: &State, rudder: &RateLimited, rps: f64, h: f64) -> State {
    let c = |t: f64| Controls {
        rudder_rad: rudder.value_after(t),
        propeller_rps: rps,
    };
    let c_half = c(0.5 * h);
    let k2 = model.derivative(&s.add_scaled(k1, 0.5 * h), &c_half);
    let k3 = model.derivative(&s.add_scaled(&k2, 0.5 * h), &c_half);
    let k4 = model.derivative(&s.add_scaled(&k3, h), &c(h));
    let w = h / 6.0;
    State {
        u: s.u + w * (k1.u + 2.0 * (k2.u + k3.u) + k4.u),
        v: s.v + w * (k1.v + 2.0 * (k2.v + k3.v) + k4.v),
        r: s.r + w * (k1.r + 2.0 * (k2.r + k3.r) + k4.r),
        x: s.x + w * (k1.x + 2.0 * (k2.x + k3.x) + k4.x),
        y: s.y + w * (k1.y + 2.0 * (k2.y + k3.y) + k4.y),
        psi: s.psi + w * (k1.psi + 2.0 * (k2.psi + k3.psi) + k4.psi),
    }
}

fn heading_reached(change_rad: f64, dpsi: f64) -> bool {
    if change_rad >= 0.0 {
        dpsi >= change_rad
    } else {
        dpsi <= change_rad
    }
}

/// Run a program from a steady initial state until the stop rule is satisfied
/// or the time limit is reached. Errors when the state diverges.
pub fn run(
    model: &ShipModel,
    start: &Start,
    program: &Program,
    settings: &Settings,
    stop: &mut dyn StopRule,
) -> Result<Track, Error> {
    let rate = model.vessel().rudder.rate_rad_s;
    let mut rudder = RateLimited {
        value: start.rudder_rad,
        order: start.rudder_rad,
        rate,
    };
    let mut rps = start.propeller_rps;
    let mut t = 0.0_f64;
    let mut state = start.state;
    let psi0 = start.state.psi;
    let mut next = 0usize;
    let dt = settings.dt_s;
    let limit = settings.time_limit_s;
    let u0 = settings.approach_speed_m_s;
    let max_speed = (3.0 * u0).max(60.0 * crate::units::KNOT_M_S * model.vessel().scale_ratio.sqrt().recip());
    let controls = |rudder: &RateLimited, rps: f64| Controls {
        rudder_rad: rudder.value,
        propeller_rps: rps,
    };
    let mut track = Track {
        samples: Vec::with_capacity(512),
        fired: Vec::new(),
        end: End::TimeLimit,
    };

    let mut deriv = model.derivative(&state, &controls(&rudder, rps));
    fire_due(
        program,
        &mut next,
        t,
        &state,
        psi0,
        dt,
        &mut rudder,
        &mut rps,
        &mut track.fired,
        0,
        false,
    );
    track.samples.push(Sample {
        t,
        state,
        deriv,
        rudder_rad: rudder.value,
        rudder_order_rad: rudder.order,
        propeller_rps: rps,
    });

    loop {
        if t >= limit - 1e-9 * dt {
            track.end = End::TimeLimit;
            break;
        }
        let mut h = dt.min(limit - t);
        let to_order = rudder.time_to_order();
        if to_order > 0.0 && to_order < h {
            h = to_order;
        }
        if let Some(o) = program.orders.get(next)
            && let Trigger::AtTime { t_s } = o.trigger
            && t_s - t < h
        {
            h = (t_s - t).max(0.0);
        }
        let mut new = rk4(model, &state, &deriv, &rudder, rps, h);
        let mut heading_event = false;
        if let Some(o) = program.orders.get(next)
            && let Trigger::HeadingChange { change_rad } = o.trigger
            && heading_reached(change_rad, new.psi - psi0)
        {
            // Locate the crossing on the Hermite interpolant of ψ and redo the step to it.
            let d_end = model.derivative(
                &new,
                &Controls {
                    rudder_rad: rudder.value_after(h),
                    propeller_rps: rps,
                },
            );
            let seg = roots::Hermite::new(state.psi - psi0, deriv.psi, new.psi - psi0, d_end.psi, h);
            if let Some(tau) = seg.crossing(change_rad) {
                h = tau;
                new = rk4(model, &state, &deriv, &rudder, rps, h);
                // One Newton correction on the RK4 solution itself, so the order fires
                // at the trigger heading to round-off rather than to the interpolation error.
                let miss = new.psi - psi0 - change_rad;
                if miss != 0.0 && new.r != 0.0 {
                    let h2 = h - miss / new.r;
                    if h2 > 0.0 && h2 <= settings.dt_s {
                        h = h2;
                        new = rk4(model, &state, &deriv, &rudder, rps, h);
                    }
                }
            }
            heading_event = true;
        }
        rudder.advance(h);
        t += h;
        if let Some(o) = program.orders.get(next)
            && let Trigger::AtTime { t_s } = o.trigger
            && (t - t_s).abs() <= 1e-9 * dt
        {
            t = t_s;
        }
        state = new;
        if !state.is_finite() {
            return Err(Error::Diverged(format!("the state became non-finite at t = {t:.2} s")));
        }
        let speed = state.speed();
        if speed > max_speed {
            return Err(Error::Diverged(format!(
                "runaway speed {speed:.2} m/s at t = {t:.2} s (approach {u0:.2} m/s)"
            )));
        }
        if state.u <= 0.05 * u0 {
            return Err(Error::Diverged(format!(
                "surge speed fell to {:.3} m/s at t = {t:.2} s; the MMG polynomial hull model is valid ahead only",
                state.u
            )));
        }
        let index = track.samples.len();
        fire_due(
            program,
            &mut next,
            t,
            &state,
            psi0,
            dt,
            &mut rudder,
            &mut rps,
            &mut track.fired,
            index,
            heading_event,
        );
        deriv = model.derivative(&state, &controls(&rudder, rps));
        track.samples.push(Sample {
            t,
            state,
            deriv,
            rudder_rad: rudder.value,
            rudder_order_rad: rudder.order,
            propeller_rps: rps,
        });
        if stop.done(&track) {
            track.end = End::Complete;
            break;
        }
    }
    Ok(track)
}

/// Fire every order whose trigger holds now; `located` says the step was cut at
/// the heading trigger of the next order, which is therefore due.
#[allow(clippy::too_many_arguments)]
fn fire_due(
    program: &Program,
    next: &mut usize,
    t: f64,
    state: &State,
    psi0: f64,
    dt: f64,
    rudder: &mut RateLimited,
    rps: &mut f64,
    fired: &mut Vec<Fired>,
    sample: usize,
    mut located: bool,
) {
    while let Some(o) = program.orders.get(*next) {
        let due = match o.trigger {
            Trigger::AtTime { t_s } => t >= t_s - 1e-9 * dt,
            Trigger::HeadingChange { change_rad } => located || heading_reached(change_rad, state.psi - psi0),
        };
        if !due {
            break;
        }
        located = false;
        match o.action {
            Action::Rudder { angle_rad } => rudder.order = angle_rad,
            Action::Propeller { rps: n } => *rps = n,
        }
        fired.push(Fired {
            order: *next,
            t,
            sample,
        });
        *next += 1;
    }
}
