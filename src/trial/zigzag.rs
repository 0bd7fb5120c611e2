//! Zig-zag δ/ψc (MSC.137(76) §5.3.3, §5.3.2; MSC/Circ.1053; ITTC 7.5-04-02-01).
//!
//! Program: first execute, rudder δ to the first side at t = 0; when the heading
//! change reaches ψc to that side, rudder δ to the other side (second execute);
//! when it passes ψc to the other side, reverse again (third execute); and so on
//! for `executes` executes in all. Executes are located inside the step. The run
//! ends at the heading extremum (yaw rate through zero) after the last execute when a
//! figure is measured there (an overshoot, after the 2nd to 4th execute) or the ship
//! rolls (its largest heel may come after the last reversal); otherwise (the fifth
//! execute on, of a planar ship) at the last execute itself, whose time is the last
//! figure (see [`ends_at_extremum`]).

use super::Manoeuvre;
use super::load::{LoadCx, not_engine, not_script, not_spin, within_max};
use super::schema::SideSpec;
use super::{Metrics, Side};
use crate::sim::program::{Action, Program, Trigger};
use crate::sim::track::{Component, Track};
use crate::units::to_deg;
use crate::vessel::Bound::{None as Free, Open};

/// Default number of executes: the first, and four reversals, so that the first,
/// second and third overshoots and the period (second to fourth execute) are measured.
pub const DEFAULT_EXECUTES: u32 = 5;

/// Default time limit as a multiple of L/U.
pub const DEFAULT_TIME_LIMIT_L_OVER_U: f64 = 80.0;

/// Heading change at which the initial turning distance is measured (§5.3.2).
pub const INITIAL_TURNING_DEG: f64 = 10.0;

/// The program of a δ/ψc zig-zag starting to `side`.
pub fn plan(rudder_rad: f64, check_rad: f64, side: Side, executes: u32) -> Program {
    let s = side.sign();
    let mut p = Program::new().then(
        Trigger::AtTime { t_s: 0.0 },
        Action::Rudder {
            angle_rad: s * rudder_rad,
        },
    );
    for k in 1..executes {
        // Execute k + 1 fires at ψc on the side the rudder was last put to.
        let dir = if k % 2 == 1 { s } else { -s };
        p = p.then(
            Trigger::HeadingChange {
                change_rad: dir * check_rad,
            },
            Action::Rudder {
                angle_rad: -dir * rudder_rad,
            },
        );
    }
    p
}

/// The executes a standard zig-zag of check angle `check_rad` needs for its judged figures
/// (MSC.137(76) §5.3.2–5.3.3): three for the 10°/10° (its second overshoot follows the third
/// execute), two for the 20°/20° and any other (its first overshoot follows the second; the
/// initial turning distance comes before it).
pub fn judged_executes(check_rad: f64) -> u32 {
    if (check_rad.to_degrees() - 10.0).abs() < 1e-6 {
        3
    } else {
        2
    }
}

/// Whether a zig-zag of `executes` executes runs on to the heading extremum after its last
/// execute: when an overshoot is measured there (the last execute is the 2nd, 3rd or 4th) or
/// the ship rolls ([`super::heel::zigzag`] reads the largest heel from the whole track, and the
/// last reversal swings the heel). Past the fourth execute nothing is measured after the last
/// one, so a planar ship's run ends at it (the figures are the same; the track is shorter).
pub fn ends_at_extremum(executes: u32, rolls: bool) -> bool {
    rolls || executes as usize <= OVERSHOOT.len() + 1
}

/// The stop rule: the yaw rate has passed through zero after the last execute, or (when not
/// `at_extremum`, see [`ends_at_extremum`]) the last execute has fired.
pub fn stop_rule(executes: u32, at_extremum: bool) -> impl FnMut(&Track) -> bool {
    move |track: &Track| {
        if track.fired.len() < executes as usize {
            return false;
        }
        if !at_extremum {
            return true;
        }
        let f = track.fired[executes as usize - 1];
        let r_fire = track.samples[f.sample].state.r;
        r_fire * track.last().state.r <= 0.0 && track.samples.len() > f.sample + 1
    }
}

const OVERSHOOT: [&str; 3] = ["first_overshoot_deg", "second_overshoot_deg", "third_overshoot_deg"];
const OVERSHOOT_T: [&str; 3] = [
    "first_overshoot_time_s",
    "second_overshoot_time_s",
    "third_overshoot_time_s",
];
const EXECUTE_T: [&str; 4] = ["execute_2_s", "execute_3_s", "execute_4_s", "execute_5_s"];

