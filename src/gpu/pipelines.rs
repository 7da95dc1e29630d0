//! The model pipeline cache, keyed by fixed-function state. A blend, cull, fill, depth-bias or
//! pass change picks another cached pipeline; creating one is costly (LLVM compile on
//! lavapipe), so each key is built once per renderer.
//!
//! Parameter blocks: every block the shaders read (frame, mesh, material, shadow, bloom, post,
//! prefilter) is bound as a read-only storage buffer, not a uniform buffer. Mesa's lavapipe
//! (22.x) "inlines" uniform-buffer values that branch conditions read and recompiles the
//! shader with them each time the buffer is bound again, unless that halves the shader, so
//! `post` was JIT-compiled again every frame (≈80 ms at any size) and the model shader twice
//! on its first draw. Storage buffers are never inlined; the values and layouts are the same
//! (every block is vec4-aligned, so std430 and std140 agree).
use super::material::textures_read;
use super::{DEPTH_FORMAT, HDR_FORMAT};
use crate::scene::material::{
    BlendFactor, BlendStateData, CullMode, FillMode, RasterizerStateData,
};
use crate::scene::{Material, RenderPass};
use crate::shader_db::ShaderDatabase;
use crate::shader_interface::bindings::model;
use crate::shader_interface::layouts::MODEL;
use crate::shader_interface::registry;
use std::collections::HashMap;

/// `TEXTURES_READ` with every bound slot (Texture0–16): the WGSL default, for a pipeline that
/// must carry all the sampling code.
pub const ALL_TEXTURES: u32 = (1 << 17) - 1;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PipelineKey {
    pub source_color: u32,
    pub destination_color: u32,
    pub cull: u32,
    pub line: bool,
    /// Opaque writes depth; `_far`/`_sort`/`_near` test against it without writing.
    pub depth_write: bool,
    /// BlendState0 alpha-to-coverage (needs `samples` > 1).
    pub alpha_to_coverage: bool,
    /// MSAA sample count of the frame the pipeline draws into.
    pub samples: u32,
    /// The debug-view fragment entry point (`fs_debug`) instead of the shaded one.
    pub debug: bool,
    /// The textures the program reads (bit N = TextureN): the `TEXTURES_READ` override, so
    /// the fragment shader samples only those slots.
    pub textures: u32,
    /// RasterizerState0 depth bias as wgpu's constant bias (see [`depth_bias_units`]).
    pub depth_bias: i32,
}

/// RasterizerState0's depth bias in wgpu's `DepthBiasState::constant` units: the value rounded,
/// with no slope factor. The game's units are undocumented and ssbh_data exposes only this one
/// float (Unk4/Unk5 may be the slope and clamp); a constant offset in steps of the depth
/// format is the polygon-offset meaning graphics APIs share, so a negative value pulls a mesh
/// towards the camera (depth compare LessEqual) and decides between coplanar meshes
/// (decals, overlays) the way a modder expects.
pub fn depth_bias_units(depth_bias: f32) -> i32 {
    // `as` saturates and maps NaN to 0.
    depth_bias.round() as i32
}

impl PipelineKey {
    pub fn new(
        blend: &BlendStateData,
        raster: &RasterizerStateData,
        depth_write: bool,
        line_supported: bool,
        samples: u32,
        textures: u32,
    ) -> Self {
        PipelineKey {
            source_color: blend.source_color as u32,
            destination_color: blend.destination_color as u32,
            cull: raster.cull_mode as u32,
            line: raster.fill_mode == FillMode::Line && line_supported,
            depth_write,
            alpha_to_coverage: blend.alpha_sample_to_coverage && samples > 1,
            samples,
            debug: false,
            textures,
            depth_bias: depth_bias_units(raster.depth_bias),
        }
    }
}

fn factor(f: u32) -> wgpu::BlendFactor {
    use wgpu::BlendFactor as W;
    match f {
        x if x == BlendFactor::Zero as u32 => W::Zero,
        x if x == BlendFactor::One as u32 => W::One,
        x if x == BlendFactor::SourceAlpha as u32 => W::SrcAlpha,
        x if x == BlendFactor::DestinationAlpha as u32 => W::DstAlpha,
        x if x == BlendFactor::SourceColor as u32 => W::Src,
        x if x == BlendFactor::DestinationColor as u32 => W::Dst,
        x if x == BlendFactor::OneMinusSourceAlpha as u32 => W::OneMinusSrcAlpha,
        x if x == BlendFactor::OneMinusDestinationAlpha as u32 => W::OneMinusDstAlpha,
        x if x == BlendFactor::OneMinusSourceColor as u32 => W::OneMinusSrc,
        x if x == BlendFactor::OneMinusDestinationColor as u32 => W::OneMinusDst,
        _ => W::SrcAlphaSaturated,
    }
}

pub struct ModelPipelines {
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    cache: HashMap<PipelineKey, wgpu::RenderPipeline>,
    line_supported: bool,
    /// How many pipelines were created (tests use it to prove edits build none).
    pub created: usize,
}

