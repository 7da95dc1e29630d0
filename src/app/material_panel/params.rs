//! The shader label, render pass, fit buttons and the CustomVector / CustomFloat /
//! CustomBoolean rows (names and tooltips from material_facts.md; parameters the program never
//! reads are greyed).
use super::doc_label::doc_label;
use super::fit::{add_missing, remove_unused};
use super::Changed;
use crate::scene::param_docs;
use crate::scene::params::{boolean_default, float_default, vector_default};
use crate::scene::{Material, RenderPass};
use crate::shader_db::{ParamKind, Program, ShaderDatabase};

/// Editor of one material; `changed` names the widget that changed, `animated` the
/// parameters a material track of the open animation sets (`CustomVector3`, ...).
pub(super) fn editor(
    ui: &mut egui::Ui,
    m: &mut Material,
    folder_textures: &[super::states::FolderTexture],
    animated: &[String],
    changed: &mut Changed,
) {
    let program = ShaderDatabase::get().program(&m.shader.program).cloned();
    shader_row(ui, m, program.is_some(), changed);
    pass_row(ui, m, changed);
    fit_buttons(ui, m, program.as_ref(), changed);
    // Without a program entry every parameter counts as read (nothing is greyed or hidden).
    let reads = |kind: ParamKind, i: usize| -> Option<u8> {
        match &program {
            Some(p) => p.reads(kind, i),
            None => Some(0b1111),
        }
    };
    egui::CollapsingHeader::new("CustomVector")
        .id_salt("vectors")
        .default_open(true)
        .show(ui, |ui| {
            for i in 0..m.vectors.len() {
                let mask = reads(ParamKind::Vector, i);
                if m.vectors[i].is_none() && mask.is_none() {
                    continue;
                }
                vector_row(ui, m, i, mask, animated, changed);
            }
        });
    egui::CollapsingHeader::new("CustomFloat")
        .id_salt("floats")
        .default_open(true)
        .show(ui, |ui| {
            for i in 0..m.floats.len() {
                let used = reads(ParamKind::Float, i).is_some();
                if m.floats[i].is_some() || used {
                    float_row(ui, m, i, used, animated, changed);
                }
            }
        });
    egui::CollapsingHeader::new("CustomBoolean")
        .id_salt("booleans")
        .default_open(true)
        .show(ui, |ui| {
            for i in 0..m.booleans.len() {
                let used = reads(ParamKind::Boolean, i).is_some();
                if m.booleans[i].is_some() || used {
                    boolean_row(ui, m, i, used, animated, changed);
                }
            }
        });
    super::states::textures_ui(ui, m, &reads, folder_textures, changed);
    super::states::blend_ui(ui, m, changed);
    super::states::raster_ui(ui, m, changed);
}

/// The shader label, editable, flagged when the program table does not know it.
fn shader_row(ui: &mut egui::Ui, m: &mut Material, known: bool, changed: &mut Changed) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Shader");
        let mut program_name = m.shader.program.clone();
        let r = ui
            .add(
                egui::TextEdit::singleline(&mut program_name)
                    .desired_width((ui.available_width() - 8.0).clamp(120.0, 220.0)),
            )
            .accessible_name("Shader label");
        if r.changed() {
            m.shader.program = program_name;
            changed.0 = Some("shader".into());
        }
        if !known {
            ui.colored_label(egui::Color32::RED, "not in the program table")
                .on_hover_text("Drawn with the red checkerboard, as the game does.");
        }
    });
}

fn pass_row(ui: &mut egui::Ui, m: &mut Material, changed: &mut Changed) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Render pass");
        let mut pass = m.shader.render_pass();
        egui::ComboBox::from_id_salt("pass")
            .selected_text(pass.tag())
            .show_ui(ui, |ui| {
                for p in RenderPass::ALL {
                    ui.selectable_value(&mut pass, p, p.tag());
                }
            })
            .response
            .accessible_name("Render pass");
        if pass != m.shader.render_pass() {
            m.shader.pass = Some(pass);
            changed.0 = Some("pass".into());
        }
    });
}

/// "Add missing required" and "Remove unused", from the program's parameter list.
fn fit_buttons(
    ui: &mut egui::Ui,
    m: &mut Material,
    program: Option<&Program>,
    changed: &mut Changed,
) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Add missing required")
            .on_hover_text("Adds every parameter the program reads with its no-effect default")
            .clicked()
        {
            add_missing(m, program);
            changed.0 = Some("add missing".into());
        }
        if ui
            .button("Remove unused")
            .on_hover_text("Removes the parameters the program never reads")
            .clicked()
        {
            remove_unused(m, program);
            changed.0 = Some("remove unused".into());
        }
    });
}

/// "(animated)" after a parameter a material track sets.
fn animated_marker(ui: &mut egui::Ui, animated: &[String], name: &str) {
    if animated.iter().any(|a| a == name) {
        ui.colored_label(egui::Color32::from_rgb(120, 170, 255), "(animated)")
            .on_hover_text(
                "A material track of the open animation sets this parameter every frame: an \
                 edit shows until the next frame overwrites it.",
            );
    }
}

