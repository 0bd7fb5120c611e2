//! Hull girder loads (`seatrial loads bending`): the rule wave bending moments against a hand
//! calculation, the distribution factor at its break points, still-water loads of box barges
//! against closed forms, and bad input.

use crate::common;
use assert_cmd::Command;
use seatrial::loads::bending::{self, G};

/// Four significant figures.
fn sig4(got: f64, want: f64) {
    let scale = 10f64.powi(want.abs().log10().floor() as i32 - 3);
    assert!((got - want).abs() <= 0.5 * scale, "{got} vs {want}");
}

/// By hand: C(150) = 10.75 − 1.5^1.5 = 8.913; M_hog = 0.19·8.913·150²·25·0.7 = 6.668·10⁵ kN·m,
/// M_sag = −0.11·8.913·150²·25·1.4 = −7.721·10⁵ kN·m; at 320 m, C = 10.75, B 58 m, C_b 0.81:
/// 9.826·10⁶ and −1.060·10⁷ kN·m. C_b below 0.6 is taken as 0.6.
#[test]
fn rule_wave_moments_by_hand() {
    let r = bending::rule_wave(150.0, 25.0, 0.7).unwrap();
    sig4(r.wave_coefficient, 8.913);
    sig4(r.hogging_knm, 6.668e5);
    sig4(r.sagging_knm, -7.721e5);
    let r = bending::rule_wave(320.0, 58.0, 0.81).unwrap();
    sig4(r.wave_coefficient, 10.75);
    sig4(r.hogging_knm, 9.826e6);
    sig4(r.sagging_knm, -1.060e7);
    let low = bending::rule_wave(150.0, 25.0, 0.5).unwrap();
    assert_eq!(low.block_coefficient, 0.6);
    assert!(bending::rule_wave(80.0, 15.0, 0.7).is_none());
    assert!(bending::rule_wave(510.0, 70.0, 0.7).is_none());
}

/// The wave coefficient at its break points (continuous at 300 and 350 m) and the
/// distribution factor at its own.
#[test]
fn break_points() {
    let c = |l| bending::wave_coefficient(l).unwrap();
    sig4(c(90.0), 7.707);
    sig4(c(300.0), 10.75);
    sig4(c(350.0), 10.75);
    sig4(c(400.0), 10.56);
    sig4(c(500.0), 9.750);
    assert!((c(300.0 - 1e-9) - c(300.0 + 1e-9)).abs() < 1e-9);
    assert!((c(350.0 - 1e-9) - c(350.0 + 1e-9)).abs() < 1e-9);
    let m = bending::distribution_factor;
    assert_eq!(
        (m(0.0), m(0.2), m(0.4), m(0.5), m(0.65), m(1.0)),
        (0.0, 0.5, 1.0, 1.0, 1.0, 0.0)
    );
    assert!((m(0.825) - 0.5).abs() < 1e-12);
}

fn barge(weights: &str, extra: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("barge.toml");
    std::fs::write(
        &p,
        format!(
            "[vessel]\nname = \"box barge\"\n\n[particulars]\nlength_pp_m = 100.0\nbeam_m = 20.0\ndraught_m = 5.0\n\
             block_coefficient = 1.0\nlcg_m = 0.0\nwater_density_kg_m3 = 1025.0\n{extra}\n{weights}"
        ),
    )
    .unwrap();
    (d, p)
}

/// A box barge loaded uniformly floats without shear or bending anywhere (to round-off).
#[test]
fn uniformly_loaded_box_barge_does_not_bend() {
    let (_d, p) = barge(
        "[[weight]]\nname = \"uniform\"\nmass_t = 10250.0\nfrom_m = 0.0\nto_m = 100.0\n",
        "",
    );
    let (f, warnings) = bending::load(&p).unwrap();
    assert!(warnings.iter().all(|w| !w.contains("weights")), "{warnings:?}");
    let s = bending::compute(&f).still.unwrap();
    let scale = s.weight_kn * 100.0;
    for (v, m) in s.shear_kn.iter().zip(&s.moment_knm) {
        assert!(v.abs() <= 1e-9 * s.weight_kn, "{v}");
        assert!(m.abs() <= 1e-9 * scale, "{m}");
    }
}

