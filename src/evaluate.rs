//! Running trials on a vessel and judging them: the glue between the trial,
//! simulator and criteria modules. Nothing here formats output.

use crate::criteria::{self, Judged, Selection, Verdict};
use crate::error::{Error, InputError};
use crate::physics::ShipModel;
use crate::physics::stability::{self, LinearStability};
use crate::sim::program::{Action, Program, Trigger};
use crate::sim::{self, EngineResponse, Settings, Start, track::Track};
use crate::trial::spiral::SpiralPoint;
use crate::trial::{
    self, Manoeuvre, Metrics, TrialFile, TrialSpec, crash_stop, pullout, spin, spiral, turning, zigzag,
};
use crate::units::KNOT_M_S;
use crate::vessel::Telegraph;
use crate::vessel::Vessel;

/// Options of an evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// RK4's time step as a fraction of L/U (every run of the low-speed regime, and the
    /// MMG runs when `tolerance` is `None`).
    pub step_l_over_u: f64,
    /// Dormand–Prince's local error tolerance for the MMG runs, or `None` for RK4 throughout.
    pub tolerance: Option<f64>,
    /// Which standards to judge.
    pub standards: Selection,
    /// Keep each trial's track (for CSV output and plots).
    pub keep_tracks: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            step_l_over_u: sim::DEFAULT_STEP_L_OVER_U,
            tolerance: Some(sim::DEFAULT_TOLERANCE),
            standards: Selection::Both,
            keep_tracks: true,
        }
    }
}

impl Options {
    /// RK4 at fixed steps throughout (the scheme of the figures before Dormand–Prince
    /// became the default for the MMG runs), every standard judged, tracks kept.
    pub fn rk4() -> Options {
        Options {
            tolerance: None,
            ..Options::default()
        }
    }

    /// The integration scheme of a run on a ship of length `length_m` at `speed_m_s`.
    pub fn scheme(&self, length_m: f64, speed_m_s: f64) -> sim::Scheme {
        match self.tolerance {
            None => sim::Scheme::Rk4,
            Some(tolerance) => sim::Scheme::DormandPrince {
                tolerance,
                scales: sim::dopri::Scales { speed_m_s, length_m },
                max_step_s: sim::MAX_STEP_L_OVER_U * length_m / speed_m_s,
            },
        }
    }
}

/// One trial's outcome.
#[derive(Debug, Clone)]
pub struct TrialResult {
    /// The trial.
    pub spec: TrialSpec,
    /// Approach speed \[m/s\].
    pub approach_speed_m_s: f64,
    /// Propeller revolutions at the approach \[1/s\].
    pub propeller_rps: f64,
    /// Whether the revolutions were solved (self-propulsion) or given.
    pub rps_solved: bool,
    /// The time limit used \[s\].
    pub time_limit_s: f64,
    /// The time step used \[s\].
    pub dt_s: f64,
    /// Figures.
    pub metrics: Metrics,
    /// The track, when kept.
    pub track: Option<Track>,
    /// Path of the written CSV track relative to the output root, when written.
    pub track_csv: Option<String>,
    /// The steps of a spiral trial.
    pub spiral: Option<Vec<SpiralPoint>>,
    /// The force model of the run: `"mmg"` or `"low-speed"`.
    pub force_model: &'static str,
    /// Wind and current of the run.
    pub environment: crate::physics::environment::Environment,
}

/// Everything known about one vessel after its trials.
#[derive(Debug, Clone)]
pub struct VesselResult {
    /// Position in the input order (0-based).
    pub index: usize,
    /// The vessel file as the user named it.
    pub file: String,
    /// The vessel, when it loaded.
    pub vessel: Option<Vessel>,
    /// Trials in order.
    pub trials: Vec<TrialResult>,
    /// Criteria judged.
    pub criteria: Vec<Verdict>,
    /// An input error or a diverged simulation that stopped this vessel.
    pub error: Option<InputError>,
    /// Linear course-stability indices at the approach (advisory).
    pub stability: Option<CourseStability>,
}

/// Linear course stability at the approach (advisory; IMO sets no limit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CourseStability {
    /// From the hull derivatives alone.
    pub hull_only: LinearStability,
    /// Hull, rudder and propeller linearised at the approach.
    pub whole_ship: LinearStability,
}

impl VesselResult {
    /// Whether every judged criterion of the deciding standard (MSC.137(76),
    /// or A.751(18) when only that was selected) passed and nothing went wrong.
    pub fn pass(&self) -> bool {
        self.error.is_none() && criteria::deciding_passes(&self.criteria)
    }
}

