// Variance shadow map lookup (material_facts.md 6.7: the game's "translated variance shadow
// mapping"). Binding-free: a program declares the light block, moments map and sampler in its
// own groups and passes them in (the model program: group 3 in model_bindings.wgsl). Twin:
// src/twin/shadow.rs.
#define_import_path smush::shadow_common

struct ShadowUniforms {
    // World → light clip space: an orthographic box fitted to the scene, depth 0 (nearest the
    // light) .. 1.
    light_view_projection: mat4x4<f32>,
    // x = 1 when a shadow map was rendered (0: everything is lit), y = 1 / moments map size,
    // z = the world size of one moments texel (the box's larger side / moments map size).
    params: vec4<f32>,
};

// Chebyshev's upper bound on the lit fraction (material_facts.md 6.7):
// σ² = clamp(m2 − m1² + 0.001, 0, 1), t = max(z − m1, 0), lit = (σ² / (σ² + t²))^4.
// The power of 4 (seen in game code) darkens the light-bleeding tail of plain VSM.
fn variance_shadow(moments: vec2<f32>, z: f32) -> f32 {
    let variance = clamp(moments.y - moments.x * moments.x + 0.001, 0.0, 1.0);
    let t = max(z - moments.x, 0.0);
    let p = variance / (variance + t * t);
    let p2 = p * p;
    return p2 * p2;
}

// Light-space coordinates of a world position: xy = moments uv (top-left origin), z = depth.
fn shadow_coords(light: ShadowUniforms, world_position: vec3<f32>) -> vec3<f32> {
    let clip = light.light_view_projection * vec4<f32>(world_position, 1.0);
    let ndc = clip.xyz / clip.w;
    return vec3<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5, ndc.z);
}

// 1 = fully lit, 0 = fully shadowed. Points outside the light's box are lit. Safe in
// non-uniform control flow (explicit lod).
fn shadow_factor(light: ShadowUniforms, moments_map: texture_2d<f32>, moments_sampler: sampler, world_position: vec3<f32>) -> f32 {
    if (light.params.x < 0.5) {
        return 1.0;
    }
    let c = shadow_coords(light, world_position);
    if (any(c.xy < vec2<f32>(0.0)) || any(c.xy > vec2<f32>(1.0)) || c.z > 1.0) {
        return 1.0;
    }
    let moments = textureSampleLevel(moments_map, moments_sampler, c.xy, 0.0).xy;
    return variance_shadow(moments, c.z);
}
