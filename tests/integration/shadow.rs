//! The variance shadow map: moments, the Chebyshev/VSM function and the lookup, GPU vs the CPU
//! twins in `twin::shadow`.
use crate::common::*;
use glam::{Vec2, Vec3};
use smush_viewer::load::demo::pbr_material;
use smush_viewer::render::shadow::{light_view_projection, ShadowPass, MOMENTS_SIZE};
use smush_viewer::render::shadow_probe::ShadowProbe;
use smush_viewer::render::Renderer;
use smush_viewer::scene::{Light, RenderPass, Scene};
use smush_viewer::shader_db::known;
use smush_viewer::twin;

fn add_plane(scene: &mut Scene, label: &str, center: Vec3, half: Vec2) {
    let m = pbr_material(
        scene,
        label,
        known::PBR,
        RenderPass::Opaque,
        [128, 128, 128, 255],
        [0.0, 0.5, 1.0, 0.5],
    );
    add_quad(scene, m, center, half);
}

fn light_from_z() -> Light {
    Light {
        direction: Vec3::Z,
        ..Default::default()
    }
}

/// Uploads the scene, renders its shadow map and returns the pass (the GPU work is submitted).
fn render_shadow(r: &mut Renderer, scene: &Scene, light: &Light) -> ShadowPass {
    let gpu = r.upload_scene(scene);
    let ctx = r.context();
    let shadow = ShadowPass::new(&ctx.device, r.mesh_layout());
    shadow.draw_now(&ctx.device, &ctx.queue, &gpu, light.direction);
    shadow
}

#[test]
fn light_box_contains_the_scene_nearest_the_light_first() {
    let bounds = (Vec3::new(-1.0, -2.0, -3.0), Vec3::new(2.0, 1.0, 0.5));
    let dir = Vec3::new(0.3, 0.8, 0.5);
    let m = light_view_projection(bounds, dir);
    for i in 0..8 {
        let c = Vec3::new(
            if i & 1 == 0 { bounds.0.x } else { bounds.1.x },
            if i & 2 == 0 { bounds.0.y } else { bounds.1.y },
            if i & 4 == 0 { bounds.0.z } else { bounds.1.z },
        );
        let p = twin::shadow::shadow_coords(m, c);
        assert!(
            p.x > 0.0 && p.x < 1.0 && p.y > 0.0 && p.y < 1.0,
            "{c} → {p}"
        );
        assert!(p.z > 0.0 && p.z < 1.0, "{c} → {p}");
    }
    // Moving toward the light lowers the depth.
    let a = twin::shadow::shadow_coords(m, Vec3::ZERO).z;
    let b = twin::shadow::shadow_coords(m, dir.normalize() * 0.5).z;
    assert!(b < a, "{b} !< {a}");
}

