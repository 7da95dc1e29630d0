//! `smush-viewer view`: the eframe window (wgpu backend) with the viewport, the material panel
//! and the render settings. eframe owns the device; the viewport is drawn by the same
//! `render::Renderer` as `render`, built on that device ([`GpuContext::from_existing`]).
//!
//! Modules: `state` (the viewer and its frame), `document` (an open model), `history`
//! (undo/redo), `camera`, `material_panel`, `settings_panel`, `viewport` (+ screenshot),
//! `menu`, `playback` (animation and the timeline), `dialogs` (rfd behind a trait), `presets`, `recent`, `watch` (reload from disk),
//! `save`, `convert`.
pub mod camera;
pub mod compare;
pub mod convert;
pub mod device_info;
pub mod dialogs;
pub mod document;
pub mod error;
pub mod history;
pub mod material_panel;
mod menu;
pub mod messages;
pub mod playback;
pub mod presets;
mod recent;
pub mod save;
pub mod settings_panel;
pub mod shader_reload;
pub mod stage;
pub mod state;
pub mod viewport;
pub mod watch;

pub use error::AppError;
pub use state::{NoHost, Viewer, ViewportHost};

use crate::gpu::GpuContext;
use crate::render::Renderer;
use std::path::PathBuf;
use std::sync::Arc;

/// What `view` was asked to do.
#[derive(Debug, Clone, Default)]
pub struct ViewOptions {
    pub inputs: Vec<PathBuf>,
    /// `--screenshot OUT.png --after-frames N`: save the whole window after N frames and exit.
    pub screenshot: Option<(PathBuf, u64)>,
    pub width: f32,
    pub height: f32,
    /// `--shader-dir`: WGSL files to use and watch.
    pub shader_dir: Option<PathBuf>,
    /// `--anim FILE --frame N`: an animation to open on the first model, paused at frame N.
    pub anim: Option<(PathBuf, f32)>,
    /// `--backend`: the graphics API (`None`: `WGPU_BACKEND`, else wgpu's default).
    pub backends: Option<wgpu::Backends>,
}

/// Shows the renderer's output target through egui_wgpu's native-texture registration. The
/// registration is renewed only when the renderer made a new output target (resize).
struct EguiHost {
    state: egui_wgpu::RenderState,
    id: Option<egui::TextureId>,
    view: Option<wgpu::TextureView>,
}

impl ViewportHost for EguiHost {
    fn texture(&mut self, renderer: &Renderer) -> Option<egui::TextureId> {
        let view = renderer.output_view()?;
        if self.view.as_ref() == Some(view) {
            return self.id;
        }
        let mut egui_renderer = self.state.renderer.write();
        match self.id {
            Some(id) => egui_renderer.update_egui_texture_from_wgpu_texture(
                &self.state.device,
                view,
                wgpu::FilterMode::Linear,
                id,
            ),
            None => {
                self.id = Some(egui_renderer.register_native_texture(
                    &self.state.device,
                    view,
                    wgpu::FilterMode::Linear,
                ))
            }
        }
        self.view = Some(view.clone());
        self.id
    }
}

struct ViewerApp {
    viewer: Viewer,
    renderer: Renderer,
    host: EguiHost,
    screenshot: Option<(PathBuf, u64)>,
    frames: u64,
    shot_requested: bool,
    /// Set by the screenshot callback: the result to report at exit.
    shot_result: Arc<std::sync::Mutex<Option<Result<(), AppError>>>>,
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.viewer.ui(ui, &mut self.renderer, &mut self.host);
        for e in self.renderer.context().take_errors() {
            self.viewer.status = format!("GPU error: {e}");
        }
        self.frames += 1;
        if let Some((path, after)) = &self.screenshot {
            // Loading counts as not ready: the screenshot shows the model, not a spinner.
            let ready = self.frames >= *after
                && !self.viewer.is_loading()
                && !self.viewer.has_pending_animation();
            if ready && !self.shot_requested {
                self.shot_requested = true;
                // Nobody is there to answer an unsaved-changes prompt: the close the
                // screenshot sends must not ask.
                self.viewer.close_confirmed = true;
                let path = path.clone();
                let ctx = ui.ctx().clone();
                let result = self.shot_result.clone();
                ui.ctx().request_screenshot(move |img| {
                    let r = save_color_image(&img, &path);
                    if let Ok(mut slot) = result.lock() {
                        *slot = Some(r);
                    }
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                    ctx.request_repaint();
                });
            }
            ui.ctx().request_repaint();
        }
    }
}

