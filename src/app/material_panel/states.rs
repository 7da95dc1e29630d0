//! Textures (the model's and the defaults) with their samplers, BlendState0 (the guide's
//! presets and raw factors, alpha to coverage) and RasterizerState0 (fill, cull, depth bias).
//! Every box is named for accessibility ("Sampler5 wrap S", "BlendState0 source colour").
use super::doc_label::doc_label;
use super::Changed;
use crate::scene::material::{
    blend_presets, BlendFactor, CullMode, FillMode, MagFilter, MaxAnisotropy, MinFilter,
    SamplerData, WrapMode,
};
use crate::scene::param_docs;
use crate::scene::params::{TextureSlot, TEXTURE_COUNT};
use crate::scene::texture::TextureDimension;
use crate::scene::Material;
use crate::shader_db::ParamKind;

/// A texture of the model for the pickers: its name, dimension and thumbnail.
pub struct FolderTexture {
    pub name: String,
    pub dimension: TextureDimension,
    /// The editor's small picture of it ([`crate::scene::TextureData::thumbnail`]); `None`
    /// when it could not be decoded.
    pub thumbnail: Option<egui::TextureId>,
}

/// Whether a texture of `dimension` can go in `slot` (a cube slot takes cube maps, a 2D slot
/// 2D textures; a slot the guide does not name takes any).
fn fits(slot: Option<TextureSlot>, dimension: TextureDimension) -> bool {
    match slot {
        Some(s) if s.is_cube() => dimension == TextureDimension::Cube,
        Some(_) => dimension == TextureDimension::D2,
        None => true,
    }
}

fn thumbnail(ui: &mut egui::Ui, id: egui::TextureId, name: &str) {
    ui.image((id, egui::vec2(18.0, 18.0))).on_hover_ui(|ui| {
        ui.label(name);
        ui.image((id, egui::vec2(96.0, 96.0)));
    });
}

pub(super) fn textures_ui(
    ui: &mut egui::Ui,
    m: &mut Material,
    reads: &dyn Fn(ParamKind, usize) -> Option<u8>,
    folder_textures: &[FolderTexture],
    changed: &mut Changed,
) {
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
}

pub(super) fn blend_ui(ui: &mut egui::Ui, m: &mut Material, changed: &mut Changed) {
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
            ui.checkbox(&mut b.alpha_sample_to_coverage, "Alpha to coverage")
                .on_hover_text("Needs 4× MSAA: the whole frame gets it while a material uses it.");
            if b != m.blend() {
                m.blend_state = Some(b);
                changed.0 = Some("blend".into());
            }
        });
}

pub(super) fn raster_ui(ui: &mut egui::Ui, m: &mut Material, changed: &mut Changed) {
    egui::CollapsingHeader::new("RasterizerState0")
        .id_salt("raster")
        .show(ui, |ui| {
            ui.label(param_docs::RASTERIZER_STATE.tooltip);
            let mut r = m.rasterizer();
            enum_combo(
                ui,
                "Fill",
                "RasterizerState0 fill",
                &mut r.fill_mode,
                &[(FillMode::Solid, "Solid"), (FillMode::Line, "Line")],
            );
            enum_combo(
                ui,
                "Cull",
                "RasterizerState0 cull",
                &mut r.cull_mode,
                &[
                    (CullMode::Back, "Back"),
                    (CullMode::Front, "Front"),
                    (CullMode::Disabled, "None"),
                ],
            );
            ui.horizontal_wrapped(|ui| {
                ui.label("Depth bias");
                ui.add(egui::DragValue::new(&mut r.depth_bias).speed(0.001))
                    .accessible_name("RasterizerState0 depth bias");
            });
            if r != m.rasterizer() {
                m.rasterizer_state = Some(r);
                changed.0 = Some("raster".into());
            }
        });
}

