//! RoughnessToLod and the PRM specular path.
use crate::common::*;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::load::demo::{
    demo_scene, grid_center, pbr_material, prm_texture, sphere, METALNESS, ROUGHNESS,
};
use smush_viewer::scene::params::{cb, TextureSlot};
use smush_viewer::scene::{
    Camera, Projection, RenderPass, Scene, TextureData, TextureDimension, TextureFormat,
};
use smush_viewer::shader_db::known;
use smush_viewer::twin;

/// A 64×64, 7-mip Rgba16Float cube whose mip i is the solid value i / 6 in every face, so a
/// trilinear lookup at lod L returns exactly L / 6.
fn lod_probe_cube() -> TextureData {
    let mut data = Vec::new();
    for _face in 0..6 {
        for mip in 0..7u32 {
            let size = 64u32 >> mip;
            let v = half::f16::from_f32(mip as f32 / 6.0).to_le_bytes();
            let one = half::f16::from_f32(1.0).to_le_bytes();
            for _ in 0..size * size {
                data.extend_from_slice(&[v[0], v[1], v[0], v[1], v[0], v[1], one[0], one[1]]);
            }
        }
    }
    TextureData {
        width: 64,
        height: 64,
        depth_or_layers: 6,
        mip_count: 7,
        format: TextureFormat::Rgba16Float,
        dimension: TextureDimension::Cube,
        data,
    }
}

#[test]
fn roughness_to_lod_matches_twin() {
    let roughness = [0.15f32, 0.3, 0.45, 0.6, 0.75, 0.9];
    let mut scene = Scene::default();
    scene.add_texture("lod_probe", lod_probe_cube());
    for (i, &r) in roughness.iter().enumerate() {
        // A white metal: F0 = 1, so the specular cube term is exactly the cube value; no diffuse
        // (metal), no direct specular (CustomBoolean3 off).
        let mut m = pbr_material(
            &mut scene,
            &format!("probe{i}"),
            known::PBR,
            RenderPass::Opaque,
            [255, 255, 255, 255],
            [1.0, r, 1.0, 0.16],
        );
        m.textures[TextureSlot::SpecularCube.index()] = Some("lod_probe".into());
        m.booleans[cb::DIRECT_SPECULAR] = Some(false);
        add_quad(
            &mut scene,
            m,
            Vec3::new(-5.0 + 2.0 * i as f32, 0.0, 0.0),
            Vec2::splat(0.9),
        );
    }
    let mut r = renderer();
    let (w, h) = (96, 16);
    let cam = front_ortho(1.0);
    let hdr = render_hdr(&mut r, &scene, &cam, &settings(w, h));
    for (i, &rough) in roughness.iter().enumerate() {
        let x = (8 + 16 * i) as u32;
        let got = pixel(&hdr, w, x, 8);
        let expected = twin::roughness_to_lod(rough).clamp(0.0, 6.0) / 6.0 * twin::CUBE_SCALE;
        assert!(
            (got[0] - expected).abs() < 0.01,
            "roughness {rough}: GPU {} vs twin {expected}",
            got[0]
        );
    }
    // The guide's curve: base mip near roughness 0, last mip at roughness 1.
    assert!(twin::roughness_to_lod(0.01) < 0.0);
    assert!(twin::roughness_to_lod(1.0) > 6.0);
}

fn luminance(p: [f32; 4]) -> f32 {
    0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]
}

struct Highlight {
    peak: [f32; 4],
    /// Pixels brighter than half the peak's luminance.
    area: usize,
}

/// Measures the highlight inside the screen disc of a sphere.
fn highlight(
    hdr: &[[f32; 4]],
    w: u32,
    h: u32,
    cam: &Camera,
    center: Vec3,
    radius: f32,
) -> Highlight {
    let vp = cam.view_projection(w as f32 / h as f32);
    let c = vp.project_point3(center);
    let e = vp.project_point3(center + Vec3::Y * radius);
    let (cx, cy) = ((c.x * 0.5 + 0.5) * w as f32, (0.5 - c.y * 0.5) * h as f32);
    let rad = ((e.y - c.y) * 0.5 * h as f32).abs() * 0.95;
    let inside: Vec<[f32; 4]> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            (Vec2::new(x as f32 + 0.5, y as f32 + 0.5) - Vec2::new(cx, cy)).length() < rad
        })
        .map(|(x, y)| pixel(hdr, w, x, y))
        .collect();
    let peak = inside
        .iter()
        .copied()
        .max_by(|a, b| luminance(*a).total_cmp(&luminance(*b)))
        .unwrap_or([0.0; 4]);
    let area = inside
        .iter()
        .filter(|p| luminance(**p) > 0.5 * luminance(peak))
        .count();
    Highlight { peak, area }
}