/// Run one trial on a prepared model.
pub fn run_trial(
    model: &ShipModel,
    spec: &TrialSpec,
    approach_speed_m_s: f64,
    propeller_rps: Option<f64>,
    opts: &Options,
) -> Result<TrialResult, Error> {
    let v = model.vessel();
    let l = v.length_pp_m;
    let (approach_speed_m_s, propeller_rps) = match spec.manoeuvre {
        // A stopping run has its own approach speed, at its own self-propulsion point.
        Manoeuvre::Stopping { approach_speed_m_s, .. } => (approach_speed_m_s, None),
        _ => (approach_speed_m_s, propeller_rps),
    };
    let (rps, solved) = match propeller_rps {
        Some(n) => (n, false),
        None => (
            model.self_propulsion_rps(approach_speed_m_s).ok_or_else(|| {
                Error::input(
                    v.file.clone(),
                    "propeller[0]",
                    format!(
                        "no self-propulsion point at {:.2} kn: the propeller cannot balance the resistance",
                        approach_speed_m_s / KNOT_M_S
                    ),
                )
            })?,
            true,
        ),
    };
    let l_over_u = l / approach_speed_m_s;
    let dt = opts.step_l_over_u * l_over_u;
    let start = Start::approach(approach_speed_m_s, rps);
    // A vessel whose file chose the low-speed hull runs every trial in that regime.
    let low_only = v.low_speed_only.then(|| model.low_speed(approach_speed_m_s, rps));
    let model = low_only.as_ref().unwrap_or(model);
    let settings = |default_l_over_u: f64| Settings {
        dt_s: dt,
        time_limit_s: spec.time_limit_s.unwrap_or(default_l_over_u * l_over_u),
        approach_speed_m_s,
        engine: Default::default(),
        scheme: opts.scheme(l, approach_speed_m_s),
    };
    let mut spiral_points = None;
    let (time_limit, metrics, track) = match spec.manoeuvre {
        Manoeuvre::Turning { rudder_rad } => {
            let program = turning::plan(rudder_rad, spec.side);
            let set = settings(turning::DEFAULT_TIME_LIMIT_L_OVER_U);
            let mut stop = turning::stop_rule(spec.side, l, approach_speed_m_s);
            let track = sim::run(model, &start, &program, &set, &mut stop)?;
            let m = turning::measure(&track, spec.side, model, set.time_limit_s);
            (set.time_limit_s, m, track)
        }
        Manoeuvre::Zigzag {
            rudder_rad,
            check_rad,
            executes,
        } => {
            let program = zigzag::plan(rudder_rad, check_rad, spec.side, executes);
            let set = settings(zigzag::DEFAULT_TIME_LIMIT_L_OVER_U);
            let mut stop = zigzag::stop_rule(executes);
            let track = sim::run(model, &start, &program, &set, &mut stop)?;
            let m = zigzag::measure(&track, spec.side, check_rad, executes, l, set.time_limit_s);
            (set.time_limit_s, m, track)
        }
        Manoeuvre::Spiral { .. } => {
            let (points, m, track) = spiral::run(model, &start, dt, spec.side)?;
            spiral_points = Some(points);
            (spiral::STEP_LIMIT_L_OVER_U * l_over_u, m, track)
        }
        Manoeuvre::CrashStop { rudder_rad } => {
            let tg = Telegraphs::of(model)?;
            let astern = tg.rps(Telegraph::FullAstern)?;
            let low = model.low_speed(approach_speed_m_s, rps);
            let program = crash_stop::plan(astern, spec.side.sign() * rudder_rad);
            let mut set = settings(crash_stop::DEFAULT_TIME_LIMIT_L_OVER_U);
            set.engine = tg.response;
            let mut stop = crash_stop::stop_rule(astern, approach_speed_m_s);
            let track = sim::run(&low, &start, &program, &set, &mut stop)?;
            let m = crash_stop::measure(&track, l, set.time_limit_s);
            (set.time_limit_s, m, track)
        }
        Manoeuvre::Stopping { order, .. } => {
            let tg = Telegraphs::of(model)?;
            let n_order = tg.rps(order)?;
            let low = model.low_speed(approach_speed_m_s, rps);
            let program = crash_stop::plan(n_order, 0.0);
            let mut set = settings(crash_stop::DEFAULT_TIME_LIMIT_L_OVER_U);
            set.engine = tg.response;
            let mut stop = crash_stop::stop_rule(n_order, approach_speed_m_s);
            let track = sim::run(&low, &start, &program, &set, &mut stop)?;
            let m = crash_stop::measure(&track, l, set.time_limit_s);
            (set.time_limit_s, m, track)
        }
        Manoeuvre::Acceleration { order } => {
            let tg = Telegraphs::of(model)?;
            let n_order = tg.rps(order)?;
            let low = model.low_speed(approach_speed_m_s, rps);
            let program = Program::new().then(Trigger::AtTime { t_s: 0.0 }, Action::Engine { rps: n_order });
            let mut set = settings(crash_stop::DEFAULT_TIME_LIMIT_L_OVER_U);
            set.engine = tg.response;
            let rest = Start::rest();
            let mut settle = trial::settle::Settle::new(l, l_over_u);
            let min_t = 2.0 * l_over_u;
            let mut stop = |t: &Track| {
                let s = t.last();
                s.t >= min_t && s.state.u > 0.0 && settle.update(s)
            };
            let track = sim::run(&low, &rest, &program, &set, &mut stop)?;
            // The speed it settles to: the straight-running equilibrium at the final revolutions.
            let u_end = trial::settle::steady_state(&low, track.last()).u;
            let m = crash_stop::measure_acceleration(&track, u_end, l, set.time_limit_s);
            (set.time_limit_s, m, track)
        }
        Manoeuvre::Spin { ahead, astern } => {
            let tg = Telegraphs::of(model)?;
            let (n_ahead, n_astern) = (tg.rps(ahead)?, tg.rps(astern)?);
            // From rest: the four-quadrant curve scaled at the test speed's approach, and the
            // step and time limit from the test speed's L/U.
            let u_test = v.test_speed_m_s;
            let low = model.low_speed(u_test, tg.n_full);
            let program = spin::plan(n_ahead, n_astern, spec.side);
            let l_over_u_test = l / u_test;
            let set = Settings {
                dt_s: opts.step_l_over_u * l_over_u_test,
                time_limit_s: spec
                    .time_limit_s
                    .unwrap_or(spin::DEFAULT_TIME_LIMIT_L_OVER_U * l_over_u_test),
                approach_speed_m_s: u_test,
                engine: tg.response,
                scheme: opts.scheme(l, u_test),
            };
            let rest = Start::rest();
            let mut stop = spin::stop_rule(spec.side);
            let track = sim::run(&low, &rest, &program, &set, &mut stop)?;
            let m = spin::measure(&track, spec.side, l, set.time_limit_s);
            (set.time_limit_s, m, track)
        }
        Manoeuvre::Script => {
            let script = spec
                .script
                .as_ref()
                .ok_or_else(|| Error::input(v.file.clone(), "trial", "a script trial without its orders"))?;
            let (program, owner, response) = script_program(model, script)?;
            let low = script.moves_engines().then(|| model.low_speed(approach_speed_m_s, rps));
            let run_model = low.as_ref().unwrap_or(model);
            let mut set = settings(0.0);
            set.time_limit_s = script.duration_s;
            set.engine = response;
            let mut stop = trial::script::stop_rule(script.end_heading_change_rad);
            let rest = Start::rest();
            let from = if script.from_rest { &rest } else { &start };
            let track = sim::run(run_model, from, &program, &set, &mut stop)?;
            let m = trial::script::measure(&track, script, &owner, l);
            (set.time_limit_s, m, track)
        }
        Manoeuvre::PullOut { rudder_rad } => {
            let (m, track) = pullout::run(model, &start, dt, rudder_rad, spec.side)?;
            (pullout::PHASE_LIMIT_L_OVER_U * l_over_u, m, track)
        }
    };
    Ok(TrialResult {
        spec: spec.clone(),
        approach_speed_m_s,
        propeller_rps: rps,
        rps_solved: solved,
        time_limit_s: time_limit,
        dt_s: dt,
        metrics,
        track: opts.keep_tracks.then(|| {
            // Rows and figure points at least every RK4 step, whatever the scheme's steps.
            let mut track = track;
            track.densify(dt * (1.0 + 1e-9));
            track
        }),
        track_csv: None,
        spiral: spiral_points,
        force_model: match spec.manoeuvre {
            _ if low_only.is_some() => "low-speed",
            Manoeuvre::CrashStop { .. }
            | Manoeuvre::Stopping { .. }
            | Manoeuvre::Acceleration { .. }
            | Manoeuvre::Spin { .. } => "low-speed",
            Manoeuvre::Script if spec.script.as_ref().is_some_and(|s| s.moves_engines()) => "low-speed",
            _ => "mmg",
        },
        environment: *model.environment(),
    })
}

