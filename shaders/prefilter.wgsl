// Specular cube prefiltering (guide, Specular Cube → Specular Roughness): one output mip per
// RoughnessToLod step, each the GGX-filtered environment for that mip's roughness.
// Entry points: `equirect_to_cube` (source preparation), `downsample` (source mip chain),
// `prefilter` (the output mips). Twins: src/twin/prefilter.rs.

#import smush::common::PI

struct PrefilterParams {
    // Output face size in texels (this dispatch's mip).
    size: u32,
    // Importance samples per texel (GGX mips only).
    sample_count: u32,
    // 1 = plain reflection (mip 0, no GGX lobe), 0 = GGX.
    plain: u32,
    _pad: u32,
    // The perceptual roughness of this mip (α = roughness²).
    roughness: f32,
    // Face size of the source cube's mip 0, in texels.
    source_size: f32,
    // Mips in the source cube.
    source_mips: f32,
    _pad_tail: f32,
};

// Group 0: what every dispatch has (its parameters and the output level); groups 1–3: the
// inputs of equirect_to_cube, downsample and prefilter (each pipeline binds only its own).
@group(0) @binding(0) var<storage, read> params: PrefilterParams;
@group(0) @binding(1) var out_level: texture_storage_2d_array<rgba16float, write>;
@group(1) @binding(0) var source_equirect: texture_2d<f32>;
@group(1) @binding(1) var equirect_sampler: sampler;
@group(2) @binding(0) var source_level: texture_2d_array<f32>;
@group(3) @binding(0) var source_cube: texture_cube<f32>;
@group(3) @binding(1) var source_sampler: sampler;

// Direction through a point of a face, uv in 0..1 (top-left origin), faces +X −X +Y −Y +Z −Z as
// Vulkan/wgpu address them (sc, tc, ma of the cube-map face selection table).
fn cube_direction(face: u32, uv: vec2<f32>) -> vec3<f32> {
    let a = uv * 2.0 - 1.0;
    switch face {
        case 0u: { return normalize(vec3<f32>(1.0, -a.y, -a.x)); }
        case 1u: { return normalize(vec3<f32>(-1.0, -a.y, a.x)); }
        case 2u: { return normalize(vec3<f32>(a.x, 1.0, a.y)); }
        case 3u: { return normalize(vec3<f32>(a.x, -1.0, -a.y)); }
        case 4u: { return normalize(vec3<f32>(a.x, -a.y, 1.0)); }
        default: { return normalize(vec3<f32>(-a.x, -a.y, -1.0)); }
    }
}

// The model shader looks the cube up at reflect(V, N) with Y flipped (material_facts.md 6.3),
// which is cube direction (−x, y, −z) for the world reflection (x, y, z). A panorama's world
// direction therefore lands at that cube direction, so skies stay up and nothing is mirrored.
fn cube_to_world(c: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(-c.x, c.y, -c.z);
}

// Equirectangular lookup: u = 0.5 looks toward −Z, u grows toward +X; v = 0 is straight up (+Y).
fn equirect_uv(w: vec3<f32>) -> vec2<f32> {
    let u = 0.5 + atan2(w.x, -w.z) / (2.0 * PI);
    let v = acos(clamp(w.y, -1.0, 1.0)) / PI;
    return vec2<f32>(u, v);
}

// Source preparation: each texel of the source cube's mip 0 averages 2×2 panorama samples, so a
// panorama wider than 4 × the face size does not alias.
@compute @workgroup_size(8, 8, 1)
fn equirect_to_cube(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= params.size || id.y >= params.size) {
        return;
    }
    var sum = vec3<f32>(0.0);
    for (var i = 0u; i < 4u; i = i + 1u) {
        let offset = vec2<f32>(f32(i & 1u), f32(i >> 1u)) * 0.5 + 0.25;
        let uv = (vec2<f32>(id.xy) + offset) / f32(params.size);
        let w = cube_to_world(cube_direction(id.z, uv));
        sum = sum + textureSampleLevel(source_equirect, equirect_sampler, equirect_uv(w), 0.0).rgb;
    }
    textureStore(out_level, id.xy, id.z, vec4<f32>(sum * 0.25, 1.0));
}

