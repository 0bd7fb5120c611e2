//! One KVLCC2 35° turning circle at the default (converged) step, model scale.

use criterion::{Criterion, criterion_group, criterion_main};
use seatrial::evaluate::{Options, run_trial};
use seatrial::physics::ShipModel;
use seatrial::trial;
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let tf = trial::load(Path::new("trials/kvlcc2-model-turning.toml")).expect("bundled trial file");
    let model = ShipModel::new(&tf.vessel);
    let speed = tf.conditions.approach_speed_m_s.unwrap();
    let rps = model.self_propulsion_rps(speed);
    let opts = Options {
        keep_tracks: false,
        ..Options::default()
    };
    let spec = tf.trials[0].clone();
    c.bench_function("turning_circle_kvlcc2_35deg", |b| {
        b.iter(|| run_trial(black_box(&model), &spec, speed, rps, &opts).unwrap())
    });
    c.bench_function("self_propulsion_solve", |b| {
        b.iter(|| model.self_propulsion_rps(black_box(speed)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
