// The shadow depth pass (material_facts.md 6.7): every drawn mesh's depth from the light into a
// 1024² Depth32Float. Group 1 is the model program's mesh group (the same bind groups).

#import smush::mesh::MeshUniforms
#import smush::shadow_common::ShadowUniforms

@group(0) @binding(0) var<storage, read> depth_light: ShadowUniforms;
@group(1) @binding(0) var<storage, read> mesh: MeshUniforms;

@vertex
fn vs_depth(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {
    let world = mesh.model * vec4<f32>(position, 1.0);
    return depth_light.light_view_projection * world;
}
