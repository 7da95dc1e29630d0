// Bloom (guide: "Post Processing" → Bloom; structure after the reference viewer, material_facts.md 7.1):
// threshold at 1/4 resolution, four 3×3 tent blurs at 1/8..1/64, a weighted combine at 1/4.
// Group 0 is one source level (threshold, blur); the combine reads group 1, the four levels.

#import smush::common::{FullscreenOut, fullscreen_triangle, max3}

struct BloomUniforms {
    // xy = 1 / source size.
    texel: vec4<f32>,
};

@group(0) @binding(0) var<storage, read> bloom: BloomUniforms;
@group(0) @binding(1) var src: texture_2d<f32>;
@group(0) @binding(2) var linear_clamp: sampler;
@group(1) @binding(0) var level1: texture_2d<f32>;
@group(1) @binding(1) var level2: texture_2d<f32>;
@group(1) @binding(2) var level3: texture_2d<f32>;
@group(1) @binding(3) var level4: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> FullscreenOut {
    return fullscreen_triangle(index);
}

// Guide, Bloom: the threshold formula.
fn bloom_threshold(input: vec3<f32>) -> vec3<f32> {
    let component_max = max(max3(input), 0.001);
    let scale = max(0.925 * -0.5 + component_max, 0.0);
    return input / component_max * scale * 6.0;
}

@fragment
fn fs_threshold(in: FullscreenOut) -> @location(0) vec4<f32> {
    // The HDR colour is premultiplied, so the empty background contributes nothing.
    let c = textureSampleLevel(src, linear_clamp, in.uv, 0.0).rgb;
    return vec4<f32>(bloom_threshold(c), 1.0);
}

@fragment
fn fs_blur(in: FullscreenOut) -> @location(0) vec4<f32> {
    // 3×3 tent [1 2 1; 2 4 2; 1 2 1] / 16 over the previous level.
    let t = bloom.texel.xy;
    var sum = vec3<f32>(0.0);
    for (var y = -1; y <= 1; y = y + 1) {
        for (var x = -1; x <= 1; x = x + 1) {
            let w = f32((2 - abs(x)) * (2 - abs(y)));
            sum = sum + w * textureSampleLevel(src, linear_clamp, in.uv + vec2<f32>(f32(x), f32(y)) * t, 0.0).rgb;
        }
    }
    return vec4<f32>(sum / 16.0, 1.0);
}

@fragment
fn fs_combine(in: FullscreenOut) -> @location(0) vec4<f32> {
    let c = textureSampleLevel(level1, linear_clamp, in.uv, 0.0).rgb * 0.32
        + textureSampleLevel(level2, linear_clamp, in.uv, 0.0).rgb * 0.10
        + textureSampleLevel(level3, linear_clamp, in.uv, 0.0).rgb * 0.20
        + textureSampleLevel(level4, linear_clamp, in.uv, 0.0).rgb * 0.25;
    return vec4<f32>(pow(clamp(c, vec3<f32>(0.0), vec3<f32>(1.0)), vec3<f32>(2.2)), 1.0);
}
