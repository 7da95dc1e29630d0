//! What every benchmark harness here shares (`mod common;` in each): medians, milliseconds,
//! the renderer with its adapter printed, the release binary, and the NAME filter.
#![allow(dead_code)]
use smush_viewer::gpu::GpuContext;
use smush_viewer::render::Renderer;
use std::path::{Path, PathBuf};
use std::time::Duration;

pub fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

pub fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1000.0
}

/// A renderer on the default adapter, which is printed (the numbers belong to it).
pub fn renderer() -> Renderer {
    let ctx = GpuContext::new().unwrap_or_else(|e| panic!("{e}"));
    println!(
        "adapter: {} ({:?})",
        ctx.adapter_info.name, ctx.adapter_info.backend
    );
    Renderer::new(ctx).unwrap_or_else(|e| panic!("{e}"))
}

/// The `smush-viewer` binary beside the benchmark (target/PROFILE/deps/NAME-xxxx →
/// target/PROFILE/smush-viewer).
pub fn binary() -> PathBuf {
    let exe = std::env::current_exe().expect("exe");
    let dir = exe.parent().and_then(Path::parent).expect("target dir");
    let bin = dir.join("smush-viewer");
    assert!(
        bin.exists(),
        "build the binary first: cargo build --release ({})",
        bin.display()
    );
    bin
}

/// `cargo bench --bench B -- NAME...`: whether benchmark `name` was asked for (all without
/// names).
pub fn wanted() -> impl Fn(&str) -> bool {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    move |n: &str| args.is_empty() || args.iter().any(|a| a == n)
}
