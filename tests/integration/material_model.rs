//! Every material-model formula on the GPU against its CPU twin (src/twin.rs): tiny scenes of a
//! camera-facing quad under a known light, pixels read back from the HDR target.
use crate::common::*;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::load::demo::{col_texture, quad};
use smush_viewer::load::program_params::fill_program_params;
use smush_viewer::scene::material::{MagFilter, MinFilter, SamplerData, WrapMode};
use smush_viewer::scene::params::{cb, cf, cv, TextureSlot};
use smush_viewer::scene::settings::srgb_to_linear;
use smush_viewer::scene::{
    DebugMode, Material, Mesh, RenderPass, RenderSettings, Scene, ShaderLabel, TextureData,
    TextureDimension, TextureFormat, Transition,
};
use smush_viewer::twin;

const W: u32 = 16;

/// A 1×1 Rgba16Float texture: exact values, no sRGB or 8-bit rounding.
pub(crate) fn float_texture(scene: &mut Scene, name: &str, v: [f32; 4]) -> String {
    let data = v
        .iter()
        .flat_map(|c| half::f16::from_f32(*c).to_le_bytes())
        .collect();
    scene.add_texture(
        name,
        TextureData {
            width: 1,
            height: 1,
            depth_or_layers: 1,
            mip_count: 1,
            format: TextureFormat::Rgba16Float,
            dimension: TextureDimension::D2,
            data,
        },
    );
    name.to_string()
}

/// A 64×64 unorm gradient: r = x / 63, g = y / 63.
fn gradient_texture(scene: &mut Scene) -> String {
    let mut data = Vec::new();
    for y in 0..64u32 {
        for x in 0..64u32 {
            data.extend_from_slice(&[(x * 255 / 63) as u8, (y * 255 / 63) as u8, 0, 255]);
        }
    }
    scene.add_texture("gradient", TextureData::from_rgba8(64, 64, data, false));
    "gradient".into()
}

fn nearest_repeat() -> SamplerData {
    SamplerData {
        wraps: WrapMode::Repeat,
        wrapt: WrapMode::Repeat,
        wrapr: WrapMode::Repeat,
        min_filter: MinFilter::Nearest,
        mag_filter: MagFilter::Nearest,
        ..SamplerData::default()
    }
}

fn material(program: &str, pass: RenderPass) -> Material {
    let mut m = Material::new("m", ShaderLabel::new(program, pass));
    fill_program_params(&mut m);
    m
}

/// A quad filling the ortho(1) view, normals optionally tilted (flat quad, bent normals).
fn full_quad(normal: Option<Vec3>) -> Mesh {
    let mut q = quad("m", Vec3::ZERO, Vec2::ONE);
    if let Some(n) = normal {
        q.normals = Some(vec![n.normalize(); 4]);
        q.tangents = None;
        q.generate_tangents();
    }
    q.material = Some("m".into());
    q
}

fn render(scene: &Scene, s: &RenderSettings) -> Vec<[f32; 4]> {
    let mut r = renderer();
    render_hdr(&mut r, scene, &front_ortho(1.0), s)
}

fn settings_with(f: impl FnOnce(&mut RenderSettings)) -> RenderSettings {
    let mut s = settings(W, W);
    s.bloom = false;
    f(&mut s);
    s
}

/// uv of a pixel centre on the full quad (top-left = (0, 0)).
fn pixel_uv(x: u32, y: u32) -> Vec2 {
    Vec2::new((x as f32 + 0.5) / W as f32, (y as f32 + 0.5) / W as f32)
}

/// The world position and view vector of a pixel centre (camera at z = 10).
fn pixel_view(x: u32, y: u32) -> Vec3 {
    let uv = pixel_uv(x, y);
    let p = Vec3::new(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0);
    (Vec3::new(0.0, 0.0, 10.0) - p).normalize()
}

fn close(a: [f32; 4], b: Vec4, tol: f32, what: &str) {
    for c in 0..4 {
        assert!(
            (a[c] - b[c]).abs() <= tol.max(b[c].abs() * 4e-3),
            "{what}: GPU {a:?} vs twin {b:?}"
        );
    }
}

/// Texel value of the gradient under nearest/repeat sampling, or `None` near a texel edge.
fn gradient_at(uv: Vec2) -> Option<Vec2> {
    let t = (uv - uv.floor()) * 64.0;
    if (t.x - t.x.round()).abs() < 0.05 || (t.y - t.y.round()).abs() < 0.05 {
        return None;
    }
    let texel = t.floor().min(Vec2::splat(63.0));
    Some(Vec2::new(
        (texel.x * 255.0 / 63.0).floor() / 255.0,
        (texel.y * 255.0 / 63.0).floor() / 255.0,
    ))
}

/// An emission-only program reading CustomVector6 and CustomBoolean5 (scroll).
const EMISSION_UV_SCROLL: &str = "SFX_PBS_0000000800000100";
/// An emission-only program reading CustomVector6, CustomVector18 and CustomBoolean9.
const EMISSION_SPRITE: &str = "SFX_PBS_0000000000000500";

fn emission_uv_scene(program: &str, edit: impl FnOnce(&mut Material)) -> Scene {
    let mut scene = Scene::default();
    let g = gradient_texture(&mut scene);
    let mut m = material(program, RenderPass::Opaque).with_texture(TextureSlot::Emi, &g);
    m.samplers[TextureSlot::Emi.index()] = Some(nearest_repeat());
    // 2 × the shader's emission scale 0.5: the HDR shows the texel as is.
    m.vectors[cv::EMISSION_COLOR] =
        Some(smush_viewer::load::sample_folder::emission_for(Vec4::ONE));
    edit(&mut m);
    scene.materials.push(m);
    scene.meshes.push(full_quad(None));
    scene
}

fn check_uv(hdr: &[[f32; 4]], uv_of: impl Fn(Vec2) -> Vec2, what: &str) {
    let mut checked = 0;
    for y in 0..W {
        for x in 0..W {
            let Some(expected) = gradient_at(uv_of(pixel_uv(x, y))) else {
                continue;
            };
            let got = pixel(hdr, W, x, y);
            assert!(
                (got[0] - expected.x).abs() < 3e-3 && (got[1] - expected.y).abs() < 3e-3,
                "{what} at ({x},{y}): GPU {got:?}, twin {expected:?}"
            );
            checked += 1;
        }
    }
    assert!(
        checked > 100,
        "{what}: only {checked} pixels away from texel edges"
    );
}

