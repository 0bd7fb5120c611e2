//! Command-line interface: parse arguments, call the library, print, and map
//! the outcome to an exit status (0 pass, 1 a criterion failed or could not be
//! determined, 2 bad input or usage, or a simulation that diverged).

use crate::criteria::Selection;
use crate::error::Error;
use crate::evaluate::{self, Options, VesselResult};
use crate::input::Source;
use crate::report::{self, write_atomic};
use crate::trial;
use crate::vessel::Vessel;
use clap::{Parser, Subcommand, ValueEnum};
use std::path::{Path, PathBuf};

/// Exit status: every judged criterion passed.
pub const EXIT_PASS: u8 = 0;
/// Exit status: a criterion failed or could not be determined.
pub const EXIT_FAIL: u8 = 1;
/// Exit status: bad input or usage, or a diverged simulation.
pub const EXIT_ERROR: u8 = 2;

/// Predict a ship's standard manoeuvring trials and judge them against the IMO
/// manoeuvrability standards (MSC.137(76), and A.751(18) beside it).
#[derive(Debug, Parser)]
#[command(name = "seatrial", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Output format on standard output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// A readable table.
    Text,
    /// The stable JSON document (see the README for its fields).
    Json,
    /// The MSC/Circ.1053 Appendix 5-style Markdown report.
    Markdown,
}

/// Which IMO standard(s) to judge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StandardArg {
    /// MSC.137(76) only.
    Msc137,
    /// A.751(18) only.
    A751,
    /// Both (MSC.137(76) decides the exit status).
    Both,
}

/// Options shared by the commands that simulate.
#[derive(Debug, Clone, clap::Args)]
pub struct OutputArgs {
    /// Output format on standard output.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Root folder of every written artefact (CSV tracks).
    #[arg(long, default_value = "seatrial-out")]
    pub out: PathBuf,
    /// Also write the JSON report to this file (atomically).
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Also write the Markdown report (Appendix 5 form) to this file (atomically).
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,
    /// Which standard(s) to judge.
    #[arg(long, value_enum, default_value_t = StandardArg::Both)]
    pub standard: StandardArg,
    /// Integration time step as a fraction of L/U.
    #[arg(long, default_value_t = crate::sim::DEFAULT_STEP_L_OVER_U, value_name = "FRACTION")]
    pub step_l_over_u: f64,
    /// Print nothing on standard output (the exit status and files remain).
    #[arg(long, short)]
    pub quiet: bool,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run the trials of a trial script file and judge the IMO criteria they define.
    ///
    /// Example: seatrial run trials/kvlcc2-turning.toml --format json
    Run {
        /// The trial script (TOML), naming its vessel file.
        trials: PathBuf,
        /// Do not write CSV tracks.
        #[arg(long)]
        no_tracks: bool,
        /// Output options.
        #[command(flatten)]
        output: OutputArgs,
    },
    /// Run the standard IMO programme on vessels at their test speed and judge
    /// every MSC.137(76) and A.751(18) criterion.
    ///
    /// Turning 35° both sides, 10°/10° and 20°/20° zig-zags starting to both
    /// sides, initial turning from the 10°/10° zig-zag. Example:
    /// seatrial check trials/vessels/kvlcc2.toml --report report.md
    Check {
        /// Vessel files, or folders whose *.toml files are vessel files.
        #[arg(required = true)]
        vessels: Vec<PathBuf>,
        /// Write CSV tracks under --out (off by default).
        #[arg(long)]
        tracks: bool,
        /// Output options.
        #[command(flatten)]
        output: OutputArgs,
    },
    /// Check a vessel or trial file without simulating.
    ///
    /// Example: seatrial validate trials/vessels/kvlcc2.toml
    Validate {
        /// A vessel file or a trial script.
        file: PathBuf,
    },
}

fn print_error(e: &Error) {
    eprintln!("{}", render_error(e));
}

fn render_error(e: &Error) -> String {
    match e {
        Error::Input(_) => e.to_string(),
        other => format!("error: {other}"),
    }
}

/// Run the command line and return the exit status.
pub fn main_with_args<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { EXIT_ERROR } else { EXIT_PASS };
            let _ = e.print();
            return code;
        }
    };
    match cli.command {
        Command::Run {
            trials,
            no_tracks,
            output,
        } => match options(&output, !no_tracks) {
            Some(opts) => run(&trials, !no_tracks, &output, &opts),
            None => EXIT_ERROR,
        },
        Command::Check {
            vessels,
            tracks,
            output,
        } => match options(&output, tracks) {
            Some(opts) => check(&vessels, tracks, &output, &opts),
            None => EXIT_ERROR,
        },
        Command::Validate { file } => validate(&file),
    }
}

fn options(output: &OutputArgs, keep_tracks: bool) -> Option<Options> {
    let step = output.step_l_over_u;
    if !(step.is_finite() && step > 0.0 && step <= 1.0) {
        eprintln!("error: --step-l-over-u: expected a value > 0 and ≤ 1, found {step}");
        return None;
    }
    let standards = match output.standard {
        StandardArg::Msc137 => Selection::Msc137,
        StandardArg::A751 => Selection::A751,
        StandardArg::Both => Selection::Both,
    };
    Some(Options {
        step_l_over_u: step,
        standards,
        keep_tracks,
    })
}

