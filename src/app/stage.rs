//! A stage's render folder in the viewer (File → Open stage render…, or a stage folder dropped
//! on the window): its reflection cube, LUT and LightChr, as `render --stage-render` uses them.
//! The light then stays editable in the settings panel (direction, colour, intensity), and the
//! command line there names the stage.
use super::messages::Level;
use super::state::Viewer;
use crate::load::stage;
use crate::render::Renderer;
use std::path::{Path, PathBuf};

/// Whether `dir` looks like a stage's render folder rather than a model folder: a light
/// animation, reflection cube or LUT, and no model.
pub fn is_stage_folder(dir: &Path) -> bool {
    dir.is_dir()
        && !dir.join("model.numdlb").exists()
        && [
            dir.join("light").join("light00.nuanmb"),
            dir.join("light").join("light_00.nuanmb"),
            dir.join("reflection_cubemap.nutexb"),
            dir.join("color_grading_lut.nutexb"),
        ]
        .iter()
        .any(|p| p.is_file())
}

impl Viewer {
    /// Costly (uploads the cube and LUT, and rebuilds the open models' material bind groups,
    /// which hold the stage cube): lights and grades the viewport with stage folder `dir`.
    /// Broken parts are listed in Messages; what reads is used.
    pub fn open_stage(&mut self, renderer: &mut Renderer, dir: &Path) {
        let s = match stage::read(dir) {
            Ok(s) => s,
            Err(e) => {
                self.status = format!("stage not opened: {e}");
                self.messages.push(Level::Error, "stage", e.to_string());
                return;
            }
        };
        for e in &s.errors {
            self.messages.push(Level::Warning, "stage", e.to_string());
        }
        for w in &s.warnings {
            self.messages.push(Level::Warning, "stage", w.clone());
        }
        let mut used = Vec::new();
        if let Some(cube) = &s.reflection_cube {
            match renderer.set_stage_cube(cube) {
                Ok(()) => {
                    for d in &mut self.docs {
                        for w in renderer.rebuild_materials(&mut d.gpu, &d.scene) {
                            self.messages.push(Level::Warning, "stage", w);
                        }
                    }
                    used.push("reflection cube");
                }
                Err(e) => self.messages.push(Level::Error, "stage", e.to_string()),
            }
        }
        if let Some(lut) = &s.lut {
            match renderer.set_lut(lut) {
                Ok(()) => {
                    self.options.lut_path = Some(dir.join("color_grading_lut.nutexb"));
                    used.push("LUT");
                }
                Err(e) => self.messages.push(Level::Error, "stage", e.to_string()),
            }
        }
        if let Some(light) = s.chr_light {
            let (yaw, pitch) = light.yaw_pitch();
            self.options.light_yaw = yaw;
            self.options.light_pitch = pitch;
            self.options.settings.light = light;
            used.push("LightChr");
        }
        self.status = if used.is_empty() {
            format!(
                "stage {}: nothing usable in it (see Messages)",
                dir.display()
            )
        } else {
            format!("stage {}: {}", dir.display(), used.join(", "))
        };
        self.messages
            .push(Level::Info, "stage", self.status.clone());
        self.stage = Some(dir.to_path_buf());
        self.redraw = true;
    }
}

/// The stage folder in use, for the command line.
pub fn stage_words(stage: Option<&PathBuf>) -> String {
    match stage {
        Some(dir) => {
            let d = dir.display().to_string();
            let quoted = shlex::try_quote(&d).map_or_else(|_| d.clone(), |q| q.into_owned());
            format!(" --stage-render {quoted}")
        }
        None => String::new(),
    }
}
