//! Vertex and index buffers and the per-mesh uniform block.
use super::material::attribute_bits;
use crate::anim::Binding;
use crate::scene::{Mesh, UvSet};
use glam::{Mat4, Vec4};

/// Interleaved vertex: every attribute the shaders can read. A mesh without an attribute gets
/// its neutral value, and the attribute bit tells the shader it is missing (yellow checkerboard).
///
/// The one part of the shader interface written by hand: the colour sets are packed as unorm
/// bytes (as the game stores them, 28 instead of 112 bytes a vertex), which WGSL's `vec4<f32>`
/// inputs cannot say, so wgsl_to_wgpu's generated layout would read them as floats.
/// `validate::bindings::check_vertex_layout` compares these locations and formats with the
/// model program's `VertexIn` (a test runs it on the built-in shaders, hot reload on yours).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub tangent: [f32; 4],
    /// map1, uvSet, uvSet1, uvSet2, bake1.
    pub uvs: [[f32; 2]; 5],
    /// colorSet1..7 as unorm bytes (the game stores them as bytes, material_facts.md 4.1).
    pub color_sets: [[u8; 4]; 7],
}

pub const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 15] = wgpu::vertex_attr_array![
    0 => Float32x3, 1 => Float32x3, 2 => Float32x4,
    3 => Float32x2, 4 => Float32x2, 5 => Float32x2, 6 => Float32x2, 7 => Float32x2,
    8 => Unorm8x4, 9 => Unorm8x4, 10 => Unorm8x4, 11 => Unorm8x4, 12 => Unorm8x4, 13 => Unorm8x4, 14 => Unorm8x4,
];

pub fn vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Vertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &VERTEX_ATTRIBUTES,
    }
}

/// Raw value of a missing colour set that scales to the neutral value (colorSet1/3: 0.5 × 2 = 1).
fn neutral_color_set(index: usize) -> [u8; 4] {
    match index {
        0 | 2 => [128; 4],
        _ => [0; 4],
    }
}

fn unorm8(v: Vec4) -> [u8; 4] {
    let c = |x: f32| (x.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    [c(v.x), c(v.y), c(v.z), c(v.w)]
}

/// Cheap (CPU only): interleaves the attributes and returns the attribute bit set.
pub fn interleave(mesh: &Mesh) -> (Vec<Vertex>, u32) {
    let mut bits = 0;
    for set in UvSet::ALL {
        if mesh.uv(set).is_some() {
            bits |= 1 << set as u32;
        }
    }
    for (i, c) in mesh.color_sets.iter().enumerate() {
        if c.is_some() {
            bits |= attribute_bits::COLOR_SET1 << i;
        }
    }
    let vertices = (0..mesh.positions.len())
        .map(|i| Vertex {
            position: mesh.positions[i].to_array(),
            normal: mesh
                .normals
                .as_ref()
                .map(|n| n[i].to_array())
                .unwrap_or([0.0, 0.0, 1.0]),
            tangent: mesh
                .tangents
                .as_ref()
                .map(|t| t[i].to_array())
                .unwrap_or([1.0, 0.0, 0.0, 1.0]),
            uvs: std::array::from_fn(|s| {
                mesh.uvs[s]
                    .as_ref()
                    .map(|u| u[i].to_array())
                    .unwrap_or([0.0; 2])
            }),
            color_sets: std::array::from_fn(|c| {
                mesh.color_sets[c]
                    .as_ref()
                    .map(|v| unorm8(v[i]))
                    .unwrap_or(neutral_color_set(c))
            }),
        })
        .collect();
    (vertices, bits)
}

pub use crate::shader_interface::mesh::MeshUniforms;

impl MeshUniforms {
    /// `light` is the mesh's light set's index in the frame's light array
    /// ([`crate::scene::LightSet::index`]).
    pub fn new(transform: Mat4, attributes: u32, light: u32) -> Self {
        MeshUniforms {
            model: transform.to_cols_array_2d(),
            normal_matrix: transform.inverse().transpose().to_cols_array_2d(),
            attributes: [attributes, light, 0, 0],
        }
    }
}

/// Cheap: the entries of the mesh bind group layout (group 1 of the model program, generated).
pub fn bind_group_layout_entries() -> &'static [wgpu::BindGroupLayoutEntry] {
    crate::shader_interface::layouts::MODEL.group(1)
}

/// Costly (needs a `Device`).
pub fn bind_group_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    crate::shader_interface::layouts::MODEL.bind_group_layout(device, 1)
}

