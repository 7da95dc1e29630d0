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
    /// Open this animation (.nuanmb) on the first model, paused (the timeline plays it).
    #[arg(long, value_name = "FILE.nuanmb")]
    pub anim: Option<PathBuf>,
    /// The frame `--anim` opens at (clamped to the animation).
    #[arg(long, default_value_t = 0.0, requires = "anim")]
    pub frame: f32,
    /// The graphics API to draw with (default: Vulkan, or WGPU_BACKEND when set). gl is refused:
    /// the renderer needs storage buffers in vertex shaders, which wgpu's GL backend lacks.
    #[arg(long, value_enum)]
    pub backend: Option<Backend>,
}

/// `view --backend`.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    Vulkan,
    Metal,
    Dx12,
    Gl,
}

impl Backend {
    fn backends(self) -> wgpu::Backends {
        match self {
            Backend::Vulkan => wgpu::Backends::VULKAN,
            Backend::Metal => wgpu::Backends::METAL,
            Backend::Dx12 => wgpu::Backends::DX12,
            Backend::Gl => wgpu::Backends::GL,
        }
    }
}

/// With `--screenshot` nobody watches the window: an input that cannot be loaded (or draws
/// nothing) is an error and exit code 1 before the window opens, as in `render`.
/// A directory of several models is checked as the viewer opens it: each of the scenes it
/// opens (the first `MAX_OPENED` costume slots) must load and draw.
fn check_inputs(inputs: &[PathBuf]) -> Result<(), crate::Error> {
    use crate::app::document::{load_scene_group, scene_groups};
    for path in inputs {
        match scene_groups(path) {
            Some(groups) => {
                for g in groups.iter().take(crate::app::state::MAX_OPENED) {
                    let scene = load_scene_group(g)?;
                    let first = g.first().map_or(path.as_path(), PathBuf::as_path);
                    crate::load::ensure_drawable(&scene, first)?;
                }
            }
            None => {
                let scene = crate::load::load_model(path)?;
                crate::load::ensure_drawable(&scene, path)?;
            }
        }
    }
    Ok(())
}

/// Why no window can open here, before winit says it with a source path: on Linux and the
/// BSDs a window needs an X11 or Wayland display.
fn no_display() -> Option<String> {
    if !cfg!(all(unix, not(target_os = "macos"))) {
        return None;
    }
    let set = |v: &str| std::env::var_os(v).is_some_and(|x| !x.is_empty());
    if set("DISPLAY") || set("WAYLAND_DISPLAY") || set("WAYLAND_SOCKET") {
        return None;
    }
    Some(
        "no display: `view` opens a window and neither DISPLAY nor WAYLAND_DISPLAY is set; \
         run it in a desktop session, under a virtual one (`xvfb-run -a smush-viewer view …`), \
         or make images headless with `smush-viewer render`"
            .to_string(),
    )
}

pub fn run(args: ViewArgs) -> i32 {
    let env_gl = args.backend.is_none() && wgpu::Backends::from_env() == Some(wgpu::Backends::GL);
    if env_gl {
        eprintln!(
            "error: WGPU_BACKEND=gl: the renderer needs Vulkan, Metal or DX12 (wgpu's GL backend \
             lacks storage buffers in vertex shaders)\n  fix: unset WGPU_BACKEND (or set it to vulkan)"
        );
        return 2;
    }
    if args.backend == Some(Backend::Gl) {
        eprintln!(
            "error: --backend gl: the renderer needs Vulkan, Metal or DX12 (its parameter \
             blocks are storage buffers read in vertex shaders, which wgpu's GL backend lacks)\n  \
             fix: leave --backend out (Vulkan) or pick vulkan, metal or dx12"
        );
        return 2;
    }
    // A screenshot's inputs are checked first: their errors say more than a missing display.
    if args.screenshot.is_some() {
        // Nobody reads the status line: an animation that cannot be read fails the run.
        if let Some(a) = &args.anim {
            if let Err(e) = crate::anim::Animation::from_file(a) {
                eprintln!("error: {e}");
                return 1;
            }
        }
        if let Err(e) = check_inputs(&args.inputs) {
            eprintln!("error: {e}");
            return 1;
        }
    }
    if let Some(e) = no_display() {
        eprintln!("error: {e}");
        return 2;
    }
    crate::app::run(crate::app::ViewOptions {
        inputs: args.inputs,
        screenshot: args.screenshot.map(|p| (p, args.after_frames)),
        width: args.width,
        height: args.height,
        shader_dir: args.shader_dir,
        anim: args.anim.map(|a| (a, args.frame)),
        backends: args.backend.map(Backend::backends),
    })
}
