//! JUnit XML for CI servers: one testsuite per vessel, one testcase per
//! criterion (failures carry value and limit; `not_run` is skipped), and an
//! error testcase for a vessel that could not be evaluated. Built from the JSON
//! document, so a merged set of shards gives the same bytes as one run.

use quick_junit::{NonSuccessKind, Report, TestCase, TestCaseStatus, TestSuite};
use serde_json::Value;

fn num(v: &Value) -> String {
    v.as_f64().map_or_else(|| "null".to_string(), |x| format!("{x:.4}"))
}

/// The JUnit XML of a JSON report.
pub fn report(doc: &Value) -> String {
    from_suites(doc["vessels"].as_array().into_iter().flatten().map(suite))
}

/// The JUnit XML of a sequence of testsuites.
pub fn from_suites(suites: impl IntoIterator<Item = TestSuite>) -> String {
    let mut report = Report::new("seatrial");
    for s in suites {
        report.add_test_suite(s);
    }
    report.to_string().unwrap_or_default()
}

/// JUnit XML written vessel by vessel: each testsuite is rendered as it comes and
/// spooled to an anonymous temporary file (removed by the system even if the
/// process is killed), so memory stays flat whatever the fleet's size; the
/// `<testsuites>` totals are written in front when the set is complete. The
/// bytes are those of [`from_suites`] on the same suites (a test).
pub struct Stream {
    spool: std::io::BufWriter<std::fs::File>,
    count: usize,
    tests: usize,
    skipped: usize,
    failures: usize,
    errors: usize,
}

/// One testsuite as the stream writes it: its lines of the document and its counts.
pub struct Rendered {
    body: String,
    tests: usize,
    skipped: usize,
    failures: usize,
    errors: usize,
}

impl Rendered {
    /// Render a testsuite.
    pub fn new(suite: TestSuite) -> std::io::Result<Rendered> {
        let (tests, skipped, failures, errors) = (suite.tests, suite.skipped, suite.failures, suite.errors);
        let mut one = Report::new("seatrial");
        one.add_test_suite(suite);
        let text = one.to_string().map_err(std::io::Error::other)?;
        // The suite's lines: everything between the `<testsuites …>` line and `</testsuites>`.
        let body = text
            .split_once(">\n")
            .and_then(|(_, rest)| rest.split_once(">\n"))
            .map(|(_, rest)| rest)
            .and_then(|rest| rest.strip_suffix("</testsuites>\n"))
            .ok_or_else(|| std::io::Error::other("unexpected JUnit layout"))?
            .to_string();
        Ok(Rendered {
            body,
            tests,
            skipped,
            failures,
            errors,
        })
    }
}

impl Stream {
    /// An empty stream.
    pub fn new() -> std::io::Result<Stream> {
        Ok(Stream {
            spool: std::io::BufWriter::new(tempfile::tempfile()?),
            count: 0,
            tests: 0,
            skipped: 0,
            failures: 0,
            errors: 0,
        })
    }

    /// Add one testsuite.
    pub fn push(&mut self, suite: TestSuite) -> std::io::Result<()> {
        self.push_rendered(&Rendered::new(suite)?)
    }

    /// Add one testsuite rendered already (on a worker thread).
    pub fn push_rendered(&mut self, r: &Rendered) -> std::io::Result<()> {
        use std::io::Write;
        self.tests += r.tests;
        self.skipped += r.skipped;
        self.failures += r.failures;
        self.errors += r.errors;
        self.count += 1;
        self.spool.write_all(r.body.as_bytes())
    }

    /// Write the whole document to `out`.
    pub fn finish(self, out: &mut impl std::io::Write) -> std::io::Result<()> {
        use std::io::Seek;
        if self.count == 0 {
            return out.write_all(from_suites(std::iter::empty()).as_bytes());
        }
        write!(
            out,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"seatrial\" tests=\"{}\" skipped=\"{}\" failures=\"{}\" errors=\"{}\">\n",
            self.tests, self.skipped, self.failures, self.errors
        )?;
        let mut spool = self.spool.into_inner().map_err(|e| e.into_error())?;
        spool.rewind()?;
        std::io::copy(&mut spool, out)?;
        out.write_all(b"</testsuites>\n")
    }
}

