// The floor grid overlay (viewer View → Floor grid, `render --grid`): the y = 0 plane around the
// orbit target, lines every unit and a brighter line every 10, fading with distance. Not the
// game's; drawn after the model passes with the scene's depth so models hide it.

#import smush::frame::{FrameUniforms, DirectionalLight}

struct GridUniforms {
    // xyz = centre of the plane (the orbit target on y = 0), w = half size in world units.
    center: vec4<f32>,
    // x = line spacing (world units), y = line opacity.
    params: vec4<f32>,
};

@group(0) @binding(0) var<storage, read> frame: FrameUniforms;
// The frame group's light array: this pipeline binds the model's group 0 whole, so its
// layout, and the shader, name both bindings.
@group(0) @binding(1) var<storage, read> lights: array<DirectionalLight>;
@group(1) @binding(0) var<storage, read> grid: GridUniforms;

struct GridOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
};

// Two triangles covering the square [center − half, center + half] on y = 0.
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> GridOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let c = corners[index] * grid.center.w;
    let world = vec3<f32>(grid.center.x + c.x, 0.0, grid.center.z + c.y);
    var out: GridOut;
    out.world = world;
    out.clip = frame.view_projection * vec4<f32>(world, 1.0);
    return out;
}

// Coverage of a line of one pixel's width at every multiple of `spacing` (derivative-based, so
// lines stay one pixel wide at any distance).
fn line_coverage(p: vec2<f32>, spacing: f32) -> f32 {
    let q = p / spacing;
    let w = max(fwidth(q), vec2<f32>(1e-4));
    let d = abs(fract(q - 0.5) - 0.5) / w;
    return 1.0 - clamp(min(d.x, d.y), 0.0, 1.0);
}

@fragment
fn fs_main(in: GridOut) -> @location(0) vec4<f32> {
    _ = arrayLength(&lights);
    let spacing = grid.params.x;
    let minor = line_coverage(in.world.xz, spacing);
    let major = line_coverage(in.world.xz, spacing * 10.0);
    let r = length(in.world.xz - grid.center.xz) / max(grid.center.w, 1e-4);
    let fade = 1.0 - smoothstep(0.6, 1.0, r);
    let a = max(minor * 0.5, major) * grid.params.y * fade;
    // Premultiplied, like the HDR target.
    return vec4<f32>(vec3<f32>(0.6) * a, a);
}
