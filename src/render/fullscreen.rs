//! Helpers for the fullscreen passes (bloom, post-processing, shadow moments).
use super::recorder::Recorder;
use crate::shader_interface::registry::{self, ProgramLayout};

/// What a fullscreen pipeline is built from: a registered program, one of its pipelines and
/// that pipeline's fragment entry point, writing one target of `format`.
pub struct Fullscreen<'a> {
    pub program: &'a ProgramLayout,
    pub pipeline: &'a str,
    pub fragment: &'a str,
    pub format: wgpu::TextureFormat,
    /// How the output is written: `None` replaces the target.
    pub blend: Option<wgpu::BlendState>,
    /// Values for the fragment stage's `override` constants (empty: the WGSL defaults).
    pub constants: &'a [(&'a str, f64)],
}

/// Costly (needs a `Device`): a fullscreen-triangle pipeline; `groups[g]` is the layout of
/// group `g` (only the groups the pipeline uses are put in its layout).
pub fn pipeline(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    desc: &Fullscreen,
    groups: &[&wgpu::BindGroupLayout],
) -> wgpu::RenderPipeline {
    let label = format!("{} {}", desc.program.name, desc.pipeline);
    let pipeline_layout = registry::pipeline_layout(device, desc.program, desc.pipeline, groups);
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&label),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(desc.fragment),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: desc.constants,
                ..Default::default()
            },
            targets: &[Some(wgpu::ColorTargetState {
                format: desc.format,
                blend: desc.blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

pub fn linear_clamp_sampler(device: &wgpu::Device) -> wgpu::Sampler {
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("linear clamp"),
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    })
}

/// Records one fullscreen draw into `target`.
pub fn draw(
    encoder: &mut Recorder,
    label: &str,
    pipeline: &wgpu::RenderPipeline,
    bind_groups: &[(u32, &wgpu::BindGroup)],
    target: &wgpu::TextureView,
) {
    draw_with(
        encoder,
        label,
        pipeline,
        bind_groups,
        target,
        wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
    );
}

/// As [`draw`] with the target's load op: `LoadOp::Load` keeps what `target` holds (for a
/// pipeline that blends onto it).
pub fn draw_with(
    encoder: &mut Recorder,
    label: &str,
    pipeline: &wgpu::RenderPipeline,
    bind_groups: &[(u32, &wgpu::BindGroup)],
    target: &wgpu::TextureView,
    load: wgpu::LoadOp<wgpu::Color>,
) {
    let mut pass = encoder.render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: target,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load,
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_pipeline(pipeline);
    for (index, group) in bind_groups {
        pass.set_bind_group(*index, *group, &[]);
    }
    pass.draw_fullscreen();
}
