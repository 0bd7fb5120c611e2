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

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run the trials of a trial script file and judge the IMO criteria they define.
    ///
    /// Example: seatrial run trials/kvlcc2-turning.toml --format json
    Run {
        /// The trial script (TOML), naming its vessel file.
        trials: PathBuf,
        /// Output format on standard output.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// Root folder of every written artefact (CSV tracks).
        #[arg(long, default_value = "seatrial-out")]
        out: PathBuf,
        /// Do not write CSV tracks.
        #[arg(long)]
        no_tracks: bool,
        /// Also write the JSON report to this file (atomically).
        #[arg(long, value_name = "FILE")]
        json: Option<PathBuf>,
        /// Which standard(s) to judge.
        #[arg(long, value_enum, default_value_t = StandardArg::Both)]
        standard: StandardArg,
        /// Integration time step as a fraction of L/U.
        #[arg(long, default_value_t = crate::sim::DEFAULT_STEP_L_OVER_U, value_name = "FRACTION")]
        step_l_over_u: f64,
        /// Print nothing on standard output (the exit status and files remain).
        #[arg(long, short)]
        quiet: bool,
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
            let code = if e.use_stderr() {
                EXIT_ERROR
            } else {
                EXIT_PASS
            };
            let _ = e.print();
            return code;
        }
    };
    match cli.command {
        Command::Run {
            trials,
            format,
            out,
            no_tracks,
            json,
            standard,
            step_l_over_u,
            quiet,
        } => {
            if !(step_l_over_u.is_finite() && step_l_over_u > 0.0 && step_l_over_u <= 1.0) {
                eprintln!(
                    "error: --step-l-over-u: expected a value > 0 and ≤ 1, found {step_l_over_u}"
                );
                return EXIT_ERROR;
            }
            let standards = match standard {
                StandardArg::Msc137 => Selection::Msc137,
                StandardArg::A751 => Selection::A751,
                StandardArg::Both => Selection::Both,
            };
            let opts = Options {
                step_l_over_u,
                standards,
                keep_tracks: !no_tracks,
            };
            run(
                &trials,
                format,
                &out,
                !no_tracks,
                json.as_deref(),
                &opts,
                quiet,
            )
        }
        Command::Validate { file } => validate(&file),
    }
}

fn run(
    trials: &Path,
    format: Format,
    out: &Path,
    tracks: bool,
    json: Option<&Path>,
    opts: &Options,
    quiet: bool,
) -> u8 {
    let tf = match trial::load(trials) {
        Ok(t) => t,
        Err(e) => {
            print_error(&e);
            return EXIT_ERROR;
        }
    };
    let mut result = evaluate::run_file(&tf, 0, opts);
    let stem = trials
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into());
    if tracks {
        for t in &mut result.trials {
            if let Some(track) = &t.track {
                let rel = format!("{stem}/{}.csv", t.spec.name);
                let path = out.join(&rel);
                if let Err(e) = write_atomic(&path, &report::csv::track_csv(track)) {
                    print_error(&e);
                    return EXIT_ERROR;
                }
                t.track_csv = Some(rel);
            }
        }
    }
    let results = [result];
    let doc = report::json::report(&results);
    if let Some(p) = json
        && let Err(e) = write_atomic(p, doc.as_bytes())
    {
        print_error(&e);
        return EXIT_ERROR;
    }
    if !quiet {
        match format {
            Format::Text => print!("{}", report::text::vessel(&results[0])),
            Format::Json => print!("{doc}"),
        }
    }
    if let Some(e) = &results[0].error {
        eprintln!("error: {e}");
    }
    status(&results)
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