#[test]
fn uv_transform_and_scrolling_match_twin() {
    let t = Vec4::new(2.0, 0.5, 0.1, 0.2);
    let scene = emission_uv_scene(EMISSION_UV_SCROLL, |m| {
        m.vectors[cv::UV_TRANSFORM_MAP1] = Some(t)
    });
    check_uv(
        &render(&scene, &settings_with(|_| {})),
        |uv| twin::transform_uv(uv, t),
        "CustomVector6",
    );
    let scene = emission_uv_scene(EMISSION_UV_SCROLL, |m| {
        m.vectors[cv::UV_TRANSFORM_MAP1] = Some(t);
        m.booleans[5] = Some(true);
    });
    let hdr = render(&scene, &settings_with(|s| s.time_seconds = 1.5));
    check_uv(
        &hdr,
        |uv| twin::transform_uv(uv, twin::scrolled(t, true, 1.5)),
        "CustomBoolean5 scroll",
    );
}

#[test]
fn sprite_sheet_matches_twin() {
    let sheet = Vec4::new(4.0, 3.0, 3.0, 12.0);
    for select in [true, false] {
        // A slight map1 transform keeps pixel centres off texel edges.
        let t = Vec4::new(0.9, 0.9, 0.01, 0.0);
        let scene = emission_uv_scene(EMISSION_SPRITE, |m| {
            m.vectors[18] = Some(sheet);
            m.booleans[9] = Some(select);
            m.vectors[cv::UV_TRANSFORM_MAP1] = Some(t);
        });
        let seconds = 0.25; // frame 15 → sprite floor(15 / 3) mod 12 = 5 when animating
        let hdr = render(&scene, &settings_with(|s| s.time_seconds = seconds));
        check_uv(
            &hdr,
            |uv| {
                twin::sprite_sheet_uv(
                    twin::transform_uv(uv, t),
                    sheet,
                    select,
                    (seconds * 60.0f32).floor(),
                )
            },
            &format!("sprite sheet (CustomBoolean9 = {select})"),
        );
    }
}

#[test]
fn color_sets_scaled_and_raw_match_twin() {
    let raw: [Vec4; 7] =
        std::array::from_fn(|i| Vec4::new(0.1 + 0.1 * i as f32, 0.5, 0.25, 0.2 + 0.05 * i as f32));
    let mut scene = Scene::default();
    scene.materials.push(material(
        smush_viewer::shader_db::known::PBR,
        RenderPass::Opaque,
    ));
    let mut q = full_quad(None);
    for (i, v) in raw.iter().enumerate() {
        q.color_sets[i] = Some(vec![*v; 4]);
    }
    scene.meshes.push(q);
    // The GPU reads the stored bytes.
    let stored =
        |v: Vec4| Vec4::from_array(v.to_array().map(|c| (c * 255.0 + 0.5).floor() / 255.0));
    for set in 1..=7u8 {
        let hdr = render(
            &scene,
            &settings_with(|s| s.debug_mode = DebugMode::ColorSet(set)),
        );
        let e = twin::scale_color_set(set as u32, stored(raw[set as usize - 1]));
        close(
            pixel(&hdr, W, 8, 8),
            e.truncate().extend(1.0),
            2e-3,
            &format!("colorSet{set} scaled"),
        );
        let hdr = render(
            &scene,
            &settings_with(|s| s.debug_mode = DebugMode::ColorSetRaw(set)),
        );
        close(
            pixel(&hdr, W, 8, 8),
            stored(raw[set as usize - 1]).truncate().extend(1.0),
            2e-3,
            &format!("colorSet{set} raw"),
        );
    }
    // The toggle that turns scaling off shows the raw values in the scaled view too.
    let hdr = render(
        &scene,
        &settings_with(|s| {
            s.debug_mode = DebugMode::ColorSet(1);
            s.toggles.vertex_color_scale = false;
        }),
    );
    close(
        pixel(&hdr, W, 8, 8),
        stored(raw[0]).truncate().extend(1.0),
        2e-3,
        "colorSet1 with scaling off",
    );
    assert_eq!(
        twin::scale_color_set(2, Vec4::new(0.5, 0.5, 0.5, 0.3)),
        Vec4::new(1.75, 1.75, 1.75, 0.3)
    );
}

/// Light toward (0, sin a, cos a) with colour 4: N·L on a +Z quad is cos a.
fn light_at(s: &mut RenderSettings, degrees: f32) {
    let a = degrees.to_radians();
    s.light.direction = Vec3::new(0.0, a.sin(), a.cos());
    s.light.color = Vec3::splat(4.0);
    s.light.intensity = 1.0;
}

#[test]
fn skin_diffuse_matches_twin() {
    let mut scene = Scene::default();
    let col = col_texture(&mut scene, [180, 140, 120, 255]);
    // PRM: SSS mask 1, rough 1, AO 0 (no ambient, no specular), specular 0.
    let prm = float_texture(&mut scene, "prm", [1.0, 1.0, 0.0, 0.0]);
    let nor = float_texture(&mut scene, "nor", [0.5, 0.5, 1.0, 1.0]);
    let mut m = material(smush_viewer::shader_db::known::SKIN, RenderPass::Opaque)
        .with_texture(TextureSlot::Col, &col)
        .with_texture(TextureSlot::Prm, &prm)
        .with_texture(TextureSlot::Nor, &nor);
    let (cv30, cv11, cv13) = (
        Vec4::new(0.7, 2.0, 0.0, 0.0),
        Vec4::new(0.5, 0.1, 0.05, 1.0),
        Vec4::new(0.9, 1.0, 0.8, 1.0),
    );
    m.vectors[cv::SKIN_PARAMS] = Some(cv30);
    m.vectors[cv::SKIN_COLOR] = Some(cv11);
    m.vectors[cv::ALBEDO_TINT] = Some(cv13);
    m.vectors[cv::RIM_COLOR] = Some(Vec4::ZERO);
    scene.materials.push(m);
    scene.meshes.push(full_quad(None));
    let albedo = Vec3::new(
        srgb_to_linear(180.0 / 255.0),
        srgb_to_linear(140.0 / 255.0),
        srgb_to_linear(120.0 / 255.0),
    ) * cv13.truncate();
    let blend = cv30.x * 1.0;
    let albedo_final = albedo.lerp(cv11.truncate(), blend);
    for degrees in [0.0f32, 50.0, 120.0] {
        let hdr = render(&scene, &settings_with(|s| light_at(s, degrees)));
        let n_dot_l = degrees.to_radians().cos();
        let e = twin::diffuse_direct(
            Vec3::splat(4.0),
            albedo_final,
            twin::skin_shading(n_dot_l, blend, cv30.y),
        );
        close(
            pixel(&hdr, W, 8, 8),
            e.extend(1.0),
            2e-3,
            &format!("skin at {degrees}°"),
        );
    }
    // Wrapped skin lighting reaches past the terminator, plain Lambert does not.
    assert!(twin::skin_shading(-0.3, 1.0, 2.0) > 0.0 && twin::skin_shading(-0.3, 0.0, 2.0) == 0.0);
}

