//! Post-process anti-aliasing (shaders/fxaa.wgsl, `render --aa fxaa`): post writes the graded
//! image as linear premultiplied HDR into a view's `graded` target, and this pass smooths its
//! edges into the sRGB output. Built on first use (most GPU runs use MSAA instead).
use super::fullscreen;
use super::recorder::Recorder;
use super::targets::Target;
use crate::gpu::{HDR_FORMAT, OUTPUT_FORMAT};
use crate::shader_interface::layouts::FXAA;

pub struct FxaaPass {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
}

/// A view's FXAA input and the bind group reading it (made once per view size).
pub struct FxaaBindings {
    pub graded: Target,
    bind_group: wgpu::BindGroup,
}

impl FxaaPass {
    /// Costly: the pipeline, from `module` (the registry's `fxaa` program).
    pub fn new(device: &wgpu::Device, module: &wgpu::ShaderModule) -> Self {
        Self::build(
            device,
            module,
            FXAA.bind_group_layout(device, 0),
            fullscreen::linear_clamp_sampler(device),
        )
    }

    /// Costly: the pipeline from another module (shader hot reload); layout and sampler stay,
    /// so the views' bind groups remain valid.
    pub fn with_module(&self, device: &wgpu::Device, module: &wgpu::ShaderModule) -> Self {
        Self::build(device, module, self.layout.clone(), self.sampler.clone())
    }

    fn build(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        layout: wgpu::BindGroupLayout,
        sampler: wgpu::Sampler,
    ) -> Self {
        let pipeline = fullscreen::pipeline(
            device,
            module,
            &fullscreen::Fullscreen {
                program: &FXAA,
                pipeline: "fxaa",
                fragment: "fs_fxaa",
                format: OUTPUT_FORMAT,
                blend: None,
                constants: &[],
            },
            &[&layout],
        );
        FxaaPass {
            pipeline,
            layout,
            sampler,
        }
    }

    /// Costly (needs a `Device`): the graded target of `width`×`height` and its bind group.
    pub fn bindings(&self, device: &wgpu::Device, width: u32, height: u32) -> FxaaBindings {
        use wgpu::TextureUsages as U;
        let graded = Target::new(
            device,
            "graded",
            width,
            height,
            HDR_FORMAT,
            U::RENDER_ATTACHMENT | U::TEXTURE_BINDING | U::COPY_SRC,
        );
        let bind_group = crate::gpu::counters::bind_group(
            device,
            &wgpu::BindGroupDescriptor {
                label: Some("fxaa"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&graded.view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(&self.sampler),
                    },
                ],
            },
        );
        FxaaBindings { graded, bind_group }
    }

    /// Cheap (recording only): the graded image, smoothed, into `output`.
    pub fn encode(
        &self,
        encoder: &mut Recorder,
        bindings: &FxaaBindings,
        output: &wgpu::TextureView,
    ) {
        fullscreen::draw(
            encoder,
            "fxaa",
            &self.pipeline,
            &[(0, &bindings.bind_group)],
            output,
        );
    }
}
