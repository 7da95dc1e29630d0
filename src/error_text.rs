//! Error text for people: one short line out of a library's multi-line report (binrw's
//! coloured traces, panic payloads). A leaf module (std, anstream, log), so every layer can
//! word its errors the same way without importing another layer.

/// Longest reason kept in a one-line message (characters).
const MAX_REASON: usize = 240;

/// An error's text as one short line without terminal colour codes: the first meaningful
/// line (binrw's traces start with decoration), with the second in parentheses when there is
/// one, cut at [`MAX_REASON`] characters. The full text is logged at debug level (`-v`).
pub fn one_line(e: &dyn std::fmt::Display) -> String {
    let full = strip_ansi(&e.to_string());
    let mut lines = full.lines().filter_map(meaningful);
    let first = lines.next().unwrap_or_default();
    let text = match lines.find(|l| *l != first) {
        Some(second) => format!("{first} ({second})"),
        None => first,
    };
    let more = full.lines().filter(|l| !l.trim().is_empty()).count() > 1;
    if more {
        log::debug!("full error: {full}");
    }
    let mut out: String = text.chars().take(MAX_REASON).collect();
    if more || text.chars().count() > MAX_REASON {
        out.push_str(" …");
    }
    out
}

/// A trace line's message, or `None` for decoration (box drawing, headers, source locations).
fn meaningful(line: &str) -> Option<String> {
    let is_box = |c: char| ('\u{2500}'..='\u{257F}').contains(&c);
    let had_box = line.chars().any(is_box);
    let text: String = line.chars().filter(|c| !is_box(*c)).collect();
    let mut text = text.trim();
    // "0: Error: message" → "message".
    if let Some((n, rest)) = text.split_once(':') {
        if !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()) {
            text = rest.trim();
        }
    }
    text = text.strip_prefix("Error:").unwrap_or(text).trim();
    text = text.trim_end_matches("...").trim_end_matches(':').trim();
    let decoration = text.is_empty()
        || text == "Backtrace"
        || (had_box && !text.contains(' '))
        || text.starts_with("at ")
        || text.starts_with("...");
    (!decoration).then(|| text.to_string())
}

/// Removes terminal escape sequences (binrw colours its traces).
pub fn strip_ansi(s: &str) -> String {
    anstream::adapter::strip_str(s).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_keeps_the_first_line_without_colour() {
        let trace = "\u{1b}[1mbad magic\u{1b}[0m at 0x4:\n  ╭─ trace\n  │ 0: frame\n";
        assert_eq!(one_line(&trace), "bad magic at 0x4 …");
        // binrw's shape: a decorated header, the error, boxed causes, the location.
        let binrw = "\n ╺━━┅ Backtrace ┅━━╸\n\n 0: Error: no variants matched at 0x10...\n   \
                     ╭──┄ Hlpb ┄──\n   ┆\n   ┆bad magic at 0x10: [1, 2]\n   ╰────\n    \
                     ...While parsing field 'data' in SsbhFile\n     at lib.rs:500\n";
        assert_eq!(
            one_line(&binrw),
            "no variants matched at 0x10 (bad magic at 0x10: [1, 2]) …"
        );
        let long = "x".repeat(1000);
        assert_eq!(one_line(&long).chars().count(), MAX_REASON + 2);
        assert_eq!(one_line(&"plain"), "plain");
    }
}
