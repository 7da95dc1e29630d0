//! naga validation of the WGSL, the way wgpu validates it, with errors mapped back to the file
//! they come from.
//!
//! A set is the files of `shaders/` (or a user's folder over them) and the registered programs.
//! Each program is composed from its entry file and the modules it `#import`s with naga_oil
//! (the same code build.rs uses), which keeps the offset of every module, so an error prints as
//! naga's annotated snippet in its own file: a modder sees `model.wgsl:120:5`.
//!
//! Everything here is CPU only (no `Device`); composing and validating a program takes a few ms.
use crate::error::{Error, Result};
pub use crate::shader_interface::compose::WgslFile;
use codespan_reporting::diagnostic::{Diagnostic as CsDiagnostic, Label};
use codespan_reporting::files::SimpleFiles;
use naga_oil::compose::{ComposerError, ComposerErrorInner};
use std::path::{Path, PathBuf};

/// A program to build from a set: its name and its entry file (index into [`ShaderSet::files`]).
#[derive(Clone, Debug)]
pub struct ProgramEntry {
    pub name: String,
    pub file: usize,
}

/// WGSL files and the programs made from them. Files with a `#define_import_path` are modules
/// the others import; every other file is a program's entry.
#[derive(Clone, Debug, Default)]
pub struct ShaderSet {
    pub files: Vec<WgslFile>,
    pub programs: Vec<ProgramEntry>,
}

impl ShaderSet {
    /// Cheap: the built-in files and every registered program (the shader registry).
    pub fn builtin() -> Self {
        let files = crate::shader_interface::registry::builtin_files();
        let programs = crate::shader_interface::programs::PROGRAMS
            .iter()
            .filter_map(|p| {
                let file = files.iter().position(|f| f.name == p.file)?;
                Some(ProgramEntry {
                    name: p.name.to_string(),
                    file,
                })
            })
            .collect();
        ShaderSet { files, programs }
    }

    /// Reads `dir` over `base`: a file of the same name replaces the built-in one, a missing
    /// one keeps it (so a modder can override only `model.wgsl`); another file is a module
    /// others may import (it has `#define_import_path`) or a program of its own. Errors name
    /// the file.
    pub fn from_dir(dir: &Path, base: &ShaderSet) -> Result<Self> {
        let entries = std::fs::read_dir(dir).map_err(|e| Error::file(dir, e))?;
        let mut paths: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "wgsl"))
            .collect();
        paths.sort();
        let mut set = base.clone();
        for path in paths {
            let source = crate::limits::WGSL.read_text(&path)?;
            let name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let file = WgslFile {
                name: name.clone(),
                path: path.display().to_string(),
                source,
            };
            match set.files.iter().position(|f| f.name == name) {
                Some(i) => set.files[i] = file,
                None => {
                    let program = file.import_path().is_none();
                    set.files.push(file);
                    if program {
                        set.programs.push(ProgramEntry {
                            name: name.trim_end_matches(".wgsl").to_string(),
                            file: set.files.len() - 1,
                        });
                    }
                }
            }
        }
        Ok(set)
    }

    pub fn program(&self, name: &str) -> Option<&ProgramEntry> {
        self.programs.iter().find(|m| m.name == name)
    }

    /// Cheap: the files that are importable modules.
    pub fn modules(&self) -> Vec<usize> {
        (0..self.files.len())
            .filter(|&i| self.files[i].import_path().is_some())
            .collect()
    }

    /// The index of the file whose path naga_oil reports.
    pub fn file_by_path(&self, path: &str) -> Option<usize> {
        self.files.iter().position(|f| f.path == path)
    }
}

/// What failed, for the report and `--json`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Stage {
    /// A file could not be read.
    Read,
    /// WGSL syntax or typing (naga's front end).
    Parse,
    /// naga's IR validator with the device's capabilities.
    Validate,
    /// `@group/@binding` against the Rust bind group layouts.
    Bindings,
    Spirv,
    Msl,
    Hlsl,
    Glsl,
    /// wgpu refused the module or a pipeline (caught in an error scope).
    Device,
}

/// One error, located in a piece file when it has a location.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Diagnostic {
    pub stage: Stage,
    /// The module it was found in (`model`, ...).
    pub module: String,
    /// The piece file (path or `shaders/NAME`); the module's own file when there is no location.
    pub file: String,
    /// 1-based, in `file`; `None` when the error has no source location (back ends, device).
    pub line: Option<u32>,
    pub column: Option<u32>,
    pub entry_point: Option<String>,
    pub message: String,
    /// naga's annotated source snippet (plain text, no colours).
    pub snippet: String,
}

