// Model pass: uniform blocks and bindings (groups ordered by how often they change:
// 0 frame, 1 mesh, 2 material).

struct FrameUniforms {
    view_projection: mat4x4<f32>,
    // xyz = camera position, w = elapsed seconds (UV scrolling, sprite sheets).
    eye: vec4<f32>,
    // xyz = direction toward the light.
    light_direction: vec4<f32>,
    // rgb = light colour × intensity.
    light_color: vec4<f32>,
    // Ambient spherical harmonics per channel: amb_c = dot(vec4(N, 1), sh_c) (material_facts.md 6.2).
    sh_red: vec4<f32>,
    sh_green: vec4<f32>,
    sh_blue: vec4<f32>,
    // x = render flags (RENDER_*), y = debug mode (DEBUG_*), z = transition kind (TRANSITION_*),
    // w = channel mask (bit 0 = R .. bit 3 = A; 15 = all).
    flags: vec4<u32>,
    // x = transition threshold 0..1.
    params: vec4<f32>,
};

struct MeshUniforms {
    model: mat4x4<f32>,
    // Inverse transpose of the model matrix (for normals and tangents).
    normal_matrix: mat4x4<f32>,
    // x = bit set of the attributes the mesh has (ATTR_*).
    attributes: vec4<u32>,
};

// One block per material, holding every parameter (CustomVector0–63, CustomFloat0–19,
// CustomBoolean0–19). Values are the effective ones: the material's value, zero when the program
// requires it and the material lacks it, the no-effect default when the program never reads it
// (per component for vectors).
struct MaterialUniforms {
    custom_vector: array<vec4<f32>, 64>,
    custom_float: array<vec4<f32>, 5>,
    custom_boolean: array<vec4<u32>, 5>,
    // x = program flags (PROGRAM_*), y = textures the program reads (bit N = TextureN),
    // z = attributes the program requires (ATTR_*), w = specular cube mip count.
    flags: vec4<u32>,
    // Channels the program reads, 4 bits per texture slot: x = Texture0–7, y = Texture8–15,
    // z = Texture16; w = CustomVector47 components (constant PRM).
    channels: vec4<u32>,
    // x = program complexity 0..1 (shader complexity debug mode); y = the viewer's hover
    // highlight, 0 or 1 (never set by `render`).
    info: vec4<f32>,
};

const PROGRAM_DISCARD: u32 = 1u;
const PROGRAM_PREMULTIPLIED: u32 = 2u;
const PROGRAM_RECEIVES_SHADOW: u32 = 4u;
const PROGRAM_SH: u32 = 8u;
const PROGRAM_LIGHTING: u32 = 16u;
const PROGRAM_ANISOTROPIC_ROTATION: u32 = 32u;
const PROGRAM_UNKNOWN: u32 = 64u;
const PROGRAM_SKIN: u32 = 128u;
const PROGRAM_ANISOTROPIC: u32 = 256u;
const PROGRAM_UV_TRANSFORM: u32 = 512u;
const PROGRAM_CONSTANT_PRM: u32 = 1024u;
const PROGRAM_RIM: u32 = 2048u;
const PROGRAM_ALPHA_FLOOR: u32 = 4096u;
const PROGRAM_ANGLE_FADE: u32 = 8192u;
const PROGRAM_ALPHA_OVERRIDE: u32 = 16384u;
const PROGRAM_DUAL_NORMAL: u32 = 32768u;
const PROGRAM_SPRITE_SHEET: u32 = 65536u;
const PROGRAM_UV_TRANSFORM2: u32 = 131072u;
const PROGRAM_UV_TRANSFORM3: u32 = 262144u;

const ATTR_MAP1: u32 = 1u;
const ATTR_UV_SET: u32 = 2u;
const ATTR_UV_SET1: u32 = 4u;
const ATTR_UV_SET2: u32 = 8u;
const ATTR_BAKE1: u32 = 16u;
const ATTR_COLOR_SET1: u32 = 32u;

const RENDER_DIFFUSE: u32 = 1u;
const RENDER_SPECULAR: u32 = 2u;
const RENDER_EMISSION: u32 = 4u;
const RENDER_RIM: u32 = 8u;
const RENDER_VERTEX_COLOR: u32 = 16u;
const RENDER_VERTEX_COLOR_SCALE: u32 = 32u;
const RENDER_SHADOWS: u32 = 64u;

