//! `smush-viewer view [INPUT...]`: the interactive viewer and material editor.
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug, Clone)]
pub struct ViewArgs {
    /// Models to open: model folders (holding model.numshb), folders of them, .gltf/.glb files,
    /// or a stage's render folder. None: the built-in demo scene.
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

/// With `--screenshot` nobody watches the window: an input that cannot be loaded (or draws
/// nothing) is an error and exit code 1 before the window opens, as in `render`.
fn check_inputs(inputs: &[PathBuf]) -> Result<(), crate::Error> {
    for path in inputs {
        let scene = crate::load::load_model(path)?;
        crate::load::ensure_drawable(&scene, path)?;
    }
    Ok(())
}

pub fn run(args: ViewArgs) -> i32 {
    if args.screenshot.is_some() {
        if let Err(e) = check_inputs(&args.inputs) {
            eprintln!("error: {e}");
            return 1;
        }
    }
    crate::app::run(crate::app::ViewOptions {
        inputs: args.inputs,
        screenshot: args.screenshot.map(|p| (p, args.after_frames)),
        width: args.width,
        height: args.height,
        shader_dir: args.shader_dir,
    })
}
