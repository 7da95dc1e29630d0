//! The shader info block (what the material's program needs and does) and the Shader Finder
//! window (search the program table, apply a program keeping what still applies).
use super::fit::{add_missing, remove_unused};
use super::Changed;
use crate::scene::{Material, Mesh, RenderPass};
use crate::shader_db::query::{Flag, Query};
use crate::shader_db::Program;
use crate::shader_db::ShaderDatabase;

/// The Shader Finder's state (kept while the window is closed).
#[derive(Default)]
pub struct ShaderFinder {
    pub open: bool,
    /// Name part and parameter words (`CustomVector11 Texture5`).
    pub text: String,
    /// Per [`Flag::ALL`]: required on, off, or either (`None`).
    pub flags: [Option<bool>; 6],
    /// Only programs whose vertex attributes every mesh of the material has.
    pub fits_meshes: bool,
    /// The last search and its result (the window is drawn every frame; the table is
    /// searched again only when the search changes).
    found: Option<(FinderKey, Vec<&'static Program>)>,
}

#[derive(Clone, PartialEq)]
struct FinderKey {
    text: String,
    flags: [Option<bool>; 6],
    fits_meshes: bool,
    meshes: Vec<Vec<Option<bool>>>,
}

/// Which of the table's attribute names a mesh has ([`Mesh::has_attribute`]): a few bytes
/// a mesh, so the panel need not hold the meshes while it edits.
pub(super) struct MeshAttributes {
    name: String,
    /// Per [`ShaderDatabase::attribute_names`].
    has: Vec<Option<bool>>,
}

impl MeshAttributes {
    pub(super) fn of(m: &Mesh) -> Self {
        MeshAttributes {
            name: m.name.clone(),
            has: ShaderDatabase::get()
                .attribute_names()
                .iter()
                .map(|a| m.has_attribute(a))
                .collect(),
        }
    }

