//! Writes a synthetic fleet for benchmarks: `cargo run --release --example
//! synthetic_fleet -- DIR N`. Each vessel is the KVLCC2 (its sourced MMG
//! coefficients) Froude-scaled to a length between 100 and 350 m, with the
//! rudder area varied ±20 % and x_G ±1 % L — variants for timing, not real ships, though each
//! loads without a warning (its steering gear meets SOLAS, its coefficients come from the one
//! KVLCC2 model), so a fleet's timing is the check's, not its warnings'.
//! Deterministic: vessel i is the same file on every run.

use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "synthetic-fleet".into()));
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(1000);
    let base = std::fs::read_to_string("trials/vessels/kvlcc2.toml").expect("run from the repository root");
    std::fs::create_dir_all(&dir).expect("create the fleet folder");
    for i in 0..n {
        std::fs::write(dir.join(format!("v{i:05}.toml")), vessel(&base, i)).expect("write a vessel file");
    }
    eprintln!("wrote {n} vessel files to {}", dir.display());
}

/// A small deterministic hash of the index into [0, 1).
fn unit(i: usize, salt: u64) -> f64 {
    let mut x = (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ salt;
    x ^= x >> 33;
    x = x.wrapping_mul(0xFF51_AFD7_ED55_8CCD);
    x ^= x >> 33;
    (x >> 11) as f64 / (1u64 << 53) as f64
}

fn vessel(base: &str, i: usize) -> String {
    let l = 100.0 + 250.0 * unit(i, 1);
    let k = l / 320.0;
    let rudder = 1.0 + 0.4 * (unit(i, 2) - 0.5);
    let xg = 11.2 * k + 0.01 * l * (unit(i, 3) - 0.5) * 2.0;
    let set = |s: String, key: &str, value: f64| -> String {
        s.lines()
            .map(|line| {
                if line.starts_with(&format!("{key} =")) {
                    format!("{key} = {value}")
                } else {
                    line.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let mut s = base.replace("name = \"KVLCC2\"", &format!("name = \"synthetic {i:05}\""));
    s = set(s, "length_pp_m", l);
    s = set(s, "beam_m", 58.0 * k);
    s = set(s, "draught_m", 20.8 * k);
    s = set(s, "displacement_m3", 312600.0 * k * k * k);
    s = set(s, "lcg_m", xg);
    s = set(s, "test_speed_kn", 15.5 * k.sqrt());
    s = set(s, "diameter_m", 9.86 * k);
    s = set(s, "area_m2", 112.5 * k * k * rudder);
    s = set(s, "span_m", 15.8 * k);
    // Froude-scaled, but never slower than SOLAS II-1/29.3.2's 28 s for 35° to 30° (2.32 °/s),
    // which a real steering gear meets at any size.
    s = set(s, "rate_deg_s", (2.337 / k.sqrt()).max(2.337));
    s = set(s, "reversal_time_s", 120.0 * k.sqrt());
    // The coefficients stay those of the one 7 m KVLCC2 model (its Reynolds number, hence its
    // friction line and the extrapolation's C_R, the same for every variant).
    s = set(s, "measured_at_scale_ratio", 45.714 * k);
    s + "\n"
}
