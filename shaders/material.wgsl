// The per-material parameter block and the program flags it carries (src/gpu/material.rs fills it).
#define_import_path smush::material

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
    // SamplerN LOD bias for TextureN (N = 0–19, 4 per vector). wgpu samplers have no LOD
    // bias, so the fragment shader adds it (textureSampleBias, or to the level of cube maps).
    lod_bias: array<vec4<f32>, 5>,
};

// Bits of MaterialUniforms.flags.x, from the program table (src/shader_db).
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
// No light input at all (Program::unlit): the albedo is drawn unlit.
const PROGRAM_UNLIT: u32 = 524288u;

