// Bloom (guide: "Post Processing" → Bloom; structure after the reference viewer, material_facts.md 7.1):
// threshold at 1/4 resolution, four Gaussian downsamples to 1/8..1/64, then the weighted sum of
// the four levels built coarse to fine (each level upsampled into the next finer one, which is
// stored times its weight), so every upsample runs at the resolution of
// the level it lands in. The chain is that of the game's 1080-row frame whatever the output size
// (src/render/targets.rs `bloom_level_size`). Every step reads one source (group 0) with explicit
// weights (textureLoad), so no sampler is bound.
//
// Every step sees every source texel, so a small highlight blooms the same at any output size
// and sub-pixel position: the threshold averages the thresholded texels over each destination
// texel's footprint, each downsample is a Gaussian, and each upsample is a Gaussian too
// (bilinear upsampling of the 1/64 level drew square and diamond glows).

#import smush::common::{FullscreenOut, fullscreen_triangle, max3}

struct BloomUniforms {
    // xy = 1 / source size, zw = 1 / destination size.
    texel: vec4<f32>,
    // x = the factor a blur or upsample multiplies its result by: each level is stored times
    // its combine weight (level k = w_k / w_(k-1) × the blur of level k-1), so the
    // coarse-to-fine sum is a plain addition; yzw unused.
    params: vec4<f32>,
};

@group(0) @binding(0) var<storage, read> bloom: BloomUniforms;
@group(0) @binding(1) var src: texture_2d<f32>;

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
    // then averaged over the destination texel's footprint (a box as wide as one destination
    // texel, partly covered source texels by the part covered): every source texel hands its
    // whole weight to the destination texels it overlaps, so a highlight smaller than a
    // destination texel keeps its energy wherever it falls. The Gaussian downsamples after it
    // round the glow off. (A tent as wide as two destination texels did the same with four
    // times the reads: 9×9 at 1080p.)
    // The HDR colour is premultiplied, so the empty background contributes nothing.
    let size = vec2<i32>(textureDimensions(src));
    let ratio = bloom.texel.zw / bloom.texel.xy;
    let centre = in.position.xy * ratio;
    // Outputs under 1080 rows are upsampled: the box is then one source texel wide, which is
    // bilinear interpolation.
    let half_width = 0.5 * max(ratio, vec2<f32>(1.0));
    let lo = centre - half_width;
    let hi = centre + half_width;
    let first = max(vec2<i32>(floor(lo)), vec2<i32>(0));
    // An exclusive end: with `y <= min(ceil(hi) - 1, size - 1)` lavapipe (Mesa 22.3) ran
    // this loop about 3× slower.
    let end = min(vec2<i32>(ceil(hi)), size);
    var sum = vec3<f32>(0.0);
    var weights = 0.0;
    for (var y = first.y; y < end.y; y = y + 1) {
        // The part of source row y inside [lo, hi].
        let wy = max(min(f32(y) + 1.0, hi.y) - max(f32(y), lo.y), 0.0);
        for (var x = first.x; x < end.x; x = x + 1) {
            let w = wy * max(min(f32(x) + 1.0, hi.x) - max(f32(x), lo.x), 0.0);
            sum = sum + w * bloom_threshold(textureLoad(src, vec2<i32>(x, y), 0).rgb);
            weights = weights + w;
        }
    }
    // The weights sum to the footprint's area away from the edges; at the edges this keeps
    // it an average.
    return vec4<f32>(sum / max(weights, 1e-6), 1.0);
}

// Downsample: a Gaussian (σ = 0.6 destination texels, cut at 2) weighted per source texel.
// Not bilinear taps: the levels are not exactly half the size of the one before (25 → 12),
// and taps placed for 2:1 skipped texels there. Copies of this Gaussian one texel apart sum
// to a constant within 0.2 %, so every source texel hands out the same total weight: a level
// keeps the energy of the one before at any size and offset; and it is round, where a
// separable spline or tent draws square tails. Normalised by the weights' sum, so the image
// edge loses nothing.
//
// The Gaussian and its normalisation are separable, so it runs as two passes, along x into a
// scratch target as wide as the level and as tall as its source, then along y into the level
// (the same sum, ≈ 9 + 9 reads a texel instead of 9 × 9: BENCHMARKS.md, issue 23).
fn blur_axis(position: vec2<f32>, axis: u32) -> vec3<f32> {
    let size = vec2<i32>(textureDimensions(src));
    // Source texels per destination texel along `axis` (the other axis maps 1:1).
    let ratio = (bloom.texel.zw / bloom.texel.xy)[axis];
    let centre = position[axis] * ratio;
    let first = max(i32(floor(centre - 2.0 * ratio)), 0);
    // At most BLUR_TAPS texels (the chain's levels are ≈ half the one before, so ±2
    // destination texels span 9).
    let end = min(min(i32(ceil(centre + 2.0 * ratio)) + 1, size[axis]), first + BLUR_TAPS);
    // exp(-x² / (2σ²)) with x in destination texels.
    let k = -0.5 / (0.36 * ratio * ratio);
    var at = vec2<i32>(position);
    var sum = vec3<f32>(0.0);
    var weights = 0.0;
    for (var i = first; i < end; i = i + 1) {
        let d = f32(i) + 0.5 - centre;
        let w = exp(k * d * d);
        at[axis] = i;
        sum = sum + w * textureLoad(src, at, 0).rgb;
        weights = weights + w;
    }
    return sum / max(weights, 1e-6);
}

