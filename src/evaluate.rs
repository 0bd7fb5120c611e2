//! Running trials on a vessel and judging them: the glue between the trial,
//! simulator and criteria modules. Nothing here formats output.

use crate::criteria::{self, Selection, Verdict};
use crate::error::{Error, InputError};
use crate::physics::{ShipModel, State};
use crate::sim::{self, Settings, track::Track};
use crate::trial::{Manoeuvre, Metrics, TrialFile, TrialSpec, turning};
use crate::units::KNOT_M_S;
use crate::vessel::Vessel;

/// Options of an evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Time step as a fraction of L/U.
    pub step_l_over_u: f64,
    /// Which standards to judge.
    pub standards: Selection,
    /// Keep each trial's track (for CSV output and plots).
    pub keep_tracks: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            step_l_over_u: sim::DEFAULT_STEP_L_OVER_U,
            standards: Selection::Both,
            keep_tracks: true,
        }
    }
}

/// One trial's outcome.
#[derive(Debug, Clone)]
pub struct TrialResult {
    /// The trial.
    pub spec: TrialSpec,
    /// Approach speed [m/s].
    pub approach_speed_m_s: f64,
    /// Propeller revolutions at the approach [1/s].
    pub propeller_rps: f64,
    /// Whether the revolutions were solved (self-propulsion) or given.
    pub rps_solved: bool,
    /// The time limit used [s].
    pub time_limit_s: f64,
    /// The time step used [s].
    pub dt_s: f64,
    /// Figures.
    pub metrics: Metrics,
    /// The track, when kept.
    pub track: Option<Track>,
    /// Path of the written CSV track relative to the output root, when written.
    pub track_csv: Option<String>,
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
}

impl VesselResult {
    /// Whether every judged MSC.137(76) criterion passed and nothing went wrong.
    pub fn pass(&self) -> bool {
        self.error.is_none() && criteria::msc137_passes(&self.criteria)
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
    let initial = State {
        u: approach_speed_m_s,
        ..State::default()
    };
    let (time_limit, track) = match spec.manoeuvre {
        Manoeuvre::Turning { rudder_rad } => {
            let program = turning::plan(rudder_rad, spec.side);
            let limit = spec
                .time_limit_s
                .unwrap_or(turning::DEFAULT_TIME_LIMIT_L_OVER_U * l_over_u);
            let settings = Settings {
                dt_s: dt,
                time_limit_s: limit,
                approach_speed_m_s,
            };
            let mut stop = turning::stop_rule(spec.side, l, approach_speed_m_s);
            let track = sim::run(model, initial, rps, &program, &settings, &mut stop)?;
            (limit, track)
        }
    };
    let metrics = match spec.manoeuvre {
        Manoeuvre::Turning { .. } => turning::measure(&track, spec.side, model, time_limit),
    };
    Ok(TrialResult {
        spec: spec.clone(),
        approach_speed_m_s,
        propeller_rps: rps,
        rps_solved: solved,
        time_limit_s: time_limit,
        dt_s: dt,
        metrics,
        track: opts.keep_tracks.then_some(track),
        track_csv: None,
    })
}

/// Run every trial of a trial file and judge the criteria.
pub fn run_file(tf: &TrialFile, index: usize, opts: &Options) -> VesselResult {
    let model = ShipModel::new(&tf.vessel);
    let speed = tf
        .conditions
        .approach_speed_m_s
        .unwrap_or(tf.vessel.test_speed_m_s);
    let mut out = VesselResult {
        index,
        file: tf.vessel.file.clone(),
        vessel: Some(tf.vessel.clone()),
        trials: Vec::new(),
        criteria: Vec::new(),
        error: None,
    };
    for spec in &tf.trials {
        match run_trial(&model, spec, speed, tf.conditions.propeller_rps, opts) {
            Ok(r) => out.trials.push(r),
            Err(e) => {
                out.error = Some(error_record(&e, &tf.vessel.file, &spec.name));
                return out;
            }
        }
    }
    let pairs: Vec<(&TrialSpec, &Metrics)> =
        out.trials.iter().map(|t| (&t.spec, &t.metrics)).collect();
    out.criteria = criteria::evaluate(
        &pairs,
        tf.vessel.rudder.max_rad.to_degrees(),
        opts.standards,
    );
    out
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
