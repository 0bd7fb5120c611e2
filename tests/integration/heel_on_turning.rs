//! The 2008 IS Code's heel on turning (Part A, 3.1, passenger ships), against a hand
//! calculation, with a GZ curve against the wall-sided lever, and its bad input.

use crate::common;

use std::path::Path;

fn check_json(file: &Path) -> (i32, serde_json::Value) {
    let out = assert_cmd::Command::cargo_bin("seatrial")
        .unwrap()
        .args(["check", "--format", "json"])
        .arg(file)
        .output()
        .unwrap();
    (out.status.code().unwrap(), serde_json::from_slice(&out.stdout).unwrap())
}

/// The formula by hand: M_R = 0.200 V0²/L_WL Δ (KG − d/2) [kN·m, t], lever M_R/(gΔ), and the
/// wall-sided heel sin φ (GM + ½BM tan²φ) = lever by bisection.
/// A loading condition for the hand calculation: ρ, ∇, V0 [kn], L_WL, KG, d, GM, KB.
struct Condition(f64, f64, f64, f64, f64, f64, f64, f64);

fn by_hand(c: Condition) -> (f64, f64) {
    let Condition(rho, vol, v0_kn, lwl, kg, d, gm, kb) = c;
    let delta = rho / 1000.0 * vol;
    let v0 = v0_kn * 1852.0 / 3600.0;
    let m_r = 0.2 * v0 * v0 / lwl * delta * (kg - d / 2.0);
    let lever = m_r / (9.81 * delta);
    let bm = kg + gm - kb;
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid.sin() * (gm + 0.5 * bm * mid.tan().powi(2)) > lever {
            hi = mid
        } else {
            lo = mid
        }
    }
    (m_r, lo.to_degrees())
}

#[test]
fn the_static_heel_matches_a_hand_calculation_to_four_figures() {
    // The Son & Nomoto container ship: ∇ 21 222 m³, V0 7.0 m/s (13.607 kn), L_WL 175 m, KG 10.09 m,
    // d 8.5 m, GM 0.3 m, KB 4.6154 m.
    let (code, j) = check_json(Path::new("trials/vessels/container-son-nomoto.toml"));
    assert_eq!(code, 0);
    let h = &j["vessels"][0]["heel_on_turning"];
    let (m_r, heel) = by_hand(Condition(1025.0, 21222.0, 13.607, 175.0, 10.09, 8.5, 0.3, 4.6154));
    println!("M_R {m_r:.1} kN·m, heel {heel:.4}° (hand); {h}");
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    assert!(rel(h["heeling_moment_kNm"].as_f64().unwrap(), m_r) < 5e-5);
    assert!(rel(h["static_heel_deg"].as_f64().unwrap(), heel) < 5e-5);
    assert_eq!(h["righting_lever"], "wall-sided");
    assert_eq!(h["judged"], false, "a container ship: advisory");
    // The ro-pax ferry is a passenger ship: judged.
    let (code, j) = check_json(Path::new("trials/vessels/ropax-ferry-roll.toml"));
    let h = &j["vessels"][0]["heel_on_turning"];
    let (_, heel) = by_hand(Condition(
        1025.0,
        0.6 * 150.0 * 25.0 * 5.8,
        18.5,
        155.0,
        13.1,
        5.8,
        2.0,
        3.07,
    ));
    assert!(
        rel(h["static_heel_deg"].as_f64().unwrap(), heel) < 5e-5,
        "{h} against {heel}"
    );
    assert_eq!(h["judged"], true);
    assert_eq!(h["within_limit"], true);
    assert_eq!(code, if j["pass"] == true { 0 } else { 1 });
    // A 3-DOF file without [roll] has no such record.
    let (_, j) = check_json(Path::new("trials/vessels/kvlcc2.toml"));
    assert!(j["vessels"][0].get("heel_on_turning").is_none());
}

