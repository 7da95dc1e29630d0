//! The render settings panel: debug mode, channel mask, shading toggles, transitions, LUT,
//! background and light, all stored in the same `RenderSettings` that `render` uses; and the
//! per-pass profile of the viewport's frame (the numbers `render --profile` prints).
use super::camera::OrbitCamera;
use super::dialogs::Dialogs;
use super::state::Viewer;
use crate::render::Renderer;
use crate::scene::{AntiAliasing, Background, DebugMode, RenderSettings, Transition};
use glam::Vec3;
use std::path::PathBuf;

#[derive(Debug, Clone, PartialEq)]
pub struct ViewOptions {
    /// Debug mode, channel mask, toggles and transition live here, as `render` uses them.
    pub settings: RenderSettings,
    /// The transition picked in the panel and its threshold (applied when "Transition" is on).
    pub transition_on: bool,
    pub transition_kind: Transition,
    pub transition_threshold: f32,
    /// Where the light is, as yaw/pitch degrees in the camera's convention (yaw 0 pitch 0: on
    /// +Z), converted into `settings.light.direction` (toward the light, as the shader uses it).
    pub light_yaw: f32,
    pub light_pitch: f32,
    pub lut_path: Option<std::path::PathBuf>,
    /// Screenshot size and background.
    pub shot_width: u32,
    pub shot_height: u32,
    pub shot_transparent: bool,
}

impl Default for ViewOptions {
    fn default() -> Self {
        let settings = RenderSettings::default();
        let (light_yaw, light_pitch) = settings.light.yaw_pitch();
        ViewOptions {
            light_yaw,
            light_pitch,
            settings,
            transition_on: false,
            transition_kind: Transition::Ink,
            transition_threshold: 0.0,
            lut_path: None,
            shot_width: 1920,
            shot_height: 1080,
            shot_transparent: false,
        }
    }
}

/// Returns whether anything changed that needs a new frame.
pub fn ui(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) -> bool {
    let before = v.options.clone();
    // Everything fits the panel's width (rows wrap; a slider's name is on the line above it and
    // the slider takes what its value box leaves), so the panel keeps the width it was given.
    ui.spacing_mut().slider_width = (ui.available_width() - 72.0).max(40.0);
    ui.heading("Render settings");
    debug_controls(&mut v.options.settings, ui);
    toggle_controls(&mut v.options.settings, ui);
    transition_controls(&mut v.options, ui);
    ui.separator();
    let lut_action = lut_controls(&v.options, &*v.dialogs, ui);
    background_controls(&mut v.options.settings, ui);
    light_controls(&mut v.options, ui);
    let stage_changed = super::stage::stage_light_controls(&mut v.options.settings.stage, ui);
    let set_changed = super::stage::light_set_controls(v, ui, renderer);
    ui.separator();
    let camera_changed = camera_controls(&mut v.camera, ui);
    ui.separator();
    profile_controls(v, ui, renderer);
    ui.separator();
    command_line_controls(v, ui);
    if let Some(choice) = lut_action {
        apply_lut(v, renderer, choice);
        return true;
    }
    v.options != before || camera_changed || stage_changed || set_changed
}

/// Debug mode and channel mask.
fn debug_controls(s: &mut RenderSettings, ui: &mut egui::Ui) {
    // Grouped by what the modes show and named by meaning; the tooltip gives the name
    // `render --debug-mode` takes, which the closed box shows (short: a long label there
    // widened the panel and moved the viewport).
    egui::ComboBox::from_label("Debug mode")
        .selected_text(s.debug_mode.name())
        .height(480.0)
        .show_ui(ui, |ui| {
            let all = DebugMode::all();
            for group in DebugMode::GROUPS {
                ui.label(egui::RichText::new(group).strong());
                for m in all.iter().filter(|m| m.group() == group) {
                    ui.selectable_value(&mut s.debug_mode, *m, m.label())
                        .on_hover_text(format!("render --debug-mode {}", m.name()));
                }
            }
        });
    // The name above, the four boxes in one row: wrapped beside the name, "A" fell onto a
    // line of its own in a narrow panel.
    ui.label("Channels");
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        for (bit, n) in [(1u8, "R"), (2, "G"), (4, "B"), (8, "A")] {
            let mut on = s.channel_mask & bit != 0;
            if ui.checkbox(&mut on, n).changed() {
                s.channel_mask = if on {
                    s.channel_mask | bit
                } else {
                    s.channel_mask & !bit
                };
                // No channel at all shows nothing: back to all of them.
                if s.channel_mask == 0 {
                    s.channel_mask = 15;
                }
            }
        }
    });
}

