//! The benchmark harness (plain, no criterion): `cargo bench --bench bench [-- NAME...]`.
//!
//! - `frame`: 1920×1080 and 512×512 frames of the demo scene (16 PBR spheres + 3 + a plane),
//!   shaded + bloom + LUT, with 4× MSAA and without, GPU work waited for; median of 30 frames
//!   after 3 warm-up frames.
//! - `floor`: the pass floor (a trivial fullscreen pass into an HDR target, median of 30) at
//!   512² and 1920×1080, and the demo frame per pass in floors (`Renderer::profile_frame_with`,
//!   CPU timing: median of 5 steady frames), as `render --profile` prints it.
//! - `cold`: process start → first 512×512 PNG of the demo (`smush-viewer render`), median of 5.
//! - `edit`: one CustomVector edit with 200 materials (CPU time of the call: one queue write),
//!   and 256×256 frame time with and without an edit every frame.
//! - `viewer`: the viewer's whole frame (egui panels + viewport) with 200 materials, one
//!   CustomVector edited through the panel's path every frame vs none.
//! - `batch`: 100 small glTF models (a few hundred triangles each) rendered at 256×256 by one
//!   `smush-viewer render DIR -o OUT` process: images per second, every PNG checked.
//! - `folder`: a synthetic model folder with 100 meshes and 100 materials (BC7 + RGBA8 +
//!   cube nutexb): read + convert, upload, first 512×512 frame (median of 5, fresh renderer
//!   pipelines warm); then 50 sample folders (4 meshes, 4 materials) rendered at 256×256 by one
//!   `smush-viewer render DIR -o OUT` process.
// Test and tool code: a panic here is a failed run, not a crash in front of a user.
#![allow(clippy::unwrap_used, clippy::expect_used)]
mod common;
use common::{binary, median, ms, renderer};
use glam::{Vec3, Vec4};

use smush_viewer::load::demo::{demo_scene, pbr_material, sphere};
use smush_viewer::render::Renderer;
use smush_viewer::scene::{Camera, RenderPass, RenderSettings, Scene};
use smush_viewer::shader_db::known;

use std::process::Command;
use std::time::{Duration, Instant};

fn frame_times(
    r: &mut Renderer,
    scene: &Scene,
    cam: &Camera,
    s: &RenderSettings,
    frames: usize,
    mut each: impl FnMut(&Renderer, &smush_viewer::render::GpuScene, usize),
) -> Duration {
    let gpu = r.upload_scene(scene);
    for _ in 0..3 {
        r.render_frame(&gpu, cam, s).expect("frame");
        r.context().wait_idle();
    }
    let mut times = Vec::new();
    for i in 0..frames {
        let t = Instant::now();
        each(r, &gpu, i);
        r.render_frame(&gpu, cam, s).expect("frame");
        r.context().wait_idle();
        times.push(t.elapsed());
    }
    assert!(r.context().take_errors().is_empty());
    median(times)
}

fn bench_frame() {
    let mut r = renderer();
    let scene = demo_scene();
    // 1080p and 512², each with 4× MSAA (the default) and without.
    for (w, h) in [(1920, 1080), (512, 512)] {
        for msaa in [4, 1] {
            let s = RenderSettings {
                width: w,
                height: h,
                msaa,
                ..Default::default()
            };
            let cam = smush_viewer::cli::camera_for(&scene, &smush_viewer::cli::render_args(w, h));
            let t = frame_times(&mut r, &scene, &cam, &s, 30, |_, _, _| {});
            println!(
                "frame {w}x{h} demo (shaded + bloom + LUT, --msaa {msaa}): median {:.1} ms",
                ms(t)
            );
        }
    }
}

/// Median wall time of `n` floor passes at `w`×`h`, each submitted alone and waited for.
fn floor_ms(r: &Renderer, w: u32, h: u32, n: usize) -> f64 {
    let floor = r.pass_floor(w, h);
    let ctx = r.context();
    let mut times = Vec::new();
    for i in 0..=n {
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        floor.encode(&mut smush_viewer::render::recorder::Recorder::new(
            &mut encoder,
        ));
        let t = Instant::now();
        ctx.queue.submit([encoder.finish()]);
        ctx.wait_idle();
        // The first pays the JIT.
        if i > 0 {
            times.push(t.elapsed());
        }
    }
    ms(median(times))
}

fn bench_floor() {
    let mut r = renderer();
    let scene = demo_scene();
    for (w, h) in [(512, 512), (1920, 1080)] {
        println!("floor {w}x{h}: {:.2} ms", floor_ms(&r, w, h, 30));
        let args = smush_viewer::cli::render_args(w, h);
        let cam = smush_viewer::cli::camera_for(&scene, &args);
        let s = smush_viewer::cli::settings_for(&args);
        let gpu = r.upload_scene(&scene);
        let p = r
            .profile_frame_with(&gpu, &cam, &s, smush_viewer::render::Timing::Cpu)
            .expect("profile");
        print!("{}", smush_viewer::cli::profile::table("demo", &p));
    }
    assert!(r.context().take_errors().is_empty());
}

