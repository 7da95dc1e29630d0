//! Saving materials. Behind [`MaterialSaver`] so the model-folder work (issue 4, `model.numatb`)
//! can plug in its writer; for now every document saves its materials as ssbh_data_json
//! (`<model>.materials.json` beside the model, the format `render --materials` reads).
//! Writes a temporary file in the same folder, then renames; the first save keeps the old file
//! as `*.bak`. Parameters the editor does not model (`Material::extra`) are written back.
use crate::error::{Error, Result};
use crate::scene::Material;
use ssbh_data::matl_data::{
    BlendStateParam, BooleanParam, FloatParam, MatlData, MatlEntryData, ParamId,
    RasterizerStateParam, SamplerParam, TextureParam, Vector4Param,
};
use std::path::{Path, PathBuf};

pub trait MaterialSaver {
    /// Writes the materials of the model at `model` (or of a demo scene with no path) and
    /// returns the file written.
    fn save(&self, model: Option<&Path>, materials: &[Material]) -> Result<PathBuf>;
}

/// The default saver: `<model>.materials.json`, or `demo.materials.json` in the working folder.
pub struct JsonSaver;

impl MaterialSaver for JsonSaver {
    fn save(&self, model: Option<&Path>, materials: &[Material]) -> Result<PathBuf> {
        let path = json_path(model);
        let data = MatlData {
            major_version: 1,
            minor_version: 6,
            entries: materials.iter().map(to_entry).collect::<Result<_>>()?,
        };
        let text = serde_json::to_string_pretty(&data).map_err(|e| Error::file(&path, e))?;
        write_atomic(&path, text.as_bytes())?;
        Ok(path)
    }
}

/// Where [`JsonSaver`] writes for a model.
pub fn json_path(model: Option<&Path>) -> PathBuf {
    match model {
        Some(m) if m.is_dir() => m.join("materials.json"),
        Some(m) => {
            let stem = m
                .file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_default();
            m.with_file_name(format!("{stem}.materials.json"))
        }
        None => PathBuf::from("demo.materials.json"),
    }
}

/// Temp file in the same folder + rename; the original is kept once as `*.bak`.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    std::fs::write(&tmp, bytes).map_err(|e| Error::file(&tmp, e))?;
    let bak = path.with_file_name(format!("{name}.bak"));
    if path.exists() && !bak.exists() {
        std::fs::copy(path, &bak).map_err(|e| Error::file(&bak, e))?;
    }
    std::fs::rename(&tmp, path).map_err(|e| Error::file(path, e))
}

fn param_id(name: String) -> Result<ParamId> {
    serde_json::from_value(serde_json::Value::String(name.clone()))
        .map_err(|e| Error::Other(format!("no game parameter id for {name}: {e}")))
}

/// The ssbh_data entry of a material: the typed parameters plus the kept `extra` ones.
pub fn to_entry(m: &Material) -> Result<MatlEntryData> {
    let extra = m.extra.clone();
    let mut e = MatlEntryData {
        material_label: m.label.clone(),
        shader_label: m.shader.to_label(),
        blend_states: Vec::new(),
        floats: Vec::new(),
        booleans: Vec::new(),
        vectors: Vec::new(),
        rasterizer_states: Vec::new(),
        samplers: Vec::new(),
        textures: Vec::new(),
        uv_transforms: extra
            .as_ref()
            .map(|x| x.uv_transforms.clone())
            .unwrap_or_default(),
    };
    if let Some(b) = &m.blend_state {
        e.blend_states.push(BlendStateParam {
            param_id: ParamId::BlendState0,
            data: b.clone(),
        });
    }
    if let Some(r) = &m.rasterizer_state {
        e.rasterizer_states.push(RasterizerStateParam {
            param_id: ParamId::RasterizerState0,
            data: r.clone(),
        });
    }
    for (i, v) in m.vectors.iter().enumerate() {
        if let Some(v) = v {
            e.vectors.push(Vector4Param {
                param_id: param_id(format!("CustomVector{i}"))?,
                data: ssbh_data::Vector4::new(v.x, v.y, v.z, v.w),
            });
        }
    }
    for (i, v) in m.floats.iter().enumerate() {
        if let Some(v) = v {
            e.floats.push(FloatParam {
                param_id: param_id(format!("CustomFloat{i}"))?,
                data: *v,
            });
        }
    }
    for (i, v) in m.booleans.iter().enumerate() {
        if let Some(v) = v {
            e.booleans.push(BooleanParam {
                param_id: param_id(format!("CustomBoolean{i}"))?,
                data: *v,
            });
        }
    }
    for (i, t) in m.textures.iter().enumerate() {
        if let Some(t) = t {
            e.textures.push(TextureParam {
                param_id: param_id(format!("Texture{i}"))?,
                data: t.clone(),
            });
        }
    }
    for (i, s) in m.samplers.iter().enumerate() {
        if let Some(s) = s {
            e.samplers.push(SamplerParam {
                param_id: param_id(format!("Sampler{i}"))?,
                data: s.clone(),
            });
        }
    }
    if let Some(x) = extra {
        e.blend_states.extend(x.blend_states);
        e.rasterizer_states.extend(x.rasterizer_states);
        e.vectors.extend(x.vectors);
        e.floats.extend(x.floats);
        e.booleans.extend(x.booleans);
        e.textures.extend(x.textures);
        e.samplers.extend(x.samplers);
    }
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::matl_json::from_entry;
    use crate::scene::{RenderPass, ShaderLabel};
    use glam::Vec4;

    #[test]
    fn entries_round_trip_through_ssbh_data() {
        let m = Material::new(
            "skin",
            ShaderLabel::new("SFX_PBS_010000000800826b", RenderPass::Sort),
        )
        .with_vector(13, Vec4::new(1.0, 0.5, 0.25, 1.0))
        .with_vector(30, Vec4::new(0.5, 1.0, 0.0, 0.0))
        .with_float(8, 0.4)
        .with_boolean(1, true)
        .with_texture(crate::scene::params::TextureSlot::Prm, "def_prm");
        let back = from_entry(&to_entry(&m).unwrap());
        assert_eq!(back.vectors, m.vectors);
        assert_eq!(back.floats, m.floats);
        assert_eq!(back.booleans, m.booleans);
        assert_eq!(back.textures, m.textures);
        assert_eq!(back.shader, m.shader);
    }
}