@group(0) @binding(0) var<storage, read> frame: FrameUniforms;
@group(1) @binding(0) var<storage, read> mesh: MeshUniforms;
@group(2) @binding(0) var<storage, read> material: MaterialUniforms;
@group(2) @binding(1) var texture0: texture_2d<f32>;
@group(2) @binding(2) var texture1: texture_2d<f32>;
@group(2) @binding(3) var texture2: texture_cube<f32>;
@group(2) @binding(4) var texture3: texture_2d<f32>;
@group(2) @binding(5) var texture4: texture_2d<f32>;
@group(2) @binding(6) var texture5: texture_2d<f32>;
@group(2) @binding(7) var texture6: texture_2d<f32>;
@group(2) @binding(8) var texture7: texture_cube<f32>;
@group(2) @binding(9) var texture8: texture_cube<f32>;
@group(2) @binding(10) var texture9: texture_2d<f32>;
@group(2) @binding(11) var texture10: texture_2d<f32>;
@group(2) @binding(12) var texture11: texture_2d<f32>;
@group(2) @binding(13) var texture12: texture_2d<f32>;
@group(2) @binding(14) var texture13: texture_2d<f32>;
@group(2) @binding(15) var texture14: texture_2d<f32>;
@group(2) @binding(16) var texture16: texture_2d<f32>;
@group(2) @binding(17) var sampler0: sampler;
@group(2) @binding(18) var sampler1: sampler;
@group(2) @binding(19) var sampler2: sampler;
@group(2) @binding(20) var sampler3: sampler;
@group(2) @binding(21) var sampler4: sampler;
@group(2) @binding(22) var sampler5: sampler;
@group(2) @binding(23) var sampler6: sampler;
@group(2) @binding(24) var sampler7: sampler;
@group(2) @binding(25) var sampler8: sampler;
@group(2) @binding(26) var sampler9: sampler;
@group(2) @binding(27) var sampler10: sampler;
@group(2) @binding(28) var sampler11: sampler;
@group(2) @binding(29) var sampler12: sampler;
@group(2) @binding(30) var sampler13: sampler;
@group(2) @binding(31) var sampler14: sampler;
@group(2) @binding(32) var sampler16: sampler;

fn cv(i: u32) -> vec4<f32> {
    return material.custom_vector[i];
}

fn cf(i: u32) -> f32 {
    return material.custom_float[i / 4u][i % 4u];
}

fn cb(i: u32) -> bool {
    return material.custom_boolean[i / 4u][i % 4u] != 0u;
}

fn program_has(flag: u32) -> bool {
    return (material.flags.x & flag) != 0u;
}

// The textures the pipeline's program family reads (a pipeline-overridable constant, one
// pipeline per set): the sampling code of every other slot compiles away, which is most of
// llvmpipe's JIT time. The material's own bits still decide at run time.
override TEXTURES_READ: u32 = 0x1ffffu;

fn reads_texture(slot: u32) -> bool {
    return (TEXTURES_READ & material.flags.y & (1u << slot)) != 0u;
}

fn requires_attribute(bit: u32) -> bool {
    return (material.flags.z & bit) != 0u;
}

fn render_has(flag: u32) -> bool {
    return (frame.flags.x & flag) != 0u;
}

// The channels of TextureN the program reads, as a 0/1 mask per component.
fn texture_channels(slot: u32) -> vec4<f32> {
    var bits = 0u;
    if (slot < 8u) {
        bits = (material.channels.x >> (slot * 4u)) & 15u;
    } else if (slot < 16u) {
        bits = (material.channels.y >> ((slot - 8u) * 4u)) & 15u;
    } else {
        bits = material.channels.z & 15u;
    }
    return vec4<f32>(f32(bits & 1u), f32((bits >> 1u) & 1u), f32((bits >> 2u) & 1u), f32((bits >> 3u) & 1u));
}

// A channel the program never reads has no effect: it takes the neutral value instead.
fn read_channels(slot: u32, sampled: vec4<f32>, neutral: vec4<f32>) -> vec4<f32> {
    return mix(neutral, sampled, texture_channels(slot));
}
