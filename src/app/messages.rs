//! The messages panel: what the status line only counts or shows for a moment, kept in a
//! list: load warnings, `check` findings of the open models, save results and shader reloads.
use crate::validate::check::{Finding, Severity};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    Info,
    Warning,
    Error,
}

impl Level {
    fn name(self) -> &'static str {
        match self {
            Level::Info => "info",
            Level::Warning => "warning",
            Level::Error => "error",
        }
    }

    fn color(self, ui: &egui::Ui) -> egui::Color32 {
        match self {
            Level::Info => ui.visuals().text_color(),
            Level::Warning => ui.visuals().warn_fg_color,
            Level::Error => ui.visuals().error_fg_color,
        }
    }
}

impl From<Severity> for Level {
    fn from(s: Severity) -> Level {
        match s {
            Severity::Error => Level::Error,
            Severity::Warning => Level::Warning,
            Severity::Info => Level::Info,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub level: Level,
    /// What it is about: a document's title, "save", "shaders".
    pub source: String,
    pub text: String,
}

/// The most messages kept (the oldest go first).
const KEEP: usize = 500;

#[derive(Debug, Default)]
pub struct Messages {
    pub list: Vec<Message>,
    /// The window is shown.
    pub open: bool,
}

impl Messages {
    pub fn push(&mut self, level: Level, source: &str, text: impl Into<String>) {
        self.list.push(Message {
            level,
            source: source.to_string(),
            text: text.into(),
        });
        if self.list.len() > KEEP {
            self.list.drain(..self.list.len() - KEEP);
        }
    }

    /// A `check` finding of document `source`.
    pub fn push_finding(&mut self, source: &str, f: &Finding) {
        let subject = if f.subject.is_empty() {
            String::new()
        } else {
            format!("{}: ", f.subject)
        };
        self.push(
            f.severity.into(),
            source,
            format!("[{}] {subject}{} (fix: {})", f.rule, f.message, f.fix),
        );
    }

    pub fn count(&self, level: Level) -> usize {
        self.list.iter().filter(|m| m.level == level).count()
    }

    /// The status bar's button that opens the window, with the counts.
    pub fn button(&mut self, ui: &mut egui::Ui) {
        let (e, w) = (self.count(Level::Error), self.count(Level::Warning));
        let text = match (e, w) {
            (0, 0) => format!("Messages ({})", self.list.len()),
            (0, w) => format!("Messages: {}", count(w, "warning")),
            (e, w) => format!("Messages: {}, {}", count(e, "error"), count(w, "warning")),
        };
        if ui
            .selectable_label(self.open, text)
            .on_hover_text("Load warnings, check findings, saves and shader reloads")
            .clicked()
        {
            self.open = !self.open;
        }
    }

    pub fn window(&mut self, ctx: &egui::Context) {
        if !self.open {
            return;
        }
        let mut open = true;
        let mut clear = false;
        egui::Window::new("Messages")
            .open(&mut open)
            .default_size([560.0, 280.0])
            .show(ctx, |ui| {
                if ui.button("Clear").clicked() {
                    clear = true;
                }
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .stick_to_bottom(true)
                    .show(ui, |ui| {
                        if self.list.is_empty() {
                            ui.label("No messages.");
                        }
                        for m in &self.list {
                            ui.colored_label(
                                m.level.color(ui),
                                format!("{} · {}: {}", m.level.name(), m.source, m.text),
                            );
                        }
                    });
            });
        if clear {
            self.list.clear();
        }
        self.open = open;
    }
}

/// "1 warning", "2 warnings".
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn counts_agree_with_their_noun() {
        assert_eq!(super::count(1, "warning"), "1 warning");
        assert_eq!(super::count(0, "warning"), "0 warnings");
        assert_eq!(super::count(3, "error"), "3 errors");
    }
}
