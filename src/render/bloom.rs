//! Bloom: threshold → 4 blur levels → combine (shaders/bloom.wgsl). Each step filters its
//! whole source footprint, so the glow does not depend on the output size. The Gaussians of
//! the downsamples and upsamples run separably (along x into a scratch target, then along y),
//! the same sums with a third to a fifth of the reads.
use super::fullscreen;
use super::targets::Target;
use crate::gpu::HDR_FORMAT;
use crate::shader_interface::layouts::BLOOM;

pub struct BloomPass {
    threshold: wgpu::RenderPipeline,
    blur_x: wgpu::RenderPipeline,
    blur_y: wgpu::RenderPipeline,
    upsample_x: wgpu::RenderPipeline,
    upsample_y: wgpu::RenderPipeline,
    combine: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

/// Bind groups for one set of targets.
pub struct BloomBindings {
    /// The threshold (reads HDR).
    threshold: wgpu::BindGroup,
    /// Per blur level 1–4: (along x: level − 1 → scratch, along y: scratch → level).
    blurs: Vec<(wgpu::BindGroup, wgpu::BindGroup)>,
    /// Per upsample into level 3, 2, 1: (along x: level + 1 → scratch, along y: scratch added
    /// into the level).
    ups: Vec<(wgpu::BindGroup, wgpu::BindGroup)>,
    /// The combine (reads level 1).
    combine: wgpu::BindGroup,
    _uniforms: Vec<wgpu::Buffer>,
}

/// The bloom block (shaders/bloom.wgsl, generated): `texel.xy` = 1 / source size, `texel.zw`
/// = 1 / destination size, `params.x` = the factor a blur stores its level with.
pub use crate::shader_interface::bindings::bloom::BloomUniforms;

/// An upsample adds its source to the destination level, which its blur already stored times
/// the level's weight (so the sum needs no blend constant).
const ADD: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::One,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: wgpu::BlendComponent::REPLACE,
};

/// The (pipeline, fragment entry point, blend) of each bloom pipeline, as registered.
pub const PIPELINES: [(&str, &str, Option<wgpu::BlendState>); 6] = [
    ("threshold", "fs_threshold", None),
    ("blur_x", "fs_blur_x", None),
    ("blur_y", "fs_blur_y", None),
    ("upsample_x", "fs_upsample_x", None),
    ("upsample_y", "fs_upsample_y", Some(ADD)),
    ("combine", "fs_combine", None),
];

/// The combine's weights of the 1/8, 1/16, 1/32 and 1/64 levels (material_facts.md 7.1).
pub const LEVEL_WEIGHTS: [f32; 4] = [0.32, 0.10, 0.20, 0.25];

impl BloomPass {
    /// Costly: compiles four pipelines (the registry's `bloom` program).
    pub fn new(device: &wgpu::Device) -> Self {
        let module = BLOOM.create_module(device);
        Self::build(device, &module, BLOOM.bind_group_layout(device, 0))
    }

    /// Costly: the pipelines from another module (shader hot reload). The layout stays, so
    /// bind groups made by [`BloomPass::bindings`] remain valid.
    pub fn with_module(&self, device: &wgpu::Device, module: &wgpu::ShaderModule) -> Self {
        Self::build(device, module, self.layout.clone())
    }

    fn build(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        layout: wgpu::BindGroupLayout,
    ) -> Self {
        let [threshold, blur_x, blur_y, upsample_x, upsample_y, combine] =
            PIPELINES.map(|(pipeline, fragment, blend)| {
                fullscreen::pipeline(
                    device,
                    module,
                    &fullscreen::Fullscreen {
                        program: &BLOOM,
                        pipeline,
                        fragment,
                        format: HDR_FORMAT,
                        blend,
                        constants: &[],
                    },
                    &[&layout],
                )
            });
        BloomPass {
            threshold,
            blur_x,
            blur_y,
            upsample_x,
            upsample_y,
            combine,
            layout,
        }
    }

