// Model meshes: vertex stage and the shaded fragment (the guide's material model), plus the
// debug views. Formula functions live in material_model.wgsl, the bindings in
// model_bindings.wgsl.

#import smush::common::PI
#import smush::frame::{TRANSITION_NONE, TRANSITION_DITTO, RENDER_DIFFUSE, RENDER_SPECULAR, RENDER_EMISSION, RENDER_RIM, RENDER_VERTEX_COLOR, RENDER_VERTEX_COLOR_SCALE, RENDER_SHADOWS, DEBUG_SHADED, DEBUG_BASIC, DEBUG_NORMALS, DEBUG_BITANGENTS, DEBUG_UNLIT, DEBUG_ALBEDO, DEBUG_POSITION0, DEBUG_NORMAL0, DEBUG_TANGENT0, DEBUG_COMPLEXITY, DEBUG_TEXTURE, DEBUG_UV, DEBUG_COLOR_SET, DEBUG_COLOR_SET_RAW}
#import smush::mesh::ATTR_COLOR_SET1
#import smush::material::{PROGRAM_DISCARD, PROGRAM_PREMULTIPLIED, PROGRAM_RECEIVES_SHADOW, PROGRAM_SH, PROGRAM_LIGHTING, PROGRAM_ANISOTROPIC_ROTATION, PROGRAM_UNKNOWN, PROGRAM_SKIN, PROGRAM_ANISOTROPIC, PROGRAM_UV_TRANSFORM, PROGRAM_CONSTANT_PRM, PROGRAM_RIM, PROGRAM_ALPHA_FLOOR, PROGRAM_ANGLE_FADE, PROGRAM_ALPHA_OVERRIDE, PROGRAM_DUAL_NORMAL, PROGRAM_SPRITE_SHEET, PROGRAM_UV_TRANSFORM2, PROGRAM_UV_TRANSFORM3, PROGRAM_UNLIT}
#import smush::material_model::{transform_uv, scrolled, sprite_sheet_uv, scale_color_set, blend_layer, layer_factor, roughness_to_lod, nor_tangent_normal, combine_dual_nor, prm_specular, specular_f0, fresnel_schlick, ggx_distribution, ggx_anisotropic, smith_visibility, skin_shading, diffuse_direct, rim_light, angle_fade_alpha, transition_factor}
#import smush::model_bindings::{frame, mesh, material, texture0, texture1, texture2, texture3, texture4, texture5, texture6, texture7, texture8, texture9, texture10, texture11, texture12, texture13, texture14, texture16, sampler0, sampler1, sampler2, sampler3, sampler4, sampler5, sampler6, sampler7, sampler8, sampler9, sampler10, sampler11, sampler12, sampler13, sampler14, sampler16, cv, cf, cb, lod_bias, program_has, requires_attribute, render_has, texture_channels, read_channels, shadow_at, mesh_light}

// The textures the pipeline's program family reads (a pipeline-overridable constant, one
// pipeline per set): the sampling code of every other slot compiles away, which is most of
// llvmpipe's JIT time. The material's own bits still decide at run time.
@id(0) override TEXTURES_READ: u32 = 0x1ffffu;

