//! The renderer: owns the device, the pipelines and the shared resources, uploads scenes and
//! runs frames.
use super::bloom::{BloomBindings, BloomPass};
use super::frame::FrameUniforms;
use super::post::{PostPass, PostUniforms};
use super::readback;
use super::targets::FrameTargets;
use crate::error::{Error, Result};
use crate::gpu::material::{GpuMaterial, MaterialUniforms, BOUND_SLOTS};
use crate::gpu::mesh::GpuMesh;
use crate::gpu::pipelines::{frame_layout, ModelPipelines, PipelineKey};
use crate::gpu::textures::{texture_key, upload, DefaultTextures, GpuTexture, SamplerCache};
use crate::gpu::GpuContext;
use crate::scene::material::default_sampler;
use crate::scene::{Camera, Material, RenderPass, RenderSettings, Scene, TextureData};
use std::collections::HashMap;
use std::sync::Arc;

mod shader_reload;

/// A scene on the GPU.
pub struct GpuScene {
    /// Unique per upload (caches keyed by scene, like the shadow map, use it).
    pub id: u64,
    /// Whether a drawn material's program receives shadows (the shadow pass runs only then).
    pub receives_shadow: bool,
    pub meshes: Vec<GpuMesh>,
    pub materials: Vec<GpuMaterial>,
    /// Per material: the pipeline key and the pass it draws in.
    pub material_state: Vec<(PipelineKey, RenderPass)>,
    pub textures: HashMap<String, Arc<GpuTexture>>,
    /// 4 when a material uses alpha-to-coverage (it needs MSAA), else 1.
    pub sample_count: u32,
    /// Problems found while uploading (bad textures, meshes without material), for the user.
    pub warnings: Vec<String>,
    /// World bounds of the drawn meshes (those with a material); `None` when nothing is drawn.
    /// The shadow pass fits its light box to it.
    pub bounds: Option<(glam::Vec3, glam::Vec3)>,
    /// The material the viewer tints (hovered in its list): [`Renderer::set_highlight`].
    pub highlighted: Option<usize>,
}

pub(super) struct SizedTargets {
    pub(super) targets: FrameTargets,
    bloom: BloomBindings,
    post: wgpu::BindGroup,
}

pub struct Renderer {
    pub(super) ctx: GpuContext,
    pub(super) mesh_layout: wgpu::BindGroupLayout,
    pub(super) material_layout: wgpu::BindGroupLayout,
    pub(super) pipelines: ModelPipelines,
    bloom: BloomPass,
    post: PostPass,
    pub(super) defaults: DefaultTextures,
    pub(super) samplers: SamplerCache,
    lut: GpuTexture,
    frame_buffer: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    pub(super) sized: Option<SizedTargets>,
    pub(super) shadow: super::shadow::ShadowPass,
    /// (scene id, light direction bits) the shadow map was last drawn for.
    shadow_key: Option<(u64, [u32; 3])>,
}