#[test]
fn rim_light_matches_twin() {
    let mut scene = Scene::default();
    let col = col_texture(&mut scene, [150, 100, 50, 255]);
    let prm = float_texture(&mut scene, "prm", [0.0, 1.0, 0.0, 0.0]);
    let nor = float_texture(&mut scene, "nor", [0.5, 0.5, 1.0, 1.0]);
    let rim = Vec4::new(1.0, 0.8, 0.6, 1.0);
    let mut m = material(smush_viewer::shader_db::known::PBR, RenderPass::Opaque)
        .with_texture(TextureSlot::Col, &col)
        .with_texture(TextureSlot::Prm, &prm)
        .with_texture(TextureSlot::Nor, &nor);
    m.vectors[cv::RIM_COLOR] = Some(rim);
    m.floats[cf::RIM_ALBEDO_TINT] = Some(0.4);
    scene.materials.push(m);
    let n = Vec3::new(0.0, 0.95, 0.31).normalize();
    scene.meshes.push(full_quad(Some(n)));
    let s = settings_with(|s| {
        s.light.direction = Vec3::new(0.0, 1.0, 0.2).normalize();
        s.light.color = Vec3::splat(4.0);
    });
    let hdr = render(&scene, &s);
    let albedo = Vec3::new(
        srgb_to_linear(150.0 / 255.0),
        srgb_to_linear(100.0 / 255.0),
        srgb_to_linear(50.0 / 255.0),
    );
    for (x, y) in [(8, 8), (3, 12)] {
        let v = pixel_view(x, y);
        let n_dot_l = n.dot(s.light.direction);
        let direct = twin::diffuse_direct(Vec3::splat(4.0), albedo, n_dot_l);
        let (rim_color, w) = twin::rim_light(
            rim,
            albedo,
            0.4,
            twin::sh_ambient(n),
            n.dot(v),
            n_dot_l,
            1.0,
        );
        assert!(w > 0.05, "the test needs a visible rim (w = {w})");
        close(
            pixel(&hdr, W, x, y),
            direct.lerp(rim_color, w).extend(1.0),
            3e-3,
            "rim light",
        );
    }
}

#[test]
fn angle_fade_alpha_matches_twin() {
    const PROGRAM: &str = "SFX_PBS_0000000000010219"; // CustomFloat19, colorSet1
    for n_dot_v_target in [0.2f32, 0.6] {
        let mut scene = Scene::default();
        let prm = float_texture(&mut scene, "prm", [0.0, 0.5, 1.0, 0.5]);
        let nor = float_texture(&mut scene, "nor", [0.5, 0.5, 1.0, 1.0]);
        let mut m = material(PROGRAM, RenderPass::Opaque)
            .with_texture(TextureSlot::Prm, &prm)
            .with_texture(TextureSlot::Nor, &nor);
        m.floats[19] = Some(0.5);
        scene.materials.push(m);
        let n = Vec3::new(
            0.0,
            (1.0 - n_dot_v_target * n_dot_v_target).sqrt(),
            n_dot_v_target,
        );
        let mut q = full_quad(Some(n));
        q.color_sets[0] = Some(vec![Vec4::splat(0.5); 4]);
        scene.meshes.push(q);
        let hdr = render(&scene, &settings_with(|_| {}));
        let v = pixel_view(8, 8);
        let expected =
            twin::angle_fade_alpha(n.dot(v), 0.5, twin::specular_f0(Vec3::ONE, 0.5, 0.0).x);
        let got = pixel(&hdr, W, 8, 8)[3];
        assert!(
            (got - expected).abs() < 3e-3,
            "N·V {n_dot_v_target}: GPU alpha {got}, twin {expected}"
        );
    }
}

#[test]
fn alpha_test_with_custom_vector0_floor() {
    for (floor, drawn) in [(0.0f32, false), (0.6, true)] {
        let mut scene = Scene::default();
        let col = col_texture(&mut scene, [255, 255, 255, 102]); // alpha 0.4
        let mut m = material(
            smush_viewer::shader_db::known::PBR_EMISSIVE_DISCARD,
            RenderPass::Opaque,
        )
        .with_texture(TextureSlot::Col, &col);
        m.vectors[cv::ALPHA_FLOOR] = Some(Vec4::new(floor, 0.0, 0.0, 0.0));
        scene.materials.push(m);
        scene.meshes.push(full_quad(None));
        let a = pixel(&render(&scene, &settings_with(|_| {})), W, 8, 8)[3];
        if drawn {
            assert!(
                (a - floor).abs() < 2e-3,
                "alpha max(0.4, {floor}) expected, got {a}"
            );
        } else {
            assert_eq!(a, 0.0, "alpha 0.4 < 0.5 must be discarded");
        }
    }
}

#[test]
fn premultiplied_programs_and_alpha_override() {
    const PROGRAM: &str = "SFX_PBS_0000000000018249"; // premultiplied, CustomBoolean2
    let run = |alpha: u8, override_alpha: bool| {
        let mut scene = Scene::default();
        let col = col_texture(&mut scene, [200, 150, 100, alpha]);
        let mut m = material(PROGRAM, RenderPass::Opaque).with_texture(TextureSlot::Col, &col);
        m.booleans[2] = Some(override_alpha);
        scene.materials.push(m);
        scene.meshes.push(full_quad(None));
        pixel(&render(&scene, &settings_with(|_| {})), W, 8, 8)
    };
    let full = run(255, false);
    let half = run(128, false);
    let a = 128.0 / 255.0;
    assert!((half[3] - a).abs() < 2e-3, "{half:?}");
    for c in 0..3 {
        assert!(
            (half[c] - full[c] * a).abs() < 3e-3,
            "rgb is multiplied by alpha: {half:?} vs {full:?}"
        );
    }
    assert_eq!(run(255, true)[3], 0.0, "CustomBoolean2 writes alpha 0");
}

#[test]
fn material_transitions_step_on_nor_blue() {
    let mut scene = Scene::default();
    let col = col_texture(&mut scene, [100, 100, 100, 255]);
    let nor = float_texture(&mut scene, "nor", [0.5, 0.5, 0.3, 1.0]);
    let m = material(smush_viewer::shader_db::known::PBR, RenderPass::Opaque)
        .with_texture(TextureSlot::Col, &col)
        .with_texture(TextureSlot::Nor, &nor);
    scene.materials.push(m);
    scene.meshes.push(full_quad(None));
    let base = Vec3::splat(srgb_to_linear(100.0 / 255.0));
    let ink = Vec3::new(0.758027, 0.115859, 0.04);
    let ditto = Vec3::new(0.1694, 0.0924, 0.2002);
    for (kind, threshold, expected) in [
        (
            Transition::Ink,
            0.6,
            base.lerp(ink, twin::transition_factor(0.3, 0.6)),
        ),
        (
            Transition::Ink,
            0.8,
            base.lerp(ink, twin::transition_factor(0.3, 0.8)),
        ),
        (Transition::Gold, 0.8, Vec3::new(0.382, 0.304, 0.023)),
        (Transition::Ditto, 0.25, base.lerp(ditto, 0.25)),
    ] {
        let hdr = render(
            &scene,
            &settings_with(|s| {
                s.debug_mode = DebugMode::Albedo;
                s.transition = Some((kind, threshold));
            }),
        );
        close(
            pixel(&hdr, W, 8, 8),
            expected.extend(1.0),
            2e-3,
            &format!("{kind:?} at {threshold}"),
        );
    }
    assert_eq!(twin::transition_factor(0.3, 0.6), 0.0);
    assert_eq!(twin::transition_factor(0.3, 0.8), 1.0);
}

