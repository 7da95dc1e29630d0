//! Shader hot reload: new WGSL replaces every registered program (the shader registry,
//! `shader_interface::programs`) only when naga validates it, its bindings fit the renderer's
//! layouts, and wgpu accepts the modules and the pipelines built from them inside error
//! scopes. Otherwise the last good pipelines stay and the error (naga's annotated snippet, with
//! the piece file and line) is returned. No shader error panics or loses the device.
use super::Renderer;
use crate::gpu::pipelines::ModelPipelines;
use crate::gpu::shaders::{builtin_set, scoped};
use crate::render::bloom::BloomPass;
use crate::render::grid::GridPass;
use crate::render::interfaces::pipeline_interfaces;
use crate::render::post::PostPass;
use crate::render::prefilter::Prefilter;
use crate::render::shadow::ShadowPass;
use crate::render::shadow_probe::ShadowProbe;
use crate::render::skinning::SkinningPipelines;
use crate::shader_interface::compose;
use crate::shader_interface::layouts::{BLOOM, FXAA, MODEL, POST, SKINNING};
use crate::shader_interface::registry::{self, ProgramModules};
use crate::validate::shaders::{compose_diagnostic, Diagnostic, ShaderErrors, ShaderSet, Stage};
use crate::validate::{validate_set, Checks};
use std::path::Path;

/// Every pass built from the reloaded modules, installed together or not at all.
struct Rebuilt {
    model: ModelPipelines,
    bloom: BloomPass,
    post: PostPass,
    shadow: ShadowPass,
    grid: GridPass,
    bones: crate::render::bones::BonesPass,
    skinning: SkinningPipelines,
    fxaa: Option<crate::render::fxaa::FxaaPass>,
}

impl Renderer {
    /// Costly (needs the `Device`: every program's module and pipelines, about a second on
    /// lavapipe): reads `dir` (same file names as `shaders/`; a missing file keeps the built-in
    /// one) and calls [`Renderer::reload_shaders`].
    pub fn reload_shaders_from_dir(&mut self, dir: &Path) -> Result<(), ShaderErrors> {
        let set = ShaderSet::from_dir(dir, &builtin_set())
            .map_err(|e| ShaderErrors(vec![Diagnostic::general(Stage::Read, "", dir, e)]))?;
        self.reload_shaders(&set)
    }

    /// Costly (needs the `Device`): validates every program of `set` with naga (the device's
    /// capabilities) and the binding check, then rebuilds every pass from it (model, bloom,
    /// post, shadow, grid; the prefilter and the shadow probe are built once to check them and
    /// take the new modules from [`Renderer::prefilter`]; scenes uploaded later skin with the new
    /// skinning pipelines); the model pipeline cache is cleared
    /// and refills on the next frame, the shadow map is redrawn. On any error nothing changes:
    /// the next frame draws with the last good pipelines.
    pub fn reload_shaders(&mut self, set: &ShaderSet) -> Result<(), ShaderErrors> {
        let interfaces = pipeline_interfaces();
        let checks = Checks {
            backends: false,
            pipelines: &interfaces,
            strict_bindings: false,
        };
        let caps = self.ctx.shader_capabilities();
        let report = validate_set(set, caps, &checks);
        if !report.ok {
            return Err(ShaderErrors(report.errors().cloned().collect()));
        }
        let modules = self.program_modules(set, caps)?;
        let rebuilt = self.rebuild(set, &modules)?;
        self.pipelines = rebuilt.model;
        self.bloom = rebuilt.bloom;
        self.post = rebuilt.post;
        self.shadow = rebuilt.shadow;
        self.grid = rebuilt.grid;
        self.bones = rebuilt.bones;
        self.fxaa = rebuilt.fxaa;
        // Scenes uploaded from now on skin with the new module (uploaded ones keep theirs).
        self.skinning = Some(std::sync::Arc::new(rebuilt.skinning));
        self.shadow_key = None;
        self.modules = modules;
        Ok(())
    }

