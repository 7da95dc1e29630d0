//! A stage's lights on the GPU: the frame's light array (LightChr, then LightStg0.. with no
//! fixed count), each mesh lit by its light set's light, a set the stage lacks falling back
//! to LightChr, and the scene parameters that reach shading (the specular cube's gain, the
//! rim light's amount). Pixels come from the HDR target and are checked against the CPU twin.
use crate::common::*;
use crate::material_model::float_texture;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::load::demo::{col_texture, quad};
use smush_viewer::load::program_params::fill_program_params;
use smush_viewer::scene::params::TextureSlot;
use smush_viewer::scene::settings::srgb_to_linear;
use smush_viewer::scene::{
    Light, LightSet, Material, RenderPass, RenderSettings, Scene, ShaderLabel, StageLighting,
};
use smush_viewer::twin;

const W: u32 = 16;
const ALBEDO: [u8; 4] = [180, 160, 140, 255];

/// Two camera-facing quads, the left half lit by `left`, the right by `right`; PRM metal 0,
/// rough 1, AO 0, specular 0, so a pixel is the direct diffuse alone.
fn two_quads(left: LightSet, right: LightSet, prm: [f32; 4]) -> Scene {
    let mut scene = Scene::default();
    let col = col_texture(&mut scene, ALBEDO);
    let prm = float_texture(&mut scene, "prm", prm);
    let mut m = Material::new(
        "m",
        ShaderLabel::new(smush_viewer::shader_db::known::PBR, RenderPass::Opaque),
    );
    fill_program_params(&mut m);
    let m = m
        .with_texture(TextureSlot::Col, &col)
        .with_texture(TextureSlot::Prm, &prm);
    scene.materials.push(m);
    for (x, set) in [(-0.5, left), (0.5, right)] {
        let mut q = quad("q", Vec3::new(x, 0.0, 0.0), Vec2::new(0.5, 1.0));
        q.material = Some("m".into());
        q.light_set = set;
        scene.meshes.push(q);
    }
    scene
}

fn light(toward: Vec3, color: Vec3, intensity: f32) -> Light {
    Light {
        direction: toward.normalize(),
        color,
        intensity,
    }
}

fn base_settings() -> RenderSettings {
    let mut s = settings(W, W);
    s.bloom = false;
    s.toggles.shadows = false;
    s.light = light(Vec3::new(0.0, 0.0, 1.0), Vec3::splat(4.0), 1.0);
    s
}

/// The direct diffuse the twin gives for `l` on the +Z quads.
fn expected(l: &Light) -> Vec3 {
    let albedo = Vec3::new(
        srgb_to_linear(ALBEDO[0] as f32 / 255.0),
        srgb_to_linear(ALBEDO[1] as f32 / 255.0),
        srgb_to_linear(ALBEDO[2] as f32 / 255.0),
    );
    let n_dot_l = l.direction.normalize().dot(Vec3::Z).max(0.0);
    twin::diffuse_direct(l.color * l.intensity, albedo, n_dot_l)
}

fn close(got: [f32; 4], want: Vec3, what: &str) {
    for c in 0..3 {
        assert!(
            (got[c] - want[c]).abs() <= 2e-3_f32.max(want[c].abs() * 5e-3),
            "{what}: GPU {got:?} vs twin {want}"
        );
    }
}

fn stage_of(lights: &[Light]) -> StageLighting {
    StageLighting {
        lights: lights
            .iter()
            .enumerate()
            .map(|(i, l)| (format!("LightStg{i}"), *l))
            .collect(),
        ..Default::default()
    }
}

#[test]
fn each_mesh_takes_its_light_sets_light_from_an_array_of_any_length() {
    let red = light(Vec3::new(0.3, 0.2, 1.0), Vec3::new(5.0, 0.5, 0.25), 1.0);
    let blue = light(Vec3::new(-0.4, 0.5, 1.0), Vec3::new(0.5, 1.0, 6.0), 0.5);
    let green = light(Vec3::new(0.0, -0.6, 1.0), Vec3::new(0.2, 3.0, 0.2), 2.0);
    let mut s = base_settings();
    let chr = s.light;
    // More stage lights than any frame before: the array grows (LightStg2 is its 4th entry).
    s.stage = stage_of(&[red, blue, green]);
    let mut r = renderer();
    for (set, want, what) in [
        (LightSet::Stage(0), red, "LightStg0"),
        (LightSet::Stage(1), blue, "LightStg1"),
        (LightSet::Stage(2), green, "LightStg2"),
        // A light the stage lacks: LightChr.
        (LightSet::Stage(7), chr, "LightStg7 (missing)"),
    ] {
        let scene = two_quads(LightSet::Fighter, set, [0.0, 1.0, 0.0, 0.0]);
        let hdr = render_hdr(&mut r, &scene, &front_ortho(1.0), &s);
        close(
            pixel(&hdr, W, 4, 8),
            expected(&chr),
            "the fighter quad (LightChr)",
        );
        close(pixel(&hdr, W, 12, 8), expected(&want), what);
    }
    // Without a stage every set is lit by LightChr.
    let scene = two_quads(LightSet::Stage(0), LightSet::Stage(1), [0.0, 1.0, 0.0, 0.0]);
    let hdr = render_hdr(&mut r, &scene, &front_ortho(1.0), &base_settings());
    close(pixel(&hdr, W, 4, 8), expected(&chr), "LightStg0, no stage");
    close(pixel(&hdr, W, 12, 8), expected(&chr), "LightStg1, no stage");
    assert_no_gpu_errors(&r);
}

