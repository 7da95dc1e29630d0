//! The pass floor (shaders/floor.wgsl): a trivial fullscreen pass into an HDR target of a
//! frame's size, timed beside the frame's passes so each pass's cost can be read in floors,
//! a unit that moves with the machine (`render --profile`, `benches/bench.rs` `floor`).
use super::fullscreen;
use super::recorder::Recorder;
use super::targets::Target;
use crate::gpu::HDR_FORMAT;
use crate::shader_interface::layouts::FLOOR;

pub struct PassFloor {
    pipeline: wgpu::RenderPipeline,
    target: Target,
}

impl PassFloor {
    /// Costly (needs a `Device`): the pipeline and a `width`×`height` target.
    pub fn new(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        width: u32,
        height: u32,
    ) -> Self {
        let pipeline = fullscreen::pipeline(
            device,
            module,
            &fullscreen::Fullscreen {
                program: &FLOOR,
                pipeline: "floor",
                fragment: "fs_floor",
                format: HDR_FORMAT,
                blend: None,
                constants: &[],
            },
            &[],
        );
        let target = Target::new(
            device,
            "pass floor",
            width.max(1),
            height.max(1),
            HDR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        PassFloor { pipeline, target }
    }

    /// Cheap (recording only): one floor pass.
    pub fn encode(&self, encoder: &mut Recorder) {
        fullscreen::draw(
            encoder,
            "pass floor",
            &self.pipeline,
            &[],
            &self.target.view,
        );
    }
}
