//! The `check` programme for a synthetic fleet of 1000 vessels (see
//! `examples/synthetic_fleet.rs`) on 1 and 2 threads, without tracks.

use criterion::{Criterion, criterion_group, criterion_main};
use seatrial::evaluate::Options;
use seatrial::fleet::{self, Member};
use std::process::Command;

fn bench(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("temp dir");
    let status = Command::new(env!("CARGO"))
        .args(["run", "--release", "--quiet", "--example", "synthetic_fleet", "--"])
        .arg(dir.path())
        .arg("1000")
        .status()
        .expect("run the generator");
    assert!(status.success());
    let members: Vec<Member> = fleet::expand(&[dir.path().to_path_buf()]);
    let opts = Options {
        keep_tracks: false,
        ..Options::default()
    };
    let mut g = c.benchmark_group("fleet_1000");
    g.sample_size(10);
    for jobs in [1, 2] {
        g.bench_function(format!("check_jobs_{jobs}"), |b| {
            b.iter(|| fleet::check_all(&members, 0..members.len(), &opts, jobs, None, &|| {}))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
