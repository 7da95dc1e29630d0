//! Bloom: threshold → 4 blur levels → combine (shaders/bloom.wgsl). Each step filters its
//! whole source footprint, so the glow does not depend on the output size.
use super::fullscreen;
use super::targets::Target;
use crate::gpu::HDR_FORMAT;
use crate::shader_interface::layouts::BLOOM;

pub struct BloomPass {
    threshold: wgpu::RenderPipeline,
    blur: wgpu::RenderPipeline,
    upsample: wgpu::RenderPipeline,
    combine: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

/// Bind groups for one set of targets.
pub struct BloomBindings {
    /// threshold (reads HDR), then one per blur level.
    steps: Vec<wgpu::BindGroup>,
    /// The three upsamples (reading levels 4, 3, 2) and the combine (reading level 1).
    up: Vec<wgpu::BindGroup>,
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
pub const PIPELINES: [(&str, &str, Option<wgpu::BlendState>); 4] = [
    ("threshold", "fs_threshold", None),
    ("blur", "fs_blur", None),
    ("upsample", "fs_upsample", Some(ADD)),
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
        let [threshold, blur, upsample, combine] = PIPELINES.map(|(pipeline, fragment, blend)| {
            fullscreen::pipeline(
                device,
                module,
                &fullscreen::Fullscreen {
                    program: &BLOOM,
                    pipeline,
                    fragment,
                    format: HDR_FORMAT,
                    blend,
                },
                &[&layout],
            )
        });
        BloomPass {
            threshold,
            blur,
            upsample,
            combine,
            layout,
        }
    }

    /// Costly: bind groups for a target set (made once per output size).
    pub fn bindings(&self, device: &wgpu::Device, hdr: &Target, chain: &[Target]) -> BloomBindings {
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
        // Step 0 reads the HDR scene into chain[0]; step i reads chain[i-1] into chain[i] and
        // stores it times w_i / w_(i-1) (the threshold level has weight 1), so level i holds
        // w_i × its blur.
        let sources = std::iter::once(hdr).chain(chain[..4].iter());
        let factors = [
            1.0,
            LEVEL_WEIGHTS[0],
            LEVEL_WEIGHTS[1] / LEVEL_WEIGHTS[0],
            LEVEL_WEIGHTS[2] / LEVEL_WEIGHTS[1],
            LEVEL_WEIGHTS[3] / LEVEL_WEIGHTS[2],
        ];
        let steps = sources
            .zip(&chain[..5])
            .zip(factors)
            .map(|((src, dst), f)| group(src, dst, f))
            .collect();
        // Coarse to fine: level 4 added into level 3, 3 into 2, 2 into 1; then level 1 into
        // the 1/4 result.
        let up = vec![
            group(&chain[4], &chain[3], 1.0),
            group(&chain[3], &chain[2], 1.0),
            group(&chain[2], &chain[1], 1.0),
            group(&chain[1], &chain[5], 1.0),
        ];
        BloomBindings {
            steps,
            up,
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
        // Added into level 3, 2, 1.
        for (i, level) in [3usize, 2, 1].into_iter().enumerate() {
            fullscreen::draw_with(
                encoder,
                "bloom upsample",
                &self.upsample,
                &[(0, &bindings.up[i])],
                &chain[level].view,
                wgpu::LoadOp::Load,
            );
        }
        fullscreen::draw(
            encoder,
            "bloom combine",
            &self.combine,
            &[(0, &bindings.up[3])],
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
            &[(0, &bindings.steps[0])],
            &chain[0].view,
        );
    }
}
