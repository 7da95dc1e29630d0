//! The render settings panel. Toggles the renderer does not draw yet (they come with the
//! shading rewrite) are shown disabled with a tooltip saying so, rather than hidden, so the
//! panel's layout is the one modders know from SSBH Editor.
use super::state::Viewer;
use crate::render::Renderer;
use crate::scene::{Background, RenderSettings};
use glam::Vec3;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DebugMode {
    Shaded,
    Albedo,
    Normals,
    Prm,
    ColorSet1,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ViewOptions {
    pub settings: RenderSettings,
    pub debug_mode: DebugMode,
    /// R, G, B, A shown.
    pub channels: [bool; 4],
    pub rim: bool,
    pub shadows: bool,
    pub vertex_color: bool,
    pub vertex_color_scaling: bool,
    pub transition_material: usize,
    pub transition_factor: f32,
    /// Light direction as yaw/pitch degrees (converted into `settings.light.direction`).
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
        let d = -settings.light.direction;
        ViewOptions {
            light_yaw: d.x.atan2(d.z).to_degrees(),
            light_pitch: d.y.clamp(-1.0, 1.0).asin().to_degrees(),
            settings,
            debug_mode: DebugMode::Shaded,
            channels: [true; 4],
            rim: true,
            shadows: true,
            vertex_color: true,
            vertex_color_scaling: true,
            transition_material: 0,
            transition_factor: 0.0,
            lut_path: None,
            shot_width: 1920,
            shot_height: 1080,
            shot_transparent: false,
        }
    }
}

fn not_yet(ui: &mut egui::Ui, add: impl FnOnce(&mut egui::Ui)) {
    ui.add_enabled_ui(false, add)
        .response
        .on_disabled_hover_text("Not drawn by the renderer yet (comes with the shading rewrite).");
}

/// Returns whether anything changed that needs a new frame.
pub fn ui(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) -> bool {
    let before = v.options.clone();
    let o = &mut v.options;
    ui.heading("Render settings");
    not_yet(ui, |ui| {
        egui::ComboBox::from_label("Debug mode")
            .selected_text(format!("{:?}", o.debug_mode))
            .show_ui(ui, |ui| {
                for m in [
                    DebugMode::Shaded,
                    DebugMode::Albedo,
                    DebugMode::Normals,
                    DebugMode::Prm,
                    DebugMode::ColorSet1,
                ] {
                    ui.selectable_value(&mut o.debug_mode, m, format!("{m:?}"));
                }
            });
        ui.horizontal(|ui| {
            ui.label("Channels");
            for (c, n) in o.channels.iter_mut().zip(["R", "G", "B", "A"]) {
                ui.checkbox(c, n);
            }
        });
    });
    ui.checkbox(&mut o.settings.diffuse, "Diffuse");
    ui.checkbox(&mut o.settings.specular, "Specular");
    ui.checkbox(&mut o.settings.emission, "Emission");
    ui.checkbox(&mut o.settings.bloom, "Bloom");
    ui.checkbox(
        &mut o.settings.post_processing,
        "Colour grading (post-processing)",
    );
    not_yet(ui, |ui| {
        ui.checkbox(&mut o.rim, "Rim light");
        ui.checkbox(&mut o.shadows, "Shadows");
        ui.checkbox(&mut o.vertex_color, "Vertex colour");
        ui.checkbox(&mut o.vertex_color_scaling, "Vertex colour scaling");
        egui::ComboBox::from_label("Transition")
            .selected_text(["Ink", "Metal", "Gold", "Ditto"][o.transition_material.min(3)])
            .show_ui(ui, |ui| {
                for (i, n) in ["Ink", "Metal", "Gold", "Ditto"].iter().enumerate() {
                    ui.selectable_value(&mut o.transition_material, i, *n);
                }
            });
        ui.add(egui::Slider::new(&mut o.transition_factor, 0.0..=1.0).text("Threshold"));
    });
    ui.separator();
    ui.horizontal(|ui| {
        ui.label("LUT");
        ui.weak(
            o.lut_path
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_else(|| "identity".into()),
        );
    });
    let mut lut_action = None;
    ui.horizontal(|ui| {
        if ui.button("Load LUT…").clicked() {
            lut_action = rfd::FileDialog::new()
                .add_filter("LUT", &["png", "cube"])
                .pick_file()
                .map(Some);
        }
        if ui.button("Identity").clicked() {
            lut_action = Some(None);
        }
    });
    ui.horizontal(|ui| {
        ui.label("Background");
        let mut transparent = o.settings.background == Background::Transparent;
        ui.checkbox(&mut transparent, "transparent");
        let mut rgb = match o.settings.background {
            Background::Color(c) => c.to_array(),
            Background::Transparent => [0.033; 3],
        };
        let r = ui.color_edit_button_rgb(&mut rgb);
        o.settings.background = if transparent && !r.changed() {
            Background::Transparent
        } else {
            Background::Color(Vec3::from_array(rgb))
        };
    });
    ui.label("Light");
    ui.add(egui::Slider::new(&mut o.light_yaw, -180.0..=180.0).text("yaw°"));
    ui.add(egui::Slider::new(&mut o.light_pitch, -89.0..=89.0).text("pitch°"));
    ui.add(egui::Slider::new(&mut o.settings.light.intensity, 0.0..=4.0).text("intensity"));
    let (y, p) = (o.light_yaw.to_radians(), o.light_pitch.to_radians());
    // The light travels from the light toward the scene: minus the direction it is seen in.
    o.settings.light.direction = -Vec3::new(y.sin() * p.cos(), p.sin(), y.cos() * p.cos());
    ui.separator();
    ui.label("Camera");
    let cam = &mut v.camera;
    let cam_before = cam.clone();
    ui.checkbox(&mut cam.ortho, "Orthographic");
    ui.add(egui::Slider::new(&mut cam.fov, 10.0..=120.0).text("field of view°"));
    let camera_changed = *cam != cam_before;
    if let Some(choice) = lut_action {
        let r = match &choice {
            Some(p) => crate::load::lut::load(p).and_then(|t| renderer.set_lut(&t)),
            None => renderer.set_lut(&crate::load::lut::identity()),
        };
        match r {
            Ok(()) => v.options.lut_path = choice,
            Err(e) => v.status = format!("error: {e}"),
        }
        return true;
    }
    v.options != before || camera_changed
}