impl Diagnostic {
    /// An error with no source location.
    pub fn general(
        stage: Stage,
        module: &str,
        file: &Path,
        message: impl std::fmt::Display,
    ) -> Self {
        Diagnostic {
            stage,
            module: module.to_string(),
            file: file.display().to_string(),
            line: None,
            column: None,
            entry_point: None,
            message: message.to_string(),
            snippet: String::new(),
        }
    }
}

impl std::fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.snippet.is_empty() {
            let ep = self
                .entry_point
                .as_deref()
                .map(|e| format!(" (entry point {e})"))
                .unwrap_or_default();
            let at = match (self.line, self.column) {
                (Some(l), Some(c)) => format!(":{l}:{c}"),
                (Some(l), None) => format!(":{l}"),
                _ => String::new(),
            };
            write!(f, "error: {}{at}{ep}: {}", self.file, self.message)
        } else {
            f.write_str(self.snippet.trim_end())
        }
    }
}

/// Shader errors as one value: what the viewer shows and `reload_shaders` returns.
#[derive(Clone, Debug)]
pub struct ShaderErrors(pub Vec<Diagnostic>);

impl std::fmt::Display for ShaderErrors {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, d) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ShaderErrors {}

/// 1-based line and column (in characters) of a byte offset.
fn line_column(source: &str, offset: usize) -> (u32, u32) {
    let mut offset = offset.min(source.len());
    while !source.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &source[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map(|i| i + 1).unwrap_or(0);
    let column = before[line_start..].chars().count() + 1;
    (line as u32, column as u32)
}

/// The capabilities `validate-shaders` assumes without a device: every feature the renderer
/// may request and a fully compliant (non-downlevel) adapter.
pub fn default_capabilities() -> naga::valid::Capabilities {
    wgpu_naga_bridge::features_to_naga_capabilities(
        crate::gpu::context::REQUESTED_FEATURES,
        wgpu::DownlevelFlags::compliant(),
    )
}

/// A naga_oil error as a diagnostic in the file it points into. `composer` must be the one
/// that produced it.
pub fn compose_diagnostic(
    set: &ShaderSet,
    composer: &naga_oil::compose::Composer,
    program: &str,
    error: &ComposerError,
) -> Diagnostic {
    let path = error.source.path(composer).clone();
    let source = error.source.source(composer).into_owned();
    let shift = error.source.offset();
    let map = |r: std::ops::Range<usize>| {
        let mask = (1usize << 21) - 1;
        ((r.start & mask).saturating_sub(shift))..((r.end & mask).saturating_sub(shift))
    };
    let mut notes = Vec::new();
    let (message, labels): (String, Vec<(std::ops::Range<usize>, String)>) = match &error.inner {
        ComposerErrorInner::WgslParseError(e) => {
            notes.extend(e.notes().map(|n| format!("note: {n}")));
            (
                e.message().to_string(),
                e.labels()
                    .filter_map(|(s, t)| s.to_range().map(|r| (map(r), t.to_string())))
                    .collect(),
            )
        }
        ComposerErrorInner::ShaderValidationError(e)
        | ComposerErrorInner::HeaderValidationError(e) => {
            let mut source_err: &dyn std::error::Error = e.as_inner();
            while let Some(next) = source_err.source() {
                notes.push(next.to_string());
                source_err = next;
            }
            (
                e.as_inner().to_string(),
                e.spans()
                    .filter_map(|(s, t)| s.to_range().map(|r| (map(r), t.clone())))
                    .collect(),
            )
        }
        ComposerErrorInner::ImportNotFound(what, pos) => (
            format!("import `{what}` not found (no file in the set has that #define_import_path)"),
            vec![(*pos..*pos, "imported here".to_string())],
        ),
        // The preprocessor's errors carry a byte position: a line to show as well.
        ComposerErrorInner::ImportParseError(_, pos)
        | ComposerErrorInner::NotEnoughEndIfs(pos)
        | ComposerErrorInner::TooManyEndIfs(pos)
        | ComposerErrorInner::ElseWithoutCondition(pos)
        | ComposerErrorInner::UnknownShaderDefOperator { pos, .. }
        | ComposerErrorInner::UnknownShaderDef { pos, .. }
        | ComposerErrorInner::InvalidShaderDefComparisonValue { pos, .. }
        | ComposerErrorInner::OverrideNotVirtual { pos, .. } => (
            error.inner.to_string(),
            vec![(map(*pos..*pos), "here".to_string())],
        ),
        ComposerErrorInner::DecorationInSource(r) => (
            error.inner.to_string(),
            vec![(map(r.clone()), "here".to_string())],
        ),
        other => (other.to_string(), Vec::new()),
    };
    let message = super::naga_text::plain_ir(&undecorate(&message));
    // naga's "Expression [14] is invalid" restates the label; the notes after it say why.
    let notes: Vec<String> = notes
        .iter()
        .map(|n| super::naga_text::plain_ir(&undecorate(n)))
        .filter(|n| !(n.starts_with("this ") && n.ends_with(" is invalid")))
        .collect();
    // A validation error points into the composed source, whose imported names carry
    // naga_oil's markers: the snippet shows the text as the user wrote it.
    let (source, offsets) = super::naga_text::strip_markers(&source);
    let at = |o: usize| offsets.get(o).copied().unwrap_or(source.len());
    let mut labels: Vec<(std::ops::Range<usize>, String)> = labels
        .into_iter()
        .map(|(r, t)| (at(r.start)..at(r.end), t))
        .collect();
    if labels.is_empty() {
        if let Some(o) = super::naga_text::locate(&message, &source) {
            labels.push((o..o + 2, "here".to_string()));
        }
    }
    let file = set
        .file_by_path(&path)
        .map(|i| set.files[i].path.clone())
        .unwrap_or(path);
    let first = labels.first().map(|(r, _)| line_column(&source, r.start));
    let snippet = if labels.is_empty() {
        String::new()
    } else {
        let mut files = SimpleFiles::new();
        let id = files.add(file.clone(), source.clone());
        let len = source.len();
        let d = CsDiagnostic::error()
            .with_message(&message)
            .with_labels(
                labels
                    .iter()
                    .map(|(r, t)| {
                        Label::primary(id, r.start.min(len)..r.end.min(len).max(r.start.min(len)))
                            .with_message(super::naga_text::plain_ir(&undecorate(t)))
                    })
                    .collect(),
            )
            .with_notes(notes.clone());
        codespan_reporting::term::emit_into_string(
            &codespan_reporting::term::Config::default(),
            &files,
            &d,
        )
        .unwrap_or_default()
    };
    let mut full = message;
    for n in notes {
        full.push_str("\n  ");
        full.push_str(&n);
    }
    Diagnostic {
        stage: match error.inner {
            ComposerErrorInner::ShaderValidationError(_)
            | ComposerErrorInner::HeaderValidationError(_) => Stage::Validate,
            _ => Stage::Parse,
        },
        module: program.to_string(),
        file,
        line: first.map(|(l, _)| l),
        column: first.map(|(_, c)| c),
        entry_point: None,
        message: full,
        snippet,
    }
}

/// Names naga_oil decorated (`ItemX_naga_oil_mod_X<base32 module>X`) as `module::Item`.
pub fn undecorate(text: &str) -> String {
    const PRE: &str = "X_naga_oil_mod_X";
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find(PRE) {
        let after = &rest[i + PRE.len()..];
        let end = after
            .find(|c: char| !c.is_ascii_alphanumeric())
            .unwrap_or(after.len());
        let encoded = after[..end].strip_suffix('X').unwrap_or(&after[..end]);
        // The item name is the identifier right before the marker.
        let head = &rest[..i];
        let start = head
            .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .map_or(0, |p| p + 1);
        match data_encoding::BASE32_NOPAD.decode(encoded.as_bytes()) {
            Ok(bytes) => {
                out.push_str(&head[..start]);
                out.push_str(&String::from_utf8_lossy(&bytes));
                out.push_str("::");
                out.push_str(&head[start..]);
            }
            Err(_) => out.push_str(&rest[..i + PRE.len() + end]),
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out
}

/// The file and 1-based line/column of the declaration of global `name` (undecorated) in
/// `set`, for binding issues (their naga spans are in the composed module).
pub fn locate_global(
    set: &ShaderSet,
    program: &ProgramEntry,
    name: &str,
) -> Option<(usize, u32, u32)> {
    let plain = undecorate(name);
    let item = plain.rsplit("::").next().unwrap_or(&plain);
    let module = plain.rsplit_once("::").map(|(m, _)| m.to_string());
    let candidates: Vec<usize> = match &module {
        Some(m) => (0..set.files.len())
            .filter(|&i| set.files[i].import_path().as_deref() == Some(m.as_str()))
            .collect(),
        None => vec![program.file],
    };
    for i in candidates {
        let src = &set.files[i].source;
        for pattern in [format!("> {item}:"), format!("var {item}:")] {
            if let Some(pos) = src.find(&pattern) {
                let (l, c) = line_column(src, pos);
                return Some((i, l, c));
            }
        }
    }
    None
}
