//! Pass order: `_opaque` → `_far` → `_sort` (back to front) → bloom → `_near`.
use crate::common::*;
use glam::{Vec2, Vec3};
use smush_viewer::scene::material::blend_presets;
use smush_viewer::scene::params::cv;
use smush_viewer::scene::{RenderPass, Scene};

fn max_bloom(pass: RenderPass) -> f32 {
    let mut scene = Scene::default();
    let mut m = unlit_material(&mut scene, "glow", pass, [255, 255, 255], 255);
    m.vectors[cv::EMISSION_COLOR] = Some(glam::Vec4::new(10.0, 10.0, 10.0, 1.0));
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(0.5));
    let mut r = renderer();
    let gpu = r.upload_scene(&scene);
    r.render_frame(&gpu, &front_ortho(1.0), &settings(64, 64))
        .expect("render");
    let (_, _, bloom) = r.read_bloom().expect("bloom");
    assert_no_gpu_errors(&r);
    bloom
        .iter()
        .map(|p| p[0].max(p[1]).max(p[2]))
        .fold(0.0, f32::max)
}

#[test]
fn near_pass_emission_contributes_no_bloom() {
    let opaque = max_bloom(RenderPass::Opaque);
    let near = max_bloom(RenderPass::Near);
    assert!(
        opaque > 0.1,
        "an opaque emissive quad should bloom (max {opaque})"
    );
    assert_eq!(near, 0.0, "a _near emissive quad bloomed (max {near})");
}

#[test]
fn sort_mesh_behind_an_opaque_mesh_is_hidden() {
    let mut scene = Scene::default();
    let red = unlit_material(&mut scene, "red", RenderPass::Opaque, [255, 0, 0], 255);
    add_quad(&mut scene, red, Vec3::ZERO, Vec2::splat(0.5));
    let mut green = unlit_material(&mut scene, "green", RenderPass::Sort, [0, 255, 0], 255);
    green.blend_state = Some(blend_presets::straight_alpha());
    add_quad(
        &mut scene,
        green,
        Vec3::new(0.0, 0.0, -1.0),
        Vec2::splat(0.9),
    );
    let mut r = renderer();
    let hdr = render_hdr(&mut r, &scene, &front_ortho(1.0), &settings(32, 32));
    let center = pixel(&hdr, 32, 16, 16);
    assert!(
        center[0] > 0.9 && center[1] < 1e-3,
        "centre {center:?}: the _sort quad behind shows through"
    );
    let edge = pixel(&hdr, 32, 2, 16);
    assert!(
        edge[1] > 0.9 && edge[0] < 1e-3,
        "edge {edge:?}: the _sort quad should be visible around the opaque one"
    );
}

#[test]
fn overlapping_sort_planes_composite_back_to_front_in_any_list_order() {
    let build = |front_first: bool| {
        let mut scene = Scene::default();
        let mut front = unlit_material(&mut scene, "front", RenderPass::Sort, [255, 0, 0], 128);
        let mut back = unlit_material(&mut scene, "back", RenderPass::Sort, [0, 0, 255], 128);
        front.blend_state = Some(blend_presets::straight_alpha());
        back.blend_state = Some(blend_presets::straight_alpha());
        let quads = [
            (front, Vec3::new(0.0, 0.0, 0.5)),
            (back, Vec3::new(0.0, 0.0, 0.0)),
        ];
        let order: Vec<usize> = if front_first { vec![0, 1] } else { vec![1, 0] };
        for i in order {
            add_quad(&mut scene, quads[i].0.clone(), quads[i].1, Vec2::splat(0.5));
        }
        scene
    };
    let mut r = renderer();
    let a = render_hdr(&mut r, &build(true), &front_ortho(1.0), &settings(16, 16));
    let b = render_hdr(&mut r, &build(false), &front_ortho(1.0), &settings(16, 16));
    let (pa, pb) = (pixel(&a, 16, 8, 8), pixel(&b, 16, 8, 8));
    for ch in 0..4 {
        assert!(
            (pa[ch] - pb[ch]).abs() < 1.0 / 255.0,
            "list order changed the result: {pa:?} vs {pb:?}"
        );
    }
    // Back (blue) first, then front (red) over it, onto a transparent clear:
    // rgb = red·α + blue·α·(1 − α), alpha = α + α(1 − α).
    let alpha = 128.0 / 255.0;
    let expected = [
        alpha,
        0.0,
        alpha * (1.0 - alpha),
        alpha + alpha * (1.0 - alpha),
    ];
    for ch in 0..4 {
        assert!(
            (pa[ch] - expected[ch]).abs() < 3.0 / 255.0,
            "composite {pa:?}, expected {expected:?}"
        );
    }
}

