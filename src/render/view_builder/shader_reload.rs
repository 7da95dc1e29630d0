//! Shader hot reload: new WGSL replaces the model, bloom and post pipelines only when naga
//! validates it, its bindings fit the renderer's layouts, and wgpu accepts the modules and a
//! probe pipeline inside error scopes. Otherwise the last good pipelines stay and the error
//! (naga's annotated snippet, with the piece file and line) is returned. No shader error panics
//! or loses the device.
use super::Renderer;
use crate::gpu::shaders::{builtin_set, pop_scopes, push_scopes, MODULE_NAMES};
use crate::render::interfaces::pipeline_interfaces;
use crate::validate::shaders::{Composed, Diagnostic, ShaderErrors, ShaderSet, Stage};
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

    /// Costly (needs the `Device`): validates `set`'s `model`, `bloom` and `post` modules with
    /// naga (the device's capabilities) and the binding check, then rebuilds those pipelines;
    /// the model pipeline cache is cleared and refills on the next frame. On any error nothing
    /// changes: the next frame draws with the last good pipelines.
    pub fn reload_shaders(&mut self, set: &ShaderSet) -> Result<(), ShaderErrors> {
        let mut modules = Vec::new();
        for name in MODULE_NAMES {
            match set.module(name) {
                Some(m) => modules.push(m.clone()),
                None => {
                    return Err(ShaderErrors(vec![Diagnostic::general(
                        Stage::Read,
                        name,
                        Path::new(&format!("{name}.wgsl")),
                        "the shader set has no such module",
                    )]))
                }
            }
        }
        let set = ShaderSet {
            pieces: set.pieces.clone(),
            modules,
        };
        let interfaces = pipeline_interfaces();
        let checks = Checks {
            backends: false,
            pipelines: &interfaces,
            strict_bindings: false,
        };
        let report = validate_set(&set, self.ctx.shader_capabilities(), &checks);
        if !report.ok {
            return Err(ShaderErrors(report.errors().cloned().collect()));
        }

        let device = &self.ctx.device;
        let composed: Vec<Composed> = set.modules.iter().map(|m| Composed::new(&set, m)).collect();
        let scopes = push_scopes(device);
        let shader_modules: Vec<wgpu::ShaderModule> = composed
            .iter()
            .map(|c| {
                device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(&c.spec.name),
                    source: wgpu::ShaderSource::Wgsl(c.source.as_str().into()),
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
            return Err(ShaderErrors(vec![composed[0].plain(
                Stage::Device,
                None,
                format!("wgpu refused the shaders: {e}"),
            )]));
        }
        self.pipelines = model;
        self.bloom = bloom;
        self.post = post;
        Ok(())
    }
}
