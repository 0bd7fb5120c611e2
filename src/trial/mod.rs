//! Trial scripts: the file format, validation, and one module per manoeuvre
//! with its `plan` (a [`Program`](crate::sim::program::Program) and a stop rule)
//! and its `measure` (trial figures from the track, as IMO/ITTC define them).

pub mod context;
pub mod crash_stop;
pub mod heel;
pub mod metrics;
pub mod poster;
pub mod pullout;
pub mod schema;
pub mod script;
pub mod settle;
pub mod spin;
pub mod spiral;
pub mod turning;
pub mod zigzag;

use crate::error::Error;
use crate::input::Source;
use crate::units::KNOT_M_S;
use crate::vessel::Bound::{Closed, None as Free, Open};
use crate::vessel::{Checker, Vessel};
use schema::{SideSpec, TrialFileRaw, TrialKindName};
use serde::Serialize;
use std::path::{Path, PathBuf};

pub use metrics::Metrics;

/// The side to which the rudder is first put.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// To port (ψ decreasing).
    Port,
    /// To starboard (ψ increasing).
    Starboard,
}

impl Side {
    /// +1 for starboard, −1 for port.
    pub fn sign(self) -> f64 {
        match self {
            Side::Port => -1.0,
            Side::Starboard => 1.0,
        }
    }

    /// `"port"` or `"starboard"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Port => "port",
            Side::Starboard => "starboard",
        }
    }
}

/// A standard manoeuvre with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Manoeuvre {
    /// Turning circle with the rudder held at `rudder_rad`.
    Turning {
        /// Rudder angle \[rad\], positive.
        rudder_rad: f64,
    },
    /// Zig-zag δ/ψc.
    Zigzag {
        /// Rudder angle δ \[rad\], positive.
        rudder_rad: f64,
        /// Check angle ψc \[rad\], positive.
        check_rad: f64,
        /// Number of executes, the first included (≥ 2).
        executes: u32,
    },
    /// Direct spiral from hard over on the first side to the other and back (advisory).
    Spiral {
        /// Hard-over angle \[rad\].
        rudder_rad: f64,
    },
    /// Pull-out from a steady turn at `rudder_rad` (advisory).
    PullOut {
        /// Rudder angle of the steady turn \[rad\].
        rudder_rad: f64,
    },
    /// Full-astern stopping test with the rudder held at `rudder_rad` (0: amidships).
    CrashStop {
        /// Rudder angle held during the stop \[rad\], ≥ 0 (to the trial's side).
        rudder_rad: f64,
    },
    /// Stopping from a given speed with a telegraph order (A.601 booklet):
    /// `stop` is coasting with the engine stopped; astern orders stop the ship.
    Stopping {
        /// The order given at t = 0.
        order: crate::vessel::Telegraph,
        /// Approach speed of this run \[m/s\].
        approach_speed_m_s: f64,
    },
    /// Acceleration from rest to a telegraph order ahead (A.601 booklet).
    Acceleration {
        /// The order given at t = 0.
        order: crate::vessel::Telegraph,
    },
    /// A custom order script (Williamson turn, man-overboard, any sequence of orders);
    /// the orders are in the [`TrialSpec`]'s `script`.
    Script,
    /// Spin on the spot of a twin screw from rest: the outer engine ahead, the inner astern.
    Spin {
        /// Order of the engine going ahead.
        ahead: crate::vessel::Telegraph,
        /// Order of the engine going astern.
        astern: crate::vessel::Telegraph,
    },
}

