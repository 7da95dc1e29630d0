//! The frame's cost guard (issue 23): no clock, only counts. A fixed scene (the built-in demo:
//! 16 PBR spheres, the skin, emissive and hair spheres and the alpha plane) is drawn with the
//! default picture (4× MSAA, bloom, grading) at 512² and 1920×1080, and each steady frame's
//! recorded work ([`FrameStats`]: passes, draws, vertices, pixels written, fullscreen
//! equivalents, GPU objects created) is checked against the budgets written here. A change that
//! doubles the bloom's work, draws a mesh twice, adds a fullscreen pass or redraws the shadow
//! map every frame fails `bash scripts/test.sh` on any machine. A budget moves only with a
//! written reason (and the frame-time numbers in BENCHMARKS.md).
use crate::common::*;
use smush_viewer::cli::{camera_for, render_args, settings_for};
use smush_viewer::load::demo::demo_scene;
use smush_viewer::render::{FramePass, FrameStats, GpuScene, Renderer};
use smush_viewer::scene::{Camera, RenderSettings};

/// Render passes of a steady default frame: the model pass (`_opaque` `_far` `_sort` in one),
/// the bloom chain's 16 steps (threshold, four blurs and three upsamples of two separable
/// passes each, the combine) and post. No shadow pass (nothing moved), no `_near` (the demo has
/// none), no overlays (off), no FXAA (the default picture here is 4× MSAA).
const BLOOM_PASSES: u32 = 1 + 4 * 2 + 3 * 2 + 1;
const PASSES: u32 = 1 + BLOOM_PASSES + 1;
/// Fullscreen-triangle draws: the bloom steps and post.
const FULLSCREEN_DRAWS: u32 = BLOOM_PASSES + 1;
/// The model pass writes every pixel's 4 samples (4× MSAA colour; the resolve is not
/// counted): 4 fullscreen equivalents, at any size.
const MODEL_FULLSCREEN: f64 = 4.0;
/// Post writes the output once.
const POST_FULLSCREEN: f64 = 1.0;
/// The bloom chain is the game's 1080-row chain (1/4 … 1/64 of 1080 rows, the output's aspect)
/// whatever the output size: at 512² its levels add up to 193 662 texels written and the
/// separable passes' halfway targets to 60 018 (253 680: 0.97 of the image), at 1920×1080 to
/// 344 288 + 106 693 (450 981: 0.22). The budget is that plus 5 %: a chain sized to the
/// output, a second chain or doubled steps fail.
const BLOOM_PIXELS_512: u64 = 266_400;
const BLOOM_PIXELS_1080P: u64 = 473_600;
/// Everything a steady frame writes, in fullscreen equivalents: 4 + 0.97 + 1 at 512², 4 +
/// 0.22 + 1 at 1080p, plus 2 % of headroom for rounding of level sizes.
const TOTAL_FULLSCREEN_512: f64 = 6.09;
const TOTAL_FULLSCREEN_1080P: f64 = 5.32;

/// The scene, its upload, and the default picture's camera and settings at `w`×`h`.
fn default_picture(r: &mut Renderer, w: u32, h: u32) -> (GpuScene, Camera, RenderSettings) {
    let scene = demo_scene();
    let args = render_args(w, h);
    let camera = camera_for(&scene, &args);
    let settings = settings_for(&args);
    (r.upload_scene(&scene), camera, settings)
}

/// One frame through `encode_frame`, submitted and waited for; its counts.
fn frame(
    r: &mut Renderer,
    view: &mut smush_viewer::render::View,
    gpu: &GpuScene,
    camera: &Camera,
    s: &RenderSettings,
) -> FrameStats {
    let commands = r.encode_frame(view, gpu, camera, s).unwrap();
    r.context().queue.submit([commands]);
    r.context().wait_idle();
    view.stats().clone()
}

/// What one draw per drawn mesh submits: the draw count and the indices of the drawn meshes.
fn one_draw_per_mesh(gpu: &GpuScene) -> (u32, u64) {
    let drawn: Vec<_> = gpu.meshes.iter().filter(|m| m.material.is_some()).collect();
    (
        drawn.len() as u32,
        drawn.iter().map(|m| u64::from(m.index_count)).sum(),
    )
}

fn check_steady(stats: &FrameStats, gpu: &GpuScene, bloom_pixels: u64, total: f64) {
    let t = stats.total();
    let table = stats.table();
    assert_eq!(
        stats.created,
        Default::default(),
        "a steady frame created GPU objects\n{table}"
    );
    assert!(
        !stats.ran(FramePass::Shadow),
        "a steady frame redrew the shadow map\n{table}"
    );
    assert!(
        t.passes <= PASSES,
        "{} passes > {PASSES}\n{table}",
        t.passes
    );
    assert!(
        t.fullscreen_draws <= FULLSCREEN_DRAWS,
        "{} fullscreen draws > {FULLSCREEN_DRAWS}\n{table}",
        t.fullscreen_draws
    );
    // Each drawn mesh once, nothing else in the model pass.
    let (draws, vertices) = one_draw_per_mesh(gpu);
    let main = stats.of(FramePass::Main);
    assert_eq!(main.passes, 1, "{table}");
    assert!(
        main.draws <= draws,
        "{} model draws > {draws} meshes\n{table}",
        main.draws
    );
    assert!(
        main.vertices <= vertices,
        "{} vertices > {vertices}\n{table}",
        main.vertices
    );
    let fs = |p: FramePass| stats.fullscreen_equivalents(&stats.of(p));
    assert!(
        fs(FramePass::Main) <= MODEL_FULLSCREEN,
        "model pass: {} fullscreen equivalents\n{table}",
        fs(FramePass::Main)
    );
    assert!(fs(FramePass::Post) <= POST_FULLSCREEN, "{table}");
    let bloom = stats.of(FramePass::Bloom);
    assert_eq!(bloom.passes, BLOOM_PASSES, "{table}");
    assert!(
        bloom.pixels <= bloom_pixels,
        "bloom wrote {} pixels > {bloom_pixels}\n{table}",
        bloom.pixels
    );
    assert!(
        stats.fullscreen_equivalents(&t) <= total,
        "the frame writes {:.2} fullscreen equivalents > {total}\n{table}",
        stats.fullscreen_equivalents(&t)
    );
}