fn reads_texture(slot: u32) -> bool {
    return (TEXTURES_READ & material.flags.y & (1u << slot)) != 0u;
}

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
    @location(9) color_set2: vec4<f32>,
    @location(10) color_set3: vec4<f32>,
    @location(11) color_set4: vec4<f32>,
    @location(12) color_set5: vec4<f32>,
    @location(13) color_set6: vec4<f32>,
    @location(14) color_set7: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec4<f32>,
    // map1, uvSet
    @location(3) uv01: vec4<f32>,
    // uvSet1, uvSet2
    @location(4) uv23: vec4<f32>,
    // bake1, unused
    @location(5) uv4: vec4<f32>,
    @location(6) object_position: vec3<f32>,
    @location(7) color_set1: vec4<f32>,
    @location(8) color_set2: vec4<f32>,
    @location(9) color_set3: vec4<f32>,
    @location(10) color_set4: vec4<f32>,
    @location(11) color_set5: vec4<f32>,
    @location(12) color_set6: vec4<f32>,
    @location(13) color_set7: vec4<f32>,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    var out: VertexOut;
    let world = mesh.model * vec4<f32>(in.position, 1.0);
    out.world_position = world.xyz;
    out.object_position = in.position;
    out.clip = frame.view_projection * world;
    // CustomFloat16: depth offset used for sorting, as the reference viewer applies it
    // (material_facts.md 1.2).
    out.clip.z = out.clip.z - cf(16u) / max(out.clip.w, 1e-5);
    out.normal = (mesh.normal_matrix * vec4<f32>(in.normal, 0.0)).xyz;
    out.tangent = vec4<f32>((mesh.model * vec4<f32>(in.tangent.xyz, 0.0)).xyz, in.tangent.w);
    out.uv01 = vec4<f32>(in.map1, in.uv_set);
    out.uv23 = vec4<f32>(in.uv_set1, in.uv_set2);
    out.uv4 = vec4<f32>(in.bake1, 0.0, 0.0);
    out.color_set1 = in.color_set1;
    out.color_set2 = in.color_set2;
    out.color_set3 = in.color_set3;
    out.color_set4 = in.color_set4;
    out.color_set5 = in.color_set5;
    out.color_set6 = in.color_set6;
    out.color_set7 = in.color_set7;
    return out;
}

fn sh_ambient(n: vec3<f32>) -> vec3<f32> {
    let v = vec4<f32>(n, 1.0);
    return vec3<f32>(dot(v, frame.sh_red), dot(v, frame.sh_green), dot(v, frame.sh_blue));
}

// The error checkerboard's bright checks: just under the knee of the guide's bloom threshold
// (component max 0.4625 blooms nothing), so with bloom on it still reads as a checkerboard
// instead of glowing into a solid disc (issue 25).
const CHECKER_LEVEL: f32 = 0.45;

// The game's screen-space error checkerboard: 16 px tiles of 8 px checks (material_facts.md 5.2).
fn checkerboard(position: vec2<f32>, color: vec3<f32>) -> vec4<f32> {
    let p = vec2<u32>(position) / 8u;
    if (((p.x + p.y) & 1u) == 0u) {
        return vec4<f32>(color * CHECKER_LEVEL, 1.0);
    }
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}

// A colour set as the shader uses it: scaled (unless scaling is off), neutral when the mesh
// lacks it or vertex colour is off.
fn color_set(which: u32, raw: vec4<f32>) -> vec4<f32> {
    let neutral = select(vec4<f32>(0.0), vec4<f32>(1.0), which == 1u || which == 2u || which == 3u);
    let present = (mesh.attributes.x & (ATTR_COLOR_SET1 << (which - 1u))) != 0u;
    if (!present || !render_has(RENDER_VERTEX_COLOR)) {
        return neutral;
    }
    if (render_has(RENDER_VERTEX_COLOR_SCALE)) {
        return scale_color_set(which, raw);
    }
    return raw;
}

fn uv_pattern(uv: vec2<f32>) -> vec4<f32> {
    let cell = vec2<i32>(floor(uv * 8.0));
    let check = f32((cell.x + cell.y) & 1);
    return vec4<f32>(fract(uv.x), fract(uv.y), 0.25 + 0.5 * check, 1.0);
}

fn channel_mask(color: vec4<f32>) -> vec4<f32> {
    let m = frame.flags.w;
    if (m == 15u || m == 0u) {
        return color;
    }
    // One channel: show it as grey. Several: keep those, zero the rest.
    if (m == 1u || m == 2u || m == 4u || m == 8u) {
        let c = dot(color, vec4<f32>(f32(m & 1u), f32((m >> 1u) & 1u), f32((m >> 2u) & 1u), f32((m >> 3u) & 1u)));
        return vec4<f32>(c, c, c, 1.0);
    }
    return vec4<f32>(color.rgb * vec3<f32>(f32(m & 1u), f32((m >> 1u) & 1u), f32((m >> 2u) & 1u)), select(1.0, color.a, (m & 8u) != 0u));
}

