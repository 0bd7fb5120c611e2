//! The terminal table: both sides side by side, then the verdicts.

use super::{base_name, label_and_unit};
use crate::criteria::{Standard, Status, Verdict};
use crate::evaluate::{TrialResult, VesselResult};
use crate::trial::Side;
use crate::units::to_kn;
use std::fmt::Write;

fn num(v: f64) -> String {
    let a = v.abs();
    if a >= 1000.0 {
        format!("{v:.0}")
    } else if a >= 100.0 {
        format!("{v:.1}")
    } else if a >= 10.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

/// The readable report of one vessel's trials.
pub fn vessel(v: &VesselResult) -> String {
    let mut o = String::new();
    let Some(ves) = &v.vessel else {
        if let Some(e) = &v.error {
            let _ = writeln!(o, "error: {e}");
        }
        return o;
    };
    let scale = if ves.scale_ratio == 1.0 {
        "full scale".to_string()
    } else {
        format!("model 1:{}", ves.scale_ratio)
    };
    let _ = writeln!(o, "{} ({scale}) — {}", ves.name, v.file);
    let _ = writeln!(
        o,
        "L_pp {} m, B {} m, d {} m, C_b {:.3}; test speed {:.2} kn; L/V at ship scale {:.1} s",
        num(ves.length_pp_m),
        num(ves.beam_m),
        num(ves.draught_m),
        ves.block_coefficient(),
        to_kn(ves.test_speed_m_s),
        ves.ship_l_over_v_s(ves.test_speed_m_s)
    );
    // Group trials by base name: one table per manoeuvre, port and starboard side by side.
    let mut groups: Vec<(&str, Vec<&TrialResult>)> = Vec::new();
    for t in &v.trials {
        let b = base_name(&t.spec.name);
        match groups.iter_mut().find(|(n, _)| *n == b) {
            Some((_, g)) => g.push(t),
            None => groups.push((b, vec![t])),
        }
    }
    for (name, trials) in &groups {
        let first = trials[0];
        let _ = writeln!(
            o,
            "\n{name}: {} at {:.2} kn, propeller {:.3} rps ({}), step {:.3} s",
            first.spec.manoeuvre.kind(),
            to_kn(first.approach_speed_m_s),
            first.propeller_rps,
            if first.rps_solved {
                "self-propulsion"
            } else {
                "given"
            },
            first.dt_s
        );
        let port = trials.iter().find(|t| t.spec.side == Side::Port);
        let stbd = trials.iter().find(|t| t.spec.side == Side::Starboard);
        let _ = writeln!(
            o,
            "  {:<34} {:>7} {:>12} {:>12}",
            "", "unit", "port", "starboard"
        );
        let mut notes: Vec<String> = Vec::new();
        for (key, _) in first.metrics.iter() {
            let (label, unit) = label_and_unit(key);
            let cell = |t: Option<&&TrialResult>, notes: &mut Vec<String>| match t
                .map(|t| (t.spec.side, t.metrics.get(key)))
            {
                Some((_, Some(Ok(x)))) => num(*x),
                Some((side, Some(Err(why)))) => {
                    let note = format!("{}: {why}", side.as_str());
                    if !notes.contains(&note) {
                        notes.push(note);
                    }
                    "n/d".to_string()
                }
                _ => "-".to_string(),
            };
            let p = cell(port, &mut notes);
            let s = cell(stbd, &mut notes);
            let _ = writeln!(o, "  {label:<34} {unit:>7} {p:>12} {s:>12}");
        }
        for n in notes {
            let _ = writeln!(o, "  n/d: {n}");
        }
        for t in trials {
            if let Some(p) = &t.track_csv {
                let _ = writeln!(o, "  track ({}): {p}", t.spec.side.as_str());
            }
        }
    }
    if !v.criteria.is_empty() {
        o.push_str(&criteria_table(&v.criteria));
    }
    if let Some(e) = &v.error {
        let _ = writeln!(o, "\nerror: {e}");
    }
    let verdict = if v.error.is_some() {
        "NOT EVALUATED"
    } else if v.pass() {
        "PASS"
    } else {
        "FAIL"
    };
    let _ = writeln!(
        o,
        "\nresult: {verdict} (MSC.137(76) decides; A.751(18) reported beside it)"
    );
    o
}

fn cell(v: Option<&Verdict>) -> String {
    match v {
        None => "-".into(),
        Some(v) => match (v.status, v.value) {
            (Status::Pass | Status::Fail, Some(x)) => format!("{} {}", num(x), v.status.label()),
            (s, _) => s.label().to_string(),
        },
    }
}

/// The criteria table: one row per criterion, port and starboard side by side.
pub fn criteria_table(verdicts: &[Verdict]) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "\n  {:<12} {:<8} {:<26} {:>10} {:>16} {:>16}",
        "criteria", "clause", "quantity", "limit", "port", "starboard"
    );
    let mut rows: Vec<(Standard, &str, &str, &str)> = Vec::new();
    for v in verdicts {
        let key = (v.standard, v.clause, v.quantity, base_name(&v.trial));
        if !rows.contains(&key) {
            rows.push(key);
        }
    }
    let mut reasons: Vec<String> = Vec::new();
    for (std, clause, q, trial) in rows {
        let find = |side| {
            verdicts.iter().find(|v| {
                v.standard == std
                    && v.clause == clause
                    && v.quantity == q
                    && base_name(&v.trial) == trial
                    && v.side == side
            })
        };
        let p = find(Side::Port);
        let s = find(Side::Starboard);
        let any = p.or(s).expect("row from a verdict");
        for v in [p, s].into_iter().flatten() {
            if let Some(r) = &v.reason
                && !reasons.contains(r)
            {
                reasons.push(r.clone());
            }
        }
        let (label, _) = label_and_unit(q);
        let _ = writeln!(
            o,
            "  {:<12} {:<8} {:<26} {:>10} {:>16} {:>16}",
            std.name(),
            clause,
            label,
            format!("≤ {} {}", num(any.limit), any.unit),
            cell(p),
            cell(s)
        );
    }
    for r in reasons {
        let _ = writeln!(o, "  note: {r}");
    }
    o
}