/// A testcase classname without dots: Jenkins-style readers split a classname at its last
/// dot into package and class (`MSC.137(76)` showed as package `MSC`, class `137(76)`), so
/// the standard is written `MSC_137_76` / `A_751_18`, one class per standard at the root.
pub fn classname(standard: &str) -> String {
    let mut out = String::new();
    for c in standard.chars() {
        match c {
            '.' | '(' => out.push('_'),
            ')' => {}
            c => out.push(c),
        }
    }
    out
}

/// One vessel's testsuite, from its entry in the JSON document.
pub fn suite(v: &Value) -> TestSuite {
    {
        let file = v["file"].as_str().unwrap_or("");
        let name = v["vessel"].as_str().unwrap_or(file);
        let mut suite = TestSuite::new(format!("{} — {}", name, file));
        // Traceability: which seatrial judged which input.
        suite.add_property(quick_junit::Property::new(
            "seatrial.version",
            env!("CARGO_PKG_VERSION"),
        ));
        if let Some(d) = v["input_digest"].as_str() {
            suite.add_property(quick_junit::Property::new("input.digest", d));
        }
        if let Some(e) = v.get("error").filter(|e| !e.is_null()) {
            let mut status = TestCaseStatus::non_success(NonSuccessKind::Error);
            let loc = match (e["line"].as_u64(), e["column"].as_u64()) {
                (Some(l), Some(c)) => format!("{}:{l}:{c}", e["file"].as_str().unwrap_or(file)),
                _ => e["file"].as_str().unwrap_or(file).to_string(),
            };
            let field = e["field"].as_str().unwrap_or("");
            let msg = e["message"].as_str().unwrap_or("");
            status.set_message(if field.is_empty() {
                format!("{loc}: {msg}")
            } else {
                format!("{loc}: `{field}`: {msg}")
            });
            status.set_type("input");
            let mut case = TestCase::new("evaluate vessel", status);
            case.set_classname("seatrial_input");
            case.set_time(std::time::Duration::ZERO);
            suite.add_test_case(case);
        }
        // Outside MSC.137(76)'s scope (§3) a failing verdict is advisory: skipped, with the reason,
        // so the CI server does not count it a failure (the exit status does not either).
        let advisory = (v["msc137_applies"] == Value::Bool(false)).then(|| v["applicability"].as_str().unwrap_or(""));
        for c in v["criteria"].as_array().into_iter().flatten() {
            let side = c["side"].as_str().map(|s| format!(" {s}")).unwrap_or_default();
            let case_name = format!(
                "{}{} ({})",
                c["id"].as_str().unwrap_or(""),
                side,
                c["trial"].as_str().unwrap_or("")
            );
            let unit = c["unit"].as_str().unwrap_or("");
            let reason = c["reason"].as_str().unwrap_or("");
            // A sampled criterion: its band in every message, and `--gate p50|p95` deciding.
            let pct = |v: &Value| if v.is_null() { "n/d".to_string() } else { num(v) };
            let band = c.get("confidence").map(|conf| {
                format!(
                    "; 5–95 % band {}–{} {unit}, median {}, confidence {} over {} samples ({} undetermined)",
                    pct(&c["p05"]),
                    pct(&c["p95"]),
                    pct(&c["p50"]),
                    conf.as_str().unwrap_or(""),
                    c["samples"],
                    c["undetermined_samples"]
                )
            });
            let gated = match c["gate"].as_str() {
                Some(g @ ("p50" | "p95")) if c["status"] != "not_run" => {
                    let p = c[g].as_f64();
                    let limit = c["limit"].as_f64().unwrap_or(f64::INFINITY);
                    (!p.is_some_and(|p| p <= limit)).then_some((g, p))
                }
                _ => None,
            };
            let status_name = match (c["status"].as_str().unwrap_or(""), gated) {
                ("pass", Some(_)) => "gate_fail",
                (s, _) => s,
            };
            let band_text = band.clone().unwrap_or_default();
            let status = match status_name {
                "pass" => TestCaseStatus::success(),
                "gate_fail" if advisory.is_none() => {
                    let (g, p) = gated.unwrap_or(("p95", None));
                    let mut s = TestCaseStatus::non_success(NonSuccessKind::Failure);
                    s.set_message(format!(
                        "{} = {} {unit} passes, but its {g} {} the limit {} {unit} (--gate {g}){band_text}",
                        c["quantity"].as_str().unwrap_or(""),
                        num(&c["value"]),
                        p.map_or(
                            "is not determined (too many undetermined samples), which fails".to_string(),
                            |x| { format!("= {x:.4} {unit} exceeds") }
                        ),
                        num(&c["limit"]),
                    ));
                    s.set_type("gate");
                    s
                }
                "gate_fail" => TestCaseStatus::success(),
                s @ ("fail" | "not_determined") if advisory.is_some() => {
                    let mut k = TestCaseStatus::skipped();
                    k.set_message(format!(
                        "advisory {s} ({} = {} {unit}, limit {} {unit}): the standards do not apply: {}",
                        c["quantity"].as_str().unwrap_or(""),
                        num(&c["value"]),
                        num(&c["limit"]),
                        advisory.unwrap_or("")
                    ));
                    k
                }
                "fail" => {
                    let mut s = TestCaseStatus::non_success(NonSuccessKind::Failure);
                    s.set_message(format!(
                        "{} = {} {unit} exceeds the limit {} {unit} (margin {}){band_text}",
                        c["quantity"].as_str().unwrap_or(""),
                        num(&c["value"]),
                        num(&c["limit"]),
                        num(&c["margin"])
                    ));
                    s.set_type("fail");
                    s
                }
                "not_determined" => {
                    let mut s = TestCaseStatus::non_success(NonSuccessKind::Failure);
                    s.set_message(format!("not determined: {reason}"));
                    s.set_type("not_determined");
                    s
                }
                _ => {
                    let mut s = TestCaseStatus::skipped();
                    s.set_message(format!("not run: {reason}"));
                    s
                }
            };
            let mut case = TestCase::new(case_name, status);
            case.set_classname(classname(c["standard"].as_str().unwrap_or("")));
            if band.is_some() {
                for key in [
                    "p05",
                    "p50",
                    "p95",
                    "confidence",
                    "samples",
                    "undetermined_samples",
                    "gate",
                ] {
                    let text = match &c[key] {
                        Value::String(s) => s.clone(),
                        Value::Null => "null".to_string(),
                        other => other.to_string(),
                    };
                    case.add_property(quick_junit::Property::new(format!("band.{key}"), text));
                }
            }
            // No wall-clock time unless `--junit-times` measured it: without, the report is
            // byte-identical whatever the machine; with, a testcase takes its trial's time.
            case.set_time(trial_time(v, c).unwrap_or(std::time::Duration::ZERO));
            suite.add_test_case(case);
        }
        if let Some(total) = v["trials"]
            .as_array()
            .map(|ts| ts.iter().filter_map(|t| t["elapsed_s"].as_f64()).sum::<f64>())
            .filter(|_| {
                v["trials"]
                    .as_array()
                    .is_some_and(|ts| ts.iter().any(|t| t["elapsed_s"].is_number()))
            })
        {
            suite.set_time(std::time::Duration::from_secs_f64(total.max(0.0)));
        }
        suite
    }
}

/// The measured wall-clock time of the trial that defines criterion `c` (`trial`, or
/// `trial-side` for a sided one), when `--junit-times` measured it.
fn trial_time(v: &Value, c: &Value) -> Option<std::time::Duration> {
    let base = c["trial"].as_str()?;
    let name = match c["side"].as_str() {
        Some(side) => format!("{base}-{side}"),
        None => base.to_string(),
    };
    let t = v["trials"]
        .as_array()?
        .iter()
        .find(|t| t["name"].as_str() == Some(name.as_str()) || t["name"].as_str() == Some(base))?;
    t["elapsed_s"]
        .as_f64()
        .map(|s| std::time::Duration::from_secs_f64(s.max(0.0)))
}

#[cfg(test)]
mod tests {
    #[test]
    fn classnames_have_no_dots() {
        assert_eq!(super::classname("MSC.137(76)"), "MSC_137_76");
        assert_eq!(super::classname("A.751(18)"), "A_751_18");
    }
}
