//! Loops that multiply runs over one vessel: the standard programme against GM (the question a
//! designer asks first of a rolling ship). Each point runs on the fleet's pool
//! ([`crate::pool::in_pool`]), results in the order of the values, so they never depend on
//! the number of threads.

use crate::evaluate::{Options, VesselResult, run_specs};
use crate::trial::{self, Side, TrialSpec};
use crate::vessel::Vessel;

/// One GM of a sweep: the figures a designer compares, from the standard programme's
/// starboard runs (port mirrors them for a symmetric ship).
#[derive(Debug, Clone, PartialEq)]
pub struct GmPoint {
    /// GM \[m\].
    pub gm_m: f64,
    /// KG \[m\] at that GM (KM held), when the file gives KG.
    pub kg_m: Option<f64>,
    /// Natural roll period \[s\], for a rolling ship.
    pub roll_period_s: Option<f64>,
    /// The 35° turning circle's advance \[L\].
    pub advance_l: Option<f64>,
    /// Its tactical diameter \[L\].
    pub tactical_diameter_l: Option<f64>,
    /// Its steady heel \[deg\], outward.
    pub steady_heel_deg: Option<f64>,
    /// Its largest outward heel \[deg\].
    pub peak_heel_deg: Option<f64>,
    /// The 10°/10° zig-zag's first overshoot \[deg\].
    pub first_overshoot_10_deg: Option<f64>,
    /// Its second overshoot \[deg\].
    pub second_overshoot_10_deg: Option<f64>,
    /// The 20°/20° zig-zag's first overshoot \[deg\].
    pub first_overshoot_20_deg: Option<f64>,
    /// The 2008 IS Code's static heel on turning \[deg\].
    pub static_heel_deg: Option<f64>,
    /// Why the point has no figures (a run that diverged, a bad value).
    pub error: Option<String>,
}

/// Run the standard programme's starboard trials at every GM of `values` (m), in that order
/// (the figures of a point are those; a port run or the crash stop has none to give it).
pub fn gm(v: &Vessel, values: &[f64], opts: &Options, jobs: usize) -> Vec<GmPoint> {
    let items: Vec<(usize, f64)> = values.iter().copied().enumerate().collect();
    crate::pool::in_pool(jobs, items, &|(i, gm)| point(v, i, gm, opts))
}

fn point(v: &Vessel, index: usize, gm_m: f64, opts: &Options) -> GmPoint {
    let empty = |error: String| GmPoint {
        gm_m,
        kg_m: None,
        roll_period_s: None,
        advance_l: None,
        tactical_diameter_l: None,
        steady_heel_deg: None,
        peak_heel_deg: None,
        first_overshoot_10_deg: None,
        second_overshoot_10_deg: None,
        first_overshoot_20_deg: None,
        static_heel_deg: None,
        error: Some(error),
    };
    let w = match v.with_gm(gm_m) {
        Ok(w) => w,
        Err(e) => return empty(e),
    };
    // The figures below are the starboard runs': the standard programme's to starboard, its
    // zig-zags ended at their last judged overshoot (the figures the same to the last bit).
    let specs: Vec<TrialSpec> = trial::judged_programme(w.rudder.max_rad.to_degrees())
        .into_iter()
        .filter(|s| s.side == Side::Starboard)
        .collect();
    let calm = crate::physics::environment::Environment::default();
    let r: VesselResult = run_specs(&w, &specs, w.test_speed_m_s, None, &calm, index, opts);
    if let Some(e) = &r.error {
        return empty(e.message.clone());
    }
    let figure = |trial: &str, key: &str| {
        r.trials
            .iter()
            .find(|t| t.spec.name == trial)
            .and_then(|t| t.metrics.value(key))
    };
    GmPoint {
        gm_m,
        kg_m: w.roll_stability.as_ref().and_then(|s| s.kg_m),
        roll_period_s: w.roll_period_s(),
        advance_l: figure("turning-35-starboard", "advance_L"),
        tactical_diameter_l: figure("turning-35-starboard", "tactical_diameter_L"),
        steady_heel_deg: figure("turning-35-starboard", "steady_heel_deg"),
        peak_heel_deg: figure("turning-35-starboard", "largest_outward_heel_deg"),
        first_overshoot_10_deg: figure("zigzag-10-10-starboard", "first_overshoot_deg"),
        second_overshoot_10_deg: figure("zigzag-10-10-starboard", "second_overshoot_deg"),
        first_overshoot_20_deg: figure("zigzag-20-20-starboard", "first_overshoot_deg"),
        static_heel_deg: match crate::criteria::heel_on_turning::check(&w) {
            crate::criteria::heel_on_turning::HeelOnTurning::Checked(s) => s.heel_deg,
            crate::criteria::heel_on_turning::HeelOnTurning::NotChecked(_) => None,
        },
        error: None,
    }
}