#[test]
fn layer_blending_matches_twin() {
    // Texture1 over Texture0 by its own alpha (program without colorSet5), mix or add (CB11).
    const LAYERED: &str = "SFX_PBS_010000000800824f";
    for additive in [false, true] {
        let mut scene = Scene::default();
        let c0 = float_texture(&mut scene, "c0", [0.2, 0.3, 0.4, 1.0]);
        let c1 = float_texture(&mut scene, "c1", [0.8, 0.1, 0.0, 0.25]);
        let prm = float_texture(&mut scene, "prm", [0.0, 1.0, 1.0, 0.0]);
        let mut m = material(LAYERED, RenderPass::Opaque)
            .with_texture(TextureSlot::Col, &c0)
            .with_texture(TextureSlot::Col2, &c1)
            .with_texture(TextureSlot::Prm, &prm);
        m.booleans[11] = Some(additive);
        scene.materials.push(m);
        let mut q = full_quad(None);
        q.uvs[smush_viewer::scene::UvSet::UvSet as usize] = q.uvs[0].clone();
        scene.meshes.push(q);
        let hdr = render(&scene, &settings_with(|s| s.debug_mode = DebugMode::Albedo));
        let e = twin::blend_layer(
            Vec3::new(0.2, 0.3, 0.4),
            Vec3::new(0.8, 0.1, 0.0),
            0.25,
            additive,
        );
        close(
            pixel(&hdr, W, 8, 8),
            e.extend(1.0),
            2e-3,
            &format!("layer (additive {additive})"),
        );
    }
    // With colorSet5 in the program, its alpha × 3 is the factor.
    const CS5: &str = "SFX_PBS_0000000000000084";
    let mut scene = Scene::default();
    let c0 = float_texture(&mut scene, "c0", [0.2, 0.3, 0.4, 1.0]);
    let c1 = float_texture(&mut scene, "c1", [0.8, 0.1, 0.0, 1.0]);
    let m = material(CS5, RenderPass::Opaque)
        .with_texture(TextureSlot::Col, &c0)
        .with_texture(TextureSlot::Col2, &c1);
    scene.materials.push(m);
    let mut q = full_quad(None);
    for set in [
        smush_viewer::scene::UvSet::UvSet,
        smush_viewer::scene::UvSet::Bake1,
    ] {
        q.uvs[set as usize] = q.uvs[0].clone();
    }
    q.color_sets[4] = Some(vec![Vec4::new(0.0, 0.0, 0.0, 0.2); 4]);
    scene.meshes.push(q);
    let hdr = render(&scene, &settings_with(|s| s.debug_mode = DebugMode::Albedo));
    let factor = (0.2f32 * 255.0 + 0.5).floor() / 255.0 * 3.0;
    let e = twin::blend_layer(
        Vec3::new(0.2, 0.3, 0.4),
        Vec3::new(0.8, 0.1, 0.0),
        factor,
        false,
    );
    close(pixel(&hdr, W, 8, 8), e.extend(1.0), 2e-3, "colorSet5 layer");
}

#[test]
fn diffuse_layers_without_alpha_or_color_set5_apply_fully() {
    // Programs that read Texture10/11 colour but not their alpha, without colorSet5: the layer
    // applies fully (it used to take the neutral alpha 0 and never showed). The textures' own
    // alpha is 0 to prove it is not read.
    let a = [0.2, 0.5, 0.7];
    let b = [0.9, 0.1, 0.05];
    // (program, Texture11 alpha in the texture, whether the program reads it)
    for (program, b_alpha) in [
        ("SFX_PBS_0300000000008000", 0.25), // T10.xyz, T11.xyzw, T12.xyz
        ("SFX_PBS_0400000000008000", 0.0),  // T10.xyz, T11.xyz, T12.xyzw
    ] {
        let p = smush_viewer::shader_db::ShaderDatabase::get()
            .program(program)
            .expect("program");
        let channels = |slot: usize| {
            let c = p
                .params
                .iter()
                .find(|q| {
                    q.kind == smush_viewer::shader_db::ParamKind::Texture
                        && q.index as usize == slot
                })
                .map_or(0, |q| q.channels);
            Vec4::from_array(std::array::from_fn(|i| ((c >> i) & 1) as f32))
        };
        assert_eq!(channels(10).w, 0.0, "{program} reads no Texture10 alpha");
        let mut scene = Scene::default();
        let t10 = float_texture(&mut scene, "t10", [a[0], a[1], a[2], 0.0]);
        let t11 = float_texture(&mut scene, "t11", [b[0], b[1], b[2], b_alpha]);
        let t12 = float_texture(&mut scene, "t12", [0.3, 0.3, 0.3, 0.0]);
        let m = material(program, RenderPass::Opaque)
            .with_texture(TextureSlot::Diffuse, &t10)
            .with_texture(TextureSlot::Diffuse2, &t11)
            .with_texture(TextureSlot::Diffuse3, &t12);
        scene.materials.push(m);
        let mut q = full_quad(None);
        for set in smush_viewer::scene::UvSet::ALL {
            q.uvs[set as usize] = q.uvs[0].clone();
        }
        scene.meshes.push(q);
        let hdr = render(&scene, &settings_with(|s| s.debug_mode = DebugMode::Albedo));
        let base = Vec3::ONE;
        let f10 = twin::layer_factor(0.0, channels(10), 0.0, false);
        assert_eq!(f10, 1.0);
        let l1 = twin::blend_layer(base, Vec3::from(a), f10, false);
        let f11 = twin::layer_factor(b_alpha, channels(11), 0.0, false);
        let l2 = twin::blend_layer(l1, Vec3::from(b), f11, false);
        close(pixel(&hdr, W, 8, 8), l2.extend(1.0), 2e-3, program);
    }
    // The rule itself: colorSet5 wins, then a read alpha, then 1 for a read colour, else 0.
    assert_eq!(twin::layer_factor(0.3, Vec4::ONE, 0.6, true), 0.6);
    assert_eq!(twin::layer_factor(0.3, Vec4::ONE, 0.6, false), 0.3);
    assert_eq!(
        twin::layer_factor(0.3, Vec4::new(1.0, 1.0, 1.0, 0.0), 0.6, false),
        1.0
    );
    assert_eq!(twin::layer_factor(0.3, Vec4::ZERO, 0.6, false), 0.0);
}

