//! Trial figures: named values with units in their names, or the reason a
//! figure could not be determined (never a made-up number).

use indexmap::IndexMap;

/// A figure: its value, or why it was not determined.
pub type Metric = Result<f64, String>;

/// Trial figures in a stable order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Metrics {
    entries: IndexMap<&'static str, Metric>,
}

impl Metrics {
    /// No figures yet.
    pub fn new() -> Metrics {
        Metrics::default()
    }

    /// Record a determined figure.
    pub fn set(&mut self, name: &'static str, value: f64) {
        self.entries.insert(name, Ok(value));
    }

    /// Record a figure that could not be determined, with the reason.
    pub fn undetermined(&mut self, name: &'static str, reason: impl Into<String>) {
        self.entries.insert(name, Err(reason.into()));
    }

    /// Record a value or a reason.
    pub fn put(&mut self, name: &'static str, m: Metric) {
        self.entries.insert(name, m);
    }

    /// A figure by name.
    pub fn get(&self, name: &str) -> Option<&Metric> {
        self.entries.get(name)
    }

    /// A determined figure by name.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.entries.get(name).and_then(|m| m.as_ref().ok().copied())
    }

    /// All figures in order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &Metric)> {
        self.entries.iter().map(|(k, v)| (*k, v))
    }
}
