//! Material presets: built-in ones plus the user's `presets.json`
//! (`$XDG_CONFIG_HOME/smush_viewer/presets.json`, else `~/.config/smush_viewer/presets.json`),
//! kept in SSBH Editor's preset format (an ssbh_data_json material file) so the two tools
//! share presets. Applying one is one undo step; a new material can start from one.
use super::error::Result;
use super::AppError;
use crate::scene::Material;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A material preset. A whole one (the built-in program presets, every saved or imported
/// one) carries a whole material, shader included; a parameter preset only sets the
/// parameters it lists.
#[derive(Debug, Clone, PartialEq)]
pub struct Preset {
    pub name: String,
    /// The preset's material, labelled with the preset's name.
    pub material: Material,
    pub whole: bool,
}

/// The editor's first preset format (before presets carried whole materials): still read.
#[derive(Deserialize)]
struct OldPreset {
    name: String,
    #[serde(default)]
    shader: Option<String>,
    #[serde(default)]
    vectors: BTreeMap<usize, [f32; 4]>,
    #[serde(default)]
    floats: BTreeMap<usize, f32>,
    #[serde(default)]
    booleans: BTreeMap<usize, bool>,
}

impl OldPreset {
    /// A parameter preset, as the first format applied it: the listed values, and the shader
    /// when it named one (states and other parameters stay the material's).
    fn into_preset(self) -> Preset {
        let shader = self.shader.as_deref().unwrap_or("");
        let mut m = Material::new(&self.name, crate::scene::ShaderLabel::parse(shader));
        set_listed(&mut m, &self.vectors, &self.floats, &self.booleans);
        Preset {
            name: self.name,
            material: m,
            whole: false,
        }
    }
}

fn set_listed(
    m: &mut Material,
    vectors: &BTreeMap<usize, [f32; 4]>,
    floats: &BTreeMap<usize, f32>,
    booleans: &BTreeMap<usize, bool>,
) {
    for (&i, v) in vectors {
        if let Some(slot) = m.vectors.get_mut(i) {
            *slot = Some(glam::Vec4::from_array(*v));
        }
    }
    for (&i, v) in floats {
        if let Some(slot) = m.floats.get_mut(i) {
            *slot = Some(*v);
        }
    }
    for (&i, v) in booleans {
        if let Some(slot) = m.booleans.get_mut(i) {
            *slot = Some(*v);
        }
    }
}

/// Adds what the material's program reads and it lacks ([`add_missing`]).
///
/// [`add_missing`]: super::material_panel::add_missing
fn fit(m: &mut Material) {
    let program = crate::shader_db::ShaderDatabase::get().program(&m.shader.program);
    super::material_panel::add_missing(m, program);
}

impl Preset {
    /// A whole-material preset of `m` as it is (textures included: a texture name only
    /// applies where the material it is applied to has none of its own in that slot).
    pub fn from_material(name: &str, m: &Material) -> Self {
        let mut material = m.clone();
        material.label = name.to_string();
        material.extra = None;
        Preset {
            name: name.to_string(),
            material,
            whole: true,
        }
    }

    /// Applies the preset to `m`, keeping its label.
    ///
    /// A whole preset replaces the shader and every parameter and state with the preset's;
    /// the material keeps its own texture (and sampler) in each slot it fills that the preset
    /// fills or the new program reads (a recolour keeps its `col` map); the parameters the
    /// program reads and the preset lacks are added with no-effect defaults. A parameter preset sets only the
    /// values it lists (and the shader, when it names one).
    pub fn apply(&self, m: &mut Material) {
        if !self.whole {
            let p = &self.material;
            if !p.shader.program.is_empty() {
                m.shader = p.shader.clone();
            }
            for i in 0..m.vectors.len() {
                if p.vectors[i].is_some() {
                    m.vectors[i] = p.vectors[i];
                }
            }
            for i in 0..m.floats.len() {
                if p.floats[i].is_some() {
                    m.floats[i] = p.floats[i];
                }
            }
            for i in 0..m.booleans.len() {
                if p.booleans[i].is_some() {
                    m.booleans[i] = p.booleans[i];
                }
            }
            return;
        }
        let mut next = self.material.clone();
        next.label = m.label.clone();
        next.extra = m.extra.clone();
        let program = crate::shader_db::ShaderDatabase::get().program(&next.shader.program);
        for i in 0..next.textures.len() {
            let wanted = next.textures[i].is_some() || program.is_some_and(|p| p.reads_texture(i));
            if wanted && m.textures[i].is_some() {
                next.textures[i] = m.textures[i].clone();
                next.samplers[i] = m.samplers[i].clone().or(next.samplers[i].clone());
            }
        }
        fit(&mut next);
        *m = next;
    }
}

/// A parameter preset: sets only the values listed.
fn params(name: &str, vectors: &[(usize, [f32; 4])], floats: &[(usize, f32)]) -> Preset {
    let mut m = Material::new(name, crate::scene::ShaderLabel::parse(""));
    set_listed(
        &mut m,
        &vectors.iter().copied().collect(),
        &floats.iter().copied().collect(),
        &BTreeMap::new(),
    );
    Preset {
        name: name.to_string(),
        material: m,
        whole: false,
    }
}

/// A whole preset on `program` (a full shader label) with the values listed; the rest of
/// what the program reads gets the no-effect defaults, the textures the slot defaults.
fn program(
    name: &str,
    program: &str,
    vectors: &[(usize, [f32; 4])],
    floats: &[(usize, f32)],
    blend: Option<crate::scene::material::BlendStateData>,
) -> Preset {
    let mut m = Material::new(name, crate::scene::ShaderLabel::parse(program));
    set_listed(
        &mut m,
        &vectors.iter().copied().collect(),
        &floats.iter().copied().collect(),
        &BTreeMap::new(),
    );
    m.blend_state = blend;
    fit(&mut m);
    Preset {
        name: name.to_string(),
        material: m,
        whole: true,
    }
}

/// Built-in presets. The program presets are the common fighter programs (labels and values
/// as the game's own materials use them: PRM with CustomFloat8 0.4, the skin program's
/// CustomVector11/30 fake SSS, premultiplied alpha for `_sort`); the parameter presets change
/// only what they list (values from the guide's explanations of each parameter).
pub fn builtin() -> &'static [Preset] {
    static BUILTIN: std::sync::OnceLock<Vec<Preset>> = std::sync::OnceLock::new();
    BUILTIN.get_or_init(make_builtin)
}

