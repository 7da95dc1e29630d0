//! The menu bar: File (open by dialog, open an animation, recent, save, screenshot), Edit (undo/redo), View, Help (device info).
use super::camera::ViewPreset;
use super::state::{Prompt, Viewer};
use crate::render::Renderer;

pub fn menu_bar(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    egui::Panel::top("menu").show(ui, |ui| {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| file_menu(v, ui, renderer));
            ui.menu_button("Edit", |ui| edit_menu(v, ui, renderer));
            ui.menu_button("View", |ui| view_menu(v, ui));
            ui.menu_button("Help", |ui| {
                if ui
                    .button("Device info…")
                    .on_hover_text("the adapter, backend, driver, features and limits")
                    .clicked()
                {
                    v.show_device_info = true;
                    ui.close();
                }
            });
            document_picker(v, ui);
            if let Some(d) = v.doc() {
                ui.label(format!(
                    "{}{}",
                    d.title(),
                    if d.is_modified() { " — modified" } else { "" }
                ));
            }
        });
    });
}

fn file_menu(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    open_items(v, ui);
    if ui
        .button("Open stage render…")
        .on_hover_text(
            "A stage's render folder: its LightChr lights the models, its reflection cube \
             and LUT are used (render --stage-render)",
        )
        .clicked()
    {
        ui.close();
        match v.dialogs.open_folder() {
            Some(d) => v.open_stage(renderer, &d),
            None => v.status = "no stage folder chosen".into(),
        }
    }
    ui.separator();
    if ui
        .add(egui::Button::new("Save").shortcut_text("Ctrl+S"))
        .clicked()
    {
        let r = v.save(v.active).map(|_| ());
        v.report(r);
    }
    if ui
        .add(egui::Button::new("Save all").shortcut_text("Ctrl+Shift+S"))
        .clicked()
    {
        let r = v.save_all();
        v.report(r);
    }
    ui.separator();
    screenshot_items(v, ui, renderer);
    ui.separator();
    if ui.button("Quit").clicked() {
        if v.any_modified() {
            v.prompt = Some(Prompt::Close);
        } else {
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }
}

/// Open file / folder by dialog, and the recent list.
fn open_items(v: &mut Viewer, ui: &mut egui::Ui) {
    if ui.button("Open file…").clicked() {
        ui.close();
        for f in v.dialogs.open_files().unwrap_or_default() {
            v.open(&f);
        }
    }
    if ui.button("Open folder…").clicked() {
        ui.close();
        match v.dialogs.open_folder() {
            Some(d) => v.open(&d),
            // Without an XDG portal rfd returns at once, as for a cancel: say where else.
            None => {
                v.status = "no folder chosen (no dialog showed? type the path in File → \
                            Open path)"
                    .into()
            }
        }
    }
    // The fallback for machines where the platform dialog cannot open (no portal).
    ui.horizontal(|ui| {
        ui.label("Open path");
        let field = ui.add(
            egui::TextEdit::singleline(&mut v.open_path)
                .hint_text("file or folder")
                .desired_width(220.0),
        );
        let field = field.accessible_name("Path to open");
        let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if ui.button("Open").clicked() || entered {
            ui.close();
            open_typed_path(v);
        }
    });
    if ui.button("Open animation…").clicked() {
        ui.close();
        if let Some(f) = v.dialogs.open_file("animation", &["nuanmb"]) {
            v.request_animation(f);
        }
    }
    ui.menu_button("Recent", |ui| {
        if v.recent.is_empty() {
            ui.weak("(none)");
        }
        for r in v.recent.clone() {
            if ui.button(r.display().to_string()).clicked() {
                v.open(&r);
            }
        }
    });
}

/// Opens File → Open path's text (`~/` is the home folder); a path that does not exist is
/// reported, not opened.
fn open_typed_path(v: &mut Viewer) {
    let text = v.open_path.trim();
    let path = match (text.strip_prefix("~/"), std::env::var_os("HOME")) {
        (Some(rest), Some(home)) => std::path::PathBuf::from(home).join(rest),
        _ => std::path::PathBuf::from(text),
    };
    if text.is_empty() {
        v.status = "type a file or folder path first".into();
    } else if path.exists() {
        v.open(&path);
    } else {
        v.status = format!("no such file or folder: {}", path.display());
    }
}

/// The screenshot command and its size and background options.
fn screenshot_items(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    if ui.button("Screenshot of the viewport…").clicked() {
        ui.close();
        if let Some(p) = v.dialogs.save_file("PNG", "png", "screenshot.png") {
            let r = super::viewport::screenshot(v, renderer, &p);
            v.report(r);
        }
    }
    ui.horizontal(|ui| {
        ui.add(
            egui::DragValue::new(&mut v.options.shot_width)
                .range(1..=8192)
                .suffix(" px"),
        );
        ui.label("×");
        ui.add(
            egui::DragValue::new(&mut v.options.shot_height)
                .range(1..=8192)
                .suffix(" px"),
        );
        ui.checkbox(&mut v.options.shot_transparent, "transparent");
    });
}

fn edit_menu(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    if ui
        .add_enabled(
            v.history.can_undo(),
            egui::Button::new("Undo").shortcut_text("Ctrl+Z"),
        )
        .clicked()
    {
        v.undo(renderer);
    }
    if ui
        .add_enabled(
            v.history.can_redo(),
            egui::Button::new("Redo").shortcut_text("Ctrl+Shift+Z"),
        )
        .clicked()
    {
        v.redo(renderer);
    }
}

fn view_menu(v: &mut Viewer, ui: &mut egui::Ui) {
    if ui
        .add(egui::Button::new("Frame all").shortcut_text("F"))
        .clicked()
    {
        v.camera.frame_all();
    }
    for (name, p) in [
        ("Front", ViewPreset::Front),
        ("Side", ViewPreset::Side),
        ("Back", ViewPreset::Back),
    ] {
        if ui.button(name).clicked() {
            v.camera.preset(p);
        }
    }
    ui.checkbox(&mut v.camera.ortho, "Orthographic");
    // The overlay slot's floor grid (y = 0 around the orbit target; `render --grid`).
    ui.checkbox(&mut v.options.settings.grid, "Floor grid");
    // Bone lines over the model, at the pose shown; the viewport names the bone under the
    // pointer (`render --skeleton`).
    ui.checkbox(&mut v.options.settings.skeleton, "Skeleton");
    ui.separator();
    ui.checkbox(&mut v.show_materials, "Material panel");
    ui.checkbox(&mut v.show_settings, "Render settings panel");
    v.redraw = true;
}

/// With several models open: which one the panel edits and the viewport shows.
fn document_picker(v: &mut Viewer, ui: &mut egui::Ui) {
    if v.docs.len() <= 1 {
        return;
    }
    let titles: Vec<String> = v.docs.iter().map(|d| d.title()).collect();
    let before = v.active;
    egui::ComboBox::from_id_salt("document")
        .selected_text(titles.get(v.active).cloned().unwrap_or_default())
        .show_ui(ui, |ui| {
            for (i, t) in titles.iter().enumerate() {
                ui.selectable_value(&mut v.active, i, t);
            }
        })
        .response
        .accessible_name("Document");
    if v.active != before {
        if let Some(d) = v.docs.get(v.active) {
            v.camera.set_bounds(d.scene.bounds());
            // The status line names what is shown, not the last model opened.
            v.status = format!("showing {}", d.title());
        }
        v.panel.selected = None;
        v.redraw = true;
    }
}