struct Transition {
    albedo: vec3<f32>,
    // metalness, roughness, specular; negative = unchanged
    prm: vec3<f32>,
};

fn transition_material(kind: u32) -> Transition {
    // Guide + material_facts.md 8 (reference-viewer values where the guide has ???).
    switch kind {
        case 1u: {
            return Transition(vec3<f32>(0.758027, 0.115859, 0.04), vec3<f32>(0.0, 0.2, 0.16));
        }
        case 2u: {
            return Transition(vec3<f32>(0.257), vec3<f32>(1.0, 0.3, 0.0));
        }
        case 3u: {
            return Transition(vec3<f32>(0.382, 0.304, 0.023), vec3<f32>(1.0, 0.3, 0.0));
        }
        default: {
            return Transition(vec3<f32>(0.1694, 0.0924, 0.2002), vec3<f32>(1.0, 0.75, 0.16));
        }
    }
}

// Samples TextureN only when the program reads it (or a debug view wants it): lavapipe pays
// for every sample, and unread slots would only give neutral values anyway.
fn sample_slot(slot: u32, t: texture_2d<f32>, s: sampler, uv: vec2<f32>, neutral: vec4<f32>, always: bool) -> vec4<f32> {
    if (always || reads_texture(slot)) {
        return read_channels(slot, textureSampleBias(t, s, uv, lod_bias(slot)), neutral);
    }
    return neutral;
}

// The shaded colour. `fs_main` passes the constant DEBUG_SHADED so the compiler drops the debug
// views from the shaded pipeline; `fs_debug` passes the frame's mode.
@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    return hover_tint(shade(in, front, DEBUG_SHADED));
}

@fragment
fn fs_debug(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    return hover_tint(shade(in, front, frame.flags.y));
}

// Not the game's: the viewer tints the meshes of the material under the pointer in its list
// (material.info.y, 0 outside the viewer). Alpha is raised too so a faint transparent mesh shows.
fn hover_tint(c: vec4<f32>) -> vec4<f32> {
    let t = 0.5 * material.info.y;
    return vec4<f32>(mix(c.rgb, vec3<f32>(1.0, 0.75, 0.0), t), max(c.a, t));
}