impl Manoeuvre {
    /// The `kind` string of the trial file.
    pub fn kind(&self) -> &'static str {
        match self {
            Manoeuvre::Turning { .. } => "turning",
            Manoeuvre::Zigzag { .. } => "zigzag",
            Manoeuvre::Spiral { .. } => "spiral",
            Manoeuvre::PullOut { .. } => "pull-out",
            Manoeuvre::CrashStop { .. } => "crash-stop",
            Manoeuvre::Stopping { .. } => "stopping",
            Manoeuvre::Acceleration { .. } => "acceleration",
            Manoeuvre::Spin { .. } => "spin",
            Manoeuvre::Script => "script",
        }
    }

    /// The rudder angle \[rad\].
    pub fn rudder_rad(&self) -> f64 {
        match *self {
            Manoeuvre::Turning { rudder_rad }
            | Manoeuvre::Zigzag { rudder_rad, .. }
            | Manoeuvre::Spiral { rudder_rad }
            | Manoeuvre::PullOut { rudder_rad }
            | Manoeuvre::CrashStop { rudder_rad } => rudder_rad,
            Manoeuvre::Stopping { .. }
            | Manoeuvre::Acceleration { .. }
            | Manoeuvre::Spin { .. }
            | Manoeuvre::Script => 0.0,
        }
    }

    /// The default name of a trial of this manoeuvre, without the side:
    /// `turning-35`, `zigzag-10-10`.
    pub fn base_name(&self) -> String {
        match *self {
            Manoeuvre::Turning { rudder_rad } => format!("turning-{}", fmt_deg(rudder_rad.to_degrees())),
            Manoeuvre::Spiral { .. } => "spiral".to_string(),
            Manoeuvre::CrashStop { rudder_rad: 0.0 } => "crash-stop".to_string(),
            Manoeuvre::Acceleration { order } => format!("acceleration-{}", order.name().replace('_', "-")),
            Manoeuvre::Script => "script".to_string(),
            Manoeuvre::Spin { ahead, astern } => format!(
                "spin-{}-{}",
                ahead.name().replace('_', "-"),
                astern.name().replace('_', "-")
            ),
            Manoeuvre::Stopping {
                order,
                approach_speed_m_s,
            } => format!(
                "stopping-{}-{}kn",
                order.name().replace('_', "-"),
                fmt_deg((crate::units::to_kn(approach_speed_m_s) * 100.0).round() / 100.0)
            ),
            Manoeuvre::CrashStop { rudder_rad } => format!("crash-stop-rudder-{}", fmt_deg(rudder_rad.to_degrees())),
            Manoeuvre::PullOut { rudder_rad } => format!("pull-out-{}", fmt_deg(rudder_rad.to_degrees())),
            Manoeuvre::Zigzag {
                rudder_rad, check_rad, ..
            } => format!(
                "zigzag-{}-{}",
                fmt_deg(rudder_rad.to_degrees()),
                fmt_deg(check_rad.to_degrees())
            ),
        }
    }
}

/// One trial to run on one side.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialSpec {
    /// Stable name, such as `turning-35-starboard`.
    pub name: String,
    /// What to do.
    pub manoeuvre: Manoeuvre,
    /// First rudder side.
    pub side: Side,
    /// Explicit time limit \[s\]; `None` takes the manoeuvre's default multiple of L/U.
    pub time_limit_s: Option<f64>,
    /// The orders of a [`Manoeuvre::Script`] (`None` for the standard kinds).
    pub script: Option<std::sync::Arc<script::Script>>,
}

/// Conditions of a trial file.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Conditions {
    /// Approach speed \[m/s\]; `None` takes the vessel's test speed.
    pub approach_speed_m_s: Option<f64>,
    /// Propeller revolutions \[1/s\]; `None` solves the self-propulsion point.
    pub propeller_rps: Option<f64>,
    /// Wind and current.
    pub environment: crate::physics::environment::Environment,
}

/// A validated trial file with its vessel.
#[derive(Debug, Clone)]
pub struct TrialFile {
    /// The trial file as shown to the user.
    pub file: String,
    /// The vessel file path, resolved against the trial file's folder.
    pub vessel_path: PathBuf,
    /// The vessel.
    pub vessel: Vessel,
    /// Conditions.
    pub conditions: Conditions,
    /// Trials, one per side.
    pub trials: Vec<TrialSpec>,
}

/// The telegraph order named by a trial's `engine` key (or `default`), one of `allowed`.
fn telegraph_order(
    c: &mut Checker,
    field: &str,
    given: Option<&str>,
    default: crate::vessel::Telegraph,
    allowed: &[crate::vessel::Telegraph],
) -> Option<crate::vessel::Telegraph> {
    let name = given.unwrap_or(default.name());
    if let Some(o) = allowed.iter().find(|o| o.name() == name) {
        return Some(*o);
    }
    let names: Vec<&str> = allowed.iter().map(|o| o.name()).collect();
    let hint = crate::input::suggest(name, &names)
        .map(|s| format!("; did you mean `{s}`?"))
        .unwrap_or_default();
    let list: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    c.error(
        field,
        format!("expected one of {}, found `{name}`{hint}", list.join(", ")),
    );
    None
}

