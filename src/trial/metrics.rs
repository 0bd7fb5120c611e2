//! Trial figures: named values with units in their names, or the reason a
//! figure could not be determined (never a made-up number).

/// A figure: its value, or why it was not determined.
pub type Metric = Result<f64, String>;

/// Trial figures in a stable order (the order they were first recorded).
///
/// A short list searched in order: a trial records a few dozen figures, and a list with a
/// comparison of names is cheaper than hashing every name (the map this was, with the standard
/// library's SipHash, took 3 % of a fleet check's instructions).
#[derive(Debug, Clone, Default)]
pub struct Metrics {
    entries: Vec<(&'static str, Metric)>,
}

/// Equal when the same names carry equal figures, in whatever order they were recorded.
impl PartialEq for Metrics {
    fn eq(&self, other: &Metrics) -> bool {
        self.entries.len() == other.entries.len() && self.entries.iter().all(|(k, m)| other.get(k) == Some(m))
    }
}

impl Metrics {
    /// No figures yet.
    pub fn new() -> Metrics {
        Metrics::default()
    }

    /// Record a determined figure.
    pub fn set(&mut self, name: &'static str, value: f64) {
        self.put(name, Ok(value));
    }

    /// Record a figure that could not be determined, with the reason.
    pub fn undetermined(&mut self, name: &'static str, reason: impl Into<String>) {
        self.put(name, Err(reason.into()));
    }

    /// Record a value or a reason (a name recorded before keeps its place and takes the new one).
    pub fn put(&mut self, name: &'static str, m: Metric) {
        match self.entries.iter_mut().find(|(k, _)| *k == name) {
            Some(entry) => entry.1 = m,
            None => self.entries.push((name, m)),
        }
    }

    /// A figure by name.
    pub fn get(&self, name: &str) -> Option<&Metric> {
        self.entries.iter().find(|(k, _)| *k == name).map(|(_, m)| m)
    }

    /// A determined figure by name.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.get(name).and_then(|m| m.as_ref().ok().copied())
    }

    /// How many figures are recorded.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether no figure is recorded.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// All figures in order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &Metric)> {
        self.entries.iter().map(|(k, v)| (*k, v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_name_recorded_again_keeps_its_place_and_equality_ignores_order() {
        let mut a = Metrics::new();
        a.set("x", 1.0);
        a.undetermined("y", "why");
        a.set("x", 2.0);
        let names: Vec<&str> = a.iter().map(|(k, _)| k).collect();
        assert_eq!(names, ["x", "y"]);
        assert_eq!(a.value("x"), Some(2.0));
        assert_eq!(a.get("y"), Some(&Err("why".to_string())));
        assert_eq!(a.value("y"), None);
        assert_eq!(a.get("z"), None);
        let mut b = Metrics::new();
        b.undetermined("y", "why");
        b.set("x", 2.0);
        assert_eq!(a, b);
        b.set("x", 3.0);
        assert_ne!(a, b);
        b.set("x", 2.0);
        b.set("z", 0.0);
        assert_ne!(a, b);
    }
}
