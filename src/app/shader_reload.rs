//! `view --shader-dir DIR`: watches the WGSL files and hot-reloads them. A broken shader keeps
//! the last good pipelines and its error (naga's snippet, file:line:column) shows in a window.
use crate::gpu::hot_reload::ShaderWatcher;
use crate::render::Renderer;
use std::path::Path;

pub struct ShaderReload {
    watcher: ShaderWatcher,
    /// The last reload's error, shown until a reload succeeds.
    pub error: Option<String>,
}

impl ShaderReload {
    /// Costly: starts watching and loads the folder once (its shaders replace the built-in ones).
    pub fn new(dir: &Path, renderer: &mut Renderer) -> crate::Result<Self> {
        let watcher = ShaderWatcher::new(dir)?;
        let error = renderer
            .reload_shaders_from_dir(dir)
            .err()
            .map(|e| e.to_string());
        Ok(ShaderReload { watcher, error })
    }

    /// Cheap unless a file changed (then a reload, about a second on lavapipe). Returns whether
    /// the pipelines changed.
    pub fn poll(&mut self, renderer: &mut Renderer) -> bool {
        if !self.watcher.poll() {
            return false;
        }
        match renderer.reload_shaders_from_dir(self.watcher.dir()) {
            Ok(()) => {
                self.error = None;
                true
            }
            Err(e) => {
                self.error = Some(e.to_string());
                false
            }
        }
    }

    pub fn ui(&self, ctx: &egui::Context) {
        let message = self.error.clone().or_else(|| self.watcher.error.clone());
        if let Some(e) = message {
            egui::Window::new("Shader error")
                .default_width(520.0)
                .show(ctx, |ui| {
                    ui.label("The last good shaders are still in use.");
                    egui::ScrollArea::vertical().show(ui, |ui| ui.monospace(e));
                });
        }
    }
}
