//! Full-astern stopping test, the crash stop (MSC.137(76) §5.3.4; MSC/Circ.1053;
//! ITTC 7.5-04-02-01).
//!
//! From the steady approach, full astern is ordered at t = 0 (the engine ramps
//! to it in the vessel's reversal time) with the rudder held amidships or at a
//! given angle. The run uses the low-speed regime (cross-flow hull, four-
//! quadrant propeller, reversed-race rudder inflow, propeller lateral force) and
//! ends when the ship stops in the water: the surge speed u crosses zero,
//! located inside the step on the Hermite interpolant of u.

use super::Metrics;
use super::turning::original_frame;
use crate::sim::program::{Action, Program, Trigger};
use crate::sim::track::{Component, Track};
use crate::units::to_deg;

/// Default time limit as a multiple of L/U.
pub const DEFAULT_TIME_LIMIT_L_OVER_U: f64 = 300.0;

/// The program: at t = 0, rudder to `rudder_rad` (signed) and the engine to `astern_rps`.
pub fn plan(astern_rps: f64, rudder_rad: f64) -> Program {
    Program::new()
        .then(Trigger::AtTime { t_s: 0.0 }, Action::Engine { rps: astern_rps })
        .then(Trigger::AtTime { t_s: 0.0 }, Action::Rudder { angle_rad: rudder_rad })
}

/// The stop rule: the surge speed has reached zero.
pub fn stop_rule() -> impl FnMut(&Track) -> bool {
    |track: &Track| track.last().state.u <= 0.0
}

/// Measure the stopping figures from a track.
pub fn measure(track: &Track, length_m: f64, time_limit_s: f64) -> Metrics {
    let mut m = Metrics::new();
    let l = length_m;
    let start = track.samples[0].state;
    let names = [
        "track_reach_m",
        "track_reach_L",
        "head_reach_m",
        "head_reach_L",
        "lateral_deviation_m",
        "lateral_deviation_L",
        "max_lateral_deviation_m",
        "max_lateral_deviation_L",
        "time_to_stop_s",
        "heading_change_deg",
    ];
    let Some((i, tau)) = track.first_crossing(0, Component::U, -1.0, 0.0) else {
        let u_end = track.last().state.u;
        let why = format!(
            "the ship did not stop within the time limit of {time_limit_s:.1} s (surge speed still {u_end:.3} m/s)"
        );
        for k in names {
            m.undetermined(k, why.clone());
        }
        return m;
    };
    let t_stop = track.samples[i].t + tau;
    let s = track.state_at(i, tau);
    let reach = track.path_length(0, i, tau);
    let (xi, eta) = original_frame(&start, &s);
    let max_eta = track.samples[..=i]
        .iter()
        .map(|x| original_frame(&start, &x.state).1.abs())
        .fold(eta.abs(), f64::max);
    m.set("track_reach_m", reach);
    m.set("track_reach_L", reach / l);
    m.set("head_reach_m", xi);
    m.set("head_reach_L", xi / l);
    m.set("lateral_deviation_m", eta.abs());
    m.set("lateral_deviation_L", eta.abs() / l);
    m.set("max_lateral_deviation_m", max_eta);
    m.set("max_lateral_deviation_L", max_eta / l);
    m.set("time_to_stop_s", t_stop);
    // Positive: the head has gone to starboard.
    m.set("heading_change_deg", to_deg(s.psi - start.psi));
    m.set("lateral_offset_to_starboard_L", eta / l);
    m
}