#[test]
fn moments_of_flat_planes_are_depth_and_depth_squared() {
    let mut r = renderer();
    let mut scene = Scene::default();
    // Two planes facing the light at different depths, side by side.
    add_plane(
        &mut scene,
        "near",
        Vec3::new(-1.5, 0.0, 0.0),
        Vec2::splat(1.2),
    );
    add_plane(
        &mut scene,
        "far",
        Vec3::new(1.5, 0.0, -2.0),
        Vec2::splat(1.2),
    );
    let light = light_from_z();
    let shadow = render_shadow(&mut r, &scene, &light);
    let moments = shadow
        .read_moments(&r.context().device, &r.context().queue)
        .expect("moments");
    assert_no_gpu_errors(&r);
    let bounds = scene.bounds().expect("bounds");
    let m = light_view_projection(bounds, light.direction);
    let mut checked = 0;
    for center in [Vec3::new(-1.5, 0.0, 0.0), Vec3::new(1.5, 0.0, -2.0)] {
        for dx in [-0.8f32, 0.0, 0.8] {
            for dy in [-0.8f32, 0.0, 0.8] {
                let p = center + Vec3::new(dx, dy, 0.0);
                let c = twin::shadow::shadow_coords(m, p);
                let (x, y) = (
                    (c.x * MOMENTS_SIZE as f32) as u32,
                    (c.y * MOMENTS_SIZE as f32) as u32,
                );
                let got = moments[(y * MOMENTS_SIZE + x) as usize];
                let (m1, m2) = twin::shadow::moments([c.z; 4]);
                // Tolerance: Rg16Float rounding (≤ 2^-11 relative) of values up to 1.
                assert!(
                    (got[0] - m1).abs() < 1e-3 && (got[1] - m2).abs() < 1e-3,
                    "at {p}: GPU {got:?} vs twin ({m1}, {m2})"
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 18);
    // The far plane really is deeper, and the cleared background reads as depth 1.
    let depth_at = |p: Vec3| {
        let c = twin::shadow::shadow_coords(m, p);
        moments[((c.y * MOMENTS_SIZE as f32) as u32 * MOMENTS_SIZE
            + (c.x * MOMENTS_SIZE as f32) as u32) as usize]
    };
    assert!(depth_at(Vec3::new(1.5, 0.0, -2.0))[0] > depth_at(Vec3::new(-1.5, 0.0, 0.0))[0] + 0.5);
    assert_eq!(depth_at(Vec3::new(0.0, 1.3, 0.0)), [1.0, 1.0]);
}

#[test]
fn variance_shadow_on_the_gpu_matches_the_twin() {
    let mut r = renderer();
    let scene = Scene::default();
    let shadow = render_shadow(&mut r, &scene, &light_from_z());
    let ctx = r.context();
    let probe = ShadowProbe::new(&ctx.device, &shadow);
    let mut inputs = Vec::new();
    for m1 in [0.0f32, 0.25, 0.5, 0.9] {
        for var in [0.0f32, 0.0005, 0.01, 0.1] {
            for dz in [-0.1f32, 0.0, 0.01, 0.05, 0.2, 0.5] {
                inputs.push(Vec3::new(m1, m1 * m1 + var, m1 + dz));
            }
        }
    }
    // Negative variance from rounding must clamp, not go NaN.
    inputs.push(Vec3::new(0.5, 0.2, 0.6));
    let got = probe
        .variance_shadow(&ctx.device, &ctx.queue, &shadow, &inputs)
        .expect("probe");
    assert_no_gpu_errors(&r);
    assert_eq!(got.len(), inputs.len());
    for (v, g) in inputs.iter().zip(&got) {
        let expected = twin::shadow::variance_shadow(v.x, v.y, v.z);
        assert!(
            (g - expected).abs() < 1e-4,
            "(m1, m2, z) = {v}: GPU {g} vs twin {expected}"
        );
    }
    // The formula's shape: at or in front of the occluder lit, far behind it dark.
    assert_eq!(twin::shadow::variance_shadow(0.5, 0.25, 0.5), 1.0);
    assert!(twin::shadow::variance_shadow(0.5, 0.25, 0.7) < 1e-3);
}

#[test]
fn point_behind_an_occluder_is_shadowed_and_a_lit_point_is_not() {
    let mut r = renderer();
    let mut scene = Scene::default();
    add_plane(&mut scene, "ground", Vec3::ZERO, Vec2::splat(3.0));
    add_plane(
        &mut scene,
        "occluder",
        Vec3::new(0.0, 0.0, 1.0),
        Vec2::splat(1.0),
    );
    let shadow = render_shadow(&mut r, &scene, &light_from_z());
    let ctx = r.context();
    let probe = ShadowProbe::new(&ctx.device, &shadow);
    let shadowed = [
        Vec3::ZERO,
        Vec3::new(0.5, -0.5, 0.0),
        Vec3::new(-0.7, 0.7, 0.0),
    ];
    let lit = [
        Vec3::new(2.5, 0.0, 0.0),
        Vec3::new(-2.0, 2.0, 0.0),
        // On the occluder itself, and between the occluder and the light.
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(0.3, 0.2, 1.5),
    ];
    let points: Vec<Vec3> = shadowed.iter().chain(lit.iter()).copied().collect();
    let got = probe
        .shadow_at(&ctx.device, &ctx.queue, &shadow, &points)
        .expect("probe");
    assert_no_gpu_errors(&r);
    let bounds = scene.bounds().expect("bounds");
    let m = light_view_projection(bounds, Vec3::Z);
    for (i, p) in points.iter().enumerate() {
        // The GPU's light-space coordinates are the twin's.
        let c = twin::shadow::shadow_coords(m, *p);
        assert!(
            (Vec3::new(got[i].y, got[i].z, got[i].w) - c)
                .abs()
                .max_element()
                < 1e-4,
            "{p}: GPU coords {:?} vs twin {c}",
            got[i]
        );
        if i < shadowed.len() {
            assert!(got[i].x < 0.1, "{p} should be shadowed: {}", got[i].x);
        } else {
            assert!(got[i].x > 0.9, "{p} should be lit: {}", got[i].x);
        }
    }
}

/// Ground at z = 0 and, when `occluder` is given, a quad above it in that pass at z = 1, lit
/// from +X+Z so its shadow falls beside it: rendered from the front, 32² px over ±2 units.
fn ground_and_occluder(occluder: Option<(RenderPass, bool)>) -> Vec<[f32; 4]> {
    let mut r = renderer();
    let mut scene = Scene::default();
    add_plane(&mut scene, "ground", Vec3::ZERO, Vec2::splat(3.0));
    if let Some((pass, casts)) = occluder {
        let m = pbr_material(
            &mut scene,
            "occluder",
            known::PBR,
            pass,
            [200, 200, 200, 255],
            [0.0, 0.5, 1.0, 0.5],
        );
        add_quad(&mut scene, m, Vec3::new(0.5, 0.0, 1.0), Vec2::splat(0.4));
        if let Some(mesh) = scene.meshes.last_mut() {
            mesh.cast_shadow = casts;
        }
    }
    let mut s = settings(32, 32);
    s.bloom = false;
    s.light.direction = Vec3::new(1.0, 0.0, 1.0).normalize();
    render_hdr(&mut r, &scene, &front_ortho(2.0), &s)
}

#[test]
fn sort_meshes_cast_shadows_unless_numshexb_turns_casting_off() {
    // The occluder's shadow on the ground is centred on (−0.5, 0): pixel (12, 16).
    let lum = |img: &[[f32; 4]]| {
        let p = pixel(img, 32, 12, 16);
        p[0] + p[1] + p[2]
    };
    let open = lum(&ground_and_occluder(None));
    assert!(open > 0.05, "the ground is lit: {open}");
    for pass in [RenderPass::Opaque, RenderPass::Sort] {
        let shadowed = lum(&ground_and_occluder(Some((pass, true))));
        assert!(
            shadowed < 0.6 * open,
            "{pass:?} occluder casts: {shadowed} vs unshadowed {open}"
        );
        let off = lum(&ground_and_occluder(Some((pass, false))));
        assert!(
            (off - open).abs() < 0.02 * open,
            "{pass:?} occluder with cast_shadow off: {off} vs {open}"
        );
    }
}

/// Issue 12's saw-tooth terminator: the demo's skin sphere (wrap lighting, CustomVector30.y
/// = 3, so light reaches past the terminator) shadowed itself in steps one moments texel wide
/// under the default light. Seen alone (the whole demo still in the shadow map), the lit
/// fraction (shadows on ÷ off) must follow N·L: within each N·L band of 0.03 it may vary by
/// little, where the steps made it vary by ~0.3 (texel edges cut across the bands). And the
/// shadow must still darken what is really behind something (the lookup's normal offset does
/// not lose real shadows).
#[test]
fn a_lit_sphere_has_no_shadow_steps_and_still_casts() {
    const S: u32 = 128;
    let scene = smush_viewer::load::demo::demo_scene();
    let radius = smush_viewer::load::demo::RADIUS;
    let center = Vec3::new(2.5 * 2.2 + 0.4, 2.2, 0.0);
    let mut cam = front_ortho(radius * 1.05);
    cam.target = center;
    let mut r = renderer();
    let toward = Light::default().direction;
    let mut s = settings(S, S);
    s.bloom = false;
    let on = render_hdr(&mut r, &scene, &cam, &s);
    s.toggles.shadows = false;
    let off = render_hdr(&mut r, &scene, &cam, &s);
    // Per N·L band from −0.3 by 0.03: the lowest and highest lit fraction.
    let mut bands = [(f32::MAX, f32::MIN); 20];
    let mut checked = 0;
    for y in 0..S {
        for x in 0..S {
            let p = Vec2::new(
                ((x as f32 + 0.5) / S as f32 * 2.0 - 1.0) * 1.05,
                (1.0 - (y as f32 + 0.5) / S as f32 * 2.0) * 1.05,
            );
            let r2 = p.length_squared();
            // Inside the silhouette, away from its facets' edge.
            if r2 > 0.9 {
                continue;
            }
            let n = Vec3::new(p.x, p.y, (1.0 - r2).sqrt());
            let band = ((n.dot(toward) + 0.3) / 0.03).floor();
            let (a, b) = (pixel(&on, S, x, y)[0], pixel(&off, S, x, y)[0]);
            if (0.0..20.0).contains(&band) && b > 0.02 {
                let e = &mut bands[band as usize];
                let lit = a / b;
                *e = (e.0.min(lit), e.1.max(lit));
                checked += 1;
            }
        }
    }
    let spreads: Vec<f32> = bands
        .iter()
        .filter(|(lo, hi)| hi >= lo)
        .map(|(lo, hi)| hi - lo)
        .collect();
    println!("{checked} pixels near the terminator; lit-fraction spread per band: {spreads:.3?}");
    assert!(checked > 1000, "{checked} pixels");
    let worst = spreads.iter().copied().fold(0.0, f32::max);
    assert!(
        worst < 0.12,
        "shadow steps: a band's lit fraction spans {worst}"
    );

    // A sphere behind another along the light: its side facing the light is in shadow.
    let mut scene = Scene::default();
    let m = pbr_material(
        &mut scene,
        "ball",
        known::PBR,
        RenderPass::Opaque,
        [150, 150, 150, 255],
        [0.0, 1.0, 1.0, 0.0],
    );
    scene.materials.push(m);
    for (name, at) in [("front", Vec3::ZERO), ("behind", -toward * 2.5)] {
        let mut ball = smush_viewer::load::demo::sphere(name, at, 1.0, 48, 32);
        ball.material = Some("ball".into());
        scene.meshes.push(ball);
    }
    let cam = front_ortho(3.0);
    s.toggles.shadows = true;
    let shadowed = render_hdr(&mut r, &scene, &cam, &s);
    s.toggles.shadows = false;
    let unshadowed = render_hdr(&mut r, &scene, &cam, &s);
    // The back sphere's point facing the light, where the front one's silhouette is not.
    let q = -toward * 2.5 + (toward + Vec3::new(-0.3, 0.0, 0.0)).normalize() * 0.95;
    let px = ((q.x / 3.0 * 0.5 + 0.5) * S as f32) as u32;
    let py = ((0.5 - q.y / 3.0 * 0.5) * S as f32) as u32;
    let (a, b) = (
        pixel(&shadowed, S, px, py)[0],
        pixel(&unshadowed, S, px, py)[0],
    );
    assert!(
        a < b * 0.7,
        "the front sphere shadows the back one: {a} vs {b}"
    );
    assert_no_gpu_errors(&r);
}
