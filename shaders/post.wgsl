// Colour grading and final output (guide: "Post Processing", code sample GetPostProcessingResult).

#import smush::common::{FullscreenOut, fullscreen_triangle, max3}

struct PostUniforms {
    // rgb = background (linear); a is unused (OPAQUE says whether it is drawn).
    background: vec4<f32>,
};

// The switches are pipeline constants, not uniforms: one pipeline per combination in use
// (render/post.rs, built on first use). On a CPU rasterizer every branch on a uniform is paid
// per pixel; folded at pipeline creation they cost nothing (1080p: 95 -> 58 ms here).
// Add the bloom texture.
override BLOOM: bool = true;
// The guide's colour grading (Post Processing); off shows the linear scene.
override GRADE: bool = true;
// An opaque background colour instead of a transparent one.
override OPAQUE: bool = false;
// Write linear premultiplied HDR for the FXAA pass that follows, not straight sRGB.
override PREMULTIPLIED: bool = false;

@group(0) @binding(0) var<uniform> post: PostUniforms;
@group(0) @binding(1) var hdr: texture_2d<f32>;
@group(0) @binding(2) var bloom_tex: texture_2d<f32>;
@group(0) @binding(3) var lut: texture_3d<f32>;
@group(0) @binding(4) var linear_clamp: sampler;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> FullscreenOut {
    return fullscreen_triangle(index);
}

// Guide, Post Processing → Code Sample. `linear` is scene + bloom in linear HDR.
fn post_processing(linear: vec3<f32>) -> vec3<f32> {
    let srgb = pow(max(linear, vec3<f32>(0.0)), vec3<f32>(0.454545));
    var result = srgb * 0.9375 + 0.03125;
    result = textureSampleLevel(lut, linear_clamp, result, 0.0).rgb;
    result = (result - srgb) * 0.99961 + srgb;
    result = result * 1.3703;
    return pow(max(result, vec3<f32>(0.0)), vec3<f32>(2.2));
}

@fragment
fn fs_main(in: FullscreenOut) -> @location(0) vec4<f32> {
    let texel = vec2<i32>(in.position.xy);
    let scene = textureLoad(hdr, texel, 0);
    // The HDR target holds premultiplied colour over a transparent clear.
    var rgb = scene.rgb;
    var alpha = scene.a;
    if (BLOOM) {
        let b = textureSampleLevel(bloom_tex, linear_clamp, in.uv, 0.0).rgb;
        rgb = rgb + b;
        // Bloom is light: where it spills over the background it becomes visible there too.
        alpha = max(alpha, clamp(max3(b), 0.0, 1.0));
    }
    if (alpha <= 0.0) {
        if (OPAQUE) {
            return vec4<f32>(post.background.rgb, 1.0);
        }
        return vec4<f32>(0.0);
    }
    var color = rgb / alpha;
    if (GRADE) {
        color = post_processing(color);
    }
    if (OPAQUE) {
        return vec4<f32>(mix(post.background.rgb, color, alpha), 1.0);
    }
    if (PREMULTIPLIED) {
        return vec4<f32>(color * alpha, alpha);
    }
    return vec4<f32>(color, alpha);
}