fn make_builtin() -> Vec<Preset> {
    let premultiplied = Some(crate::scene::material::blend_presets::premultiplied());
    let one = [1.0; 4];
    vec![
        program(
            "PRM opaque",
            "SFX_PBS_0100000008008269_opaque",
            &[(13, one), (14, one), (8, one), (0, [1.0, 0.0, 0.0, 0.0])],
            &[(8, 0.4)],
            None,
        ),
        program(
            "Skin (fake SSS)",
            "SFX_PBS_010000000800826b_opaque",
            &[
                (13, one),
                (14, one),
                (8, one),
                (11, [0.25, 0.033_333, 0.0, 1.0]),
                (30, [0.5, 1.5, 1.0, 1.0]),
            ],
            &[(8, 0.7)],
            None,
        ),
        program(
            "PRM alpha blend",
            "SFX_PBS_0100000008018269_sort",
            &[(13, one), (14, one), (8, one)],
            &[(8, 0.4)],
            premultiplied,
        ),
        program(
            "PRM alpha test",
            "SFX_PBS_01000000080c8269_opaque",
            &[(13, one), (14, one), (8, one)],
            &[(8, 0.4)],
            None,
        ),
        program(
            "PRM emissive",
            "SFX_PBS_010000080a008269_opaque",
            &[
                (13, one),
                (14, one),
                (8, one),
                (3, one),
                (6, [1.0, 1.0, 0.0, 0.0]),
            ],
            &[(8, 0.4)],
            None,
        ),
        params("Neutral tint", &[(13, one), (8, one)], &[]),
        params("No emission", &[(3, [0.0; 4])], &[]),
        params("Strong bloom emission", &[(3, [4.0, 4.0, 4.0, 1.0])], &[]),
        params(
            "Rim light white",
            &[(14, [1.0, 1.0, 1.0, 0.5])],
            &[(8, 0.4)],
        ),
        params(
            "Constant PRM: rough plastic",
            &[(47, [0.0, 0.7, 1.0, 0.16])],
            &[],
        ),
        params(
            "Constant PRM: polished metal",
            &[(47, [1.0, 0.2, 1.0, 0.5])],
            &[],
        ),
    ]
}