/// Whether the vessel's engine has the order a trial needs; an error names what is missing.
fn engine_has(c: &mut Checker, k: &str, vessel: &Vessel, order: crate::vessel::Telegraph, what: &str) -> bool {
    match &vessel.engine {
        None => {
            c.error(
                k,
                format!(
                    "{what} needs an [engine] in the vessel file {}, found none",
                    vessel.file
                ),
            );
            false
        }
        Some(e) if e.rps(order, 1.0).is_none() => {
            let astern = if order.name().ends_with("astern") {
                " (no astern capability?)"
            } else {
                ""
            };
            c.error(
                &format!("{k}.engine"),
                format!("the engine of {} has no `{}` order{astern}", vessel.file, order.name()),
            );
            false
        }
        Some(_) => true,
    }
}

/// Validate a script trial's orders.
fn script(c: &mut Checker, k: &str, t: &schema::TrialRaw, vessel: &Vessel) -> Option<script::Script> {
    use crate::vessel::Telegraph;
    let all = [
        Telegraph::FullAhead,
        Telegraph::HalfAhead,
        Telegraph::SlowAhead,
        Telegraph::Stop,
        Telegraph::SlowAstern,
        Telegraph::HalfAstern,
        Telegraph::FullAstern,
    ];
    let Some(duration) = t.duration_s else {
        c.error(
            k,
            "expected `duration_s` (the length of the run) for a script, found none",
        );
        return None;
    };
    let ok_d = c.range(&format!("{k}.duration_s"), duration, Open(0.0), Closed(1e6), "s");
    let end = t.end_heading_change_deg.and_then(|e| {
        let ok = c.range(
            &format!("{k}.end_heading_change_deg"),
            e,
            Closed(-3600.0),
            Closed(3600.0),
            "deg",
        );
        if ok && e == 0.0 {
            c.error(
                &format!("{k}.end_heading_change_deg"),
                "expected a non-zero heading change, found 0",
            );
        }
        (ok && e != 0.0).then(|| e.to_radians())
    });
    let raw = match &t.order {
        Some(o) if !o.is_empty() && o.len() <= script::MAX_ORDERS => o,
        Some(o) => {
            c.error(
                &format!("{k}.order"),
                format!("expected 1 to {} orders, found {}", script::MAX_ORDERS, o.len()),
            );
            return None;
        }
        None => {
            c.error(
                k,
                "expected `order = [ … ]` (the script's orders) for a script, found none",
            );
            return None;
        }
    };
    let max_deg = vessel.rudder.max_rad.to_degrees();
    let mut orders = Vec::new();
    for (i, o) in raw.iter().enumerate() {
        let f = format!("{k}.order[{i}]");
        let triggers = [
            o.at_s.is_some(),
            o.heading_change_deg.is_some(),
            o.surge_below_kn.is_some(),
        ];
        if triggers.iter().filter(|x| **x).count() != 1 {
            c.error(
                &f,
                "expected exactly one trigger: `at_s`, `heading_change_deg` or `surge_below_kn`",
            );
            continue;
        }
        let trigger = if let Some(ts) = o.at_s {
            c.range(
                &format!("{f}.at_s"),
                ts,
                Closed(0.0),
                Closed(duration.max(0.0)),
                "s (within duration_s)",
            )
            .then_some(crate::sim::program::Trigger::AtTime { t_s: ts })
        } else if let Some(h) = o.heading_change_deg {
            let ok = c.range(
                &format!("{f}.heading_change_deg"),
                h,
                Closed(-3600.0),
                Closed(3600.0),
                "deg",
            );
            if ok && h == 0.0 {
                c.error(
                    &format!("{f}.heading_change_deg"),
                    "expected a non-zero heading change, found 0",
                );
            }
            (ok && h != 0.0).then(|| crate::sim::program::Trigger::HeadingChange {
                change_rad: h.to_radians(),
            })
        } else {
            let kn = o.surge_below_kn.unwrap_or(f64::NAN);
            c.range(&format!("{f}.surge_below_kn"), kn, Closed(0.0), Closed(60.0), "kn")
                .then_some(crate::sim::program::Trigger::SurgeBelow { u_m_s: kn * KNOT_M_S })
        };
        let rudder = o.rudder_deg.and_then(|d| {
            c.range(
                &format!("{f}.rudder_deg"),
                d,
                Closed(-max_deg),
                Closed(max_deg),
                &format!("deg (within the rudder's ±{})", fmt_deg(max_deg)),
            )
            .then(|| d.to_radians())
        });
        let mut named = |field: &str, name: &Option<String>| {
            let name = name.as_deref()?;
            let order = telegraph_order(c, &format!("{f}.{field}"), Some(name), Telegraph::Stop, &all)?;
            engine_has(c, &f, vessel, order, "a script's engine order").then_some(order)
        };
        let engine = match (&o.engine, &o.port_engine, &o.starboard_engine) {
            (None, None, None) => None,
            (Some(_), None, None) => named("engine", &o.engine).map(script::EngineOrder::All),
            (None, Some(_), Some(_)) if vessel.twin.is_some() => {
                match (
                    named("starboard_engine", &o.starboard_engine),
                    named("port_engine", &o.port_engine),
                ) {
                    (Some(starboard), Some(port)) => Some(script::EngineOrder::Apart { starboard, port }),
                    _ => None,
                }
            }
            (None, Some(_), Some(_)) => {
                c.error(
                    &f,
                    format!(
                        "`port_engine` and `starboard_engine` need a twin screw; {} has one propeller",
                        vessel.file
                    ),
                );
                None
            }
            (Some(_), ..) => {
                c.error(
                    &f,
                    "expected `engine` or `port_engine` with `starboard_engine`, found both kinds",
                );
                None
            }
            _ => {
                c.error(&f, "expected `port_engine` and `starboard_engine` together, found one");
                None
            }
        };
        let actions = [
            o.rudder_deg.is_some(),
            o.engine.is_some() || o.port_engine.is_some() || o.starboard_engine.is_some(),
        ];
        if !actions.iter().any(|x| *x) {
            c.error(
                &f,
                "expected an action: `rudder_deg`, `engine`, or `port_engine` with `starboard_engine`",
            );
            continue;
        }
        if let Some(trigger) = trigger
            && (o.rudder_deg.is_none() || rudder.is_some())
            && (!actions[1] || engine.is_some())
        {
            orders.push(script::ScriptOrder {
                trigger,
                rudder_rad: rudder,
                engine,
            });
        }
    }
    let from_rest = t.from_rest.unwrap_or(false);
    if from_rest && !orders.iter().any(|o| o.engine.is_some()) && orders.len() == raw.len() {
        c.error(
            &format!("{k}.from_rest"),
            "a script from rest needs an engine order (nothing would move it), found none",
        );
        return None;
    }
    (ok_d && orders.len() == raw.len()).then_some(script::Script {
        orders,
        duration_s: duration,
        end_heading_change_rad: end,
        from_rest,
    })
}

