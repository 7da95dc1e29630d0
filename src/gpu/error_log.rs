//! The GPU errors wgpu reported outside an error scope, deduplicated: an error that recurs
//! every frame (a draw the device refuses) is one entry with a count, reported once, instead of
//! a new line per frame in the log and the status line.
//!
//! Errors of an operation that runs inside its own error scope (a texture upload, a material's
//! bind group: [`super::shaders::scoped`]) never reach this log: the caller names the model,
//! material or texture in its own report.

/// Distinct messages kept; beyond it further new messages only count in [`ErrorLog::dropped`],
/// so a message that varies per frame cannot grow the log without bound.
const MAX_DISTINCT: usize = 64;

/// One distinct error and how often wgpu reported it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GpuError {
    pub message: String,
    pub count: u64,
}

impl std::fmt::Display for GpuError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.count > 1 {
            write!(f, "{} (reported {} times)", self.message, self.count)
        } else {
            f.write_str(&self.message)
        }
    }
}

/// wgpu's error text ("Validation Error", "Caused by:", the call, the reason, each on its own
/// line) as one line, as every message of this tool is: "Validation Error: Caused by: In
/// Device::create_buffer, label = 'x': reason".
pub fn one_line(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if !out.is_empty() {
            out.push_str(if out.ends_with(':') { " " } else { ": " });
        }
        out.push_str(line);
    }
    out
}

#[derive(Debug, Default)]
pub struct ErrorLog {
    /// Each distinct error, and whether [`ErrorLog::take_new`] handed it out already.
    entries: Vec<(GpuError, bool)>,
    /// New messages not kept because [`MAX_DISTINCT`] were.
    pub dropped: u64,
}

impl ErrorLog {
    /// Counts `message`; true when it is new (the caller logs it then, and only then).
    pub fn record(&mut self, message: String) -> bool {
        if let Some((e, _)) = self.entries.iter_mut().find(|(e, _)| e.message == message) {
            e.count += 1;
            return false;
        }
        if self.entries.len() >= MAX_DISTINCT {
            self.dropped += 1;
            return false;
        }
        self.entries.push((GpuError { message, count: 1 }, false));
        true
    }

    /// The errors not handed out before, each once with its count so far. An error taken
    /// here that recurs later only counts up ([`ErrorLog::all`]) until [`ErrorLog::clear`].
    pub fn take_new(&mut self) -> Vec<GpuError> {
        self.entries
            .iter_mut()
            .filter(|(_, taken)| !*taken)
            .map(|(e, taken)| {
                *taken = true;
                e.clone()
            })
            .collect()
    }

    /// Every distinct error so far with its count, taken or not.
    pub fn all(&self) -> Vec<GpuError> {
        self.entries.iter().map(|(e, _)| e.clone()).collect()
    }

    /// Forgets everything: the next occurrence of any error is new again (a new input of a
    /// batch, a new test).
    pub fn clear(&mut self) {
        self.entries.clear();
        self.dropped = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_recurring_message_is_one_entry_with_its_count_handed_out_once() {
        let mut log = ErrorLog::default();
        assert!(log.record("a".into()));
        assert!(!log.record("a".into()));
        assert!(log.record("b".into()));
        let new = log.take_new();
        assert_eq!(new.len(), 2);
        assert_eq!(new[0].to_string(), "a (reported 2 times)");
        assert_eq!(new[1].to_string(), "b");
        log.record("a".into());
        assert!(log.take_new().is_empty());
        assert_eq!(log.all()[0].count, 3);
        log.clear();
        assert!(log.record("a".into()));
    }

    #[test]
    fn wgpu_text_becomes_one_line() {
        assert_eq!(
            one_line("Validation Error\n\nCaused by:\n  In Device::create_buffer, label = 'x'\n    bad usage\n"),
            "Validation Error: Caused by: In Device::create_buffer, label = 'x': bad usage"
        );
    }

    #[test]
    fn distinct_messages_are_bounded() {
        let mut log = ErrorLog::default();
        for i in 0..MAX_DISTINCT + 5 {
            log.record(format!("error {i}"));
        }
        assert_eq!(log.all().len(), MAX_DISTINCT);
        assert_eq!(log.dropped, 5);
    }
}