fn bench_cold() {
    let bin = binary();
    let out = std::env::temp_dir().join("smush_bench_cold.png");
    // Mesa keeps compiled pipelines in a disk cache; the first number disables it (a machine
    // that never ran the viewer), the second is every later start.
    for (label, disable_cache) in [("no shader cache", true), ("warm Mesa shader cache", false)] {
        let mut times = Vec::new();
        for _ in 0..5 {
            let mut cmd = Command::new(&bin);
            cmd.args(["render", "--width", "512", "--height", "512", "-o"])
                .arg(&out);
            if disable_cache {
                cmd.env("MESA_SHADER_CACHE_DISABLE", "true");
            }
            let t = Instant::now();
            let status = cmd.status().expect("run");
            times.push(t.elapsed());
            assert!(status.success());
        }
        let runs: Vec<f64> = times.iter().map(|d| ms(*d).round()).collect();
        println!(
            "cold start -> first 512x512 PNG ({label}): median {:.0} ms (runs: {runs:?})",
            ms(median(times))
        );
    }
}

fn many_materials(n: usize) -> Scene {
    let mut scene = Scene::default();
    let side = (n as f32).sqrt().ceil() as usize;
    for i in 0..n {
        let label = format!("m{i}");
        let m = pbr_material(
            &mut scene,
            &label,
            known::PBR,
            RenderPass::Opaque,
            [150, 100, 80, 255],
            [(i % 2) as f32, 0.5, 1.0, 0.16],
        );
        scene.materials.push(m);
        let c = Vec3::new((i % side) as f32 * 2.2, (i / side) as f32 * 2.2, 0.0);
        let mut s = sphere(&label, c, 0.9, 12, 6);
        s.material = Some(label);
        scene.meshes.push(s);
    }
    scene
}

fn bench_edit() {
    let mut r = renderer();
    let mut scene = many_materials(200);
    let s = RenderSettings {
        width: 256,
        height: 256,
        ..Default::default()
    };
    let cam = smush_viewer::cli::camera_for(&scene, &smush_viewer::cli::render_args(256, 256));
    let gpu = r.upload_scene(&scene);
    // CPU cost of one edit: update the material and write its 16 bytes.
    let mut times = Vec::new();
    for i in 0..2000 {
        let t = Instant::now();
        let m = &mut scene.materials[i % 200];
        m.vectors[13] = Some(Vec4::new((i % 7) as f32 / 7.0, 0.5, 0.5, 1.0));
        r.write_vector(&gpu, i % 200, &scene.materials[i % 200], 13);
        times.push(t.elapsed());
    }
    r.context().wait_idle();
    let per_edit = median(times);
    let idle = frame_times(&mut r, &scene, &cam, &s, 30, |_, _, _| {});
    let pipelines = r.pipeline_count();
    let editing = frame_times(&mut r, &scene, &cam, &s, 30, |r, gpu, i| {
        let mut m = scene.materials[7].clone();
        m.vectors[13] = Some(Vec4::new((i % 10) as f32 / 10.0, 0.5, 0.5, 1.0));
        r.write_vector(gpu, 7, &m, 13);
    });
    assert_eq!(
        pipelines,
        r.pipeline_count(),
        "edits must not build pipelines"
    );
    println!(
        "CustomVector edit, 200 materials: median {:.4} ms per edit",
        ms(per_edit)
    );
    println!("frame 256x256, 200 materials: {:.1} ms idle, {:.1} ms with one CustomVector edit per frame", ms(idle), ms(editing));
}

fn bench_batch() {
    let bin = binary();
    let dir = std::env::temp_dir().join("smush_bench_batch");
    let out = std::env::temp_dir().join("smush_bench_batch_out");
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&dir).expect("dir");
    let n = 100;
    let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args([
            "run",
            "--release",
            "--quiet",
            "--example",
            "make_gltf_batch",
            "--",
        ])
        .arg(&dir)
        .arg(n.to_string())
        .status()
        .expect("make models");
    assert!(status.success());
    let t = Instant::now();
    let status = Command::new(&bin)
        .args(["render", "--width", "256", "--height", "256", "-o"])
        .arg(&out)
        .arg(&dir)
        .status()
        .expect("run");
    let elapsed = t.elapsed();
    assert!(status.success());
    let written = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
    assert_eq!(written, n, "every PNG written");
    println!(
        "batch: {n} models at 256x256 in {:.2} s = {:.1} images/s (one process, all PNGs written)",
        elapsed.as_secs_f64(),
        n as f64 / elapsed.as_secs_f64()
    );
}