    /// Costly: composes every registered program of `set` and makes its wgpu module, each in
    /// its own error scope so a refusal names the program's file.
    fn program_modules(
        &self,
        set: &ShaderSet,
        caps: naga::valid::Capabilities,
    ) -> Result<ProgramModules, ShaderErrors> {
        let (mut composer, _) = compose::composer(&set.files, caps);
        let mut modules = ProgramModules::builtin();
        for program in registry::programs() {
            let name = program.name;
            let Some(entry) = set.program(name) else {
                return Err(ShaderErrors(vec![Diagnostic::general(
                    Stage::Read,
                    name,
                    Path::new(program.file),
                    "the shader set has no such program",
                )]));
            };
            let file = &set.files[entry.file];
            let wgsl = compose::compose(&mut composer, file)
                .map_err(|e| vec![compose_diagnostic(set, &composer, name, &e)])
                .and_then(|m| to_wgsl(&m, caps, name, &file.path))
                .map_err(ShaderErrors)?;
            let device = &self.ctx.device;
            let (module, error) = scoped(device, || {
                device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(name),
                    source: wgpu::ShaderSource::Wgsl(wgsl.as_str().into()),
                })
            });
            if let Some(e) = error {
                return Err(refused(name, &file.path, e));
            }
            modules.replace(name, module);
        }
        Ok(modules)
    }

    /// Costly: every pass from `modules`, each in its own error scope (a refusal names its
    /// program's file), with the pipelines that are otherwise built on first use built now
    /// (one model key, the grid at one sample, the prefilter and the shadow probe), so wgpu's
    /// verdict on each lands here. Layouts are the renderer's, so the views' bind groups stay
    /// valid.
    fn rebuild(&self, set: &ShaderSet, modules: &ProgramModules) -> Result<Rebuilt, ShaderErrors> {
        let device = &self.ctx.device;
        let model = step(device, set, "model", || {
            let mut model = self.pipelines.with_module(modules.module(device, &MODEL));
            // The other keys differ only in fixed-function state and in `TEXTURES_READ` (every
            // slot here, so all the sampling code is checked).
            let probe = model.key(
                &Default::default(),
                &Default::default(),
                true,
                1,
                crate::gpu::pipelines::ALL_TEXTURES,
            );
            model.get(device, probe);
            model
        })?;
        let bloom = step(device, set, "bloom", || {
            self.bloom
                .with_module(device, &modules.module(device, &BLOOM))
        })?;
        let post = step(device, set, "post", || {
            self.post
                .with_module(device, &modules.module(device, &POST))
        })?;
        // Only when built (the first FXAA frame builds it from the current modules).
        let fxaa = step(device, set, "fxaa", || {
            self.fxaa
                .as_ref()
                .map(|f| f.with_module(device, &modules.module(device, &FXAA)))
        })?;
        let shadow = step(device, set, "shadow_depth", || {
            ShadowPass::from_modules(device, &self.mesh_layout, modules)
        })?;
        let grid = step(device, set, "grid", || {
            let mut grid = GridPass::from_modules(device, &self.frame_layout, modules);
            grid.prepare(device, 1);
            grid
        })?;
        step(device, set, "prefilter", || {
            Prefilter::from_modules(device, modules);
        })?;
        step(device, set, "shadow_probe", || {
            ShadowProbe::from_modules(device, &shadow, modules);
        })?;
        let bones = step(device, set, "bones", || {
            let mut bones =
                crate::render::bones::BonesPass::from_modules(device, &self.frame_layout, modules);
            bones.prepare(device, 1);
            bones
        })?;
        let skinning = step(device, set, "skinning", || {
            SkinningPipelines::new(device, &modules.module(device, &SKINNING))
        })?;
        Ok(Rebuilt {
            model,
            bloom,
            post,
            shadow,
            grid,
            bones,
            skinning,
            fxaa,
        })
    }

    /// Cheap: the programs whose module came from a reloaded shader set (every registered one
    /// after a successful [`Renderer::reload_shaders`]).
    pub fn reloaded_programs(&self) -> Vec<&'static str> {
        self.modules.replaced()
    }

    /// Costly (three compute pipelines): a prefilter built from the current modules, so a
    /// reloaded `prefilter.wgsl` applies to the next environment.
    pub fn prefilter(&self) -> Prefilter {
        Prefilter::from_modules(&self.ctx.device, &self.modules)
    }

    /// Costly (two compute pipelines): the shadow probe from the current modules (tests).
    pub fn shadow_probe(&self) -> ShadowProbe {
        ShadowProbe::from_modules(&self.ctx.device, &self.shadow, &self.modules)
    }
}

/// Runs `f` in an error scope; what wgpu refused is reported against `program`'s file in `set`.
fn step<T>(
    device: &wgpu::Device,
    set: &ShaderSet,
    program: &str,
    f: impl FnOnce() -> T,
) -> Result<T, ShaderErrors> {
    match scoped(device, f) {
        (value, None) => Ok(value),
        (_, Some(e)) => {
            let path = set
                .program(program)
                .and_then(|p| set.files.get(p.file))
                .map_or("", |f| f.path.as_str());
            Err(refused(program, path, e))
        }
    }
}

fn refused(name: &str, path: &str, e: String) -> ShaderErrors {
    ShaderErrors(vec![Diagnostic::general(
        Stage::Device,
        name,
        Path::new(path),
        format!("wgpu refused the shaders: {e}"),
    )])
}

/// The composed module as WGSL for wgpu.
fn to_wgsl(
    module: &naga::Module,
    caps: naga::valid::Capabilities,
    name: &str,
    path: &str,
) -> Result<String, Vec<Diagnostic>> {
    let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), caps)
        .validate(module)
        .map_err(|e| {
            vec![Diagnostic::general(
                Stage::Validate,
                name,
                Path::new(path),
                e,
            )]
        })?;
    naga::back::wgsl::write_string(module, &info, naga::back::wgsl::WriterFlags::empty()).map_err(
        |e| {
            vec![Diagnostic::general(
                Stage::Validate,
                name,
                Path::new(path),
                e,
            )]
        },
    )
}
