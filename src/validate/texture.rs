//! Texture rules of `check`: names that resolve to nothing, cube vs 2D, sRGB vs unorm per slot,
//! and the guide's brightness advice for Col and PRM maps.
use super::check::{CheckReport, Severity};
use crate::gpu::textures::texture_key;
use crate::load::model_folder::{ModelFolder, MATL_FILE};
use crate::scene::params::{default_texture_rgba, TextureSlot, REPLACE_CUBEMAP};
use crate::scene::{Material, TextureDimension};
use crate::shader_db::Program;
use std::collections::HashMap;

/// Col texels above this (sRGB-encoded, the guide's "about 180") read as pure white in game.
pub const COL_BRIGHT: u8 = 180;
/// Share of Col texels above [`COL_BRIGHT`] that triggers the advice.
pub const COL_BRIGHT_SHARE: f32 = 0.01;
/// Mean PRM specular (alpha) above which the advice fires; the guide's usual value is 0.16.
pub const PRM_SPECULAR_HIGH: f32 = 0.3;

/// Per texture (by key): share of texels brighter than [`COL_BRIGHT`] and mean alpha, computed
/// once per folder (decoding BCn is costly).
#[derive(Default)]
pub struct TexelStats(
    HashMap<String, Option<(f32, f32)>>,
    /// (texture, rule) pairs already reported: a texture is judged once, not once per material
    /// that uses it (16 materials sharing one Col map gave 16 identical warnings).
    std::collections::HashSet<(String, &'static str)>,
);

impl TexelStats {
    /// Whether `rule` is yet to be reported for the texture `key` (and marks it reported).
    fn first_report(&mut self, key: &str, rule: &'static str) -> bool {
        self.1.insert((key.to_string(), rule))
    }

    fn get(&mut self, folder: &ModelFolder, key: &str) -> Option<(f32, f32)> {
        *self.0.entry(key.to_string()).or_insert_with(|| {
            let (_, tex) = folder.textures.get(key)?;
            let rgba = tex.as_ref().ok()?.base_rgba8().ok()?;
            let n = (rgba.len() / 4).max(1) as f32;
            let bright = rgba
                .chunks_exact(4)
                .filter(|p| p[0].max(p[1]).max(p[2]) > COL_BRIGHT)
                .count() as f32;
            let alpha: f32 = rgba.chunks_exact(4).map(|p| p[3] as f32 / 255.0).sum();
            Some((bright / n, alpha / n))
        })
    }
}

/// Whether a slot should hold linear (unorm/float) data; `None` = no rule for the slot.
fn expects_srgb(slot: TextureSlot) -> Option<bool> {
    use TextureSlot::*;
    match slot {
        Nor | Prm | IrradianceCube | SpecularCube | InkNor => Some(false),
        ProjectionLight | Shadow => None,
        s => Some(s.expects_srgb()),
    }
}

/// What the texture rules of one material report against.
struct Ctx<'a> {
    folder: &'a ModelFolder,
    path: std::path::PathBuf,
    subject: String,
}

pub fn check_textures(
    folder: &ModelFolder,
    m: &Material,
    program: &Program,
    stats: &mut TexelStats,
    r: &mut CheckReport,
) {
    let ctx = Ctx {
        folder,
        path: folder.path(MATL_FILE),
        subject: format!("material '{}'", m.label),
    };
    for (i, name) in m.textures.iter().enumerate() {
        let (Some(name), Some(slot)) = (name, crate::scene::params::TextureSlot::from_index(i))
        else {
            continue;
        };
        if program.reads_texture(i) {
            check_texture(&ctx, i, slot, name, stats, r);
        }
    }
}

fn wrong_dimension(
    ctx: &Ctx,
    i: usize,
    slot: TextureSlot,
    name: &str,
    what: &str,
    r: &mut CheckReport,
) {
    r.push(
        Severity::Error,
        "texture-dimension",
        &ctx.path,
        ctx.subject.clone(),
        format!(
            "Texture{i} ({slot:?}) expects a {} but '{name}' is {what}",
            if slot.is_cube() {
                "cube map"
            } else {
                "2D texture"
            }
        ),
        if slot.is_cube() {
            format!("assign a 6-layer cube map (or {REPLACE_CUBEMAP}) to Texture{i}")
        } else {
            format!("assign a 2D texture to Texture{i}")
        },
    )
}

