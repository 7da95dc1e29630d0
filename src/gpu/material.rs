//! One uniform block and one bind group per material.
//!
//! Editing a CustomVector/Float/Boolean is one `queue.write_buffer` of 16 or 4 bytes
//! ([`GpuMaterial::write_vector`] and friends, cheap: only a `Queue`). Texture or sampler changes
//! rebuild that material's bind group ([`GpuMaterial::new`], costly: needs a `Device`).
pub use crate::scene::params::{boolean_default, float_default, vector_default};
use crate::scene::params::{cf, cv, TextureSlot, BOOLEAN_COUNT, FLOAT_COUNT, VECTOR_COUNT};
use crate::scene::Material;
use crate::shader_db::{ParamKind, Program, ShaderDatabase};
use glam::Vec4;

/// The slots the material bind group holds, in binding order (bindings 1.. for textures,
/// then one sampler each).
pub const BOUND_SLOTS: [TextureSlot; 16] = [
    TextureSlot::Col,
    TextureSlot::Col2,
    TextureSlot::IrradianceCube,
    TextureSlot::BakedAo,
    TextureSlot::Nor,
    TextureSlot::Emi,
    TextureSlot::Prm,
    TextureSlot::SpecularCube,
    TextureSlot::DiffuseCube,
    TextureSlot::BakeLit,
    TextureSlot::Diffuse,
    TextureSlot::Diffuse2,
    TextureSlot::Diffuse3,
    TextureSlot::ProjectionLight,
    TextureSlot::Emi2,
    TextureSlot::InkNor,
];

/// Vertex attribute bits shared by the mesh block and the program's requirements (`ATTR_*`
/// in shaders/mesh.wgsl, generated).
pub mod attribute_bits {
    use crate::shader_interface::mesh as wgsl;
    pub const MAP1: u32 = wgsl::ATTR_MAP1;
    pub const UV_SET: u32 = wgsl::ATTR_UV_SET;
    pub const UV_SET1: u32 = wgsl::ATTR_UV_SET1;
    pub const UV_SET2: u32 = wgsl::ATTR_UV_SET2;
    pub const BAKE1: u32 = wgsl::ATTR_BAKE1;
    /// colorSet1..7 = bits 5..11.
    pub const COLOR_SET1: u32 = wgsl::ATTR_COLOR_SET1;

    pub fn from_name(name: &str) -> Option<u32> {
        Some(match name {
            "map1" => MAP1,
            "uvSet" => UV_SET,
            "uvSet1" => UV_SET1,
            "uvSet2" => UV_SET2,
            "bake1" => BAKE1,
            _ => {
                let n: u32 = name.strip_prefix("colorSet")?.parse().ok()?;
                if !(1..=7).contains(&n) {
                    return None;
                }
                COLOR_SET1 << (n - 1)
            }
        })
    }
}

/// The parameter block (shaders/material.wgsl, generated): every CustomVector0–63,
/// CustomFloat0–19 and CustomBoolean0–19, program flags, channels read and `info` (x = program
/// complexity; y = the viewer's hover highlight, see [`GpuMaterial::write_highlight`]).
pub use crate::shader_interface::material::MaterialUniforms;

const FLOAT_OFFSET: u64 = (VECTOR_COUNT * 16) as u64;
const BOOLEAN_OFFSET: u64 = FLOAT_OFFSET + (FLOAT_COUNT * 4) as u64;
/// `info.y`.
const HIGHLIGHT_OFFSET: u64 = std::mem::offset_of!(MaterialUniforms, info) as u64 + 4;
/// `lod_bias[0].x`: SamplerN's LOD bias is 4 bytes at `+ 4·N`.
const LOD_BIAS_OFFSET: u64 = std::mem::offset_of!(MaterialUniforms, lod_bias) as u64;

/// SamplerN's LOD bias as the shader adds it (0 without a sampler).
pub fn lod_bias(m: &Material, slot: usize) -> f32 {
    m.samplers[slot].as_ref().map_or(0.0, |s| s.lod_bias)
}

/// The value the shader sees: the material's, else zero when the program requires it
/// (the game reads zero), else the no-effect default. An unknown program reads what the material has.
pub fn effective_vector(m: &Material, program: Option<&Program>, i: usize) -> Vec4 {
    effective_vector_of(m.vectors[i], program, i)
}