impl Renderer {
    /// Costly: compiles the shader modules and the fullscreen pipelines, uploads the defaults.
    pub fn new(ctx: GpuContext) -> Result<Self> {
        let device = &ctx.device;
        let frame_layout = frame_layout(device, std::mem::size_of::<FrameUniforms>() as u64);
        let mesh_layout = crate::gpu::mesh::bind_group_layout(device);
        let material_layout = crate::gpu::material::bind_group_layout(device);
        let shadow = super::shadow::ShadowPass::new(device, &mesh_layout);
        // The fullscreen pipelines compile on a second thread while the model module parses.
        let (pipelines, fullscreen) = std::thread::scope(|s| {
            let fs = s.spawn(|| (BloomPass::new(device), PostPass::new(device)));
            let model = ModelPipelines::new(
                device,
                [
                    &frame_layout,
                    &mesh_layout,
                    &material_layout,
                    shadow.lookup_layout(),
                ],
            );
            (model, fs.join())
        });
        let (bloom, post) = fullscreen
            .map_err(|_| Error::Other("creating the post-processing pipelines failed".into()))?;
        let defaults =
            DefaultTextures::new(device, &ctx.queue, &crate::load::builtin::stage_cube()?)
                .map_err(Error::Other)?;
        let lut = upload(
            device,
            &ctx.queue,
            &crate::load::lut::identity(),
            "identity lut",
        )
        .map_err(Error::Other)?;
        let frame_buffer = crate::gpu::counters::buffer(
            device,
            &wgpu::BufferDescriptor {
                label: Some("frame uniforms"),
                size: std::mem::size_of::<FrameUniforms>() as u64,
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            },
        );
        let frame_bind_group = crate::gpu::counters::bind_group(
            device,
            &wgpu::BindGroupDescriptor {
                label: Some("frame"),
                layout: &frame_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frame_buffer.as_entire_binding(),
                }],
            },
        );
        Ok(Renderer {
            ctx,
            mesh_layout,
            material_layout,
            pipelines,
            bloom,
            post,
            defaults,
            samplers: SamplerCache::default(),
            lut,
            frame_buffer,
            frame_bind_group,
            sized: None,
            shadow,
            shadow_key: None,
        })
    }

    pub fn context(&self) -> &GpuContext {
        &self.ctx
    }

    /// How many model pipelines exist (each costly to build).
    pub fn pipeline_count(&self) -> usize {
        self.pipelines.created
    }

    /// Costly: replaces the colour grading LUT (a 16³ 3D texture).
    pub fn set_lut(&mut self, lut: &TextureData) -> Result<()> {
        self.lut = upload(&self.ctx.device, &self.ctx.queue, lut, "lut").map_err(Error::Other)?;
        self.sized = None;
        Ok(())
    }

    /// Costly: replaces `#replace_cubemap`. Scenes uploaded before keep the old cube.
    pub fn set_stage_cube(&mut self, cube: &TextureData) -> Result<()> {
        let t = upload(&self.ctx.device, &self.ctx.queue, cube, "#replace_cubemap")
            .map_err(Error::Other)?;
        self.defaults.set_stage_cube(t);
        Ok(())
    }

    /// Cheap: replaces `#replace_cubemap` with a texture already on the GPU, e.g. the cube
    /// [`super::prefilter::Prefilter`] made. Scenes uploaded before keep the old cube.
    pub fn set_stage_cube_texture(&mut self, cube: GpuTexture) {
        self.defaults.set_stage_cube(cube);
    }

    /// The mesh bind group layout (group 1), for passes that draw a [`GpuScene`]'s meshes with
    /// their own pipelines (the shadow pass).
    pub fn mesh_layout(&self) -> &wgpu::BindGroupLayout {
        &self.mesh_layout
    }

    /// Costly: uploads meshes, textures and one uniform block + bind group per material.
    /// Bad textures are reported in `warnings` and replaced by the slot default.
    pub fn upload_scene(&mut self, scene: &Scene) -> GpuScene {
        let mut warnings = Vec::new();
        let mut textures = HashMap::new();
        for (name, data) in &scene.textures {
            match upload(&self.ctx.device, &self.ctx.queue, data, name) {
                Ok(t) => {
                    textures.insert(texture_key(name), Arc::new(t));
                }
                Err(e) => warnings.push(e),
            }
        }
        let mut materials = Vec::new();
        let mut material_state = Vec::new();
        // Alpha-to-coverage needs MSAA: the whole frame gets 4 samples when one material uses it.
        let sample_count = if scene
            .materials
            .iter()
            .any(|m| m.blend().alpha_sample_to_coverage)
        {
            4
        } else {
            1
        };
        for m in &scene.materials {
            let (gpu, state) = self.build_material(m, &textures, sample_count);
            warnings.extend(
                gpu.warnings
                    .iter()
                    .map(|w| format!("material {}: {w}", m.label)),
            );
            materials.push(gpu);
            material_state.push(state);
        }
        let mut meshes = Vec::new();
        let mut bounds: Option<(glam::Vec3, glam::Vec3)> = None;
        for mesh in &scene.meshes {
            if let Err(e) = mesh.validate() {
                warnings.push(e);
                continue;
            }
            let material = mesh
                .material
                .as_deref()
                .and_then(|l| scene.material_index(l));
            if material.is_none() {
                // The game skips meshes without a material (guide, Materials).
                warnings.push(format!(
                    "mesh {}: no material {:?}; not drawn",
                    mesh.name,
                    mesh.material.as_deref().unwrap_or("")
                ));
            }
            if let (Some(_), Some((lo, hi))) = (material, mesh.world_bounds()) {
                bounds = Some(bounds.map_or((lo, hi), |(a, b)| (a.min(lo), b.max(hi))));
            }
            meshes.push(GpuMesh::new(
                &self.ctx.device,
                &self.mesh_layout,
                mesh,
                material,
            ));
        }
        static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        let receives_shadow = scene.materials.iter().any(|m| {
            crate::shader_db::ShaderDatabase::get()
                .program(&m.shader.program)
                .is_some_and(|p| p.receives_shadow)
        });
        GpuScene {
            id: NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            receives_shadow,
            meshes,
            materials,
            material_state,
            textures,
            sample_count,
            warnings,
            bounds,
            highlighted: None,
        }
    }

    pub(super) fn build_material(
        &mut self,
        m: &Material,
        textures: &HashMap<String, Arc<GpuTexture>>,
        samples: u32,
    ) -> (GpuMaterial, (PipelineKey, RenderPass)) {
        let device = &self.ctx.device;
        let queue = &self.ctx.queue;
        let mut warnings = Vec::new();
        let mut views = Vec::new();
        let mut samplers = Vec::new();
        let mut spec_mips = 1;
        for slot in BOUND_SLOTS {
            let (tex, warning) = self.defaults.resolve(
                device,
                queue,
                textures,
                m.textures[slot.index()].as_deref(),
                slot,
            );
            warnings.extend(warning);
            if slot == crate::scene::params::TextureSlot::SpecularCube {
                spec_mips = tex.mip_count;
            }
            views.push(tex);
            let sampler_data = m.samplers[slot.index()]
                .clone()
                .unwrap_or_else(|| default_sampler(slot.is_cube()));
            samplers.push(self.samplers.get(device, &sampler_data));
        }
        let uniforms = MaterialUniforms::new(m, spec_mips);
        let view_refs: [&wgpu::TextureView; BOUND_SLOTS.len()] =
            std::array::from_fn(|i| &views[i].view);
        let sampler_refs: [&wgpu::Sampler; BOUND_SLOTS.len()] =
            std::array::from_fn(|i| samplers[i].as_ref());
        let gpu = GpuMaterial::new(
            device,
            &self.material_layout,
            &uniforms,
            &view_refs,
            &sampler_refs,
            warnings,
        );
        (gpu, self.pipelines.key_for(m, samples))
    }

    /// Cheap (only a `Queue`): one CustomVector edit of material `index` (16 bytes written).
    pub fn write_vector(&self, scene: &GpuScene, index: usize, material: &Material, vector: usize) {
        let program = crate::shader_db::ShaderDatabase::get().program(&material.shader.program);
        let value = crate::gpu::material::effective_vector(material, program, vector);
        if let Some(m) = scene.materials.get(index) {
            m.write_vector(&self.ctx.queue, vector, value);
        }
    }

    fn ensure_targets(&mut self, width: u32, height: u32, samples: u32) {
        if let Some(s) = &self.sized {
            if s.targets.hdr.width == width
                && s.targets.hdr.height == height
                && s.targets.samples == samples
            {
                return;
            }
        }
        let device = &self.ctx.device;
        let targets = FrameTargets::new(device, width, height, samples);
        let bloom = self.bloom.bindings(device, &targets.hdr, &targets.bloom);
        let post = self.post.bind(
            device,
            &targets.hdr.view,
            &targets.bloom[5].view,
            &self.lut.view,
        );
        self.sized = Some(SizedTargets {
            targets,
            bloom,
            post,
        });
    }

    /// Records and submits one frame; the result stays in the output target. Pipelines a scene
    /// needs are built (in parallel) on first use.
    pub fn render_frame(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
    ) -> Result<()> {
        let (w, h) = (settings.width.max(1), settings.height.max(1));
        let limit = self.ctx.device.limits().max_texture_dimension_2d;
        if w > limit || h > limit {
            return Err(Error::Other(format!(
                "image size {w}x{h} exceeds the device limit {limit}"
            )));
        }
        self.ensure_targets(w, h, scene.sample_count);
        // Debug views show raw values: no bloom, no grading.
        let shaded = settings.debug_mode == crate::scene::DebugMode::Shaded;
        let bloom = settings.bloom && shaded;
        let post_processing = settings.post_processing && shaded;
        // Debug views use the `fs_debug` entry point (the shaded pipeline carries no debug code).
        let debug = settings.debug_mode != crate::scene::DebugMode::Shaded;
        let keys: Vec<PipelineKey> = scene
            .material_state
            .iter()
            .map(|(k, _)| PipelineKey { debug, ..*k })
            .collect();
        self.pipelines.prepare(&self.ctx.device, &keys);
        let queue = &self.ctx.queue;
        queue.write_buffer(
            &self.frame_buffer,
            0,
            bytemuck::bytes_of(&FrameUniforms::new(camera, settings)),
        );
        self.post.write_uniforms(
            queue,
            &PostUniforms::new(settings.background, bloom, post_processing),
        );

        // Draw lists per pass. `_sort` is drawn back to front by mesh centre depth.
        let eye = camera.eye();
        let forward = (camera.target - eye).normalize_or_zero();
        let mut lists: [Vec<usize>; 4] = Default::default();
        for (i, mesh) in scene.meshes.iter().enumerate() {
            if let Some(mi) = mesh.material {
                let pass = scene.material_state[mi].1;
                lists[pass as usize].push(i);
            }
        }
        lists[RenderPass::Sort as usize].sort_by(|&a, &b| {
            let da = (scene.meshes[a].center - eye).dot(forward);
            let db = (scene.meshes[b].center - eye).dot(forward);
            db.total_cmp(&da)
        });

        let Some(sized) = &self.sized else {
            return Err(Error::Other("render targets missing".into()));
        };
        let targets = &sized.targets;
        let device = &self.ctx.device;
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("frame"),
        });
        // The shadow map is redrawn only when the scene or the light changed.
        if settings.toggles.shadows && scene.receives_shadow {
            let key = (
                scene.id,
                settings.light.direction.to_array().map(f32::to_bits),
            );
            if self.shadow_key != Some(key) {
                self.shadow
                    .encode(queue, &mut encoder, scene, &settings.light);
                self.shadow_key = Some(key);
            }
        }
        let main_passes = [RenderPass::Opaque, RenderPass::Far, RenderPass::Sort];
        self.encode_models(&mut encoder, scene, &lists, &main_passes, true, debug);
        if bloom {
            self.bloom
                .encode(&mut encoder, &sized.bloom, &targets.bloom);
        }
        // `_near` after bloom: it never blooms (guide, Render Order).
        if !lists[RenderPass::Near as usize].is_empty() {
            self.encode_models(
                &mut encoder,
                scene,
                &lists,
                &[RenderPass::Near],
                false,
                debug,
            );
        }
        self.post
            .encode(&mut encoder, &sized.post, &targets.output.view);
        queue.submit([encoder.finish()]);
        Ok(())
    }

    fn encode_models(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        scene: &GpuScene,
        lists: &[Vec<usize>; 4],
        passes: &[RenderPass],
        clear: bool,
        debug: bool,
    ) {
        let Some(sized) = &self.sized else { return };
        let t = &sized.targets;
        // With MSAA, draw into the multisampled targets and resolve into the HDR target.
        let (color, resolve, depth) = match &t.msaa {
            Some((c, d)) => (&c.view, Some(&t.hdr.view), &d.view),
            None => (&t.hdr.view, None, &t.depth.view),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("models"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: if clear {
                        wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)
                    } else {
                        wgpu::LoadOp::Load
                    },
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations {
                    load: if clear {
                        wgpu::LoadOp::Clear(1.0)
                    } else {
                        wgpu::LoadOp::Load
                    },
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        pass.set_bind_group(3, self.shadow.lookup_bind_group(), &[]);
        for p in passes {
            for &i in &lists[*p as usize] {
                let mesh = &scene.meshes[i];
                let Some(mi) = mesh.material else { continue };
                let key = PipelineKey {
                    debug,
                    ..scene.material_state[mi].0
                };
                let Some(pipeline) = self.pipelines.cached(key) else {
                    continue;
                };
                pass.set_pipeline(pipeline);
                pass.set_bind_group(1, &mesh.bind_group, &[]);
                pass.set_bind_group(2, &scene.materials[mi].bind_group, &[]);
                pass.set_vertex_buffer(0, mesh.vertex_buffer.slice(..));
                pass.set_index_buffer(mesh.index_buffer.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            }
        }
    }

    /// Renders and reads the final image back (sRGB RGBA8).
    pub fn render(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
    ) -> Result<image::RgbaImage> {
        self.render_frame(scene, camera, settings)?;
        self.read_output()
    }

    /// Reads the last frame's output.
    pub fn read_output(&self) -> Result<image::RgbaImage> {
        let Some(sized) = &self.sized else {
            return Err(Error::Other("nothing rendered yet".into()));
        };
        let t = &sized.targets.output;
        let bytes = readback::read_target(&self.ctx.device, &self.ctx.queue, t, 4)?;
        image::RgbaImage::from_raw(t.width, t.height, bytes)
            .ok_or_else(|| Error::Other("readback size mismatch".into()))
    }

    /// Reads the last frame's HDR colour (premultiplied linear RGBA, after `_near`).
    pub fn read_hdr(&self) -> Result<Vec<[f32; 4]>> {
        let Some(sized) = &self.sized else {
            return Err(Error::Other("nothing rendered yet".into()));
        };
        Ok(readback::decode_rgba16f(&readback::read_target(
            &self.ctx.device,
            &self.ctx.queue,
            &sized.targets.hdr,
            8,
        )?))
    }

    /// Reads the combined bloom (1/4 resolution, linear).
    pub fn read_bloom(&self) -> Result<(u32, u32, Vec<[f32; 4]>)> {
        let Some(sized) = &self.sized else {
            return Err(Error::Other("nothing rendered yet".into()));
        };
        let t = &sized.targets.bloom[5];
        Ok((
            t.width,
            t.height,
            readback::decode_rgba16f(&readback::read_target(
                &self.ctx.device,
                &self.ctx.queue,
                t,
                8,
            )?),
        ))
    }
}

impl Renderer {
    /// Runs bloom and post-processing over given HDR pixels (premultiplied linear RGBA, row
    /// major) instead of a rendered scene. Tests compare the result with the CPU twins.
    pub fn post_process_pixels(
        &mut self,
        width: u32,
        height: u32,
        hdr: &[[f32; 4]],
        settings: &RenderSettings,
    ) -> Result<image::RgbaImage> {
        self.write_hdr(width, height, hdr)?;
        let Some(sized) = &self.sized else {
            return Err(Error::Other("render targets missing".into()));
        };
        self.post.write_uniforms(
            &self.ctx.queue,
            &PostUniforms::new(
                settings.background,
                settings.bloom,
                settings.post_processing,
            ),
        );
        let mut encoder = self.ctx.device.create_command_encoder(&Default::default());
        if settings.bloom {
            self.bloom
                .encode(&mut encoder, &sized.bloom, &sized.targets.bloom);
        }
        self.post
            .encode(&mut encoder, &sized.post, &sized.targets.output.view);
        self.ctx.queue.submit([encoder.finish()]);
        self.read_output()
    }

    /// Runs only the bloom threshold over given HDR pixels; returns the 1/4-size result.
    pub fn bloom_threshold_pixels(
        &mut self,
        width: u32,
        height: u32,
        hdr: &[[f32; 4]],
    ) -> Result<(u32, u32, Vec<[f32; 4]>)> {
        self.write_hdr(width, height, hdr)?;
        let Some(sized) = &self.sized else {
            return Err(Error::Other("render targets missing".into()));
        };
        let mut encoder = self.ctx.device.create_command_encoder(&Default::default());
        self.bloom
            .encode_threshold(&mut encoder, &sized.bloom, &sized.targets.bloom);
        self.ctx.queue.submit([encoder.finish()]);
        let t = &sized.targets.bloom[0];
        Ok((
            t.width,
            t.height,
            readback::decode_rgba16f(&readback::read_target(
                &self.ctx.device,
                &self.ctx.queue,
                t,
                8,
            )?),
        ))
    }

    fn write_hdr(&mut self, width: u32, height: u32, hdr: &[[f32; 4]]) -> Result<()> {
        if hdr.len() != (width * height) as usize {
            return Err(Error::Other(format!(
                "{} pixels for {width}x{height}",
                hdr.len()
            )));
        }
        let samples = self.sized.as_ref().map(|s| s.targets.samples).unwrap_or(1);
        self.ensure_targets(width, height, samples);
        let Some(sized) = &self.sized else {
            return Err(Error::Other("render targets missing".into()));
        };
        let bytes: Vec<u8> = hdr
            .iter()
            .flat_map(|p| p.iter().flat_map(|c| half::f16::from_f32(*c).to_le_bytes()))
            .collect();
        self.ctx.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &sized.targets.hdr.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &bytes,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(width * 8),
                rows_per_image: Some(height),
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        Ok(())
    }
}