fn save_color_image(img: &egui::ColorImage, path: &std::path::Path) -> Result<(), AppError> {
    let [width, height] = img.size;
    let bytes: Vec<u8> = img
        .pixels
        .iter()
        .flat_map(|c| c.to_srgba_unmultiplied())
        .collect();
    let len = bytes.len();
    let rgba = image::RgbaImage::from_raw(width as u32, height as u32, bytes)
        .ok_or(AppError::ScreenshotSize { width, height, len })?;
    rgba.save(path).map_err(|source| AppError::Image {
        path: path.to_path_buf(),
        source,
    })
}

fn wgpu_configuration(backends: Option<wgpu::Backends>) -> egui_wgpu::WgpuConfiguration {
    let mut config = egui_wgpu::WgpuConfiguration::default();
    if let egui_wgpu::WgpuSetup::CreateNew(setup) = &mut config.wgpu_setup {
        if let Some(b) = backends.or_else(wgpu::Backends::from_env) {
            setup.instance_descriptor.backends = b;
        }
        // The optional features `render` uses when the adapter has them (BC textures, wireframe).
        setup.device_descriptor = Arc::new(|adapter: &wgpu::Adapter| wgpu::DeviceDescriptor {
            label: Some("smush_viewer window"),
            required_features: adapter.features() & crate::gpu::context::REQUESTED_FEATURES,
            required_limits: crate::gpu::context::required_limits(&adapter.limits()),
            ..Default::default()
        });
    }
    config
}

/// Opens the window and runs until it closes. Returns the process exit code.
pub fn run(options: ViewOptions) -> i32 {
    let native = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        wgpu_options: wgpu_configuration(options.backends),
        viewport: egui::ViewportBuilder::default()
            .with_title("smush-viewer")
            .with_inner_size([options.width.max(320.0), options.height.max(240.0)])
            .with_drag_and_drop(true),
        ..Default::default()
    };
    let shot_result = Arc::new(std::sync::Mutex::new(None));
    let result_slot = shot_result.clone();
    let screenshot = options.screenshot.clone();
    let r = eframe::run_native(
        "smush-viewer",
        native,
        Box::new(move |cc| {
            let Some(rs) = cc.wgpu_render_state.clone() else {
                return Err("eframe started without its wgpu backend".into());
            };
            let ctx = GpuContext::from_existing(
                rs.device.clone(),
                rs.queue.clone(),
                rs.adapter.get_info(),
            );
            let mut renderer = Renderer::new(ctx)?;
            let mut viewer = Viewer::new(&mut renderer, &options.inputs);
            if let Some((anim, frame)) = &options.anim {
                viewer.request_animation_at(anim.clone(), *frame);
            }
            if let Some(dir) = &options.shader_dir {
                match shader_reload::ShaderReload::new(dir, &mut renderer) {
                    Ok(r) => viewer.shader_reload = Some(r),
                    Err(e) => viewer.status = format!("shader folder: {e}"),
                }
            }
            Ok(Box::new(ViewerApp {
                viewer,
                renderer,
                host: EguiHost {
                    state: rs,
                    id: None,
                    view: None,
                },
                screenshot,
                frames: 0,
                shot_requested: false,
                shot_result: result_slot,
            }))
        }),
    );
    if let Err(e) = r {
        // One line, without the source path winit puts in its errors.
        eprintln!(
            "error: cannot open the viewer's window: {}",
            without_source_paths(&crate::error_text::one_line(&e))
        );
        return 2;
    }
    match shot_result.lock().ok().and_then(|mut s| s.take()) {
        Some(Err(e)) => {
            eprintln!("screenshot: {e}");
            1
        }
        None if options.screenshot.is_some() => {
            eprintln!("screenshot: the window closed before the screenshot was taken");
            1
        }
        _ => 0,
    }
}

/// `text` without the ` at /…/src/x.rs:765:` locations some crates put in their messages.
fn without_source_paths(text: &str) -> String {
    let words: Vec<&str> = text.split(' ').collect();
    let is_source = |w: &str| w.starts_with('/') && w.contains(".rs:");
    let mut out = Vec::new();
    for (i, w) in words.iter().enumerate() {
        let next_is_source = words.get(i + 1).is_some_and(|n| is_source(n));
        if is_source(w) || (*w == "at" && next_is_source) {
            continue;
        }
        out.push(*w);
    }
    out.join(" ")
}

#[cfg(test)]
mod tests {
    #[test]
    fn source_paths_are_cut_from_window_errors() {
        let winit = "os error at /root/.cargo/registry/src/x/winit-0.30.13/src/platform_impl/linux/mod.rs:765: neither WAYLAND_DISPLAY nor DISPLAY is set";
        assert_eq!(
            super::without_source_paths(winit),
            "os error neither WAYLAND_DISPLAY nor DISPLAY is set"
        );
        assert_eq!(super::without_source_paths("look at this"), "look at this");
    }
}