/// [`effective_vector`] for the value `value` of CustomVector`i` (an animation's, or none).
pub fn effective_vector_of(value: Option<Vec4>, program: Option<&Program>, i: usize) -> Vec4 {
    let default = vector_default(i);
    match (value, program.map(|p| p.reads(ParamKind::Vector, i))) {
        (Some(v), None) => v,
        // Components the program never reads keep their no-effect default.
        (value, Some(Some(channels))) => {
            let v = value.unwrap_or(Vec4::ZERO);
            Vec4::from_array(std::array::from_fn(|c| {
                if channels & (1 << c) != 0 {
                    v[c]
                } else {
                    default[c]
                }
            }))
        }
        _ => default,
    }
}

pub fn effective_float(m: &Material, program: Option<&Program>, i: usize) -> f32 {
    effective_float_of(m.floats[i], program, i)
}

/// [`effective_float`] for the value `value` of CustomFloat`i`.
pub fn effective_float_of(value: Option<f32>, program: Option<&Program>, i: usize) -> f32 {
    match (value, program) {
        (Some(v), Some(p)) if p.reads_float(i) => v,
        (Some(v), None) => v,
        (_, Some(p)) if p.reads_float(i) => 0.0,
        _ => float_default(i),
    }
}

pub fn effective_boolean(m: &Material, program: Option<&Program>, i: usize) -> bool {
    effective_boolean_of(m.booleans[i], program, i)
}

/// [`effective_boolean`] for the value `value` of CustomBoolean`i`.
pub fn effective_boolean_of(value: Option<bool>, program: Option<&Program>, i: usize) -> bool {
    match (value, program) {
        (Some(v), Some(p)) if p.reads_boolean(i) => v,
        (Some(v), None) => v,
        (_, Some(p)) if p.reads_boolean(i) => false,
        _ => boolean_default(i),
    }
}

/// The textures `program` reads, bit N = TextureN; none for a program not in the table (it
/// draws the checkerboard).
pub fn textures_read(program: Option<&Program>) -> u32 {
    match program {
        Some(p) => p
            .params
            .iter()
            .filter(|q| q.kind == ParamKind::Texture)
            .fold(0, |m, q| m | (1 << q.index as u32)),
        None => 0,
    }
}

fn flags_for(program: Option<&Program>, spec_cube_mips: u32) -> ([u32; 4], [u32; 4]) {
    use crate::shader_interface::material::*;
    let Some(p) = program else {
        return ([PROGRAM_UNKNOWN, 0, 0, spec_cube_mips], [0; 4]);
    };
    let mut f = 0;
    for (on, bit) in [
        (p.discard, PROGRAM_DISCARD),
        (p.premultiplied, PROGRAM_PREMULTIPLIED),
        (p.receives_shadow, PROGRAM_RECEIVES_SHADOW),
        (p.sh, PROGRAM_SH),
        (p.lighting, PROGRAM_LIGHTING),
        (p.anisotropic_rotation, PROGRAM_ANISOTROPIC_ROTATION),
        (p.reads_vector(cv::SKIN_PARAMS), PROGRAM_SKIN),
        (p.reads_float(cf::ANISOTROPY), PROGRAM_ANISOTROPIC),
        (p.reads_vector(cv::UV_TRANSFORM_MAP1), PROGRAM_UV_TRANSFORM),
        (p.reads_vector(cv::CONSTANT_PRM), PROGRAM_CONSTANT_PRM),
        (p.reads_vector(cv::RIM_COLOR), PROGRAM_RIM),
        (p.reads_vector(cv::ALPHA_FLOOR), PROGRAM_ALPHA_FLOOR),
        (p.reads_float(19), PROGRAM_ANGLE_FADE),
        (p.reads_boolean(2), PROGRAM_ALPHA_OVERRIDE),
        (p.reads_vector(34), PROGRAM_DUAL_NORMAL),
        (p.reads_vector(18), PROGRAM_SPRITE_SHEET),
        (p.reads_vector(31), PROGRAM_UV_TRANSFORM2),
        (p.reads_vector(32), PROGRAM_UV_TRANSFORM3),
        (p.unlit(), PROGRAM_UNLIT),
    ] {
        if on {
            f |= bit;
        }
    }
    let mut channels = [0u32; 4];
    for q in p.params.iter().filter(|q| q.kind == ParamKind::Texture) {
        let slot = q.index as u32;
        let bits = (q.channels & 15) as u32;
        match slot {
            0..=7 => channels[0] |= bits << (slot * 4),
            8..=15 => channels[1] |= bits << ((slot - 8) * 4),
            _ => channels[2] |= bits,
        }
    }
    channels[3] = p.reads(ParamKind::Vector, cv::CONSTANT_PRM).unwrap_or(0) as u32;
    // ink_color_set is generated by the game at run time, not a mesh attribute (material_facts.md 4.2).
    let attrs = p
        .attributes
        .iter()
        .filter_map(|(a, _)| attribute_bits::from_name(a))
        .fold(0, |m, b| m | b);
    ([f, textures_read(program), attrs, spec_cube_mips], channels)
}

