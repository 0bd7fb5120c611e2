//! MSC.137(76) §3: the standards apply to ships of 100 m and over and to chemical tankers and gas
//! carriers of any length, not to high-speed craft. Outside that scope the verdicts are advisory:
//! reported, never failing the vessel, the exit status or the JUnit report.

use assert_cmd::Command;

/// The example coaster (85 m) with its rudder cut to a tenth, so that criteria fail, and `extra`
/// in place of its ship type.
fn coaster(dir: &std::path::Path, ship_type: &str) -> std::path::PathBuf {
    let t = std::fs::read_to_string("trials/fleet/18-coaster.toml")
        .unwrap()
        .replacen("area_m2 = 10.1", "area_m2 = 1.01", 1)
        .replacen("ship_type = \"general-cargo\"", ship_type, 1);
    let p = dir.join("coaster.toml");
    std::fs::write(&p, t).unwrap();
    p
}

fn check(p: &std::path::Path, code: i32) -> (serde_json::Value, String) {
    let d = tempfile::tempdir().unwrap();
    let junit = d.path().join("r.xml");
    let out = Command::cargo_bin("seatrial")
        .unwrap()
        .arg("check")
        .arg(p)
        .args(["--format", "json", "--junit"])
        .arg(&junit)
        .assert()
        .code(code)
        .get_output()
        .clone();
    (
        serde_json::from_slice(&out.stdout).unwrap(),
        std::fs::read_to_string(junit).unwrap(),
    )
}

#[test]
fn a_ship_under_100_m_is_judged_but_not_gated() {
    let d = tempfile::tempdir().unwrap();
    let p = coaster(d.path(), "ship_type = \"general-cargo\"");
    let (j, junit) = check(&p, 0);
    let v = &j["vessels"][0];
    assert_eq!(v["msc137_applies"], false);
    assert!(v["applicability"].as_str().unwrap().contains("under 100 m"));
    assert_eq!(v["criteria_pass"], false, "the small rudder fails criteria");
    assert_eq!(v["pass"], true);
    assert!(v["criteria"].as_array().unwrap().iter().any(|c| c["status"] == "fail"));
    assert!(
        junit.contains("failures=\"0\"") && junit.contains("advisory fail"),
        "{junit}"
    );
    // The form says so.
    let out = Command::cargo_bin("seatrial")
        .unwrap()
        .arg("check")
        .arg(&p)
        .output()
        .unwrap();
    let s = String::from_utf8_lossy(&out.stdout);
    assert!(
        s.contains("the standards do not apply; verdicts advisory") && s.contains("FAIL (advisory, not gating)"),
        "{s}"
    );
}

#[test]
fn chemical_tankers_and_gas_carriers_are_in_scope_at_any_length() {
    let d = tempfile::tempdir().unwrap();
    for t in ["chemical-tanker", "gas-carrier"] {
        let p = coaster(d.path(), &format!("ship_type = \"{t}\""));
        let (j, junit) = check(&p, 1);
        assert_eq!(j["vessels"][0]["msc137_applies"], true, "{t}");
        assert_eq!(j["vessels"][0]["pass"], false);
        assert!(!junit.contains("failures=\"0\""), "{t}");
    }
    // A high-speed craft is outside whatever its length; a ship of 100 m and over is inside.
    let p = coaster(d.path(), "ship_type = \"high-speed-craft\"");
    assert_eq!(check(&p, 0).0["vessels"][0]["msc137_applies"], false);
    let (j, _) = check(std::path::Path::new("trials/vessels/kvlcc2.toml"), 0);
    assert_eq!(j["vessels"][0]["msc137_applies"], true);
}

#[test]
fn an_unknown_ship_type_is_refused_with_a_suggestion() {
    let d = tempfile::tempdir().unwrap();
    let p = coaster(d.path(), "ship_type = \"chemical-tankr\"");
    Command::cargo_bin("seatrial")
        .unwrap()
        .arg("validate")
        .arg(&p)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("`vessel.ship_type`"))
        .stderr(predicates::str::contains("did you mean \"chemical-tanker\""));
}
