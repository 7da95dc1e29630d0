//! Issue 12's differences from the reference renderer, each against an expectation from the
//! guide or the game's data (docs/design.md, "Closer to the reference renderer"; the numbers
//! are recorded in BENCHMARKS.md). Final sRGB pixels, post-processing on, bloom off unless said.
use crate::common::*;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::load::demo::{col_texture, pbr_material};
use smush_viewer::scene::params::{cv, TextureSlot};
use smush_viewer::scene::{RenderPass, RenderSettings, Scene};
use smush_viewer::shader_db::known;

const W: u32 = 16;

fn final_center(scene: &Scene, s: &RenderSettings) -> [u8; 4] {
    let mut r = renderer();
    let gpu = r.upload_scene(scene);
    r.render_frame(&gpu, &front_ortho(1.0), s).expect("render");
    let img = r.read_output().expect("read output");
    assert_no_gpu_errors(&r);
    img.get_pixel(W / 2, W / 2).0
}

fn psnr(pairs: &[(u8, u8)]) -> f64 {
    let mse = pairs
        .iter()
        .map(|&(a, b)| (f64::from(a) - f64::from(b)).powi(2))
        .sum::<f64>()
        / pairs.len() as f64;
    10.0 * (255.0f64 * 255.0 / mse.max(1e-9)).log10()
}

/// Guide, Emi: "If CustomVector3 is set to (1.0, 1.0, 1.0, 1.0), the color on the emissive map
/// is the final color that will be rendered on screen." With the guide's post-processing
/// (which doubles linear colour) that holds only with emission at half scale, as the
/// reference renders it; at full scale (before issue 12) this PSNR was 15.7 dB.
#[test]
fn emission_at_custom_vector3_one_is_the_texel_colour_on_screen() {
    let mut pairs = Vec::new();
    for rgb in [
        [30, 30, 30],
        [80, 80, 80],
        [128, 128, 128],
        [180, 180, 180],
        [220, 220, 220],
        [200, 60, 20],
        [40, 120, 220],
    ] {
        let mut scene = Scene::default();
        let mut m = pbr_material(
            &mut scene,
            "glow",
            known::PBR_EMISSIVE_UV,
            RenderPass::Opaque,
            [0, 0, 0, 255],
            [0.0, 1.0, 1.0, 0.0],
        );
        let emi = col_texture(&mut scene, [rgb[0], rgb[1], rgb[2], 255]);
        m.textures[TextureSlot::Emi.index()] = Some(emi);
        m.vectors[cv::EMISSION_COLOR] = Some(Vec4::ONE);
        add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(2.0));
        let mut s = settings(W, W);
        s.bloom = false;
        let p = final_center(&scene, &s);
        for c in 0..3 {
            pairs.push((p[c], rgb[c]));
        }
    }
    let db = psnr(&pairs);
    println!("emission at CustomVector3 = 1 vs its texels: PSNR {db:.1} dB ({pairs:?})");
    assert!(db >= 30.0, "PSNR {db:.1} dB: {pairs:?}");
}

/// A dark tile (albedo 30/255, PRM rough 1, specular 58/255, AO 1) facing the camera under the
/// default light: the reference shows ~62/255, we showed ~81 before issue 12 (identity LUT,
/// full-scale sRGB-read cube). The remaining gap is our direct specular (textbook GGX with
/// Fresnel, where the reference's fit has none; the guide only says "mostly standard GGX").
#[test]
fn a_dark_albedo_tile_reads_close_to_the_reference() {
    let mut scene = Scene::default();
    let m = pbr_material(
        &mut scene,
        "dark",
        known::PBR,
        RenderPass::Opaque,
        [30, 30, 30, 255],
        [0.0, 1.0, 1.0, 58.0 / 255.0],
    );
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(2.0));
    let mut s = settings(W, W);
    s.bloom = false;
    let p = final_center(&scene, &s);
    println!("albedo 30/255 → {p:?} (reference ~62, before issue 12 ~81)");
    assert!((50..=72).contains(&p[0]), "{p:?}");
}

/// The built-in stage cube is linear data, as the game's BC6H cubes are: each face's 1×1 mip
/// is the mean of its 64×64 mip in the stored bytes. Decoded as sRGB, the means disagree.
#[test]
fn the_stage_cube_is_linear_data() {
    let cube = smush_viewer::load::builtin::stage_cube().unwrap();
    assert_eq!(cube.format, smush_viewer::scene::TextureFormat::Rgba8Unorm);
    let face_bytes: usize = (0..7).map(|m| (64usize >> m).pow(2) * 4).sum();
    let srgb = smush_viewer::scene::settings::srgb_to_linear;
    let (mut linear_err, mut srgb_err) = (0.0f32, 0.0f32);
    for face in 0..6 {
        let f = &cube.data[face * face_bytes..(face + 1) * face_bytes];
        let last = &f[face_bytes - 4..];
        for (c, &last_c) in last.iter().take(3).enumerate() {
            let texels = f[..64 * 64 * 4].iter().skip(c).step_by(4);
            let mean = texels.clone().map(|&b| f32::from(b)).sum::<f32>() / 4096.0;
            linear_err =
                linear_err.max((mean - f32::from(last_c)).abs() / f32::from(last_c).max(1.0));
            let mean_lin = texels.map(|&b| srgb(f32::from(b) / 255.0)).sum::<f32>() / 4096.0;
            let last_lin = srgb(f32::from(last_c) / 255.0);
            srgb_err = srgb_err.max((mean_lin - last_lin).abs() / last_lin.max(1e-3));
        }
    }
    println!(
        "1×1 mip vs mean of mip 0: linear {linear_err:.3}, sRGB-decoded {srgb_err:.3} (relative)"
    );
    assert!(linear_err < 0.1, "{linear_err}");
    assert!(srgb_err > 3.0 * linear_err, "{srgb_err} vs {linear_err}");
}