    /// Costly: bind groups for a target set (made once per output size). `scratch` holds the
    /// separable passes' halfway targets ([`super::targets::bloom_scratch_sizes`]).
    pub fn bindings(
        &self,
        device: &wgpu::Device,
        hdr: &Target,
        chain: &[Target],
        scratch: &[Target],
    ) -> BloomBindings {
        let mut uniforms = Vec::new();
        let mut group = |src: &Target, dst: &Target, factor: f32| {
            let block = BloomUniforms {
                texel: [
                    1.0 / src.width as f32,
                    1.0 / src.height as f32,
                    1.0 / dst.width as f32,
                    1.0 / dst.height as f32,
                ],
                params: [factor, 0.0, 0.0, 0.0],
            };
            let buffer = crate::gpu::counters::buffer_init(
                device,
                &wgpu::util::BufferInitDescriptor {
                    label: Some("bloom uniforms"),
                    contents: bytemuck::bytes_of(&block),
                    usage: wgpu::BufferUsages::STORAGE,
                },
            );
            let bind_group = crate::gpu::counters::bind_group(
                device,
                &wgpu::BindGroupDescriptor {
                    label: Some("bloom step"),
                    layout: &self.layout,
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
            );
            uniforms.push(buffer);
            bind_group
        };
        let threshold = group(hdr, &chain[0], 1.0);
        // Level k reads level k − 1 and is stored times w_k / w_(k−1) (the threshold level has
        // weight 1), so level k holds w_k × its blur.
        let factors = [
            LEVEL_WEIGHTS[0],
            LEVEL_WEIGHTS[1] / LEVEL_WEIGHTS[0],
            LEVEL_WEIGHTS[2] / LEVEL_WEIGHTS[1],
            LEVEL_WEIGHTS[3] / LEVEL_WEIGHTS[2],
        ];
        let blurs = (1..5)
            .map(|k| {
                let half = &scratch[k - 1];
                (
                    group(&chain[k - 1], half, 1.0),
                    group(half, &chain[k], factors[k - 1]),
                )
            })
            .collect();
        // Coarse to fine: level 4 added into level 3, 3 into 2, 2 into 1; then level 1 into
        // the 1/4 result.
        let ups = [3usize, 2, 1]
            .into_iter()
            .enumerate()
            .map(|(i, fine)| {
                let half = &scratch[4 + i];
                (
                    group(&chain[fine + 1], half, 1.0),
                    group(half, &chain[fine], 1.0),
                )
            })
            .collect();
        let combine = group(&chain[1], &chain[5], 1.0);
        BloomBindings {
            threshold,
            blurs,
            ups,
            combine,
            _uniforms: uniforms,
        }
    }

    /// Records the bloom chain; the result lands in `chain[5]` (1/4 resolution). The levels
    /// 1–3 are overwritten by the partial sums on the way.
    pub fn encode(
        &self,
        encoder: &mut super::recorder::Recorder,
        bindings: &BloomBindings,
        chain: &[Target],
        scratch: &[Target],
    ) {
        self.encode_threshold(encoder, bindings, chain);
        for (k, (x, y)) in bindings.blurs.iter().enumerate() {
            let half = &scratch[k].view;
            fullscreen::draw(encoder, "bloom blur x", &self.blur_x, &[(0, x)], half);
            let level = &chain[k + 1].view;
            fullscreen::draw(encoder, "bloom blur y", &self.blur_y, &[(0, y)], level);
        }
        // Added into level 3, 2, 1.
        for (i, (x, y)) in bindings.ups.iter().enumerate() {
            let half = &scratch[4 + i].view;
            fullscreen::draw(
                encoder,
                "bloom upsample x",
                &self.upsample_x,
                &[(0, x)],
                half,
            );
            fullscreen::draw_with(
                encoder,
                "bloom upsample y",
                &self.upsample_y,
                &[(0, y)],
                &chain[3 - i].view,
                wgpu::LoadOp::Load,
            );
        }
        fullscreen::draw(
            encoder,
            "bloom combine",
            &self.combine,
            &[(0, &bindings.combine)],
            &chain[5].view,
        );
    }

    /// Records only the threshold step (tests compare it with the CPU twin).
    pub fn encode_threshold(
        &self,
        encoder: &mut super::recorder::Recorder,
        bindings: &BloomBindings,
        chain: &[Target],
    ) {
        fullscreen::draw(
            encoder,
            "bloom threshold",
            &self.threshold,
            &[(0, &bindings.threshold)],
            &chain[0].view,
        );
    }
}
