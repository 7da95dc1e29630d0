// The per-mesh block (group 1 of the model program; the shadow pass binds the same bind group).
#define_import_path smush::mesh

struct MeshUniforms {
    model: mat4x4<f32>,
    // Inverse transpose of the model matrix (for normals and tangents).
    normal_matrix: mat4x4<f32>,
    // x = bit set of the attributes the mesh has (ATTR_*), y = its light's index in the scene's
    // light array (0 = LightChr, 1 + i = LightStg i; see frame.wgsl DirectionalLight).
    attributes: vec4<u32>,
};

// Bits of MeshUniforms.attributes.x and MaterialUniforms.flags.z.
const ATTR_MAP1: u32 = 1u;
const ATTR_UV_SET: u32 = 2u;
const ATTR_UV_SET1: u32 = 4u;
const ATTR_UV_SET2: u32 = 8u;
const ATTR_BAKE1: u32 = 16u;
const ATTR_COLOR_SET1: u32 = 32u;

