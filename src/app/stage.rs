//! A stage's render folder in the viewer (File → Open stage render…, or a stage folder dropped
//! on the window): its reflection cube, LUT, LightChr, stage lights and scene parameters, as
//! `render --stage-render` uses them.
//! LightChr and every stage light then stay editable in the settings panel (direction, colour,
//! intensity), each model's light set can be changed there, and the command line names the
//! stage, its lights and the light set.
use super::document::Document;
use super::messages::Level;
use super::state::Viewer;
use crate::load::stage;
use crate::render::Renderer;
use crate::scene::{Light, LightSet, StageLighting};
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
                    used.push("reflection cube".into());
                }
                Err(e) => self.messages.push(Level::Error, "stage", e.to_string()),
            }
        }
        if let Some(lut) = &s.lut {
            match renderer.set_lut(lut) {
                Ok(()) => {
                    self.options.lut_path = Some(dir.join("color_grading_lut.nutexb"));
                    used.push("LUT".into());
                }
                Err(e) => self.messages.push(Level::Error, "stage", e.to_string()),
            }
        }
        if let Some(light) = s.chr_light {
            let (yaw, pitch) = light.yaw_pitch();
            self.options.light_yaw = yaw;
            self.options.light_pitch = pitch;
            self.options.settings.light = light;
            used.push("LightChr".to_string());
        }
        self.options.settings.stage = s.lighting();
        match s.stage_lights.len() {
            0 => {}
            1 => used.push("LightStg0".into()),
            n => used.push(format!("LightStg0..{}", n - 1)),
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

/// The stage lights' editors (a collapsible section a light: yaw, pitch, intensity, colour in
/// linear units), as `render --stage-light N:…` / `--stage-light-color N:…` take them.
/// Returns whether one changed. Cheap: the frame's light array is rewritten every frame.
pub fn stage_light_controls(stage: &mut StageLighting, ui: &mut egui::Ui) -> bool {
    let mut changed = false;
    for (name, light) in &mut stage.lights {
        egui::CollapsingHeader::new(name.as_str())
            .id_salt(("stage light", name.as_str()))
            .show(ui, |ui| {
                let (mut yaw, mut pitch) = light.yaw_pitch();
                let before = (yaw, pitch);
                super::settings_panel::slider(
                    ui,
                    &mut yaw,
                    -180.0..=180.0,
                    &format!("{name} yaw°"),
                );
                super::settings_panel::slider(
                    ui,
                    &mut pitch,
                    -89.0..=89.0,
                    &format!("{name} pitch°"),
                );
                if (yaw, pitch) != before {
                    light.direction = Light::direction_from_yaw_pitch(yaw, pitch);
                    changed = true;
                }
                let i = light.intensity;
                super::settings_panel::slider(
                    ui,
                    &mut light.intensity,
                    0.0..=4.0,
                    &format!("{name} intensity"),
                );
                changed |= light.intensity != i;
                changed |= super::settings_panel::color_values(ui, &mut light.color, name);
            });
    }
    changed
}

/// The light set a document's meshes use when nothing changed it: stage0 for a folder under
/// a `stage` folder, else fighter.
fn default_light_set(doc: &Document) -> LightSet {
    doc.path
        .as_deref()
        .filter(|p| p.is_dir())
        .map_or(LightSet::Fighter, LightSet::for_folder)
}

/// The active document's light set: fighter (LightChr) or a stage light. Cheap to change
/// (a 16-byte `Queue` write a mesh). Returns whether it changed.
pub fn light_set_controls(v: &mut Viewer, ui: &mut egui::Ui, renderer: &Renderer) -> bool {
    let count = v.options.settings.stage.lights.len().max(1);
    let Some(doc) = v.docs.get_mut(v.active) else {
        return false;
    };
    // `None`: the meshes' sets differ (a scene of fighter and stage folders).
    let current = common_light_set(&doc.scene);
    let mut chosen = current;
    let name = |set: LightSet| match set {
        LightSet::Fighter => "fighter (LightChr)".to_string(),
        LightSet::Stage(n) => format!("stage (LightStg{n})"),
    };
    // The name on a line of its own: beside the combo in the narrow settings panel it was
    // squeezed into a one-letter column that made the row ≈ 90 px tall.
    ui.label("Light set");
    egui::ComboBox::from_id_salt("light_set")
        .width(ui.available_width().clamp(120.0, 220.0))
        .selected_text(current.map_or_else(|| "mixed".to_string(), name))
        .show_ui(ui, |ui| {
            ui.selectable_value(
                &mut chosen,
                Some(LightSet::Fighter),
                name(LightSet::Fighter),
            );
            for n in 0..count.min(256) as u16 {
                let set = LightSet::Stage(n as u8);
                ui.selectable_value(&mut chosen, Some(set), name(set));
            }
        })
        .response
        .on_hover_text("render --light-set; a stage light the stage lacks lights with LightChr");
    match chosen {
        Some(set) if chosen != current => {
            set_light_set(doc, renderer, set);
            true
        }
        _ => false,
    }
}

/// The light set every mesh of `scene` has, or `None` when they differ.
fn common_light_set(scene: &crate::scene::Scene) -> Option<LightSet> {
    let first = scene
        .meshes
        .first()
        .map_or(LightSet::Fighter, |m| m.light_set);
    scene
        .meshes
        .iter()
        .all(|m| m.light_set == first)
        .then_some(first)
}

/// Cheap: gives a reloaded scene the light sets its document's meshes had (by mesh, when the
/// reload has the same meshes; else nothing changes).
pub fn keep_light_sets(old: &crate::scene::Scene, new: &mut crate::scene::Scene) {
    if old.meshes.len() == new.meshes.len() {
        for (o, n) in old.meshes.iter().zip(&mut new.meshes) {
            n.light_set = o.light_set;
        }
    }
}

/// Cheap (`Queue` writes): lights every mesh of `doc` with `set`.
pub fn set_light_set(doc: &mut Document, renderer: &Renderer, set: LightSet) {
    for m in &mut doc.scene.meshes {
        m.light_set = set;
    }
    let queue = &renderer.context().queue;
    for m in &mut doc.gpu.meshes {
        m.write_light_set(queue, set);
    }
}

/// `--light-set X` when the document's light set is not its folder's default.
pub fn light_set_words(doc: Option<&Document>) -> String {
    let Some(doc) = doc else {
        return String::new();
    };
    // A mixed scene cannot be said with one --light-set: its folders' defaults apply.
    match common_light_set(&doc.scene) {
        Some(set) if set != default_light_set(doc) => format!(" --light-set {}", set.word()),
        _ => String::new(),
    }
}
