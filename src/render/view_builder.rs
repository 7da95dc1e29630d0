//! The renderer: owns the device, the pipelines and the shared resources, uploads scenes and
//! runs frames.
use super::bloom::BloomPass;
use super::draw_lists::DrawLists;
use super::error::RenderError;
use super::passes::{ComputeJob, FrameCtx, FRAME};
use super::post::{PostPass, PostUniforms, PostVariant};
use super::readback;
use super::recorder::{Created, FrameStats, Recorder};
use super::targets::FrameTargets;
use super::view::View;
use crate::error::Result;
use crate::gpu::material::{GpuMaterial, MaterialUniforms, BOUND_SLOTS};
use crate::gpu::mesh::GpuMesh;
use crate::gpu::pipelines::{ModelPipelines, PipelineKey};
use crate::gpu::shaders::scoped;
use crate::gpu::textures::{texture_key, upload, DefaultTextures, GpuTexture, SamplerCache};
use crate::gpu::GpuContext;
use crate::scene::material::default_sampler;
use crate::scene::{Camera, Material, RenderPass, RenderSettings, Scene, TextureData};
use std::collections::HashMap;
use std::sync::Arc;

mod profile;
mod shader_reload;

pub use profile::{median, FrameProfile, Timing, MEASURED, TIMESTAMP_FEATURES, WARM_UP};

/// A scene on the GPU.
pub struct GpuScene {
    /// Unique per upload (caches keyed by scene, like the shadow map, use it).
    pub id: u64,
    /// Whether a drawn material's program receives shadows (the shadow pass runs only then).
    pub receives_shadow: bool,
    pub meshes: Vec<GpuMesh>,
    /// Per GPU mesh: its index in `Scene::meshes` (a mesh that failed its check is not
    /// uploaded, so the two lists can differ).
    pub mesh_sources: Vec<usize>,
    pub materials: Vec<GpuMaterial>,
    /// Per material: the pipeline key and the pass it draws in.
    pub material_state: Vec<(PipelineKey, RenderPass)>,
    pub textures: HashMap<String, Arc<GpuTexture>>,
    /// The fewest MSAA samples the scene needs: 4 when a material uses alpha-to-coverage,
    /// else 1. A frame uses the larger of this and `RenderSettings::msaa`, see
    /// [`Renderer::frame_samples`]; the pipeline keys get the view's count.
    pub sample_count: u32,
    /// Work for the frame's compute slot, run before the model passes (skinning).
    pub compute: Vec<Arc<dyn ComputeJob>>,
    /// Problems found while uploading (bad textures, meshes without material), for the user.
    pub warnings: Vec<String>,
    /// World bounds of the drawn meshes (those with a material) in the pose shown; `None` when
    /// nothing is drawn. The shadow pass fits its light box to it.
    pub bounds: Option<(glam::Vec3, glam::Vec3)>,
    /// The material the viewer tints (hovered in its list): [`Renderer::set_highlight`].
    pub highlighted: Option<usize>,
    /// The skinning of the scene's skinned meshes (also in `compute`); `None` without any.
    pub skinning: Option<Arc<super::skinning::SkinningJob>>,
    /// Bumped by every pose ([`Renderer::set_pose`]): the shadow map is redrawn after one.
    pub pose_generation: u64,
    /// The skeleton overlay's lines (`RenderSettings::skeleton`); `None` without a skeleton.
    pub bones: Option<super::bones::BoneLines>,
}

/// World bounds of the meshes that have a material (those drawn); `None` when there are none.
pub(super) fn drawn_bounds(meshes: &[GpuMesh]) -> Option<(glam::Vec3, glam::Vec3)> {
    meshes
        .iter()
        .filter(|m| m.material.is_some())
        .filter_map(|m| m.world_bounds)
        .reduce(crate::anim::bounds::union)
}

/// Whether a material's program receives shadows (the shadow pass runs only then).
pub(super) fn receives_shadow(materials: &[Material]) -> bool {
    materials.iter().any(|m| {
        crate::shader_db::ShaderDatabase::get()
            .program(&m.shader.program)
            .is_some_and(|p| p.receives_shadow)
    })
}

