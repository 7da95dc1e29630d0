//! Validation of a whole [`ShaderSet`]: what `validate-shaders`, the tests and shader hot
//! reload run (every registered program). Cheap (CPU only): the built-in set validates and writes all four back ends in
//! well under a second in a debug build.
use super::backends::{self, BACKENDS};
use super::bindings::{self, PipelineInterface};
use super::hidden_import::{hidden_import_path, HiddenImport};
use super::shaders::{self, Diagnostic, ProgramEntry, ShaderSet, Stage};
use crate::shader_interface::compose;

/// What to check beyond naga's parse and validation.
#[derive(Clone, Copy, Default)]
pub struct Checks<'a> {
    /// Write every entry point with the SPIR-V, MSL, HLSL and GLSL back ends.
    pub backends: bool,
    /// The pipelines the renderer builds; modules with none get no binding check.
    pub pipelines: &'a [PipelineInterface],
    /// See [`bindings::check`].
    pub strict_bindings: bool,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct BackendResult {
    pub backend: Stage,
    pub entry_point: String,
    pub ok: bool,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct ModuleReport {
    pub name: String,
    /// The file (an importable module's, or a program's entry file).
    pub files: Vec<String>,
    /// True for an importable module (`#define_import_path`) composed on its own.
    pub include: bool,
    pub entry_points: Vec<String>,
    pub backends: Vec<BackendResult>,
    pub errors: Vec<Diagnostic>,
    /// Why the module was not checked (an include it uses has errors).
    pub skipped: Option<String>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Report {
    pub ok: bool,
    pub modules: Vec<ModuleReport>,
}

impl Report {
    pub fn errors(&self) -> impl Iterator<Item = &Diagnostic> {
        self.modules.iter().flat_map(|m| m.errors.iter())
    }

    pub fn module(&self, name: &str) -> Option<&ModuleReport> {
        self.modules.iter().find(|m| m.name == name)
    }
}

fn empty_report(name: &str, files: Vec<String>, include: bool) -> ModuleReport {
    ModuleReport {
        name: name.to_string(),
        files,
        include,
        entry_points: Vec::new(),
        backends: Vec::new(),
        errors: Vec::new(),
        skipped: None,
    }
}

/// The import path a naga_oil "import not found" error names, if that is what it is.
fn missing_import(error: &naga_oil::compose::ComposerError) -> Option<&str> {
    match &error.inner {
        naga_oil::compose::ComposerErrorInner::ImportNotFound(what, _) => Some(what),
        _ => None,
    }
}

fn check_program(
    set: &ShaderSet,
    program: &ProgramEntry,
    module: &naga::Module,
    caps: naga::valid::Capabilities,
    checks: &Checks,
    report: &mut ModuleReport,
) {
    let file = &set.files[program.file];
    let info = match naga::valid::Validator::new(naga::valid::ValidationFlags::all(), caps)
        .validate(module)
    {
        Ok(i) => i,
        Err(e) => {
            report.errors.push(Diagnostic::general(
                Stage::Validate,
                &program.name,
                std::path::Path::new(&file.path),
                shaders::undecorate(&e.as_inner().to_string()),
            ));
            return;
        }
    };
    report.entry_points = module.entry_points.iter().map(|e| e.name.clone()).collect();
    let pipelines: Vec<&PipelineInterface> = checks
        .pipelines
        .iter()
        .filter(|p| p.module == program.name)
        .collect();
    if !pipelines.is_empty() {
        for issue in bindings::check(module, &info, &pipelines, checks.strict_bindings) {
            report.errors.push(binding_diagnostic(set, program, issue));
        }
    }
    if checks.backends {
        for (index, ep) in module.entry_points.iter().enumerate() {
            for backend in BACKENDS {
                let result = backends::write(backend, module, &info, index);
                report.backends.push(BackendResult {
                    backend,
                    entry_point: ep.name.clone(),
                    ok: result.is_ok(),
                });
                if let Err(why) = result {
                    let mut d = Diagnostic::general(
                        backend,
                        &program.name,
                        std::path::Path::new(&file.path),
                        why,
                    );
                    d.entry_point = Some(ep.name.clone());
                    report.errors.push(d);
                }
            }
        }
    }
}

/// A binding issue located at its global's declaration (in the file that declares it).
fn binding_diagnostic(
    set: &ShaderSet,
    program: &ProgramEntry,
    issue: bindings::BindingIssue,
) -> Diagnostic {
    let message = shaders::undecorate(&issue.message);
    let located = issue
        .global
        .as_deref()
        .and_then(|g| shaders::locate_global(set, program, g));
    let Some((file, line, column)) = located else {
        return Diagnostic::general(
            Stage::Bindings,
            &program.name,
            std::path::Path::new(&set.files[program.file].path),
            message,
        );
    };
    let f = &set.files[file];
    let start = f
        .source
        .lines()
        .take(line as usize - 1)
        .map(|l| l.len() + 1)
        .sum::<usize>()
        + column as usize
        - 1;
    let end = f.source[start..]
        .find('\n')
        .map_or(f.source.len(), |e| start + e);
    let mut files = codespan_reporting::files::SimpleFiles::new();
    let id = files.add(f.path.clone(), f.source.clone());
    let d = codespan_reporting::diagnostic::Diagnostic::error()
        .with_message(&message)
        .with_labels(vec![codespan_reporting::diagnostic::Label::primary(
            id,
            start..end,
        )
        .with_message("declared here")]);
    let snippet = codespan_reporting::term::emit_into_string(
        &codespan_reporting::term::Config::default(),
        &files,
        &d,
    )
    .unwrap_or_default();
    Diagnostic {
        stage: Stage::Bindings,
        module: program.name.clone(),
        file: f.path.clone(),
        line: Some(line),
        column: Some(column),
        entry_point: None,
        message,
        snippet,
    }
}

/// A file the WGSL guard refused, located at the line the guard names.
fn guard_diagnostic(name: &str, f: &compose::WgslFile, why: &str) -> Diagnostic {
    let line = why
        .strip_prefix("line ")
        .and_then(|r| r.split(':').next())
        .and_then(|n| n.parse().ok());
    Diagnostic {
        line,
        ..Diagnostic::general(Stage::Parse, name, std::path::Path::new(&f.path), why)
    }
}

/// Cheap (CPU only): composes every importable module once (an error in one is reported once,
/// in its file; modules and programs that import it are skipped), then every program: naga
/// validation, the binding check against the renderer's layouts and blocks, the back ends.
pub fn validate_set(set: &ShaderSet, caps: naga::valid::Capabilities, checks: &Checks) -> Report {
    // Files naga would overflow its stack on are refused before anything parses them
    // (super::wgsl_guard); they are left out of the composer, so their importers are skipped.
    let guard: Vec<Option<String>> = set
        .files
        .iter()
        .map(|f| super::wgsl_guard::check(&f.source).err())
        .collect();
    let usable: Vec<compose::WgslFile> = set
        .files
        .iter()
        .zip(&guard)
        .filter(|(_, g)| g.is_none())
        .map(|(f, _)| f.clone())
        .collect();
    let (mut composer, failures) = compose::composer(&usable, caps);
    // `failures` index `usable`: map back to `set.files`.
    let usable_index: Vec<usize> = (0..set.files.len())
        .filter(|&i| guard[i].is_none())
        .collect();
    let mut modules = Vec::new();
    // Import paths of modules that failed (theirs or an import's error).
    let mut broken: Vec<String> = Vec::new();
    // A file whose `#define_import_path` the preprocessor cannot see (an unclosed comment
    // before it) was neither a module nor checked: its error is its own, not only "import not
    // found" in every importer.
    let hidden: Vec<Option<HiddenImport>> = set
        .files
        .iter()
        .map(|f| match f.import_path() {
            Some(_) => None,
            None => hidden_import_path(&f.source),
        })
        .collect();
    for (f, h) in set.files.iter().zip(&hidden) {
        let Some(h) = h else { continue };
        let mut r = empty_report(&f.name, vec![f.path.clone()], true);
        r.errors.push(Diagnostic {
            line: u32::try_from(h.cause_line).ok(),
            ..Diagnostic::general(
                Stage::Parse,
                &f.name,
                std::path::Path::new(&f.path),
                format!(
                    "its `#define_import_path {}` (line {}) is not read: {}",
                    h.path, h.line, h.why
                ),
            )
        });
        broken.push(h.path.clone());
        modules.push(r);
    }
    for i in set.modules() {
        let f = &set.files[i];
        let mut r = empty_report(&f.name, vec![f.path.clone()], true);
        if let Some(why) = &guard[i] {
            r.errors.push(guard_diagnostic(&f.name, f, why));
            broken.extend(f.import_path());
            modules.push(r);
            continue;
        }
        for failure in failures
            .iter()
            .filter(|x| x.file.map(|u| usable_index[u]) == Some(i))
        {
            match missing_import(&failure.error) {
                Some(m) if broken.iter().any(|b| compose::import_of(m, b)) => {
                    r.skipped = Some(format!("not checked: {m} has errors"));
                }
                _ => r.errors.push(shaders::compose_diagnostic(
                    set,
                    &composer,
                    &f.name,
                    &failure.error,
                )),
            }
        }
        if r.skipped.is_some() || !r.errors.is_empty() {
            broken.extend(f.import_path());
        }
        modules.push(r);
    }
    for program in &set.programs {
        if hidden[program.file].is_some() {
            continue;
        }
        let f = &set.files[program.file];
        let mut r = empty_report(&program.name, vec![f.path.clone()], false);
        if let Some(why) = &guard[program.file] {
            r.errors.push(guard_diagnostic(&program.name, f, why));
            modules.push(r);
            continue;
        }
        match compose::compose(&mut composer, f) {
            Ok(module) => check_program(set, program, &module, caps, checks, &mut r),
            Err(e) => match missing_import(&e) {
                Some(m) if broken.iter().any(|b| compose::import_of(m, b)) => {
                    r.skipped = Some(format!("not checked: {m} has errors"));
                }
                _ => {
                    let d = shaders::compose_diagnostic(set, &composer, &program.name, &e);
                    // An error inside an imported module (naga_oil finds type errors only
                    // when a program uses it) belongs to that module: reported there once,
                    // and every program importing it is skipped.
                    let owner = set
                        .file_by_path(&d.file)
                        .filter(|&i| i != program.file && set.files[i].import_path().is_some());
                    match owner.and_then(|i| {
                        modules
                            .iter_mut()
                            .find(|m: &&mut ModuleReport| m.name == set.files[i].name)
                    }) {
                        Some(module) => {
                            let known = module
                                .errors
                                .iter()
                                .any(|x| x.line == d.line && x.message == d.message);
                            r.skipped = Some(format!("not checked: {} has errors", module.name));
                            if !known {
                                module.errors.push(Diagnostic {
                                    module: module.name.clone(),
                                    ..d
                                });
                            }
                        }
                        None => r.errors.push(d),
                    }
                }
            },
        }
        modules.push(r);
    }
    Report {
        ok: modules.iter().all(|m| m.errors.is_empty()),
        modules,
    }
}
