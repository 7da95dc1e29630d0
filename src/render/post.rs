//! Colour grading and final output (shaders/post.wgsl).
use super::fullscreen::{self, sampler_entry, texture_entry, uniform_entry};
use crate::gpu::OUTPUT_FORMAT;
use crate::scene::Background;
use wgpu::TextureViewDimension as Dim;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub struct PostUniforms {
    pub background: [f32; 4],
    pub flags: [u32; 4],
}

impl PostUniforms {
    pub fn new(background: Background, bloom: bool, post_processing: bool) -> Self {
        let background = match background {
            Background::Transparent => [0.0; 4],
            Background::Color(c) => [c.x, c.y, c.z, 1.0],
        };
        PostUniforms {
            background,
            flags: [bloom as u32, post_processing as u32, 0, 0],
        }
    }
}

pub struct PostPass {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    pub uniforms: wgpu::Buffer,
}

/// Cheap: the post-processing bind group layout.
pub fn post_layout_entries() -> Vec<wgpu::BindGroupLayoutEntry> {
    vec![
        uniform_entry(0, std::mem::size_of::<PostUniforms>() as u64),
        texture_entry(1, Dim::D2),
        texture_entry(2, Dim::D2),
        texture_entry(3, Dim::D3),
        sampler_entry(4),
    ]
}

impl PostPass {
    /// Costly: compiles the pipeline.
    pub fn new(device: &wgpu::Device) -> Self {
        let module =
            crate::gpu::shaders::create_module(device, "post", crate::gpu::shaders::POST_MODULE);
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("post"),
            entries: &post_layout_entries(),
        });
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
        PostPass {
            pipeline: fullscreen::pipeline(
                device,
                "post",
                module,
                &layout,
                "fs_main",
                OUTPUT_FORMAT,
            ),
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

    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        bind_group: &wgpu::BindGroup,
        output: &wgpu::TextureView,
    ) {
        fullscreen::draw(encoder, "post", &self.pipeline, bind_group, output);
    }
}
