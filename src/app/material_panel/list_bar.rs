//! The buttons under the material list: new (from a whole preset), duplicate, delete (moving
//! the meshes to another material), move up / down and sort. Each builds the next
//! [`Layout`] ([`super::list_ops`]); the viewer applies it as one undo step.
use super::list_ops;
use super::presets::{self, Preset};
use super::MaterialPanel;
use crate::app::document::{Document, Layout};

/// What the bar asks for: the next layout and the material to select in it.
pub struct LayoutEdit {
    pub layout: Layout,
    pub select: Option<usize>,
}

/// The label a material made from preset `name` starts with (`PRM opaque` → `prm_opaque`).
fn label_from(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    let s = s.trim_matches('_').to_string();
    if s.is_empty() {
        "new_material".into()
    } else {
        s
    }
}

pub fn ui(ui: &mut egui::Ui, doc: &Document, panel: &mut MaterialPanel) -> Option<LayoutEdit> {
    let blocked = doc.rename_blocked();
    // Drawn every frame: nothing is cloned until a button is clicked.
    let whole: Vec<&Preset> = presets::builtin()
        .iter()
        .chain(panel.user_presets.iter().flatten())
        .filter(|p| p.whole)
        .collect();
    let selected = panel.selected.filter(|&i| i < doc.scene.materials.len());
    let layout = || doc.layout();
    let mut edit = None;
    ui.add_enabled_ui(blocked.is_none(), |ui| {
        ui.horizontal_wrapped(|ui| {
            let chosen = panel.new_preset.min(whole.len().saturating_sub(1));
            egui::ComboBox::from_id_salt("new material preset")
                .selected_text(whole.get(chosen).map_or("", |p| p.name.as_str()))
                .width(130.0)
                .show_ui(ui, |ui| {
                    for (i, p) in whole.iter().enumerate() {
                        ui.selectable_value(&mut panel.new_preset, i, &p.name);
                    }
                })
                .response
                .accessible_name("New material preset");
            if ui
                .button("New")
                .on_hover_text("Add a material made from the preset beside, after the selected one")
                .clicked()
            {
                if let Some(p) = whole.get(chosen) {
                    let mut m = p.material.clone();
                    m.label = label_from(&p.name);
                    let at = selected.map_or(doc.scene.materials.len(), |i| i + 1);
                    let (layout, i) = list_ops::insert(&layout(), m, at);
                    edit = Some(LayoutEdit {
                        layout,
                        select: Some(i),
                    });
                }
            }
            // Buttons enabled one by one: a scope inside a wrapping row would be laid out
            // before the row wraps (and squeezed into what is left of the line).
            let one = selected.is_some();
            if ui
                .add_enabled(one, egui::Button::new("Duplicate"))
                .on_hover_text("A copy of the selected material, used by no mesh yet")
                .clicked()
            {
                if let Some((layout, i)) = selected.and_then(|s| list_ops::duplicate(&layout(), s))
                {
                    edit = Some(LayoutEdit {
                        layout,
                        select: Some(i),
                    });
                }
            }
            for (name, tip, up) in [
                ("Up", "Move the selected material up", true),
                ("Down", "Move the selected material down", false),
            ] {
                if ui
                    .add_enabled(one, egui::Button::new(name))
                    .on_hover_text(tip)
                    .clicked()
                {
                    edit = selected
                        .and_then(|s| {
                            if up { s.checked_sub(1) } else { Some(s + 1) }.map(|to| (s, to))
                        })
                        .and_then(|(s, to)| list_ops::move_to(&layout(), s, to))
                        .map(|(layout, i)| LayoutEdit {
                            layout,
                            select: Some(i),
                        });
                }
            }
            if ui
                .button("Sort")
                .on_hover_text("Sort the materials by label")
                .clicked()
            {
                let sorted = list_ops::sort_by_label(&layout());
                let select = selected
                    .and_then(|s| doc.scene.materials.get(s))
                    .and_then(|m| sorted.materials.iter().position(|o| o.label == m.label));
                edit = Some(LayoutEdit {
                    layout: sorted,
                    select,
                });
            }
        });
        if let Some(s) = selected {
            if let Some(e) = delete_row(ui, doc, s, &mut panel.delete_target) {
                edit = Some(e);
            }
        }
    })
    .response
    .on_disabled_hover_text(format!(
        "The material list cannot change here: {}.",
        blocked.unwrap_or("")
    ));
    edit
}

/// Delete, with the material the deleted one's meshes move to when meshes use it.
fn delete_row(
    ui: &mut egui::Ui,
    doc: &Document,
    selected: usize,
    target: &mut Option<usize>,
) -> Option<LayoutEdit> {
    let materials = &doc.scene.materials;
    let users = doc.meshes_of(selected).len();
    if target.is_some_and(|t| t == selected || t >= materials.len()) {
        *target = None;
    }
    let mut edit = None;
    ui.horizontal_wrapped(|ui| {
        let refused = (users > 0 && target.is_none())
            .then_some(list_ops::DeleteRefused::MeshesNeedAMaterial(users));
        let r = ui.add_enabled(refused.is_none(), egui::Button::new("Delete"));
        let r = match &refused {
            Some(why) => r.on_disabled_hover_text(format!("Not deleted: {why}.")),
            None => r.on_hover_text("Delete the selected material (undo brings it back)"),
        };
        if r.clicked() {
            if let Ok((layout, _)) = list_ops::delete(&doc.layout(), selected, *target) {
                edit = Some(LayoutEdit {
                    select: selected
                        .checked_sub(1)
                        .or(Some(0))
                        .filter(|_| !layout.materials.is_empty()),
                    layout,
                });
                *target = None;
            }
        }
        if users > 0 {
            ui.label(format!(
                "its {users} mesh{} go{} to",
                if users == 1 { "" } else { "es" },
                if users == 1 { "es" } else { "" }
            ));
            let text = target
                .and_then(|t| materials.get(t))
                .map_or("(pick)", |m| m.label.as_str());
            egui::ComboBox::from_id_salt("delete meshes to")
                .selected_text(text)
                .width(120.0)
                .show_ui(ui, |ui| {
                    for (i, m) in materials.iter().enumerate() {
                        if i != selected {
                            ui.selectable_value(target, Some(i), &m.label);
                        }
                    }
                })
                .response
                .accessible_name("Move its meshes to");
        }
    });
    edit
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_new_materials_label_comes_from_the_preset_name() {
        assert_eq!(super::label_from("PRM opaque"), "prm_opaque");
        assert_eq!(super::label_from("Skin (fake SSS)"), "skin__fake_sss");
        assert_eq!(super::label_from("  "), "new_material");
    }
}