fn ferry_with(roll: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("trials/vessels/ropax-ferry-roll.toml").unwrap();
    let cut = text.rfind("\n[roll]").unwrap() + 1;
    let f = dir.path().join("v.toml");
    std::fs::write(&f, format!("{}{roll}", &text[..cut])).unwrap();
    (dir, f)
}

#[test]
fn a_gz_curve_agrees_with_the_wall_sided_lever_at_small_angles_and_a_failing_heel_keeps_the_exit_status() {
    let (gm, kg, kb) = (2.0_f64, 13.1_f64, 3.07_f64);
    let bm = kg + gm - kb;
    let points: Vec<String> = (0..=40)
        .map(|k| {
            let deg = 0.5 * k as f64;
            let phi = deg.to_radians();
            format!("[{deg}, {:.6}]", phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2)))
        })
        .collect();
    let base = "[roll]\nmetacentric_height_m = 2.0\nkg_m = 13.1\nservice_speed_kn = 18.5\nwaterline_length_m = 155.0\n";
    let (_d1, curve) = ferry_with(&format!("{base}gz_curve = [{}]\n", points.join(", ")));
    let (_d2, wall) = ferry_with(&format!("{base}kb_m = 3.07\n"));
    let (_, a) = check_json(&curve);
    let (_, b) = check_json(&wall);
    let (ha, hb) = (&a["vessels"][0]["heel_on_turning"], &b["vessels"][0]["heel_on_turning"]);
    assert_eq!(ha["righting_lever"], "gz-curve");
    let (x, y) = (
        ha["static_heel_deg"].as_f64().unwrap(),
        hb["static_heel_deg"].as_f64().unwrap(),
    );
    println!("GZ curve {x:.4}°, wall-sided {y:.4}°");
    assert!((x - y).abs() < 0.01, "{x} against {y}");
    // A low-GM, high-KG ferry fails the heel criterion; the MSC.137 exit status does not move.
    let (_d3, low) = ferry_with(
        "[roll]\nmetacentric_height_m = 0.3\nkg_m = 14.8\nkb_m = 3.07\nservice_speed_kn = 18.5\nwaterline_length_m = 155.0\n",
    );
    let (code, j) = check_json(&low);
    let h = &j["vessels"][0]["heel_on_turning"];
    assert_eq!(h["within_limit"], false, "{h}");
    let (code_ref, j_ref) = check_json(&wall);
    assert_eq!((code, &j["pass"]), (code_ref, &j_ref["pass"]));
}

#[test]
fn bad_stability_data_is_refused_with_file_line_and_field() {
    let base = "[roll]\nmetacentric_height_m = 2.0\nkg_m = 13.1\n";
    for (extra, expect) in [
        ("gz_curve = [[1.0, 0.0], [10.0, 0.35]]\n", "start at [0, 0]"),
        ("gz_curve = [[0.0, 0.0], [10.0, 0.35], [5.0, 0.2]]\n", "increasing"),
        ("gz_curve = [[0.0, 0.0], [10.0, 0.5]]\n", "within 5 % of GM"),
    ] {
        let (_d, f) = ferry_with(&format!("{base}{extra}"));
        common::refused_by_binary(
            &["validate".as_ref(), f.as_os_str()],
            &["v.toml:", "roll.gz_curve", expect],
        );
    }
    let (_d, f) = ferry_with("[roll]\nmetacentric_height_m = 2.0\nkg_m = -1.0\n");
    common::refused_by_binary(&["validate".as_ref(), f.as_os_str()], &["v.toml:", "roll.kg_m"]);
    let (_d, f) = ferry_with("[roll]\nmetacentric_height_m = -0.5\n");
    common::refused_by_binary(
        &["validate".as_ref(), f.as_os_str()],
        &["v.toml:", "roll.metacentric_height_m"],
    );
    let (_d, f) = ferry_with("[roll]\nmetacentric_height_m = 2.0\nkg_m = 13.1\nkb_m = 20.0\n");
    common::refused_by_binary(&["validate".as_ref(), f.as_os_str()], &["roll.kb_m"]);
}
