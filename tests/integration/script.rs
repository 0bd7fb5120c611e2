//! Custom order scripts (`kind = "script"`): the same simulator loop as the standard trials,
//! so a script that spells out a standard trial gives its figures exactly; orders fire at
//! their heading or surge-speed trigger to round-off; and bad scripts are refused.

use crate::common;

use common::{get, run};
use seatrial::evaluate::{Options, run_file};
use seatrial::trial::{self, Manoeuvre, Side};
use std::path::Path;

fn load(body: &str) -> Result<trial::TrialFile, seatrial::Error> {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy("trials/vessels/kvlcc2.toml", dir.path().join("kvlcc2.toml")).unwrap();
    let p = dir.path().join("t.toml");
    std::fs::write(&p, format!("vessel = \"kvlcc2.toml\"\n{body}")).unwrap();
    trial::load(&p)
}

fn metrics(body: &str) -> seatrial::trial::Metrics {
    let tf = load(body).unwrap();
    let r = run_file(&tf, 0, &Options::default());
    assert!(r.error.is_none(), "{:?}", r.error);
    r.trials[0].metrics.clone()
}

/// "Rudder 35° at t = 0", ended at 90° and at 180° of heading change: the turning circle's
/// advance, transfer and tactical diameter, to round-off.
#[test]
fn a_script_of_a_turning_circle_gives_its_figures() {
    let v = common::vessel("kvlcc2");
    let turn = run(
        &v,
        Manoeuvre::Turning {
            rudder_rad: 35f64.to_radians(),
        },
        Side::Starboard,
    );
    let at = |deg: f64| {
        metrics(&format!(
            "[[trial]]\nkind = \"script\"\nduration_s = 2000\nend_heading_change_deg = {deg}\norder = [{{ at_s = 0, rudder_deg = 35 }}]\n"
        ))
    };
    let m90 = at(90.0);
    let m180 = at(180.0);
    assert!((get(&m90, "advance_L") - get(&turn, "advance_L")).abs() < 1e-9);
    assert!((get(&m90, "lateral_offset_L") - get(&turn, "transfer_L")).abs() < 1e-9);
    assert!((get(&m90, "end_time_s") - get(&turn, "time_to_90_s")).abs() < 1e-9);
    assert!((get(&m180, "lateral_offset_L") - get(&turn, "tactical_diameter_L")).abs() < 1e-9);
    assert!((get(&m180, "heading_change_deg") - 180.0).abs() < 1e-9);
}

/// A 10°/10° zig-zag written as a script fires its executes when the zig-zag does.
#[test]
fn a_script_of_a_zigzag_fires_at_its_executes() {
    let v = common::vessel("kvlcc2");
    let zz = run(
        &v,
        Manoeuvre::Zigzag {
            rudder_rad: 10f64.to_radians(),
            check_rad: 10f64.to_radians(),
            executes: 3,
        },
        Side::Starboard,
    );
    let m = metrics(
        "[[trial]]\nkind = \"script\"\nduration_s = 600\norder = [\n  { at_s = 0, rudder_deg = 10 },\n  { heading_change_deg = 10, rudder_deg = -10 },\n  { heading_change_deg = -10, rudder_deg = 10 },\n]\n",
    );
    assert!((get(&m, "order_2_s") - get(&zz, "execute_2_s")).abs() < 1e-9);
    assert!((get(&m, "order_3_s") - get(&zz, "execute_3_s")).abs() < 1e-9);
}

/// The bundled Williamson turns and the surge-speed trigger: the ship ends on the reciprocal
/// course; the port turn mirrors the starboard one only as far as the KVLCC2 is symmetric
/// (its C2 and γ_R asymmetries make it turn differently to each side); the engine is stopped
/// when the surge speed has fallen to 2 kn, exactly.
#[test]
fn williamson_turns_and_a_surge_trigger() {
    let tf = trial::load(Path::new("trials/kvlcc2-williamson.toml")).unwrap();
    let opts = Options::default();
    let r = run_file(&tf, 0, &opts);
    assert!(r.error.is_none());
    let (s, p, e) = (&r.trials[0], &r.trials[1], &r.trials[2]);
    assert_eq!(s.force_model, "mmg");
    assert_eq!(e.force_model, "low-speed");
    for (t, end) in [(s, -180.0), (p, 180.0)] {
        let m = &t.metrics;
        assert!((get(m, "heading_change_deg") - end).abs() < 1e-9);
        println!(
            "{}: order 2 at {:.1} s, order 3 at {:.1} s, back on the reciprocal course at {:.1} s, {:+.3} L off the original track",
            t.spec.name,
            get(m, "order_2_s"),
            get(m, "order_3_s"),
            get(m, "end_time_s"),
            get(m, "lateral_offset_L")
        );
        // The turn to starboard ends to starboard of the original track, and vice versa.
        assert!(get(m, "lateral_offset_L") * end < 0.0);
    }
    // The second order fired at exactly 60° off the original course.
    let track = s.track.as_ref().unwrap();
    let f = track.fired.iter().find(|f| f.order == 1).unwrap();
    let psi = track.samples[f.sample].state.psi.to_degrees();
    assert!((psi - 60.0).abs() < 1e-9, "{psi}");
    // Surge trigger: the engine order `stop` fired at u = 2 kn to round-off.
    let track = e.track.as_ref().unwrap();
    let f = track.fired.iter().find(|f| f.order == 1).unwrap();
    let u_kn = track.samples[f.sample].state.u / seatrial::units::KNOT_M_S;
    assert!((u_kn - 2.0).abs() < 1e-9, "{u_kn}");
    assert!(get(&e.metrics, "order_2_s") > 0.0);
}

