// The shadow passes (material_facts.md 6.7): depth of every drawn mesh from the light into a
// 1024² Depth32Float, then moments (E[d], E[d²]) of each 2×2 block into a 512² Rg16Float.
// Composed after common.wgsl and shadow_common.wgsl (for ShadowUniforms).

struct ShadowMesh {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    attributes: vec4<u32>,
};

@group(0) @binding(0) var<storage, read> depth_light: ShadowUniforms;
@group(0) @binding(1) var depth_map: texture_depth_2d;
@group(1) @binding(0) var<storage, read> shadow_mesh: ShadowMesh;

@vertex
fn vs_depth(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {
    let world = shadow_mesh.model * vec4<f32>(position, 1.0);
    return depth_light.light_view_projection * world;
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> FullscreenOut {
    return fullscreen_triangle(index);
}

// All four texels of the 2×2 block (ssbh_wgpu's gather averaged x, y, y, w: a bug, not copied).
@fragment
fn fs_moments(in: FullscreenOut) -> @location(0) vec2<f32> {
    let p = vec2<i32>(in.position.xy) * 2;
    var m = vec2<f32>(0.0);
    for (var i = 0; i < 4; i = i + 1) {
        let d = textureLoad(depth_map, p + vec2<i32>(i & 1, i >> 1u), 0);
        m = m + vec2<f32>(d, d * d);
    }
    return m * 0.25;
}
