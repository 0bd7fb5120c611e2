//! Fleets: many vessels checked in parallel, in a stable order, with bounded
//! memory (tracks are written and dropped by the worker), split into shards for
//! existing schedulers, and merged back.

use crate::error::{Error, InputError};
use crate::evaluate::{self, Options, VesselResult};
use crate::input::{Source, display_path};
use crate::units::KNOT_M_S;
use crate::vessel::Vessel;
use rayon::prelude::*;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// One vessel of a fleet.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Member {
    /// Path on disk.
    pub path: PathBuf,
    /// Test-speed override \[kn\] from a fleet file.
    pub speed_kn: Option<f64>,
    /// Where a fleet file lists it (`fleet.toml:7:8: member[2].file`), for messages.
    pub listed_at: Option<String>,
    /// Why it cannot be read, found while listing (a folder or FIFO named `*.toml`, a
    /// dangling symbolic link): an input error for this member alone.
    pub problem: Option<String>,
}

impl Member {
    /// A member at `path`, checked for being a readable regular file.
    pub fn at(path: PathBuf) -> Member {
        let problem = not_a_file(&path);
        Member {
            path,
            problem,
            ..Member::default()
        }
    }
}

/// Why a path cannot be a vessel file, when it exists but is not a regular file
/// (a missing file is left to the reader, which says so with the resolved path).
fn not_a_file(path: &Path) -> Option<String> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() => None,
        Ok(m) if m.is_dir() => Some("is a folder, not a vessel file".into()),
        Ok(_) => Some("is not a regular file (a FIFO, socket or device), so it is not read".into()),
        Err(_) if std::fs::symlink_metadata(path).is_ok() => Some(format!(
            "is a symbolic link to nothing (dangling: {})",
            std::fs::read_link(path).map_or_else(|_| "?".into(), |t| t.display().to_string())
        )),
        Err(_) => None,
    }
}

/// A fleet file: `[[member]]` entries.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FleetFile {
    /// The vessels.
    #[serde(default)]
    pub member: Vec<MemberRaw>,
}

/// One `[[member]]`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MemberRaw {
    /// Vessel file, relative to the fleet file.
    pub file: String,
    /// Test-speed override \[kn\].
    pub speed_kn: Option<f64>,
}

/// Read a fleet file: `[[member]] file = "…"` (relative to the fleet file's
/// folder), with an optional `speed_kn` overriding the vessel's test speed.
pub fn read_fleet_file(path: &Path) -> Result<Vec<Member>, Error> {
    let src = Source::read(path)?;
    let raw: FleetFile = src.parse()?;
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    let mut errors = Vec::new();
    if raw.member.is_empty() {
        errors.push(src.error_at("member", "expected at least one [[member]], found none"));
    }
    let mut out = Vec::new();
    for (i, m) in raw.member.iter().enumerate() {
        let field = format!("member[{i}].file");
        if m.file.trim().is_empty() {
            errors.push(src.error_at(&field, "expected the path of a vessel file, found an empty string"));
            continue;
        }
        if let Some(kn) = m.speed_kn
            && !(kn.is_finite() && kn > 0.0 && kn <= 60.0)
        {
            errors.push(src.error_at(
                &format!("member[{i}].speed_kn"),
                format!("expected a value > 0 and ≤ 60 kn, found {kn}"),
            ));
        }
        let at = src.error_at(&field, "");
        let listed_at = match (at.line, at.column) {
            (Some(l), Some(c)) => format!("{}:{l}:{c}: `{field}`", src.name),
            _ => format!("{}: `{field}`", src.name),
        };
        out.push(Member {
            speed_kn: m.speed_kn,
            listed_at: Some(listed_at),
            ..Member::at(dir.join(&m.file))
        });
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(Error::Input(errors))
    }
}

/// Vessel files named on the command line: files as given, folders expanded to
/// their `*.toml` entries in name order. An entry that is not a readable regular
/// file (a folder named `x.toml`, a FIFO, a dangling link) is kept with its
/// problem, so it is reported as that vessel's input error and the rest still run.
pub fn expand(inputs: &[PathBuf]) -> Vec<Member> {
    let mut out = Vec::new();
    for p in inputs {
        if p.is_dir() {
            let mut files: Vec<PathBuf> = std::fs::read_dir(p)
                .map(|rd| {
                    rd.filter_map(|e| e.ok().map(|e| e.path()))
                        .filter(|f| f.extension().is_some_and(|x| x == "toml"))
                        .collect()
                })
                .unwrap_or_default();
            files.sort();
            out.extend(files.into_iter().map(Member::at));
        } else {
            out.push(Member::at(p.clone()));
        }
    }
    out
}

