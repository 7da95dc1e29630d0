//! Composition of a program from its WGSL modules with naga_oil (`#define_import_path`,
//! `#import`, `#ifdef`). Used at build time for the built-in shaders (their WGSL is embedded,
//! so a start pays nothing for it) and at run time for a user's shader folder
//! (`validate-shaders DIR`, `view --shader-dir`), where errors must point into the user's files.
//! Depends only on naga and naga_oil: `build.rs` includes this file.
use naga_oil::compose::{
    ComposableModuleDescriptor, Composer, ComposerError, NagaModuleDescriptor, ShaderLanguage,
};

/// One WGSL file: its file name in `shaders/`, the path errors name, and its text.
#[derive(Clone, Debug)]
pub struct WgslFile {
    pub name: String,
    pub path: String,
    pub source: String,
}

impl WgslFile {
    /// The `#define_import_path` of an importable module; `None` for an entry file.
    pub fn import_path(&self) -> Option<String> {
        naga_oil::compose::get_preprocessor_data(&self.source).0
    }

    fn imports(&self) -> Vec<String> {
        naga_oil::compose::get_preprocessor_data(&self.source)
            .1
            .into_iter()
            .map(|i| i.import)
            .collect()
    }
}

/// A module that failed to compose: which file (index into the files given) and why.
#[derive(Debug)]
#[allow(dead_code)] // build.rs reports only the error
pub struct ComposeFailure {
    pub file: Option<usize>,
    pub error: ComposerError,
}

/// Adds every importable module of `files` to a validating composer, each after the modules it
/// imports. Returns the composer and the failures (a module that fails is left out; its
/// importers then fail with "import not found").
pub fn composer(
    files: &[WgslFile],
    capabilities: naga::valid::Capabilities,
) -> (Composer, Vec<ComposeFailure>) {
    let mut composer = Composer::default().with_capabilities(capabilities);
    let mut failures = Vec::new();
    let mut pending: Vec<(usize, String, Vec<String>)> = files
        .iter()
        .enumerate()
        .filter_map(|(i, f)| f.import_path().map(|p| (i, p, f.imports())))
        .collect();
    let mut done: Vec<String> = Vec::new();
    while !pending.is_empty() {
        // Modules whose imports are all in (or can never be: unknown names fail on their own).
        let known: Vec<String> = pending.iter().map(|p| p.1.clone()).collect();
        let ready = pending
            .iter()
            .position(|(_, _, imports)| {
                imports
                    .iter()
                    .all(|i| done.contains(i) || !known.iter().any(|k| import_of(i, k)))
            })
            .unwrap_or(0);
        let (i, path, _) = pending.remove(ready);
        let f = &files[i];
        match composer.add_composable_module(ComposableModuleDescriptor {
            source: &f.source,
            file_path: &f.path,
            language: ShaderLanguage::Wgsl,
            ..Default::default()
        }) {
            Ok(_) => done.push(path),
            Err(error) => failures.push(ComposeFailure {
                file: Some(i),
                error,
            }),
        }
    }
    (composer, failures)
}

/// Whether `import` (`smush::frame` or `smush::frame::Item`) names module `module`.
pub fn import_of(import: &str, module: &str) -> bool {
    import == module
        || import
            .strip_prefix(module)
            .is_some_and(|r| r.starts_with("::"))
}

/// Composes one entry file into a validated naga module (the error is boxed: it is large).
pub fn compose(
    composer: &mut Composer,
    file: &WgslFile,
) -> Result<naga::Module, Box<ComposerError>> {
    composer
        .make_naga_module(NagaModuleDescriptor {
            source: &file.source,
            file_path: &file.path,
            ..Default::default()
        })
        .map_err(Box::new)
}