/// `info.y`: the tint's strength in the shader.
fn highlight_value(on: bool) -> f32 {
    if on {
        1.0
    } else {
        0.0
    }
}

impl MaterialUniforms {
    /// The viewer's hover tint (`info.y`), off in a new block.
    pub fn set_highlight(&mut self, on: bool) {
        self.info[1] = highlight_value(on);
    }

    /// Cheap (CPU only): the whole block for a material.
    pub fn new(m: &Material, spec_cube_mips: u32) -> Self {
        let program = ShaderDatabase::get().program(&m.shader.program);
        let mut u: MaterialUniforms = bytemuck::Zeroable::zeroed();
        for i in 0..VECTOR_COUNT {
            u.custom_vector[i] = effective_vector(m, program, i).to_array();
        }
        for i in 0..FLOAT_COUNT {
            u.custom_float[i / 4][i % 4] = effective_float(m, program, i);
        }
        for i in 0..BOOLEAN_COUNT {
            u.custom_boolean[i / 4][i % 4] = effective_boolean(m, program, i) as u32;
        }
        for i in 0..m.samplers.len().min(u.lod_bias.len() * 4) {
            u.lod_bias[i / 4][i % 4] = lod_bias(m, i);
        }
        (u.flags, u.channels) = flags_for(program, spec_cube_mips);
        u.info[0] = program.map(|p| p.complexity).unwrap_or(0.0);
        u
    }
}

/// Cheap: the entries of the material bind group layout (group 2 of the model program,
/// generated from shaders/model_bindings.wgsl): the block, then Texture0–14 and Texture16 in
/// [`BOUND_SLOTS`] order, then one sampler each.
pub fn bind_group_layout_entries() -> &'static [wgpu::BindGroupLayoutEntry] {
    crate::shader_interface::layouts::MODEL.group(2)
}

/// Costly (needs a `Device`): the material bind group layout.
pub fn bind_group_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    crate::shader_interface::layouts::MODEL.bind_group_layout(device, 2)
}

pub struct GpuMaterial {
    pub buffer: wgpu::Buffer,
    pub bind_group: wgpu::BindGroup,
    /// Texture warnings found while binding (missing names, wrong dimension).
    pub warnings: Vec<String>,
}

