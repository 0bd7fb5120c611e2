//! IMO manoeuvrability criteria: MSC.137(76) (in force; decides the exit status)
//! and A.751(18) (the 1993 interim standards it superseded; reported beside it).
//!
//! A criterion is judged only from the trial that defines it: the turning
//! criteria from a turning circle at 35° (or the rudder's maximum when that is
//! smaller). Value ≤ limit passes; a value that could not be determined fails
//! as `not_determined`, with the reason.

pub mod limits;

use crate::trial::{Manoeuvre, Metrics, Side, TrialSpec};
use serde::Serialize;

/// Which standard.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, PartialOrd, Ord, Hash)]
pub enum Standard {
    /// IMO Resolution MSC.137(76), 2002.
    #[serde(rename = "MSC.137(76)")]
    Msc137,
    /// IMO Resolution A.751(18), 1993.
    #[serde(rename = "A.751(18)")]
    A751,
}

impl Standard {
    /// Display name, e.g. `MSC.137(76)`.
    pub fn name(self) -> &'static str {
        match self {
            Standard::Msc137 => "MSC.137(76)",
            Standard::A751 => "A.751(18)",
        }
    }

    /// Short prefix of criterion ids, e.g. `MSC.137`.
    pub fn id_prefix(self) -> &'static str {
        match self {
            Standard::Msc137 => "MSC.137",
            Standard::A751 => "A.751",
        }
    }
}

/// Outcome of one criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Value ≤ limit.
    Pass,
    /// Value > limit.
    Fail,
    /// The trial ran but the figure could not be determined; counts as a failure.
    NotDetermined,
    /// The trial that defines the criterion was not run; does not count.
    NotRun,
}

impl Status {
    /// Upper-case label for tables.
    pub fn label(self) -> &'static str {
        match self {
            Status::Pass => "PASS",
            Status::Fail => "FAIL",
            Status::NotDetermined => "NOT DETERMINED",
            Status::NotRun => "NOT RUN",
        }
    }
}

/// One criterion judged on one trial and side.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    /// Stable id, e.g. `MSC.137/5.3.1/advance`.
    pub id: String,
    /// Standard.
    pub standard: Standard,
    /// Clause, e.g. `5.3.1`.
    pub clause: &'static str,
    /// Trial name, e.g. `turning-35-starboard`.
    pub trial: String,
    /// Side.
    pub side: Side,
    /// Quantity judged (the metric name).
    pub quantity: &'static str,
    /// Value, or null when not determined.
    pub value: Option<f64>,
    /// Limit.
    pub limit: f64,
    /// Unit of value and limit.
    pub unit: &'static str,
    /// limit − value (positive passes), null when not determined.
    pub margin: Option<f64>,
    /// Outcome.
    pub status: Status,
    /// Why, when the status is not pass or fail.
    pub reason: Option<String>,
}

/// Which standards to judge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Selection {
    /// MSC.137(76) only.
    Msc137,
    /// A.751(18) only.
    A751,
    /// Both (default).
    Both,
}

impl Selection {
    /// The standards selected, MSC.137 first.
    pub fn standards(self) -> &'static [Standard] {
        match self {
            Selection::Msc137 => &[Standard::Msc137],
            Selection::A751 => &[Standard::A751],
            Selection::Both => &[Standard::Msc137, Standard::A751],
        }
    }
}

/// The standard turning-circle rudder angle: 35°, or the rudder's maximum when smaller.
pub fn standard_turning_rudder_deg(max_rudder_deg: f64) -> f64 {
    35f64.min(max_rudder_deg)
}

fn judge(
    standard: Standard,
    clause: &'static str,
    trial: &TrialSpec,
    quantity: &'static str,
    metrics: &Metrics,
    limit: f64,
    unit: &'static str,
) -> Verdict {
    let (value, status, reason) = match metrics.get(quantity) {
        Some(Ok(v)) => (
            Some(*v),
            if *v <= limit {
                Status::Pass
            } else {
                Status::Fail
            },
            None,
        ),
        Some(Err(why)) => (None, Status::NotDetermined, Some(why.clone())),
        None => (
            None,
            Status::NotDetermined,
            Some(format!("{quantity} was not measured")),
        ),
    };
    let short = quantity.trim_end_matches("_L").trim_end_matches("_deg");
    Verdict {
        id: format!("{}/{clause}/{short}", standard.id_prefix()),
        standard,
        clause,
        trial: trial.name.clone(),
        side: trial.side,
        quantity,
        value,
        limit,
        unit,
        margin: value.map(|v| limit - v),
        status,
        reason,
    }
}

/// Judge every criterion whose defining trial is among `results`.
pub fn evaluate(
    results: &[(&TrialSpec, &Metrics)],
    max_rudder_deg: f64,
    selection: Selection,
) -> Vec<Verdict> {
    let mut out = Vec::new();
    for &standard in selection.standards() {
        for (trial, metrics) in results {
            match trial.manoeuvre {
                Manoeuvre::Turning { rudder_rad } => {
                    let std_deg = standard_turning_rudder_deg(max_rudder_deg);
                    if (rudder_rad.to_degrees() - std_deg).abs() > 1e-6 {
                        continue;
                    }
                    out.push(judge(
                        standard,
                        "5.3.1",
                        trial,
                        "advance_L",
                        metrics,
                        limits::ADVANCE_L,
                        "L",
                    ));
                    out.push(judge(
                        standard,
                        "5.3.1",
                        trial,
                        "tactical_diameter_L",
                        metrics,
                        limits::TACTICAL_DIAMETER_L,
                        "L",
                    ));
                }
            }
        }
    }
    out
}

/// Whether the judged criteria of MSC.137(76) all pass (`not_run` does not count).
pub fn msc137_passes(verdicts: &[Verdict]) -> bool {
    verdicts
        .iter()
        .filter(|v| v.standard == Standard::Msc137)
        .all(|v| matches!(v.status, Status::Pass | Status::NotRun))
}
