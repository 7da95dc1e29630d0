// Post-process anti-aliasing (render --aa fxaa), after colour grading: an FXAA-class filter
// of our own. Where the local contrast says "edge", it finds the edge's orientation, walks along
// it to both ends, and re-reads the colour shifted across the edge by how far the pixel is from
// the nearer end (a staircase step becomes the ramp of coverage it stands for), or by how much a
// one-pixel feature stands out. One fullscreen pass instead of four samples of every model pixel
// (on a CPU rasterizer the MSAA bill is per sample).
//
// It reads the graded image as linear, premultiplied RGBA (post writes it so when this pass
// follows): averages of premultiplied colour are what an MSAA resolve computes, and an edge over
// a transparent background keeps its colour (no dark fringe). It writes straight alpha into the
// sRGB output, as post does without it.

#import smush::common::{FullscreenOut, fullscreen_triangle}

@group(0) @binding(0) var graded: texture_2d<f32>;
@group(0) @binding(1) var linear_clamp: sampler;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> FullscreenOut {
    return fullscreen_triangle(index);
}

// A perceptual brightness for edge finding: sqrt of the linear luma (close to the encoded
// value), plus coverage, so a dark silhouette over a transparent background is an edge too.
fn luma(c: vec4<f32>) -> f32 {
    return 0.75 * sqrt(max(dot(c.rgb, vec3<f32>(0.299, 0.587, 0.114)), 0.0)) + 0.25 * c.a;
}

fn texel_at(p: vec2<i32>) -> vec4<f32> {
    let hi = vec2<i32>(textureDimensions(graded)) - 1;
    return textureLoad(graded, clamp(p, vec2<i32>(0), hi), 0);
}