/// Measure the zig-zag figures from a track.
pub fn measure(track: &Track, side: Side, check_rad: f64, executes: u32, length_m: f64, time_limit_s: f64) -> Metrics {
    let mut m = Metrics::new();
    let s = side.sign();
    let psi0 = track.samples[0].state.psi;
    let psi_c = to_deg(check_rad);
    let limit = format!("within the time limit of {time_limit_s:.1} s");
    let fired = &track.fired;
    let exec_t = |k: usize| fired.get(k).map(|f| f.t);

    // Initial turning: path length to Δψ = 10° towards the first side.
    match track.first_crossing(0, Component::Psi, s, s * psi0 + INITIAL_TURNING_DEG.to_radians()) {
        Some((i, tau)) => {
            let d = track.path_length(0, i, tau);
            m.set("initial_turning_distance_m", d);
            m.set("initial_turning_distance_L", d / length_m);
        }
        None => {
            let why = format!("heading change never reached {INITIAL_TURNING_DEG}° {limit}");
            m.undetermined("initial_turning_distance_m", why.clone());
            m.undetermined("initial_turning_distance_L", why);
        }
    }
    match exec_t(1) {
        Some(t) => m.set("initial_turning_time_s", t),
        None => m.undetermined(
            "initial_turning_time_s",
            format!("heading change never reached ψc = {psi_c}° {limit}"),
        ),
    }

    // Overshoots: the heading extremum after executes 2, 3, 4.
    for (k, name) in OVERSHOOT.iter().enumerate() {
        let exec = k + 1;
        if exec >= executes as usize {
            break;
        }
        let dir = if k % 2 == 0 { s } else { -s };
        let result = fired.get(exec).ok_or_else(|| {
            format!(
                "the {} execute was not reached {limit}",
                ["second", "third", "fourth"][k]
            )
        });
        let extremum = result.and_then(|f| {
            // The yaw rate has the sign `dir` at the execute and passes through zero at the extremum.
            track
                .first_crossing(f.sample, Component::R, -dir, 0.0)
                .map(|(i, tau)| (track.samples[i].t + tau, track.state_at(i, tau).psi, f.t))
                .ok_or_else(|| {
                    format!(
                        "no heading extremum after the {} execute {limit}",
                        ["second", "third", "fourth"][k]
                    )
                })
        });
        match extremum {
            Ok((t, psi, t_exec)) => {
                m.set(name, dir * to_deg(psi - psi0) - psi_c);
                m.set(OVERSHOOT_T[k], t);
                if k == 0 {
                    m.set("time_to_check_yaw_s", t - t_exec);
                }
            }
            Err(why) => {
                m.undetermined(name, why.clone());
                m.undetermined(OVERSHOOT_T[k], why.clone());
                if k == 0 {
                    m.undetermined("time_to_check_yaw_s", why);
                }
            }
        }
    }
    if executes >= 4 {
        match (exec_t(1), exec_t(3)) {
            (Some(a), Some(b)) => m.set("period_s", b - a),
            _ => m.undetermined("period_s", format!("the fourth execute was not reached {limit}")),
        }
    }
    for (k, name) in EXECUTE_T.iter().enumerate() {
        let exec = k + 1;
        if exec >= executes as usize {
            break;
        }
        match exec_t(exec) {
            Some(t) => m.set(name, t),
            None => m.undetermined(name, format!("execute {} was not reached {limit}", exec + 1)),
        }
    }
    m
}

/// Run a zig-zag (MMG regime).
pub fn execute(c: &super::context::Context) -> Result<super::context::Outcome, crate::error::Error> {
    let super::Manoeuvre::Zigzag {
        rudder_rad,
        check_rad,
        executes,
    } = c.spec.manoeuvre
    else {
        unreachable!("dispatched by kind")
    };
    let program = plan(rudder_rad, check_rad, c.spec.side, executes);
    let set = c.settings(DEFAULT_TIME_LIMIT_L_OVER_U);
    let mut stop = stop_rule(executes, ends_at_extremum(executes, c.model.rolls()));
    let track = c.run_or_reflect(&program, &set, &mut stop)?;
    let mut metrics = measure(&track, c.spec.side, check_rad, executes, c.length_m, set.time_limit_s);
    if c.model.rolls() {
        super::heel::zigzag(&mut metrics, &track);
    }
    Ok(super::context::Outcome::new(set.time_limit_s, metrics, track, false))
}

/// Load a `kind = "zigzag"` table: rudder and check angles (both required) and the executes.
pub(super) fn load(cx: &mut LoadCx) -> Option<(Manoeuvre, SideSpec)> {
    not_script(cx);
    not_engine(cx);
    not_spin(cx);
    let (k, t) = (cx.k, cx.t);
    let (Some(deg), Some(check)) = (t.rudder_deg, t.check_deg) else {
        for (field, given) in [
            ("rudder_deg", t.rudder_deg.is_some()),
            ("check_deg", t.check_deg.is_some()),
        ] {
            if !given {
                cx.c.error(k, format!("expected `{field}` for a zig-zag, found none"));
            }
        }
        return None;
    };
    let ok_r = cx.c.range(format_args!("{k}.rudder_deg"), deg, Open(0.0), Free, "deg") && within_max(cx, deg);
    let ok_c =
        cx.c.range(format_args!("{k}.check_deg"), check, Open(0.0), Open(180.0), "deg");
    let executes = t.executes.unwrap_or(DEFAULT_EXECUTES as i64);
    let ok_e = if (2..=20).contains(&executes) {
        true
    } else {
        cx.c.error(
            &format!("{k}.executes"),
            format!("expected an integer ≥ 2 and ≤ 20 (the first execute included), found {executes}"),
        );
        false
    };
    if !(ok_r && ok_c && ok_e) {
        return None;
    }
    Some((
        Manoeuvre::Zigzag {
            rudder_rad: deg.to_radians(),
            check_rad: check.to_radians(),
            executes: executes as u32,
        },
        SideSpec::Both,
    ))
}
