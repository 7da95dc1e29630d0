//! Prints where process start-up time goes: device, renderer (shader modules + fullscreen
//! pipelines), scene upload, first frame (model pipelines) and readback.
//! `MESA_SHADER_CACHE_DISABLE=true cargo run --release --example startup_timing [-- --passes]`
//! (`--passes`: the first frame pass by pass, where the device's shader compiles land).
// Test and tool code: a panic here is a failed run, not a crash in front of a user.
#![allow(clippy::unwrap_used, clippy::expect_used)]
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let t = Instant::now();
    let ctx = smush_viewer::gpu::GpuContext::new()?;
    println!("device        {:>7.1} ms", t.elapsed().as_secs_f64() * 1e3);
    let t = Instant::now();
    let mut r = smush_viewer::render::Renderer::new(ctx)?;
    println!("renderer      {:>7.1} ms", t.elapsed().as_secs_f64() * 1e3);
    let t = Instant::now();
    let scene = smush_viewer::load::demo::demo_scene();
    let gpu = r.upload_scene(&scene);
    println!("demo upload   {:>7.1} ms", t.elapsed().as_secs_f64() * 1e3);
    let args = smush_viewer::cli::render_args(512, 512);
    let cam = smush_viewer::cli::camera_for(&scene, &args);
    let s = smush_viewer::scene::RenderSettings {
        width: 512,
        height: 512,
        ..Default::default()
    };
    if std::env::args().any(|a| a == "--passes") {
        // llvmpipe JIT-compiles a shader's state variant at its first draw, so the first frame's
        // passes carry the compile cost: submitted one at a time, each pass shows its own.
        for (pass, ms) in r.profile_frame(&gpu, &cam, &s)?.passes {
            println!("first {pass:<15} {ms:>7.1} ms");
        }
    }
    let t = Instant::now();
    r.render_frame(&gpu, &cam, &s)?;
    println!(
        "first frame   {:>7.1} ms (encode + model pipelines)",
        t.elapsed().as_secs_f64() * 1e3
    );
    let t = Instant::now();
    let img = r.read_output()?;
    println!("readback      {:>7.1} ms", t.elapsed().as_secs_f64() * 1e3);
    // The same frame again: what the first one paid beyond a steady frame.
    let t = Instant::now();
    r.render_frame(&gpu, &cam, &s)?;
    let _ = r.read_output()?;
    println!(
        "second frame  {:>7.1} ms (encode + readback)",
        t.elapsed().as_secs_f64() * 1e3
    );
    let t = Instant::now();
    img.save(std::env::temp_dir().join("startup_timing.png"))?;
    println!("png           {:>7.1} ms", t.elapsed().as_secs_f64() * 1e3);
    Ok(())
}
