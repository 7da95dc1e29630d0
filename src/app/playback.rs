//! Animation playback in the viewer: a document's `.nuanmb` (File → Open animation…, drag and
//! drop, or one of the fighter's `motion/` folder listed in the timeline), and the timeline:
//! play/pause, loop, speed, frame step and a frame slider.
//!
//! A frame costs what [`Renderer::apply_frame`] costs (a pose write, flags, one small write a
//! material track): edits keep working during playback. An edit of a parameter no track
//! animates stays; one a track animates is overwritten at the next frame, and the material
//! panel marks those parameters ([`Playback::animated_params`]).
use super::document::Document;
use crate::anim::{Animation, MaterialParam};
use crate::render::{BoundAnimation, Renderer};
use std::path::{Path, PathBuf};

/// The game's frame rate: `speed` 1 plays 60 animation frames a second.
pub const GAME_FPS: f32 = 60.0;

pub struct Playback {
    pub path: PathBuf,
    pub bound: BoundAnimation,
    /// The frame shown (fractional while playing at another speed than 1).
    pub frame: f32,
    pub playing: bool,
    pub looping: bool,
    /// 1 = the game's speed.
    pub speed: f32,
    /// The frame last written to the GPU; `None` forces the next write.
    applied: Option<f32>,
}

impl Playback {
    /// Cheap (CPU): matches the animation's tracks with `doc`'s scene.
    pub fn new(path: &Path, animation: Animation, doc: &Document) -> Playback {
        Playback {
            path: path.to_path_buf(),
            bound: BoundAnimation::new(animation, &doc.scene, &doc.gpu),
            frame: 0.0,
            playing: false,
            looping: true,
            speed: 1.0,
            applied: None,
        }
    }

    /// Cheap (CPU): binds the tracks again after the material list changed (material tracks
    /// name their material by index); the next frame is written again.
    pub fn rebind(&mut self, scene: &crate::scene::Scene, gpu: &crate::render::GpuScene) {
        self.bound = BoundAnimation::new(self.bound.animation.clone(), scene, gpu);
        self.applied = None;
    }

    pub fn final_frame(&self) -> f32 {
        self.bound.animation.final_frame
    }

    /// Moves the frame on by `seconds` of playback (when playing), wrapping when looping and
    /// stopping at the last frame otherwise.
    pub fn advance(&mut self, seconds: f32) {
        if !self.playing {
            return;
        }
        let last = self.final_frame();
        let mut f = self.frame + seconds * GAME_FPS * self.speed;
        if last <= 0.0 {
            f = 0.0;
        } else if f > last {
            if self.looping {
                // Frame `last` is shown, then 0 again: the loop is `last + 1` frames long.
                f %= last + 1.0;
                if f > last {
                    f = 0.0;
                }
            } else {
                f = last;
                self.playing = false;
            }
        } else if f < 0.0 {
            f = if self.looping { last } else { 0.0 };
        }
        self.frame = f;
    }

    /// One whole frame forward (`+1`) or back (`-1`), paused; wraps around.
    pub fn step(&mut self, by: i32) {
        self.playing = false;
        let last = self.final_frame().max(0.0);
        let f = self.frame.round() + by as f32;
        self.frame = if f > last {
            0.0
        } else if f < 0.0 {
            last
        } else {
            f
        };
    }

    /// Cheap (only a `Queue`): writes the current frame when it is not on the GPU yet; whether
    /// it wrote (the viewport needs a new frame).
    pub fn apply(
        &mut self,
        gpu: &mut crate::render::GpuScene,
        scene: &crate::scene::Scene,
        renderer: &Renderer,
    ) -> bool {
        if self.applied == Some(self.frame) {
            return false;
        }
        let t = renderer.apply_frame(gpu, scene, &self.bound, self.frame);
        self.frame = t.frame;
        self.applied = Some(self.frame);
        true
    }

    /// Forces the next [`Playback::apply`] to write (after an edit rewrote a whole block).
    pub fn invalidate(&mut self) {
        self.applied = None;
    }

    /// The parameters of material `index` a material track sets, by name (`CustomVector3`).
    pub fn animated_params(&self, index: usize) -> Vec<String> {
        self.bound
            .material_targets()
            .iter()
            .filter(|t| t.material == index)
            .map(|t| t.param.to_string())
            .collect()
    }
}

