//! Validation of a whole [`ShaderSet`]: what `validate-shaders`, the tests and shader hot
//! reload run. Cheap (CPU only): the built-in set validates and writes all four back ends in
//! well under a second in a debug build.
use super::backends::{self, BACKENDS};
use super::bindings::{self, PipelineInterface};
use super::shaders::{parse_and_validate, Composed, Diagnostic, ModuleSpec, ShaderSet, Stage};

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
    /// The piece files, in concatenation order.
    pub files: Vec<String>,
    /// True for an include piece validated on its own.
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

fn check_module(
    set: &ShaderSet,
    spec: &ModuleSpec,
    caps: naga::valid::Capabilities,
    checks: &Checks,
    include: bool,
) -> ModuleReport {
    let composed = Composed::new(set, spec);
    let mut report = ModuleReport {
        name: spec.name.clone(),
        files: spec
            .pieces
            .iter()
            .map(|&i| set.pieces[i].display())
            .collect(),
        include,
        entry_points: Vec::new(),
        backends: Vec::new(),
        errors: Vec::new(),
        skipped: None,
    };
    let (module, info) = match parse_and_validate(&composed, caps) {
        Ok(m) => m,
        Err(d) => {
            report.errors.push(d);
            return report;
        }
    };
    report.entry_points = module.entry_points.iter().map(|e| e.name.clone()).collect();
    let pipelines: Vec<&PipelineInterface> = checks
        .pipelines
        .iter()
        .filter(|p| p.module == spec.name)
        .collect();
    if !include && !pipelines.is_empty() {
        for issue in bindings::check(&module, &info, &pipelines, checks.strict_bindings) {
            report.errors.push(if issue.span.is_defined() {
                composed.diagnostic(
                    Stage::Bindings,
                    &issue.message,
                    &[(issue.span, "declared here".to_string())],
                    Vec::new(),
                )
            } else {
                composed.plain(Stage::Bindings, None, issue.message)
            });
        }
    }
    if checks.backends {
        for (index, ep) in module.entry_points.iter().enumerate() {
            for backend in BACKENDS {
                let result = backends::write(backend, &module, &info, index);
                report.backends.push(BackendResult {
                    backend,
                    entry_point: ep.name.clone(),
                    ok: result.is_ok(),
                });
                if let Err(why) = result {
                    report
                        .errors
                        .push(composed.plain(backend, Some(&ep.name), why));
                }
            }
        }
    }
    report
}

/// Cheap (CPU only): validates every include piece with the pieces it builds on (the ones a
/// module puts before it), once, so an error in one is reported once; then every module that
/// does not use a broken include.
pub fn validate_set(set: &ShaderSet, caps: naga::valid::Capabilities, checks: &Checks) -> Report {
    let mut modules = Vec::new();
    let mut broken: Vec<usize> = Vec::new();
    let mut checked: Vec<usize> = Vec::new();
    for module in &set.modules {
        for k in 0..module.pieces.len().saturating_sub(1) {
            let i = module.pieces[k];
            if checked.contains(&i) {
                continue;
            }
            checked.push(i);
            // An include after a broken one is not checked again (its error is already reported).
            if module.pieces[..k].iter().any(|p| broken.contains(p)) {
                continue;
            }
            let spec = ModuleSpec {
                name: set.pieces[i].name.clone(),
                pieces: module.pieces[..=k].to_vec(),
            };
            let r = check_module(set, &spec, caps, checks, true);
            if !r.errors.is_empty() {
                broken.push(i);
            }
            modules.push(r);
        }
    }
    for spec in &set.modules {
        let bad: Vec<String> = spec
            .pieces
            .iter()
            .filter(|i| broken.contains(i))
            .map(|&i| set.pieces[i].name.clone())
            .collect();
        if bad.is_empty() {
            modules.push(check_module(set, spec, caps, checks, false));
        } else {
            modules.push(ModuleReport {
                name: spec.name.clone(),
                files: spec
                    .pieces
                    .iter()
                    .map(|&i| set.pieces[i].display())
                    .collect(),
                include: false,
                entry_points: Vec::new(),
                backends: Vec::new(),
                errors: Vec::new(),
                skipped: Some(format!("not checked: {} has errors", bad.join(", "))),
            });
        }
    }
    Report {
        ok: modules.iter().all(|m| m.errors.is_empty()),
        modules,
    }
}