#[test]
fn the_light_set_of_an_uploaded_mesh_changes_with_a_queue_write() {
    let red = light(Vec3::new(0.3, 0.2, 1.0), Vec3::new(5.0, 0.5, 0.25), 1.0);
    let mut s = base_settings();
    let chr = s.light;
    s.stage = stage_of(&[red]);
    let mut r = renderer();
    let scene = two_quads(LightSet::Fighter, LightSet::Fighter, [0.0, 1.0, 0.0, 0.0]);
    let mut gpu = r.upload_scene(&scene);
    let cam = front_ortho(1.0);
    let before = smush_viewer::gpu::counters::counts();
    gpu.meshes[1].write_light_set(&r.context().queue, LightSet::Stage(0));
    assert_eq!(
        smush_viewer::gpu::counters::counts(),
        before,
        "a light set change creates nothing"
    );
    r.render_frame(&gpu, &cam, &s).expect("render");
    let hdr = r.read_hdr().expect("read hdr");
    close(pixel(&hdr, W, 4, 8), expected(&chr), "still LightChr");
    close(pixel(&hdr, W, 12, 8), expected(&red), "now LightStg0");
    assert_no_gpu_errors(&r);
}

#[test]
fn the_stages_cube_gain_scales_reflections_and_its_fresnel_colour_the_rim() {
    // Metal 1, rough 0.3, AO 1, specular 0.5: the reflection is the cube term (no light).
    let scene = two_quads(LightSet::Fighter, LightSet::Stage(0), [1.0, 0.3, 1.0, 0.5]);
    let mut r = renderer();
    let cam = front_ortho(1.0);
    let mut s = base_settings();
    s.light.intensity = 0.0;
    s.toggles.rim = false;
    let full = render_hdr(&mut r, &scene, &cam, &s);
    s.stage.scene.ibl_gain = Vec3::new(0.5, 0.25, 0.0);
    let scaled = render_hdr(&mut r, &scene, &cam, &s);
    let (a, b) = (pixel(&full, W, 12, 8), pixel(&scaled, W, 12, 8));
    assert!(a[0] > 0.02, "the cube reflects: {a:?}");
    for (c, gain) in [(0, 0.5), (1, 0.25), (2, 0.0)] {
        assert!(
            (b[c] - a[c] * gain).abs() <= 2e-3_f32.max(a[c] * 5e-3),
            "channel {c}: {a:?} × {gain} vs {b:?}"
        );
    }

    // g_fresnelColor's alpha is the rim's amount: 0 draws as no rim at all; its colour tints
    // the rim (tilted normals give the quad a grazing edge).
    let mut rim_scene = two_quads(LightSet::Fighter, LightSet::Fighter, [0.0, 1.0, 1.0, 0.5]);
    for m in &mut rim_scene.meshes {
        m.normals = Some(vec![Vec3::new(0.95, 0.0, 0.3).normalize(); 4]);
        m.tangents = None;
        m.generate_tangents();
    }
    rim_scene.materials[0].vectors[smush_viewer::scene::params::cv::RIM_COLOR] =
        Some(Vec4::new(1.0, 1.0, 1.0, 1.0));
    let mut s = base_settings();
    s.light = light(Vec3::new(1.0, 0.0, 0.4), Vec3::splat(4.0), 1.0);
    let mut lit = |f: &dyn Fn(&mut RenderSettings)| {
        let mut s = s.clone();
        f(&mut s);
        pixel(&render_hdr(&mut r, &rim_scene, &cam, &s), W, 8, 8)
    };
    let with_rim = lit(&|_| {});
    let no_rim = lit(&|s| s.toggles.rim = false);
    let zero_amount = lit(&|s| s.stage.scene.fresnel_color = Vec4::new(1.0, 1.0, 1.0, 0.0));
    assert!(
        (with_rim[0] - no_rim[0]).abs() > 1e-3,
        "the rim shows: {with_rim:?} vs {no_rim:?}"
    );
    for c in 0..3 {
        assert!(
            (zero_amount[c] - no_rim[c]).abs() < 1e-3,
            "{zero_amount:?} vs {no_rim:?}"
        );
    }
    assert_no_gpu_errors(&r);
}
