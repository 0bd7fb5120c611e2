//! Heel figures of a roll-coupled ship (method notes, docs/methods.md §A1): the first, inward
//! heel after the rudder is put over, the outward dynamic peak and its time, the steady heel of
//! the turn, the heel at the heading marks; for a zig-zag the largest heel either way.
//!
//! Heel is reported positive outward in a turn (away from its centre: to port in a starboard
//! turn) and inward as a positive angle of its own, so both sides of a turn read alike.

use super::{Metrics, Side};
use crate::physics::State;
use crate::sim::track::{Component, Track};
use crate::units::to_deg;

/// Points per segment at which the Hermite interpolant is searched for a peak.
const PEAK_SEARCH_POINTS: usize = 64;

/// The largest value of `sign`·φ over the track and its time, the peak located on the
/// interpolant (the samples bracket it, the search resolves it to a 64th of a step).
fn peak(track: &Track, sign: f64) -> (f64, f64) {
    let n = track.samples.len();
    let (mut best, mut t_best) = (sign * track.samples[0].state.phi, track.samples[0].t);
    for i in 0..n.saturating_sub(1) {
        let seg = track.segment(i, Component::Phi);
        let h = track.samples[i + 1].t - track.samples[i].t;
        for k in 0..=PEAK_SEARCH_POINTS {
            let tau = h * k as f64 / PEAK_SEARCH_POINTS as f64;
            let v = sign * seg.value(tau);
            if v > best {
                best = v;
                t_best = track.samples[i].t + tau;
            }
        }
    }
    (best, t_best)
}

/// The turning circle's heel figures. `marks` are the states at the heading marks (90°,
/// 180°, 360°), `steady` the equilibrium turn (its φ is the steady heel).
pub fn turning(
    m: &mut Metrics,
    track: &Track,
    side: Side,
    marks: [Option<State>; 3],
    steady: Option<State>,
    why: &dyn Fn(&str) -> String,
) {
    // Outward is against the turn: φ < 0 in a starboard turn.
    let outward = -side.sign();
    let (inward_deg, inward_t) = peak(track, -outward);
    m.set("largest_inward_heel_deg", to_deg(inward_deg.max(0.0)));
    m.set("largest_inward_heel_time_s", inward_t);
    let (out_deg, out_t) = peak(track, outward);
    m.set("largest_outward_heel_deg", to_deg(out_deg.max(0.0)));
    m.set("largest_outward_heel_time_s", out_t);
    for ((name, deg), s) in [
        ("heel_at_90_deg", "90"),
        ("heel_at_180_deg", "180"),
        ("heel_at_360_deg", "360"),
    ]
    .into_iter()
    .zip(marks)
    {
        match s {
            Some(s) => m.set(name, to_deg(outward * s.phi)),
            None => m.undetermined(name, why(deg)),
        }
    }
    match steady {
        Some(s) => m.set("steady_heel_deg", to_deg(outward * s.phi)),
        None => m.undetermined("steady_heel_deg", why("steady")),
    }
}

/// The zig-zag's largest heel either way and its time.
pub fn zigzag(m: &mut Metrics, track: &Track) {
    let (port_deg, port_t) = peak(track, -1.0);
    let (stbd_deg, stbd_t) = peak(track, 1.0);
    let (deg, t) = if port_deg >= stbd_deg {
        (port_deg, port_t)
    } else {
        (stbd_deg, stbd_t)
    };
    m.set("largest_heel_deg", to_deg(deg));
    m.set("largest_heel_time_s", t);
}