fn shade(in: VertexOut, front: bool, mode: u32) -> vec4<f32> {
    let all_slots = mode != DEBUG_SHADED;
    if (program_has(PROGRAM_UNKNOWN)) {
        return checkerboard(in.clip.xy, vec3<f32>(1.0, 0.0, 0.0));
    }
    if ((material.flags.z & ~mesh.attributes.x) != 0u) {
        return checkerboard(in.clip.xy, vec3<f32>(1.0, 1.0, 0.0));
    }
    let seconds = frame.eye.w;

    // UV sets with their transforms (material_facts.md 4.3).
    var uv0 = in.uv01.xy;
    if (program_has(PROGRAM_UV_TRANSFORM)) {
        uv0 = transform_uv(uv0, scrolled(cv(6u), cb(5u), seconds));
    }
    if (program_has(PROGRAM_SPRITE_SHEET)) {
        uv0 = sprite_sheet_uv(uv0, cv(18u), cb(9u), floor(seconds * 60.0));
    }
    var uv1 = in.uv01.zw;
    if (program_has(PROGRAM_UV_TRANSFORM2)) {
        uv1 = transform_uv(uv1, scrolled(cv(31u), cb(6u), seconds));
    }
    var uv2 = in.uv23.xy;
    var uv3 = in.uv23.zw;
    if (program_has(PROGRAM_UV_TRANSFORM3)) {
        // The reference viewer reuses CustomVector32 for uvSet2.
        uv2 = transform_uv(uv2, scrolled(cv(32u), cb(7u), seconds));
        uv3 = transform_uv(uv3, scrolled(cv(32u), cb(7u), seconds));
    }
    let bake = in.uv4.xy;

    let cs1 = color_set(1u, in.color_set1);
    let cs2 = color_set(2u, in.color_set2);
    let cs3 = color_set(3u, in.color_set3);
    let cs5 = color_set(5u, in.color_set5);

    // Frame: geometric normal, tangent, the game's flipped bitangent (material_facts.md 4.1).
    var n = normalize(in.normal);
    if (!front) {
        n = -n;
    }
    // The geometric normal: the shadow lookup's offset follows the surface, not the NOR map.
    let n_geometric = n;
    var t = normalize(in.tangent.xyz - n * dot(n, in.tangent.xyz));
    var b = -cross(n, t) * in.tangent.w;

    // Textures. Channels a program never reads take neutral values.
    var col = sample_slot(0u, texture0, sampler0, uv0, vec4<f32>(1.0), all_slots);
    let col2 = sample_slot(1u, texture1, sampler1, uv1, vec4<f32>(0.0), all_slots);
    var nor = sample_slot(4u, texture4, sampler4, uv0, vec4<f32>(0.5, 0.5, 1.0, 1.0), all_slots);
    if (program_has(PROGRAM_DUAL_NORMAL)) {
        let nor2 = textureSampleBias(texture4, sampler4, transform_uv(in.uv01.xy, cv(34u)), lod_bias(4u));
        nor = vec4<f32>(combine_dual_nor(nor.xy, nor2.xy), nor.zw);
    }
    let emi = sample_slot(5u, texture5, sampler5, uv0, vec4<f32>(0.0, 0.0, 0.0, 1.0), all_slots);
    let emi2 = sample_slot(14u, texture14, sampler14, uv1, vec4<f32>(0.0), all_slots);
    var prm = sample_slot(6u, texture6, sampler6, uv0, vec4<f32>(0.0, 1.0, 1.0, 0.16), all_slots);
    if (program_has(PROGRAM_CONSTANT_PRM)) {
        // CustomVector47: only the components the program reads replace the texture.
        let bits = material.channels.w;
        let mask = vec4<f32>(f32(bits & 1u), f32((bits >> 1u) & 1u), f32((bits >> 2u) & 1u), f32((bits >> 3u) & 1u));
        prm = mix(prm, cv(47u), mask);
    }
    let baked_ao = sample_slot(3u, texture3, sampler3, bake, vec4<f32>(1.0), all_slots);
    let baked_light = sample_slot(9u, texture9, sampler9, bake, vec4<f32>(0.0, 0.0, 0.0, 1.0), all_slots);
    let diffuse1 = sample_slot(10u, texture10, sampler10, uv0, vec4<f32>(0.0), all_slots);
    let diffuse2 = sample_slot(11u, texture11, sampler11, uv1, vec4<f32>(0.0), all_slots);
    let diffuse3 = sample_slot(12u, texture12, sampler12, uv2, vec4<f32>(0.0), all_slots);
    // Texture13, the projection light map, multiplies specular (material_facts.md 2.1). Its
    // projection of the vertex positions is undocumented; map1 is used instead.
    let projection_light = sample_slot(13u, texture13, sampler13, uv0, vec4<f32>(1.0), all_slots);

    if (reads_texture(4u)) {
        let tn = nor_tangent_normal(nor.xy);
        n = normalize(tn.x * t + tn.y * b + tn.z * n);
    }
    // Hair with rotation (anisotropic_rotation programs): PRM alpha rotates the tangent.
    if (program_has(PROGRAM_ANISOTROPIC_ROTATION)) {
        let p = 2.0 * prm.a - 1.0;
        t = normalize(p * t + sqrt(max(1.0 - p * p, 0.0)) * b);
        b = normalize(cross(n, t));
    }
    let v = normalize(frame.eye.xyz - in.world_position);
    // The light of the mesh's light set (LightChr for fighters, LightStg i for stage models).
    let light = mesh_light();
    let l = normalize(light.direction.xyz);
    let h = normalize(v + l);
    let n_dot_l_signed = dot(n, l);
    let n_dot_l = max(n_dot_l_signed, 0.0);
    let n_dot_v = max(dot(n, v), 1e-4);
    let n_dot_h = max(dot(n, h), 0.0);
    // The game's cube lookup: reflect(V, N) with Y flipped (material_facts.md 6.3).
    var r = reflect(v, n);
    r.y = -r.y;

    // Albedo layers (guide, colorSet5 → Texture Blend): Texture1 over Texture0 by colorSet5.a
    // (×3) when the program reads colorSet5, else by its own alpha; diffuse layers likewise
    // (Texture10 masked by colorSet5 red). A layer whose alpha the program never reads applies
    // fully (`layer_factor`).
    let uses_cs5 = requires_attribute(ATTR_COLOR_SET1 << 4u);
    if (reads_texture(1u)) {
        let f = layer_factor(col2.a, texture_channels(1u), cs5.a, uses_cs5);
        col = vec4<f32>(blend_layer(col.rgb, col2.rgb, f, cb(11u)), col.a);
    }
    if (reads_texture(10u)) {
        let f = layer_factor(diffuse1.a, texture_channels(10u), cs5.r, uses_cs5);
        col = vec4<f32>(blend_layer(col.rgb, diffuse1.rgb, f, cb(11u)), col.a);
    }
    if (reads_texture(11u)) {
        let f = layer_factor(diffuse2.a, texture_channels(11u), 0.0, false);
        col = vec4<f32>(blend_layer(col.rgb, diffuse2.rgb, f, cb(11u)), col.a);
    }
    if (reads_texture(12u)) {
        // Texture12 keeps its own alpha (docs/design.md, Layers).
        col = vec4<f32>(blend_layer(col.rgb, diffuse3.rgb, diffuse3.a, cb(11u)), col.a);
    }
    if (reads_texture(8u)) {
        // Diffuse cube (guide, Diffuse Cube): replaces the albedo colour.
        col = vec4<f32>(textureSampleLevel(texture8, sampler8, r, lod_bias(8u)).rgb, col.a);
    }

    // PRM (guide, PRM).
    var metalness = prm.r;
    var roughness = prm.g;
    let ao = prm.b;
    var specular = prm_specular(prm.a, cb(1u), program_has(PROGRAM_ANISOTROPIC_ROTATION));
    var albedo = col.rgb * cv(13u).rgb;

    // Material transitions: blend the inputs, not the shaded colours (guide, Material Transitions).
    let kind = frame.flags.z;
    if (kind != TRANSITION_NONE) {
        var f = transition_factor(nor.b, frame.params.x);
        if (kind == TRANSITION_DITTO) {
            // Ditto does not use the NOR blue step.
            f = frame.params.x;
        }
        let tm = transition_material(kind);
        albedo = mix(albedo, tm.albedo, f);
        metalness = mix(metalness, tm.prm.x, f);
        roughness = mix(roughness, tm.prm.y, f);
        specular = mix(specular, tm.prm.z, f);
    }
    roughness = max(roughness, 0.01);

    // Skin (guide, Skin Materials).
    var sss_blend = 0.0;
    var wrap = 0.0;
    if (program_has(PROGRAM_SKIN)) {
        sss_blend = cv(30u).x * metalness;
        wrap = cv(30u).y;
        metalness = 0.0;
    }
    let albedo_final = mix(albedo, cv(11u).rgb, sss_blend);

    // Variance shadow map (material_facts.md 6.7) for programs that receive shadows.
    var shadow = 1.0;
    if (program_has(PROGRAM_RECEIVES_SHADOW) && render_has(RENDER_SHADOWS)) {
        shadow = shadow_at(in.world_position, n_geometric);
    }

    // Diffuse (material_facts.md 6.2).
    var direct = vec3<f32>(0.0);
    if (program_has(PROGRAM_LIGHTING)) {
        direct = diffuse_direct(light.color.rgb, albedo_final, skin_shading(n_dot_l_signed, sss_blend, wrap)) * shadow;
    }
    // Programs without SH ambient get none (their ambient comes from baked maps, if any).
    var ambient_light = vec3<f32>(0.0);
    if (program_has(PROGRAM_SH)) {
        ambient_light = sh_ambient(n);
    }
    if (reads_texture(2u)) {
        // Irradiance cube (Texture2) in place of the SH ambient.
        ambient_light = textureSampleLevel(texture2, sampler2, vec3<f32>(n.x, -n.y, n.z), lod_bias(2u)).rgb;
    }
    var ambient = ambient_light * ao * baked_ao.rgb;
    if (reads_texture(9u)) {
        // Baked lighting: RGB × 8 adds to ambient (not reduced by PRM AO), alpha masks direct.
        direct = direct * baked_light.a;
        ambient = ambient + baked_light.rgb * 8.0;
    }
    ambient = ambient * albedo_final / PI;
    var diffuse = (direct + ambient) * (1.0 - metalness);
    if (program_has(PROGRAM_UNLIT)) {
        // No light input at all (skyboxes, stage backgrounds): the game shows the albedo
        // (guide, Diffuse Cube: "the final color is mostly determined by the cube map color";
        // Emi, Shadeless Materials). The shaded formula would give black.
        diffuse = albedo_final * (1.0 - metalness);
    }
    if (requires_attribute(ATTR_COLOR_SET1 << 1u)) {
        // colorSet2: baked vertex light (rgb² × 7).
        diffuse = diffuse * cs2.rgb;
    }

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
            spec = spec + d * smith_visibility(n_dot_l, n_dot_v, alpha_r) * f * n_dot_l * light.color.rgb * shadow;
        }
        if (cb(4u) && reads_texture(7u)) {
            let max_lod = f32(material.flags.w) - 1.0;
            // Explicit levels take the sampler's LOD bias too, as on the hardware.
            let lod = clamp(roughness_to_lod(roughness) + lod_bias(7u), 0.0, max_lod);
            // The stage scales the cube (g_IBL_ColorGain × g_IBL_Scale; 1 without a stage). The
            // 0.5 is the reference viewer's, and the scene's half scale that the guide's
            // post-processing (×2 in linear) undoes: see docs/design.md, Shading choices.
            spec = spec + 0.5 * textureSampleLevel(texture7, sampler7, r, lod).rgb * frame.ibl_gain.rgb * fresnel_schlick(n_dot_v, f0);
        }
        // AO and the NOR cavity occlude specular (guide, PRM and NOR).
        spec = spec * ao * cavity * projection_light.rgb;
    }

    // Emission (guide, Emi): Texture5 (+ Texture14 layer) × CustomVector3, unlit.
    var emission = vec4<f32>(0.0, 0.0, 0.0, 1.0);
    if (reads_texture(5u)) {
        emission = emi;
        if (reads_texture(14u)) {
            emission = vec4<f32>(blend_layer(emi.rgb, emi2.rgb, layer_factor(emi2.a, texture_channels(14u), cs5.a, uses_cs5), false), emi.a);
        }
        // Half, in the scene's scale: the guide's post-processing doubles linear colour
        // (1.3703^2.2 = 2), and with CustomVector3 = 1 the texel colour is what reaches the
        // screen (guide, Emi).
        emission = emission * cv(3u) * vec4<f32>(0.5, 0.5, 0.5, 1.0);
    }

    var color = vec3<f32>(0.0);
    if (render_has(RENDER_DIFFUSE)) {
        color = color + diffuse;
    }
    if (render_has(RENDER_SPECULAR)) {
        color = color + spec;
    }
    if (render_has(RENDER_EMISSION)) {
        color = color + emission.rgb;
    }
    if (program_has(PROGRAM_RIM) && render_has(RENDER_RIM)) {
        let rim = rim_light(cv(14u), frame.fresnel_color, albedo_final, cf(8u), sh_ambient(n), n_dot_v, n_dot_l, shadow * cavity);
        color = mix(color, rim.rgb, rim.a);
    }
    // colorSet1/3 multiply colour and alpha, only for programs that read them.
    let vc1 = select(vec4<f32>(1.0), cs1, requires_attribute(ATTR_COLOR_SET1));
    let vc3 = select(vec4<f32>(1.0), cs3, requires_attribute(ATTR_COLOR_SET1 << 2u));
    color = color * cv(8u).rgb * vc1.rgb * vc3.rgb;

    // Alpha (guide, Transparency; material_facts.md 6.6).
    var alpha = col.a * emission.a;
    if (program_has(PROGRAM_ALPHA_FLOOR)) {
        alpha = max(alpha, cv(0u).x);
    }
    if (program_has(PROGRAM_DISCARD) && alpha < 0.5) {
        discard;
    }
    alpha = alpha * cv(8u).a * vc1.a * vc3.a;
    if (program_has(PROGRAM_ANGLE_FADE)) {
        alpha = angle_fade_alpha(n_dot_v, cf(19u), f0.x);
    }
    alpha = clamp(alpha, 0.0, 1.0);
    if (program_has(PROGRAM_PREMULTIPLIED)) {
        color = color * alpha;
    }
    if (program_has(PROGRAM_ALPHA_OVERRIDE) && cb(2u)) {
        alpha = 0.0;
    }

    if (mode == DEBUG_SHADED) {
        return channel_mask(vec4<f32>(color, alpha));
    }
    var out = vec4<f32>(0.0, 0.0, 0.0, 1.0);
    switch mode {
        case 1u: {
            // Basic: white Lambert + ambient, no textures.
            out = vec4<f32>(vec3<f32>(0.2 + 0.8 * n_dot_l), 1.0);
        }
        case 2u: {
            out = vec4<f32>(n * 0.5 + 0.5, 1.0);
        }
        case 3u: {
            out = vec4<f32>(b * 0.5 + 0.5, 1.0);
        }
        case 4u: {
            out = vec4<f32>(albedo_final + emission.rgb, 1.0);
        }
        case 5u: {
            out = vec4<f32>(albedo_final, 1.0);
        }
        case 6u: {
            out = vec4<f32>(in.object_position * 0.5 + 0.5, 1.0);
        }
        case 7u: {
            out = vec4<f32>(normalize(in.normal) * 0.5 + 0.5, 1.0);
        }
        case 8u: {
            out = vec4<f32>(normalize(in.tangent.xyz) * 0.5 + 0.5, 1.0);
        }
        case 9u: {
            let c = material.info.x;
            out = vec4<f32>(clamp(vec3<f32>(2.0 * c, 2.0 - 2.0 * c, 0.0), vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
        }
        case 16u: { out = col; }
        case 17u: { out = col2; }
        case 18u: { out = textureSampleLevel(texture2, sampler2, r, 0.0); }
        case 19u: { out = baked_ao; }
        case 20u: { out = nor; }
        case 21u: { out = emi; }
        case 22u: { out = prm; }
        case 23u: { out = textureSampleLevel(texture7, sampler7, r, 0.0); }
        case 24u: { out = textureSampleLevel(texture8, sampler8, r, 0.0); }
        case 25u: { out = baked_light; }
        case 26u: { out = diffuse1; }
        case 27u: { out = diffuse2; }
        case 28u: { out = diffuse3; }
        case 29u: { out = projection_light; }
        case 30u: { out = emi2; }
        case 32u: { out = textureSampleLevel(texture16, sampler16, uv0, 0.0); }
        case 40u: { out = uv_pattern(in.uv01.xy); }
        case 41u: { out = uv_pattern(in.uv01.zw); }
        case 42u: { out = uv_pattern(in.uv23.xy); }
        case 43u: { out = uv_pattern(in.uv23.zw); }
        case 44u: { out = uv_pattern(in.uv4.xy); }
        case 48u: { out = cs1; }
        case 49u: { out = cs2; }
        case 50u: { out = cs3; }
        case 51u: { out = color_set(4u, in.color_set4); }
        case 52u: { out = cs5; }
        case 53u: { out = color_set(6u, in.color_set6); }
        case 54u: { out = color_set(7u, in.color_set7); }
        case 56u: { out = in.color_set1; }
        case 57u: { out = in.color_set2; }
        case 58u: { out = in.color_set3; }
        case 59u: { out = in.color_set4; }
        case 60u: { out = in.color_set5; }
        case 61u: { out = in.color_set6; }
        case 62u: { out = in.color_set7; }
        default: { out = vec4<f32>(color, alpha); }
    }
    // Debug views are opaque so every channel (alpha too, through the mask) is visible.
    return vec4<f32>(channel_mask(out).rgb, 1.0);
}