/// The shading terms, bloom and colour grading on or off.
fn toggle_controls(s: &mut RenderSettings, ui: &mut egui::Ui) {
    let t = &mut s.toggles;
    ui.checkbox(&mut t.diffuse, "Diffuse");
    ui.checkbox(&mut t.specular, "Specular");
    ui.checkbox(&mut t.emission, "Emission");
    ui.checkbox(&mut t.rim, "Rim light");
    ui.checkbox(&mut t.vertex_color, "Vertex colour");
    ui.checkbox(&mut t.vertex_color_scale, "Vertex colour scaling");
    ui.checkbox(&mut t.shadows, "Shadows");
    ui.checkbox(&mut s.bloom, "Bloom");
    let mut aa = s.anti_aliasing();
    egui::ComboBox::from_label("Anti-aliasing")
        .selected_text(aa.label())
        .show_ui(ui, |ui| {
            for choice in AntiAliasing::ALL {
                ui.selectable_value(&mut aa, choice, choice.label())
                    .on_hover_text(format!(
                        "render --aa {} ({})",
                        choice.name(),
                        choice.describe()
                    ));
            }
        });
    if aa != s.anti_aliasing() {
        aa.apply(s);
    }
    ui.checkbox(&mut s.post_processing, "Colour grading (post-processing)");
}

fn transition_controls(o: &mut ViewOptions, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut o.transition_on, "Transition");
        egui::ComboBox::from_label("Kind")
            .selected_text(format!("{:?}", o.transition_kind))
            .show_ui(ui, |ui| {
                for k in [
                    Transition::Ink,
                    Transition::MetalBox,
                    Transition::Gold,
                    Transition::Ditto,
                ] {
                    ui.selectable_value(&mut o.transition_kind, k, format!("{k:?}"));
                }
            });
    });
    slider(ui, &mut o.transition_threshold, 0.0..=1.0, "Threshold");
    o.settings.transition = o
        .transition_on
        .then_some((o.transition_kind, o.transition_threshold));
}

/// The LUT in use and its buttons. Returns the user's choice: `Some(Some(path))` to load a
/// file, `Some(None)` for the default (the published neutral LUT), `None` when nothing was
/// clicked.
fn lut_controls(
    o: &ViewOptions,
    dialogs: &dyn Dialogs,
    ui: &mut egui::Ui,
) -> Option<Option<PathBuf>> {
    ui.horizontal(|ui| {
        ui.label("LUT");
        let name = o
            .lut_path
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_else(|| "neutral".into());
        // Truncated, so a long path does not widen the panel (and squeeze the viewport).
        ui.add(egui::Label::new(egui::RichText::new(&name).weak()).truncate())
            .on_hover_text(name);
    });
    let mut action = None;
    ui.horizontal_wrapped(|ui| {
        if ui.button("Load LUT…").clicked() {
            action = dialogs.open_file("LUT", &["png", "cube"]).map(Some);
        }
        if ui
            .button("Neutral")
            .on_hover_text("the game's published neutral grading")
            .clicked()
        {
            action = Some(None);
        }
    });
    action
}

/// Loads the chosen LUT (or the neutral one) into the renderer; a bad file keeps the old one and
/// says why in the status line.
fn apply_lut(v: &mut Viewer, renderer: &mut Renderer, choice: Option<PathBuf>) {
    let r = match &choice {
        Some(p) => crate::load::lut::load(p).and_then(|t| renderer.set_lut(&t)),
        None => renderer.set_lut(&crate::load::lut::neutral()),
    };
    match r {
        Ok(()) => v.options.lut_path = choice,
        Err(e) => v.status = format!("error: {e}"),
    }
}