impl GpuMaterial {
    /// Costly (needs a `Device`): buffer + bind group.
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        uniforms: &MaterialUniforms,
        views: &[&wgpu::TextureView; BOUND_SLOTS.len()],
        samplers: &[&wgpu::Sampler; BOUND_SLOTS.len()],
        warnings: Vec<String>,
    ) -> Self {
        let buffer = crate::gpu::counters::buffer_init(
            device,
            &wgpu::util::BufferInitDescriptor {
                label: Some("material uniforms"),
                contents: bytemuck::bytes_of(uniforms),
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            },
        );
        let bind_group = Self::bind(device, layout, &buffer, views, samplers);
        GpuMaterial {
            buffer,
            bind_group,
            warnings,
        }
    }

    /// Costly (needs a `Device`): a new bind group over the same uniform buffer, after a
    /// texture or sampler edit of this material. No buffer is created.
    pub fn rebind(
        &mut self,
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        views: &[&wgpu::TextureView; BOUND_SLOTS.len()],
        samplers: &[&wgpu::Sampler; BOUND_SLOTS.len()],
    ) {
        self.bind_group = Self::bind(device, layout, &self.buffer, views, samplers);
    }

    fn bind(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        buffer: &wgpu::Buffer,
        views: &[&wgpu::TextureView; BOUND_SLOTS.len()],
        samplers: &[&wgpu::Sampler; BOUND_SLOTS.len()],
    ) -> wgpu::BindGroup {
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: buffer.as_entire_binding(),
        }];
        for (i, v) in views.iter().enumerate() {
            entries.push(wgpu::BindGroupEntry {
                binding: 1 + i as u32,
                resource: wgpu::BindingResource::TextureView(v),
            });
        }
        for (i, s) in samplers.iter().enumerate() {
            entries.push(wgpu::BindGroupEntry {
                binding: 1 + (BOUND_SLOTS.len() + i) as u32,
                resource: wgpu::BindingResource::Sampler(s),
            });
        }
        crate::gpu::counters::bind_group(
            device,
            &wgpu::BindGroupDescriptor {
                label: Some("material"),
                layout,
                entries: &entries,
            },
        )
    }

    /// Cheap (only a `Queue`): writes CustomVector`index` (16 bytes).
    pub fn write_vector(&self, queue: &wgpu::Queue, index: usize, value: Vec4) {
        queue.write_buffer(
            &self.buffer,
            (index * 16) as u64,
            bytemuck::bytes_of(&value.to_array()),
        );
    }

    /// Cheap (only a `Queue`): writes CustomFloat`index` (4 bytes).
    pub fn write_float(&self, queue: &wgpu::Queue, index: usize, value: f32) {
        queue.write_buffer(
            &self.buffer,
            FLOAT_OFFSET + (index * 4) as u64,
            bytemuck::bytes_of(&value),
        );
    }

    /// Cheap (only a `Queue`): writes CustomBoolean`index` (4 bytes).
    pub fn write_boolean(&self, queue: &wgpu::Queue, index: usize, value: bool) {
        queue.write_buffer(
            &self.buffer,
            BOOLEAN_OFFSET + (index * 4) as u64,
            bytemuck::bytes_of(&(value as u32)),
        );
    }

    /// Cheap (only a `Queue`): writes SamplerN's LOD bias (4 bytes).
    pub fn write_lod_bias(&self, queue: &wgpu::Queue, slot: usize, value: f32) {
        queue.write_buffer(
            &self.buffer,
            LOD_BIAS_OFFSET + (slot * 4) as u64,
            bytemuck::bytes_of(&value),
        );
    }

    /// Cheap (only a `Queue`): turns the viewer's hover tint of this material on or off
    /// (4 bytes, `info.y`).
    pub fn write_highlight(&self, queue: &wgpu::Queue, on: bool) {
        queue.write_buffer(
            &self.buffer,
            HIGHLIGHT_OFFSET,
            bytemuck::bytes_of(&highlight_value(on)),
        );
    }

    /// Cheap (only a `Queue`): rewrites the whole block (after a shader label change).
    pub fn write_all(&self, queue: &wgpu::Queue, uniforms: &MaterialUniforms) {
        queue.write_buffer(&self.buffer, 0, bytemuck::bytes_of(uniforms));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pipeline's `TEXTURES_READ` constant must cover every texture the material block
    /// says the program reads, or the specialised shader would drop a sample the game takes.
    #[test]
    fn the_pipeline_texture_mask_is_the_programs_runtime_mask() {
        let db = ShaderDatabase::get();
        let checked = std::cell::Cell::new(0);
        let _ = db.find(|p| {
            let (flags, _) = flags_for(Some(p), 1);
            assert_eq!(textures_read(Some(p)), flags[1], "{}", p.name);
            for i in 0..crate::scene::params::TEXTURE_COUNT {
                assert_eq!(textures_read(Some(p)) & (1 << i) != 0, p.reads_texture(i));
            }
            checked.set(checked.get() + 1);
            false
        });
        assert_eq!(checked.get(), db.len());
        assert_eq!(textures_read(None), 0, "the checkerboard samples nothing");
    }
}