#[test]
fn bad_scripts_are_refused() {
    let bad = |body: &str, expect: &[&str]| {
        let e = load(&format!("[[trial]]\nkind = \"script\"\n{body}"))
            .unwrap_err()
            .to_string();
        for x in expect {
            assert!(e.contains(x), "`{x}` not in: {e}");
        }
    };
    bad("duration_s = 100\n", &["`order = [ … ]`"]);
    bad("order = [{ at_s = 0, rudder_deg = 10 }]\n", &["`duration_s`"]);
    bad(
        "duration_s = 100\norder = [{ at_s = 0, heading_change_deg = 5, rudder_deg = 10 }]\n",
        &["trial[0].order[0]", "exactly one trigger"],
    );
    bad("duration_s = 100\norder = [{ at_s = 0 }]\n", &["expected an action"]);
    bad(
        "duration_s = 100\norder = [{ at_s = 0, rudder_deg = 40 }]\n",
        &["trial[0].order[0].rudder_deg", "±35"],
    );
    bad(
        "duration_s = 100\norder = [{ at_s = 0, port_engine = \"stop\", starboard_engine = \"stop\" }]\n",
        &["need a twin screw"],
    );
    bad(
        "duration_s = 100\norder = [{ at_s = 0, engine = \"full_astren\" }]\n",
        &["trial[0].order[0].engine", "did you mean `full_astern`"],
    );
    bad(
        "duration_s = 100\norder = [{ at_s = 0, rudder_dge = 10 }]\n",
        &["rudder_dge", "rudder_deg"],
    );
    bad(
        "duration_s = 100\nrudder_deg = 10\norder = [{ at_s = 0, rudder_deg = 10 }]\n",
        &["`rudder_deg` does not apply to a script"],
    );
    let e = load("[[trial]]\nkind = \"turning\"\nduration_s = 100\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("`duration_s` does not apply"), "{e}");
}

/// A.601's accelerating turn from rest (full ahead and hard over together): it runs on the
/// low-speed model from u = 0 and turns far tighter than the turn at full speed (the rudder
/// works in the propeller race before the hull has way on) — here 0.62 L of advance at 90°
/// against 3.08 L; and a script from rest without an engine order is refused.
#[test]
fn accelerating_turn_from_rest() {
    let tf = trial::load(Path::new("trials/kvlcc2-williamson.toml")).unwrap();
    let r = run_file(&tf, 0, &Options::default());
    let t = r.trials.iter().find(|t| t.spec.name == "accelerating-turn").unwrap();
    assert_eq!(t.force_model, "low-speed");
    let track = t.track.as_ref().unwrap();
    assert_eq!(track.samples[0].state.u, 0.0);
    let m = &t.metrics;
    let full = run(
        &common::vessel("kvlcc2"),
        Manoeuvre::Turning {
            rudder_rad: 35f64.to_radians(),
        },
        Side::Starboard,
    );
    println!(
        "accelerating turn: 90° at {:.0} s, advance {:.3} L, {:.2} kn; at full speed {:.3} L",
        get(m, "end_time_s"),
        get(m, "advance_L"),
        get(m, "speed_at_end_kn"),
        get(&full, "advance_L")
    );
    assert!(get(m, "advance_L") < 0.5 * get(&full, "advance_L"));
    assert!(get(m, "max_advance_L") >= get(m, "advance_L"));
    let e = load(
        "[[trial]]\nkind = \"script\"\nfrom_rest = true\nduration_s = 100\norder = [{ at_s = 0, rudder_deg = 35 }]\n",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("from rest needs an engine order"), "{e}");
}
