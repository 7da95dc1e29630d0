//! naga validation of the WGSL, the way wgpu validates it, with errors mapped back to the piece
//! file they come from.
//!
//! A module is the plain concatenation of its pieces (`common.wgsl` + `model.wgsl`, ...), so
//! a byte offset in the composed source maps to one piece by its start offset. Errors print as
//! naga's annotated snippets (codespan), but each label points into its own piece file, so a
//! modder sees `model.wgsl:120:5`, not a line of the composed text.
//!
//! Everything here is CPU only (no `Device`); parsing and validating a module takes a few ms.
use crate::error::{Error, Result};
use codespan_reporting::diagnostic::{Diagnostic as CsDiagnostic, Label};
use codespan_reporting::files::SimpleFiles;
use std::path::{Path, PathBuf};

/// One WGSL file: a module of its own or an include piece.
#[derive(Clone, Debug)]
pub struct Piece {
    /// File name, as in `shaders/` (`model.wgsl`).
    pub name: String,
    /// Where it was read from; `None` = the built-in copy.
    pub path: Option<PathBuf>,
    pub source: String,
}

impl Piece {
    /// The name errors use: the path it was read from, else `shaders/NAME`.
    pub fn display(&self) -> String {
        match &self.path {
            Some(p) => p.display().to_string(),
            None => format!("shaders/{}", self.name),
        }
    }
}

/// A module the renderer (or a user) builds: the pieces it is concatenated from, in order.
#[derive(Clone, Debug)]
pub struct ModuleSpec {
    /// `model`, `bloom`, `post`, or the file stem of an extra file.
    pub name: String,
    /// Indices into [`ShaderSet::pieces`]; all but the last are include pieces.
    pub pieces: Vec<usize>,
}

/// A set of WGSL pieces and the modules made from them.
#[derive(Clone, Debug, Default)]
pub struct ShaderSet {
    pub pieces: Vec<Piece>,
    pub modules: Vec<ModuleSpec>,
}

impl ShaderSet {
    /// Cheap: a set from `(module name, [(file name, source)])` lists, pieces shared by name.
    pub fn from_parts(modules: &[(&str, &[(&str, &str)])]) -> Self {
        let mut set = ShaderSet::default();
        for (name, pieces) in modules {
            let indices = pieces
                .iter()
                .map(|(file, src)| set.piece_index(file, None, src))
                .collect();
            set.modules.push(ModuleSpec {
                name: name.to_string(),
                pieces: indices,
            });
        }
        set
    }

    fn piece_index(&mut self, name: &str, path: Option<PathBuf>, source: &str) -> usize {
        if let Some(i) = self.pieces.iter().position(|p| p.name == name) {
            return i;
        }
        self.pieces.push(Piece {
            name: name.to_string(),
            path,
            source: source.to_string(),
        });
        self.pieces.len() - 1
    }

    /// Reads `dir` over `base` (the built-in set): a file of the same name replaces the
    /// built-in piece, a missing one keeps it (so a modder can override only `model.wgsl`),
    /// and every other `*.wgsl` in `dir` becomes a module of its own. Errors name the file.
    pub fn from_dir(dir: &Path, base: &ShaderSet) -> Result<Self> {
        let entries = std::fs::read_dir(dir).map_err(|e| Error::file(dir, e))?;
        let mut files: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "wgsl"))
            .collect();
        files.sort();
        let mut set = base.clone();
        for path in files {
            let source = std::fs::read_to_string(&path).map_err(|e| Error::file(&path, e))?;
            let name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            match set.pieces.iter_mut().find(|p| p.name == name) {
                Some(p) => {
                    p.source = source;
                    p.path = Some(path);
                }
                None => {
                    let stem = name.trim_end_matches(".wgsl").to_string();
                    let i = set.piece_index(&name, Some(path), &source);
                    set.modules.push(ModuleSpec {
                        name: stem,
                        pieces: vec![i],
                    });
                }
            }
        }
        Ok(set)
    }

    pub fn module(&self, name: &str) -> Option<&ModuleSpec> {
        self.modules.iter().find(|m| m.name == name)
    }

    /// Include pieces: those some module concatenates before its own file.
    pub fn includes(&self) -> Vec<usize> {
        let mut v: Vec<usize> = self
            .modules
            .iter()
            .flat_map(|m| m.pieces[..m.pieces.len().saturating_sub(1)].iter().copied())
            .collect();
        v.sort();
        v.dedup();
        v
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
            write!(f, "error: {}{ep}: {}", self.file, self.message)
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

/// A module concatenated from its pieces, with the byte offset each piece starts at.
pub struct Composed<'a> {
    pub set: &'a ShaderSet,
    pub spec: &'a ModuleSpec,
    pub source: String,
    starts: Vec<usize>,
}

