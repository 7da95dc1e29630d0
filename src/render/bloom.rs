//! Bloom: threshold → 4 blur levels → combine (shaders/bloom.wgsl). Each step filters its
//! whole source footprint, so the glow does not depend on the output size.
use super::fullscreen;
use super::targets::Target;
use crate::gpu::HDR_FORMAT;
use crate::shader_interface::layouts::BLOOM;

pub struct BloomPass {
    threshold: wgpu::RenderPipeline,
    blur: wgpu::RenderPipeline,
    combine: wgpu::RenderPipeline,
    single_layout: wgpu::BindGroupLayout,
    combine_layout: wgpu::BindGroupLayout,
}

/// Bind groups for one set of targets.
pub struct BloomBindings {
    /// threshold (reads HDR), then one per blur level.
    steps: Vec<wgpu::BindGroup>,
    combine: wgpu::BindGroup,
    _uniforms: Vec<wgpu::Buffer>,
}

/// The bloom block (shaders/bloom.wgsl, generated): `texel.xy` = 1 / source size, `texel.zw`
/// = 1 / destination size.
pub use crate::shader_interface::bindings::bloom::BloomUniforms;

/// The (pipeline, fragment entry point) of each bloom pipeline, as registered.
pub const PIPELINES: [(&str, &str); 3] = [
    ("threshold", "fs_threshold"),
    ("blur", "fs_blur"),
    ("combine", "fs_combine"),
];

impl BloomPass {
    /// Costly: compiles three pipelines (the registry's `bloom` program).
    pub fn new(device: &wgpu::Device) -> Self {
        let module = BLOOM.create_module(device);
        Self::build(
            device,
            &module,
            BLOOM.bind_group_layout(device, 0),
            BLOOM.bind_group_layout(device, 1),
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
        )
    }

    fn build(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        single_layout: wgpu::BindGroupLayout,
        combine_layout: wgpu::BindGroupLayout,
    ) -> Self {
        let [threshold, blur, combine] = PIPELINES.map(|(pipeline, fragment)| {
            fullscreen::pipeline(
                device,
                module,
                &fullscreen::Fullscreen {
                    program: &BLOOM,
                    pipeline,
                    fragment,
                    format: HDR_FORMAT,
                },
                &[&single_layout, &combine_layout],
            )
        });
        BloomPass {
            threshold,
            blur,
            combine,
            single_layout,
            combine_layout,
        }
    }

    /// Costly: bind groups for a target set (made once per output size).
    pub fn bindings(&self, device: &wgpu::Device, hdr: &Target, chain: &[Target]) -> BloomBindings {
        let mut steps = Vec::new();
        let mut uniforms = Vec::new();
        // Step 0 reads the HDR scene into chain[0]; step i reads chain[i-1] into chain[i].
        let sources = std::iter::once(hdr).chain(chain[..4].iter());
        for (src, dst) in sources.zip(&chain[..5]) {
            let texel = BloomUniforms {
                texel: [
                    1.0 / src.width as f32,
                    1.0 / src.height as f32,
                    1.0 / dst.width as f32,
                    1.0 / dst.height as f32,
                ],
            };
            let buffer = crate::gpu::counters::buffer_init(
                device,
                &wgpu::util::BufferInitDescriptor {
                    label: Some("bloom uniforms"),
                    contents: bytemuck::bytes_of(&texel),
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
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&chain[1].view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::TextureView(&chain[2].view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::TextureView(&chain[3].view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 3,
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
            &[(0, &bindings.steps[0])],
            &chain[0].view,
        );
        for (step, target) in bindings.steps[1..5].iter().zip(&chain[1..5]) {
            fullscreen::draw(
                encoder,
                "bloom blur",
                &self.blur,
                &[(0, step)],
                &target.view,
            );
        }
        fullscreen::draw(
            encoder,
            "bloom combine",
            &self.combine,
            // Group 0 (any step's bind group: the layout has it), group 1 the four levels.
            &[(0, &bindings.steps[4]), (1, &bindings.combine)],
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
            &[(0, &bindings.steps[0])],
            &chain[0].view,
        );
    }
}
