//! The CI gate: every criterion is always present whatever the rudder can do, the verdict line
//! names the standard that decides (or says nothing was judged), and JUnit is written the way
//! CI servers read it.

use assert_cmd::Command;

fn seatrial() -> Command {
    Command::cargo_bin("seatrial").unwrap()
}

/// A copy of the bundled KVLCC2 with another hard-over angle.
fn with_max_rudder(dir: &std::path::Path, max_deg: f64) -> std::path::PathBuf {
    let text = std::fs::read_to_string("trials/vessels/kvlcc2.toml").unwrap();
    let edited = text.replace("max_deg = 35.0", &format!("max_deg = {max_deg}"));
    assert_ne!(text, edited);
    let p = dir.join(format!("kvlcc2-max-{max_deg}.toml"));
    std::fs::write(&p, edited).unwrap();
    p
}

#[test]
fn every_criterion_is_present_whatever_the_rudder_reaches() {
    let d = tempfile::tempdir().unwrap();
    let mut counts = Vec::new();
    for max in [35.0, 20.0, 15.0, 9.5] {
        let v = with_max_rudder(d.path(), max);
        let xml = d.path().join(format!("{max}.xml"));
        let out = seatrial()
            .arg("check")
            .arg(&v)
            .args(["--format", "json", "--junit"])
            .arg(&xml)
            .output()
            .unwrap();
        let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let crit = doc["vessels"][0]["criteria"].as_array().unwrap().clone();
        counts.push(crit.len());
        let status = |clause: &str| -> Vec<String> {
            crit.iter()
                .filter(|c| c["clause"] == clause)
                .map(|c| c["status"].as_str().unwrap().to_string())
                .collect()
        };
        // 5.3.3.3 is the 20°/20° zig-zag's; 5.3.2, 5.3.3.1 and 5.3.3.2 the 10°/10°'s.
        let not_run_20 = max < 20.0;
        let not_run_10 = max < 10.0;
        for (clause, expect_not_run) in [
            ("5.3.3.3", not_run_20),
            ("5.3.3.1", not_run_10),
            ("5.3.3.2", not_run_10),
            ("5.3.2", not_run_10),
        ] {
            let s = status(clause);
            assert_eq!(s.len(), 4, "{max}: {clause} on both sides and both standards: {s:?}");
            assert_eq!(
                s.iter().all(|x| x == "not_run"),
                expect_not_run,
                "{max}: {clause} {s:?}"
            );
        }
        for c in crit.iter().filter(|c| c["status"] == "not_run") {
            let why = c["reason"].as_str().unwrap();
            assert!(why.contains("needs") && why.contains(&format!("{max:.1}°")), "{why}");
        }
        // The same rows reach the text form, the Markdown form and JUnit.
        let text = String::from_utf8(seatrial().arg("check").arg(&v).output().unwrap().stdout).unwrap();
        let md = String::from_utf8(
            seatrial()
                .arg("check")
                .arg(&v)
                .args(["--format", "markdown"])
                .output()
                .unwrap()
                .stdout,
        )
        .unwrap();
        for clause in ["5.3.1", "5.3.2", "5.3.3.1", "5.3.3.2", "5.3.3.3", "5.3.4"] {
            assert!(text.contains(clause) && md.contains(clause), "{max}: {clause}");
        }
        if not_run_20 {
            assert!(md.contains("NOT RUN") || md.contains("not run"), "{max}");
        }
        let junit = quick_junit::Report::deserialize_from_str(&std::fs::read_to_string(&xml).unwrap()).unwrap();
        assert_eq!(junit.test_suites[0].test_cases.len(), crit.len());
    }
    assert!(counts.iter().all(|&n| n == counts[0]), "{counts:?}");
}

#[test]
fn the_verdict_line_names_the_deciding_standard() {
    let line = |args: &[&str]| {
        let out = seatrial().args(args).output().unwrap();
        let text = String::from_utf8(out.stdout).unwrap();
        text.lines().rfind(|l| l.starts_with("result:")).unwrap().to_string()
    };
    let zz = ["run", "trials/kvlcc2-zigzag.toml", "--no-tracks", "--standard"];
    let with = |s: &'static str| [&zz[..], &[s]].concat();
    assert_eq!(line(&with("msc137")), "result: PASS (MSC.137(76) decides)");
    assert_eq!(
        line(&with("a751")),
        "result: PASS (A.751(18) decides, the only standard selected)"
    );
    assert_eq!(
        line(&with("both")),
        "result: PASS (MSC.137(76) decides; A.751(18) is reported beside it)"
    );
    let spin = line(&["run", "trials/twin-screw-spin.toml", "--no-tracks"]);
    assert!(spin.starts_with("result: NO CRITERION JUDGED"), "{spin}");
    // Nothing judged is not a failure.
    seatrial()
        .args(["run", "trials/twin-screw-spin.toml", "--no-tracks", "-q"])
        .assert()
        .code(0);
}

#[test]
fn junit_classnames_have_no_dots_and_times_are_zero() {
    let d = tempfile::tempdir().unwrap();
    let xml = d.path().join("r.xml");
    seatrial()
        .args(["check", "trials/fleet/", "-q", "--junit"])
        .arg(&xml)
        .assert()
        .code(1);
    let text = std::fs::read_to_string(&xml).unwrap();
    let report = quick_junit::Report::deserialize_from_str(&text).expect("a JUnit reader parses it");
    let mut n = 0;
    for s in &report.test_suites {
        for c in &s.test_cases {
            let class = c.classname.as_ref().map(|x| x.as_str().to_string()).unwrap_or_default();
            assert!(!class.contains('.'), "{class}");
            assert!(
                ["MSC_137_76", "A_751_18", "seatrial_input"].contains(&class.as_str()),
                "{class}"
            );
            assert_eq!(c.time, Some(std::time::Duration::ZERO));
            n += 1;
        }
    }
    assert!(n > 400, "{n} testcases");
}
