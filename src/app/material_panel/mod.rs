//! The material panel: the material list (filter, meshes per material, hover highlights the
//! meshes in the viewport) and the editor of the selected material. Every widget edits a copy;
//! the difference goes through `Viewer::edit_material`, which writes only what changed.
//!
//! Here: the list, presets and the label; `params` the shader, pass and Custom* rows; `states`
//! textures, samplers, BlendState0 and RasterizerState0; `fit` the add-missing / remove-unused
//! rules.
use super::presets::{self, Preset};
use super::state::Viewer;
use crate::render::Renderer;
use crate::scene::Material;

mod doc_label;
mod fit;
mod list_bar;
pub mod list_ops;
mod params;
mod shader_tools;
mod states;

pub use fit::{add_missing, remove_unused};
pub use shader_tools::{apply_program, ShaderFinder};

#[derive(Default)]
pub struct MaterialPanel {
    pub filter: String,
    pub selected: Option<usize>,
    /// The material under the pointer in the list; its meshes are tinted in the viewport.
    pub hovered: Option<usize>,
    pub preset_name: String,
    pub user_presets: Option<Vec<Preset>>,
    /// The material label being typed while it is not a valid label (empty or another
    /// material's): material index, text, why. A valid one is applied at once.
    pub label_draft: Option<(usize, String, &'static str)>,
    /// Where user presets are kept: `None` is `~/.config/smush_viewer/presets.json`
    /// ([`presets::user_file`]); tests point it elsewhere.
    pub presets_path: Option<std::path::PathBuf>,
    /// The whole preset "New" starts a material from (index among the whole presets).
    pub new_preset: usize,
    /// Where a deleted material's meshes go (index in the list before the delete).
    pub delete_target: Option<usize>,
    pub finder: ShaderFinder,
    pub thumbnails: Thumbnails,
}

/// The texture pickers' pictures, made once a texture (per upload of a model: a reload makes
/// them again). Costly the first time a texture is shown (a small mip decoded on the CPU and
/// one egui texture), then free.
#[derive(Default)]
pub struct Thumbnails {
    made: std::collections::HashMap<(u64, String), Option<egui::TextureHandle>>,
}

impl Thumbnails {
    /// Pixels on a side.
    const SIZE: u32 = 64;

    /// The document's textures by name, with their dimension and thumbnail.
    fn folder_textures(
        &mut self,
        ctx: &egui::Context,
        doc: &super::document::Document,
    ) -> Vec<states::FolderTexture> {
        let mut names: Vec<&String> = doc.scene.textures.keys().collect();
        names.sort();
        names
            .into_iter()
            .map(|name| {
                let data = &doc.scene.textures[name];
                let handle = self
                    .made
                    .entry((doc.gpu.id, name.clone()))
                    .or_insert_with(|| {
                        let (w, h, rgba) = data.thumbnail(Self::SIZE).ok()?;
                        let image = egui::ColorImage::from_rgba_unmultiplied(
                            [w as usize, h as usize],
                            &rgba,
                        );
                        Some(ctx.load_texture(
                            format!("thumbnail {name}"),
                            image,
                            egui::TextureOptions::LINEAR,
                        ))
                    });
                states::FolderTexture {
                    name: name.clone(),
                    dimension: data.dimension,
                    thumbnail: handle.as_ref().map(|h| h.id()),
                }
            })
            .collect()
    }

    /// Forgets the pictures of uploads no open document has (a reload or a closed model).
    fn keep_only(&mut self, ids: &[u64]) {
        self.made.retain(|(id, _), _| ids.contains(id));
    }