/// The folder of each member's tracks and figures under `--out`: its file stem,
/// made portable and unique over the whole input (so every shard agrees).
pub fn folders(members: &[Member]) -> Vec<String> {
    let stems: Vec<String> = members
        .iter()
        .map(|m| {
            m.path
                .file_stem()
                .map_or_else(|| "vessel".into(), |s| s.to_string_lossy().into_owned())
        })
        .collect();
    crate::report::names::unique_components(stems.iter().map(String::as_str))
}

/// A shard `K/N` of the input order (1 ≤ K ≤ N): a contiguous block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 1-based.
    pub k: usize,
    /// Number of shards.
    pub n: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Shard, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("expected K/N such as 2/8, found `{s}`"))?;
        let k: usize = k
            .trim()
            .parse()
            .map_err(|_| format!("expected K/N such as 2/8, found `{s}`"))?;
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| format!("expected K/N such as 2/8, found `{s}`"))?;
        if n == 0 || k == 0 || k > n {
            return Err(format!("expected 1 ≤ K ≤ N, found {k}/{n}"));
        }
        Ok(Shard { k, n })
    }
}

impl Shard {
    /// The half-open range of indices of this shard among `len` inputs.
    /// Computed in 128 bits, so no count of shards or vessels overflows.
    pub fn range(&self, len: usize) -> std::ops::Range<usize> {
        let at = |k: usize| (k as u128 * len as u128 / self.n as u128) as usize;
        at(self.k - 1)..at(self.k)
    }
}

/// What to do with each vessel's tracks.
#[derive(Debug, Clone)]
pub struct TrackOutput {
    /// Root folder (`--out`).
    pub out: PathBuf,
    /// Write CSV tracks.
    pub csv: bool,
    /// Write SVG figures.
    pub plots: bool,
    /// Each member's folder under `out`, by input index (see [`folders`]).
    pub folders: Vec<String>,
}

/// Check every member (the slice `members[range]`, indices kept global) on a
/// pool of `jobs` threads; results come back in input order whatever the
/// thread count. `progress` is called once per finished vessel.
pub fn check_all(
    members: &[Member],
    range: std::ops::Range<usize>,
    opts: &Options,
    jobs: usize,
    tracks: Option<&TrackOutput>,
    progress: &(dyn Fn() + Sync),
) -> Vec<VesselResult> {
    check_all_with(members, range, opts, jobs, tracks, progress, &|r| r)
}

/// As [`check_all`], with `finish` applied to each result on the worker
/// thread (e.g. to render its reports in parallel).
pub fn check_all_with<T: Send>(
    members: &[Member],
    range: std::ops::Range<usize>,
    opts: &Options,
    jobs: usize,
    tracks: Option<&TrackOutput>,
    progress: &(dyn Fn() + Sync),
    finish: &(dyn Fn(VesselResult) -> T + Sync),
) -> Vec<T> {
    let work = |(i, m): (usize, &Member)| {
        let r = finish(check_member(i, m, opts, tracks));
        progress();
        r
    };
    let indexed: Vec<(usize, &Member)> = members.iter().enumerate().skip(range.start).take(range.len()).collect();
    match rayon::ThreadPoolBuilder::new().num_threads(jobs.max(1)).build() {
        Ok(pool) => pool.install(|| indexed.into_par_iter().map(work).collect()),
        Err(_) => indexed.into_iter().map(work).collect(),
    }
}

fn check_member(index: usize, m: &Member, opts: &Options, tracks: Option<&TrackOutput>) -> VesselResult {
    let shown = display_path(&m.path);
    let listed = m
        .listed_at
        .as_ref()
        .map_or_else(String::new, |at| format!(" (listed at {at})"));
    if let Some(problem) = &m.problem {
        let e = Error::input(shown.clone(), "", format!("{problem}{listed}"));
        return evaluate::failed(&shown, index, &e);
    }
    let mut v = match Vessel::load(&m.path) {
        Ok(v) => v,
        Err(Error::Input(mut list)) => {
            for e in &mut list {
                e.message.push_str(&listed);
            }
            return evaluate::failed(&shown, index, &Error::Input(list));
        }
        Err(e) => return evaluate::failed(&shown, index, &e),
    };
    for w in &v.warnings {
        crate::errln!("warning: {shown}: {w}");
    }
    if let Some(kn) = m.speed_kn {
        v.test_speed_m_s = kn * KNOT_M_S;
    }
    let mut r = evaluate::check_vessel(&v, index, opts);
    if let Some(t) = tracks {
        let folder = t
            .folders
            .get(index)
            .cloned()
            .unwrap_or_else(|| format!("vessel-{index}"));
        let written = (|| {
            if t.plots {
                crate::report::svg::write_plots(&r, &t.out, &folder)?;
            }
            if t.csv {
                write_tracks(&mut r, &t.out, &folder)
            } else {
                for trial in &mut r.trials {
                    trial.track = None;
                }
                Ok(())
            }
        })();
        if let Err(e) = written {
            r.error = Some(InputError {
                file: shown,
                line: None,
                column: None,
                field: String::new(),
                message: e.to_string(),
            });
        }
    }
    r
}

