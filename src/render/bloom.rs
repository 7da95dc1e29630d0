//! Bloom: threshold → 4 blur levels → combine (shaders/bloom.wgsl).
use super::fullscreen::{self, sampler_entry, texture_entry, uniform_entry};
use super::targets::Target;
use crate::gpu::HDR_FORMAT;
use wgpu::TextureViewDimension as Dim;

pub struct BloomPass {
    threshold: wgpu::RenderPipeline,
    blur: wgpu::RenderPipeline,
    combine: wgpu::RenderPipeline,
    single_layout: wgpu::BindGroupLayout,
    combine_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
}

/// Bind groups for one set of targets.
pub struct BloomBindings {
    /// threshold (reads HDR), then one per blur level.
    steps: Vec<wgpu::BindGroup>,
    combine: wgpu::BindGroup,
    _uniforms: Vec<wgpu::Buffer>,
}

/// The bloom uniform block: xy = 1 / source size.
type BloomUniforms = [f32; 4];

/// Cheap: the layout of the threshold and blur steps (one source level).
pub fn step_layout_entries() -> Vec<wgpu::BindGroupLayoutEntry> {
    vec![
        uniform_entry(0, std::mem::size_of::<BloomUniforms>() as u64),
        texture_entry(1, Dim::D2),
        sampler_entry(2),
    ]
}

/// Cheap: the layout of the combine step (four blur levels).
pub fn combine_layout_entries() -> Vec<wgpu::BindGroupLayoutEntry> {
    vec![
        sampler_entry(2),
        texture_entry(3, Dim::D2),
        texture_entry(4, Dim::D2),
        texture_entry(5, Dim::D2),
        texture_entry(6, Dim::D2),
    ]
}

/// The (entry point, uses the combine layout) of each bloom pipeline.
pub const PIPELINES: [(&str, bool); 3] = [
    ("fs_threshold", false),
    ("fs_blur", false),
    ("fs_combine", true),
];

impl BloomPass {
    /// Costly: compiles three pipelines.
    pub fn new(device: &wgpu::Device) -> Self {
        let module =
            crate::gpu::shaders::create_module(device, "bloom", crate::gpu::shaders::BLOOM_MODULE);
        let single_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("bloom step"),
            entries: &step_layout_entries(),
        });
        let combine_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("bloom combine"),
            entries: &combine_layout_entries(),
        });
        Self::build(
            device,
            &module,
            single_layout,
            combine_layout,
            fullscreen::linear_clamp_sampler(device),
        )
    }

    /// Costly: the three pipelines from another module (shader hot reload). The layouts stay,
    /// so bind groups made by [`BloomPass::bindings`] remain valid.
    pub fn with_module(&self, device: &wgpu::Device, module: &wgpu::ShaderModule) -> Self {
        Self::build(
            device,
            module,
            self.single_layout.clone(),
            self.combine_layout.clone(),
            self.sampler.clone(),
        )
    }

    fn build(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        single_layout: wgpu::BindGroupLayout,
        combine_layout: wgpu::BindGroupLayout,
        sampler: wgpu::Sampler,
    ) -> Self {
        let [threshold, blur, combine] = PIPELINES.map(|(entry, combined)| {
            fullscreen::pipeline(
                device,
                entry,
                module,
                if combined {
                    &combine_layout
                } else {
                    &single_layout
                },
                entry,
                HDR_FORMAT,
            )
        });
        BloomPass {
            threshold,
            blur,
            combine,
            single_layout,
            combine_layout,
            sampler,
        }
    }

    /// Costly: bind groups for a target set (made once per output size).
    pub fn bindings(&self, device: &wgpu::Device, hdr: &Target, chain: &[Target]) -> BloomBindings {
        let mut steps = Vec::new();
        let mut uniforms = Vec::new();
        // Step 0 reads the HDR scene into chain[0]; step i reads chain[i-1] into chain[i].
        let sources: Vec<&Target> = std::iter::once(hdr).chain(chain[..4].iter()).collect();
        for src in sources {
            let texel = [1.0 / src.width as f32, 1.0 / src.height as f32, 0.0, 0.0];
            let buffer = crate::gpu::counters::buffer_init(
                device,
                &wgpu::util::BufferInitDescriptor {
                    label: Some("bloom uniforms"),
                    contents: bytemuck::cast_slice(&texel),
                    usage: wgpu::BufferUsages::STORAGE,
                },
            );
            steps.push(crate::gpu::counters::bind_group(
                device,
                &wgpu::BindGroupDescriptor {
                    label: Some("bloom step"),
                    layout: &self.single_layout,
                    entries: &[
                        wgpu::BindGroupEntry {
                            binding: 0,
                            resource: buffer.as_entire_binding(),
                        },
                        wgpu::BindGroupEntry {
                            binding: 1,
                            resource: wgpu::BindingResource::TextureView(&src.view),
                        },
                        wgpu::BindGroupEntry {
                            binding: 2,
                            resource: wgpu::BindingResource::Sampler(&self.sampler),
                        },
                    ],
                },
            ));
            uniforms.push(buffer);
        }
        let combine = crate::gpu::counters::bind_group(
            device,
            &wgpu::BindGroupDescriptor {
                label: Some("bloom combine"),
                layout: &self.combine_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::Sampler(&self.sampler),
                    },
                    wgpu::BindGroupEntry {
                        binding: 3,
                        resource: wgpu::BindingResource::TextureView(&chain[1].view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 4,
                        resource: wgpu::BindingResource::TextureView(&chain[2].view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 5,
                        resource: wgpu::BindingResource::TextureView(&chain[3].view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 6,
                        resource: wgpu::BindingResource::TextureView(&chain[4].view),
                    },
                ],
            },
        );
        BloomBindings {
            steps,
            combine,
            _uniforms: uniforms,
        }
    }

    /// Records the bloom chain; the result lands in `chain[5]` (1/4 resolution).
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        bindings: &BloomBindings,
        chain: &[Target],
    ) {
        fullscreen::draw(
            encoder,
            "bloom threshold",
            &self.threshold,
            &bindings.steps[0],
            &chain[0].view,
        );
        for level in 1..5 {
            fullscreen::draw(
                encoder,
                "bloom blur",
                &self.blur,
                &bindings.steps[level],
                &chain[level].view,
            );
        }
        fullscreen::draw(
            encoder,
            "bloom combine",
            &self.combine,
            &bindings.combine,
            &chain[5].view,
        );
    }

    /// Records only the threshold step (tests compare it with the CPU twin).
    pub fn encode_threshold(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        bindings: &BloomBindings,
        chain: &[Target],
    ) {
        fullscreen::draw(
            encoder,
            "bloom threshold",
            &self.threshold,
            &bindings.steps[0],
            &chain[0].view,
        );
    }
}
