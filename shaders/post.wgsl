// Colour grading and final output (guide: "Post Processing", code sample GetPostProcessingResult).

#import smush::common::{FullscreenOut, fullscreen_triangle, max3}

struct PostUniforms {
    // rgb = background (linear), a = 1 for an opaque background, 0 for transparent.
    background: vec4<f32>,
    // x = bloom on, y = post-processing on, z = premultiplied output (the FXAA pass follows and
    // reads it as linear HDR).
    flags: vec4<u32>,
};

@group(0) @binding(0) var<storage, read> post: PostUniforms;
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
    if (post.flags.x != 0u) {
        let b = textureSampleLevel(bloom_tex, linear_clamp, in.uv, 0.0).rgb;
        rgb = rgb + b;
        // Bloom is light: where it spills over the background it becomes visible there too.
        alpha = max(alpha, clamp(max3(b), 0.0, 1.0));
    }
    if (alpha <= 0.0) {
        return vec4<f32>(post.background.rgb, post.background.a);
    }
    var color = rgb / alpha;
    if (post.flags.y != 0u) {
        color = post_processing(color);
    }
    if (post.background.a > 0.0) {
        return vec4<f32>(mix(post.background.rgb, color, alpha), 1.0);
    }
    if (post.flags.z != 0u) {
        return vec4<f32>(color * alpha, alpha);
    }
    return vec4<f32>(color, alpha);
}