/// Presets read from an ssbh_data_json material file, SSBH Editor's preset format (its
/// `presets.json` is one): each entry is a preset named by its material label.
pub fn import(path: &std::path::Path) -> Result<Vec<Preset>> {
    let data = crate::load::matl_json::read_json_checked(path)?;
    Ok(presets_of(&data))
}

/// Each entry a preset named by its label; one without a shader label is a parameter preset
/// (what [`export`] writes for one). A blank label is skipped, a repeated one kept once.
fn presets_of(data: &ssbh_data::matl_data::MatlData) -> Vec<Preset> {
    let mut out: Vec<Preset> = Vec::new();
    for e in &data.entries {
        if e.material_label.trim().is_empty() || out.iter().any(|p| p.name == e.material_label) {
            continue;
        }
        let mut m = crate::load::matl_json::from_entry(e);
        // What the editor does not model stays with the material a preset is applied to.
        m.extra = None;
        out.push(Preset {
            name: m.label.clone(),
            whole: !e.shader_label.trim().is_empty(),
            material: m,
        });
    }
    out
}

/// Writes `presets` as an ssbh_data_json material file that SSBH Editor reads as presets (a
/// parameter preset becomes a material with just its values and no shader).
pub fn export(path: &std::path::Path, presets: &[Preset]) -> Result<()> {
    let materials: Vec<Material> = presets.iter().map(|p| p.material.clone()).collect();
    Ok(crate::load::matl_json::write_json(
        path,
        &crate::load::matl_json::to_matl(&materials, None),
    )?)
}

pub fn user_file() -> Option<PathBuf> {
    let base = std::env::var_os("XDG_CONFIG_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config")))?;
    Some(base.join("smush_viewer").join("presets.json"))
}

/// Reads the user presets; a missing file is an empty list, a broken one an error naming it.
/// The file is SSBH Editor's format ([`import`]); the editor's first format (a list of
/// `{name, shader, vectors, …}`) is still read.
pub fn load_user(path: &std::path::Path) -> Result<Vec<Preset>> {
    if std::fs::symlink_metadata(path).is_err() {
        return Ok(Vec::new());
    }
    let text = crate::limits::PRESETS
        .read_text(path)
        .map_err(crate::Error::from)?;
    parse_user(path, &text)
}

/// [`load_user`] of the file's text (`path` names it in messages). Costs no I/O.
pub fn parse_user(path: &std::path::Path, text: &str) -> Result<Vec<Preset>> {
    if let Ok(old) = serde_json::from_str::<Vec<OldPreset>>(text) {
        return Ok(old.into_iter().map(OldPreset::into_preset).collect());
    }
    if let Err(source) = serde_json::from_str::<serde_json::Value>(text) {
        // Not JSON at all: say so with serde's position.
        return Err(AppError::Presets {
            path: path.to_path_buf(),
            source,
        });
    }
    // Our own file: read leniently (an empty list after deleting the last preset is fine, and
    // one odd entry does not lose the others).
    Ok(presets_of(&crate::load::matl_json::parse_json(path, text)?))
}

