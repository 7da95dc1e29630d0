//! `smush-viewer check`: validation of model folders against the game's program table.
//!
//! Severities: **error** = the game draws a checkerboard, skips the mesh or fails to load
//! (missing attributes, unknown shader label, missing material, duplicate labels, missing
//! texture, wrong texture dimension, unreadable file); **warning** = it renders, but wrongly
//! (sRGB/unorm mismatch, clamped UVs, premultiplied + SrcAlpha, anisotropy with nearest,
//! brightness advice, unused parameters, RENORMAL without adjacency: broken normals in game);
//! **info** = everything else (required parameters the material lacks, which the game reads as
//! zero; numdlb entries naming meshes that do not exist). Skin weights and `--anim` tracks:
//! [`super::skinning`].
use crate::load::model_folder::{is_model_folder, read_folder};
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Error,
    Warning,
    Info,
}

impl Severity {
    pub fn name(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Info => "info",
        }
    }
}

/// One problem: which rule, where (file and material or mesh), what, and how to fix it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Finding {
    pub severity: Severity,
    /// Stable rule id, e.g. `missing-attribute` (for scripts and tests).
    pub rule: &'static str,
    pub file: PathBuf,
    /// `material 'X'`, `mesh 'Y'` or empty for file-level findings.
    pub subject: String,
    pub message: String,
    pub fix: String,
}

#[derive(Debug, Clone, Default, Serialize)]
pub struct CheckReport {
    /// The model folders checked.
    pub folders: Vec<PathBuf>,
    pub findings: Vec<Finding>,
}

impl CheckReport {
    pub fn push(
        &mut self,
        severity: Severity,
        rule: &'static str,
        file: &Path,
        subject: impl Into<String>,
        message: impl Into<String>,
        fix: impl Into<String>,
    ) {
        self.findings.push(Finding {
            severity,
            rule,
            file: file.to_path_buf(),
            subject: subject.into(),
            message: message.into(),
            fix: fix.into(),
        });
    }

    pub fn has_errors(&self) -> bool {
        self.count(Severity::Error) > 0
    }

    pub fn count(&self, s: Severity) -> usize {
        self.findings.iter().filter(|f| f.severity == s).count()
    }

    /// Findings of one rule (tests and scripts).
    pub fn rule(&self, rule: &str) -> Vec<&Finding> {
        self.findings.iter().filter(|f| f.rule == rule).collect()
    }

    /// The human report: one line per finding, errors first, then a summary.
    pub fn to_text(&self) -> String {
        let mut sorted: Vec<&Finding> = self.findings.iter().collect();
        sorted.sort_by_key(|f| f.severity);
        let mut out = String::new();
        for f in sorted {
            let subject = if f.subject.is_empty() {
                String::new()
            } else {
                format!(" {}:", f.subject)
            };
            out.push_str(&format!(
                "{}: {}:{} {} [{}]\n    fix: {}\n",
                f.severity.name(),
                f.file.display(),
                subject,
                f.message,
                f.rule,
                f.fix
            ));
        }
        out.push_str(&format!(
            "{} folder(s) checked: {} error(s), {} warning(s), {} info\n",
            self.folders.len(),
            self.count(Severity::Error),
            self.count(Severity::Warning),
            self.count(Severity::Info)
        ));
        out
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}

/// Checks a model folder, or every model folder below a directory.
pub fn check_path(path: &Path) -> CheckReport {
    check_path_with(path, &[])
}

/// [`check_path`], and each animation of `animations` against every folder (tracks naming
/// bones, mesh objects or materials the model lacks).
pub fn check_path_with(path: &Path, animations: &[PathBuf]) -> CheckReport {
    let mut report = CheckReport::default();
    let folders: Vec<PathBuf> = if is_model_folder(path) {
        vec![path.to_path_buf()]
    } else if path.is_dir() {
        match crate::load::find_models(path) {
            Ok(found) => found.into_iter().filter(|p| p.is_dir()).collect(),
            Err(e) => {
                report.push(
                    Severity::Error,
                    "unreadable-file",
                    path,
                    "",
                    e.to_string(),
                    "check the path and its permissions",
                );
                return report;
            }
        }
    } else {
        Vec::new()
    };
    if folders.is_empty() {
        report.push(
            Severity::Error,
            "no-model-folder",
            path,
            "",
            "no model folder (a folder with model.numshb) here or below",
            "pass a model folder such as fighter/mario/model/body/c00",
        );
    }
    for dir in folders {
        match read_folder(&dir) {
            Ok(folder) => {
                super::material::check_folder(&folder, &mut report);
                super::skinning::check_skinning(&folder, &mut report);
                for anim in animations {
                    super::skinning::check_animation(&folder, anim, &mut report);
                }
            }
            Err(e) => report.push(
                Severity::Error,
                "unreadable-file",
                &dir,
                "",
                e.to_string(),
                "check the folder's permissions",
            ),
        }
        report.folders.push(dir);
    }
    report
}
