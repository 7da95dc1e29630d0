//! The material panel: the material list (filter, meshes per material, hover highlights the
//! meshes in the viewport) and the editor of the selected material. Every widget edits a copy;
//! the difference goes through `Viewer::edit_material`, which writes only what changed.
use super::presets::{self, Preset};
use super::state::Viewer;
use crate::render::Renderer;
use crate::scene::material::{
    blend_presets, BlendFactor, CullMode, FillMode, MagFilter, MinFilter, WrapMode,
};
use crate::scene::param_docs::{self, ParamDoc};
use crate::scene::params::{boolean_default, float_default, vector_default, TEXTURE_COUNT};
use crate::scene::{Material, RenderPass};
use crate::shader_db::{ParamKind, Program, ShaderDatabase};

#[derive(Default)]
pub struct MaterialPanel {
    pub filter: String,
    pub selected: Option<usize>,
    /// The material under the pointer in the list; its meshes are outlined in the viewport.
    pub hovered: Option<usize>,
    pub preset_name: String,
    pub user_presets: Option<Vec<Preset>>,
}

/// Which widget changed (the undo coalescing key).
struct Changed(Option<String>);

impl Changed {
    fn mark(&mut self, r: &egui::Response, key: impl FnOnce() -> String) {
        if r.changed() {
            self.0 = Some(key());
        }
    }
}

pub fn ui(v: &mut Viewer, ui: &mut egui::Ui, renderer: &mut Renderer) {
    v.panel.hovered = None;
    let Some(doc) = v.docs.get(v.active) else {
        ui.label("No model open (File > Open, or drop a file here).");
        return;
    };
    ui.horizontal(|ui| {
        ui.label("Filter");
        ui.text_edit_singleline(&mut v.panel.filter)
            .accessible_name("Filter materials");
    });
    let filter = v.panel.filter.to_lowercase();
    let mut clicked = None;
    egui::ScrollArea::vertical()
        .id_salt("material list")
        .max_height(180.0)
        .show(ui, |ui| {
            for (i, m) in doc.scene.materials.iter().enumerate() {
                if !filter.is_empty() && !m.label.to_lowercase().contains(&filter) {
                    continue;
                }
                let meshes = doc.meshes_of(i);
                let text = format!(
                    "{}{}  ({} mesh{})",
                    m.label,
                    if doc.material_modified(i) { " *" } else { "" },
                    meshes.len(),
                    if meshes.len() == 1 { "" } else { "es" }
                );
                let r = ui.selectable_label(v.panel.selected == Some(i), text);
                if r.hovered() {
                    v.panel.hovered = Some(i);
                }
                let names: Vec<&str> = meshes
                    .iter()
                    .map(|&k| doc.scene.meshes[k].name.as_str())
                    .collect();
                let r = r.on_hover_text(if names.is_empty() {
                    "used by no mesh".to_string()
                } else {
                    names.join("\n")
                });
                if r.clicked() {
                    clicked = Some(i);
                }
            }
        });
    if let Some(i) = clicked {
        v.panel.selected = Some(i);
    }
    ui.separator();
    let Some(index) = v.panel.selected.filter(|&i| i < doc.scene.materials.len()) else {
        ui.weak("Select a material to edit it.");
        return;
    };
    let original = doc.scene.materials[index].clone();
    let mut m = original.clone();
    let folder_textures: Vec<String> = {
        let mut t: Vec<String> = doc.scene.textures.keys().cloned().collect();
        t.sort();
        t
    };
    if v.panel.user_presets.is_none() {
        v.panel.user_presets = Some(
            presets::user_file()
                .map(|f| {
                    presets::load_user(&f).unwrap_or_else(|e| {
                        v.status = format!("presets: {e}");
                        Vec::new()
                    })
                })
                .unwrap_or_default(),
        );
    }
    let mut changed = Changed(None);
    egui::ScrollArea::vertical()
        .id_salt("material editor")
        .show(ui, |ui| {
            presets_ui(v, ui, &mut m, &mut changed);
            editor(ui, &mut m, &folder_textures, &mut changed);
        });
    if m != original {
        let key = changed.0.unwrap_or_else(|| "edit".into());
        v.edit_material(renderer, index, m, &format!("{index}:{key}"));
    }
}