pub struct GpuMesh {
    pub name: String,
    pub vertex_buffer: wgpu::Buffer,
    pub index_buffer: wgpu::Buffer,
    pub index_count: u32,
    pub bind_group: wgpu::BindGroup,
    /// Index into the renderer's materials; `None` = not drawn.
    pub material: Option<usize>,
    /// World-space bounding-box centre, for back-to-front sorting (follows the pose).
    pub center: glam::Vec3,
    /// World bounds in the pose shown (the bind pose until [`Renderer::set_pose`]); `None`
    /// without vertices.
    ///
    /// [`Renderer::set_pose`]: crate::render::Renderer::set_pose
    pub world_bounds: Option<(glam::Vec3, glam::Vec3)>,
    /// What the posed bounds are computed from; `None` for a mesh no bone moves.
    pub pose_bounds: Option<crate::anim::bounds::PoseBounds>,
    /// The mesh transform the mesh was uploaded with (a skinned mesh keeps it in every pose).
    pub transform: Mat4,
    /// Drawn into the shadow map ([`Mesh::cast_shadow`]).
    pub cast_shadow: bool,
    /// Drawn this frame: [`Mesh::visible`] until an animation's visibility track says otherwise
    /// (cheap to change: the draw lists read it on the CPU).
    pub visible: bool,
    /// [`Mesh::visible`], what the mesh returns to without a visibility track.
    pub rest_visible: bool,
    /// The bone a rigid mesh follows: a pose rewrites its block with the bone's world matrix.
    pub rigid_bone: Option<usize>,
    /// The mesh's attribute bits (the block's `attributes.x`), for rewriting the block.
    pub attributes: u32,
    /// Its light set ([`Mesh::light_set`]; the block's `attributes.y` holds its index).
    pub light_set: crate::scene::LightSet,
    /// The mesh block (`MeshUniforms`): model and normal matrices, attribute bits.
    pub uniforms: wgpu::Buffer,
}

impl GpuMesh {
    /// Costly (needs a `Device`): creates the buffers and bind group.
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        mesh: &Mesh,
        material: Option<usize>,
    ) -> Self {
        let (vertices, bits) = interleave(mesh);
        Self::from_vertices(device, layout, mesh, &vertices, bits, material)
    }

    /// Costly: as [`GpuMesh::new`] from `mesh`'s vertices already interleaved ([`interleave`]),
    /// for a caller that needs them too (the skinning pass's bind-pose copy).
    pub fn from_vertices(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        mesh: &Mesh,
        vertices: &[Vertex],
        bits: u32,
        material: Option<usize>,
    ) -> Self {
        let vertex_buffer = crate::gpu::counters::buffer_init(
            device,
            &wgpu::util::BufferInitDescriptor {
                label: Some(&mesh.name),
                contents: bytemuck::cast_slice(vertices),
                // The skinning pass writes a skinned mesh's vertices in place (COPY_SRC: tests
                // read them back against the CPU twin).
                usage: if matches!(mesh.binding, Binding::Skinned(_)) {
                    wgpu::BufferUsages::VERTEX
                        | wgpu::BufferUsages::STORAGE
                        | wgpu::BufferUsages::COPY_SRC
                } else {
                    wgpu::BufferUsages::VERTEX
                },
            },
        );
        let index_buffer = crate::gpu::counters::buffer_init(
            device,
            &wgpu::util::BufferInitDescriptor {
                label: Some(&mesh.name),
                contents: bytemuck::cast_slice(&mesh.indices),
                usage: wgpu::BufferUsages::INDEX,
            },
        );
        let uniforms = crate::gpu::counters::buffer_init(
            device,
            &wgpu::util::BufferInitDescriptor {
                label: Some("mesh uniforms"),
                contents: bytemuck::bytes_of(&MeshUniforms::new(
                    mesh.transform,
                    bits,
                    mesh.light_set.index(),
                )),
                // COPY_DST: a pose moves a rigid mesh by rewriting its block.
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            },
        );
        let bind_group = crate::gpu::counters::bind_group(
            device,
            &wgpu::BindGroupDescriptor {
                label: Some("mesh"),
                layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                }],
            },
        );
        let world_bounds = mesh.world_bounds();
        let center = world_bounds
            .map(|(lo, hi)| (lo + hi) * 0.5)
            .unwrap_or_default();
        GpuMesh {
            name: mesh.name.clone(),
            vertex_buffer,
            index_buffer,
            index_count: mesh.indices.len() as u32,
            bind_group,
            material,
            center,
            world_bounds,
            pose_bounds: crate::anim::bounds::PoseBounds::new(&mesh.positions, &mesh.binding),
            transform: mesh.transform,
            cast_shadow: mesh.cast_shadow,
            visible: mesh.visible,
            rest_visible: mesh.visible,
            rigid_bone: match mesh.binding {
                Binding::Rigid { bone } => Some(bone),
                _ => None,
            },
            attributes: bits,
            light_set: mesh.light_set,
            uniforms,
        }
    }

    /// Cheap (only a `Queue`): rewrites the mesh block (one 144-byte write) with object-to-world
    /// matrix `transform`, keeping the attribute bits.
    pub fn write_transform(&self, queue: &wgpu::Queue, transform: Mat4) {
        let block = MeshUniforms::new(transform, self.attributes, self.light_set.index());
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&block));
    }

    /// Cheap (only a `Queue`: one 16-byte write): lights the mesh with light set `set`.
    pub fn write_light_set(&mut self, queue: &wgpu::Queue, set: crate::scene::LightSet) {
        self.light_set = set;
        let words = [self.attributes, set.index(), 0, 0];
        let offset = std::mem::offset_of!(MeshUniforms, attributes) as u64;
        queue.write_buffer(&self.uniforms, offset, bytemuck::cast_slice(&words));
    }
}