#[test]
fn alpha_to_coverage_dithers_by_alpha_in_any_order() {
    let build = |a2c: bool, front_first: bool| {
        let mut scene = Scene::default();
        let back = unlit_material(&mut scene, "back", RenderPass::Opaque, [0, 0, 255], 255);
        let mut front = unlit_material(&mut scene, "front", RenderPass::Opaque, [255, 0, 0], 128);
        front.blend_state = Some(ssbh_data::matl_data::BlendStateData {
            alpha_sample_to_coverage: a2c,
            ..blend_presets::opaque()
        });
        let quads = [(front, Vec3::new(0.0, 0.0, 0.5)), (back, Vec3::ZERO)];
        for i in if front_first { [0, 1] } else { [1, 0] } {
            add_quad(&mut scene, quads[i].0.clone(), quads[i].1, Vec2::splat(0.8));
        }
        scene
    };
    let mut r = renderer();
    let a = render_hdr(
        &mut r,
        &build(true, true),
        &front_ortho(1.0),
        &settings(16, 16),
    );
    let b = render_hdr(
        &mut r,
        &build(true, false),
        &front_ortho(1.0),
        &settings(16, 16),
    );
    let p = pixel(&a, 16, 8, 8);
    // 4× MSAA: alpha ≈ 0.5 covers some of the 4 samples (how many is the driver's choice;
    // lavapipe takes 3), the resolve averages them: a mix, never all front or all back.
    assert!(
        (0.2..=0.8).contains(&p[0]) && (p[0] + p[2] - 1.0).abs() < 1e-2,
        "a2c pixel {p:?} is not a coverage mix"
    );
    let q = pixel(&b, 16, 8, 8);
    for c in 0..4 {
        assert!(
            (p[c] - q[c]).abs() < 1e-3,
            "alpha-to-coverage depends on draw order: {p:?} vs {q:?}"
        );
    }
    let plain = render_hdr(
        &mut r,
        &build(false, true),
        &front_ortho(1.0),
        &settings(16, 16),
    );
    let p = pixel(&plain, 16, 8, 8);
    assert!(
        p[0] > 0.99 && p[2] < 1e-3,
        "without a2c the opaque front quad covers: {p:?}"
    );
}

#[test]
fn receiving_programs_are_shadowed_by_an_occluder() {
    use smush_viewer::load::demo::pbr_material;
    use smush_viewer::shader_db::known;
    let mut scene = Scene::default();
    // PBR (SFX_PBS_0100000008008269) receives shadows.
    let ground = pbr_material(
        &mut scene,
        "ground",
        known::PBR,
        RenderPass::Opaque,
        [150, 150, 150, 255],
        [0.0, 1.0, 1.0, 0.0],
    );
    add_quad(&mut scene, ground, Vec3::ZERO, Vec2::splat(2.0));
    let blocker = pbr_material(
        &mut scene,
        "blocker",
        known::PBR,
        RenderPass::Opaque,
        [150, 150, 150, 255],
        [0.0, 1.0, 1.0, 0.0],
    );
    add_quad(
        &mut scene,
        blocker,
        Vec3::new(1.0, 0.0, 2.0),
        Vec2::splat(0.4),
    );
    let run = |shadows: bool| {
        let mut s = settings(32, 32);
        s.bloom = false;
        s.light.direction = Vec3::new(1.0, 0.0, 1.0).normalize();
        s.toggles.shadows = shadows;
        let mut r = renderer();
        render_hdr(&mut r, &scene, &front_ortho(2.0), &s)
    };
    // World (x, y) → pixel on the 32² ortho(2) view.
    let at = |img: &[[f32; 4]], x: f32, y: f32| {
        pixel(img, 32, ((x + 2.0) * 8.0) as u32, ((2.0 - y) * 8.0) as u32)
    };
    let lum = |p: [f32; 4]| p[0] + p[1] + p[2];
    let on = run(true);
    let off = run(false);
    // The blocker at x = 1, two units toward the light along (1, 0, 1): its shadow is at x = −1.
    let shadowed = lum(at(&on, -1.0, 0.0));
    let lit = lum(at(&on, -1.0, 1.5));
    assert!(shadowed < 0.7 * lit, "no shadow: {shadowed} vs lit {lit}");
    assert!(
        (lum(at(&off, -1.0, 0.0)) - lit).abs() < 0.02 * lit,
        "shadows off must light the same spot"
    );
}
