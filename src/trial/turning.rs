//! Turning circle (MSC.137(76) §5.3.1; MSC/Circ.1053; ITTC 7.5-04-02-01).
//!
//! Program: rudder to δ on the chosen side at t = 0, held. The run ends once the
//! heading has changed 360° and the turn has settled: shown to settle onto a linearly
//! stable equilibrium turn ([`Attraction`], a planar ship in still air), or the
//! nondimensional yaw and surge accelerations |ṙ|·L²/U² and |u̇|·L/U² both below
//! [`SETTLED_ACCELERATION`](super::settle::SETTLED_ACCELERATION) for one L/U of time
//! ([`Settle`]); the steady figures are then those of the exact equilibrium turn (see
//! [`measure`]). Figures are of the midship
//! point, in the frame of the original heading, from the position at the order.

use super::Manoeuvre;
use super::load::{LoadCx, not_engine, not_script, not_spin, reject, within_max, zigzag_only};
use super::schema::{SideSpec, TrialKindName};
use super::settle::{Attraction, Settle, steady_state, steady_state_shown};
use super::{Metrics, Side};
use crate::physics::{ShipModel, State};
use crate::sim::program::{Action, Program, Trigger};
use crate::sim::track::{Component, End, Track};
use crate::units::{KNOT_M_S, to_deg};
use crate::vessel::Bound::{None as Free, Open};
use std::f64::consts::PI;

/// Default time limit as a multiple of L/U (the KVLCC2 needs about 20 L/U for
/// 360° and about 35 L/U to settle; slow-turning ships get twice that).
pub const DEFAULT_TIME_LIMIT_L_OVER_U: f64 = 80.0;

/// The program: rudder to `rudder_rad` to the given side at t = 0.
pub fn plan(rudder_rad: f64, side: Side) -> Program {
    Program::new().then(
        Trigger::AtTime { t_s: 0.0 },
        Action::Rudder {
            angle_rad: side.sign() * rudder_rad,
        },
    )
}

/// The stop rule: 360° of heading change, then settled: shown to settle by
/// [`Attraction`] (a planar ship in still air), or settled for one L/U by [`Settle`],
/// whichever comes first.
pub struct StopRule<'a> {
    side: Side,
    settle: Settle,
    attraction: Option<Attraction<'a>>,
}

impl<'a> StopRule<'a> {
    /// The rule for a turn of `model` to `side` from an approach at `speed0_m_s`.
    pub fn new(model: &'a ShipModel, side: Side, speed0_m_s: f64) -> StopRule<'a> {
        let length_m = model.length_m();
        StopRule {
            side,
            settle: Settle::new(length_m, length_m / speed0_m_s),
            attraction: Attraction::new(model),
        }
    }

    /// The equilibrium turn [`Attraction`] showed the run settling onto, when that rule ended
    /// it: kept in the track, where [`measure`] takes it as the steady turn (no second Newton).
    pub fn equilibrium(&self) -> Option<State> {
        self.attraction.as_ref().and_then(Attraction::equilibrium)
    }
}

impl crate::sim::StopRule for StopRule<'_> {
    fn done(&mut self, track: &Track) -> bool {
        let s = track.last();
        let psi0 = track.samples[0].state.psi;
        if self.side.sign() * (s.state.psi - psi0) < 2.0 * PI {
            return false;
        }
        // Both rules see every sample from 360° on, so that either can end the run.
        let shown = self.attraction.as_mut().and_then(|a| a.update(s));
        if shown.is_none() {
            self.attraction = None;
        }
        self.settle.update(s) || shown == Some(true)
    }
}

/// Position of the midship point relative to the start, in the original-heading
/// frame: (ξ along the original heading, η to starboard of it).
pub fn original_frame(start: &State, s: &State) -> (f64, f64) {
    frame_of(start, start.psi.sin_cos(), s.x, s.y)
}

/// [`original_frame`] of the position (`x`, `y`), with the sine and cosine of the approach
/// heading given (taken once for many points).
pub fn frame_of(start: &State, (sp, cp): (f64, f64), x: f64, y: f64) -> (f64, f64) {
    let dx = x - start.x;
    let dy = y - start.y;
    (dx * cp + dy * sp, -dx * sp + dy * cp)
}