fn background_controls(s: &mut RenderSettings, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Background");
        let mut transparent = s.background == Background::Transparent;
        ui.checkbox(&mut transparent, "transparent");
        let mut rgb = match s.background {
            Background::Color(c) => c.to_array(),
            Background::Transparent => [0.033; 3],
        };
        let r = ui.color_edit_button_rgb(&mut rgb);
        s.background = if transparent && !r.changed() {
            Background::Transparent
        } else {
            Background::Color(Vec3::from_array(rgb))
        };
    });
}

fn light_controls(o: &mut ViewOptions, ui: &mut egui::Ui) {
    ui.label("Light");
    slider(ui, &mut o.light_yaw, -180.0..=180.0, "yaw°");
    slider(ui, &mut o.light_pitch, -89.0..=89.0, "pitch°");
    slider(ui, &mut o.settings.light.intensity, 0.0..=4.0, "intensity");
    color_values(ui, &mut o.settings.light.color, "light");
    // The shader's N·L takes the direction toward the light: the direction it is seen in.
    o.settings.light.direction =
        crate::scene::Light::direction_from_yaw_pitch(o.light_yaw, o.light_pitch);
}

/// A light's colour in linear units, as the light file's CustomVector0 holds it (often above
/// 1): three values named "`who` colour R/G/B". Returns whether one changed.
pub(super) fn color_values(ui: &mut egui::Ui, c: &mut Vec3, who: &str) -> bool {
    let before = *c;
    ui.horizontal_wrapped(|ui| {
        ui.label("colour");
        for (v, n) in [(&mut c.x, "R"), (&mut c.y, "G"), (&mut c.z, "B")] {
            ui.add(
                egui::DragValue::new(v)
                    .speed(0.02)
                    .range(0.0..=64.0)
                    .clamp_existing_to_range(false)
                    .prefix(format!("{n} ")),
            )
            .accessible_name(format!("{who} colour {n}"));
        }
    });
    *c != before
}

/// A slider under its name (beside it, the name would widen a narrow panel); the name is
/// also the slider's accessible name.
pub(super) fn slider(
    ui: &mut egui::Ui,
    value: &mut f32,
    range: std::ops::RangeInclusive<f32>,
    name: &str,
) {
    ui.label(name);
    // Edits only: a stage's values (strengths near 40, pitches past 89°) stay as the file has
    // them until the user moves the slider.
    ui.add(egui::Slider::new(value, range).clamping(egui::SliderClamping::Edits))
        .accessible_name(name);
}

/// Returns whether the camera changed.
fn camera_controls(cam: &mut OrbitCamera, ui: &mut egui::Ui) -> bool {
    ui.label("Camera");
    let cam_before = cam.clone();
    ui.checkbox(&mut cam.ortho, "Orthographic");
    slider(ui, &mut cam.fov, 10.0..=120.0, "field of view°");
    *cam != cam_before
}

/// "Profile frame" measures one frame of the viewport pass by pass, as `render --profile` does
/// (GPU timestamps where the device has them, else CPU timing; the table says which), and the
/// last result stays in a table below the button.
fn profile_controls(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Profile");
        if ui.button("Profile frame").clicked() {
            profile_viewport(v, renderer);
        }
    });
    let Some(p) = &v.profile else {
        return;
    };
    ui.add(egui::Label::new(
        egui::RichText::new(format!(
            "{}×{}, {}; median of {} steady frames",
            p.width,
            p.height,
            p.timing.describe(),
            p.frames
        ))
        .weak(),
    ));
    // A row a pass, wrapping in a narrow panel (a grid would widen it); each also in pass
    // floors (a trivial fullscreen pass at this size), a unit that moves with the machine.
    for (pass, ms) in &p.passes {
        ui.horizontal_wrapped(|ui| {
            ui.label(*pass);
            ui.label(format!("{ms:.2} ms"));
            ui.weak(format!("{:.1} floors", p.floors(*ms)));
        });
    }
    ui.horizontal_wrapped(|ui| {
        ui.strong("total");
        ui.strong(format!("{:.2} ms", p.total_ms()));
        ui.weak(format!("{:.1} floors", p.floors(p.total_ms())));
    });
    if let Some(ms) = p.shadow_redraw_ms {
        ui.horizontal_wrapped(|ui| {
            ui.label("shadow redraw")
                .on_hover_text("Only when what casts or the light moves; not in the total");
            ui.label(format!("{ms:.2} ms"));
        });
    }
    ui.horizontal_wrapped(|ui| {
        ui.label("pass floor")
            .on_hover_text("A trivial fullscreen pass at this size, timed the same way");
        ui.label(format!("{:.2} ms", p.floor_ms));
    });
}