#[test]
fn baked_lighting_texture9() {
    const BAKED: &str = "SFX_PBS_0000000000000080"; // Texture0 + Texture9, no lights
    let mut scene = Scene::default();
    let c0 = float_texture(&mut scene, "c0", [0.5, 0.4, 0.3, 1.0]);
    let t9 = float_texture(&mut scene, "t9", [0.1, 0.05, 0.2, 1.0]);
    let mut m = material(BAKED, RenderPass::Opaque)
        .with_texture(TextureSlot::Col, &c0)
        .with_texture(TextureSlot::BakeLit, &t9);
    m.vectors[cv::FINAL_COLOR] = Some(Vec4::new(1.0, 0.5, 1.0, 1.0));
    scene.materials.push(m);
    let mut q = full_quad(None);
    q.uvs[smush_viewer::scene::UvSet::Bake1 as usize] = q.uvs[0].clone();
    scene.meshes.push(q);
    let hdr = render(&scene, &settings_with(|_| {}));
    // Ambient = Texture9.rgb × 8 (guide), times albedo / π, times CustomVector8.
    let e = Vec3::new(0.1, 0.05, 0.2) * 8.0 * Vec3::new(0.5, 0.4, 0.3) / std::f32::consts::PI
        * Vec3::new(1.0, 0.5, 1.0);
    close(pixel(&hdr, W, 8, 8), e.extend(1.0), 2e-3, "baked light");
}

#[test]
fn constant_prm_overrides_only_the_components_the_program_reads() {
    const PROGRAM: &str = "SFX_PBS_0000000001002248"; // CustomVector47.xyw
    let mut scene = Scene::default();
    let mut m = material(PROGRAM, RenderPass::Opaque);
    m.vectors[cv::CONSTANT_PRM] = Some(Vec4::new(0.25, 0.5, 0.125, 0.75));
    scene.materials.push(m);
    scene.meshes.push(full_quad(None));
    let hdr = render(
        &scene,
        &settings_with(|s| s.debug_mode = DebugMode::Texture(6)),
    );
    // z is not read: AO keeps the neutral 1.
    close(
        pixel(&hdr, W, 8, 8),
        Vec4::new(0.25, 0.5, 1.0, 1.0),
        2e-3,
        "CustomVector47 as PRM",
    );
}

#[test]
fn nor_and_dual_normal_match_twin() {
    let run = |program: &str| {
        let mut scene = Scene::default();
        let nor = float_texture(&mut scene, "nor", [0.6, 0.5, 1.0, 1.0]);
        let m = material(program, RenderPass::Opaque).with_texture(TextureSlot::Nor, &nor);
        scene.materials.push(m);
        let mut q = full_quad(None);
        q.uvs[smush_viewer::scene::UvSet::UvSet as usize] = q.uvs[0].clone();
        scene.meshes.push(q);
        pixel(
            &render(
                &scene,
                &settings_with(|s| s.debug_mode = DebugMode::Normals),
            ),
            W,
            8,
            8,
        )
    };
    // Quad frame: N = +Z, T = +X, the game's bitangent = +Y (top of the texture).
    let frame = |tn: Vec3| {
        (Vec3::X * tn.x + Vec3::Y * tn.y + Vec3::Z * tn.z).normalize() * 0.5 + Vec3::splat(0.5)
    };
    let single = twin::nor_tangent_normal(Vec2::new(0.6, 0.5));
    close(
        run(smush_viewer::shader_db::known::PBR),
        frame(single).extend(1.0),
        2e-3,
        "NOR normal",
    );
    let dual = twin::nor_tangent_normal(twin::combine_dual_nor(
        Vec2::new(0.6, 0.5),
        Vec2::new(0.6, 0.5),
    ));
    close(
        run("SFX_PBS_0000201001002a49"),
        frame(dual).extend(1.0),
        2e-3,
        "dual NOR normal (CustomVector34)",
    );
}

#[test]
fn error_checkerboards() {
    let checker = |program: &str, with_uv_set: bool| {
        let mut scene = Scene::default();
        scene.materials.push(material(program, RenderPass::Opaque));
        let mut q = full_quad(None);
        if with_uv_set {
            q.uvs[smush_viewer::scene::UvSet::UvSet as usize] = q.uvs[0].clone();
        }
        scene.meshes.push(q);
        let mut r = renderer();
        let s = settings_with(|s| {
            s.width = 32;
            s.height = 32;
        });
        render_hdr(&mut r, &scene, &front_ortho(1.0), &s)
    };
    // The bright checks sit at 0.45, under the bloom threshold's knee (shaders/model.wgsl).
    let near = |p: [f32; 4], want: [f32; 4]| {
        assert!(
            p.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-3),
            "{p:?} is not {want:?}"
        )
    };
    // Unknown program: red/black 8-pixel checks.
    let red = checker("SFX_PBS_ffffffffffffffff", false);
    near(red[0], [0.45, 0.0, 0.0, 1.0]);
    near(red[8], [0.0, 0.0, 0.0, 1.0]);
    near(red[8 * 32 + 8], [0.45, 0.0, 0.0, 1.0]);
    // A program requiring uvSet on a mesh without it: yellow/black.
    let yellow = checker("SFX_PBS_010000000800824f", false);
    near(yellow[0], [0.45, 0.45, 0.0, 1.0]);
    near(yellow[8], [0.0, 0.0, 0.0, 1.0]);
    let fine = checker("SFX_PBS_010000000800824f", true);
    assert!((fine[0][0] - 0.45).abs() > 1e-3 || (fine[0][1] - 0.45).abs() > 1e-3);
}

fn solid_cube(scene: &mut Scene, name: &str, v: [f32; 4]) -> String {
    let texel: Vec<u8> = v
        .iter()
        .flat_map(|c| half::f16::from_f32(*c).to_le_bytes())
        .collect();
    let data = (0..6).flat_map(|_| texel.clone()).collect();
    scene.add_texture(
        name,
        TextureData {
            width: 1,
            height: 1,
            depth_or_layers: 6,
            mip_count: 1,
            format: TextureFormat::Rgba16Float,
            dimension: TextureDimension::Cube,
            data,
        },
    );
    name.to_string()
}

