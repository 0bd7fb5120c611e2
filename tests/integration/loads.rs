//! The textbook's anchoring example reproduced term by term from its own inputs.

use assert_cmd::Command;
use predicates::prelude::*;
use seatrial::loads;
use std::path::Path;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn textbook_anchoring_example() {
    let f = loads::load(Path::new("trials/vessels/seed-anchoring-example.toml")).unwrap();
    let r = loads::anchor(&f, 10.0, 1.38);
    // The book's figures, each to 0.1 %.
    for (got, book) in [
        (r.projected_area_m2, 91.6),
        (r.wind_pressure_pa, 64.5),
        (r.wind_force_n, 2954.1),
        (r.wetted_surface_m2, 1055.34),
        (r.current_force_n, 2663.7),
        (r.propeller_force_n, 1713.96),
        (r.total_n, 7331.96),
    ] {
        assert!(rel(got, book) < 1e-3, "{got} vs {book}");
    }
    // The book's addition slip: its three printed terms sum to 7331.76 N, not 7331.96 N.
    assert!((2954.1_f64 + 2663.7 + 1713.96 - 7331.76).abs() < 1e-9);
    assert!((r.total_n - (r.wind_force_n + r.current_force_n + r.propeller_force_n)).abs() < 1e-9);
}

/// With the δ = 0.84 the book prints: 1091.53 m² and a total of 7423.2 N.
#[test]
fn with_the_printed_block_coefficient() {
    let mut f = loads::load(Path::new("trials/vessels/seed-anchoring-example.toml")).unwrap();
    f.particulars.block_coefficient = 0.84;
    let r = loads::anchor(&f, 10.0, 1.38);
    assert!(rel(r.wetted_surface_m2, 1091.53) < 1e-4, "{}", r.wetted_surface_m2);
    assert!(rel(r.total_n, 7423.2) < 1e-3, "{}", r.total_n);
}

#[test]
fn loads_command() {
    Command::cargo_bin("seatrial")
        .unwrap()
        .args([
            "loads",
            "anchor",
            "trials/vessels/seed-anchoring-example.toml",
            "--wind-m-s",
            "10",
            "--current-m-s",
            "1.38",
        ])
        .assert()
        .code(0)
        .stdout(predicate::str::contains("2954.10"))
        .stdout(predicate::str::contains("1055.34"))
        .stdout(predicate::str::contains("1713.96"));
    Command::cargo_bin("seatrial")
        .unwrap()
        .args([
            "loads",
            "anchor",
            "trials/vessels/seed-anchoring-example.toml",
            "--wind-m-s",
            "-3",
            "--current-m-s",
            "1",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--wind-m-s"));
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("v.toml");
    let text = std::fs::read_to_string("trials/vessels/seed-anchoring-example.toml").unwrap();
    std::fs::write(&p, text.replace("draught_m = 2.5", "draught_m = 4.0")).unwrap();
    Command::cargo_bin("seatrial")
        .unwrap()
        .args(["loads", "anchor"])
        .arg(&p)
        .args(["--wind-m-s", "10", "--current-m-s", "1"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("`particulars.draught_m`"));
}

/// A loads-only file given to `check` (as `check trials/vessels/` finds both) says which command
/// takes it, instead of an unknown-field error on its `[anchoring]` or `[[weight]]` tables.
#[test]
fn a_loads_file_given_to_check_names_the_command_that_takes_it() {
    for (file, says) in [
        (
            "trials/vessels/seed-anchoring-example.toml",
            "this is an anchoring file (`[anchoring]`, no `[hull]`), not a vessel file: use `seatrial loads anchor`",
        ),
        (
            "trials/vessels/kvlcc2-loading.toml",
            "this is a hull girder file (`[[weight]]`, no `[hull]`), not a vessel file: use `seatrial loads bending`",
        ),
    ] {
        Command::cargo_bin("seatrial")
            .unwrap()
            .args(["check", file, "--quiet"])
            .assert()
            .code(2)
            .stderr(predicate::str::contains(says))
            .stderr(predicate::str::contains("unknown field").not());
    }
}