fn presets_ui(v: &mut Viewer, ui: &mut egui::Ui, m: &mut Material, changed: &mut Changed) {
    egui::CollapsingHeader::new("Presets")
        .id_salt("presets")
        .show(ui, |ui| {
            let user = v.panel.user_presets.clone().unwrap_or_default();
            ui.horizontal_wrapped(|ui| {
                for p in presets::builtin().iter().chain(user.iter()) {
                    if ui
                        .button(&p.name)
                        .on_hover_text("Apply: sets only the parameters the preset lists")
                        .clicked()
                    {
                        p.apply(m);
                        changed.0 = Some(format!("preset {}", p.name));
                    }
                }
            });
            ui.horizontal(|ui| {
                ui.text_edit_singleline(&mut v.panel.preset_name)
                    .accessible_name("Preset name");
                if ui.button("Save current as preset").clicked() && !v.panel.preset_name.is_empty()
                {
                    let mut list = user;
                    list.retain(|p| p.name != v.panel.preset_name);
                    list.push(Preset::from_material(&v.panel.preset_name, m));
                    match presets::user_file() {
                        Some(f) => match presets::save_user(&f, &list) {
                            Ok(()) => v.status = format!("preset saved to {}", f.display()),
                            Err(e) => v.status = format!("error: {e}"),
                        },
                        None => {
                            v.status =
                                "no config folder (HOME unset); preset kept for this session".into()
                        }
                    }
                    v.panel.user_presets = Some(list);
                }
            });
        });
}

fn doc_label(ui: &mut egui::Ui, game: &str, doc: Option<ParamDoc>, used: bool) -> egui::Response {
    let text = match doc {
        Some(d) => format!("{game} · {}", d.name),
        None => game.to_string(),
    };
    let rich = if used {
        egui::RichText::new(text).strong()
    } else {
        egui::RichText::new(text).weak()
    };
    let r = ui.label(rich);
    let mut tip = doc
        .map(|d| d.tooltip.to_string())
        .unwrap_or_else(|| "No documented meaning.".into());
    if !used {
        tip.push_str("\nThe program never reads this parameter.");
    }
    r.on_hover_text(tip)
}