/// Write each kept track as `<out>/<folder>/<trial>.csv` and record its path.
fn write_tracks(result: &mut VesselResult, out: &Path, folder: &str) -> Result<(), Error> {
    for t in &mut result.trials {
        if let Some(track) = t.track.take() {
            let rel = format!("{folder}/{}.csv", t.spec.name);
            write_atomic(&out.join(&rel), &report::csv::track_csv(&track))?;
            t.track_csv = Some(rel);
        }
    }
    Ok(())
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map_or_else(|| "run".into(), |s| s.to_string_lossy().into_owned())
}

fn run(trials: &Path, tracks: bool, output: &OutputArgs, opts: &Options) -> u8 {
    let tf = match trial::load(trials) {
        Ok(t) => t,
        Err(e) => {
            print_error(&e);
            return EXIT_ERROR;
        }
    };
    let mut result = evaluate::run_file(&tf, 0, opts);
    if tracks && let Err(e) = write_tracks(&mut result, &output.out, &stem(trials)) {
        print_error(&e);
        return EXIT_ERROR;
    }
    emit(&[result], output)
}

/// Vessel files named on the command line: files as given, folders expanded to
/// their `*.toml` files in name order.
fn vessel_paths(inputs: &[PathBuf]) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for p in inputs {
        if p.is_dir() {
            let mut files: Vec<PathBuf> = std::fs::read_dir(p)
                .map(|rd| {
                    rd.filter_map(|e| e.ok().map(|e| e.path()))
                        .filter(|f| f.is_file() && f.extension().is_some_and(|x| x == "toml"))
                        .collect()
                })
                .unwrap_or_default();
            files.sort();
            out.extend(files);
        } else {
            out.push(p.clone());
        }
    }
    out
}

fn check(inputs: &[PathBuf], tracks: bool, output: &OutputArgs, opts: &Options) -> u8 {
    let paths = vessel_paths(inputs);
    if paths.is_empty() {
        eprintln!(
            "error: no vessel files found in {}",
            inputs
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
        return EXIT_ERROR;
    }
    let mut results = Vec::with_capacity(paths.len());
    for (i, p) in paths.iter().enumerate() {
        let mut r = match Vessel::load(p) {
            Ok(v) => evaluate::check_vessel(&v, i, opts),
            Err(e) => {
                print_error(&e);
                evaluate::failed(&crate::input::display_path(p), i, &e)
            }
        };
        if tracks && let Err(e) = write_tracks(&mut r, &output.out, &stem(p)) {
            print_error(&e);
            return EXIT_ERROR;
        }
        results.push(r);
    }
    emit(&results, output)
}

/// Print and write the reports of a set of results, and return the exit status.
fn emit(results: &[VesselResult], output: &OutputArgs) -> u8 {
    let doc = report::json::report(results);
    let writes = [
        (output.json.as_deref(), doc.clone()),
        (output.report.as_deref(), report::markdown::report(results)),
    ];
    for (path, text) in writes {
        if let Some(p) = path
            && let Err(e) = write_atomic(p, text.as_bytes())
        {
            print_error(&e);
            return EXIT_ERROR;
        }
    }
    if !output.quiet {
        match output.format {
            Format::Text => {
                for (i, r) in results.iter().enumerate() {
                    if i > 0 {
                        println!();
                    }
                    print!("{}", report::text::vessel(r));
                }
            }
            Format::Json => print!("{doc}"),
            Format::Markdown => print!("{}", report::markdown::report(results)),
        }
    }
    for r in results {
        if let Some(e) = &r.error
            && r.vessel.is_some()
        {
            eprintln!("error: {e}");
        }
    }
    status(results)
}

/// The exit status of a set of results: 2 beats 1 beats 0.
pub fn status(results: &[VesselResult]) -> u8 {
    if results.iter().any(|r| r.error.is_some()) {
        EXIT_ERROR
    } else if results.iter().all(|r| r.pass()) {
        EXIT_PASS
    } else {
        EXIT_FAIL
    }
}

fn validate(path: &Path) -> u8 {
    let src = match Source::read(path) {
        Ok(s) => s,
        Err(e) => {
            print_error(&e);
            return EXIT_ERROR;
        }
    };
    let table: Result<toml::Table, _> = toml::from_str(src.text());
    let is_trial = match &table {
        Ok(t) => t.contains_key("vessel") && t.get("vessel").is_some_and(|v| v.is_str()),
        Err(_) => false,
    };
    if is_trial {
        match trial::load(path) {
            Ok(tf) => {
                println!(
                    "ok: {} — {} trial(s) on {} ({})",
                    tf.file,
                    tf.trials.len(),
                    tf.vessel.name,
                    tf.vessel.file
                );
                EXIT_PASS
            }
            Err(e) => {
                print_error(&e);
                EXIT_ERROR
            }
        }
    } else {
        match Vessel::from_source(&src) {
            Ok(v) => {
                println!(
                    "ok: {} — vessel {} (L_pp {} m, C_b {:.3}, scale 1:{})",
                    v.file,
                    v.name,
                    v.length_pp_m,
                    v.block_coefficient(),
                    v.scale_ratio
                );
                EXIT_PASS
            }
            Err(e) => {
                print_error(&e);
                EXIT_ERROR
            }
        }
    }
}