/// Which of these optional fields a trial table gives.
fn given<'a>(t: &schema::TrialRaw, names: &[&'a str]) -> Vec<(&'a str, bool)> {
    names
        .iter()
        .map(|&n| {
            let present = match n {
                "rudder_deg" => t.rudder_deg.is_some(),
                "check_deg" => t.check_deg.is_some(),
                "executes" => t.executes.is_some(),
                "side" => t.side.is_some(),
                "engine" => t.engine.is_some(),
                "speeds_kn" => t.speeds_kn.is_some(),
                "ahead" => t.ahead.is_some(),
                "astern" => t.astern.is_some(),
                "order" => t.order.is_some(),
                "duration_s" => t.duration_s.is_some(),
                "end_heading_change_deg" => t.end_heading_change_deg.is_some(),
                "from_rest" => t.from_rest.is_some(),
                "time_limit_s" => t.time_limit_s.is_some(),
                _ => false,
            };
            (n, present)
        })
        .collect()
}

/// Report each given field that does not apply to this kind of trial.
fn reject(c: &mut Checker, k: &str, what: &str, fields: &[(&str, bool)]) {
    for (field, given) in fields {
        if *given {
            c.error(&format!("{k}.{field}"), format!("`{field}` does not apply to {what}"));
        }
    }
}

/// Refuse a trial name already taken (case aside: names become file names, and some file
/// systems do not tell `Turn` from `turn`).
fn unique_name(c: &mut Checker, seen: &mut std::collections::HashSet<String>, field: &str, name: &str) {
    if !seen.insert(name.to_ascii_lowercase()) {
        c.error(
            field,
            format!(
                "expected unique trial names (case aside: they name files), found `{name}` twice (give one a `name`)"
            ),
        );
    }
}

/// An angle for a name: `35`, `12.5`.
pub fn fmt_deg(d: f64) -> String {
    if (d - d.round()).abs() < 1e-9 {
        format!("{}", d.round() as i64)
    } else {
        format!("{d}")
    }
}

