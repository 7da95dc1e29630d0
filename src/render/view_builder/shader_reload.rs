//! Shader hot reload: new WGSL replaces the model, bloom and post pipelines only when naga
//! validates it, its bindings fit the renderer's layouts, and wgpu accepts the modules and a
//! probe pipeline inside error scopes. Otherwise the last good pipelines stay and the error
//! (naga's annotated snippet, with the piece file and line) is returned. No shader error panics
//! or loses the device.
use super::Renderer;
use crate::gpu::shaders::{builtin_set, pop_scopes, push_scopes};
use crate::render::interfaces::pipeline_interfaces;
use crate::shader_interface::compose;
use crate::validate::shaders::{compose_diagnostic, Diagnostic, ShaderErrors, ShaderSet, Stage};
use crate::validate::{validate_set, Checks};
use std::path::Path;

impl Renderer {
    /// Costly (needs the `Device`: three modules and five pipelines, about a second on
    /// lavapipe): reads `dir` (same file names as `shaders/`; a missing file keeps the built-in
    /// one) and calls [`Renderer::reload_shaders`].
    pub fn reload_shaders_from_dir(&mut self, dir: &Path) -> Result<(), ShaderErrors> {
        let set = ShaderSet::from_dir(dir, &builtin_set())
            .map_err(|e| ShaderErrors(vec![Diagnostic::general(Stage::Read, "", dir, e)]))?;
        self.reload_shaders(&set)
    }

    /// Costly (needs the `Device`): validates every program of `set` with naga (the device's
    /// capabilities) and the binding check, then rebuilds the model, bloom and post pipelines
    /// from it; the model pipeline cache is cleared and refills on the next frame. On any
    /// error nothing changes: the next frame draws with the last good pipelines.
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
        let mut sources = Vec::new();
        let (mut composer, _) = compose::composer(&set.files, caps);
        for name in RELOADED {
            let Some(program) = set.program(name) else {
                return Err(ShaderErrors(vec![Diagnostic::general(
                    Stage::Read,
                    name,
                    Path::new(&format!("{name}.wgsl")),
                    "the shader set has no such program",
                )]));
            };
            let file = &set.files[program.file];
            let wgsl = compose::compose(&mut composer, file)
                .map_err(|e| vec![compose_diagnostic(set, &composer, name, &e)])
                .and_then(|m| to_wgsl(&m, caps, name, &file.path))
                .map_err(ShaderErrors)?;
            sources.push((name, file.path.clone(), wgsl));
        }

        let device = &self.ctx.device;
        let scopes = push_scopes(device);
        let shader_modules: Vec<wgpu::ShaderModule> = sources
            .iter()
            .map(|(name, _, wgsl)| {
                device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(name),
                    source: wgpu::ShaderSource::Wgsl(wgsl.as_str().into()),
                })
            })
            .collect();
        let mut model = self.pipelines.with_module(shader_modules[0].clone());
        // One pipeline built here, on this thread, so wgpu's verdict on the vertex interface
        // lands in the scope; the other keys differ only in fixed-function state and in
        // `TEXTURES_READ` (every slot here, so all the sampling code is checked).
        let probe = model.key(
            &Default::default(),
            &Default::default(),
            true,
            1,
            crate::gpu::pipelines::ALL_TEXTURES,
        );
        model.get(device, probe);
        let bloom = self.bloom.with_module(device, &shader_modules[1]);
        let post = self.post.with_module(device, &shader_modules[2]);
        if let Err(e) = pop_scopes(scopes) {
            return Err(ShaderErrors(vec![Diagnostic::general(
                Stage::Device,
                "model",
                Path::new(&sources[0].1),
                format!("wgpu refused the shaders: {e}"),
            )]));
        }
        self.pipelines = model;
        self.bloom = bloom;
        self.post = post;
        Ok(())
    }
}

/// The programs hot reload replaces (the others are rebuilt only by a new renderer).
const RELOADED: [&str; 3] = ["model", "bloom", "post"];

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