    fn has(&self, attribute: &str) -> Option<bool> {
        let names = ShaderDatabase::get().attribute_names();
        let i = names.iter().position(|n| n == attribute)?;
        self.has.get(i).copied().flatten()
    }
}

/// Required attributes with the material's meshes that lack them; complexity and flags.
pub(super) fn info(ui: &mut egui::Ui, program: Option<&Program>, meshes: &[MeshAttributes]) {
    egui::CollapsingHeader::new("Shader info")
        .id_salt("shader info")
        .show(ui, |ui| {
            let Some(p) = program else {
                ui.weak("The program table does not know this shader.");
                return;
            };
            ui.label(format!("Complexity {:.3} (the table's cost estimate)", p.complexity));
            let on: Vec<&str> = Flag::ALL
                .iter()
                .filter(|f| f.of(p))
                .map(|f| f.name())
                .collect();
            ui.label(format!(
                "Flags: {}",
                if on.is_empty() {
                    "none".to_string()
                } else {
                    on.join(", ")
                }
            ));
            if p.unlit() {
                ui.label("No light input: drawn unlit, as the game shows it.");
            }
            ui.label("Vertex attributes it needs:");
            for (a, _) in &p.attributes {
                let lacking: Vec<&str> = meshes
                    .iter()
                    .filter(|m| m.has(a) == Some(false))
                    .map(|m| m.name.as_str())
                    .collect();
                let unknown = meshes.iter().any(|m| m.has(a).is_none());
                if !lacking.is_empty() {
                    ui.colored_label(
                        egui::Color32::RED,
                        format!("{a}: missing in {}", lacking.join(", ")),
                    )
                    .on_hover_text("The game draws such a mesh wrong or not at all: export the attribute, or pick a program that does not need it.");
                } else if unknown {
                    ui.label(format!("{a} (not checked: made by the game or not read here)"));
                } else {
                    ui.label(format!("{a}: present"));
                }
            }
        });
}

/// The window: filters, the matching programs, and Apply on the one clicked.
pub(super) fn finder_window(
    ctx: &egui::Context,
    finder: &mut ShaderFinder,
    m: &mut Material,
    meshes: &[MeshAttributes],
    changed: &mut Changed,
) {
    let mut open = finder.open;
    egui::Window::new("Shader Finder")
        .open(&mut open)
        .default_width(360.0)
        .show(ctx, |ui| {
            ui.horizontal(|ui| {
                ui.label("Search");
                ui.text_edit_singleline(&mut finder.text)
                    .accessible_name("Shader search")
                    .on_hover_text(
                        "A part of the program name, the parameters it must read \
                         (CustomVector11, Texture5, CustomFloat8, CustomBoolean1 or V11, T5, F8, B1) \
                         and the vertex attributes it must use (colorSet5, uvSet, bake1)",
                    );
            });
            ui.horizontal_wrapped(|ui| {
                for (i, f) in Flag::ALL.iter().enumerate() {
                    let text = match finder.flags[i] {
                        None => format!("{}: any", f.name()),
                        Some(true) => format!("{}: yes", f.name()),
                        Some(false) => format!("{}: no", f.name()),
                    };
                    if ui
                        .button(text)
                        .on_hover_text("Click: any → yes → no")
                        .clicked()
                    {
                        finder.flags[i] = match finder.flags[i] {
                            None => Some(true),
                            Some(true) => Some(false),
                            Some(false) => None,
                        };
                    }
                }
            });
            ui.checkbox(
                &mut finder.fits_meshes,
                "Only programs the meshes have the attributes for",
            );
            let key = FinderKey {
                text: finder.text.clone(),
                flags: finder.flags,
                fits_meshes: finder.fits_meshes,
                meshes: meshes.iter().map(|m| m.has.clone()).collect(),
            };
            if finder.found.as_ref().is_none_or(|(k, _)| *k != key) {
                let found = query_of(finder, meshes).run();
                finder.found = Some((key, found));
            }
            let found: &[&Program] = finder.found.as_ref().map_or(&[], |(_, f)| f.as_slice());
            ui.label(format!("{} programs", found.len()));
            let mut apply = None;
            egui::ScrollArea::vertical()
                .id_salt("finder results")
                .max_height(260.0)
                .show(ui, |ui| {
                    // The simplest first; a long list is cut (the search narrows it).
                    for p in found.iter().take(200) {
                        let current = p.name == m.shader.program;
                        let r = ui
                            .selectable_label(current, format!("{}  ({:.2})", p.name, p.complexity))
                            .on_hover_text(summary(p));
                        if r.clicked() && !current {
                            apply = Some(*p);
                        }
                    }
                });
            if let Some(p) = apply {
                // The table has no per-pass data: the material keeps its pass.
                apply_program(m, p, None);
                changed.0 = Some("shader finder".into());
            }
        });
    finder.open = open;
}

fn query_of(finder: &ShaderFinder, meshes: &[MeshAttributes]) -> Query {
    let mut q = Query::default();
    q.set_text(&finder.text);
    q.flags = Flag::ALL
        .iter()
        .zip(finder.flags)
        .filter_map(|(f, on)| on.map(|on| (*f, on)))
        .collect();
    if finder.fits_meshes && !meshes.is_empty() {
        // The attributes every mesh has (or that cannot be checked, which count as present).
        let names = ShaderDatabase::get()
            .attribute_names()
            .iter()
            .filter(|a| meshes.iter().all(|m| m.has(a) != Some(false)))
            .cloned()
            .collect();
        q.attributes = Some(names);
    }
    q
}

fn summary(p: &Program) -> String {
    let attrs: Vec<&str> = p.attributes.iter().map(|(a, _)| a.as_str()).collect();
    format!(
        "Attributes: {}\nReads {} parameters",
        attrs.join(", "),
        p.params.len()
    )
}

/// Switches `m` to program `p` (and `pass`, else its own): the parameters `p` never reads go,
/// those it reads and `m` lacks come with no-effect defaults, the rest keep their values.
pub fn apply_program(m: &mut Material, p: &Program, pass: Option<RenderPass>) {
    m.shader.program = p.name.clone();
    if let Some(pass) = pass {
        m.shader.pass = Some(pass);
    }
    remove_unused(m, Some(p));
    add_missing(m, Some(p));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::ShaderLabel;

    #[test]
    fn applying_a_program_keeps_what_still_applies_and_adds_what_it_needs() {
        let mut m = Material::new(
            "a",
            ShaderLabel::new("SFX_PBS_0100000008008269", RenderPass::Opaque),
        )
        .with_vector(13, glam::Vec4::new(0.5, 0.4, 0.3, 1.0))
        .with_float(8, 0.25);
        let skin = ShaderDatabase::get()
            .program("SFX_PBS_010000000800826b")
            .unwrap();
        apply_program(&mut m, skin, Some(RenderPass::Sort));
        assert_eq!(m.shader.to_label(), "SFX_PBS_010000000800826b_sort");
        assert_eq!(m.vectors[13], Some(glam::Vec4::new(0.5, 0.4, 0.3, 1.0)));
        assert_eq!(m.floats[8], Some(0.25));
        assert!(m.vectors[30].is_some() && m.vectors[11].is_some());
        for i in 0..m.vectors.len() {
            assert_eq!(
                skin.reads_vector(i),
                m.vectors[i].is_some(),
                "CustomVector{i}"
            );
        }
    }
}
