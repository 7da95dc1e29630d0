// The per-frame block every shading program reads (camera, ambient, scene parameters, render
// settings), the scene's light array beside it,
// and the codes its flags carry. Declared once; the Rust side is generated from it
// (src/shader_interface.rs), so `FrameUniforms`, `RENDER_*`, `DEBUG_*` and `TRANSITION_*` are
// never mirrored by hand.
#define_import_path smush::frame

// One directional light of the scene's light array (group 0, binding 1; no fixed count):
// index 0 is LightChr, the fighter light; 1 + i is the stage's LightStg i (material_facts.md
// 6.1). A mesh's light set picks one (MeshUniforms.attributes.y).
struct DirectionalLight {
    // xyz = direction toward the light.
    direction: vec4<f32>,
    // rgb = colour (lightDirColor1) × intensity.
    color: vec4<f32>,
};

struct FrameUniforms {
    view_projection: mat4x4<f32>,
    // xyz = camera position, w = elapsed seconds (UV scrolling, sprite sheets).
    eye: vec4<f32>,
    // The stage's g_fresnelColor (scene CustomVector8): rim light colour and amount; 1 without a stage.
    fresnel_color: vec4<f32>,
    // rgb = the stage's g_IBL_ColorGain × g_IBL_Scale (scene CustomVector5 × CustomVector15): the
    // specular cube's multiplier; 1 without a stage.
    ibl_gain: vec4<f32>,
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

// Bits of FrameUniforms.flags.x (src/scene/settings.rs RenderToggles::bits).
const RENDER_DIFFUSE: u32 = 1u;
const RENDER_SPECULAR: u32 = 2u;
const RENDER_EMISSION: u32 = 4u;
const RENDER_RIM: u32 = 8u;
const RENDER_VERTEX_COLOR: u32 = 16u;
const RENDER_VERTEX_COLOR_SCALE: u32 = 32u;
const RENDER_SHADOWS: u32 = 64u;

// FrameUniforms.flags.z: the transition material (src/scene/settings.rs).
const TRANSITION_NONE: u32 = 0u;
const TRANSITION_INK: u32 = 1u;
const TRANSITION_METAL_BOX: u32 = 2u;
const TRANSITION_GOLD: u32 = 3u;
const TRANSITION_DITTO: u32 = 4u;

const DEBUG_SHADED: u32 = 0u;
const DEBUG_BASIC: u32 = 1u;
const DEBUG_NORMALS: u32 = 2u;
const DEBUG_BITANGENTS: u32 = 3u;
const DEBUG_UNLIT: u32 = 4u;
const DEBUG_ALBEDO: u32 = 5u;
const DEBUG_POSITION0: u32 = 6u;
const DEBUG_NORMAL0: u32 = 7u;
const DEBUG_TANGENT0: u32 = 8u;
const DEBUG_COMPLEXITY: u32 = 9u;
// 16 + N: TextureN as sampled (N = 0..16).
const DEBUG_TEXTURE: u32 = 16u;
// 40 + N: UV set N (map1, uvSet, uvSet1, uvSet2, bake1) as a test pattern.
const DEBUG_UV: u32 = 40u;
// 48 + N: colorSet(N+1) scaled; 56 + N: raw.
const DEBUG_COLOR_SET: u32 = 48u;
const DEBUG_COLOR_SET_RAW: u32 = 56u;