/// The rules for the texture `name` in slot `i`.
fn check_texture(
    ctx: &Ctx,
    i: usize,
    slot: TextureSlot,
    name: &str,
    stats: &mut TexelStats,
    r: &mut CheckReport,
) {
    let key = texture_key(name);
    if name.eq_ignore_ascii_case(REPLACE_CUBEMAP) {
        if !slot.is_cube() {
            wrong_dimension(ctx, i, slot, name, "the stage cube map", r);
        }
        return;
    }
    if default_texture_rgba(&key).is_some() {
        if slot.is_cube() {
            wrong_dimension(ctx, i, slot, name, "a 2D default texture", r);
        }
        return;
    }
    let Some((file, tex)) = ctx.folder.textures.get(&key) else {
        r.push(
            Severity::Error,
            "missing-texture",
            &ctx.path,
            ctx.subject.clone(),
            format!(
                "Texture{i} names '{name}', which matches no .nutexb in the folder and no default texture"
            ),
            format!(
                "add {key}.nutexb to the folder, or use a default such as {}",
                slot.default_texture()
            ),
        );
        return;
    };
    // Unreadable files are already reported as such.
    let Ok(tex) = tex else { return };
    let is_cube = tex.dimension == TextureDimension::Cube;
    if is_cube != slot.is_cube() || tex.dimension == TextureDimension::D3 {
        let what = format!("a {:?} texture", tex.dimension);
        wrong_dimension(ctx, i, slot, name, &what, r);
        return;
    }
    if let Some(want) = expects_srgb(slot) {
        if want != tex.format.is_srgb() {
            srgb_mismatch(ctx, file, (i, slot, name), want, tex.format, r);
        }
    }
    check_brightness(ctx, file, slot, name, stats, r);
}

fn srgb_mismatch(
    ctx: &Ctx,
    file: &std::path::Path,
    (i, slot, name): (usize, TextureSlot, &str),
    want: bool,
    format: crate::scene::TextureFormat,
    r: &mut CheckReport,
) {
    let key = texture_key(name);
    r.push(
        Severity::Warning,
        "srgb-mismatch",
        file,
        ctx.subject.clone(),
        format!(
            "Texture{i} ({slot:?}) should be {} but '{name}' is {format:?}: it renders {}",
            if want { "sRGB" } else { "linear (unorm)" },
            if want {
                "too bright and washed out"
            } else {
                "too dark"
            }
        ),
        format!(
            "re-export {key}.nutexb as {}",
            if want {
                "an sRGB format (e.g. BC7 sRGB)"
            } else {
                "a unorm format (e.g. BC7 unorm)"
            }
        ),
    );
}

/// The guide's brightness advice for Col (bright texels) and PRM (specular) maps.
fn check_brightness(
    ctx: &Ctx,
    file: &std::path::Path,
    slot: TextureSlot,
    name: &str,
    stats: &mut TexelStats,
    r: &mut CheckReport,
) {
    if slot != TextureSlot::Col && slot != TextureSlot::Prm {
        return; // decoding is costly: only the two slots with advice
    }
    let key = texture_key(name);
    let Some((bright, spec)) = stats.get(ctx.folder, &key) else {
        return;
    };
    if slot == TextureSlot::Col
        && bright > COL_BRIGHT_SHARE
        && stats.first_report(&key, "bright-col")
    {
        r.push(
            Severity::Warning,
            "bright-col",
            file,
            ctx.subject.clone(),
            format!(
                "{:.0}% of the Col texels of '{name}' are brighter than {COL_BRIGHT}/255: they read as pure white in game",
                bright * 100.0
            ),
            format!("darken the albedo so its brightest texels stay near {COL_BRIGHT}/255"),
        );
    }
    if slot == TextureSlot::Prm
        && spec > PRM_SPECULAR_HIGH
        && stats.first_report(&key, "bright-prm-specular")
    {
        r.push(
            Severity::Warning,
            "bright-prm-specular",
            file,
            ctx.subject.clone(),
            format!(
                "the PRM specular (alpha) of '{name}' averages {spec:.2}, well above the usual 0.16: the model looks wet or plastic"
            ),
            "lower the PRM alpha to about 0.16 (41/255) except for gems and similar",
        );
    }
}
