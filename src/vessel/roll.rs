//! `[roll]`: the transverse stability of the file's loading condition — GM, and for the 2008 IS
//! Code's heel on turning KG, the service speed, the waterline length and a righting-lever
//! curve or KB (docs/methods.md §F1).

use super::RollStability;
use super::schema::VesselFile;
use crate::input::{Bound, Checker};
use crate::units::KNOT_M_S;

/// How far the GZ curve's first slope may differ from GM (5 %).
const GZ_SLOPE_TOLERANCE: f64 = 0.05;

/// Validate `[roll]` (when present) into the vessel's stability data.
pub(super) fn stability(f: &VesselFile, c: &mut Checker, warnings: &mut Vec<String>) -> Option<RollStability> {
    use Bound::{Closed, Open};
    let r = f.roll.as_ref()?;
    let p = &f.particulars;
    let mut ok = c.range(
        "roll.metacentric_height_m",
        r.metacentric_height_m,
        Open(0.0),
        Open(p.beam_m),
        "m",
    );
    if let Some(kg) = r.kg_m {
        ok &= c.range("roll.kg_m", kg, Open(0.0), Open(p.beam_m.max(p.draught_m) * 4.0), "m");
    }
    if let Some(kb) = r.kb_m {
        ok &= c.range("roll.kb_m", kb, Open(0.0), Open(p.draught_m), "m");
        if let Some(kg) = r.kg_m
            && kg + r.metacentric_height_m <= kb
        {
            c.error(
                "roll.kb_m",
                format!(
                    "expected KB below the metacentre KM = KG + GM = {:.3} m, found {kb}",
                    kg + r.metacentric_height_m
                ),
            );
            ok = false;
        }
    }
    let service = match r.service_speed_kn {
        Some(v) => {
            ok &= c.range("roll.service_speed_kn", v, Open(0.0), Closed(60.0), "kn");
            v * KNOT_M_S
        }
        None => p.test_speed_kn * KNOT_M_S,
    };
    let lwl = match r.waterline_length_m {
        Some(v) => {
            ok &= c.range("roll.waterline_length_m", v, Open(0.0), Open(1.2 * p.length_pp_m), "m");
            v
        }
        None => p.length_pp_m,
    };
    if r.kg_m.is_some() && r.service_speed_kn.is_none() {
        warnings.push(
            "roll: no `service_speed_kn`: the heel on turning takes the test speed as the service speed V_0".into(),
        );
    }
    if r.kg_m.is_some() && r.waterline_length_m.is_none() {
        warnings.push("roll: no `waterline_length_m`: the heel on turning takes L_pp as L_WL".into());
    }
    let gz = match &r.gz_curve {
        None => None,
        Some(points) => {
            let field = "roll.gz_curve";
            if points.len() < 2 {
                c.error(
                    field,
                    format!("expected at least two [heel deg, GZ m] points, found {}", points.len()),
                );
                return None;
            }
            if points[0] != [0.0, 0.0] {
                c.error(
                    field,
                    format!(
                        "expected the curve to start at [0, 0], found [{}, {}]",
                        points[0][0], points[0][1]
                    ),
                );
                return None;
            }
            for (i, w) in points.windows(2).enumerate() {
                if w[1][0] <= w[0][0] || !w[1][0].is_finite() || !w[1][1].is_finite() {
                    c.error(
                        field,
                        format!(
                            "expected heel angles increasing and finite, found {} after {} (point {})",
                            w[1][0],
                            w[0][0],
                            i + 1
                        ),
                    );
                    return None;
                }
            }
            if points.last().is_some_and(|q| q[0] > 180.0) {
                c.error(field, "expected heel angles of at most 180°");
                return None;
            }
            let slope = points[1][1] / points[1][0].to_radians();
            let gm = r.metacentric_height_m;
            if (slope - gm).abs() > GZ_SLOPE_TOLERANCE * gm {
                c.error(
                    field,
                    format!(
                        "expected the curve's initial slope GZ/φ within 5 % of GM = {gm} m, found {slope:.4} m per radian \
                         (first point [{}, {}]): is it for another loading condition?",
                        points[1][0], points[1][1]
                    ),
                );
                return None;
            }
            Some(points.iter().map(|q| (q[0].to_radians(), q[1])).collect())
        }
    };
    ok.then_some(RollStability {
        gm_m: r.metacentric_height_m,
        kg_m: r.kg_m,
        kb_m: r.kb_m,
        service_speed_m_s: service,
        waterline_length_m: lwl,
        gz_curve: gz,
    })
}