/// The scene's own MSAA need: alpha-to-coverage needs 4 samples, so the whole frame gets 4
/// when one material uses it.
pub(super) fn scene_samples(materials: &[Material]) -> u32 {
    if materials.iter().any(|m| m.blend().alpha_sample_to_coverage) {
        4
    } else {
        1
    }
}

pub struct Renderer {
    pub(super) ctx: GpuContext,
    pub(super) mesh_layout: wgpu::BindGroupLayout,
    pub(super) material_layout: wgpu::BindGroupLayout,
    pub(super) pipelines: ModelPipelines,
    pub(super) bloom: BloomPass,
    pub(super) post: PostPass,
    pub(super) defaults: DefaultTextures,
    pub(super) samplers: SamplerCache,
    lut: GpuTexture,
    /// Bumped by [`Renderer::set_lut`]; a view whose post bind group is older rebinds.
    lut_generation: u64,
    frame_layout: wgpu::BindGroupLayout,
    pub(super) grid: super::grid::GridPass,
    pub(super) bones: super::bones::BonesPass,
    /// The view `render_frame` draws into (the viewer's viewport, `render`'s image).
    pub(super) sized: Option<View>,
    pub(super) shadow: super::shadow::ShadowPass,
    /// (scene id, pose generation, light direction bits) the shadow map was last drawn for.
    shadow_key: Option<(u64, u64, [u32; 3])>,
    /// Built on the first upload of a skinned scene (most scenes have none: no compile cost).
    pub(super) skinning: Option<Arc<super::skinning::SkinningPipelines>>,
    /// The module of every registered program: built-in until hot reload replaces them.
    modules: crate::shader_interface::registry::ProgramModules,
    /// Built on the first frame that asks for FXAA (hot reload drops it to be rebuilt).
    pub(super) fxaa: Option<super::fxaa::FxaaPass>,
}

impl Renderer {
    /// Costly: compiles the shader modules and the fullscreen pipelines, uploads the defaults.
    pub fn new(ctx: GpuContext) -> Result<Self> {
        let device = &ctx.device;
        let frame_layout = crate::shader_interface::layouts::MODEL.bind_group_layout(device, 0);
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
        let (bloom, post) = fullscreen.map_err(|_| RenderError::PipelineThread)?;
        let defaults =
            DefaultTextures::new(device, &ctx.queue, &crate::load::builtin::stage_cube()?)
                .map_err(RenderError::from)?;
        let lut = upload(
            device,
            &ctx.queue,
            &crate::load::lut::neutral(),
            "identity lut",
        )
        .map_err(RenderError::from)?;
        let grid = super::grid::GridPass::new(device, &frame_layout);
        let bones = super::bones::BonesPass::new(device, &frame_layout);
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
            lut_generation: 0,
            frame_layout,
            grid,
            bones,
            sized: None,
            shadow,
            shadow_key: None,
            skinning: None,
            modules: Default::default(),
            fxaa: None,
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
        self.lut =
            upload(&self.ctx.device, &self.ctx.queue, lut, "lut").map_err(RenderError::from)?;
        self.lut_generation += 1;
        Ok(())
    }