#[test]
fn diffuse_cube_replaces_albedo_and_irradiance_cube_lights_ambient() {
    // Texture8 (diffuse cube) replaces the albedo colour.
    const DIFFUSE_CUBE: &str = "SFX_PBS_0000000000000088";
    let db = smush_viewer::shader_db::ShaderDatabase::get();
    let program = db
        .program(DIFFUSE_CUBE)
        .map(|p| p.reads_texture(8))
        .unwrap_or(false);
    let dc_program = if program {
        DIFFUSE_CUBE.to_string()
    } else {
        // Any program reading Texture8 with only map1.
        smush_viewer::shader_db::ShaderDatabase::get()
            .find(|p| p.reads_texture(8) && p.attributes.iter().all(|(a, _)| a == "map1"))
            .expect("a Texture8 program")
            .name
            .clone()
    };
    let mut scene = Scene::default();
    let cube = solid_cube(&mut scene, "dcube", [0.3, 0.6, 0.1, 1.0]);
    let m = material(&dc_program, RenderPass::Opaque).with_texture(TextureSlot::DiffuseCube, &cube);
    scene.materials.push(m);
    scene.meshes.push(full_quad(None));
    let hdr = render(&scene, &settings_with(|s| s.debug_mode = DebugMode::Albedo));
    let tint = smush_viewer::gpu::material::effective_vector(
        &scene.materials[0],
        db.program(&dc_program),
        cv::ALBEDO_TINT,
    )
    .truncate();
    close(
        pixel(&hdr, W, 8, 8),
        (Vec3::new(0.3, 0.6, 0.1) * tint).extend(1.0),
        2e-3,
        "diffuse cube albedo",
    );

    // Texture2 (irradiance cube) is the ambient light: colour = T2 × AO × albedo / π.
    const IRRADIANCE: &str = "SFX_PBS_0000000000048249";
    let mut scene = Scene::default();
    let cube = solid_cube(&mut scene, "icube", [0.5, 0.25, 1.0, 1.0]);
    let col = float_texture(&mut scene, "col", [0.6, 0.6, 0.6, 1.0]);
    let prm = float_texture(&mut scene, "prm", [0.0, 1.0, 1.0, 0.0]);
    let m = material(IRRADIANCE, RenderPass::Opaque)
        .with_texture(TextureSlot::IrradianceCube, &cube)
        .with_texture(TextureSlot::Col, &col)
        .with_texture(TextureSlot::Prm, &prm);
    scene.materials.push(m);
    scene.meshes.push(full_quad(None));
    let hdr = render(&scene, &settings_with(|s| s.light.intensity = 0.0));
    let e = Vec3::new(0.5, 0.25, 1.0) * 0.6 / std::f32::consts::PI;
    close(
        pixel(&hdr, W, 8, 8),
        e.extend(1.0),
        2e-3,
        "irradiance ambient",
    );
}

#[test]
fn anisotropic_specular_matches_twin_and_rotates_with_prm_alpha() {
    let run = |program: &str, prm_a: f32, aniso: f32| {
        let mut scene = Scene::default();
        let col = float_texture(&mut scene, "col", [0.0, 0.0, 0.0, 1.0]);
        let prm = float_texture(&mut scene, "prm", [0.0, 0.4, 1.0, prm_a]);
        let nor = float_texture(&mut scene, "nor", [0.5, 0.5, 1.0, 1.0]);
        let mut m = material(program, RenderPass::Opaque)
            .with_texture(TextureSlot::Col, &col)
            .with_texture(TextureSlot::Prm, &prm)
            .with_texture(TextureSlot::Nor, &nor);
        m.floats[cf::ANISOTROPY] = Some(aniso);
        m.booleans[cb::INDIRECT_SPECULAR] = Some(false);
        m.vectors[cv::RIM_COLOR] = Some(Vec4::ZERO);
        scene.materials.push(m);
        scene.meshes.push(full_quad(None));
        let s = settings_with(|s| {
            s.light.direction = Vec3::new(0.3, 0.2, 1.0).normalize();
            s.light.color = Vec3::splat(4.0);
        });
        (render(&scene, &s), s.light.direction)
    };
    let (hdr, l) = run(smush_viewer::shader_db::known::HAIR, 0.5, 0.8);
    let (x, y) = (8, 8);
    let v = pixel_view(x, y);
    let (n, t, b) = (Vec3::Z, Vec3::X, Vec3::Y);
    let h = (v + l).normalize();
    let f0 = twin::specular_f0(Vec3::ZERO, 0.5, 0.0);
    let alpha = 0.4f32 * 0.4;
    let d = twin::ggx_anisotropic(n.dot(h), t.dot(h), b.dot(h), 0.4, 0.8);
    let e = d
        * twin::smith_visibility(n.dot(l), n.dot(v), alpha)
        * twin::fresnel_schlick(h.dot(v), f0)
        * n.dot(l)
        * 4.0;
    close(pixel(&hdr, W, x, y), e.extend(1.0), 3e-3, "anisotropic GGX");
    // On an anisotropic_rotation program PRM alpha rotates the tangent (p = 2·PRM.a − 1):
    // 0.75 and 1.0 must light the quad differently.
    const ROTATING: &str = "SFX_PBS_2500000000000000";
    let rotating = smush_viewer::shader_db::ShaderDatabase::get()
        .find(|p| {
            p.anisotropic_rotation
                && p.reads_float(cf::ANISOTROPY)
                && p.attributes.iter().all(|(a, _)| a == "map1")
        })
        .map(|p| p.name.clone())
        .unwrap_or(ROTATING.to_string());
    let (quarter, _) = run(&rotating, 0.75, 0.8);
    let (half, _) = run(&rotating, 1.0, 0.8);
    let lum = |p: [f32; 4]| p[0] + p[1] + p[2];
    assert!(
        (0..W * W).any(|i| (lum(quarter[i as usize]) - lum(half[i as usize])).abs() > 1e-3),
        "PRM alpha does not rotate the highlight"
    );
}

