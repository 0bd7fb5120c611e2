//! Loops over one vessel's figures: the GM sweep of the bundled rolling ro-pax ferry (20 GMs,
//! one thread) and of the 4-DOF container ship (20 GMs, one thread).

use criterion::{Criterion, criterion_group, criterion_main};
use seatrial::evaluate::Options;
use seatrial::vessel::Vessel;
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let opts = Options {
        keep_tracks: false,
        ..Options::default()
    };
    let mut g = c.benchmark_group("gm_sweep");
    g.sample_size(10);
    for (name, file, gm0, dgm) in [
        (
            "ropax_ferry_20_gms_1_thread",
            "trials/vessels/ropax-ferry-roll.toml",
            0.5,
            0.1,
        ),
        (
            "container_4dof_20_gms_1_thread",
            "trials/vessels/container-son-nomoto.toml",
            0.3,
            0.05,
        ),
    ] {
        let v = Vessel::load(Path::new(file)).expect("bundled vessel");
        let gms: Vec<f64> = (0..20).map(|k| gm0 + dgm * k as f64).collect();
        g.bench_function(name, |b| b.iter(|| seatrial::sweep::gm(black_box(&v), &gms, &opts, 1)));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