/// A box barge whose whole weight P is one point load amidships floats on a uniform buoyancy
/// P/L: the shear is −P x/L ahead of the load (a triangle, jumping by P at it), the moment the
/// parabola −P x²/(2L), −P L/8 amidships (sagging); both integrals close at the fore end.
#[test]
fn point_load_amidships_gives_the_closed_form() {
    let (_d, p) = barge(
        "[[weight]]\nname = \"point\"\nmass_t = 10250.0\nfrom_m = 50.0\nto_m = 50.0\n",
        "",
    );
    let (f, _) = bending::load(&p).unwrap();
    let s = bending::compute(&f).still.unwrap();
    let (l, pkn) = (100.0, 10250.0 * G);
    for (i, &x) in s.x_m.iter().enumerate() {
        let xa = if x <= 50.0 { x } else { l - x };
        let want_m = -pkn * xa * xa / (2.0 * l);
        assert!(
            (s.moment_knm[i] - want_m).abs() <= 1e-9 * pkn * l,
            "x {x}: {} vs {want_m}",
            s.moment_knm[i]
        );
        if x < 50.0 {
            assert!((s.shear_kn[i] + pkn * x / l).abs() <= 1e-9 * pkn, "x {x}");
        }
    }
    let ((_, _), (sag, at), _) = s.extremes();
    assert!((sag + pkn * l / 8.0).abs() <= 1e-9 * pkn * l && (at - 50.0).abs() < 1e-9);
    let (cv, cm) = s.closing();
    assert!(cv < 1e-9 && cm < 1e-9, "{cv} {cm}");
}

/// With a sectional-area curve the integrals still close, to the stated 1e-4 of the largest.
#[test]
fn the_bundled_loading_condition_closes() {
    let (f, warnings) = bending::load(std::path::Path::new("trials/vessels/kvlcc2-loading.toml")).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    let b = bending::compute(&f);
    let s = b.still.unwrap();
    let (cv, cm) = s.closing();
    println!("closing: shear {cv:.2e}, moment {cm:.2e}");
    assert!(cv < 1e-4 && cm < 1e-4);
    // A full tanker sags in still water; its rule wave moments are the KVLCC2's.
    let ((_, _), (sag, at), _) = s.extremes();
    assert!(sag < 0.0 && (0.3..0.7).contains(&(at / 320.0)), "{sag} at {at}");
    assert!(b.rule.is_some());
}

fn refused(p: &std::path::Path, expect: &[&str]) {
    common::refused_by_binary(&["loads".as_ref(), "bending".as_ref(), p.as_os_str()], expect);
}

#[test]
fn bad_bending_input() {
    // A weight item outside the hull.
    let (_d, p) = barge(
        "[[weight]]\nname = \"overhang\"\nmass_t = 10250.0\nfrom_m = 0.0\nto_m = 120.0\n",
        "",
    );
    refused(&p, &["barge.toml:", "`weight[0].to_m`", "inside the hull"]);
    // Weights that do not add up to the displacement (refused beyond 2 %).
    let (_d, p) = barge(
        "[[weight]]\nname = \"light\"\nmass_t = 9000.0\nfrom_m = 0.0\nto_m = 100.0\n",
        "",
    );
    refused(&p, &["`weight`", "add up to the displacement", "10250 t", "9000 t"]);
    // A ship outside the rule's length: a warning with file, line and field; still water computed.
    let (_d, p) = barge(
        "[[weight]]\nname = \"uniform\"\nmass_t = 10250.0\nfrom_m = 0.0\nto_m = 100.0\n",
        "",
    );
    let text = std::fs::read_to_string(&p)
        .unwrap()
        .replace("length_pp_m = 100.0", "length_pp_m = 80.0")
        .replace("to_m = 100.0", "to_m = 80.0")
        .replace("mass_t = 10250.0", "mass_t = 8200.0");
    std::fs::write(&p, text).unwrap();
    let out = Command::cargo_bin("seatrial")
        .unwrap()
        .args(["loads", "bending"])
        .arg(&p)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(
        err.contains("barge.toml:5:") && err.contains("`particulars.length_pp_m`") && err.contains("90–500 m"),
        "{err}"
    );
    // A malformed sectional-area curve.
    let (_d, p) = barge(
        "[[weight]]\nname = \"uniform\"\nmass_t = 10250.0\nfrom_m = 0.0\nto_m = 100.0\n",
        "\n[hull_girder]\nsectional_area = [[0.0, 100.0], [0.0, 100.0]]\n",
    );
    refused(&p, &["hull_girder.sectional_area[1]", "x increasing"]);
}

/// `--svg` writes the figure: loads, shear and moment with the rule envelopes.
#[test]
fn the_figure_is_written() {
    let d = tempfile::tempdir().unwrap();
    let svg = d.path().join("bending.svg");
    let out = Command::cargo_bin("seatrial")
        .unwrap()
        .args([
            "loads",
            "bending",
            "trials/vessels/kvlcc2-loading.toml",
            "--format",
            "json",
            "--svg",
        ])
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["rule_wave"]["standard"], "IACS UR S11");
    assert_eq!(doc["stations"].as_array().unwrap().len(), 21);
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "weight",
        "buoyancy",
        "still-water shear force",
        "rule wave hogging (UR S11)",
    ] {
        assert!(text.contains(label), "{label}");
    }
}
