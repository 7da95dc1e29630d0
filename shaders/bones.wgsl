// The skeleton overlay (viewer View → Skeleton, `render --skeleton`): one line from each bone's
// parent to the bone, at the pose the frame shows, drawn over the models (no depth test) so
// bones inside a body stay visible. Not the game's.

#import smush::frame::{FrameUniforms, DirectionalLight}

@group(0) @binding(0) var<storage, read> frame: FrameUniforms;
// The frame group's light array: this pipeline binds the model's group 0 whole, so its
// layout, and the shader, name both bindings.
@group(0) @binding(1) var<storage, read> lights: array<DirectionalLight>;
// Two points a bone (its parent's joint, its own), xyz in model space.
@group(1) @binding(0) var<storage, read> bone_points: array<vec4<f32>>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return frame.view_projection * vec4<f32>(bone_points[index].xyz, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    _ = arrayLength(&lights);
    // Bright orange in the HDR target (the overlays are not graded away).
    return vec4<f32>(1.0, 0.45, 0.05, 1.0);
}
