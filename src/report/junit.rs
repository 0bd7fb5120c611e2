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

/// One vessel's testsuite, from its entry in the JSON document.
pub fn suite(v: &Value) -> TestSuite {
    {
        let file = v["file"].as_str().unwrap_or("");
        let name = v["vessel"].as_str().unwrap_or(file);
        let mut suite = TestSuite::new(format!("{} — {}", name, file));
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
            case.set_classname(file);
            suite.add_test_case(case);
        }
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
            let status = match c["status"].as_str().unwrap_or("") {
                "pass" => TestCaseStatus::success(),
                "fail" => {
                    let mut s = TestCaseStatus::non_success(NonSuccessKind::Failure);
                    s.set_message(format!(
                        "{} = {} {unit} exceeds the limit {} {unit} (margin {})",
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
            case.set_classname(c["standard"].as_str().unwrap_or(""));
            suite.add_test_case(case);
        }
        suite
    }
}
