// The shadow moments pass (material_facts.md 6.7): (E[d], E[d²]) of each 2×2 block of the depth
// map into a 512² Rg16Float, which the model program filters (variance shadow mapping).

#import smush::common::{FullscreenOut, fullscreen_triangle}

@group(0) @binding(0) var depth_map: texture_depth_2d;
// Nearest, clamp: each tap reads one depth texel. Sampled, not `textureLoad`ed, because GLSL
// (the GL back end) cannot load from a depth texture.
@group(0) @binding(1) var depth_sampler: sampler;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> FullscreenOut {
    return fullscreen_triangle(index);
}

// All four texels of the 2×2 block (ssbh_wgpu's gather averaged x, y, y, w: a bug, not copied).
@fragment
fn fs_moments(in: FullscreenOut) -> @location(0) vec2<f32> {
    let p = vec2<f32>(vec2<i32>(in.position.xy) * 2);
    let size = vec2<f32>(textureDimensions(depth_map));
    var m = vec2<f32>(0.0);
    for (var i = 0; i < 4; i = i + 1) {
        let texel = p + vec2<f32>(f32(i & 1), f32(i >> 1u)) + 0.5;
        let d = textureSampleLevel(depth_map, depth_sampler, texel / size, 0);
        m = m + vec2<f32>(d, d * d);
    }
    return m * 0.25;
}
