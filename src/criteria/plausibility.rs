//! Plausibility of an estimated ship's figures: where the estimation's accuracy table
//! (`seatrial estimate --compare trials/vessels/reference/`) shows that a figure lies beyond what
//! every reference hull's measured set gives, the figure rests on estimated terms outside their
//! evidence, and the form says so (a warning, never a verdict).

use crate::trial::{Manoeuvre, Metrics, TrialSpec};
use crate::vessel::Vessel;

/// The largest steady drift angle \[deg\] of the 35° turn over the reference hulls' measured
/// sets (the KVLCC2's 18.96° to starboard, 19.24° to port; the Seiun Maru's 15.5°). Checked against
/// the reference files by a test.
pub const REFERENCE_MAX_DRIFT_DEG: f64 = 19.3;

/// The smallest speed ratio (steady speed over approach speed) of the 35° turn over the reference
/// hulls' measured sets (the KVLCC2's 0.383 to starboard; the Seiun Maru's 0.42). Checked
/// against the reference files by a test.
pub const REFERENCE_MIN_SPEED_RATIO: f64 = 0.38;

/// Whether the vessel's hull derivatives were estimated (not given).
pub fn hull_estimated(v: &Vessel) -> bool {
    v.estimated
        .iter()
        .any(|(f, _)| f == "hull.Y_v" || f == "hull.Y_vvv" || f.starts_with("hull.beta_polynomial."))
}

/// `x` at the resolution it is printed with (`per_unit` steps a unit), as the warning shows it.
fn printed(x: f64, per_unit: f64) -> f64 {
    (x * per_unit).round()
}

/// Warnings on an estimated ship's 35° turning figures beyond the reference hulls' range.
pub fn warnings<'a>(v: &Vessel, trials: impl IntoIterator<Item = (&'a TrialSpec, &'a Metrics)>) -> Vec<String> {
    if !hull_estimated(v) {
        return Vec::new();
    }
    let mut drift: Option<(f64, &str)> = None;
    let mut ratio: Option<(f64, &str)> = None;
    for (spec, metrics) in trials {
        let Manoeuvre::Turning { rudder_rad } = spec.manoeuvre else {
            continue;
        };
        if (rudder_rad.to_degrees() - 35.0).abs() > 0.5 {
            continue;
        }
        // The trial named is the first with the most extreme value as printed (0.1°, 0.001): a
        // later side only when it is further out at that resolution, so sides that agree but for
        // round-off (a rolling ship's, integrated both ways) always name the first.
        if let Some(d) = metrics.value("steady_drift_deg")
            && d > REFERENCE_MAX_DRIFT_DEG
            && drift.is_none_or(|(x, _)| printed(d, 1e1) > printed(x, 1e1))
        {
            drift = Some((d, &spec.name));
        }
        if let Some(s) = metrics.value("speed_ratio")
            && s < REFERENCE_MIN_SPEED_RATIO
            && ratio.is_none_or(|(x, _)| printed(s, 1e3) < printed(x, 1e3))
        {
            ratio = Some((s, &spec.name));
        }
    }
    let mut found = Vec::new();
    if let Some((d, name)) = drift {
        found.push(format!(
            "steady drift {d:.1}° in {name} (every reference hull's measured set: at most {REFERENCE_MAX_DRIFT_DEG}°)"
        ));
    }
    if let Some((s, name)) = ratio {
        found.push(format!(
            "speed ratio {s:.3} in {name} (every reference hull's measured set: at least {REFERENCE_MIN_SPEED_RATIO})"
        ));
    }
    if found.is_empty() {
        return Vec::new();
    }
    vec![format!(
        "implausible estimate: {}; the estimated nonlinear hull terms are outside the evidence of the accuracy \
         table (`seatrial estimate --compare trials/vessels/reference/`), so this estimate's turning figures and \
         overshoots are uncertain beyond their stated accuracy",
        found.join(" and ")
    )]
}
