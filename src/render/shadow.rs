//! The variance shadow map (material_facts.md 6.7; shaders/shadow_depth.wgsl,
//! shaders/shadow_moments.wgsl and the lookup in
//! shaders/shadow_common.wgsl): every drawn mesh's depth from the light into a
//! [`DEPTH_SIZE`]² Depth32Float, then (E[d], E[d²]) of each 2×2 block into a [`MOMENTS_SIZE`]²
//! Rg16Float that shading samples with a linear filter.
//!
//! The light's box is orthographic, fitted to the 8 corners of the scene bounds seen along the
//! light direction. Every drawn mesh casts whatever its pass (`_sort` glass and hair too), unless
//! its numshexb `cast_shadow` flag is off: the game decides per mesh, as the reference viewer
//! does (docs/design.md, Shadows). Choices where the facts are silent: model.xmb's `shadow
//! caster` is not loaded, both faces are drawn (single-sided cloth still casts), no alpha test
//! in the depth pass.
use super::error::RenderError;
use super::readback;
use super::recorder::Recorder;
use super::targets::Target;
use super::GpuScene;
use crate::error::Result;
use crate::shader_interface::layouts::{MODEL, SHADOW_DEPTH, SHADOW_MOMENTS};
use crate::shader_interface::registry::ProgramModules;
use glam::{Mat4, Vec3};

/// Costly: a bind group whose binding `i` is `resources[i]`.
fn bind_group(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    resources: &[wgpu::BindingResource],
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry> = resources
        .iter()
        .enumerate()
        .map(|(i, r)| wgpu::BindGroupEntry {
            binding: i as u32,
            resource: r.clone(),
        })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &entries,
    })
}

/// Costly: the depth-only pipeline (group 0 light block, group 1 the model's mesh group).
fn depth_pipeline(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    depth_layout: &wgpu::BindGroupLayout,
    mesh_layout: &wgpu::BindGroupLayout,
) -> wgpu::RenderPipeline {
    let layout = crate::shader_interface::registry::pipeline_layout(
        device,
        &SHADOW_DEPTH,
        "depth",
        &[depth_layout, mesh_layout],
    );
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("shadow depth"),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_depth"),
            compilation_options: Default::default(),
            buffers: &[Some(crate::gpu::mesh::vertex_layout())],
        },
        primitive: wgpu::PrimitiveState {
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: None,
        multiview_mask: None,
        cache: None,
    })
}

/// Costly: the depth map and the moments map.
fn shadow_targets(device: &wgpu::Device) -> (Target, Target) {
    use wgpu::TextureUsages as U;
    let depth = Target::new(
        device,
        "shadow depth",
        DEPTH_SIZE,
        DEPTH_SIZE,
        DEPTH_FORMAT,
        U::RENDER_ATTACHMENT | U::TEXTURE_BINDING,
    );
    let moments = Target::new(
        device,
        "shadow moments",
        MOMENTS_SIZE,
        MOMENTS_SIZE,
        MOMENTS_FORMAT,
        U::RENDER_ATTACHMENT | U::TEXTURE_BINDING | U::COPY_SRC,
    );
    (depth, moments)
}

pub const DEPTH_SIZE: u32 = 1024;
pub const MOMENTS_SIZE: u32 = 512;
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The game's moments format; filterable, unlike Rg32Float.
pub const MOMENTS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg16Float;

/// The light block (shaders/shadow_common.wgsl, generated).
pub use crate::shader_interface::shadow_common::ShadowUniforms;

/// World → light clip space for `bounds` (world AABB) lit from `toward_light` (the direction
/// from the scene toward the light, as `RenderSettings::light.direction` is used by the model
/// shader's N·L). Depth 0 is nearest the light, 1 the far side of the box.
pub fn light_view_projection(bounds: (Vec3, Vec3), toward_light: Vec3) -> Mat4 {
    let (lo, hi) = bounds;
    let dir = toward_light.try_normalize().unwrap_or(Vec3::Y);
    let center = (lo + hi) * 0.5;
    let radius = ((hi - lo).length() * 0.5).max(1e-3);
    let up = if dir.y.abs() > 0.99 { Vec3::Z } else { Vec3::Y };
    let view = Mat4::look_at_rh(center + dir * radius * 2.0, center, up);
    let mut min = Vec3::splat(f32::MAX);
    let mut max = Vec3::splat(f32::MIN);
    for i in 0..8 {
        let corner = Vec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        );
        let p = view.transform_point3(corner);
        min = min.min(p);
        max = max.max(p);
    }
    // A small margin so geometry on the box faces is not clipped; view space looks down −z.
    let m = radius * 0.01 + 1e-4;
    let proj = Mat4::orthographic_rh(
        min.x - m,
        max.x + m,
        min.y - m,
        max.y + m,
        -max.z - m,
        -min.z + m,
    );
    proj * view
}