fn texture_row(
    ui: &mut egui::Ui,
    m: &mut Material,
    i: usize,
    used: bool,
    folder: &[FolderTexture],
    changed: &mut Changed,
) {
    let name = format!("Texture{i}");
    ui.horizontal_wrapped(|ui| {
        doc_label(ui, &name, param_docs::texture(i), used);
        let slot = crate::scene::params::TextureSlot::from_index(i);
        let shown = m.textures[i].as_deref().and_then(|t| {
            folder
                .iter()
                .find(|f| f.name.eq_ignore_ascii_case(t))
                .and_then(|f| f.thumbnail)
        });
        match shown {
            Some(id) => thumbnail(ui, id, m.textures[i].as_deref().unwrap_or("")),
            None => {
                ui.add_space(18.0 + ui.spacing().item_spacing.x);
            }
        }
        let current = texture_combo(ui, &name, i, m.textures[i].clone(), slot, folder);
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
            .show(ui, |ui| sampler_editor(ui, &format!("Sampler{i}"), &mut s));
        if Some(&s) != m.samplers[i].as_ref() {
            m.samplers[i] = Some(s);
            changed.0 = Some(format!("Sampler{i}"));
        }
    }
}

/// The texture picker of slot `i`: the folder's textures, the slot's default, the game's
/// shared defaults, or none. Returns the choice (the current one when nothing was picked).
fn texture_combo(
    ui: &mut egui::Ui,
    name: &str,
    i: usize,
    mut current: Option<String>,
    slot: Option<TextureSlot>,
    folder: &[FolderTexture],
) -> Option<String> {
    let shown = current
        .clone()
        .unwrap_or_else(|| "(missing: slot default)".into());
    egui::ComboBox::from_id_salt(("texture", i))
        .selected_text(shown)
        .width((ui.available_width() - 8.0).clamp(100.0, 180.0))
        // A long default path must not widen the panel (the tooltip has it whole).
        .truncate()
        .show_ui(ui, |ui| {
            // The model's textures of the slot's dimension, with their pictures.
            for t in folder.iter().filter(|t| fits(slot, t.dimension)) {
                ui.horizontal(|ui| {
                    if let Some(id) = t.thumbnail {
                        thumbnail(ui, id, &t.name);
                    }
                    ui.selectable_value(&mut current, Some(t.name.clone()), &t.name);
                });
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
        .accessible_name(name);
    current
}

/// Wrap modes, filters and LOD bias of one sampler; `sampler` ("Sampler5") names the boxes.
fn sampler_editor(ui: &mut egui::Ui, sampler: &str, s: &mut SamplerData) {
    let wraps = [
        (WrapMode::Repeat, "Repeat"),
        (WrapMode::ClampToEdge, "Clamp to edge"),
        (WrapMode::MirroredRepeat, "Mirrored repeat"),
        (WrapMode::ClampToBorder, "Clamp to border"),
    ];
    for (label, axis, wrap) in [
        ("Wrap S", "S", &mut s.wraps),
        ("Wrap T", "T", &mut s.wrapt),
        ("Wrap R", "R", &mut s.wrapr),
    ] {
        enum_combo(ui, label, &format!("{sampler} wrap {axis}"), wrap, &wraps);
    }
    enum_combo(
        ui,
        "Min filter",
        &format!("{sampler} min filter"),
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
        &format!("{sampler} mag filter"),
        &mut s.mag_filter,
        &[
            (MagFilter::Nearest, "Nearest"),
            (MagFilter::Linear, "Linear"),
            (MagFilter::Linear2, "Linear 2"),
        ],
    );
    ui.horizontal_wrapped(|ui| {
        ui.label("LOD bias");
        ui.add(egui::DragValue::new(&mut s.lod_bias).speed(0.01))
            .accessible_name(format!("{sampler} LOD bias"));
    });
    enum_combo(
        ui,
        "Max anisotropy",
        &format!("{sampler} max anisotropy"),
        &mut s.max_anisotropy,
        &[
            (MaxAnisotropy::One, "1 (off)"),
            (MaxAnisotropy::Two, "2"),
            (MaxAnisotropy::Four, "4"),
            (MaxAnisotropy::Eight, "8"),
            (MaxAnisotropy::Sixteen, "16"),
        ],
    );
    ui.horizontal_wrapped(|ui| {
        ui.label("Border").on_hover_text(
            "The colour \"Clamp to border\" returns outside 0–1. The GPU offers transparent \
                 black, opaque black and opaque white: the nearest is drawn.",
        );
        let c = &mut s.border_color;
        for (v, n) in [
            (&mut c.r, "R"),
            (&mut c.g, "G"),
            (&mut c.b, "B"),
            (&mut c.a, "A"),
        ] {
            ui.add(egui::DragValue::new(v).speed(0.01).range(0.0..=1.0))
                .accessible_name(format!("{sampler} border {n}"));
        }
    });
}

fn factor_combo(ui: &mut egui::Ui, label: &str, f: &mut BlendFactor) {
    use BlendFactor::*;
    enum_combo(
        ui,
        label,
        &format!("BlendState0 {}", label.to_lowercase()),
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

/// A labelled choice; `name` (unique in the panel, e.g. "Sampler5 wrap S") names the box for
/// accessibility and tests, and keeps its popup state apart from the other samplers'.
fn enum_combo<T: PartialEq + Copy>(
    ui: &mut egui::Ui,
    label: &str,
    name: &str,
    value: &mut T,
    options: &[(T, &str)],
) {
    ui.horizontal_wrapped(|ui| {
        ui.label(label);
        let current = options
            .iter()
            .find(|(o, _)| o == value)
            .map(|(_, n)| *n)
            .unwrap_or("?");
        egui::ComboBox::from_id_salt(name)
            .selected_text(current)
            .show_ui(ui, |ui| {
                for (o, n) in options {
                    ui.selectable_value(value, *o, *n);
                }
            })
            .response
            .accessible_name(name);
    });
}
