//! Material presets: a few built-in ones plus the user's `presets.json`
//! (`$XDG_CONFIG_HOME/smush_viewer/presets.json`, else `~/.config/smush_viewer/presets.json`).
//! A preset sets only the parameters it lists; applying it is one undo step.
use super::AppError;
use crate::error::Result;
use crate::scene::Material;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Preset {
    pub name: String,
    /// Shader label to switch to, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shader: Option<String>,
    /// CustomVector index → xyzw.
    #[serde(default)]
    pub vectors: BTreeMap<usize, [f32; 4]>,
    #[serde(default)]
    pub floats: BTreeMap<usize, f32>,
    #[serde(default)]
    pub booleans: BTreeMap<usize, bool>,
}

impl Preset {
    /// Everything the material holds except textures (they name files of one model).
    pub fn from_material(name: &str, m: &Material) -> Self {
        let mut p = Preset {
            name: name.to_string(),
            shader: Some(m.shader.to_label()),
            ..Default::default()
        };
        for (i, v) in m.vectors.iter().enumerate() {
            if let Some(v) = v {
                p.vectors.insert(i, v.to_array());
            }
        }
        for (i, v) in m.floats.iter().enumerate() {
            if let Some(v) = v {
                p.floats.insert(i, *v);
            }
        }
        for (i, v) in m.booleans.iter().enumerate() {
            if let Some(v) = v {
                p.booleans.insert(i, *v);
            }
        }
        p
    }

    pub fn apply(&self, m: &mut Material) {
        if let Some(s) = &self.shader {
            m.shader = crate::scene::ShaderLabel::parse(s);
        }
        for (&i, v) in &self.vectors {
            if let Some(slot) = m.vectors.get_mut(i) {
                *slot = Some(glam::Vec4::from_array(*v));
            }
        }
        for (&i, v) in &self.floats {
            if let Some(slot) = m.floats.get_mut(i) {
                *slot = Some(*v);
            }
        }
        for (&i, v) in &self.booleans {
            if let Some(slot) = m.booleans.get_mut(i) {
                *slot = Some(*v);
            }
        }
    }
}

fn preset(name: &str, vectors: &[(usize, [f32; 4])], floats: &[(usize, f32)]) -> Preset {
    Preset {
        name: name.to_string(),
        shader: None,
        vectors: vectors.iter().copied().collect(),
        floats: floats.iter().copied().collect(),
        booleans: BTreeMap::new(),
    }
}

/// Built-in presets (values from the guide's explanations of each parameter).
pub fn builtin() -> Vec<Preset> {
    vec![
        preset("Neutral tint", &[(13, [1.0; 4]), (8, [1.0; 4])], &[]),
        preset("No emission", &[(3, [0.0; 4])], &[]),
        preset("Strong bloom emission", &[(3, [4.0, 4.0, 4.0, 1.0])], &[]),
        preset(
            "Skin (fake SSS)",
            &[(11, [0.6, 0.2, 0.1, 1.0]), (30, [0.5, 1.5, 0.0, 0.0])],
            &[],
        ),
        preset(
            "Rim light white",
            &[(14, [1.0, 1.0, 1.0, 0.5])],
            &[(8, 0.4)],
        ),
        preset(
            "Constant PRM: rough plastic",
            &[(47, [0.0, 0.7, 1.0, 0.16])],
            &[],
        ),
        preset(
            "Constant PRM: polished metal",
            &[(47, [1.0, 0.2, 1.0, 0.5])],
            &[],
        ),
    ]
}

pub fn user_file() -> Option<PathBuf> {
    let base = std::env::var_os("XDG_CONFIG_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config")))?;
    Some(base.join("smush_viewer").join("presets.json"))
}

/// Reads the user presets; a missing file is an empty list, a broken one an error naming it.
pub fn load_user(path: &std::path::Path) -> Result<Vec<Preset>> {
    match std::fs::read_to_string(path) {
        Ok(text) => serde_json::from_str(&text).map_err(|source| {
            AppError::Presets {
                path: path.to_path_buf(),
                source,
            }
            .into()
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Vec::new()),
        Err(source) => Err(AppError::Io {
            path: path.to_path_buf(),
            source,
        }
        .into()),
    }
}

pub fn save_user(path: &std::path::Path, presets: &[Preset]) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|source| AppError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
    }
    let text = serde_json::to_string_pretty(presets).map_err(|source| AppError::Presets {
        path: path.to_path_buf(),
        source,
    })?;
    crate::load::save::write_atomic(path, text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{RenderPass, ShaderLabel};

    #[test]
    fn save_current_as_preset_then_apply_round_trips() {
        let m = Material::new(
            "a",
            ShaderLabel::new("SFX_PBS_0100000008008269", RenderPass::Opaque),
        )
        .with_vector(13, glam::Vec4::new(0.5, 0.25, 1.0, 1.0))
        .with_float(8, 0.4)
        .with_boolean(1, false);
        let p = Preset::from_material("mine", &m);
        let dir = std::env::temp_dir().join(format!("smush_presets_{}", std::process::id()));
        let file = dir.join("presets.json");
        save_user(&file, std::slice::from_ref(&p)).unwrap();
        let back = load_user(&file).unwrap();
        assert_eq!(back, vec![p]);
        let mut other = Material::new(
            "b",
            ShaderLabel::new("SFX_PBS_010000000800826b", RenderPass::Sort),
        );
        back[0].apply(&mut other);
        assert_eq!(
            (other.vectors, other.floats, other.booleans),
            (m.vectors, m.floats, m.booleans)
        );
        assert_eq!(other.shader, m.shader);
        let _ = std::fs::remove_dir_all(dir);
    }
}
