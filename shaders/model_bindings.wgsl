// The model program's bindings (groups ordered by how often they change: 0 frame, 1 mesh,
// 2 material, 3 shadow) and accessors for them. Only the model program imports this module;
// the structs it binds are declared once in frame.wgsl, mesh.wgsl, material.wgsl and
// shadow_common.wgsl, and the Rust layouts are generated from these declarations.
#define_import_path smush::model_bindings

#import smush::frame::{FrameUniforms, DirectionalLight}
#import smush::mesh::MeshUniforms
#import smush::material::MaterialUniforms
#import smush::shadow_common::{ShadowUniforms, shadow_factor}

@group(0) @binding(0) var<storage, read> frame: FrameUniforms;
// LightChr, then the stage's LightStg0.. (src/render/lights.rs fills it; at least one entry).
@group(0) @binding(1) var<storage, read> lights: array<DirectionalLight>;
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

// Group 3: the variance shadow map (src/render/shadow.rs fills it).
@group(3) @binding(0) var<storage, read> shadow_light: ShadowUniforms;
// Rg16Float: r = E[depth], g = E[depth²] over each texel's 2×2 depth texels.
@group(3) @binding(1) var shadow_moments: texture_2d<f32>;
// Linear, clamp to edge: filtering the moments is what makes VSM soft.
@group(3) @binding(2) var shadow_sampler: sampler;

// 1 = lit, 0 = shadowed, at a surface point (see shadow_common.wgsl). The lookup moves off the
// surface along its geometric normal `n` by one to three moments texels, more as the surface
// turns from the light the map is cast from: a lit curved surface then lies in front of the
// depths its own texels averaged, instead of half behind them, which drew the saw-tooth
// terminator of issue 12 (each step one texel of the map).
fn shadow_at(world_position: vec3<f32>, n: vec3<f32>) -> f32 {
    // The casting light (LightStg0 or the scene's override with a stage, not the mesh's own
    // light): light-space depth grows away from it, along row 2 of the light matrix.
    let m = shadow_light.light_view_projection;
    let toward = -normalize(vec3<f32>(m[0].z, m[1].z, m[2].z));
    let n_dot_l = clamp(dot(n, toward), 0.0, 1.0);
    let texel = shadow_light.params.z;
    let offset = texel * (1.0 + 2.0 * (1.0 - n_dot_l));
    return shadow_factor(shadow_light, shadow_moments, shadow_sampler, world_position + n * offset);
}

// The mesh's light: the one its light set names (material_facts.md 6.1). A set the scene has
// no light for (a stage model without a stage loaded) takes LightChr.
fn mesh_light() -> DirectionalLight {
    let i = mesh.attributes.y;
    return lights[select(0u, i, i < arrayLength(&lights))];
}

fn cv(i: u32) -> vec4<f32> {
    return material.custom_vector[i];
}

fn cf(i: u32) -> f32 {
    return material.custom_float[i / 4u][i % 4u];
}

fn cb(i: u32) -> bool {
    return material.custom_boolean[i / 4u][i % 4u] != 0u;
}

// SamplerN's LOD bias, within the range textureSampleBias accepts.
fn lod_bias(slot: u32) -> f32 {
    return clamp(material.lod_bias[slot / 4u][slot % 4u], -16.0, 15.99);
}

fn program_has(flag: u32) -> bool {
    return (material.flags.x & flag) != 0u;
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