@fragment
fn fs_blur_x(in: FullscreenOut) -> @location(0) vec4<f32> {
    return vec4<f32>(blur_axis(in.position.xy, 0u), 1.0);
}

// The level is stored times its combine weight factor (params.x).
@fragment
fn fs_blur_y(in: FullscreenOut) -> @location(0) vec4<f32> {
    return vec4<f32>(blur_axis(in.position.xy, 1u) * bloom.params.x, 1.0);
}

const BLUR_TAPS: i32 = 12;

// The source upsampled along `axis` with a Gaussian (σ = 0.9 source texels) over the 7 texels
// around `coordinate` (the destination's uv along that axis), normalised by the weights' sum;
// texels outside the level get weight 0. The other axis maps 1:1. Run along x into a scratch
// target (as wide as the finer level, as tall as the coarser), then along y: the same sum as
// the 7×7 two-dimensional Gaussian (smooth and round, where bilinear or separable spline
// upsampling of the coarse levels, a glow two texels wide at 1/64, drew square and
// diamond-shaped glows; σ below ~0.8 still left the 1/64 level's tail square), with 7 + 7
// reads a texel instead of 49.
fn upsample_axis(position: vec2<f32>, coordinate: f32, axis: u32) -> vec3<f32> {
    let size = vec2<i32>(textureDimensions(src));
    let n = size[axis];
    let p = coordinate * f32(n) - 0.5;
    // The nearest texel and three on each side: at least 2.5 texels (2.8 σ) around `p`.
    let base = i32(floor(p + 0.5));
    var at = vec2<i32>(position);
    var sum = vec3<f32>(0.0);
    var weights = 0.0;
    for (var i = 0; i < 7; i = i + 1) {
        let x = base + i - 3;
        if (x < 0 || x >= n) {
            continue;
        }
        let d = f32(x) - p;
        let w = exp(-d * d / 1.62);
        at[axis] = x;
        sum = sum + w * textureLoad(src, at, 0).rgb;
        weights = weights + w;
    }
    return sum / max(weights, 1e-6);
}

@fragment
fn fs_upsample_x(in: FullscreenOut) -> @location(0) vec4<f32> {
    return vec4<f32>(upsample_axis(in.position.xy, in.uv.x, 0u), 1.0);
}

// One step of the coarse-to-fine sum: the coarser sum upsampled and added (the pipeline's
// blend) to this level, which the blur stored times its weight.
@fragment
fn fs_upsample_y(in: FullscreenOut) -> @location(0) vec4<f32> {
    return vec4<f32>(upsample_axis(in.position.xy, in.uv.y, 1u), 1.0);
}

// Bilinear interpolation of `level` at `uv` (four loads, clamped at the edges).
fn bilinear(level: texture_2d<f32>, uv: vec2<f32>) -> vec3<f32> {
    let size = vec2<i32>(textureDimensions(level));
    let p = uv * vec2<f32>(size) - 0.5;
    let f = fract(p);
    let t0 = clamp(vec2<i32>(floor(p)), vec2<i32>(0), size - 1);
    let t1 = min(t0 + 1, size - 1);
    let top = mix(textureLoad(level, t0, 0).rgb, textureLoad(level, vec2<i32>(t1.x, t0.y), 0).rgb, f.x);
    let bottom = mix(textureLoad(level, vec2<i32>(t0.x, t1.y), 0).rgb, textureLoad(level, t1, 0).rgb, f.x);
    return mix(top, bottom, f.y);
}

// The last step: the 1/8 sum upsampled to 1/4, then the combine's curve. Bilinear is enough
// here: the sum is already a sum of Gaussians at least 1.8 texels of this level wide, and the
// square and diamond shapes came from bilinear upsampling of the coarse levels (a Gaussian
// here cost ≈ 45 ms of a 1080p frame on lavapipe).
@fragment
fn fs_combine(in: FullscreenOut) -> @location(0) vec4<f32> {
    let c = bilinear(src, in.uv);
    return vec4<f32>(pow(clamp(c, vec3<f32>(0.0), vec3<f32>(1.0)), vec3<f32>(2.2)), 1.0);
}