/// Editor of one material; `changed` names the widget that changed.
fn editor(ui: &mut egui::Ui, m: &mut Material, folder_textures: &[String], changed: &mut Changed) {
    let program = ShaderDatabase::get().program(&m.shader.program).cloned();
    ui.horizontal(|ui| {
        ui.label("Material");
        ui.strong(&m.label);
    });
    ui.horizontal(|ui| {
        ui.label("Shader");
        let mut program_name = m.shader.program.clone();
        let r = ui
            .text_edit_singleline(&mut program_name)
            .accessible_name("Shader label");
        if r.changed() {
            m.shader.program = program_name;
            changed.0 = Some("shader".into());
        }
        if program.is_none() {
            ui.colored_label(egui::Color32::RED, "not in the program table")
                .on_hover_text("Drawn with the red checkerboard, as the game does.");
        }
    });
    ui.horizontal(|ui| {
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
    ui.horizontal(|ui| {
        if ui
            .button("Add missing required")
            .on_hover_text("Adds every parameter the program reads with its no-effect default")
            .clicked()
        {
            add_missing(m, program.as_ref());
            changed.0 = Some("add missing".into());
        }
        if ui
            .button("Remove unused")
            .on_hover_text("Removes the parameters the program never reads")
            .clicked()
        {
            remove_unused(m, program.as_ref());
            changed.0 = Some("remove unused".into());
        }
    });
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
                vector_row(ui, m, i, mask, changed);
            }
        });
    egui::CollapsingHeader::new("CustomFloat")
        .id_salt("floats")
        .default_open(true)
        .show(ui, |ui| {
            for i in 0..m.floats.len() {
                let used = reads(ParamKind::Float, i).is_some();
                if m.floats[i].is_none() && !used {
                    continue;
                }
                let name = format!("CustomFloat{i}");
                ui.horizontal(|ui| {
                    doc_label(ui, &name, param_docs::float(i), used);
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
        });
    egui::CollapsingHeader::new("CustomBoolean")
        .id_salt("booleans")
        .default_open(true)
        .show(ui, |ui| {
            for i in 0..m.booleans.len() {
                let used = reads(ParamKind::Boolean, i).is_some();
                if m.booleans[i].is_none() && !used {
                    continue;
                }
                let name = format!("CustomBoolean{i}");
                ui.horizontal(|ui| match &mut m.booleans[i] {
                    Some(b) => {
                        let r = ui.checkbox(b, "").accessible_name(name.clone());
                        changed.mark(&r, || name.clone());
                        doc_label(ui, &name, param_docs::boolean(i), used);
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
        });
    egui::CollapsingHeader::new("Textures and samplers")
        .id_salt("textures")
        .show(ui, |ui| {
            for i in 0..TEXTURE_COUNT {
                let used = reads(ParamKind::Texture, i).is_some();
                if m.textures[i].is_none() && !used {
                    continue;
                }
                texture_row(ui, m, i, used, folder_textures, changed);
            }
        });
    egui::CollapsingHeader::new("BlendState0")
        .id_salt("blend")
        .show(ui, |ui| {
            ui.label(param_docs::BLEND_STATE.tooltip);
            let mut b = m.blend();
            ui.horizontal_wrapped(|ui| {
                for (name, p) in [
                    ("Opaque", blend_presets::opaque()),
                    ("Additive", blend_presets::additive()),
                    ("Premultiplied", blend_presets::premultiplied()),
                    ("Straight alpha", blend_presets::straight_alpha()),
                    ("Black", blend_presets::black()),
                ] {
                    if ui
                        .selectable_label(
                            b.source_color == p.source_color
                                && b.destination_color == p.destination_color,
                            name,
                        )
                        .clicked()
                    {
                        b.source_color = p.source_color;
                        b.destination_color = p.destination_color;
                    }
                }
            });
            factor_combo(ui, "Source colour", &mut b.source_color);
            factor_combo(ui, "Destination colour", &mut b.destination_color);
            ui.checkbox(&mut b.alpha_sample_to_coverage, "Alpha to coverage");
            if b != m.blend() {
                m.blend_state = Some(b);
                changed.0 = Some("blend".into());
            }
        });
    egui::CollapsingHeader::new("RasterizerState0")
        .id_salt("raster")
        .show(ui, |ui| {
            ui.label(param_docs::RASTERIZER_STATE.tooltip);
            let mut r = m.rasterizer();
            enum_combo(
                ui,
                "Fill",
                &mut r.fill_mode,
                &[(FillMode::Solid, "Solid"), (FillMode::Line, "Line")],
            );
            enum_combo(
                ui,
                "Cull",
                &mut r.cull_mode,
                &[
                    (CullMode::Back, "Back"),
                    (CullMode::Front, "Front"),
                    (CullMode::Disabled, "None"),
                ],
            );
            ui.horizontal(|ui| {
                ui.label("Depth bias");
                ui.add(egui::DragValue::new(&mut r.depth_bias).speed(0.001));
            });
            if r != m.rasterizer() {
                m.rasterizer_state = Some(r);
                changed.0 = Some("raster".into());
            }
        });
}

fn vector_row(
    ui: &mut egui::Ui,
    m: &mut Material,
    i: usize,
    mask: Option<u8>,
    changed: &mut Changed,
) {
    let name = format!("CustomVector{i}");
    let doc = param_docs::vector(i);
    ui.horizontal(|ui| {
        doc_label(ui, &name, doc, mask.is_some());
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
    ui.horizontal(|ui| {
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
            let r = ui
                .scope(|ui| {
                    if !read {
                        ui.visuals_mut().override_text_color = Some(ui.visuals().weak_text_color());
                    }
                    ui.add(
                        egui::DragValue::new(&mut comp)
                            .speed(0.01)
                            .prefix(format!("{} ", label.to_uppercase())),
                    )
                })
                .inner
                .accessible_name(format!("{name}.{label}"));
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
        egui::CollapsingHeader::new("Converters")
            .id_salt("cv47 converters")
            .show(ui, |ui| {
                let (mut spec, mut rough) = (value.w, value.y);
                if super::convert::ui(ui, Some(&mut spec), Some(&mut rough)) {
                    value.w = spec;
                    value.y = rough;
                    changed.0 = Some(format!("{name}.convert"));
                }
            });
    }
    m.vectors[i] = Some(value);
}

fn texture_row(
    ui: &mut egui::Ui,
    m: &mut Material,
    i: usize,
    used: bool,
    folder: &[String],
    changed: &mut Changed,
) {
    let name = format!("Texture{i}");
    ui.horizontal(|ui| {
        doc_label(ui, &name, param_docs::texture(i), used);
        let slot = crate::load::program_params::slot_from_index(i);
        let mut current = m.textures[i].clone();
        let shown = current
            .clone()
            .unwrap_or_else(|| "(missing: slot default)".into());
        egui::ComboBox::from_id_salt(("texture", i))
            .selected_text(shown)
            .width(180.0)
            .show_ui(ui, |ui| {
                for t in folder {
                    ui.selectable_value(&mut current, Some(t.clone()), t);
                }
                ui.separator();
                if let Some(s) = slot {
                    let d = s.default_texture().to_string();
                    ui.selectable_value(&mut current, Some(d.clone()), d);
                }
                for d in [
                    "/common/shader/sfxpbs/default_white",
                    "/common/shader/sfxpbs/default_black",
                    "/common/shader/sfxpbs/default_gray",
                    crate::scene::params::REPLACE_CUBEMAP,
                ] {
                    ui.selectable_value(&mut current, Some(d.to_string()), d);
                }
                ui.selectable_value(&mut current, None, "(none)");
            })
            .response
            .accessible_name(name.clone());
        if current != m.textures[i] {
            if current.is_some() && m.samplers[i].is_none() {
                m.samplers[i] = Some(crate::scene::material::default_sampler(
                    slot.is_some_and(|s| s.is_cube()),
                ));
            }
            m.textures[i] = current;
            changed.0 = Some(name.clone());
        }
    });
    if let Some(mut s) = m.samplers[i].clone() {
        egui::CollapsingHeader::new(format!("Sampler{i}"))
            .id_salt(("sampler", i))
            .show(ui, |ui| {
                let wraps = [
                    (WrapMode::Repeat, "Repeat"),
                    (WrapMode::ClampToEdge, "Clamp to edge"),
                    (WrapMode::MirroredRepeat, "Mirrored repeat"),
                    (WrapMode::ClampToBorder, "Clamp to border"),
                ];
                enum_combo(ui, "Wrap S", &mut s.wraps, &wraps);
                enum_combo(ui, "Wrap T", &mut s.wrapt, &wraps);
                enum_combo(ui, "Wrap R", &mut s.wrapr, &wraps);
                enum_combo(
                    ui,
                    "Min filter",
                    &mut s.min_filter,
                    &[
                        (MinFilter::Nearest, "Nearest"),
                        (MinFilter::LinearMipmapLinear, "Linear mipmap linear"),
                        (MinFilter::LinearMipmapLinear2, "Linear mipmap linear 2"),
                    ],
                );
                enum_combo(
                    ui,
                    "Mag filter",
                    &mut s.mag_filter,
                    &[
                        (MagFilter::Nearest, "Nearest"),
                        (MagFilter::Linear, "Linear"),
                        (MagFilter::Linear2, "Linear 2"),
                    ],
                );
                ui.horizontal(|ui| {
                    ui.label("LOD bias");
                    ui.add(egui::DragValue::new(&mut s.lod_bias).speed(0.01));
                });
            });
        if Some(&s) != m.samplers[i].as_ref() {
            m.samplers[i] = Some(s);
            changed.0 = Some(format!("Sampler{i}"));
        }
    }
}

fn factor_combo(ui: &mut egui::Ui, label: &str, f: &mut BlendFactor) {
    use BlendFactor::*;
    enum_combo(
        ui,
        label,
        f,
        &[
            (Zero, "Zero"),
            (One, "One"),
            (SourceAlpha, "Source alpha"),
            (DestinationAlpha, "Destination alpha"),
            (SourceColor, "Source colour"),
            (DestinationColor, "Destination colour"),
            (OneMinusSourceAlpha, "1 − source alpha"),
            (OneMinusDestinationAlpha, "1 − destination alpha"),
            (OneMinusSourceColor, "1 − source colour"),
            (OneMinusDestinationColor, "1 − destination colour"),
            (SourceAlphaSaturate, "Source alpha saturate"),
        ],
    );
}

fn enum_combo<T: PartialEq + Copy>(
    ui: &mut egui::Ui,
    label: &str,
    value: &mut T,
    options: &[(T, &str)],
) {
    ui.horizontal(|ui| {
        ui.label(label);
        let current = options
            .iter()
            .find(|(o, _)| o == value)
            .map(|(_, n)| *n)
            .unwrap_or("?");
        egui::ComboBox::from_id_salt(label)
            .selected_text(current)
            .show_ui(ui, |ui| {
                for (o, n) in options {
                    ui.selectable_value(value, *o, *n);
                }
            });
    });
}

/// Adds every parameter the program reads and the material lacks (no-effect defaults).
pub fn add_missing(m: &mut Material, program: Option<&Program>) {
    let Some(p) = program else { return };
    let mut full = m.clone();
    crate::load::program_params::fill_program_params(&mut full);
    for i in 0..m.vectors.len() {
        if p.reads_vector(i) && m.vectors[i].is_none() {
            m.vectors[i] = full.vectors[i];
        }
    }
    for i in 0..m.floats.len() {
        if p.reads_float(i) && m.floats[i].is_none() {
            m.floats[i] = full.floats[i];
        }
    }
    for i in 0..m.booleans.len() {
        if p.reads_boolean(i) && m.booleans[i].is_none() {
            m.booleans[i] = full.booleans[i];
        }
    }
    for i in 0..m.textures.len() {
        if p.reads_texture(i) && m.textures[i].is_none() {
            m.textures[i] = full.textures[i].clone();
            m.samplers[i] = m.samplers[i].clone().or(full.samplers[i].clone());
        }
    }
    if m.blend_state.is_none() {
        m.blend_state = full.blend_state;
    }
    if m.rasterizer_state.is_none() {
        m.rasterizer_state = full.rasterizer_state;
    }
}

/// Removes the parameters the program never reads.
pub fn remove_unused(m: &mut Material, program: Option<&Program>) {
    let Some(p) = program else { return };
    for i in 0..m.vectors.len() {
        if !p.reads_vector(i) {
            m.vectors[i] = None;
        }
    }
    for i in 0..m.floats.len() {
        if !p.reads_float(i) {
            m.floats[i] = None;
        }
    }
    for i in 0..m.booleans.len() {
        if !p.reads_boolean(i) {
            m.booleans[i] = None;
        }
    }
    for i in 0..m.textures.len() {
        if !p.reads_texture(i) {
            m.textures[i] = None;
            m.samplers[i] = None;
        }
    }
}