#[test]
fn anisotropic_rotation_programs_take_the_default_specular() {
    // On the SFX_PBS_25… programs PRM alpha is the anisotropic rotation instead of specular
    // (guide, Hair Materials): specular is the recommended 0.16 whatever PRM alpha holds.
    let db = smush_viewer::shader_db::ShaderDatabase::get();
    let program = db
        .find(|p| {
            p.anisotropic_rotation
                && p.name.starts_with("SFX_PBS_25")
                && p.attributes.iter().all(|(a, _)| a == "map1")
        })
        .map(|p| p.name.clone())
        .expect("an anisotropic-rotation program on map1 only");
    let l = Vec3::new(0.3, 0.2, 1.0).normalize();
    let run = |prm_a: f32| {
        let mut scene = Scene::default();
        let col = float_texture(&mut scene, "col", [0.0, 0.0, 0.0, 1.0]);
        let prm = float_texture(&mut scene, "prm", [0.0, 0.4, 1.0, prm_a]);
        let nor = float_texture(&mut scene, "nor", [0.5, 0.5, 1.0, 1.0]);
        let mut m = material(&program, RenderPass::Opaque)
            .with_texture(TextureSlot::Col, &col)
            .with_texture(TextureSlot::Prm, &prm)
            .with_texture(TextureSlot::Nor, &nor);
        // Isotropic, so the rotation PRM alpha also sets cannot change the highlight.
        m.floats[cf::ANISOTROPY] = Some(0.0);
        m.booleans[cb::INDIRECT_SPECULAR] = Some(false);
        m.vectors[cv::RIM_COLOR] = Some(Vec4::ZERO);
        scene.materials.push(m);
        scene.meshes.push(full_quad(None));
        let s = settings_with(|s| {
            s.light.direction = l;
            s.light.color = Vec3::splat(4.0);
        });
        render(&scene, &s)
    };
    let (x, y) = (8, 8);
    let v = pixel_view(x, y);
    let h = (v + l).normalize();
    let specular = twin::prm_specular(0.9, true, true);
    assert_eq!(specular, 0.16);
    let f0 = twin::specular_f0(Vec3::ZERO, specular, 0.0);
    let d = twin::ggx_anisotropic(h.z, h.x, h.y, 0.4, 0.0);
    let e = d
        * twin::smith_visibility(l.z, v.z, 0.4 * 0.4)
        * twin::fresnel_schlick(h.dot(v), f0)
        * l.z
        * 4.0;
    for prm_a in [0.1, 0.9] {
        close(
            pixel(&run(prm_a), W, x, y),
            e.extend(1.0),
            3e-3,
            &format!("specular with PRM alpha {prm_a}"),
        );
    }
    // Elsewhere PRM alpha still is the specular.
    assert_eq!(twin::prm_specular(0.9, true, false), 0.9);
    assert_eq!(twin::prm_specular(0.9, false, false), 0.16);
}

#[test]
fn channel_mask_shows_one_channel_as_grey() {
    let mut scene = Scene::default();
    let c = float_texture(&mut scene, "c", [0.2, 0.4, 0.6, 0.8]);
    let m = material(smush_viewer::shader_db::known::PBR, RenderPass::Opaque)
        .with_texture(TextureSlot::Col, &c);
    scene.materials.push(m);
    scene.meshes.push(full_quad(None));
    for (mask, expected) in [
        (1u8, Vec4::new(0.2, 0.2, 0.2, 1.0)),
        (8, Vec4::new(0.8, 0.8, 0.8, 1.0)),
        (5, Vec4::new(0.2, 0.0, 0.6, 1.0)),
    ] {
        let hdr = render(
            &scene,
            &settings_with(|s| {
                s.debug_mode = DebugMode::Texture(0);
                s.channel_mask = mask;
            }),
        );
        close(
            pixel(&hdr, W, 8, 8),
            expected,
            2e-3,
            &format!("channel mask {mask}"),
        );
    }
}

#[test]
fn custom_float16_depth_offset_pulls_a_mesh_forward() {
    const PROGRAM: &str = "SFX_PBS_3801000002018240"; // reads CustomFloat16
    let build = |offset: f32| {
        let mut scene = Scene::default();
        let front = unlit_material(&mut scene, "front", RenderPass::Opaque, [255, 0, 0], 255);
        add_quad(&mut scene, front, Vec3::ZERO, Vec2::ONE);
        let blue = col_texture(&mut scene, [0, 0, 255, 255]);
        let mut back = material(PROGRAM, RenderPass::Opaque).with_texture(TextureSlot::Emi, &blue);
        back.label = "back".into();
        back.vectors[cv::EMISSION_COLOR] =
            Some(smush_viewer::load::sample_folder::emission_for(Vec4::ONE));
        back.floats[cf::DEPTH_OFFSET] = Some(offset);
        let mut q = quad("back", Vec3::new(0.0, 0.0, -0.5), Vec2::ONE);
        q.material = Some("back".into());
        scene.materials.push(back);
        scene.meshes.push(q);
        scene
    };
    let center = |offset: f32| pixel(&render(&build(offset), &settings_with(|_| {})), W, 8, 8);
    assert!(
        center(0.0)[0] > 0.9,
        "without an offset the front quad wins"
    );
    assert!(
        center(0.02)[2] > 0.9,
        "CustomFloat16 pulls the back quad in front (clip z −= CF16 / w)"
    );
}

#[test]
fn projection_light_texture13_scales_specular() {
    let unlit = |s: &mut RenderSettings| s.light.intensity = 0.0;
    // Texture13 multiplies specular: a white metal reflecting a constant 0.5 cube.
    const PROJECTION: &str = "SFX_PBS_3600008001008249";
    let spec = |t13: f32| {
        let mut scene = Scene::default();
        let col = float_texture(&mut scene, "col", [1.0, 1.0, 1.0, 1.0]);
        let prm = float_texture(&mut scene, "prm", [1.0, 0.5, 1.0, 0.0]);
        let nor = float_texture(&mut scene, "nor", [0.5, 0.5, 1.0, 1.0]);
        let cube = solid_cube(&mut scene, "env", [0.5, 0.5, 0.5, 1.0]);
        let t = float_texture(&mut scene, "t13", [t13, t13, t13, 1.0]);
        let m = material(PROJECTION, RenderPass::Opaque)
            .with_texture(TextureSlot::Col, &col)
            .with_texture(TextureSlot::Prm, &prm)
            .with_texture(TextureSlot::Nor, &nor)
            .with_texture(TextureSlot::SpecularCube, &cube)
            .with_texture(TextureSlot::ProjectionLight, &t);
        scene.materials.push(m);
        scene.meshes.push(full_quad(None));
        pixel(&render(&scene, &settings_with(unlit)), W, 8, 8)
    };
    close(
        spec(1.0),
        Vec4::new(0.25, 0.25, 0.25, 1.0),
        3e-3,
        "cube reflection, Texture13 = 1",
    );
    close(
        spec(0.25),
        Vec4::new(0.0625, 0.0625, 0.0625, 1.0),
        3e-3,
        "cube reflection × Texture13",
    );
}

#[test]
fn emission_layer_texture14_over_texture5_by_its_alpha() {
    let unlit = |s: &mut RenderSettings| s.light.intensity = 0.0;
    // Texture14 layers over Texture5 by its alpha.
    const EMISSION_LAYER: &str = "SFX_PBS_0100000010008100";
    let mut scene = Scene::default();
    let e1 = float_texture(&mut scene, "e1", [0.2, 0.4, 0.6, 1.0]);
    let e2 = float_texture(&mut scene, "e2", [1.0, 0.0, 0.0, 0.25]);
    let mut m = material(EMISSION_LAYER, RenderPass::Opaque)
        .with_texture(TextureSlot::Emi, &e1)
        .with_texture(TextureSlot::Emi2, &e2);
    m.vectors[cv::EMISSION_COLOR] = Some(Vec4::new(2.0, 2.0, 2.0, 1.0));
    scene.materials.push(m);
    let mut q = full_quad(None);
    q.uvs[smush_viewer::scene::UvSet::UvSet as usize] = q.uvs[0].clone();
    scene.meshes.push(q);
    let e = twin::blend_layer(
        Vec3::new(0.2, 0.4, 0.6),
        Vec3::new(1.0, 0.0, 0.0),
        0.25,
        false,
    ) * 2.0
        * twin::EMISSION_SCALE;
    close(
        pixel(&render(&scene, &settings_with(unlit)), W, 8, 8),
        e.extend(1.0),
        3e-3,
        "Texture14 emission layer",
    );
}