// Straight alpha for the output (an empty pixel stays empty).
fn straight(c: vec4<f32>) -> vec4<f32> {
    if (c.a <= 0.0) {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(c.rgb / c.a, c.a);
}

// Below this contrast (absolute, or relative to the brightest neighbour) nothing is filtered:
// flat areas and texture detail stay sharp.
const EDGE_MIN: f32 = 0.0312;
const EDGE_RELATIVE: f32 = 0.125;
// How much of a one-pixel feature's contrast is averaged away (thin lines, lone pixels).
const SUBPIXEL: f32 = 0.75;
// Steps of the search along an edge for its two ends, in pixels (growing: long, shallow
// edges are the ones that stair-step worst).
const SEARCH: array<f32, 8> = array<f32, 8>(1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 4.0, 8.0);

fn luma_at(uv: vec2<f32>) -> f32 {
    return luma(textureSampleLevel(graded, linear_clamp, uv, 0.0));
}

// The four direct neighbours' colours.
struct Cross {
    n: vec4<f32>,
    s: vec4<f32>,
    e: vec4<f32>,
    w: vec4<f32>,
};

// The filter proper, for a pixel whose contrast says "edge" (`range` > 0: its luma range).
fn filter_edge(p: vec2<i32>, uv: vec2<f32>, c: vec4<f32>, x: Cross, m: f32, n: f32, s: f32, e: f32, w: f32, range: f32) -> vec4<f32> {
    let nw = luma(texel_at(p + vec2<i32>(-1, -1)));
    let ne = luma(texel_at(p + vec2<i32>(1, -1)));
    let sw = luma(texel_at(p + vec2<i32>(-1, 1)));
    let se = luma(texel_at(p + vec2<i32>(1, 1)));
    // Sub-pixel aliasing: how far the centre stands out from its neighbourhood's average.
    let average = (2.0 * (n + s + e + w) + nw + ne + sw + se) / 12.0;
    let sub = smoothstep(0.0, 1.0, clamp(abs(average - m) / range, 0.0, 1.0));
    let sub_blend = sub * sub * SUBPIXEL;
    // The edge runs horizontally when the vertical second differences dominate.
    let horizontal = abs(n + s - 2.0 * m) * 2.0 + abs(ne + se - 2.0 * e) + abs(nw + sw - 2.0 * w)
        >= abs(e + w - 2.0 * m) * 2.0 + abs(ne + nw - 2.0 * n) + abs(se + sw - 2.0 * s);
    let texel = 1.0 / vec2<f32>(textureDimensions(graded));
    // Across the edge: towards the neighbour with the larger step.
    let before = select(w, n, horizontal);
    let after = select(e, s, horizontal);
    let towards_after = abs(after - m) >= abs(before - m);
    let across_len = select(texel.x, texel.y, horizontal);
    let across = select(-across_len, across_len, towards_after);
    let other = select(before, after, towards_after);
    let threshold = abs(other - m) * 0.25;
    let edge_luma = 0.5 * (m + other);
    // Walk both ways along the edge, on the line between the two rows (or columns), until
    // the mean luma there leaves the edge's.
    let across_v = select(vec2<f32>(across, 0.0), vec2<f32>(0.0, across), horizontal);
    let start = uv + 0.5 * across_v;
    let along = select(vec2<f32>(0.0, texel.y), vec2<f32>(texel.x, 0.0), horizontal);
    var d_neg = 0.0;
    var d_pos = 0.0;
    var l_neg = 0.0;
    var l_pos = 0.0;
    var done_neg = false;
    var done_pos = false;
    var steps = SEARCH;
    // The loop ends for a group of pixels as soon as all of them found both ends (or none
    // is an edge): llvmpipe skips a loop's remaining iterations then, where it runs both sides
    // of every `if`. Running all 8 steps doubled the pass's cost (210 against 94 ms at 1080p).
    for (var i = 0; i < 8 && !(done_neg && done_pos); i = i + 1) {
        if (!done_neg) {
            d_neg = d_neg + steps[i];
            l_neg = luma_at(start - along * d_neg) - edge_luma;
            done_neg = abs(l_neg) >= threshold;
        }
        if (!done_pos) {
            d_pos = d_pos + steps[i];
            l_pos = luma_at(start + along * d_pos) - edge_luma;
            done_pos = abs(l_pos) >= threshold;
        }
    }
    // The nearer end decides: the centre is blended towards `other` by how close it is to
    // that end, but only if the edge leaves the centre's side there (else it bends away).
    let nearer_neg = d_neg < d_pos;
    let end_luma = select(l_pos, l_neg, nearer_neg);
    let good = (end_luma < 0.0) != (m < edge_luma);
    let edge_blend = select(0.0, 0.5 - min(d_neg, d_pos) / (d_neg + d_pos), good);
    let blend = max(edge_blend, sub_blend);
    // The colour `blend` texels across the edge: on the line between this texel's centre and
    // the neighbour's, so the two texels mixed (what a bilinear read there gives, without one).
    let neighbour = select(select(x.w, x.n, horizontal), select(x.e, x.s, horizontal), towards_after);
    return mix(c, neighbour, blend);
}

@fragment
fn fs_fxaa(in: FullscreenOut) -> @location(0) vec4<f32> {
    let p = vec2<i32>(in.position.xy);
    let c = texel_at(p);
    let x = Cross(
        texel_at(p + vec2<i32>(0, -1)),
        texel_at(p + vec2<i32>(0, 1)),
        texel_at(p + vec2<i32>(1, 0)),
        texel_at(p + vec2<i32>(-1, 0)),
    );
    let m = luma(c);
    let n = luma(x.n);
    let s = luma(x.s);
    let e = luma(x.e);
    let w = luma(x.w);
    let lo = min(m, min(min(n, s), min(e, w)));
    let hi = max(m, max(max(n, s), max(e, w)));
    let range = hi - lo;
    var out = c;
    // llvmpipe runs an `if`'s body for every pixel (masked); what flat areas skip is the edge
    // search's loop, which ends as soon as no pixel of a group is still in it.
    if (range >= max(EDGE_MIN, hi * EDGE_RELATIVE)) {
        let texel = 1.0 / vec2<f32>(textureDimensions(graded));
        out = filter_edge(p, in.position.xy * texel, c, x, m, n, s, e, w, range);
    }
    return straight(out);
}