fn float_row(
    ui: &mut egui::Ui,
    m: &mut Material,
    i: usize,
    used: bool,
    animated: &[String],
    changed: &mut Changed,
) {
    let name = format!("CustomFloat{i}");
    ui.horizontal_wrapped(|ui| {
        doc_label(ui, &name, param_docs::float(i), used);
        animated_marker(ui, animated, &name);
        match &mut m.floats[i] {
            Some(f) => {
                let r = ui
                    .add(egui::DragValue::new(f).speed(0.01))
                    .accessible_name(name.clone());
                changed.mark(&r, || name.clone());
                if ui.small_button("remove").clicked() {
                    m.floats[i] = None;
                    changed.0 = Some(name.clone());
                }
            }
            None => {
                ui.weak("missing (reads 0)");
                if ui.small_button("add").clicked() {
                    m.floats[i] = Some(float_default(i));
                    changed.0 = Some(name.clone());
                }
            }
        }
    });
}

fn boolean_row(
    ui: &mut egui::Ui,
    m: &mut Material,
    i: usize,
    used: bool,
    animated: &[String],
    changed: &mut Changed,
) {
    let name = format!("CustomBoolean{i}");
    ui.horizontal_wrapped(|ui| match &mut m.booleans[i] {
        Some(b) => {
            let r = ui.checkbox(b, "").accessible_name(name.clone());
            changed.mark(&r, || name.clone());
            doc_label(ui, &name, param_docs::boolean(i), used);
            animated_marker(ui, animated, &name);
            if ui.small_button("remove").clicked() {
                m.booleans[i] = None;
                changed.0 = Some(name.clone());
            }
        }
        None => {
            doc_label(ui, &name, param_docs::boolean(i), used);
            ui.weak("missing (reads false)");
            if ui.small_button("add").clicked() {
                m.booleans[i] = Some(boolean_default(i));
                changed.0 = Some(name.clone());
            }
        }
    });
}

fn vector_row(
    ui: &mut egui::Ui,
    m: &mut Material,
    i: usize,
    mask: Option<u8>,
    animated: &[String],
    changed: &mut Changed,
) {
    let name = format!("CustomVector{i}");
    let doc = param_docs::vector(i);
    ui.horizontal_wrapped(|ui| {
        doc_label(ui, &name, doc, mask.is_some());
        animated_marker(ui, animated, &name);
        match m.vectors[i] {
            None => {
                ui.weak("missing (reads 0)");
                if ui.small_button("add").clicked() {
                    m.vectors[i] = Some(vector_default(i));
                    changed.0 = Some(name.clone());
                }
            }
            Some(_) => {
                if ui.small_button("remove").clicked() {
                    m.vectors[i] = None;
                    changed.0 = Some(name.clone());
                }
            }
        }
    });
    let Some(mut value) = m.vectors[i] else {
        return;
    };
    ui.horizontal_wrapped(|ui| {
        if doc.is_some_and(|d| d.color) {
            let mut rgba = value.to_array();
            let r = ui.color_edit_button_rgba_unmultiplied(&mut rgba);
            if r.changed() {
                value = glam::Vec4::from_array(rgba);
                changed.0 = Some(format!("{name}.color"));
            }
        }
        for (c, label) in ["x", "y", "z", "w"].iter().enumerate() {
            let read = mask.is_some_and(|k| k & (1 << c) != 0);
            let mut comp = value[c];
            // The weak colour is set and restored around the widget, not in a `scope`: a
            // scope is placed before the row wraps, so a component would overflow the panel
            // instead of going to the next line.
            let text_color = ui.visuals().override_text_color;
            if !read {
                ui.visuals_mut().override_text_color = Some(ui.visuals().weak_text_color());
            }
            let r = ui
                .add(
                    egui::DragValue::new(&mut comp)
                        .speed(0.01)
                        .prefix(format!("{} ", label.to_uppercase())),
                )
                .accessible_name(format!("{name}.{label}"));
            ui.visuals_mut().override_text_color = text_color;
            let r = if read {
                r
            } else {
                r.on_hover_text("The program never reads this component.")
            };
            if r.changed() {
                value[c] = comp;
                changed.0 = Some(format!("{name}.{label}"));
            }
        }
    });
    if i == crate::scene::params::cv::CONSTANT_PRM {
        prm_converters(ui, &name, &mut value, changed);
    }
    m.vectors[i] = Some(value);
}

/// CustomVector47 (constant PRM): the guide's specular and roughness converters.
fn prm_converters(ui: &mut egui::Ui, name: &str, value: &mut glam::Vec4, changed: &mut Changed) {
    egui::CollapsingHeader::new("Converters")
        .id_salt("cv47 converters")
        .show(ui, |ui| {
            let (mut spec, mut rough) = (value.w, value.y);
            if crate::app::convert::ui(ui, Some(&mut spec), Some(&mut rough)) {
                value.w = spec;
                value.y = rough;
                changed.0 = Some(format!("{name}.convert"));
            }
        });
}
