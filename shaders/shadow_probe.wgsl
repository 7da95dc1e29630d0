// Test probes for the shadow lookup (src/render/shadow_probe.rs): evaluate `shadow_factor` at
// world points and `variance_shadow` for given (m1, m2, z), writing one value per input.
// Composed after common.wgsl and shadow_common.wgsl.

@group(0) @binding(0) var<storage, read> probe_inputs: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> probe_results: array<vec4<f32>>;

@compute @workgroup_size(64, 1, 1)
fn probe_points(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= arrayLength(&probe_inputs)) {
        return;
    }
    let p = probe_inputs[id.x].xyz;
    probe_results[id.x] = vec4<f32>(shadow_factor(p), shadow_coords(p));
}

@compute @workgroup_size(64, 1, 1)
fn probe_vsm(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= arrayLength(&probe_inputs)) {
        return;
    }
    let v = probe_inputs[id.x];
    probe_results[id.x] = vec4<f32>(variance_shadow(v.xy, v.z), 0.0, 0.0, 0.0);
}
