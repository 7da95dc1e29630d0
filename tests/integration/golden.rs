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
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        img.save(GOLDEN).expect("write golden");
        return;
    }
    let golden = image::open(GOLDEN)
        .expect("tests/golden/demo_128.png (regenerate with UPDATE_GOLDEN=1)")
        .to_rgba8();
    assert_eq!(golden.dimensions(), img.dimensions());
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
    if bad * 200 > total || worst > 48 {
        let _ = img.save(std::env::temp_dir().join("demo_128_actual.png"));
    }
    assert!(
        bad * 200 <= total,
        "{bad} of {total} pixels differ by more than 6/255 (actual image in the temp dir)"
    );
    assert!(worst <= 48, "a pixel differs by {worst}/255");
}
