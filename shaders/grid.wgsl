// The floor grid overlay (viewer View → Floor grid, `render --grid`): the y = 0 plane around the
// orbit target as one triangle circumscribing the fade disc, so there is no inner edge (two
// triangles drew a dashed seam along their diagonal), and the grid fades out with distance
// instead of ending in a hard edge. Minor lines every `spacing`, stronger major lines every 10,
// and the world axes in colour (X red along z = 0, Z blue along x = 0), as modelling tools draw
// them. Not the game's; drawn after the model passes with the scene's depth, so models hide it.

#import smush::frame::{FrameUniforms, DirectionalLight}

struct GridUniforms {
    // xyz = centre of the fade (the orbit target on y = 0), w = fade radius in world units.
    center: vec4<f32>,
    // x = minor line spacing (world units), y = overall opacity.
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
    // The block's values, passed on so the fragment shader reads no buffer (llvmpipe pays
    // per pixel for every storage-buffer load): xy = the fade centre, z = fade radius,
    // w = minor spacing.
    @location(1) @interpolate(flat) fade: vec4<f32>,
    @location(2) @interpolate(flat) opacity: f32,
};

// The equilateral triangle whose inscribed circle is the fade disc (its corners at twice the
// radius): one triangle, so no edge crosses the grid.
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> GridOut {
    let angle = 1.5707964 + f32(index) * 2.0943952;
    let corner = vec2<f32>(cos(angle), sin(angle)) * (2.0 * grid.center.w);
    let world = vec3<f32>(grid.center.x + corner.x, 0.0, grid.center.z + corner.y);
    var out: GridOut;
    out.clip = frame.view_projection * vec4<f32>(world, 1.0);
    out.world = world;
    out.fade = vec4<f32>(grid.center.xz, grid.center.w, grid.params.x);
    out.opacity = grid.params.y;
    return out;
}

// Coverage of lines `width` pixels wide at every multiple of `spacing` along each axis of `p`
// (derivative-based, so lines keep their width at any distance), faded out where a cell
// shrinks towards a pixel (the horizon) instead of aliasing.
fn line_coverage(p: vec2<f32>, spacing: f32, width: f32) -> f32 {
    let q = p / spacing;
    let w = max(fwidth(q), vec2<f32>(1e-6));
    let d = abs(fract(q - 0.5) - 0.5) / w;
    let line = 1.0 - clamp(min(d.x, d.y) - 0.5 * (width - 1.0), 0.0, 1.0);
    return line * (1.0 - smoothstep(0.15, 0.5, max(w.x, w.y)));
}

// Coverage of the line x = 0 of a one-dimensional coordinate, `width` pixels wide.
fn axis_coverage(x: f32, width: f32) -> f32 {
    let w = max(fwidth(x), 1e-6);
    return 1.0 - clamp(abs(x) / w - 0.5 * (width - 1.0), 0.0, 1.0);
}

@fragment
fn fs_main(in: GridOut) -> @location(0) vec4<f32> {
    _ = arrayLength(&lights);
    let world = in.world;
    // Derivatives first (uniform control flow), the discard after.
    let spacing = in.fade.w;
    let minor = line_coverage(world.xz, spacing, 1.0);
    let major = line_coverage(world.xz, spacing * 10.0, 1.5);
    let x_axis = axis_coverage(world.z, 2.0);
    let z_axis = axis_coverage(world.x, 2.0);
    let r = length(world.xz - in.fade.xy) / max(in.fade.z, 1e-4);
    let fade = 1.0 - smoothstep(0.25, 1.0, r);
    if (fade <= 0.0) {
        discard;
    }

    // Premultiplied, like the HDR target: the lines over each other, axes on top.
    var c = vec4<f32>(vec3<f32>(0.45), 1.0) * (0.25 * minor);
    c = mix(c, vec4<f32>(vec3<f32>(0.7), 1.0) * 0.6, major);
    c = mix(c, vec4<f32>(0.85, 0.2, 0.2, 1.0) * 0.9, x_axis);
    c = mix(c, vec4<f32>(0.25, 0.45, 0.95, 1.0) * 0.9, z_axis);
    return c * (in.opacity * fade);
}