impl ShadowUniforms {
    /// `bounds: None` (an empty scene) turns the lookup off: everything is lit.
    pub fn new(bounds: Option<(Vec3, Vec3)>, toward_light: Vec3) -> Self {
        match bounds {
            Some(b) => {
                let m = light_view_projection(b, toward_light);
                // Clip x and y span 2 over the box's width and height (rows 0 and 1 of a
                // rotation times an orthographic scale).
                let side =
                    (2.0 / m.row(0).truncate().length()).max(2.0 / m.row(1).truncate().length());
                ShadowUniforms {
                    light_view_projection: m.to_cols_array_2d(),
                    params: [
                        1.0,
                        1.0 / MOMENTS_SIZE as f32,
                        side / MOMENTS_SIZE as f32,
                        0.0,
                    ],
                }
            }
            None => ShadowUniforms {
                light_view_projection: Mat4::IDENTITY.to_cols_array_2d(),
                params: [0.0, 1.0 / MOMENTS_SIZE as f32, 0.0, 0.0],
            },
        }
    }
}

/// The depth and moments pipelines, the two maps and the bind group shading uses.
pub struct ShadowPass {
    depth_pipeline: wgpu::RenderPipeline,
    moments_pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    depth: Target,
    moments: Target,
    sampler: wgpu::Sampler,
    depth_bind_group: wgpu::BindGroup,
    moments_bind_group: wgpu::BindGroup,
    lookup_layout: wgpu::BindGroupLayout,
    lookup_bind_group: wgpu::BindGroup,
}