/// Write each kept track as `<out>/<folder>/<trial>.csv`, record its path, and
/// drop it from memory. The tracks are formatted and written in parallel (on the
/// current rayon pool); the first error in trial order is returned.
pub fn write_tracks(result: &mut VesselResult, out: &Path, folder: &str) -> Result<(), Error> {
    let written: Vec<Result<(), Error>> = result
        .trials
        .par_iter_mut()
        .map(|t| {
            let Some(track) = t.track.take() else { return Ok(()) };
            let file = format!("{}.csv", t.spec.name);
            let path = crate::report::names::join_under(out, &[folder, &file])?;
            let bytes = crate::report::csv::track_csv(&track).map_err(|e| Error::Output {
                path: path.display().to_string(),
                source: std::io::Error::other(e),
            })?;
            crate::report::atomic::write(&path, &bytes, crate::report::atomic::Durability::Renamed)?;
            t.track_csv = Some(format!("{folder}/{file}"));
            Ok(())
        })
        .collect();
    written.into_iter().collect()
}

/// Merge JSON reports (shards) into one document, restoring the input order
/// from each vessel's `index` whatever order the parts come in. The result is
/// byte-identical to the unsharded run's JSON.
pub fn merge(parts: &[(String, String)]) -> Result<serde_json::Value, Error> {
    let mut vessels: Vec<serde_json::Value> = Vec::new();
    for (name, text) in parts {
        let doc: serde_json::Value = serde_json::from_str(text).map_err(|e| {
            Error::Input(vec![InputError {
                file: name.clone(),
                line: Some(e.line()),
                column: Some(e.column()),
                field: String::new(),
                message: format!("not a seatrial JSON report: {e}"),
            }])
        })?;
        let list = doc.get("vessels").and_then(|v| v.as_array()).ok_or_else(|| {
            Error::input(
                name.clone(),
                "vessels",
                "expected a seatrial JSON report with a `vessels` array",
            )
        })?;
        for v in list {
            if v.get("index").and_then(|i| i.as_u64()).is_none() {
                return Err(Error::input(
                    name.clone(),
                    "vessels[].index",
                    "expected an integer index on every vessel",
                ));
            }
            vessels.push(v.clone());
        }
    }
    vessels.sort_by_key(|v| v["index"].as_u64().unwrap_or(u64::MAX));
    if let Some(w) = vessels.windows(2).find(|w| w[0]["index"] == w[1]["index"]) {
        return Err(Error::input(
            "merge",
            "vessels[].index",
            format!("index {} appears in more than one part", w[0]["index"]),
        ));
    }
    let pass = vessels.iter().all(|v| v["pass"] == serde_json::Value::Bool(true));
    let mut doc = serde_json::Map::new();
    doc.insert("vessels".into(), serde_json::Value::Array(vessels));
    doc.insert("pass".into(), serde_json::Value::Bool(pass));
    Ok(serde_json::Value::Object(doc))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_input() {
        for len in [0, 1, 7, 20, 1000] {
            for n in [1, 2, 3, 8, 100] {
                let mut covered = Vec::new();
                for k in 1..=n {
                    covered.extend(Shard { k, n }.range(len));
                }
                assert_eq!(covered, (0..len).collect::<Vec<_>>());
            }
        }
        let huge = Shard {
            k: usize::MAX,
            n: usize::MAX,
        };
        assert_eq!(huge.range(20), 19..20, "the last vessel is not dropped");
        assert!("0/3".parse::<Shard>().is_err());
        assert!("4/3".parse::<Shard>().is_err());
        assert!("x".parse::<Shard>().is_err());
        assert_eq!("2/8".parse::<Shard>().unwrap(), Shard { k: 2, n: 8 });
    }
}
