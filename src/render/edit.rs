//! Live material edits: each change costs what it changes (design contract "An edit costs
//! what it changes").
//!
//! - CustomVector/Float/Boolean: one `queue.write_buffer` of 16 or 4 bytes (cheap, only a `Queue`).
//! - Texture or sampler: that material's bind group is rebuilt over its existing uniform buffer
//!   (costly: one `create_bind_group`; textures and samplers come from caches).
//! - Sampler LOD bias alone: one 4-byte `queue.write_buffer` (the shader applies the bias; wgpu
//!   samplers have none).
//! - Blend, rasterizer or render pass: another pipeline key; the pipeline is taken from the
//!   cache or built once on the next frame (costly the first time a key is seen).
//! - Shader label: the whole uniform block is rewritten (one queue write of the block).
use super::view_builder::{GpuScene, Renderer};
use crate::gpu::material::{
    effective_boolean, effective_float, effective_vector, lod_bias, MaterialUniforms, BOUND_SLOTS,
};
use crate::scene::material::{default_sampler, SamplerData};
use crate::scene::params::TextureSlot;
use crate::scene::Material;
use crate::shader_db::ShaderDatabase;

/// What an edit did on the GPU, for tests and the status bar.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EditCost {
    /// Queue writes into the material's uniform block.
    pub queue_writes: usize,
    /// Whether the material's bind group was rebuilt.
    pub rebound: bool,
    /// Whether the material now uses another pipeline key.
    pub pipeline_changed: bool,
}

/// Whether two samplers make the same wgpu sampler and differ at most in LOD bias (which the
/// material block carries, not the sampler).
fn same_but_lod_bias(a: Option<&SamplerData>, b: Option<&SamplerData>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => {
            let mut a = a.clone();
            a.lod_bias = b.lod_bias;
            a == *b
        }
        (a, b) => a == b,
    }
}

impl Renderer {
    /// Cheap (only a `Queue`): one CustomFloat edit of material `index` (4 bytes written).
    pub fn write_float(&self, scene: &GpuScene, index: usize, material: &Material, i: usize) {
        let program = ShaderDatabase::get().program(&material.shader.program);
        if let Some(m) = scene.materials.get(index) {
            m.write_float(&self.ctx.queue, i, effective_float(material, program, i));
        }
    }

    /// Cheap (only a `Queue`): one CustomBoolean edit of material `index` (4 bytes written).
    pub fn write_boolean(&self, scene: &GpuScene, index: usize, material: &Material, i: usize) {
        let program = ShaderDatabase::get().program(&material.shader.program);
        if let Some(m) = scene.materials.get(index) {
            m.write_boolean(&self.ctx.queue, i, effective_boolean(material, program, i));
        }
    }

    /// Cheap (only a `Queue`): tints the meshes of material `index` (or none) in the next
    /// frames, for the viewer's hover highlight. At most two 4-byte writes (old off, new on).
    pub fn set_highlight(&self, scene: &mut GpuScene, index: Option<usize>) {
        let index = index.filter(|&i| i < scene.materials.len());
        if scene.highlighted == index {
            return;
        }
        if let Some(m) = scene.highlighted.and_then(|i| scene.materials.get(i)) {
            m.write_highlight(&self.ctx.queue, false);
        }
        if let Some(m) = index.and_then(|i| scene.materials.get(i)) {
            m.write_highlight(&self.ctx.queue, true);
        }
        scene.highlighted = index;
    }