/// A script's program: each script order becomes a rudder order and/or an engine order with
/// its trigger. Returns the program, the script order each program order came from, and the
/// engine's response.
fn script_program(
    model: &ShipModel,
    script: &trial::script::Script,
) -> Result<(Program, Vec<usize>, EngineResponse), Error> {
    use trial::script::EngineOrder;
    let mut program = Program::new();
    let mut owner = Vec::new();
    // The telegraph only when an order needs it (a rudder-only script needs no engine).
    let tg = script
        .orders
        .iter()
        .any(|o| o.engine.is_some())
        .then(|| Telegraphs::of(model))
        .transpose()?;
    let response = tg.as_ref().map_or_else(EngineResponse::default, |t| t.response);
    for (k, o) in script.orders.iter().enumerate() {
        if let Some(d) = o.rudder_rad {
            program = program.then(o.trigger, Action::Rudder { angle_rad: d });
            owner.push(k);
        }
        let (Some(engine), Some(tg)) = (o.engine, &tg) else {
            continue;
        };
        let action = match engine {
            EngineOrder::All(order) => Action::Engine { rps: tg.rps(order)? },
            EngineOrder::Apart { starboard, port } => Action::Engines {
                starboard_rps: tg.rps(starboard)?,
                port_rps: tg.rps(port)?,
            },
        };
        program = program.then(o.trigger, action);
        owner.push(k);
    }
    Ok((program, owner, response))
}

