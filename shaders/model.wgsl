// The game's material model for model meshes. Formulas name the guide section they implement
// (../shared/seed guide) or the reference-notes section (material_facts.md) where the guide is silent.

struct FrameUniforms {
    view_projection: mat4x4<f32>,
    // xyz = camera position.
    eye: vec4<f32>,
    // xyz = direction toward the light.
    light_direction: vec4<f32>,
    // rgb = light colour × intensity.
    light_color: vec4<f32>,
    // Ambient spherical harmonics per channel: amb_c = dot(vec4(N, 1), sh_c) (material_facts.md 6.2).
    sh_red: vec4<f32>,
    sh_green: vec4<f32>,
    sh_blue: vec4<f32>,
    // x = render flags (see RENDER_*), y = viewport width, z = viewport height.
    flags: vec4<u32>,
};

struct MeshUniforms {
    model: mat4x4<f32>,
    // Inverse transpose of the model matrix (for normals and tangents).
    normal_matrix: mat4x4<f32>,
    // x = bit set of the attributes the mesh has (ATTR_*).
    attributes: vec4<u32>,
};

// One block per material, holding every parameter (CustomVector0–63, CustomFloat0–19,
// CustomBoolean0–19). Values are the effective ones: the material's value, zero when the program
// requires it and the material lacks it, the no-effect default when the program never reads it.
struct MaterialUniforms {
    custom_vector: array<vec4<f32>, 64>,
    custom_float: array<vec4<f32>, 5>,
    custom_boolean: array<vec4<u32>, 5>,
    // x = program flags (PROGRAM_*), y = textures the program reads (bit N = TextureN),
    // z = attributes the program requires (ATTR_*), w = specular cube mip count.
    flags: vec4<u32>,
};

const PROGRAM_DISCARD: u32 = 1u;
const PROGRAM_PREMULTIPLIED: u32 = 2u;
const PROGRAM_RECEIVES_SHADOW: u32 = 4u;
const PROGRAM_SH: u32 = 8u;
const PROGRAM_LIGHTING: u32 = 16u;
const PROGRAM_ANISOTROPIC_ROTATION: u32 = 32u;
const PROGRAM_UNKNOWN: u32 = 64u;
const PROGRAM_SKIN: u32 = 128u;
const PROGRAM_ANISOTROPIC: u32 = 256u;
const PROGRAM_UV_TRANSFORM: u32 = 512u;
const PROGRAM_CONSTANT_PRM: u32 = 1024u;

const RENDER_DIFFUSE: u32 = 1u;
const RENDER_SPECULAR: u32 = 2u;
const RENDER_EMISSION: u32 = 4u;

@group(0) @binding(0) var<uniform> frame: FrameUniforms;
@group(1) @binding(0) var<uniform> mesh: MeshUniforms;
@group(2) @binding(0) var<uniform> material: MaterialUniforms;
@group(2) @binding(1) var texture0: texture_2d<f32>;
@group(2) @binding(2) var texture4: texture_2d<f32>;
@group(2) @binding(3) var texture5: texture_2d<f32>;
@group(2) @binding(4) var texture6: texture_2d<f32>;
@group(2) @binding(5) var texture7: texture_cube<f32>;
@group(2) @binding(6) var sampler0: sampler;
@group(2) @binding(7) var sampler4: sampler;
@group(2) @binding(8) var sampler5: sampler;
@group(2) @binding(9) var sampler6: sampler;
@group(2) @binding(10) var sampler7: sampler;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec4<f32>,
    @location(3) map1: vec2<f32>,
    @location(4) uv_set: vec2<f32>,
    @location(5) uv_set1: vec2<f32>,
    @location(6) uv_set2: vec2<f32>,
    @location(7) bake1: vec2<f32>,
    @location(8) color_set1: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec4<f32>,
    @location(3) map1: vec2<f32>,
    @location(4) color_set1: vec4<f32>,
};

fn cv(i: u32) -> vec4<f32> {
    return material.custom_vector[i];
}

fn cf(i: u32) -> f32 {
    return material.custom_float[i / 4u][i % 4u];
}

fn cb(i: u32) -> bool {
    return material.custom_boolean[i / 4u][i % 4u] != 0u;
}

fn program_has(flag: u32) -> bool {
    return (material.flags.x & flag) != 0u;
}

fn reads_texture(slot: u32) -> bool {
    return (material.flags.y & (1u << slot)) != 0u;
}

// material_facts.md 4.3: u' = sx·(u − tx), v' = 1 − sy·(1 − v − ty).
fn transform_uv(uv: vec2<f32>, t: vec4<f32>) -> vec2<f32> {
    return vec2<f32>(t.x * (uv.x - t.z), 1.0 - t.y * (1.0 - uv.y - t.w));
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    var out: VertexOut;
    let world = mesh.model * vec4<f32>(in.position, 1.0);
    out.world_position = world.xyz;
    out.clip = frame.view_projection * world;
    out.normal = (mesh.normal_matrix * vec4<f32>(in.normal, 0.0)).xyz;
    out.tangent = vec4<f32>((mesh.model * vec4<f32>(in.tangent.xyz, 0.0)).xyz, in.tangent.w);
    out.map1 = in.map1;
    out.color_set1 = in.color_set1;
    return out;
}