    /// How many pictures exist (for tests).
    pub fn len(&self) -> usize {
        self.made.values().filter(|h| h.is_some()).count()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl MaterialPanel {
    fn presets_file(&self) -> Option<std::path::PathBuf> {
        self.presets_path.clone().or_else(presets::user_file)
    }

    /// Reads the user presets once; a broken file says why in the status line and counts as
    /// none.
    fn load_user_presets(&mut self, status: &mut String) {
        if self.user_presets.is_some() {
            return;
        }
        let list = self.presets_file().map(|f| {
            presets::load_user(&f).unwrap_or_else(|e| {
                *status = format!("presets: {e}");
                Vec::new()
            })
        });
        self.user_presets = Some(list.unwrap_or_default());
    }
}

/// Which widget changed (the undo coalescing key).
pub(super) struct Changed(pub(super) Option<String>);

impl Changed {
    pub(super) fn mark(&mut self, r: &egui::Response, key: impl FnOnce() -> String) {
        if r.changed() {
            self.0 = Some(key());
        }
    }
}

pub fn ui(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    v.panel.hovered = None;
    let ids: Vec<u64> = v.docs.iter().map(|d| d.gpu.id).collect();
    v.panel.thumbnails.keep_only(&ids);
    if v.docs.get(v.active).is_none() {
        ui.label("No model open (File > Open, or drop a file here).");
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label("Filter");
        ui.add(egui::TextEdit::singleline(&mut v.panel.filter).desired_width(150.0))
            .accessible_name("Filter materials");
        super::compare::toggle(v, ui, renderer);
    });
    let Some(doc) = v.docs.get(v.active) else {
        return;
    };
    if let Some(i) = material_list(ui, doc, &mut v.panel) {
        v.panel.selected = Some(i);
    }
    v.panel.load_user_presets(&mut v.status);
    if let Some(e) = list_bar::ui(ui, doc, &mut v.panel) {
        v.edit_layout(renderer, e.layout, e.select);
    }
    if let Some(d) = v.docs.get_mut(v.active) {
        if mesh_list(ui, d) {
            v.redraw = true;
        }
    }
    let Some(doc) = v.docs.get(v.active) else {
        return;
    };
    ui.separator();
    let Some(index) = v.panel.selected.filter(|&i| i < doc.scene.materials.len()) else {
        ui.weak("Select a material to edit it.");
        return;
    };
    let original = doc.scene.materials[index].clone();
    let mut m = original.clone();
    let folder_textures = v.panel.thumbnails.folder_textures(ui.ctx(), doc);
    let rename_blocked = doc.rename_blocked();
    let animated = doc
        .playback
        .as_ref()
        .map(|p| p.animated_params(index))
        .unwrap_or_default();
    let mut changed = Changed(None);
    let meshes: Vec<shader_tools::MeshAttributes> = doc
        .meshes_of(index)
        .into_iter()
        .filter_map(|k| doc.scene.meshes.get(k))
        .map(shader_tools::MeshAttributes::of)
        .collect();
    let typed = egui::ScrollArea::vertical()
        .id_salt("material editor")
        .show(ui, |ui| {
            presets_ui(v, ui, &mut m, &mut changed);
            let typed = label_row(ui, &m, index, rename_blocked, &mut v.panel.label_draft);
            ui.horizontal_wrapped(|ui| {
                if ui
                    .button("Shader Finder")
                    .on_hover_text("Search the game's programs by parameters, attributes and flags")
                    .clicked()
                {
                    v.panel.finder.open = true;
                }
            });
            let program = crate::shader_db::ShaderDatabase::get().program(&m.shader.program);
            shader_tools::info(ui, program, &meshes);
            params::editor(ui, &mut m, &folder_textures, &animated, &mut changed);
            typed
        })
        .inner;
    if v.panel.finder.open {
        shader_tools::finder_window(ui.ctx(), &mut v.panel.finder, &mut m, &meshes, &mut changed);
    }
    if let Some(text) = typed {
        apply_typed_label(v, index, text, &mut m, &mut changed);
    }
    if m != original {
        let key = changed.0.unwrap_or_else(|| "edit".into());
        v.edit_material(renderer, index, m, &format!("{index}:{key}"));
    }
}

/// Every drawn mesh with a checkbox that shows or hides it (collapsed at first). Expression and
/// variant meshes start unchecked (the rest rule, `anim::visibility`); a mesh a visibility track
/// of the open animation drives says so, since the track sets it every frame. True when a
/// checkbox changed.
fn mesh_list(ui: &mut egui::Ui, d: &mut super::document::Document) -> bool {
    let mut changed = false;
    let bound = d.playback.as_ref().map(|p| &p.bound);
    let shown = d.gpu.meshes.iter().filter(|m| m.visible).count();
    egui::CollapsingHeader::new(format!("Meshes ({shown} of {} shown)", d.gpu.meshes.len()))
        .id_salt("meshes")
        .show(ui, |ui| {
            egui::ScrollArea::vertical()
                .id_salt("mesh list")
                .max_height(160.0)
                .show(ui, |ui| {
                    for (i, m) in d.gpu.meshes.iter_mut().enumerate() {
                        let mut on = m.visible;
                        let label = if bound.is_some_and(|b| b.drives_visibility(i)) {
                            format!("{} (animated)", m.name)
                        } else {
                            m.name.clone()
                        };
                        if ui.checkbox(&mut on, label).changed() {
                            m.visible = on;
                            m.rest_visible = on;
                            changed = true;
                        }
                    }
                });
        });
    if changed {
        // What casts a shadow changed.
        d.gpu.pose_generation += 1;
    }
    changed
}

/// The filtered material list with mesh counts; hovering one marks it for the viewport tint.
/// Returns the material clicked.
fn material_list(
    ui: &mut egui::Ui,
    doc: &super::document::Document,
    panel: &mut MaterialPanel,
) -> Option<usize> {
    let filter = panel.filter.to_lowercase();
    let mut clicked = None;
    egui::ScrollArea::vertical()
        .id_salt("material list")
        // The height there is while nothing is selected (below it, the buttons and the mesh
        // list); with the editor below, two fifths of it, so a model with many materials
        // still shows many rows.
        .max_height(if panel.selected.is_some() {
            (ui.available_height() * 0.4).max(160.0)
        } else {
            (ui.available_height() - 90.0).max(160.0)
        })
        .show(ui, |ui| {
            for (i, m) in doc.scene.materials.iter().enumerate() {
                if !filter.is_empty() && !m.label.to_lowercase().contains(&filter) {
                    continue;
                }
                let meshes = doc.meshes_of(i);
                let findings = doc.material_findings(i);
                let text = format!(
                    "{}{}{}  ({} mesh{})",
                    if findings.is_empty() { "" } else { "(!) " },
                    m.label,
                    if doc.material_modified(i) { " *" } else { "" },
                    meshes.len(),
                    if meshes.len() == 1 { "" } else { "es" }
                );
                let r = ui.selectable_label(panel.selected == Some(i), text);
                if r.hovered() {
                    panel.hovered = Some(i);
                }
                let names: Vec<&str> = meshes
                    .iter()
                    .map(|&k| doc.scene.meshes[k].name.as_str())
                    .collect();
                let mut tip = if names.is_empty() {
                    "used by no mesh".to_string()
                } else {
                    names.join("\n")
                };
                for f in &findings {
                    tip.push_str(&format!("\n(!) [{}] {}", f.rule, f.message));
                }
                let r = r.on_hover_text(tip);
                if r.clicked() {
                    clicked = Some(i);
                }
            }
        });
    clicked
}

/// A label typed in the editor: applied when valid, else kept as a draft with the reason.
fn apply_typed_label(
    v: &mut Viewer,
    index: usize,
    text: String,
    m: &mut Material,
    changed: &mut Changed,
) {
    let Some(doc) = v.docs.get(v.active) else {
        return;
    };
    match label_problem(&doc.scene.materials, index, &text) {
        Some(why) => v.panel.label_draft = Some((index, text, why)),
        None => {
            v.panel.label_draft = None;
            if text != m.label {
                m.label = text;
                changed.0 = Some("label".into());
            }
        }
    }
}

fn presets_ui(v: &mut Viewer, ui: &mut egui::Ui, m: &mut Material, changed: &mut Changed) {
    egui::CollapsingHeader::new("Presets")
        .id_salt("presets")
        .show(ui, |ui| {
            let user = v.panel.user_presets.clone().unwrap_or_default();
            ui.horizontal_wrapped(|ui| {
                for p in presets::builtin() {
                    preset_button(ui, p, m, changed);
                }
            });
            let mut delete = None;
            if !user.is_empty() {
                ui.label("Yours");
                ui.horizontal_wrapped(|ui| {
                    for (i, p) in user.iter().enumerate() {
                        preset_button(ui, p, m, changed);
                        if ui
                            .small_button("x")
                            .on_hover_text(format!("Delete the preset {}", p.name))
                            .clicked()
                        {
                            delete = Some(i);
                        }
                    }
                });
            }
            ui.horizontal_wrapped(|ui| {
                ui.add(egui::TextEdit::singleline(&mut v.panel.preset_name).desired_width(140.0))
                    .accessible_name("Preset name");
                if ui
                    .button("Save current as preset")
                    .on_hover_text("The whole material, shader included; a preset of that name is replaced")
                    .clicked()
                    && !v.panel.preset_name.trim().is_empty()
                {
                    let mut list = user.clone();
                    list.retain(|p| p.name != v.panel.preset_name);
                    list.push(Preset::from_material(&v.panel.preset_name, m));
                    store_user_presets(v, list);
                }
            });
            ui.horizontal_wrapped(|ui| {
                if ui
                    .button("Import presets")
                    .on_hover_text("Read an ssbh_data_json material file (SSBH Editor's presets.json is one); each material becomes a preset")
                    .clicked()
                {
                    import_presets(v, user.clone());
                }
                if ui
                    .button("Export presets")
                    .on_hover_text("Write your presets as an ssbh_data_json material file, which SSBH Editor reads as presets")
                    .clicked()
                {
                    export_presets(v, &user);
                }
            });
            if let Some(i) = delete {
                let mut list = user;
                list.remove(i);
                store_user_presets(v, list);
            }
        });
}

fn preset_button(ui: &mut egui::Ui, p: &Preset, m: &mut Material, changed: &mut Changed) {
    let tip = if p.whole {
        format!(
            "Apply: shader {} and its parameters; keeps the label and the material's own textures",
            p.material.shader.to_label()
        )
    } else {
        "Apply: sets only the parameters the preset lists".to_string()
    };
    if ui.button(&p.name).on_hover_text(tip).clicked() {
        p.apply(m);
        changed.0 = Some(format!("preset {}", p.name));
    }
}

/// Saves the user presets (or keeps them for the session when there is no config folder).
fn store_user_presets(v: &mut Viewer, list: Vec<Preset>) {
    match v.panel.presets_file() {
        Some(f) => match presets::save_user(&f, &list) {
            Ok(()) => v.status = format!("presets saved to {}", f.display()),
            Err(e) => v.status = format!("error: {e}"),
        },
        None => v.status = "no config folder (HOME unset); presets kept for this session".into(),
    }
    v.panel.user_presets = Some(list);
}

/// Adds the presets of a file the user picks; one of the same name is replaced.
fn import_presets(v: &mut Viewer, mut list: Vec<Preset>) {
    let Some(path) = v.dialogs.open_file("material presets", &["json"]) else {
        return;
    };
    match presets::import(&path) {
        Ok(new) => {
            let n = new.len();
            list.retain(|p| !new.iter().any(|q| q.name == p.name));
            list.extend(new);
            store_user_presets(v, list);
            v.status = format!("imported {n} presets from {}", path.display());
        }
        Err(e) => v.status = format!("presets not imported: {e}"),
    }
}

fn export_presets(v: &mut Viewer, list: &[Preset]) {
    if list.is_empty() {
        v.status = "no presets of yours to export (save one first)".into();
        return;
    }
    let Some(path) = v
        .dialogs
        .save_file("material presets", "json", "presets.json")
    else {
        return;
    };
    v.status = match presets::export(&path, list) {
        Ok(()) => format!("exported {} presets to {}", list.len(), path.display()),
        Err(e) => format!("presets not exported: {e}"),
    };
}

/// The material label: edited in place for a model folder (the meshes follow the new label, and
/// saving writes `model.numdlb` too); read-only, with `blocked` as the reason, elsewhere.
/// Returns the text when the user changed it; the caller checks it ([`label_problem`]) and keeps
/// a refused one as the draft, shown here with its reason.
fn label_row(
    ui: &mut egui::Ui,
    m: &Material,
    index: usize,
    blocked: Option<&'static str>,
    draft: &mut Option<(usize, String, &'static str)>,
) -> Option<String> {
    if draft.as_ref().is_some_and(|(i, ..)| *i != index) {
        *draft = None;
    }
    let typed = ui
        .horizontal(|ui| {
            ui.label("Material");
            if let Some(why) = blocked {
                ui.strong(&m.label)
                    .on_hover_text(format!("Read-only: {why}."));
                return None;
            }
            let mut text = match draft {
                Some((_, t, _)) => t.clone(),
                None => m.label.clone(),
            };
            ui.add(
                egui::TextEdit::singleline(&mut text)
                    .desired_width((ui.available_width() - 8.0).clamp(80.0, 220.0)),
            )
            .accessible_name("Material label")
            .on_hover_text("The material's label; the meshes using it follow a rename.")
            .changed()
            .then_some(text)
        })
        .inner;
    // On its own line, so the panel does not widen (and squeeze the viewport) while typing.
    if let Some((_, _, why)) = draft {
        ui.colored_label(egui::Color32::RED, format!("Not applied: {why}."));
    }
    typed
}

/// Why `text` cannot be material `index`'s label: meshes find their material by label, so it
/// must be non-empty and unique in the model.
fn label_problem(materials: &[Material], index: usize, text: &str) -> Option<&'static str> {
    if text.trim().is_empty() {
        Some("a label cannot be empty")
    } else if materials
        .iter()
        .enumerate()
        .any(|(i, o)| i != index && o.label == text)
    {
        Some("another material has this label")
    } else {
        None
    }
}