    /// Costly: replaces `#replace_cubemap`. Scenes uploaded before keep the old cube.
    pub fn set_stage_cube(&mut self, cube: &TextureData) -> Result<()> {
        let t = upload(&self.ctx.device, &self.ctx.queue, cube, "#replace_cubemap")
            .map_err(RenderError::from)?;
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
        let device = self.ctx.device.clone();
        for (name, data) in &scene.textures {
            // Each upload in its own error scope, so a wgpu error names the texture.
            match scoped(&device, || upload(&device, &self.ctx.queue, data, name)) {
                (Ok(t), None) => {
                    textures.insert(texture_key(name), Arc::new(t));
                }
                (Ok(_), Some(e)) => warnings.push(format!("texture {name}: {e}; not used")),
                (Err(e), _) => warnings.push(e.to_string()),
            }
        }
        // Alpha-to-coverage needs MSAA: the whole frame gets 4 samples when one material uses it.
        let sample_count = scene_samples(&scene.materials);
        let (materials, material_state) =
            self.build_materials(&scene.materials, &textures, sample_count, &mut warnings);
        // Textures that fell back to the slot default, once, at upload.
        for (gpu, m) in materials.iter().zip(&scene.materials) {
            warnings.extend(
                gpu.warnings
                    .iter()
                    .map(|w| format!("material {}: {w}", m.label)),
            );
        }
        let mut meshes = Vec::new();
        let mut mesh_sources = Vec::new();
        let mut uploaded = Vec::new();
        for (source, mesh) in scene.meshes.iter().enumerate() {
            if let Err(e) = mesh.check() {
                warnings.push(e.to_string());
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
            let (vertices, bits) = crate::gpu::mesh::interleave(mesh);
            mesh_sources.push(source);
            meshes.push(GpuMesh::from_vertices(
                &self.ctx.device,
                &self.mesh_layout,
                mesh,
                &vertices,
                bits,
                material,
            ));
            // The skinning pass starts from the same interleaved bind pose.
            let skinned = matches!(mesh.binding, crate::anim::Binding::Skinned(_));
            uploaded.push((mesh, skinned.then_some(vertices)));
        }
        let skinning = self.skinning_job(scene, &uploaded, &meshes, &mut warnings);
        let compute: Vec<Arc<dyn ComputeJob>> = skinning
            .iter()
            .map(|j| j.clone() as Arc<dyn ComputeJob>)
            .collect();
        let bounds = drawn_bounds(&meshes);
        static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        let receives_shadow = receives_shadow(&scene.materials);
        GpuScene {
            id: NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            receives_shadow,
            meshes,
            mesh_sources,
            materials,
            material_state,
            textures,
            sample_count,
            warnings,
            bounds,
            highlighted: None,
            compute,
            skinning,
            pose_generation: 0,
            bones: scene
                .skeleton
                .as_ref()
                .and_then(|s| self.bones.lines(&self.ctx.device, s)),
        }
    }

    /// Costly: the scene's skinning job (and, the first time, the skinning pipelines); `None`
    /// when no uploaded mesh is skinned.
    fn skinning_job(
        &mut self,
        scene: &Scene,
        uploaded: &[(&crate::scene::Mesh, Option<Vec<crate::gpu::mesh::Vertex>>)],
        meshes: &[GpuMesh],
        warnings: &mut Vec<String>,
    ) -> Option<Arc<super::skinning::SkinningJob>> {
        let skeleton = scene.skeleton.as_ref()?;
        if uploaded.iter().all(|(_, v)| v.is_none()) {
            return None;
        }
        let device = self.ctx.device.clone();
        if self.skinning.is_none() {
            let module = self
                .modules
                .module(&device, &crate::shader_interface::layouts::SKINNING);
            let (pipelines, error) = scoped(&device, || {
                super::skinning::SkinningPipelines::new(&device, &module)
            });
            if let Some(e) = error {
                warnings.push(format!(
                    "skinning: {e}; meshes are drawn in their bind pose"
                ));
                return None;
            }
            self.skinning = Some(Arc::new(pipelines));
        }
        let pipelines = self.skinning.clone()?;
        let pairs: Vec<_> = uploaded
            .iter()
            .zip(meshes)
            .filter_map(|((mesh, v), gpu)| v.as_deref().map(|v| (*mesh, gpu, v)))
            .collect();
        let (job, error) = scoped(&device, || {
            super::skinning::SkinningJob::new(&device, pipelines, skeleton.len(), &pairs)
        });
        if let Some(e) = error {
            warnings.push(format!(
                "skinning: {e}; meshes are drawn in their bind pose"
            ));
            return None;
        }
        job.map(Arc::new)
    }

    /// Costly: [`Renderer::build_material`] of each material, each in its own error scope; a
    /// wgpu error goes to `warnings` naming the material (a texture that fell back to the slot
    /// default stays in that material's own `warnings`).
    pub(super) fn build_materials(
        &mut self,
        materials: &[Material],
        textures: &HashMap<String, Arc<GpuTexture>>,
        samples: u32,
        warnings: &mut Vec<String>,
    ) -> (Vec<GpuMaterial>, Vec<(PipelineKey, RenderPass)>) {
        let device = self.ctx.device.clone();
        let mut built = Vec::with_capacity(materials.len());
        let mut states = Vec::with_capacity(materials.len());
        for m in materials {
            let ((gpu, state), error) =
                scoped(&device, || self.build_material(m, textures, samples));
            if let Some(e) = error {
                warnings.push(format!("material {}: {e}", m.label));
            }
            built.push(gpu);
            states.push(state);
        }
        (built, states)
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

    /// Costly (needs a `Device`): a view of its own size (targets, bind groups, frame block)
    /// and MSAA sample count (1 or 4; its frames use it, whatever `RenderSettings::msaa`
    /// says). Draw into it with [`Renderer::encode_frame`]; several views can share a frame.
    pub fn create_view(&self, width: u32, height: u32, samples: u32) -> View {
        let device = &self.ctx.device;
        let targets = FrameTargets::new(device, width.max(1), height.max(1), samples);
        let bloom =
            self.bloom
                .bindings(device, &targets.hdr, &targets.bloom, &targets.bloom_scratch);
        let post = self.post.bind(
            device,
            &targets.hdr.view,
            &targets.bloom[5].view,
            &self.lut.view,
        );
        let frame = super::lights::FrameBlock::new(device, &self.frame_layout, 1);
        View {
            targets,
            bloom,
            post,
            lut_generation: self.lut_generation,
            frame,
            grid: self.grid.bindings(device),
            stats: FrameStats::default(),
            fxaa: None,
        }
    }

    fn ensure_targets(&mut self, width: u32, height: u32, samples: u32) {
        if let Some(v) = &self.sized {
            if v.width() == width && v.height() == height && v.samples() == samples {
                return;
            }
        }
        self.sized = Some(self.create_view(width, height, samples));
    }

    /// Records and submits one frame into the renderer's own view (resized as needed); the
    /// result stays in its output target. Pipelines a scene needs are built (in parallel) on
    /// first use.
    pub fn render_frame(
        &mut self,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
    ) -> Result<()> {
        let (w, h) = self.check_size(settings)?;
        self.ensure_targets(w, h, Self::frame_samples(scene, settings));
        let Some(mut view) = self.sized.take() else {
            return Err(RenderError::NothingRendered.into());
        };
        let result = self.encode_frame(&mut view, scene, camera, settings);
        self.sized = Some(view);
        self.ctx.queue.submit([result?]);
        Ok(())
    }

    /// Costly the first time (the FXAA pipeline, then a view's graded target), cheap after.
    fn prepare_fxaa(&mut self, view: &mut View) {
        let device = &self.ctx.device;
        let modules = &self.modules;
        let pass = self.fxaa.get_or_insert_with(|| {
            let module = modules.module(device, &crate::shader_interface::layouts::FXAA);
            super::fxaa::FxaaPass::new(device, &module)
        });
        if view.fxaa.is_none() {
            view.fxaa = Some(pass.bindings(device, view.width(), view.height()));
        }
    }

    /// Cheap: the MSAA sample count a frame of `scene` with `settings` uses (1 or 4).
    pub fn frame_samples(scene: &GpuScene, settings: &RenderSettings) -> u32 {
        settings.samples().max(scene.sample_count)
    }

    fn check_size(&self, settings: &RenderSettings) -> Result<(u32, u32)> {
        let (w, h) = (settings.width.max(1), settings.height.max(1));
        let limit = self.ctx.device.limits().max_texture_dimension_2d;
        if w > limit || h > limit {
            return Err(RenderError::TooLarge {
                width: w,
                height: h,
                limit,
            }
            .into());
        }
        Ok((w, h))
    }

    /// Prepares a frame of `view`: builds missing pipelines (costly the first time), writes the
    /// view's blocks (cheap, `Queue`), decides the shadow redraw. `settings`' size is ignored:
    /// the view has its own.
    fn frame_ctx<'a>(
        &'a mut self,
        view: &'a mut View,
        scene: &'a GpuScene,
        camera: &Camera,
        settings: &'a RenderSettings,
    ) -> Result<FrameCtx<'a>> {
        if view.samples() < scene.sample_count {
            return Err(RenderError::SampleCount {
                view: view.samples(),
                scene: scene.sample_count,
            }
            .into());
        }
        rebind_post(
            &self.post,
            &self.ctx.device,
            &self.lut,
            self.lut_generation,
            view,
        );
        // Debug views show raw values: no bloom, no grading; they use the `fs_debug` entry point
        // (the shaded pipeline carries no debug code).
        let shaded = settings.debug_mode == crate::scene::DebugMode::Shaded;
        let debug = !shaded;
        let keys: Vec<PipelineKey> = scene
            .material_state
            .iter()
            .map(|(k, _)| PipelineKey {
                debug,
                samples: view.samples(),
                ..*k
            })
            .collect();
        self.pipelines.prepare(&self.ctx.device, &keys);
        if settings.grid {
            self.grid.prepare(&self.ctx.device, view.samples());
        }
        let bones = settings.skeleton && scene.bones.is_some();
        if bones {
            self.bones.prepare(&self.ctx.device, view.samples());
        }
        let size = (view.width(), view.height());
        view.frame.write(
            &self.ctx.device,
            &self.ctx.queue,
            &self.frame_layout,
            camera,
            settings,
            size,
        );
        let queue = &self.ctx.queue;
        queue.write_buffer(
            &view.grid.buffer,
            0,
            bytemuck::bytes_of(&super::grid::GridUniforms::new(camera)),
        );
        // FXAA smooths shaded views only (debug views show raw values).
        let fxaa = settings.fxaa && shaded;
        if fxaa {
            self.prepare_fxaa(view);
        }
        let queue = &self.ctx.queue;
        self.post
            .write_uniforms(queue, &PostUniforms::new(settings.background));
        let post = self.post.prepare(
            &self.ctx.device,
            PostVariant::new(
                settings.background,
                settings.bloom && shaded,
                settings.post_processing && shaded,
                fxaa,
            ),
        );
        // The shadow map is redrawn only when what casts or the light changed: not for a
        // still model, a parameter edit or an orbit (the cost guard checks it).
        let mut shadow = false;
        if settings.toggles.shadows && scene.receives_shadow {
            let toward_light = settings.stage.shadow_direction(&settings.light);
            let key = (
                scene.id,
                scene.pose_generation,
                toward_light.to_array().map(f32::to_bits),
            );
            if self.shadow_key != Some(key) {
                self.shadow_key = Some(key);
                self.shadow.prepare(queue, scene, toward_light);
                shadow = true;
            }
        }
        Ok(FrameCtx {
            renderer: self,
            view,
            scene,
            lists: DrawLists::new(scene, camera),
            debug,
            bloom: settings.bloom && shaded,
            grid: settings.grid,
            bones,
            shadow,
            fxaa,
            post,
        })
    }