impl ShadowPass {
    /// The group 3 layout entries of the model program (shaders/model_bindings.wgsl):
    /// 0 = `ShadowUniforms`, 1 = moments (2D float, filterable), 2 = filtering sampler.
    pub fn lookup_layout_entries() -> &'static [wgpu::BindGroupLayoutEntry] {
        MODEL.group(3)
    }

    /// Costly (needs a `Device`): two pipelines, the 1024² depth and 512² moments targets (5 MiB).
    /// `mesh_layout` must be the layout the scene's mesh bind groups were made with
    /// ([`super::Renderer::mesh_layout`]).
    pub fn new(device: &wgpu::Device, mesh_layout: &wgpu::BindGroupLayout) -> Self {
        Self::from_modules(device, mesh_layout, &ProgramModules::builtin())
    }

    /// Costly: as [`ShadowPass::new`], with the `shadow_depth` and `shadow_moments` programs'
    /// modules from `modules` (shader hot reload).
    pub fn from_modules(
        device: &wgpu::Device,
        mesh_layout: &wgpu::BindGroupLayout,
        modules: &ProgramModules,
    ) -> Self {
        let depth_layout = SHADOW_DEPTH.bind_group_layout(device, 0);
        let moments_layout = SHADOW_MOMENTS.bind_group_layout(device, 0);
        let lookup_layout = MODEL.bind_group_layout(device, 3);
        let depth_module = modules.module(device, &SHADOW_DEPTH);
        let depth_pipeline = depth_pipeline(device, &depth_module, &depth_layout, mesh_layout);
        let moments_pipeline = super::fullscreen::pipeline(
            device,
            &modules.module(device, &SHADOW_MOMENTS),
            &super::fullscreen::Fullscreen {
                program: &SHADOW_MOMENTS,
                pipeline: "moments",
                fragment: "fs_moments",
                format: MOMENTS_FORMAT,
                blend: None,
                constants: &[],
            },
            &[&moments_layout],
        );
        let (depth, moments) = shadow_targets(device);
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("shadow uniforms"),
            size: std::mem::size_of::<ShadowUniforms>() as u64,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let depth_bind_group = bind_group(
            device,
            "shadow depth",
            &depth_layout,
            &[uniforms.as_entire_binding()],
        );
        let nearest = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow depth taps"),
            ..Default::default()
        });
        let moments_bind_group = bind_group(
            device,
            "shadow moments",
            &moments_layout,
            &[
                wgpu::BindingResource::TextureView(&depth.view),
                wgpu::BindingResource::Sampler(&nearest),
            ],
        );
        let sampler = super::fullscreen::linear_clamp_sampler(device);
        let lookup_bind_group = bind_group(
            device,
            "shadow lookup",
            &lookup_layout,
            &[
                uniforms.as_entire_binding(),
                wgpu::BindingResource::TextureView(&moments.view),
                wgpu::BindingResource::Sampler(&sampler),
            ],
        );
        ShadowPass {
            depth_pipeline,
            moments_pipeline,
            uniforms,
            depth,
            moments,
            sampler,
            depth_bind_group,
            moments_bind_group,
            lookup_layout,
            lookup_bind_group,
        }
    }

    /// Cheap (only a `Queue`: 80 bytes): fits the light box to the scene's bounds for a light
    /// from `toward_light`. Call before submitting the frame whose [`Self::encode`] draws the
    /// map; the frame's recording itself writes nothing.
    pub fn prepare(&self, queue: &wgpu::Queue, scene: &GpuScene, toward_light: Vec3) {
        let uniforms = ShadowUniforms::new(scene.bounds, toward_light);
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));
    }

    /// Cheap (recording only): draws every casting mesh into the depth map and records the
    /// moments pass, with the light box [`Self::prepare`] wrote. Submit the recording before
    /// (or with) the passes that sample [`Self::lookup_bind_group`].
    pub fn encode(&self, encoder: &mut Recorder, scene: &GpuScene) {
        {
            let mut pass = encoder.render_pass(&wgpu::RenderPassDescriptor {
                label: Some("shadow depth"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth.view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.depth_pipeline);
            pass.set_bind_group(0, &self.depth_bind_group, &[]);
            // Every drawn mesh casts, in any pass, unless numshexb turned casting off; a hidden
            // one (visibility) casts nothing.
            let casts = |m: &&crate::gpu::mesh::GpuMesh| {
                m.visible
                    && m.cast_shadow
                    && m.material.is_some_and(|i| i < scene.material_state.len())
            };
            for mesh in scene.meshes.iter().filter(casts) {
                pass.set_bind_group(1, &mesh.bind_group, &[]);
                pass.set_vertex_buffer(0, mesh.vertex_buffer.slice(..));
                pass.set_index_buffer(mesh.index_buffer.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            }
        }
        super::fullscreen::draw(
            encoder,
            "shadow moments",
            &self.moments_pipeline,
            &[(0, &self.moments_bind_group)],
            &self.moments.view,
        );
    }

    /// Costly (a submit): [`Self::prepare`] and [`Self::encode`] in one command buffer, for
    /// tests and tools that draw the map outside a frame.
    pub fn draw_now(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &GpuScene,
        toward_light: Vec3,
    ) {
        self.prepare(queue, scene, toward_light);
        let mut encoder = device.create_command_encoder(&Default::default());
        self.encode(&mut Recorder::new(&mut encoder), scene);
        queue.submit([encoder.finish()]);
    }

    /// The moments map (Rg16Float, [`MOMENTS_SIZE`]²).
    pub fn moments_view(&self) -> &wgpu::TextureView {
        &self.moments.view
    }

    /// The light block buffer, the moments map and its sampler (the probe binds them).
    pub fn lookup_resources(&self) -> (&wgpu::Buffer, &wgpu::TextureView, &wgpu::Sampler) {
        (&self.uniforms, &self.moments.view, &self.sampler)
    }

    /// Layout of [`Self::lookup_bind_group`] (entries: [`Self::lookup_layout_entries`]).
    pub fn lookup_layout(&self) -> &wgpu::BindGroupLayout {
        &self.lookup_layout
    }

    /// Group 3 for modules including shaders/shadow_common.wgsl: uniforms, moments, sampler.
    pub fn lookup_bind_group(&self) -> &wgpu::BindGroup {
        &self.lookup_bind_group
    }

    /// Costly: reads the moments back, row-major (m1, m2) pairs. For tests and tools.
    pub fn read_moments(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<Vec<[f32; 2]>> {
        let bytes = readback::read_target(device, queue, &self.moments, 4)?;
        if bytes.len() != (MOMENTS_SIZE * MOMENTS_SIZE * 4) as usize {
            return Err(RenderError::Readback {
                what: "shadow moments",
                got: bytes.len(),
                want: (MOMENTS_SIZE * MOMENTS_SIZE * 4) as usize,
            }
            .into());
        }
        Ok(bytes
            .chunks_exact(4)
            .map(|c| {
                let h = |i: usize| half::f16::from_le_bytes([c[i], c[i + 1]]).to_f32();
                [h(0), h(2)]
            })
            .collect())
    }
}
