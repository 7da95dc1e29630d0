//! Golden image of the demo scene at 128×128.
//!
//! Tolerance: a pixel matches when every channel is within 6/255 of the golden; at least 99.5%
//! of the pixels must match and none may differ by more than 48/255 (lavapipe is deterministic
//! on one machine; the slack absorbs LLVM/Mesa version differences in edge antialiasing-free
//! rasterisation and transcendental functions). Regenerate with `UPDATE_GOLDEN=1 cargo test golden`.
use crate::common::*;
use smush_viewer::load::demo::demo_scene;
use smush_viewer::scene::{Background, RenderSettings};

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/demo_128.png");

/// Compares with a golden PNG (or writes it with UPDATE_GOLDEN=1): at least 99.5% of pixels
/// within 6/255 on every channel, none off by more than 48/255.
fn compare_golden(img: &image::RgbaImage, path: &str) {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        if let Some(dir) = std::path::Path::new(path).parent() {
            std::fs::create_dir_all(dir).expect("golden dir");
        }
        img.save(path).expect("write golden");
        return;
    }
    let golden = image::open(path)
        .unwrap_or_else(|e| panic!("{path}: {e} (regenerate with UPDATE_GOLDEN=1)"))
        .to_rgba8();
    assert_eq!(golden.dimensions(), img.dimensions(), "{path}");
    let mut bad = 0;
    let mut worst = 0;
    for (a, b) in img.pixels().zip(golden.pixels()) {
        let d = (0..4)
            .map(|c| (a[c] as i32 - b[c] as i32).abs())
            .max()
            .unwrap_or(0);
        worst = worst.max(d);
        if d > 6 {
            bad += 1;
        }
    }
    let total = (img.width() * img.height()) as usize;
    let name = std::path::Path::new(path)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if bad * 200 > total || worst > 48 {
        let _ = img.save(std::env::temp_dir().join(format!("actual_{name}")));
    }
    assert!(
        bad * 200 <= total,
        "{path}: {bad} of {total} pixels differ by more than 6/255 (actual image in the temp dir)"
    );
    assert!(worst <= 48, "{path}: a pixel differs by {worst}/255");
}

#[test]
fn every_debug_mode_matches_its_golden_image() {
    let scene = demo_scene();
    let args = smush_viewer::cli::render_args(64, 64);
    let camera = smush_viewer::cli::camera_for(&scene, &args);
    let mut r = renderer();
    let gpu = r.upload_scene(&scene);
    let mut distinct = std::collections::HashSet::new();
    for mode in smush_viewer::scene::DebugMode::all() {
        let settings = RenderSettings {
            width: 64,
            height: 64,
            background: Background::parse("#333333").unwrap(),
            debug_mode: mode,
            ..Default::default()
        };
        let img = r.render(&gpu, &camera, &settings).expect("render");
        assert_no_gpu_errors(&r);
        distinct.insert(img.as_raw().clone());
        compare_golden(
            &img,
            &format!(
                "{}/tests/golden/debug/{}.png",
                env!("CARGO_MANIFEST_DIR"),
                mode.name()
            ),
        );
    }
    // The views really differ from each other (many slots hold the same default, so not all).
    assert!(
        distinct.len() >= 20,
        "only {} distinct debug images",
        distinct.len()
    );
}

#[test]
fn demo_scene_matches_golden_image() {
    let scene = demo_scene();
    let args = smush_viewer::cli::render_args(128, 128);
    let camera = smush_viewer::cli::camera_for(&scene, &args);
    let settings = RenderSettings {
        width: 128,
        height: 128,
        background: Background::parse("#333333").unwrap(),
        ..Default::default()
    };
    let mut r = renderer();
    let gpu = r.upload_scene(&scene);
    let img = r.render(&gpu, &camera, &settings).expect("render");
    assert_no_gpu_errors(&r);
    compare_golden(&img, GOLDEN);
}