#[test]
fn baked_ao_texture3_scales_the_ambient() {
    let unlit = |s: &mut RenderSettings| s.light.intensity = 0.0;
    // Texture3 (baked AO, bake1) scales the ambient: irradiance × AO map × albedo / π.
    const BAKED_AO: &str = "SFX_PBS_0000000000020240";
    let ambient = |ao: f32| {
        let mut scene = Scene::default();
        let col = float_texture(&mut scene, "col", [0.8, 0.8, 0.8, 1.0]);
        let t3 = float_texture(&mut scene, "t3", [ao, ao, ao, 1.0]);
        let cube = solid_cube(&mut scene, "irr", [1.0, 0.5, 0.25, 1.0]);
        let m = material(BAKED_AO, RenderPass::Opaque)
            .with_texture(TextureSlot::Col, &col)
            .with_texture(TextureSlot::BakedAo, &t3)
            .with_texture(TextureSlot::IrradianceCube, &cube);
        scene.materials.push(m);
        let mut q = full_quad(None);
        q.uvs[smush_viewer::scene::UvSet::Bake1 as usize] = q.uvs[0].clone();
        scene.meshes.push(q);
        pixel(&render(&scene, &settings_with(unlit)), W, 8, 8)
    };
    let e = Vec3::new(1.0, 0.5, 0.25) * 0.8 / std::f32::consts::PI;
    close(ambient(1.0), e.extend(1.0), 3e-3, "irradiance ambient");
    close(
        ambient(0.5),
        (e * 0.5).extend(1.0),
        3e-3,
        "× Texture3 baked AO",
    );
}

#[test]
fn programs_without_light_inputs_show_their_albedo_unlit() {
    // 188 programs read no light, SH, baked light, irradiance cube or emission; the game shows
    // their albedo (skyboxes through Texture8, stage backgrounds through Texture10, colorSet2
    // baked vertex light). They rendered black.
    let db = smush_viewer::shader_db::ShaderDatabase::get();
    let unlit = std::cell::Cell::new(0);
    let _ = db.find(|p| {
        unlit.set(unlit.get() + p.unlit() as usize);
        false
    });
    assert_eq!(unlit.get(), 188);
    let skyboxes = db.find(|p| p.unlit() && p.reads_texture(8)).is_some();
    assert!(skyboxes, "the Texture8 skybox programs are among them");
    let color = [0.6, 0.3, 0.1];
    // The centre of a full-screen quad of `program` whose `slot` holds `color` (a cube map for
    // Texture8), with colorSet2 when given.
    let centre = |program: &str, slot: TextureSlot, color_set2: Option<Vec4>| {
        let mut scene = Scene::default();
        let rgba = [color[0], color[1], color[2], 1.0];
        let texture = if slot == TextureSlot::DiffuseCube {
            solid_cube(&mut scene, "t", rgba)
        } else {
            float_texture(&mut scene, "t", rgba)
        };
        let m = material(program, RenderPass::Opaque).with_texture(slot, &texture);
        scene.materials.push(m);
        let mut q = full_quad(None);
        if let Some(c) = color_set2 {
            q.color_sets[1] = Some(vec![c; 4]);
        }
        scene.meshes.push(q);
        pixel(&render(&scene, &settings_with(|_| {})), W, 8, 8)
    };
    // A skybox reading only Texture8.
    close(
        centre("SFX_PBS_0200000000008000", TextureSlot::DiffuseCube, None),
        Vec3::from(color).extend(1.0),
        2e-3,
        "skybox",
    );
    // A stage background reading only Texture10.
    close(
        centre("SFX_PBS_0500000000000000", TextureSlot::Diffuse, None),
        Vec3::from(color).extend(1.0),
        2e-3,
        "Texture10 background",
    );
    // Texture0 times colorSet2 (rgb² × 7), the baked vertex light.
    let program = "SFX_PBS_0000000000100080";
    assert!(db.program(program).is_some_and(|p| p.unlit()));
    let raw = Vec4::new(0.4, 0.4, 0.2, 1.0);
    // colorSet2 is stored as 8-bit unorm.
    let raw8 = (raw * 255.0).round() / 255.0;
    let cs2 = twin::scale_color_set(2, raw8).truncate();
    close(
        centre(program, TextureSlot::Col, Some(raw)),
        (Vec3::from(color) * cs2).extend(1.0),
        4e-3,
        "Texture0 × colorSet2",
    );
}

/// "Clamp to border" returns the sampler's border colour outside 0–1: the emission map (black)
/// stretched twice over the quad by CustomVector6 shows white on its right half with a white
/// border, black with a black one, and the edge texel (black) with "clamp to edge".
#[test]
fn clamp_to_border_samples_the_border_colour() {
    let render = |wrap: WrapMode, border: f32| {
        let mut scene = Scene::default();
        let mut m = unlit_material(&mut scene, "border", RenderPass::Opaque, [0, 0, 0], 255);
        m.vectors[cv::UV_TRANSFORM_MAP1] = Some(Vec4::new(2.0, 1.0, 0.0, 0.0));
        let mut s = smush_viewer::scene::material::default_sampler(false);
        s.wraps = wrap;
        s.wrapt = wrap;
        // Nearest: with a 1-texel map, linear filtering would blend the border in everywhere.
        s.min_filter = MinFilter::Nearest;
        s.mag_filter = MagFilter::Nearest;
        (s.border_color.r, s.border_color.g, s.border_color.b) = (border, border, border);
        s.border_color.a = 1.0;
        m.samplers[TextureSlot::Emi.index()] = Some(s);
        add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(1.0));
        let mut r = renderer();
        let img = render_hdr(&mut r, &scene, &front_ortho(1.0), &settings(W, W));
        let (left, right) = (
            pixel(&img, W, W / 8, W / 2),
            pixel(&img, W, W - W / 8, W / 2),
        );
        (left[0], right[0])
    };
    let (l, r) = render(WrapMode::ClampToBorder, 1.0);
    assert!(l < 0.05 && r > 0.9, "white border: left {l}, right {r}");
    let (_, r) = render(WrapMode::ClampToBorder, 0.0);
    assert!(r < 0.05, "black border: right {r}");
    let (_, r) = render(WrapMode::ClampToEdge, 1.0);
    assert!(r < 0.05, "clamp to edge ignores the border: right {r}");
}