/// The standard IMO programme (MSC.137(76) §5.3): turning circles at 35° (or
/// the rudder's maximum when smaller) to both sides; 10°/10° zig-zags starting
/// to starboard and to port (they give the first and second overshoots and, up
/// to their second execute, the initial turning distance with 10° rudder); and
/// 20°/20° zig-zags starting to both sides.
pub fn standard_programme(max_rudder_deg: f64) -> Vec<TrialSpec> {
    let turning = Manoeuvre::Turning {
        rudder_rad: 35f64.min(max_rudder_deg).to_radians(),
    };
    let zz = |d: f64| Manoeuvre::Zigzag {
        rudder_rad: d.min(max_rudder_deg).to_radians(),
        check_rad: d.to_radians(),
        executes: zigzag::DEFAULT_EXECUTES,
    };
    let mut out = Vec::new();
    for m in [turning, zz(10.0), zz(20.0)] {
        for side in [Side::Starboard, Side::Port] {
            out.push(TrialSpec {
                name: format!("{}-{}", m.base_name(), side.as_str()),
                manoeuvre: m,
                side,
                time_limit_s: None,
                script: None,
            });
        }
    }
    out
}

/// Run a trial: each kind of manoeuvre is executed by its own file.
pub fn execute(c: &context::Context) -> Result<context::Outcome, Error> {
    match c.spec.manoeuvre {
        Manoeuvre::Turning { .. } => turning::execute(c),
        Manoeuvre::Zigzag { .. } => zigzag::execute(c),
        Manoeuvre::Spiral { .. } => spiral::execute(c),
        Manoeuvre::PullOut { .. } => pullout::execute(c),
        Manoeuvre::CrashStop { .. } | Manoeuvre::Stopping { .. } | Manoeuvre::Acceleration { .. } => {
            crash_stop::execute(c)
        }
        Manoeuvre::Spin { .. } => spin::execute(c),
        Manoeuvre::Script => script::execute(c),
    }
}

