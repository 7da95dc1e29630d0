//! Colour grading and final output (shaders/post.wgsl).
use super::fullscreen;
use crate::gpu::{HDR_FORMAT, OUTPUT_FORMAT};
use crate::scene::Background;
use crate::shader_interface::layouts::POST;

/// The post block (shaders/post.wgsl, generated).
pub use crate::shader_interface::bindings::post::PostUniforms;

impl PostUniforms {
    /// `premultiplied`: write premultiplied colour (the FXAA pass's input) instead of straight.
    pub fn new(
        background: Background,
        bloom: bool,
        post_processing: bool,
        premultiplied: bool,
    ) -> Self {
        let background = match background {
            Background::Transparent => [0.0; 4],
            Background::Color(c) => [c.x, c.y, c.z, 1.0],
        };
        PostUniforms {
            background,
            flags: [
                bloom as u32,
                post_processing as u32,
                premultiplied as u32,
                0,
            ],
        }
    }
}

pub struct PostPass {
    /// Writes the sRGB output (straight alpha).
    pipeline: wgpu::RenderPipeline,
    /// Writes linear, premultiplied HDR for the FXAA pass that follows it.
    graded: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    pub uniforms: wgpu::Buffer,
}

/// Cheap: the post-processing bind group layout (generated from shaders/post.wgsl).
pub fn post_layout_entries() -> &'static [wgpu::BindGroupLayoutEntry] {
    POST.group(0)
}

impl PostPass {
    /// Costly: compiles the pipeline.
    pub fn new(device: &wgpu::Device) -> Self {
        let module = POST.create_module(device);
        let layout = POST.bind_group_layout(device, 0);
        let uniforms = crate::gpu::counters::buffer(
            device,
            &wgpu::BufferDescriptor {
                label: Some("post uniforms"),
                size: std::mem::size_of::<PostUniforms>() as u64,
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            },
        );
        let sampler = fullscreen::linear_clamp_sampler(device);
        Self::build(device, &module, layout, sampler, uniforms)
    }

    /// Costly: the pipeline from another module (shader hot reload); layout, sampler and
    /// uniform buffer stay, so existing bind groups remain valid.
    pub fn with_module(&self, device: &wgpu::Device, module: &wgpu::ShaderModule) -> Self {
        Self::build(
            device,
            module,
            self.layout.clone(),
            self.sampler.clone(),
            self.uniforms.clone(),
        )
    }

    fn build(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        layout: wgpu::BindGroupLayout,
        sampler: wgpu::Sampler,
        uniforms: wgpu::Buffer,
    ) -> Self {
        let build = |pipeline, format| {
            fullscreen::pipeline(
                device,
                module,
                &fullscreen::Fullscreen {
                    program: &POST,
                    pipeline,
                    fragment: "fs_main",
                    format,
                    blend: None,
                },
                &[&layout],
            )
        };
        PostPass {
            pipeline: build("post", OUTPUT_FORMAT),
            graded: build("graded", HDR_FORMAT),
            layout,
            sampler,
            uniforms,
        }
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

    /// Records the pass into `output`: the sRGB output, or (`graded`) the linear HDR target
    /// the FXAA pass reads, with [`PostUniforms::new`]'s `premultiplied` set to match.
    pub fn encode(
        &self,
        encoder: &mut super::recorder::Recorder,
        bind_group: &wgpu::BindGroup,
        output: &wgpu::TextureView,
        graded: bool,
    ) {
        let pipeline = if graded { &self.graded } else { &self.pipeline };
        fullscreen::draw(encoder, "post", pipeline, &[(0, bind_group)], output);
    }
}