/// Profiles the active document's frame at the viewport's size; failures go to the status line.
fn profile_viewport(v: &mut Viewer, renderer: &mut Renderer) {
    let Some(doc) = v.docs.get(v.active) else {
        v.status = "profile: nothing to draw".into();
        return;
    };
    let (settings, camera) = viewport_view(v);
    match renderer.profile_frame(&doc.gpu, &camera, &settings) {
        Ok(p) => v.profile = Some(p),
        Err(e) => v.status = format!("profile: {e}"),
    }
    // The profile drew into the viewport's target; draw the frame again as usual.
    v.redraw = true;
}

/// The `render` command that draws what the viewport shows (model, size, camera, light,
/// background, toggles, debug view, MSAA, the stage folder), shown under "Command line" with
/// a Copy button. A LUT file or cube map chosen in the viewer is not part of it.
fn command_line_controls(v: &mut Viewer, ui: &mut egui::Ui) {
    let command = viewport_command(v);
    ui.horizontal_wrapped(|ui| {
        ui.label("Command line");
        if ui.button("Copy").clicked() {
            ui.ctx().copy_text(command.clone());
            v.status = "copied the render command line".into();
        }
    });
    ui.label(command_line_job(command, ui));
}

/// The command line as wrapped text: broken between words (a word longer than the line is
/// still broken, so no word widens the panel, which would resize the viewport and change the
/// numbers: a one-pixel flicker), and kept clear of the panel's floating scroll bar, which
/// covered the end of each line.
pub fn command_line_job(command: String, ui: &egui::Ui) -> egui::text::LayoutJob {
    let mut job = egui::text::LayoutJob::single_section(
        command,
        egui::TextFormat {
            font_id: egui::FontId::monospace(egui::TextStyle::Small.resolve(ui.style()).size),
            color: ui.visuals().text_color(),
            ..Default::default()
        },
    );
    let bar = ui.spacing().scroll.bar_width + ui.spacing().scroll.bar_outer_margin;
    job.wrap.max_width = (ui.available_width() - bar).max(40.0);
    job.wrap.break_anywhere = false;
    job
}

/// The command line for the active document as the viewport shows it. Cheap.
pub fn viewport_command(v: &Viewer) -> String {
    let (settings, camera) = viewport_view(v);
    let path = v.docs.get(v.active).and_then(|d| d.path.as_deref());
    let output = path
        .and_then(|p| p.file_stem())
        .map(|stem| std::path::PathBuf::from(stem).with_extension("png"))
        .unwrap_or_else(|| "demo.png".into());
    crate::scene::command_line::render_command(path, &output, &camera, &settings)
        + &super::stage::stage_words(v.stage.as_ref())
        + &super::stage::light_set_words(v.docs.get(v.active))
}

/// The panel's settings at the viewport's size and the camera for its aspect: what the
/// viewport draws. Cheap.
fn viewport_view(v: &Viewer) -> (RenderSettings, crate::scene::Camera) {
    let (w, h) = v.viewport_size();
    let mut settings = v.options.settings.clone();
    settings.width = w.max(1);
    settings.height = h.max(1);
    let camera = v
        .camera
        .camera(settings.width as f32 / settings.height as f32);
    (settings, camera)
}