impl ModelPipelines {
    /// Costly: compiles the model shader module (the registry's `model` program).
    /// `layouts`: frame, mesh, material, shadow lookup (groups 0–3).
    pub fn new(device: &wgpu::Device, layouts: [&wgpu::BindGroupLayout; 4]) -> Self {
        let module = MODEL.create_module(device);
        // Both model pipelines (shaded, debug) use all four groups.
        let layout = registry::pipeline_layout(device, &MODEL, "shaded", &layouts);
        let line_supported = device
            .features()
            .contains(wgpu::Features::POLYGON_MODE_LINE);
        ModelPipelines {
            module,
            layout,
            cache: HashMap::new(),
            line_supported,
            created: 0,
        }
    }

    pub fn key(
        &self,
        blend: &BlendStateData,
        raster: &RasterizerStateData,
        depth_write: bool,
        samples: u32,
        textures: u32,
    ) -> PipelineKey {
        PipelineKey::new(
            blend,
            raster,
            depth_write,
            self.line_supported,
            samples,
            textures,
        )
    }

    /// Cheap: the key and pass of material `m` in a frame of `samples` samples (opaque writes
    /// depth; the texture set is its program's).
    pub fn key_for(&self, m: &Material, samples: u32) -> (PipelineKey, RenderPass) {
        let pass = m.shader.render_pass();
        let textures = textures_read(ShaderDatabase::get().program(&m.shader.program));
        let key = self.key(
            &m.blend(),
            &m.rasterizer(),
            pass == RenderPass::Opaque,
            samples,
            textures,
        );
        (key, pass)
    }

    /// Costly the first time a key is seen (pipeline compile), cheap after.
    pub fn get(&mut self, device: &wgpu::Device, key: PipelineKey) -> &wgpu::RenderPipeline {
        if !self.cache.contains_key(&key) {
            let p = self.build(device, key);
            self.created += 1;
            self.cache.insert(key, p);
        }
        &self.cache[&key]
    }

    /// Builds several keys at once on worker threads (lavapipe compiles each with LLVM).
    pub fn prepare(&mut self, device: &wgpu::Device, keys: &[PipelineKey]) {
        let mut missing: Vec<PipelineKey> = keys
            .iter()
            .copied()
            .filter(|k| !self.cache.contains_key(k))
            .collect();
        missing.sort();
        missing.dedup();
        let this = &*self;
        let built: Vec<(PipelineKey, wgpu::RenderPipeline)> = std::thread::scope(|s| {
            let handles: Vec<_> = missing
                .iter()
                .map(|&k| s.spawn(move || (k, this.build(device, k))))
                .collect();
            handles.into_iter().filter_map(|h| h.join().ok()).collect()
        });
        for (k, p) in built {
            self.created += 1;
            self.cache.insert(k, p);
        }
    }

    fn build(&self, device: &wgpu::Device, key: PipelineKey) -> wgpu::RenderPipeline {
        let opaque = key.source_color == BlendFactor::One as u32
            && key.destination_color == BlendFactor::Zero as u32;
        // Colour factors from BlendState0; alpha accumulates coverage (One, OneMinusSrcAlpha) so the
        // transparent background composites correctly (alpha factors are undocumented, material_facts.md 3).
        let blend = (!opaque).then(|| wgpu::BlendState {
            color: wgpu::BlendComponent {
                src_factor: factor(key.source_color),
                dst_factor: factor(key.destination_color),
                operation: wgpu::BlendOperation::Add,
            },
            alpha: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::One,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
        });
        let cull = match key.cull {
            x if x == CullMode::Back as u32 => Some(wgpu::Face::Back),
            x if x == CullMode::Front as u32 => Some(wgpu::Face::Front),
            _ => None,
        };
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("model"),
            layout: Some(&self.layout),
            vertex: wgpu::VertexState {
                module: &self.module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(super::mesh::vertex_layout())],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                front_face: wgpu::FrontFace::Ccw,
                cull_mode: cull,
                polygon_mode: if key.line {
                    wgpu::PolygonMode::Line
                } else {
                    wgpu::PolygonMode::Fill
                },
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(key.depth_write),
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
                stencil: Default::default(),
                bias: wgpu::DepthBiasState {
                    constant: key.depth_bias,
                    slope_scale: 0.0,
                    clamp: 0.0,
                },
            }),
            multisample: wgpu::MultisampleState {
                count: key.samples,
                mask: !0,
                alpha_to_coverage_enabled: key.alpha_to_coverage,
            },
            fragment: Some(wgpu::FragmentState {
                module: &self.module,
                entry_point: Some(if key.debug { "fs_debug" } else { "fs_main" }),
                compilation_options: wgpu::PipelineCompilationOptions {
                    constants: &model::OverrideConstants {
                        TEXTURES_READ: Some(key.textures),
                    }
                    .constants(),
                    ..Default::default()
                },
                targets: &[Some(wgpu::ColorTargetState {
                    format: HDR_FORMAT,
                    blend,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        })
    }
}

impl ModelPipelines {
    /// Cheap: the same layouts with another shader module and an empty cache (shader hot
    /// reload). Building its pipelines is costly, as for [`ModelPipelines::new`].
    pub fn with_module(&self, module: wgpu::ShaderModule) -> Self {
        ModelPipelines {
            module,
            layout: self.layout.clone(),
            cache: HashMap::new(),
            line_supported: self.line_supported,
            created: self.created,
        }
    }

    /// Cheap: a pipeline built earlier by [`ModelPipelines::prepare`] or [`ModelPipelines::get`].
    pub fn cached(&self, key: PipelineKey) -> Option<&wgpu::RenderPipeline> {
        self.cache.get(&key)
    }
}
