//! `seatrial merge`: shards' JSON reports checked and merged into one.

use super::*;

pub(super) fn merge(
    parts: &[PathBuf],
    format: Format,
    json: Option<&Path>,
    junit: Option<&Path>,
    md: Option<&Path>,
    quiet: bool,
) -> u8 {
    let mut texts = Vec::new();
    for p in parts {
        match std::fs::read_to_string(p) {
            Ok(t) => texts.push((crate::input::display_path(p), t)),
            Err(e) => {
                crate::errln!("error: {}: cannot read file ({e})", p.display());
                return EXIT_ERROR;
            }
        }
    }
    let (vessels, identity) = match fleet::merge(&texts) {
        Ok(d) => d,
        Err(e) => {
            print_error(&e);
            return EXIT_ERROR;
        }
    };
    let targets = Targets {
        json,
        junit,
        report: md,
        stdout: stdout_target(format, quiet),
        run: Some(&identity),
    };
    let outcome = (|| {
        let mut sink = Sink::new(targets)?;
        for v in &vessels {
            sink.push_value(v)?;
        }
        sink.finish()
    })();
    outcome.unwrap_or_else(|e| {
        print_error(&e);
        EXIT_ERROR
    })
}
