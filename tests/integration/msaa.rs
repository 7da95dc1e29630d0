//! 4× MSAA (issue 12: silhouettes were stair-stepped): on by default, `--msaa 1|4`.
use crate::common::*;
use glam::{Mat4, Vec2, Vec3};
use smush_viewer::scene::{RenderPass, Scene};
use std::process::Command;

/// The HDR alpha of a white unlit quad turned 20° about the view axis (no edge follows the
/// pixel grid), over the transparent clear.
fn quad_alpha(msaa: u32) -> Vec<f32> {
    let mut scene = Scene::default();
    let m = unlit_material(
        &mut scene,
        "white",
        RenderPass::Opaque,
        [255, 255, 255],
        255,
    );
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(0.5));
    if let Some(mesh) = scene.meshes.last_mut() {
        mesh.transform = Mat4::from_rotation_z(20f32.to_radians());
    }
    let mut r = renderer();
    let mut s = settings(64, 64);
    s.msaa = msaa;
    s.bloom = false;
    render_hdr(&mut r, &scene, &front_ortho(1.0), &s)
        .iter()
        .map(|p| p[3])
        .collect()
}

#[test]
fn silhouette_edge_has_partial_coverage_with_msaa_4_and_none_with_msaa_1() {
    let partial = |a: &[f32]| a.iter().filter(|&&v| v > 0.05 && v < 0.95).count();
    let covered = |a: &[f32]| a.iter().filter(|&&v| v >= 0.95).count();
    let off = quad_alpha(1);
    let on = quad_alpha(4);
    assert_eq!(partial(&off), 0, "MSAA off still has partial coverage");
    // The quad's outline is ~4 × 32 px long: most edge pixels are partly covered.
    assert!(
        partial(&on) > 60,
        "only {} edge pixels are partly covered with 4× MSAA",
        partial(&on)
    );
    // Both draw the same quad: the same interior.
    let (a, b) = (covered(&off) as i64, covered(&on) as i64);
    assert!((a - b).abs() < 80, "interiors differ: {a} vs {b} px");
    assert_eq!(smush_viewer::scene::RenderSettings::default().msaa, 4);
}

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_smush-viewer"))
}

/// `render` of the demo at 48×48 over a transparent background: the alpha of its pixels.
fn render_alpha(msaa: &str) -> Vec<u8> {
    let dir = temp_dir(&format!("msaa{msaa}"));
    let out = dir.join("demo.png");
    let o = bin()
        .args(["render", "--width", "48", "--height", "48", "--no-bloom"])
        .args(["--background", "transparent", "--msaa", msaa, "-o"])
        .arg(&out)
        .output()
        .expect("run");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = image::open(&out).expect("png").to_rgba8();
    img.pixels().map(|p| p[3]).collect()
}

#[test]
fn msaa_option_takes_1_or_4_and_refuses_other_counts_with_exit_2() {
    for bad in ["2", "8", "0", "four"] {
        let o = bin()
            .args(["render", "-o", "x.png", "--msaa", bad])
            .output()
            .expect("run");
        assert_eq!(o.status.code(), Some(2), "--msaa {bad}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("1 (off) or 4"), "--msaa {bad}: {err}");
    }
    // Partly covered pixels: alpha strictly between 0 and 255, leaving out the demo's
    // alpha-blended plane over the background (one alpha value, its most common one).
    let partial = |a: &[u8]| {
        let mut counts = [0usize; 256];
        a.iter().for_each(|&v| counts[v as usize] += 1);
        let plane = (1..255).max_by_key(|&v| counts[v]).unwrap_or(0);
        (1..255)
            .filter(|&v| (v as i32 - plane as i32).abs() > 2)
            .map(|v| counts[v])
            .sum::<usize>()
    };
    let (off, on) = (partial(&render_alpha("1")), partial(&render_alpha("4")));
    assert_eq!(off, 0, "--msaa 1 still has partly covered pixels");
    assert!(on > 20, "--msaa 4: only {on} partly covered pixels");
}
