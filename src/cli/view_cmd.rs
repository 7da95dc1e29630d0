//! `smush-viewer view [INPUT...]`: the interactive viewer and material editor.
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug, Clone)]
pub struct ViewArgs {
    /// Models (.gltf/.glb) to open. None: the built-in demo scene.
    pub inputs: Vec<PathBuf>,
    /// Save a screenshot of the whole window (panels included) and exit (tests, bug reports).
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
    /// Frames to draw before the screenshot (after loading finished).
    #[arg(long, default_value_t = 3, requires = "screenshot")]
    pub after_frames: u64,
    #[arg(long, default_value_t = 1280.0)]
    pub width: f32,
    #[arg(long, default_value_t = 800.0)]
    pub height: f32,
    /// Use the WGSL files in DIR (same names as shaders/; missing ones stay built in) and reload
    /// them when they change. A broken shader keeps the last good one and shows the error.
    #[arg(long)]
    pub shader_dir: Option<PathBuf>,
}

pub fn run(args: ViewArgs) -> i32 {
    crate::app::run(crate::app::ViewOptions {
        inputs: args.inputs,
        screenshot: args.screenshot.map(|p| (p, args.after_frames)),
        width: args.width,
        height: args.height,
        shader_dir: args.shader_dir,
    })
}