    /// Brings material `index` on the GPU from `old` to `new` with the cheapest updates that
    /// express the difference (see the module docs). Cheap for parameter-only edits.
    pub fn apply_material_edit(
        &mut self,
        scene: &mut GpuScene,
        index: usize,
        old: &Material,
        new: &Material,
    ) -> EditCost {
        let mut cost = EditCost::default();
        if index >= scene.materials.len() || old == new {
            return cost;
        }
        let bindings_changed = old.textures != new.textures
            || old
                .samplers
                .iter()
                .zip(&new.samplers)
                .any(|(a, b)| !same_but_lod_bias(a.as_ref(), b.as_ref()));
        let mut spec_mips = None;
        if bindings_changed {
            spec_mips = Some(self.rebind_material(scene, index, new));
            cost.rebound = true;
        }
        if old.shader.program != new.shader.program || bindings_changed {
            // The program decides every effective value and the flags; the spec cube's mip
            // count lives in the flags too. One write of the whole block.
            let mips = match spec_mips {
                Some(m) => m,
                None => self.spec_cube_mips(scene, new),
            };
            let mut block = MaterialUniforms::new(new, mips);
            // The viewer's hover tint is GPU-side state, not the material's: keep it.
            block.set_highlight(scene.highlighted == Some(index));
            scene.materials[index].write_all(&self.ctx.queue, &block);
            cost.queue_writes += 1;
        } else {
            let program = ShaderDatabase::get().program(&new.shader.program);
            let gpu = &scene.materials[index];
            let queue = &self.ctx.queue;
            for i in 0..new.samplers.len() {
                if lod_bias(old, i) != lod_bias(new, i) {
                    gpu.write_lod_bias(queue, i, lod_bias(new, i));
                    cost.queue_writes += 1;
                }
            }
            for i in 0..new.vectors.len() {
                if old.vectors[i] != new.vectors[i] {
                    gpu.write_vector(queue, i, effective_vector(new, program, i));
                    cost.queue_writes += 1;
                }
            }
            for i in 0..new.floats.len() {
                if old.floats[i] != new.floats[i] {
                    gpu.write_float(queue, i, effective_float(new, program, i));
                    cost.queue_writes += 1;
                }
            }
            for i in 0..new.booleans.len() {
                if old.booleans[i] != new.booleans[i] {
                    gpu.write_boolean(queue, i, effective_boolean(new, program, i));
                    cost.queue_writes += 1;
                }
            }
        }
        let state_now = self.pipelines.key_for(new, scene.sample_count);
        if let Some(state) = scene.material_state.get_mut(index) {
            if *state != state_now {
                *state = state_now;
                cost.pipeline_changed = true;
            }
        }
        cost
    }

    /// Costly (one bind group): re-resolves the material's textures and samplers. Returns the
    /// specular cube's mip count for the uniform flags.
    fn rebind_material(&mut self, scene: &mut GpuScene, index: usize, m: &Material) -> u32 {
        let device = &self.ctx.device;
        let queue = &self.ctx.queue;
        let mut views = Vec::new();
        let mut samplers = Vec::new();
        let mut warnings = Vec::new();
        let mut spec_mips = 1;
        for slot in BOUND_SLOTS {
            let (tex, warning) = self.defaults.resolve(
                device,
                queue,
                &scene.textures,
                m.textures[slot.index()].as_deref(),
                slot,
            );
            warnings.extend(warning);
            if slot == TextureSlot::SpecularCube {
                spec_mips = tex.mip_count;
            }
            views.push(tex);
            let data = m.samplers[slot.index()]
                .clone()
                .unwrap_or_else(|| default_sampler(slot.is_cube()));
            samplers.push(self.samplers.get(device, &data));
        }
        let view_refs: [&wgpu::TextureView; BOUND_SLOTS.len()] =
            std::array::from_fn(|i| &views[i].view);
        let sampler_refs: [&wgpu::Sampler; BOUND_SLOTS.len()] =
            std::array::from_fn(|i| samplers[i].as_ref());
        let gpu = &mut scene.materials[index];
        gpu.rebind(device, &self.material_layout, &view_refs, &sampler_refs);
        gpu.warnings = warnings;
        spec_mips
    }

    fn spec_cube_mips(&mut self, scene: &GpuScene, m: &Material) -> u32 {
        let slot = TextureSlot::SpecularCube;
        let (tex, _) = self.defaults.resolve(
            &self.ctx.device,
            &self.ctx.queue,
            &scene.textures,
            m.textures[slot.index()].as_deref(),
            slot,
        );
        tex.mip_count
    }

    /// Cheap: the final image of the last frame for a window to show without a copy: the
    /// `Rgba8UnormSrgb` output viewed as `Rgba8Unorm` (egui shows gamma-encoded textures).
    /// A new view after a resize or LUT change; `None` before the first frame.
    pub fn output_view(&self) -> Option<&wgpu::TextureView> {
        self.sized.as_ref().map(|s| &s.targets.output_display)
    }

    /// Cheap: the size of the last frame's output.
    pub fn output_size(&self) -> Option<(u32, u32)> {
        self.sized
            .as_ref()
            .map(|s| (s.targets.output.width, s.targets.output.height))
    }
}
