// Bloom (guide: "Post Processing" → Bloom; structure after the reference viewer, material_facts.md 7.1):
// threshold at 1/4 resolution, four Gaussian downsamples to 1/8..1/64, a weighted combine at 1/4,
// of the game's 1080-row frame whatever the output size (src/render/targets.rs
// `bloom_level_size`).
// Group 0 is one source level (threshold, blur); the combine reads group 1, the four levels.
// Every step reads texels with explicit weights (textureLoad), so no sampler is bound.
//
// Every step sees every source texel, so a small highlight blooms the same at any output size
// and sub-pixel position: the threshold filters the thresholded texels with a tent over its
// whole footprint, each downsample is a Gaussian, and the combine upsamples each level with
// a Gaussian too (bilinear upsampling of the 1/64 level drew square and diamond glows).

#import smush::common::{FullscreenOut, fullscreen_triangle, max3}

struct BloomUniforms {
    // xy = 1 / source size, zw = 1 / destination size.
    texel: vec4<f32>,
};

@group(0) @binding(0) var<storage, read> bloom: BloomUniforms;
@group(0) @binding(1) var src: texture_2d<f32>;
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
    // The threshold is applied per full-resolution texel (the guide's formula on each pixel),
    // then filtered with a tent as wide as two destination texels: every source texel lands
    // in the 2×2 destination texels around it with weights that sum to one, so a highlight
    // smaller than a destination texel keeps its energy wherever it falls.
    // The HDR colour is premultiplied, so the empty background contributes nothing.
    let size = vec2<i32>(textureDimensions(src));
    let ratio = bloom.texel.zw / bloom.texel.xy;
    let centre = in.position.xy * ratio;
    // Outputs under 1080 rows are upsampled: the tent is then at least one source texel wide
    // (bilinear interpolation).
    let half_width = max(ratio, vec2<f32>(1.0));
    let first = max(vec2<i32>(floor(centre - half_width)), vec2<i32>(0));
    let last = min(vec2<i32>(ceil(centre + half_width)), size - 1);
    var sum = vec3<f32>(0.0);
    var weights = 0.0;
    for (var y = first.y; y <= last.y; y = y + 1) {
        let wy = max(1.0 - abs(f32(y) + 0.5 - centre.y) / half_width.y, 0.0);
        for (var x = first.x; x <= last.x; x = x + 1) {
            let w = wy * max(1.0 - abs(f32(x) + 0.5 - centre.x) / half_width.x, 0.0);
            sum = sum + w * bloom_threshold(textureLoad(src, vec2<i32>(x, y), 0).rgb);
            weights = weights + w;
        }
    }
    // The weights sum to ratio² away from the edges; at the edges this keeps it an average.
    return vec4<f32>(sum / max(weights, 1e-6), 1.0);
}

// Downsample: a Gaussian (σ = 0.6 destination texels, cut at 2) weighted per source texel.
// Not bilinear taps: the levels are not exactly half the size of the one before (25 → 12),
// and taps placed for 2:1 skipped texels there. Copies of this Gaussian one texel apart sum
// to a constant within 0.2 %, so every source texel hands out the same total weight: a level
// keeps the energy of the one before at any size and offset; and it is round, where a
// separable spline or tent draws square tails. Normalised by the weights' sum, so the image
// edge loses nothing.
@fragment
fn fs_blur(in: FullscreenOut) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(src));
    let ratio = bloom.texel.zw / bloom.texel.xy;
    let centre = in.position.xy * ratio;
    let first = max(vec2<i32>(floor(centre - 2.0 * ratio)), vec2<i32>(0));
    let last = min(vec2<i32>(ceil(centre + 2.0 * ratio)), size - 1);
    // exp(-x² / (2σ²)) with x in destination texels.
    let k = -0.5 / (0.36 * ratio * ratio);
    var sum = vec3<f32>(0.0);
    var weights = 0.0;
    for (var y = first.y; y <= last.y; y = y + 1) {
        let dy = f32(y) + 0.5 - centre.y;
        for (var x = first.x; x <= last.x; x = x + 1) {
            let dx = f32(x) + 0.5 - centre.x;
            let w = exp(k.x * dx * dx + k.y * dy * dy);
            sum = sum + w * textureLoad(src, vec2<i32>(x, y), 0).rgb;
            weights = weights + w;
        }
    }
    return vec4<f32>(sum / max(weights, 1e-6), 1.0);
}

// `level` at `uv`, upsampled with a Gaussian (σ = 0.9 level texels) over the 7×7 texels
// around it, normalised by the weights' sum: smooth and round, where bilinear or separable
// spline upsampling of the coarse levels (a glow two texels wide at 1/64) drew square and
// diamond-shaped glows. σ below ~0.8 still left the 1/64 level's tail square.
fn upsample(level: texture_2d<f32>, uv: vec2<f32>) -> vec3<f32> {
    let size = vec2<i32>(textureDimensions(level));
    let p = uv * vec2<f32>(size) - 0.5;
    // The nearest texel and three on each side: at least 2.5 texels (2.8 σ) around `p`.
    let base = vec2<i32>(floor(p + 0.5));
    var sum = vec3<f32>(0.0);
    var weights = 0.0;
    for (var y = -3; y <= 3; y = y + 1) {
        for (var x = -3; x <= 3; x = x + 1) {
            let texel = base + vec2<i32>(x, y);
            if (any(texel < vec2<i32>(0)) || any(texel >= size)) {
                continue;
            }
            let d = vec2<f32>(texel) - p;
            let w = exp(-dot(d, d) / 1.62);
            sum = sum + w * textureLoad(level, texel, 0).rgb;
            weights = weights + w;
        }
    }
    return sum / max(weights, 1e-6);
}

@fragment
fn fs_combine(in: FullscreenOut) -> @location(0) vec4<f32> {
    let c = upsample(level1, in.uv) * 0.32
        + upsample(level2, in.uv) * 0.10
        + upsample(level3, in.uv) * 0.20
        + upsample(level4, in.uv) * 0.25;
    return vec4<f32>(pow(clamp(c, vec3<f32>(0.0), vec3<f32>(1.0)), vec3<f32>(2.2)), 1.0);
}