// Guide, Specular Cube → RoughnessToLod.
fn roughness_to_lod(roughness: f32) -> f32 {
    let r = max(roughness, 0.01);
    let r2 = r * r;
    return log2((1.0 / r2) * 2.0 - 2.0) * -0.4545 + 4.0;
}

// Guide, NOR: tangent-space normal from the red/green channels (OpenGL Y+). The guide's
// `1 - x² + y²` is a typo; the unit-length z is sqrt(1 − x² − y²).
fn nor_normal(nor: vec2<f32>, n: vec3<f32>, t: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    let x = 2.0 * nor.x - 1.0;
    let y = 2.0 * nor.y - 1.0;
    let z = sqrt(max(1.0 - x * x - y * y, 0.0));
    return normalize(x * t + y * b + z * n);
}

// Guide, PRM → Specular: f0 = 0.2 · specular for non-metals, albedo for metals.
fn specular_f0(albedo: vec3<f32>, specular: f32, metalness: f32) -> vec3<f32> {
    return mix(vec3<f32>(specular * 0.2), albedo, metalness);
}

fn fresnel_schlick(cos_theta: f32, f0: vec3<f32>) -> vec3<f32> {
    return f0 + (vec3<f32>(1.0) - f0) * pow(1.0 - clamp(cos_theta, 0.0, 1.0), 5.0);
}

