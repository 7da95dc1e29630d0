//! Colour grading and final output (shaders/post.wgsl).
//!
//! The pass's switches (bloom, grading, background, premultiplied output) are the shader's
//! `override` constants: one pipeline per [`PostVariant`] in use, each with its untaken branches
//! folded away at pipeline creation. A CPU rasterizer pays for every branch on a uniform per
//! pixel: at 1080p the same picture took 95 ms with switches read from the buffer and 58 ms with
//! them folded (lavapipe, 2 cores; BENCHMARKS.md, "Issue 23, second steps").
use super::fullscreen;
use crate::gpu::{HDR_FORMAT, OUTPUT_FORMAT};
use crate::scene::Background;
use crate::shader_interface::layouts::POST;
use std::collections::HashMap;

/// The post block (shaders/post.wgsl, generated): the background colour.
pub use crate::shader_interface::bindings::post::PostUniforms;

impl PostUniforms {
    pub fn new(background: Background) -> Self {
        let background = match background {
            Background::Transparent => [0.0; 4],
            Background::Color(c) => [c.x, c.y, c.z, 1.0],
        };
        PostUniforms { background }
    }
}

/// Which post pipeline a frame draws with (the WGSL `override` constants of the same names).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct PostVariant {
    /// Add the bloom texture (`BLOOM`).
    pub bloom: bool,
    /// Apply the guide's colour grading (`GRADE`).
    pub grade: bool,
    /// Draw the background colour (`OPAQUE`) instead of leaving it transparent.
    pub opaque: bool,
    /// Write linear, premultiplied HDR for the FXAA pass that follows (`PREMULTIPLIED`, the
    /// HDR-format "graded" pipeline) instead of the straight-alpha sRGB output.
    pub premultiplied: bool,
}

impl PostVariant {
    pub fn new(background: Background, bloom: bool, grade: bool, premultiplied: bool) -> Self {
        PostVariant {
            bloom,
            grade,
            opaque: matches!(background, Background::Color(_)),
            premultiplied,
        }
    }

    /// The variants the renderer builds up front: the default picture (bloom and grading on,
    /// transparent background), into the output and into the FXAA input.
    const DEFAULTS: [PostVariant; 2] = [
        PostVariant {
            bloom: true,
            grade: true,
            opaque: false,
            premultiplied: false,
        },
        PostVariant {
            bloom: true,
            grade: true,
            opaque: false,
            premultiplied: true,
        },
    ];

    fn constants(self) -> [(&'static str, f64); 4] {
        let f = |b: bool| if b { 1.0 } else { 0.0 };
        [
            ("BLOOM", f(self.bloom)),
            ("GRADE", f(self.grade)),
            ("OPAQUE", f(self.opaque)),
            ("PREMULTIPLIED", f(self.premultiplied)),
        ]
    }
}

pub struct PostPass {
    module: wgpu::ShaderModule,
    pipelines: HashMap<PostVariant, wgpu::RenderPipeline>,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    pub uniforms: wgpu::Buffer,
}

/// Cheap: the post-processing bind group layout (generated from shaders/post.wgsl).
pub fn post_layout_entries() -> &'static [wgpu::BindGroupLayoutEntry] {
    POST.group(0)
}

impl PostPass {
    /// Costly: compiles the default variants' pipelines ([`PostVariant::DEFAULTS`]).
    pub fn new(device: &wgpu::Device) -> Self {
        let module = POST.create_module(device);
        let layout = POST.bind_group_layout(device, 0);
        let uniforms = crate::gpu::counters::buffer(
            device,
            &wgpu::BufferDescriptor {
                label: Some("post uniforms"),
                size: std::mem::size_of::<PostUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            },
        );
        let sampler = fullscreen::linear_clamp_sampler(device);
        let mut pass = PostPass {
            module,
            pipelines: HashMap::new(),
            layout,
            sampler,
            uniforms,
        };
        for v in PostVariant::DEFAULTS {
            pass.prepare(device, v);
        }
        pass
    }

    /// Costly: the pipelines from another module (shader hot reload), the same variants as
    /// built so far; layout, sampler and uniform buffer stay, so existing bind groups remain
    /// valid.
    pub fn with_module(&self, device: &wgpu::Device, module: &wgpu::ShaderModule) -> Self {
        let mut pass = PostPass {
            module: module.clone(),
            pipelines: HashMap::new(),
            layout: self.layout.clone(),
            sampler: self.sampler.clone(),
            uniforms: self.uniforms.clone(),
        };
        for &v in self.pipelines.keys() {
            pass.prepare(device, v);
        }
        pass
    }

    /// How many pipelines were built (the cost guard's creation count).
    pub fn built(&self) -> usize {
        self.pipelines.len()
    }

    /// Costly the first time a variant is asked for (compiles its pipeline), cheap after.
    pub fn prepare(&mut self, device: &wgpu::Device, variant: PostVariant) -> wgpu::RenderPipeline {
        if let Some(p) = self.pipelines.get(&variant) {
            return p.clone();
        }
        let (name, format) = if variant.premultiplied {
            ("graded", HDR_FORMAT)
        } else {
            ("post", OUTPUT_FORMAT)
        };
        let constants = variant.constants();
        let pipeline = fullscreen::pipeline(
            device,
            &self.module,
            &fullscreen::Fullscreen {
                program: &POST,
                pipeline: name,
                fragment: "fs_main",
                format,
                blend: None,
                constants: &constants,
            },
            &[&self.layout],
        );
        self.pipelines.insert(variant, pipeline.clone());
        pipeline
    }

    /// Costly: the bind group for one set of inputs (made per output size or LUT change).
    pub fn bind(
        &self,
        device: &wgpu::Device,
        hdr: &wgpu::TextureView,
        bloom: &wgpu::TextureView,
        lut: &wgpu::TextureView,
    ) -> wgpu::BindGroup {
        crate::gpu::counters::bind_group(
            device,
            &wgpu::BindGroupDescriptor {
                label: Some("post"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: self.uniforms.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::TextureView(hdr),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::TextureView(bloom),
                    },
                    wgpu::BindGroupEntry {
                        binding: 3,
                        resource: wgpu::BindingResource::TextureView(lut),
                    },
                    wgpu::BindGroupEntry {
                        binding: 4,
                        resource: wgpu::BindingResource::Sampler(&self.sampler),
                    },
                ],
            },
        )
    }

    /// Cheap (only a `Queue`).
    pub fn write_uniforms(&self, queue: &wgpu::Queue, u: &PostUniforms) {
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(u));
    }

    /// Records the pass into `output` with a pipeline from [`PostPass::prepare`]: the sRGB
    /// output, or (a premultiplied variant) the linear HDR target the FXAA pass reads.
    pub fn encode(
        encoder: &mut super::recorder::Recorder,
        pipeline: &wgpu::RenderPipeline,
        bind_group: &wgpu::BindGroup,
        output: &wgpu::TextureView,
    ) {
        fullscreen::draw(encoder, "post", pipeline, &[(0, bind_group)], output);
    }
}