/// A vessel's telegraph resolved once per run: full ahead at the vessel's test speed (the
/// engine's full ahead does not change with the approach speed of a run) and the engine's
/// response to an order.
struct Telegraphs<'a> {
    engine: &'a crate::vessel::Engine,
    file: &'a str,
    /// Full-ahead revolutions [1/s].
    n_full: f64,
    response: EngineResponse,
}

impl<'a> Telegraphs<'a> {
    fn of(model: &'a ShipModel) -> Result<Telegraphs<'a>, Error> {
        let v = model.vessel();
        let engine = v.engine.as_ref().ok_or_else(|| {
            Error::input(
                v.file.clone(),
                "engine",
                "a stopping trial needs an [engine] section, found none",
            )
        })?;
        let n_full = model.self_propulsion_rps(v.test_speed_m_s).ok_or_else(|| {
            Error::input(
                v.file.clone(),
                "propeller[0]",
                "no self-propulsion point at the test speed for full ahead",
            )
        })?;
        Ok(Telegraphs {
            engine,
            file: &v.file,
            n_full,
            response: EngineResponse {
                ramp_rps_per_s: engine.ramp_rps_per_s(n_full),
                lag_s: engine.time_constant_s,
            },
        })
    }

    /// The revolutions [1/s] of an order.
    fn rps(&self, order: Telegraph) -> Result<f64, Error> {
        self.engine.rps(order, self.n_full).ok_or_else(|| {
            Error::input(
                self.file.to_string(),
                "engine",
                format!("the engine has no `{}` order (no astern capability?)", order.name()),
            )
        })
    }
}

/// Run every trial of a trial file and judge the criteria.
pub fn run_file(tf: &TrialFile, index: usize, opts: &Options) -> VesselResult {
    let speed = tf.conditions.approach_speed_m_s.unwrap_or(tf.vessel.test_speed_m_s);
    let vessel = match tf.conditions.environment.water_depth_m {
        Some(h) => crate::physics::shallow::apply(&tf.vessel, h),
        None => tf.vessel.clone(),
    };
    run_specs(
        &vessel,
        &tf.trials,
        speed,
        tf.conditions.propeller_rps,
        &tf.conditions.environment,
        index,
        opts,
    )
}

/// Run the A.601 manoeuvring-information programme on a vessel (see
/// [`trial::poster::programme`]) in calm deep water; criteria its trials define are judged
/// as in `check` (the poster itself gates nothing).
pub fn poster_vessel(vessel: &Vessel, index: usize, opts: &Options) -> VesselResult {
    let model = ShipModel::new(vessel);
    let n_full = model.self_propulsion_rps(vessel.test_speed_m_s);
    let speed_at = |order: Telegraph| {
        let n = vessel.engine.as_ref()?.rps(order, n_full?)?;
        model.self_propelled_speed(n)
    };
    let specs = trial::poster::programme(vessel, speed_at);
    let calm = crate::physics::environment::Environment::default();
    run_specs(vessel, &specs, vessel.test_speed_m_s, None, &calm, index, opts)
}

/// Run the standard IMO programme on a vessel at its test speed (see
/// [`trial::standard_programme`]) and judge every criterion; the stopping
/// criterion is reported as `not_run` until the crash-stop trial exists.
pub fn check_vessel(vessel: &Vessel, index: usize, opts: &Options) -> VesselResult {
    let mut specs = trial::standard_programme(vessel.rudder.max_rad.to_degrees());
    let stop_missing = match &vessel.engine {
        None => Some("the vessel file has no [engine]: the full-astern stopping trial cannot be run"),
        Some(e) if e.full_astern.is_none() => Some("the engine has no astern capability (no `full_astern_rps`)"),
        Some(_) if vessel.propeller.rotation.is_none() => {
            Some("the [[propeller]] has no `rotation`, which the lateral force astern needs")
        }
        Some(_) => None,
    };
    if stop_missing.is_none() {
        specs.push(TrialSpec {
            name: "crash-stop".into(),
            manoeuvre: Manoeuvre::CrashStop { rudder_rad: 0.0 },
            side: trial::Side::Starboard,
            time_limit_s: None,
            script: None,
        });
    }
    let calm = crate::physics::environment::Environment::default();
    let mut out = run_specs(vessel, &specs, vessel.test_speed_m_s, None, &calm, index, opts);
    if let (None, Some(why)) = (&out.error, stop_missing) {
        for &standard in opts.standards.standards() {
            out.criteria.push(criteria::not_run(
                standard,
                "5.3.4",
                "crash-stop",
                "track_reach_L",
                vessel.track_reach_limit_l,
                "L",
                &format!("{why}; it does not affect the exit status"),
            ));
        }
        // MSC.137(76) first, then A.751(18); clause order within each (stable).
        out.criteria.sort_by_key(|v| v.standard);
    }
    out
}

/// Run trials on a vessel at one approach speed and judge the criteria they define.
pub fn run_specs(
    vessel: &Vessel,
    specs: &[TrialSpec],
    speed_m_s: f64,
    propeller_rps: Option<f64>,
    environment: &crate::physics::environment::Environment,
    index: usize,
    opts: &Options,
) -> VesselResult {
    let model = ShipModel::new(vessel).with_environment(*environment);
    let stability = propeller_rps
        .or_else(|| model.self_propulsion_rps(speed_m_s))
        .map(|n| CourseStability {
            hull_only: stability::hull_only(&model),
            whole_ship: stability::whole_ship(&model, speed_m_s, n),
        });
    let mut out = VesselResult {
        index,
        file: vessel.file.clone(),
        vessel: Some(vessel.clone()),
        trials: Vec::new(),
        criteria: Vec::new(),
        error: None,
        stability,
    };
    for spec in specs {
        match run_trial(&model, spec, speed_m_s, propeller_rps, opts) {
            Ok(r) => out.trials.push(r),
            Err(e) => {
                out.error = Some(error_record(&e, &vessel.file, &spec.name));
                return out;
            }
        }
    }
    out.criteria = judge_all(vessel, &out.trials, opts.standards);
    out
}

/// A vessel that could not be loaded, as a result carrying its error.
pub fn failed(file: &str, index: usize, e: &Error) -> VesselResult {
    VesselResult {
        index,
        file: file.to_string(),
        vessel: None,
        trials: Vec::new(),
        criteria: Vec::new(),
        error: Some(error_record(e, file, "")),
        stability: None,
    }
}

/// The error of a vessel as a located record (for JSON, JUnit and summaries).
pub fn error_record(e: &Error, file: &str, trial: &str) -> InputError {
    match e {
        Error::Input(v) if !v.is_empty() => v[0].clone(),
        other => InputError {
            file: file.to_string(),
            line: None,
            column: None,
            field: trial.to_string(),
            message: other.to_string(),
        },
    }
}

/// Judge the criteria defined by a set of trial results.
pub fn judge_all(vessel: &Vessel, trials: &[TrialResult], standards: Selection) -> Vec<Verdict> {
    let judged: Vec<Judged> = trials
        .iter()
        .map(|t| Judged {
            trial: &t.spec,
            metrics: &t.metrics,
            l_over_v_s: vessel.ship_l_over_v_s(t.approach_speed_m_s),
        })
        .collect();
    criteria::evaluate(
        &judged,
        vessel.rudder.max_rad.to_degrees(),
        vessel.track_reach_limit_l,
        standards,
    )
}