// GGX with the guide's squared roughness (PRM → Converting Roughness): alpha = max(r, 0.01)².
fn ggx_distribution(n_dot_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Anisotropic GGX (material_facts.md 6.3, CustomFloat10 = anisotropy).
fn ggx_anisotropic(n_dot_h: f32, t_dot_h: f32, b_dot_h: f32, roughness: f32, anisotropy: f32) -> f32 {
    let r = max(roughness, 0.01);
    let ax = max(r * r * (1.0 + anisotropy), 0.0001);
    let ay = max(r * r / (1.0 + anisotropy), 0.0001);
    let d = (t_dot_h * t_dot_h) / (ax * ax) + (b_dot_h * b_dot_h) / (ay * ay) + n_dot_h * n_dot_h;
    return 1.0 / (PI * ax * ay * d * d);
}

// Smith–Schlick visibility with k = alpha / 2, divided by 4·N·L·N·V.
fn smith_visibility(n_dot_l: f32, n_dot_v: f32, alpha: f32) -> f32 {
    let k = alpha * 0.5;
    let gl = n_dot_l / (n_dot_l * (1.0 - k) + k);
    let gv = n_dot_v / (n_dot_v * (1.0 - k) + k);
    return gl * gv / max(4.0 * n_dot_l * n_dot_v, 1e-4);
}

fn sh_ambient(n: vec3<f32>) -> vec3<f32> {
    let v = vec4<f32>(n, 1.0);
    return vec3<f32>(dot(v, frame.sh_red), dot(v, frame.sh_green), dot(v, frame.sh_blue));
}

// The game's screen-space error checkerboard: 16 px tiles of 8 px checks (material_facts.md 5.2).
fn checkerboard(position: vec2<f32>, color: vec3<f32>) -> vec4<f32> {
    let p = vec2<u32>(position) / 8u;
    if (((p.x + p.y) & 1u) == 0u) {
        return vec4<f32>(color, 1.0);
    }
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    if (program_has(PROGRAM_UNKNOWN)) {
        return checkerboard(in.clip.xy, vec3<f32>(1.0, 0.0, 0.0));
    }
    if ((material.flags.z & ~mesh.attributes.x) != 0u) {
        return checkerboard(in.clip.xy, vec3<f32>(1.0, 1.0, 0.0));
    }

    var uv = in.map1;
    if (program_has(PROGRAM_UV_TRANSFORM)) {
        uv = transform_uv(uv, cv(6u));
    }

    let col = textureSample(texture0, sampler0, uv);
    let nor = textureSample(texture4, sampler4, uv);
    let emi = textureSample(texture5, sampler5, uv);
    var prm = textureSample(texture6, sampler6, uv);
    if (program_has(PROGRAM_CONSTANT_PRM)) {
        prm = cv(47u);
    }

    // Frame: normal map, then the view and light vectors.
    var n = normalize(in.normal);
    if (!front) {
        n = -n;
    }
    let t = normalize(in.tangent.xyz - n * dot(n, in.tangent.xyz));
    // The game flips the generated bitangent (material_facts.md 4.1).
    let b = -cross(n, t) * in.tangent.w;
    if (reads_texture(4u)) {
        n = nor_normal(nor.xy, n, t, b);
    }
    let v = normalize(frame.eye.xyz - in.world_position);
    let l = normalize(frame.light_direction.xyz);
    let h = normalize(v + l);
    let n_dot_l_signed = dot(n, l);
    let n_dot_l = max(n_dot_l_signed, 0.0);
    let n_dot_v = max(dot(n, v), 1e-4);
    let n_dot_h = max(dot(n, h), 0.0);

    // PRM (guide, PRM): metalness, roughness, ambient occlusion, specular.
    var metalness = prm.r;
    let roughness = max(prm.g, 0.01);
    let ao = prm.b;
    var specular = prm.a;
    if (!cb(1u)) {
        // CustomBoolean1 off: the constant 0.16.
        specular = 0.16;
    }

    // Albedo with the CustomVector13 tint (guide, Model Brightness).
    var albedo = col.rgb * cv(13u).rgb;

    // Skin (guide, Skin Materials): PRM red is the mask, metalness is 0.
    var sss_blend = 0.0;
    var diffuse_shading = n_dot_l;
    if (program_has(PROGRAM_SKIN)) {
        sss_blend = cv(30u).x * metalness;
        metalness = 0.0;
        let skin_shading = clamp(n_dot_l_signed * cv(30u).y * 0.5 + 0.5, 0.0, 1.0);
        diffuse_shading = mix(n_dot_l, skin_shading, sss_blend);
    }
    let albedo_final = mix(albedo, cv(11u).rgb, sss_blend);

    // Diffuse: direct light and SH ambient (material_facts.md 6.2). The reference viewer's
    // second 1/π keeps the guide's observation that a 0.7 albedo reads as white on stage.
    var direct = vec3<f32>(0.0);
    if (program_has(PROGRAM_LIGHTING)) {
        direct = frame.light_color.rgb * albedo_final * diffuse_shading / PI;
    }
    var ambient = vec3<f32>(ao);
    if (program_has(PROGRAM_SH)) {
        ambient = ambient * sh_ambient(n);
    }
    ambient = ambient * albedo_final;
    var diffuse = (direct + ambient) * (1.0 - metalness) / PI;

    // Specular (guide, PRM and Specular Cube).
    let f0 = specular_f0(albedo_final, specular, metalness);
    let alpha_r = roughness * roughness;
    var spec = vec3<f32>(0.0);
    let cavity = nor.a;
    if (reads_texture(6u) || program_has(PROGRAM_CONSTANT_PRM)) {
        if (cb(3u) && program_has(PROGRAM_LIGHTING)) {
            var d = ggx_distribution(n_dot_h, alpha_r);
            if (program_has(PROGRAM_ANISOTROPIC)) {
                d = ggx_anisotropic(n_dot_h, dot(t, h), dot(b, h), roughness, cf(10u));
            }
            let f = fresnel_schlick(dot(h, v), f0);
            spec = spec + d * smith_visibility(n_dot_l, n_dot_v, alpha_r) * f * n_dot_l * frame.light_color.rgb;
        }
        if (cb(4u) && reads_texture(7u)) {
            // The game's cube lookup: reflect(V, N) with Y flipped (material_facts.md 6.3).
            var r = reflect(v, n);
            r.y = -r.y;
            let max_lod = f32(material.flags.w) - 1.0;
            let lod = clamp(roughness_to_lod(roughness), 0.0, max_lod);
            let env = textureSampleLevel(texture7, sampler7, r, lod).rgb;
            spec = spec + env * fresnel_schlick(n_dot_v, f0);
        }
        spec = spec * ao;
        if (reads_texture(4u)) {
            // NOR alpha is the cavity map: occludes specular, not ambient diffuse.
            spec = spec * cavity;
        }
    }

    // Emission (guide, Emi): Texture5 × CustomVector3, not affected by lighting.
    var emission = vec3<f32>(0.0);
    if (reads_texture(5u)) {
        emission = emi.rgb * cv(3u).rgb;
    }

    let flags = frame.flags.x;
    var color = vec3<f32>(0.0);
    if ((flags & RENDER_DIFFUSE) != 0u) {
        color = color + diffuse;
    }
    if ((flags & RENDER_SPECULAR) != 0u) {
        color = color + spec;
    }
    if ((flags & RENDER_EMISSION) != 0u) {
        color = color + emission;
    }
    color = color * cv(8u).rgb;

    // Alpha (guide, Transparency → Alpha Testing): floor by CustomVector0.x, test at 0.5.
    var alpha = max(col.a, cv(0u).x);
    if (program_has(PROGRAM_DISCARD) && alpha < 0.5) {
        discard;
    }
    alpha = clamp(alpha * cv(8u).a, 0.0, 1.0);
    if (program_has(PROGRAM_PREMULTIPLIED)) {
        color = color * alpha;
    }
    return vec4<f32>(color, alpha);
}