fn demo_camera() -> Camera {
    Camera {
        target: Vec3::new(1.0, 0.0, 0.0),
        yaw_degrees: 0.0,
        pitch_degrees: 0.0,
        distance: 30.0,
        projection: Projection::Perspective {
            fov_y_degrees: 30.0,
        },
        near: 1.0,
        far: 100.0,
    }
}

#[test]
fn prm_specular_properties_on_the_demo_scene() {
    let scene = demo_scene();
    let (w, h) = (256, 192);
    let cam = demo_camera();
    let mut s = settings(w, h);
    s.bloom = false;
    let mut r = renderer();
    let hdr = render_hdr(&mut r, &scene, &cam, &s);
    let metal = METALNESS.len() - 1;
    let smooth = highlight(&hdr, w, h, &cam, grid_center(metal, 0), 0.9);
    let rough = highlight(
        &hdr,
        w,
        h,
        &cam,
        grid_center(metal, ROUGHNESS.len() - 1),
        0.9,
    );
    // Guide, PRM → Roughness: rougher = larger and darker highlight.
    assert!(
        luminance(smooth.peak) > 2.0 * luminance(rough.peak),
        "smooth {:?} vs rough {:?}",
        smooth.peak,
        rough.peak
    );
    assert!(
        smooth.area * 2 < rough.area,
        "smooth area {} vs rough area {}",
        smooth.area,
        rough.area
    );
    // Guide, PRM → Metalness: metals tint the highlight with the albedo (180,120,80), non-metals
    // have a white highlight.
    let dielectric = highlight(&hdr, w, h, &cam, grid_center(0, 0), 0.9);
    let tint = |p: [f32; 4]| p[0] / p[2].max(1e-4);
    assert!(
        tint(smooth.peak) > 3.0,
        "metal highlight {:?} is not tinted",
        smooth.peak
    );
    assert!(
        tint(dielectric.peak) < 0.5 * tint(smooth.peak),
        "dielectric {:?} vs metal {:?}",
        dielectric.peak,
        smooth.peak
    );
}

#[test]
fn specular_zero_on_a_non_metal_removes_the_highlight() {
    let render = |spec: f32, specular_on: bool| {
        let mut scene = Scene::default();
        let mut m = pbr_material(
            &mut scene,
            "s",
            known::PBR,
            RenderPass::Opaque,
            [120, 120, 120, 255],
            [0.0, 0.2, 1.0, spec],
        );
        let prm = prm_texture(&mut scene, 0.0, 0.2, 1.0, spec);
        m.textures[TextureSlot::Prm.index()] = Some(prm);
        if !specular_on {
            m.booleans[cb::DIRECT_SPECULAR] = Some(false);
            m.booleans[cb::INDIRECT_SPECULAR] = Some(false);
        }
        scene.materials.push(m);
        let mut sp = sphere("s", Vec3::ZERO, 1.0, 48, 24);
        sp.material = Some("s".into());
        scene.meshes.push(sp);
        let mut s = settings(96, 96);
        s.bloom = false;
        let mut r = renderer();
        render_hdr(&mut r, &scene, &front_ortho(1.2), &s)
    };
    let with = render(0.5, true);
    let without = render(0.0, true);
    let none = render(0.5, false);
    // The highlight pixel: where specular 0.5 adds the most.
    let (i, gain) = with
        .iter()
        .zip(&none)
        .map(|(a, b)| luminance(*a) - luminance(*b))
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0, 0.0));
    assert!(gain > 0.05, "specular 0.5 shows no highlight (gain {gain})");
    let remaining = luminance(without[i]) - luminance(none[i]);
    assert!(
        remaining.abs() < 0.02 * gain.max(1e-3) + 1e-3,
        "specular 0 still adds {remaining} at the highlight (0.5 added {gain})"
    );
    let _ = Vec4::ZERO;
}

