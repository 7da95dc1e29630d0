// Test probes for the shadow lookup (src/render/shadow_probe.rs): evaluate `shadow_factor` at
// world points and `variance_shadow` for given (m1, m2, z), writing one value per input.
// Group 1 holds the shadow pass's light block, moments map and sampler.

#import smush::shadow_common::{ShadowUniforms, shadow_factor, shadow_coords, variance_shadow}

@group(0) @binding(0) var<storage, read> probe_inputs: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> probe_results: array<vec4<f32>>;
@group(1) @binding(0) var<storage, read> probe_light: ShadowUniforms;
@group(1) @binding(1) var probe_moments: texture_2d<f32>;
@group(1) @binding(2) var probe_sampler: sampler;

@compute @workgroup_size(64, 1, 1)
fn probe_points(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= arrayLength(&probe_inputs)) {
        return;
    }
    let p = probe_inputs[id.x].xyz;
    let lit = shadow_factor(probe_light, probe_moments, probe_sampler, p);
    probe_results[id.x] = vec4<f32>(lit, shadow_coords(probe_light, p));
}

@compute @workgroup_size(64, 1, 1)
fn probe_vsm(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= arrayLength(&probe_inputs)) {
        return;
    }
    let v = probe_inputs[id.x];
    probe_results[id.x] = vec4<f32>(variance_shadow(v.xy, v.z), 0.0, 0.0, 0.0);
}