/// Load a trial file and the vessel it names.
pub fn load(path: &Path) -> Result<TrialFile, Error> {
    let src = Source::read(path)?;
    src.expect_kind(crate::input::FileKind::Trial)?;
    let raw: TrialFileRaw = src.parse()?;
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    let vessel_path = dir.join(&raw.vessel);
    let vessel = match Vessel::load(&vessel_path) {
        Ok(v) => v,
        Err(Error::Input(mut errs)) => {
            // A missing vessel file is reported at the `vessel` key of the trial file.
            if errs.len() == 1 && errs[0].line.is_none() {
                let e = src.error_at("vessel", errs.remove(0).message);
                return Err(Error::Input(vec![e]));
            }
            return Err(Error::Input(errs));
        }
        Err(e) => return Err(e),
    };
    let mut c = Checker::new(&src);
    let mut conditions = Conditions::default();
    if let Some(kn) = raw.conditions.approach_speed_kn
        && c.range("conditions.approach_speed_kn", kn, Open(0.0), Closed(60.0), "kn")
    {
        conditions.approach_speed_m_s = Some(kn * KNOT_M_S);
    }
    if let Some(n) = raw.conditions.propeller_rps
        && c.range("conditions.propeller_rps", n, Open(0.0), Closed(1000.0), "1/s")
    {
        conditions.propeller_rps = Some(n);
    }
    if let Some(w) = raw.conditions.wind {
        let ok_s = c.range("conditions.wind.speed_kn", w.speed_kn, Closed(0.0), Closed(150.0), "kn");
        let ok_d = c.range(
            "conditions.wind.from_deg",
            w.from_deg,
            Closed(-360.0),
            Closed(360.0),
            "deg",
        );
        if ok_s && ok_d {
            conditions.environment.wind = Some((w.speed_kn * KNOT_M_S, w.from_deg.to_radians()));
        }
    }
    if let Some(cur) = raw.conditions.current {
        let ok_s = c.range(
            "conditions.current.speed_kn",
            cur.speed_kn,
            Closed(0.0),
            Closed(20.0),
            "kn",
        );
        let ok_d = c.range(
            "conditions.current.towards_deg",
            cur.towards_deg,
            Closed(-360.0),
            Closed(360.0),
            "deg",
        );
        if ok_s && ok_d {
            conditions.environment.current_m_s = crate::physics::environment::Environment::current(
                cur.speed_kn * KNOT_M_S,
                cur.towards_deg.to_radians(),
            );
        }
    }
    if let Some(h) = raw.conditions.water_depth_m {
        let t = vessel.draught_m;
        if c.range(
            "conditions.water_depth_m",
            h,
            Open(t),
            Closed(12000.0),
            &format!("m (deeper than the draught {t} m)"),
        ) {
            conditions.environment.water_depth_m = Some(h);
        }
    }
    if raw.trial.is_empty() {
        c.error("trial", "expected at least one [[trial]], found none");
    }
    let max_deg = vessel.rudder.max_rad.to_degrees();
    let mut trials = Vec::new();
    let mut names_seen = std::collections::HashSet::new();
    for (i, t) in raw.trial.iter().enumerate() {
        let k = format!("trial[{i}]");
        // A trial name becomes a file name under --out: refuse anything not portable.
        if let Some(name) = &t.name
            && let Err(why) = crate::file_names::check_trial_name(name)
        {
            c.error(&format!("{k}.name"), why);
        }
        let zigzag_only = [("check_deg", t.check_deg.is_some()), ("executes", t.executes.is_some())];
        if let Some(tl) = t.time_limit_s {
            c.range(&format!("{k}.time_limit_s"), tl, Open(0.0), Closed(1e6), "s");
        }
        let max_err = |c: &mut Checker, deg: f64| {
            if deg > max_deg + 1e-9 {
                c.error(
                    &format!("{k}.rudder_deg"),
                    format!(
                        "expected at most the rudder's max_deg = {} deg, found {deg}",
                        fmt_deg(max_deg)
                    ),
                );
                false
            } else {
                true
            }
        };
        if t.kind == TrialKindName::Acceleration {
            use crate::vessel::Telegraph::{FullAhead, HalfAhead, SlowAhead};
            let Some(order) = telegraph_order(
                &mut c,
                &format!("{k}.engine"),
                t.engine.as_deref(),
                FullAhead,
                &[SlowAhead, HalfAhead, FullAhead],
            ) else {
                continue;
            };
            if !engine_has(&mut c, &k, &vessel, order, "an acceleration trial") {
                continue;
            }
            reject(
                &mut c,
                &k,
                "an acceleration trial",
                &given(
                    t,
                    &[
                        "rudder_deg",
                        "check_deg",
                        "executes",
                        "side",
                        "speeds_kn",
                        "ahead",
                        "astern",
                    ],
                ),
            );
            let m = Manoeuvre::Acceleration { order };
            let name = t.name.clone().unwrap_or_else(|| m.base_name());
            unique_name(&mut c, &mut names_seen, &format!("{k}.kind"), &name);
            trials.push(TrialSpec {
                name,
                manoeuvre: m,
                side: Side::Starboard,
                time_limit_s: t.time_limit_s,
                script: None,
            });
            continue;
        }
        if t.kind == TrialKindName::Script {
            reject(
                &mut c,
                &k,
                "a script (its orders carry the angles and the engine)",
                &given(
                    t,
                    &[
                        "rudder_deg",
                        "check_deg",
                        "executes",
                        "side",
                        "engine",
                        "speeds_kn",
                        "ahead",
                        "astern",
                        "time_limit_s",
                    ],
                ),
            );
            if let Some(s) = script(&mut c, &k, t, &vessel) {
                let name = t.name.clone().unwrap_or_else(|| "script".to_string());
                unique_name(&mut c, &mut names_seen, &format!("{k}.kind"), &name);
                trials.push(TrialSpec {
                    name,
                    manoeuvre: Manoeuvre::Script,
                    side: Side::Starboard,
                    time_limit_s: Some(s.duration_s),
                    script: Some(std::sync::Arc::new(s)),
                });
            }
            continue;
        }
        reject(
            &mut c,
            &k,
            "this kind of trial (they are a script's)",
            &given(t, &["order", "duration_s", "end_heading_change_deg", "from_rest"]),
        );
        if t.kind == TrialKindName::Stopping {
            use crate::vessel::Telegraph::{FullAstern, HalfAstern, SlowAstern, Stop};
            let Some(order) = telegraph_order(
                &mut c,
                &format!("{k}.engine"),
                t.engine.as_deref(),
                Stop,
                &[Stop, SlowAstern, HalfAstern, FullAstern],
            ) else {
                continue;
            };
            let engine_ok = engine_has(&mut c, &k, &vessel, order, "a stopping trial");
            if order != crate::vessel::Telegraph::Stop && vessel.propeller.rotation.is_none() {
                c.error(
                    &k,
                    format!(
                        "an astern stopping trial needs `rotation` in the [[propeller]] of {}",
                        vessel.file
                    ),
                );
                continue;
            }
            reject(
                &mut c,
                &k,
                "a stopping trial",
                &given(t, &["rudder_deg", "check_deg", "executes", "side", "ahead", "astern"]),
            );
            let speeds: Vec<f64> = match &t.speeds_kn {
                Some(v) if v.is_empty() => {
                    c.error(
                        &format!("{k}.speeds_kn"),
                        "expected at least one speed, found an empty list",
                    );
                    continue;
                }
                Some(v) => v.clone(),
                None => vec![crate::units::to_kn(
                    conditions.approach_speed_m_s.unwrap_or(vessel.test_speed_m_s),
                )],
            };
            if !engine_ok {
                continue;
            }
            for kn in speeds {
                if !c.range(&format!("{k}.speeds_kn"), kn, Open(0.0), Closed(60.0), "kn") {
                    continue;
                }
                let m = Manoeuvre::Stopping {
                    order,
                    approach_speed_m_s: kn * KNOT_M_S,
                };
                let name = t
                    .name
                    .clone()
                    .map_or_else(|| m.base_name(), |n| format!("{n}-{}kn", fmt_deg(kn)));
                unique_name(&mut c, &mut names_seen, &format!("{k}.speeds_kn"), &name);
                trials.push(TrialSpec {
                    name,
                    manoeuvre: m,
                    side: Side::Starboard,
                    time_limit_s: t.time_limit_s,
                    script: None,
                });
            }
            continue;
        }
        if t.engine.is_some() || t.speeds_kn.is_some() {
            c.error(
                &k,
                "`engine` and `speeds_kn` apply to stopping and acceleration trials only",
            );
        }
        if t.kind != TrialKindName::Spin {
            reject(
                &mut c,
                &k,
                "this kind of trial (they are a spin's)",
                &given(t, &["ahead", "astern"]),
            );
        }
        let manoeuvre = match t.kind {
            TrialKindName::Stopping | TrialKindName::Acceleration | TrialKindName::Script => {
                unreachable!("handled above")
            }
            TrialKindName::Spin => {
                use crate::vessel::Telegraph::{FullAhead, FullAstern, HalfAhead, HalfAstern, SlowAhead, SlowAstern};
                reject(
                    &mut c,
                    &k,
                    "a spin",
                    &given(t, &["rudder_deg", "check_deg", "executes"]),
                );
                if vessel.twin.is_none() {
                    c.error(
                        &k,
                        format!(
                            "a spin on the spot needs a twin screw (two [[propeller]] at ±y_m), but {} has one propeller",
                            vessel.file
                        ),
                    );
                    continue;
                }
                let ahead = telegraph_order(
                    &mut c,
                    &format!("{k}.ahead"),
                    t.ahead.as_deref(),
                    SlowAhead,
                    &[SlowAhead, HalfAhead, FullAhead],
                );
                let astern = telegraph_order(
                    &mut c,
                    &format!("{k}.astern"),
                    t.astern.as_deref(),
                    HalfAstern,
                    &[SlowAstern, HalfAstern, FullAstern],
                );
                let (Some(ahead), Some(astern)) = (ahead, astern) else {
                    continue;
                };
                if !(engine_has(&mut c, &k, &vessel, ahead, "a spin")
                    & engine_has(&mut c, &k, &vessel, astern, "a spin"))
                {
                    continue;
                }
                Manoeuvre::Spin { ahead, astern }
            }
            TrialKindName::CrashStop => {
                reject(&mut c, &k, "a crash stop", &zigzag_only);
                let deg = t.rudder_deg.unwrap_or(0.0);
                if !c.range(&format!("{k}.rudder_deg"), deg, Closed(0.0), Free, "deg") || !max_err(&mut c, deg) {
                    continue;
                }
                match &vessel.engine {
                    None => {
                        c.error(
                            &k,
                            format!(
                                "a crash stop needs an [engine] in the vessel file {}, found none",
                                vessel.file
                            ),
                        );
                        continue;
                    }
                    Some(e) if e.full_astern.is_none() => {
                        c.error(
                            &k,
                            format!("the engine of {} has no astern capability (no `full_astern_rps`); a crash stop needs it", vessel.file),
                        );
                        continue;
                    }
                    _ => {}
                }
                if vessel.propeller.rotation.is_none() {
                    c.error(
                        &k,
                        format!(
                            "a crash stop needs `rotation = \"right\" | \"left\"` in the [[propeller]] of {}",
                            vessel.file
                        ),
                    );
                    continue;
                }
                Manoeuvre::CrashStop {
                    rudder_rad: deg.to_radians(),
                }
            }
            TrialKindName::Turning | TrialKindName::PullOut | TrialKindName::Spiral => {
                let what = match t.kind {
                    TrialKindName::Turning => "a turning circle",
                    TrialKindName::PullOut => "a pull-out",
                    _ => "a spiral",
                };
                reject(&mut c, &k, what, &zigzag_only);
                if t.kind != TrialKindName::Turning && t.time_limit_s.is_some() {
                    c.error(
                        &format!("{k}.time_limit_s"),
                        format!("{what} holds each phase until it settles (at most a fixed multiple of L/U); remove `time_limit_s`"),
                    );
                }
                if t.kind == TrialKindName::Spiral && t.rudder_deg.is_some() {
                    c.error(
                        &format!("{k}.rudder_deg"),
                        "a spiral always starts from the rudder's max_deg; remove `rudder_deg`",
                    );
                    continue;
                }
                let deg = t.rudder_deg.unwrap_or(35f64.min(max_deg));
                if !c.range(&format!("{k}.rudder_deg"), deg, Open(0.0), Free, "deg") || !max_err(&mut c, deg) {
                    continue;
                }
                let rudder_rad = deg.to_radians();
                match t.kind {
                    TrialKindName::Turning => Manoeuvre::Turning { rudder_rad },
                    TrialKindName::PullOut => Manoeuvre::PullOut { rudder_rad },
                    _ => Manoeuvre::Spiral {
                        rudder_rad: max_deg.to_radians(),
                    },
                }
            }
            TrialKindName::Zigzag => {
                let (Some(deg), Some(check)) = (t.rudder_deg, t.check_deg) else {
                    for (field, given) in [
                        ("rudder_deg", t.rudder_deg.is_some()),
                        ("check_deg", t.check_deg.is_some()),
                    ] {
                        if !given {
                            c.error(&k, format!("expected `{field}` for a zig-zag, found none"));
                        }
                    }
                    continue;
                };
                let ok_r = c.range(&format!("{k}.rudder_deg"), deg, Open(0.0), Free, "deg") && max_err(&mut c, deg);
                let ok_c = c.range(&format!("{k}.check_deg"), check, Open(0.0), Open(180.0), "deg");
                let executes = t.executes.unwrap_or(zigzag::DEFAULT_EXECUTES as i64);
                let ok_e = if (2..=20).contains(&executes) {
                    true
                } else {
                    c.error(
                        &format!("{k}.executes"),
                        format!("expected an integer ≥ 2 and ≤ 20 (the first execute included), found {executes}"),
                    );
                    false
                };
                if !(ok_r && ok_c && ok_e) {
                    continue;
                }
                Manoeuvre::Zigzag {
                    rudder_rad: deg.to_radians(),
                    check_rad: check.to_radians(),
                    executes: executes as u32,
                }
            }
        };
        let default_side = if t.kind == TrialKindName::CrashStop {
            SideSpec::Starboard
        } else {
            SideSpec::Both
        };
        let sides: &[Side] = match t.side.unwrap_or(default_side) {
            SideSpec::Both => &[Side::Starboard, Side::Port],
            SideSpec::Starboard => &[Side::Starboard],
            SideSpec::Port => &[Side::Port],
        };
        for &side in sides {
            let base = t.name.clone().unwrap_or_else(|| manoeuvre.base_name());
            let name = match manoeuvre {
                // A crash stop with the rudder amidships, and a stopping run, have no side.
                Manoeuvre::CrashStop { rudder_rad: 0.0 }
                | Manoeuvre::Stopping { .. }
                | Manoeuvre::Acceleration { .. } => base,
                _ => format!("{base}-{}", side.as_str()),
            };
            unique_name(&mut c, &mut names_seen, &format!("{k}.kind"), &name);
            trials.push(TrialSpec {
                name,
                manoeuvre,
                side,
                time_limit_s: t.time_limit_s,
                script: None,
            });
        }
    }
    c.finish()?;
    Ok(TrialFile {
        file: src.name.clone(),
        vessel_path,
        vessel,
        conditions,
        trials,
    })
}