    /// Records one frame of `scene` into `view` and hands back the command buffer: the caller
    /// submits (several views' buffers can go in one submit). Costly only when pipelines are
    /// missing; otherwise recording plus a few small `Queue` writes.
    ///
    /// Note the post block (the background colour) is shared by the renderer's views: views in
    /// one submit must use the same background colour. The bloom/grading switches are the post
    /// pipeline's constants, chosen per frame.
    pub fn encode_frame(
        &mut self,
        view: &mut View,
        scene: &GpuScene,
        camera: &Camera,
        settings: &RenderSettings,
    ) -> Result<wgpu::CommandBuffer> {
        let device = self.ctx.device.clone();
        let before = (
            crate::gpu::counters::thread_counts(),
            self.pipelines_built(),
        );
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("frame"),
        });
        // The view's own list, refilled: no allocation a frame.
        let mut passes = std::mem::take(&mut view.stats.passes);
        passes.clear();
        {
            let ctx = self.frame_ctx(view, scene, camera, settings)?;
            let mut recorder = Recorder::new(&mut encoder);
            for pass in FRAME {
                if ctx.runs(pass) {
                    ctx.encode(pass, &mut recorder);
                    passes.push((pass, recorder.take_stats()));
                }
            }
        }
        let after = crate::gpu::counters::thread_counts();
        view.stats = FrameStats {
            width: view.width(),
            height: view.height(),
            passes,
            created: Created {
                pipelines: (self.pipelines_built() - before.1) as u64,
                bind_groups: after.bind_groups - before.0.bind_groups,
                buffers: after.buffers - before.0.buffers,
            },
        };
        Ok(encoder.finish())
    }

    /// Cheap: what the last frame of the renderer's own view recorded (passes, draws, pixels
    /// written, GPU objects created); `None` before the first frame.
    pub fn last_frame_stats(&self) -> Option<&FrameStats> {
        self.sized.as_ref().map(View::stats)
    }

    /// Cheap: every render pipeline built so far for frames (model variants, overlays).
    pub fn pipelines_built(&self) -> usize {
        self.pipelines.created + self.grid.built() + self.bones.built() + self.post.built()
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
            return Err(RenderError::NothingRendered.into());
        };
        let t = &sized.targets.output;
        image_of(
            t,
            readback::read_target(&self.ctx.device, &self.ctx.queue, t, 4)?,
        )
    }

    /// Costly: reads a view's output (sRGB RGBA8), after its frame was submitted.
    pub fn read_view_output(&self, view: &View) -> Result<image::RgbaImage> {
        let t = &view.targets.output;
        image_of(
            t,
            readback::read_target(&self.ctx.device, &self.ctx.queue, t, 4)?,
        )
    }

    /// Reads the last frame's HDR colour (premultiplied linear RGBA, after `_near`).
    pub fn read_hdr(&self) -> Result<Vec<[f32; 4]>> {
        let Some(sized) = &self.sized else {
            return Err(RenderError::NothingRendered.into());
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
            return Err(RenderError::NothingRendered.into());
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
            return Err(RenderError::NothingRendered.into());
        };
        self.post
            .write_uniforms(&self.ctx.queue, &PostUniforms::new(settings.background));
        let pipeline = self.post.prepare(
            &self.ctx.device,
            PostVariant::new(
                settings.background,
                settings.bloom,
                settings.post_processing,
                false,
            ),
        );
        let mut encoder = self.ctx.device.create_command_encoder(&Default::default());
        let mut recorder = Recorder::new(&mut encoder);
        if settings.bloom {
            self.bloom.encode(
                &mut recorder,
                &sized.bloom,
                &sized.targets.bloom,
                &sized.targets.bloom_scratch,
            );
        }
        PostPass::encode(
            &mut recorder,
            &pipeline,
            &sized.post,
            &sized.targets.output.view,
        );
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
            return Err(RenderError::NothingRendered.into());
        };
        let mut encoder = self.ctx.device.create_command_encoder(&Default::default());
        self.bloom.encode_threshold(
            &mut Recorder::new(&mut encoder),
            &sized.bloom,
            &sized.targets.bloom,
        );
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
            return Err(RenderError::PixelCount {
                got: hdr.len(),
                width,
                height,
            }
            .into());
        }
        let samples = self.sized.as_ref().map(|s| s.targets.samples).unwrap_or(1);
        self.ensure_targets(width, height, samples);
        // The post pass reads the current LUT (set_lut does not touch the views).
        if let Some(view) = self.sized.as_mut() {
            rebind_post(
                &self.post,
                &self.ctx.device,
                &self.lut,
                self.lut_generation,
                view,
            );
        }
        let Some(sized) = &self.sized else {
            return Err(RenderError::NothingRendered.into());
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

/// Costly when the LUT changed since `view`'s post bind group was made: binds the current one.
fn rebind_post(
    post: &PostPass,
    device: &wgpu::Device,
    lut: &GpuTexture,
    generation: u64,
    view: &mut View,
) {
    if view.lut_generation != generation {
        view.post = post.bind(
            device,
            &view.targets.hdr.view,
            &view.targets.bloom[5].view,
            &lut.view,
        );
        view.lut_generation = generation;
    }
}

/// The output target's bytes as an image; a wrong byte count is a readback error.
fn image_of(t: &super::targets::Target, bytes: Vec<u8>) -> Result<image::RgbaImage> {
    let got = bytes.len();
    image::RgbaImage::from_raw(t.width, t.height, bytes).ok_or_else(|| {
        RenderError::Readback {
            what: "output",
            got,
            want: (t.width * t.height * 4) as usize,
        }
        .into()
    })
}