/// Writes the user presets in SSBH Editor's format ([`export`]); an empty list writes an
/// empty file of that format.
pub fn save_user(path: &std::path::Path, presets: &[Preset]) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|source| AppError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
    }
    export(path, presets)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::params::TextureSlot;
    use crate::scene::{RenderPass, ShaderLabel};
    use crate::shader_db::ShaderDatabase;

    fn temp(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("smush_presets_{name}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn a_saved_preset_reads_back_equal_in_ssbh_editors_format() {
        let m = Material::new(
            "a",
            ShaderLabel::new("SFX_PBS_0100000008008269", RenderPass::Opaque),
        )
        .with_vector(13, glam::Vec4::new(0.5, 0.25, 1.0, 1.0))
        .with_float(8, 0.4)
        .with_boolean(1, false);
        let p = Preset::from_material("mine", &m);
        let dir = temp("save");
        let file = dir.join("presets.json");
        save_user(&file, std::slice::from_ref(&p)).unwrap();
        assert_eq!(load_user(&file).unwrap(), vec![p]);
        // The file is an ssbh_data_json material file, which SSBH Editor loads as presets.
        let data = crate::load::matl_json::read_json(&file).unwrap();
        assert_eq!(data.entries[0].material_label, "mine");
        assert_eq!(
            data.entries[0].shader_label,
            "SFX_PBS_0100000008008269_opaque"
        );
        let _ = std::fs::remove_dir_all(dir);
    }

    #[test]
    fn a_whole_preset_sets_the_shader_and_keeps_the_label_and_own_textures() {
        let skin = builtin()
            .iter()
            .find(|p| p.name == "Skin (fake SSS)")
            .unwrap();
        let mut m = Material::new(
            "body",
            ShaderLabel::new("SFX_PBS_0100000008008269", RenderPass::Opaque),
        )
        .with_texture(TextureSlot::Col, "my_col")
        .with_vector(3, glam::Vec4::ONE);
        skin.apply(&mut m);
        assert_eq!(m.label, "body");
        assert_eq!(m.shader.to_label(), "SFX_PBS_010000000800826b_opaque");
        assert_eq!(
            m.vectors[11],
            Some(glam::Vec4::new(0.25, 0.033_333, 0.0, 1.0))
        );
        assert_eq!(m.floats[8], Some(0.7));
        assert_eq!(
            m.textures[TextureSlot::Col.index()].as_deref(),
            Some("my_col"),
            "a recolour keeps its own map"
        );
        assert_eq!(m.vectors[3], None, "what the preset lacks is gone");
        let p = ShaderDatabase::get().program(&m.shader.program).unwrap();
        for i in 0..m.vectors.len() {
            assert_eq!(p.reads_vector(i), m.vectors[i].is_some(), "CustomVector{i}");
        }
        for i in 0..m.textures.len() {
            assert_eq!(p.reads_texture(i), m.textures[i].is_some(), "Texture{i}");
        }
    }

    #[test]
    fn a_parameter_preset_sets_only_what_it_lists() {
        let none = builtin().iter().find(|p| p.name == "No emission").unwrap();
        let mut m = Material::new(
            "a",
            ShaderLabel::new("SFX_PBS_010000080a008269", RenderPass::Opaque),
        )
        .with_vector(3, glam::Vec4::ONE)
        .with_float(8, 0.4);
        let before = m.clone();
        none.apply(&mut m);
        assert_eq!(m.vectors[3], Some(glam::Vec4::ZERO));
        assert_eq!((m.shader, m.floats), (before.shader, before.floats));
    }

    #[test]
    fn every_builtin_program_preset_names_a_program_of_the_table() {
        for p in builtin().iter().filter(|p| p.whole) {
            assert!(
                ShaderDatabase::get()
                    .program(&p.material.shader.program)
                    .is_some(),
                "{}",
                p.name
            );
            assert!(p.material.shader.pass.is_some(), "{}", p.name);
        }
    }

    #[test]
    fn an_empty_list_and_a_parameter_preset_survive_saving() {
        let dir = temp("roundtrip");
        let file = dir.join("presets.json");
        save_user(&file, &[]).unwrap();
        assert_eq!(load_user(&file).unwrap(), vec![]);
        let none = builtin()
            .iter()
            .find(|p| p.name == "No emission")
            .unwrap()
            .clone();
        save_user(&file, std::slice::from_ref(&none)).unwrap();
        let back = load_user(&file).unwrap();
        assert!(!back[0].whole, "still a parameter preset");
        assert_eq!(back[0].material.vectors[3], Some(glam::Vec4::ZERO));
        let _ = std::fs::remove_dir_all(dir);
    }

    #[test]
    fn the_first_preset_format_is_still_read() {
        let dir = temp("old");
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("presets.json");
        std::fs::write(
            &file,
            r#"[{"name":"old","vectors":{"13":[0.5,0.5,0.5,1.0]}},
               {"name":"whole","shader":"SFX_PBS_0100000008008269_opaque","floats":{"8":0.3}}]"#,
        )
        .unwrap();
        let list = load_user(&file).unwrap();
        assert_eq!(
            (list[0].whole, list[1].whole),
            (false, false),
            "as they applied"
        );
        assert_eq!(list[1].material.shader.program, "SFX_PBS_0100000008008269");
        assert_eq!(
            list[0].material.vectors[13],
            Some(glam::Vec4::new(0.5, 0.5, 0.5, 1.0))
        );
        assert_eq!(list[1].material.floats[8], Some(0.3));
        std::fs::write(&file, "{ not json").unwrap();
        let e = load_user(&file).unwrap_err().to_string();
        assert!(e.contains("presets.json"), "{e}");
        let _ = std::fs::remove_dir_all(dir);
    }
}
