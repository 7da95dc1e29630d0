//! Times the specular cube prefilter (64×64 source → 64×64, 7 mips) and the shadow pass
//! (1024² depth + 512² moments) on the demo scene, GPU waited, median of 15 after a warm-up.
//! `cargo run --example prefilter_shadow_timing` (add `--release` for release numbers).
// Test and tool code: a panic here is a failed run, not a crash in front of a user.
#![allow(clippy::unwrap_used, clippy::expect_used)]
use smush_viewer::render::prefilter::Prefilter;
use smush_viewer::render::shadow::ShadowPass;
use std::time::Instant;

fn median_ms(mut f: impl FnMut()) -> f64 {
    f();
    let mut t: Vec<f64> = (0..15)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ctx = smush_viewer::gpu::GpuContext::new()?;
    println!("adapter: {}", ctx.adapter_info.name);
    let r = smush_viewer::render::Renderer::new(ctx)?;
    let ctx = r.context();
    let wait = || ctx.wait_idle();

    let cube = smush_viewer::load::builtin::stage_cube()?;
    let p = Prefilter::new(&ctx.device);
    let ms = median_ms(|| {
        let _ = p.from_cube(&ctx.device, &ctx.queue, &cube);
        wait();
    });
    println!("prefilter 64x64 cube -> 64x64 x 7 mips: {ms:.1} ms");

    let mut r = r;
    let scene = smush_viewer::load::demo::demo_scene();
    let gpu = r.upload_scene(&scene);
    let ctx = r.context();
    let shadow = ShadowPass::new(&ctx.device, r.mesh_layout());
    let light = smush_viewer::scene::Light::default();
    let ms = median_ms(|| {
        shadow.draw_now(&ctx.device, &ctx.queue, &gpu, light.direction);
        ctx.wait_idle();
    });
    println!("shadow pass, demo scene (1024² depth + 512² moments): {ms:.1} ms");
    ctx.check_errors()?;
    Ok(())
}
