// The game's material model as small functions. Each has a CPU twin in src/twin.rs with the
// same name; tests render with it and compare.
#define_import_path smush::material_model

#import smush::common::PI

// material_facts.md 4.3: u' = sx·(u − tx), v' = 1 − sy·(1 − v − ty).
fn transform_uv(uv: vec2<f32>, t: vec4<f32>) -> vec2<f32> {
    return vec2<f32>(t.x * (uv.x - t.z), 1.0 - t.y * (1.0 - uv.y - t.w));
}

// CustomBoolean5/6/7: the translation scrolls with elapsed time (material_facts.md 4.3).
fn scrolled(t: vec4<f32>, scroll: bool, seconds: f32) -> vec4<f32> {
    if (scroll) {
        return vec4<f32>(t.xy, t.zw * seconds);
    }
    return t;
}

// Sprite sheets, CustomVector18 = (columns, rows, frames per sprite, sprite count), map1 only
// (material_facts.md 4.3). CustomBoolean9 selects sprite CV18.z instead of animating.
fn sprite_sheet_uv(uv: vec2<f32>, sheet: vec4<f32>, select_mode: bool, frame_index: f32) -> vec2<f32> {
    let cols = max(round(sheet.x), 1.0);
    let rows = max(round(sheet.y), 1.0);
    let fps = max(round(sheet.z), 1.0);
    let count = max(round(sheet.w), 1.0);
    var out = uv;
    var index = 0.0;
    if (select_mode) {
        out = out / vec2<f32>(cols, rows);
        index = (fps - 1.0) % count;
    } else {
        index = floor(frame_index / fps) % count;
    }
    out.x = out.x + (index % cols) / cols;
    out.y = out.y + floor(index / cols) / rows;
    return out;
}

// Vertex colour scale per colour set (guide, Vertex Color; material_facts.md 4.2). colorSet2 is
// squared then scaled by 7. colorSet6 uses the documented 1 (the reference viewer uses 3).
fn scale_color_set(which: u32, raw: vec4<f32>) -> vec4<f32> {
    switch which {
        case 1u, 3u, 4u: {
            return raw * 2.0;
        }
        case 2u: {
            return vec4<f32>(raw.rgb * raw.rgb * 7.0, raw.a);
        }
        case 5u: {
            return raw * 3.0;
        }
        default: {
            return raw;
        }
    }
}

// Layer blending (guide, colorSet5 → Texture Blend): mix by a factor, or add when
// CustomBoolean11 is set.
fn blend_layer(base: vec3<f32>, layer: vec3<f32>, factor: f32, additive: bool) -> vec3<f32> {
    if (additive) {
        return base + layer * factor;
    }
    return mix(base, layer, clamp(factor, 0.0, 1.0));
}

// The factor a layer blends by (guide, colorSet5 → Texture Blend): the colorSet5 mask when the
// program reads colorSet5, else the layer's alpha when the program reads that channel, else 1
// when it reads the layer's colour (a program that never samples the alpha applies the layer
// fully), else 0. `channels` is the program's read mask of the layer texture.
fn layer_factor(alpha: f32, channels: vec4<f32>, mask: f32, masked: bool) -> f32 {
    if (masked) {
        return mask;
    }
    if (channels.a != 0.0) {
        return alpha;
    }
    return select(0.0, 1.0, any(channels.rgb != vec3<f32>(0.0)));
}

// Guide, Specular Cube → RoughnessToLod.
fn roughness_to_lod(roughness: f32) -> f32 {
    let r = max(roughness, 0.01);
    let r2 = r * r;
    return log2((1.0 / r2) * 2.0 - 2.0) * -0.4545 + 4.0;
}

// Guide, NOR: normal map red/green are tangent-space X+/Y+ (OpenGL). The guide's
// `1 - x² + y²` is a typo; the unit-length z is sqrt(1 − x² − y²).
fn nor_tangent_normal(nor: vec2<f32>) -> vec3<f32> {
    let x = 2.0 * nor.x - 1.0;
    let y = 2.0 * nor.y - 1.0;
    return vec3<f32>(x, y, sqrt(max(1.0 - x * x - y * y, 0.0)));
}

// The second ("dual") normal sample of water-like materials: nor = nor1 + nor2 − 1
// (material_facts.md 9.2).
fn combine_dual_nor(nor1: vec2<f32>, nor2: vec2<f32>) -> vec2<f32> {
    return nor1 + nor2 - vec2<f32>(1.0);
}

// The specular input (guide, PRM → Specular; Hair Materials → Anisotropic Rotation): PRM alpha,
// unless CustomBoolean1 is off or the program uses PRM alpha as the anisotropic rotation
// instead; then the guide's recommended 0.16.
fn prm_specular(prm_a: f32, use_prm_alpha: bool, anisotropic_rotation: bool) -> f32 {
    if (use_prm_alpha && !anisotropic_rotation) {
        return prm_a;
    }
    return 0.16;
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

// Anisotropic GGX (guide, Hair Materials; CustomFloat10 = anisotropy, 0 = round).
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

// Guide, Skin Materials: CustomVector30.x × PRM red is the blend, CustomVector30.y the wrap.
fn skin_shading(n_dot_l: f32, sss_blend: f32, wrap: f32) -> f32 {
    let skin = clamp(n_dot_l * wrap * 0.5 + 0.5, 0.0, 1.0);
    return mix(max(n_dot_l, 0.0), skin, sss_blend);
}

// Direct diffuse with the reference viewer's two 1/π factors (see docs/design.md).
fn diffuse_direct(light: vec3<f32>, albedo: vec3<f32>, shading: f32) -> vec3<f32> {
    return light * albedo * shading / (PI * PI);
}

// Rim light (material_facts.md 6.4): CustomVector14 colour/blend, CustomFloat8 albedo tint,
// `fresnel` = the stage's g_fresnelColor (scene CustomVector8; 1 without a stage). Returns (rim
// colour, blend weight).
fn rim_light(rim: vec4<f32>, fresnel: vec4<f32>, albedo: vec3<f32>, tint: f32, ambient: vec3<f32>, n_dot_v: f32, n_dot_l: f32, occlusion: f32) -> vec4<f32> {
    let color = rim.rgb * fresnel.rgb * ambient * clamp(mix(vec3<f32>(1.0), albedo, tint), vec3<f32>(0.0), vec3<f32>(1.0));
    let w = pow(1.0 - clamp(n_dot_v, 0.0, 1.0), 5.0) * fresnel.a * rim.a * 0.6 * occlusion * max(n_dot_l, 0.0);
    return vec4<f32>(color, clamp(w, 0.0, 1.0));
}

// CustomFloat19 angle fade (material_facts.md 6.6): an IOR-like value n = CF19 + 1; the alpha
// becomes the Fresnel reflectance, at least the specular f0.
fn angle_fade_alpha(n_dot_v: f32, cf19: f32, f0: f32) -> f32 {
    let n = cf19 + 1.0;
    let f0_ior = pow((1.0 - n) / (1.0 + n), 2.0);
    return max(f0_ior + (1.0 - f0_ior) * pow(1.0 - clamp(n_dot_v, 0.0, 1.0), 5.0), f0);
}

// Guide, Material Transitions: a hard step on NOR blue.
fn transition_factor(nor_b: f32, threshold: f32) -> f32 {
    if (nor_b >= 1.0 - threshold) {
        return 1.0;
    }
    return 0.0;
}