#[test]
fn a_steady_default_frame_at_512_and_1080p_stays_within_its_budgets() {
    let mut r = renderer();
    for (w, h, bloom, total) in [
        (512, 512, BLOOM_PIXELS_512, TOTAL_FULLSCREEN_512),
        (1920, 1080, BLOOM_PIXELS_1080P, TOTAL_FULLSCREEN_1080P),
    ] {
        let (gpu, camera, s) = default_picture(&mut r, w, h);
        let mut view = r.create_view(w, h, Renderer::frame_samples(&gpu, &s));
        assert_eq!(view.samples(), 4, "the default picture has 4× MSAA");
        // The first frame builds what is missing and draws the shadow map.
        let first = frame(&mut r, &mut view, &gpu, &camera, &s);
        assert!(first.ran(FramePass::Shadow), "{}", first.table());
        let steady = frame(&mut r, &mut view, &gpu, &camera, &s);
        check_steady(&steady, &gpu, bloom, total);
        // The same counts every steady frame.
        assert_eq!(frame(&mut r, &mut view, &gpu, &camera, &s), steady);
    }
    assert_no_gpu_errors(&r);
}

#[test]
fn the_shadow_map_is_drawn_once_not_for_a_still_model_an_edit_or_an_orbit() {
    let mut r = renderer();
    let (gpu, mut camera, mut s) = default_picture(&mut r, 128, 128);
    let scene = demo_scene();
    let mut view = r.create_view(128, 128, Renderer::frame_samples(&gpu, &s));
    let first = frame(&mut r, &mut view, &gpu, &camera, &s);
    // The map: the casters into the depth map, then the moments pass.
    let shadow = first.of(FramePass::Shadow);
    assert_eq!(
        (shadow.passes, shadow.fullscreen_draws),
        (2, 1),
        "{}",
        first.table()
    );
    let still = frame(&mut r, &mut view, &gpu, &camera, &s);
    assert!(!still.ran(FramePass::Shadow), "still: {}", still.table());
    // A parameter edit: a queue write, no redraw, nothing created.
    let (index, material) = scene
        .materials
        .iter()
        .enumerate()
        .next()
        .expect("the demo has materials");
    r.write_vector(&gpu, index, material, 13);
    let edited = frame(&mut r, &mut view, &gpu, &camera, &s);
    assert!(!edited.ran(FramePass::Shadow), "edit: {}", edited.table());
    assert_eq!(edited.created, Default::default());
    // An orbit moves the camera, not what casts.
    camera.yaw_degrees += 30.0;
    let orbited = frame(&mut r, &mut view, &gpu, &camera, &s);
    assert!(
        !orbited.ran(FramePass::Shadow),
        "orbit: {}",
        orbited.table()
    );
    assert_eq!(orbited.created, Default::default());
    // The light moves: drawn again, once.
    s.light.direction = (s.light.direction + glam::Vec3::new(0.3, 0.0, 0.0)).normalize();
    assert!(frame(&mut r, &mut view, &gpu, &camera, &s).ran(FramePass::Shadow));
    assert!(!frame(&mut r, &mut view, &gpu, &camera, &s).ran(FramePass::Shadow));
    assert_no_gpu_errors(&r);
}

/// The counts are of what was recorded: the bloom toggle takes its passes away, and a
/// frame at another size writes its own pixels (the guard would see a change to either).
#[test]
fn the_counts_follow_what_the_frame_records() {
    let mut r = renderer();
    let (gpu, camera, mut s) = default_picture(&mut r, 96, 64);
    let mut view = r.create_view(96, 64, Renderer::frame_samples(&gpu, &s));
    frame(&mut r, &mut view, &gpu, &camera, &s);
    let on = frame(&mut r, &mut view, &gpu, &camera, &s);
    s.bloom = false;
    let off = frame(&mut r, &mut view, &gpu, &camera, &s);
    assert_eq!(on.of(FramePass::Bloom).passes, BLOOM_PASSES);
    assert!(!off.ran(FramePass::Bloom), "{}", off.table());
    assert_eq!(on.total().passes - off.total().passes, BLOOM_PASSES);
    // 96×64 at 4 samples, then the output once.
    assert_eq!(off.of(FramePass::Main).pixels, 96 * 64 * 4);
    assert_eq!(off.of(FramePass::Post).pixels, 96 * 64);
    assert_no_gpu_errors(&r);
}