/// The viewer's whole frame (egui layout of every panel + the viewport render, GPU waited) with
/// 200 materials, the selected material's CustomVector13 edited through the panel's path
/// (`Viewer::edit_material`: history + diff + one queue write) every frame, vs no edits.
fn bench_viewer() {
    use smush_viewer::app::{NoHost, Viewer};
    std::env::set_var("SMUSH_VIEWER_NO_STATE", "1");
    let mut r = renderer();
    let mut viewer = Viewer::with_scene(&mut r, many_materials(200));
    viewer.panel.selected = Some(7);
    let ctx = egui::Context::default();
    let input = || egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(1280.0, 720.0),
        )),
        ..Default::default()
    };
    let run = |viewer: &mut Viewer, r: &mut Renderer, edit: bool, frames: usize| {
        let mut times = Vec::new();
        for i in 0..frames + 3 {
            let t = Instant::now();
            if edit {
                let mut m = viewer.docs[0].scene.materials[7].clone();
                m.vectors[13] = Some(Vec4::new((i % 10) as f32 / 10.0, 0.5, 0.5, 1.0));
                viewer.edit_material(r, 7, m, "cv13.x");
            }
            viewer.redraw = true;
            let mut out = ctx.run_ui(input(), |ui| viewer.ui(ui, r, &mut NoHost));
            // Layout and tessellation are measured; painting belongs to the window.
            let _ = ctx.tessellate(std::mem::take(&mut out.shapes), out.pixels_per_point);
            out.textures_delta.clear();
            r.context().wait_idle();
            if i >= 3 {
                times.push(t.elapsed());
            }
        }
        median(times)
    };
    let idle = run(&mut viewer, &mut r, false, 30);
    let pipelines = r.pipeline_count();
    let counts = smush_viewer::gpu::counters::counts();
    let editing = run(&mut viewer, &mut r, true, 30);
    assert_eq!(
        pipelines,
        r.pipeline_count(),
        "edits must not build pipelines"
    );
    assert_eq!(
        counts,
        smush_viewer::gpu::counters::counts(),
        "edits must not create buffers or bind groups"
    );
    assert!(r.context().take_errors().is_empty());
    println!(
        "viewer frame (panels + viewport), 200 materials: {:.1} ms without edits, {:.1} ms with one CustomVector edit per frame",
        ms(idle),
        ms(editing)
    );
}

fn bench_folder() {
    use smush_viewer::load::sample_folder::SampleFolder;
    let root = std::env::temp_dir().join(format!("smush_bench_folder_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let big = root.join("big");
    SampleFolder::new(100, 100)
        .and_then(|s| s.write(&big))
        .expect("sample folder");
    let mut r = renderer();
    let args = smush_viewer::cli::render_args(512, 512);
    let s = RenderSettings {
        width: 512,
        height: 512,
        ..Default::default()
    };
    let mut loads = Vec::new();
    let mut uploads = Vec::new();
    let mut frames = Vec::new();
    for _ in 0..5 {
        let t = Instant::now();
        let scene = smush_viewer::load::load_model(&big).expect("load");
        loads.push(t.elapsed());
        let t = Instant::now();
        let gpu = r.upload_scene(&scene);
        r.context().wait_idle();
        uploads.push(t.elapsed());
        let cam = smush_viewer::cli::camera_for(&scene, &args);
        let t = Instant::now();
        r.render(&gpu, &cam, &s).expect("frame");
        frames.push(t.elapsed());
        assert_eq!(scene.meshes.len(), 100);
    }
    assert!(r.context().take_errors().is_empty());
    let (l, u, f) = (median(loads), median(uploads), median(frames));
    println!(
        "folder: 100 meshes / 100 materials: load {:.1} ms + upload {:.1} ms + first frame (read back) {:.1} ms = {:.1} ms",
        ms(l),
        ms(u),
        ms(f),
        ms(l + u + f)
    );

    let batch = root.join("batch");
    let sample = SampleFolder::new(4, 4).expect("sample");
    for i in 0..50 {
        sample
            .write(&batch.join(format!("fighter{i:02}/model/body/c00")))
            .expect("write");
    }
    let out = root.join("out");
    let t = Instant::now();
    let status = Command::new(binary())
        .args(["render", "--width", "256", "--height", "256", "-o"])
        .arg(&out)
        .arg(&batch)
        .status()
        .expect("run");
    let dt = t.elapsed();
    assert!(status.success());
    let n = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
    assert_eq!(n, 50);
    println!(
        "folder batch: 50 sample folders at 256x256 in {:.2} s = {:.1} images/s",
        dt.as_secs_f64(),
        50.0 / dt.as_secs_f64()
    );
    let _ = std::fs::remove_dir_all(&root);
}

fn main() {
    let want = common::wanted();
    if want("frame") {
        bench_frame();
    }
    if want("floor") {
        bench_floor();
    }
    if want("cold") {
        bench_cold();
    }
    if want("edit") {
        bench_edit();
    }
    if want("batch") {
        bench_batch();
    }
    if want("viewer") {
        bench_viewer();
    }
    if want("folder") {
        bench_folder();
    }
}