#[derive(clap::Parser)]
struct RenderCli {
    #[command(flatten)]
    render: smush_viewer::cli::RenderArgs,
}

/// `render --light yaw,pitch[,intensity]` and `--light-color`: parsed into the frame's light,
/// and the lit side of a diffuse sphere follows the yaw (90 lights +X, screen right; −90 the
/// left); bad values are refused.
#[test]
fn the_light_option_places_and_colours_the_light() {
    use clap::Parser;
    let parse = |extra: &[&str]| {
        let args = ["smush-viewer", "-o", "x.png"].iter().chain(extra);
        RenderCli::try_parse_from(args).map(|c| smush_viewer::cli::settings_for(&c.render))
    };
    let s = parse(&["--light", "90,0,2", "--light-color", "1,0.5,0.25"]).unwrap();
    assert!(
        (s.light.direction - Vec3::X).length() < 1e-5,
        "{:?}",
        s.light.direction
    );
    assert_eq!(s.light.intensity, 2.0);
    assert_eq!(s.light.color, Vec3::new(1.0, 0.5, 0.25));
    let above = parse(&["--light", "0,90"]).unwrap();
    assert!((above.light.direction - Vec3::Y).length() < 1e-5);
    assert_eq!(
        above.light.intensity, 1.0,
        "intensity defaults to the light's own"
    );
    for bad in ["1", "1,2,-3", "a,b", "1,2,3,4", "nan,0"] {
        assert!(
            parse(&["--light", bad]).is_err(),
            "--light {bad} was accepted"
        );
    }
    assert!(parse(&["--light-color", "1,-1,1"]).is_err());

    // Diffuse only: specular off, so the brightness is N·L.
    let render = |yaw: &str| {
        let mut scene = Scene::default();
        let mut m = pbr_material(
            &mut scene,
            "s",
            known::PBR,
            RenderPass::Opaque,
            [150, 150, 150, 255],
            [0.0, 0.8, 1.0, 0.0],
        );
        m.booleans[cb::DIRECT_SPECULAR] = Some(false);
        m.booleans[cb::INDIRECT_SPECULAR] = Some(false);
        scene.materials.push(m);
        let mut sp = sphere("s", Vec3::ZERO, 1.0, 48, 24);
        sp.material = Some("s".into());
        scene.meshes.push(sp);
        let mut s = parse(&["--light", yaw, "--no-bloom"]).unwrap();
        s.width = 96;
        s.height = 96;
        let mut r = renderer();
        render_hdr(&mut r, &scene, &front_ortho(1.2), &s)
    };
    let halves = |img: &[[f32; 4]]| {
        let (mut left, mut right) = (0.0, 0.0);
        for (i, p) in img.iter().enumerate() {
            if (i % 96) < 48 {
                left += luminance(*p);
            } else {
                right += luminance(*p);
            }
        }
        (left, right)
    };
    // What the light adds: each image minus the same light at intensity 0 (the ambient term
    // is not left-right symmetric). N·L is 0 on the far half, and the two yaws mirror.
    let base = render("90,0,0");
    let direct = |yaw: &str| -> Vec<[f32; 4]> {
        render(yaw)
            .iter()
            .zip(&base)
            .map(|(a, b)| {
                let d = luminance(*a) - luminance(*b);
                [d, d, d, 1.0]
            })
            .collect()
    };
    let (l1, r1) = halves(&direct("90,0"));
    let (l2, r2) = halves(&direct("-90,0"));
    assert!(
        r1 > 0.0 && l1.abs() < 0.02 * r1,
        "light at +X adds left {l1}, right {r1}"
    );
    assert!(
        l2 > 0.0 && r2.abs() < 0.02 * l2,
        "light at -X adds left {l2}, right {r2}"
    );
    assert!((r1 - l2).abs() < 0.05 * r1, "not mirrored: {r1} vs {l2}");
}