/// The largest heading change \[rad\] of a track to the side of `sign` (±1).
pub(crate) fn largest_heading_change(track: &Track, sign: f64) -> f64 {
    let psi0 = track.samples[0].state.psi;
    track
        .samples
        .iter()
        .map(|s| sign * (s.state.psi - psi0))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Why a heading-change figure is undetermined.
pub(crate) fn never_reached(deg: f64, time_limit_s: f64, reached_rad: f64) -> String {
    format!(
        "heading change never reached {deg}° within the time limit of {time_limit_s:.1} s (largest change {:.1}°)",
        to_deg(reached_rad)
    )
}

/// Measure the turning-circle figures from a track. The steady figures are
/// those of the exact equilibrium turn at the final controls, found by Newton's
/// method from the settled end of the track (so they do not depend on the
/// instant the settling rule fired), or the track's `equilibrium` when the stop
/// rule found it there (the same root, Newton's converged answer at the same
/// controls, taken as it is); the simulated approach to it is the evidence that
/// the turn does settle.
pub fn measure(track: &Track, side: Side, model: &ShipModel, time_limit_s: f64) -> Metrics {
    let length_m = model.length_m();
    let mut m = Metrics::new();
    let start = track.samples[0].state;
    let u0 = start.speed();
    let sign = side.sign();
    let l = length_m;
    let reached = largest_heading_change(track, sign);
    let why = |deg: f64| never_reached(deg, time_limit_s, reached);
    let at = |deg: f64| -> Option<(f64, State)> {
        let (i, tau) = track.first_crossing(0, Component::Psi, sign, sign * start.psi + deg.to_radians())?;
        Some((track.samples[i].t + tau, track.state_at(i, tau)))
    };
    let c90 = at(90.0);
    let c180 = at(180.0);
    let c270 = at(270.0);
    let c360 = at(360.0);
    match c90 {
        Some((t, s)) => {
            let (xi, eta) = original_frame(&start, &s);
            m.set("advance_m", xi);
            m.set("advance_L", xi / l);
            m.set("transfer_m", eta.abs());
            m.set("transfer_L", eta.abs() / l);
            m.set("time_to_90_s", t);
        }
        None => {
            for k in ["advance_m", "advance_L", "transfer_m", "transfer_L", "time_to_90_s"] {
                m.undetermined(k, why(90.0));
            }
        }
    }
    match c180 {
        Some((t, s)) => {
            let (_, eta) = original_frame(&start, &s);
            m.set("tactical_diameter_m", eta.abs());
            m.set("tactical_diameter_L", eta.abs() / l);
            m.set("time_to_180_s", t);
        }
        None => {
            for k in ["tactical_diameter_m", "tactical_diameter_L", "time_to_180_s"] {
                m.undetermined(k, why(180.0));
            }
        }
    }
    match &c270 {
        Some((t, _)) => m.set("time_to_270_s", *t),
        None => m.undetermined("time_to_270_s", why(270.0)),
    }
    match &c360 {
        Some((t, _)) => m.set("time_to_360_s", *t),
        None => m.undetermined("time_to_360_s", why(360.0)),
    }
    for (name, c, deg) in [
        ("speed_at_90_kn", &c90, 90.0),
        ("speed_at_180_kn", &c180, 180.0),
        ("speed_at_270_kn", &c270, 270.0),
        ("speed_at_360_kn", &c360, 360.0),
    ] {
        match c {
            Some((_, s)) => m.set(name, s.speed() / KNOT_M_S),
            None => m.undetermined(name, why(deg)),
        }
    }
    let steady_names = [
        "steady_turning_diameter_m",
        "steady_turning_diameter_L",
        "speed_ratio",
        "steady_speed_kn",
        "steady_drift_deg",
        "steady_yaw_rate_deg_s",
    ];
    // The equilibrium the stop rule showed the turn settling onto is taken as found (it is
    // Newton's converged answer at the last sample's controls); otherwise Newton from the end.
    let mut steady = (track.end == End::Complete).then(|| match track.equilibrium {
        Some(eq) => steady_state_shown(model, track.last(), eq),
        None => steady_state(model, track.last()),
    });
    if steady.is_none()
        && reached >= 2.0 * PI
        && model.rolls()
        && let Some((eq, amplitude)) = super::settle::steady_of_rolling(model, track)
    {
        // Steady but for a small roll oscillation the settling rule cannot see through.
        steady = Some(eq);
        m.set("residual_roll_amplitude_deg", to_deg(amplitude));
    }
    if let Some(s) = steady {
        let u = s.speed();
        let d = 2.0 * u / s.r.abs();
        m.set("steady_turning_diameter_m", d);
        m.set("steady_turning_diameter_L", d / l);
        m.set("speed_ratio", u / u0);
        m.set("steady_speed_kn", u / KNOT_M_S);
        // Drift and yaw rate signed by the turn: positive in a turn to either side.
        m.set("steady_drift_deg", sign * to_deg(s.drift()));
        m.set("steady_yaw_rate_deg_s", sign * to_deg(s.r));
    } else {
        let reason = if reached < 2.0 * PI {
            why(360.0)
        } else {
            format!("the turn had not settled within the time limit of {time_limit_s:.1} s")
        };
        for k in steady_names {
            m.undetermined(k, reason.clone());
        }
    }
    if model.rolls() {
        let why = |what: &str| match what.parse::<f64>() {
            Ok(deg) => why(deg),
            Err(_) if reached < 2.0 * PI => why(360.0),
            Err(_) => format!("the turn had not settled within the time limit of {time_limit_s:.1} s"),
        };
        let state = |c: &Option<(f64, State)>| c.as_ref().map(|(_, s)| *s);
        super::heel::turning(
            &mut m,
            track,
            side,
            [state(&c90), state(&c180), state(&c360)],
            steady,
            &why,
        );
    }
    m
}

/// Run a turning circle (MMG regime).
pub fn execute(c: &super::context::Context) -> Result<super::context::Outcome, crate::error::Error> {
    let super::Manoeuvre::Turning { rudder_rad } = c.spec.manoeuvre else {
        unreachable!("dispatched by kind")
    };
    let program = plan(rudder_rad, c.spec.side);
    let set = c.settings(DEFAULT_TIME_LIMIT_L_OVER_U);
    let mut stop = StopRule::new(c.model, c.spec.side, c.approach_speed_m_s);
    let mut track = c.run_or_reflect(&program, &set, &mut stop)?;
    if c.mirror.is_none() {
        track.equilibrium = stop.equilibrium();
    }
    let metrics = measure(&track, c.spec.side, c.model, set.time_limit_s);
    Ok(super::context::Outcome::new(set.time_limit_s, metrics, track, false))
}

/// Load a `kind = "turning"` table: the rudder angle (default 35° or the hard-over angle).
pub(super) fn load(cx: &mut LoadCx) -> Option<(Manoeuvre, SideSpec)> {
    load_like(cx, TrialKindName::Turning)
}

/// Load a turning circle, a pull-out or a spiral: the kinds that start from one held rudder angle.
pub(super) fn load_like(cx: &mut LoadCx, kind: TrialKindName) -> Option<(Manoeuvre, SideSpec)> {
    not_script(cx);
    not_engine(cx);
    not_spin(cx);
    let (k, t) = (cx.k, cx.t);
    let what = match kind {
        TrialKindName::Turning => "a turning circle",
        TrialKindName::PullOut => "a pull-out",
        _ => "a spiral",
    };
    reject(cx.c, k, what, &zigzag_only(t));
    if kind != TrialKindName::Turning && t.time_limit_s.is_some() {
        cx.c.error(
            &format!("{k}.time_limit_s"),
            format!(
                "{what} holds each phase until it settles (at most a fixed multiple of L/U); remove `time_limit_s`"
            ),
        );
    }
    if kind == TrialKindName::Spiral && t.rudder_deg.is_some() {
        cx.c.error(
            &format!("{k}.rudder_deg"),
            "a spiral always starts from the rudder's max_deg; remove `rudder_deg`",
        );
        return None;
    }
    let deg = t.rudder_deg.unwrap_or(35f64.min(cx.max_deg));
    if !cx.c.range(format_args!("{k}.rudder_deg"), deg, Open(0.0), Free, "deg") || !within_max(cx, deg) {
        return None;
    }
    let rudder_rad = deg.to_radians();
    let m = match kind {
        TrialKindName::Turning => Manoeuvre::Turning { rudder_rad },
        TrialKindName::PullOut => Manoeuvre::PullOut { rudder_rad },
        _ => Manoeuvre::Spiral {
            rudder_rad: cx.max_deg.to_radians(),
        },
    };
    Some((m, SideSpec::Both))
}