impl<'a> Composed<'a> {
    pub fn new(set: &'a ShaderSet, spec: &'a ModuleSpec) -> Self {
        let mut source = String::new();
        let mut starts = Vec::new();
        for &i in &spec.pieces {
            starts.push(source.len());
            let src = &set.pieces[i].source;
            source.push_str(src);
            if !src.ends_with('\n') {
                source.push('\n');
            }
        }
        Composed {
            set,
            spec,
            source,
            starts,
        }
    }

    /// (position in `spec.pieces`, byte offset inside that piece) of a composed offset.
    fn locate(&self, offset: usize) -> (usize, usize) {
        let k = self
            .starts
            .iter()
            .rposition(|&s| s <= offset)
            .unwrap_or_default();
        let len = self.set.pieces[self.spec.pieces[k]].source.len();
        (k, (offset - self.starts[k]).min(len))
    }

    fn last_file(&self) -> String {
        self.spec
            .pieces
            .last()
            .map(|&i| self.set.pieces[i].display())
            .unwrap_or_default()
    }

    /// A diagnostic whose labels are composed-source spans, rendered over the piece files.
    pub fn diagnostic(
        &self,
        stage: Stage,
        message: &str,
        labels: &[(naga::Span, String)],
        notes: Vec<String>,
    ) -> Diagnostic {
        let mut files = SimpleFiles::new();
        let ids: Vec<usize> = self
            .spec
            .pieces
            .iter()
            .map(|&i| {
                let p = &self.set.pieces[i];
                files.add(p.display(), p.source.clone())
            })
            .collect();
        let mut cs_labels = Vec::new();
        let mut first = None;
        for (span, text) in labels {
            let Some(range) = span.to_range() else {
                continue;
            };
            let (k, start) = self.locate(range.start);
            let (k2, end) = self.locate(range.end.max(range.start));
            let end = if k2 == k { end.max(start) } else { start };
            first.get_or_insert((k, start));
            cs_labels.push(Label::primary(ids[k], start..end).with_message(text.clone()));
        }
        let (file, line, column) = match first {
            Some((k, off)) => {
                let piece = &self.set.pieces[self.spec.pieces[k]];
                let (l, c) = line_column(&piece.source, off);
                (piece.display(), Some(l), Some(c))
            }
            None => (self.last_file(), None, None),
        };
        let snippet = if cs_labels.is_empty() {
            String::new()
        } else {
            let d = CsDiagnostic::error()
                .with_message(message)
                .with_labels(cs_labels)
                .with_notes(notes.clone());
            codespan_reporting::term::emit_into_string(
                &codespan_reporting::term::Config::default(),
                &files,
                &d,
            )
            .unwrap_or_default()
        };
        let mut message = message.to_string();
        for n in notes {
            message.push_str("\n  ");
            message.push_str(&n);
        }
        Diagnostic {
            stage,
            module: self.spec.name.clone(),
            file,
            line,
            column,
            entry_point: None,
            message,
            snippet,
        }
    }

    /// An error with no source location (a back end, the device).
    pub fn plain(&self, stage: Stage, entry_point: Option<&str>, message: String) -> Diagnostic {
        Diagnostic {
            stage,
            module: self.spec.name.clone(),
            file: self.last_file(),
            line: None,
            column: None,
            entry_point: entry_point.map(str::to_string),
            message,
            snippet: String::new(),
        }
    }
}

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

/// Cheap (CPU only): parses and validates one module with naga.
pub fn parse_and_validate(
    composed: &Composed,
    caps: naga::valid::Capabilities,
) -> std::result::Result<(naga::Module, naga::valid::ModuleInfo), Diagnostic> {
    super::wgsl_guard::check(&composed.source)
        .map_err(|m| composed.plain(Stage::Parse, None, m))?;
    let module = naga::front::wgsl::parse_str(&composed.source).map_err(|e| {
        let labels: Vec<(naga::Span, String)> =
            e.labels().map(|(s, t)| (s, t.to_string())).collect();
        let notes = e.notes().map(|n| format!("note: {n}")).collect();
        composed.diagnostic(Stage::Parse, e.message(), &labels, notes)
    })?;
    let mut validator = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), caps);
    let info = validator.validate(&module).map_err(|e| {
        let labels: Vec<(naga::Span, String)> = e.spans().cloned().collect();
        let mut notes = Vec::new();
        let mut source: &dyn std::error::Error = e.as_inner();
        while let Some(next) = source.source() {
            notes.push(next.to_string());
            source = next;
        }
        composed.diagnostic(Stage::Validate, &e.as_inner().to_string(), &labels, notes)
    })?;
    Ok((module, info))
}