/// The fighter's animations for a model folder: `…/model/BODY/c00` → the `.nuanmb` files of
/// `…/motion/BODY/c00` (the game's layout) and any beside the model files, sorted by name.
pub fn motion_files(model: &Path) -> Vec<PathBuf> {
    let mut dirs = vec![model.to_path_buf()];
    let parts: Vec<_> = model.components().collect();
    if let Some(i) = parts.iter().rposition(|c| c.as_os_str() == "model") {
        let mut motion = PathBuf::new();
        for (k, c) in parts.iter().enumerate() {
            motion.push(if k == i {
                std::ffi::OsStr::new("motion")
            } else {
                c.as_os_str()
            });
        }
        dirs.push(motion);
    }
    let mut files: Vec<PathBuf> = dirs
        .iter()
        .filter_map(|d| std::fs::read_dir(d).ok())
        .flat_map(|rd| rd.flatten().map(|e| e.path()))
        .filter(|p| is_animation(p))
        .collect();
    files.sort_by(|a, b| a.file_name().cmp(&b.file_name()));
    files.dedup();
    files
}

pub fn is_animation(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("nuanmb"))
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The *Animation* box: the model's animations (`motion`), `current` selected; a click puts the
/// file in `chosen`.
pub fn motion_combo(
    ui: &mut egui::Ui,
    motion: &[PathBuf],
    current: Option<&Path>,
    chosen: &mut Option<PathBuf>,
) {
    egui::ComboBox::from_label("Animation")
        .selected_text(current.map_or_else(|| "none".to_string(), file_name))
        .show_ui(ui, |ui| {
            for m in motion {
                if ui
                    .selectable_label(current == Some(m.as_path()), file_name(m))
                    .clicked()
                {
                    *chosen = Some(m.clone());
                }
            }
        });
}

/// The timeline panel's widgets. Another animation picked in the box goes into `chosen`;
/// *Close animation* puts an empty path there.
pub fn timeline(
    ui: &mut egui::Ui,
    p: &mut Playback,
    motion: &[PathBuf],
    chosen: &mut Option<PathBuf>,
) {
    let mut closed = false;
    ui.horizontal(|ui| {
        if motion.len() > 1 {
            motion_combo(ui, motion, Some(&p.path), chosen);
        } else {
            ui.label(file_name(&p.path))
                .on_hover_text(p.path.display().to_string());
        }
        if ui.button("Prev frame").clicked() {
            p.step(-1);
        }
        let play = if p.playing { "Pause" } else { "Play" };
        if ui.button(play).clicked() {
            p.playing = !p.playing;
        }
        if ui.button("Next frame").clicked() {
            p.step(1);
        }
        ui.checkbox(&mut p.looping, "Loop");
        ui.add(
            egui::Slider::new(&mut p.speed, 0.1..=2.0)
                .text("Speed")
                .fixed_decimals(2),
        );
        if ui.button("Close animation").clicked() {
            closed = true;
        }
    });
    let last = p.final_frame().max(0.0);
    ui.horizontal(|ui| {
        // The frame slider takes the timeline's width (it is the one you scrub with), leaving
        // room for its value box, its name and the "frame / last" label.
        ui.spacing_mut().slider_width = (ui.available_width() - 200.0).max(120.0);
        let slider = ui.add(
            egui::Slider::new(&mut p.frame, 0.0..=last)
                .text("Frame")
                .step_by(0.0)
                .fixed_decimals(1),
        );
        if slider.dragged() || slider.changed() {
            p.playing = false;
        }
        ui.label(format!("{:.1} / {last}", p.frame));
    });
    if closed {
        *chosen = Some(PathBuf::new());
    }
}

impl Document {
    /// Cheap (only a `Queue`): back to the rest pose, the rest visibility and the materials'
    /// own values for every parameter the animation set.
    pub fn stop_animation(&mut self, renderer: &mut Renderer) {
        let Some(p) = self.playback.take() else {
            return;
        };
        if let Some(skel) = &self.scene.skeleton {
            renderer.set_pose(&mut self.gpu, &skel.rest_pose());
        }
        for m in &mut self.gpu.meshes {
            m.visible = m.rest_visible;
        }
        self.gpu.pose_generation += 1;
        // Each animated parameter back to the material's own value (one small write each).
        for t in p.bound.material_targets() {
            let Some(m) = self.scene.materials.get(t.material) else {
                continue;
            };
            match &t.param {
                MaterialParam::CustomVector(i) => {
                    renderer.write_vector(&self.gpu, t.material, m, *i as usize)
                }
                MaterialParam::CustomFloat(i) => {
                    renderer.write_float(&self.gpu, t.material, m, *i as usize)
                }
                MaterialParam::CustomBoolean(i) => {
                    renderer.write_boolean(&self.gpu, t.material, m, *i as usize)
                }
                MaterialParam::UvTransform(_) => {}
            }
        }
    }
}