// The source mip chain: a 2×2 box average of the level above (all four texels).
@compute @workgroup_size(8, 8, 1)
fn downsample(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= params.size || id.y >= params.size) {
        return;
    }
    let p = vec2<i32>(id.xy) * 2;
    let layer = i32(id.z);
    let c = textureLoad(source_level, p, layer, 0) + textureLoad(source_level, p + vec2<i32>(1, 0), layer, 0)
        + textureLoad(source_level, p + vec2<i32>(0, 1), layer, 0) + textureLoad(source_level, p + vec2<i32>(1, 1), layer, 0);
    textureStore(out_level, id.xy, id.z, vec4<f32>(c.rgb * 0.25, 1.0));
}

// Van der Corput radical inverse in base 2 (the Hammersley point set's second coordinate).
fn radical_inverse(i: u32) -> f32 {
    var b = i;
    b = (b << 16u) | (b >> 16u);
    b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
    b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
    b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
    b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
    return f32(b) * 2.3283064365386963e-10;
}

// A GGX half vector around n for the point (xi.x, xi.y), α = roughness².
fn importance_sample_ggx(xi: vec2<f32>, alpha: f32, n: vec3<f32>) -> vec3<f32> {
    let phi = 2.0 * PI * xi.x;
    let a2 = alpha * alpha;
    let cos_theta = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
    let sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    var up = vec3<f32>(0.0, 0.0, 1.0);
    if (abs(n.z) >= 0.999) {
        up = vec3<f32>(1.0, 0.0, 0.0);
    }
    let t = normalize(cross(up, n));
    let b = cross(n, t);
    return t * (sin_theta * cos(phi)) + b * (sin_theta * sin(phi)) + n * cos_theta;
}

// The GGX-prefiltered environment around direction n (n = v = r, the split-sum assumption),
// weighted by N·L. Each sample reads the source mip whose texel matches the sample's solid
// angle (filtered importance sampling), so a few hundred samples give a smooth result.
fn prefilter_ggx(n: vec3<f32>, roughness: f32) -> vec3<f32> {
    let alpha = max(roughness * roughness, 1e-4);
    let a2 = alpha * alpha;
    let texel_solid_angle = 4.0 * PI / (6.0 * params.source_size * params.source_size);
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var i = 0u; i < params.sample_count; i = i + 1u) {
        let xi = vec2<f32>(f32(i) / f32(params.sample_count), radical_inverse(i));
        let h = importance_sample_ggx(xi, alpha, n);
        let n_dot_h = max(dot(n, h), 0.0);
        let l = 2.0 * n_dot_h * h - n;
        let n_dot_l = dot(n, l);
        if (n_dot_l > 0.0) {
            let d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
            // pdf(l) = D(h) (n·h) / (4 v·h) with v = n, so pdf = D / 4.
            let pdf = a2 / (PI * d * d) * 0.25;
            let sample_solid_angle = 1.0 / (f32(params.sample_count) * pdf + 1e-6);
            let lod = clamp(0.5 * log2(sample_solid_angle / texel_solid_angle) + 1.0, 0.0, params.source_mips - 1.0);
            sum = sum + textureSampleLevel(source_cube, source_sampler, l, lod).rgb * n_dot_l;
            weight = weight + n_dot_l;
        }
    }
    return sum / max(weight, 1e-6);
}

@compute @workgroup_size(8, 8, 1)
fn prefilter(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= params.size || id.y >= params.size) {
        return;
    }
    let uv = (vec2<f32>(id.xy) + 0.5) / f32(params.size);
    let n = cube_direction(id.z, uv);
    var color: vec3<f32>;
    if (params.plain == 1u) {
        // Mip 0 is the sharp reflection: the source at the level whose texels match this mip's.
        let lod = clamp(log2(params.source_size / f32(params.size)), 0.0, params.source_mips - 1.0);
        color = textureSampleLevel(source_cube, source_sampler, n, lod).rgb;
    } else {
        color = prefilter_ggx(n, params.roughness);
    }
    textureStore(out_level, id.xy, id.z, vec4<f32>(color, 1.0));
}
