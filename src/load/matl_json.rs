//! Materials in ssbh_data's `MatlData` form: the JSON of ssbh_data_json (`--materials FILE.json`)
//! and, later, `model.numatb`. Conversion keeps unmodelled parameters in `Material::extra`.
use crate::error::{Error, Result};
use crate::scene::params::{BOOLEAN_COUNT, FLOAT_COUNT, TEXTURE_COUNT, VECTOR_COUNT};
use crate::scene::{Material, Scene, ShaderLabel};
use glam::Vec4;
use ssbh_data::matl_data::{MatlData, MatlEntryData, ParamId};
use std::path::Path;

/// Index of a parameter within its group (CustomVector0–63 …), from its id in the game's table.
fn param_index(id: ParamId) -> Option<(char, usize)> {
    let v = id as u64;
    let r = |base: u64, n: usize, kind: char, offset: usize| {
        (v >= base && v < base + n as u64).then(|| (kind, offset + (v - base) as usize))
    };
    r(152, 20, 'v', 0)
        .or_else(|| r(315, 44, 'v', 20))
        .or_else(|| r(192, 20, 'f', 0))
        .or_else(|| r(232, 20, 'b', 0))
        .or_else(|| r(92, 16, 't', 0))
        .or_else(|| r(307, 4, 't', 16))
        .or_else(|| r(108, 16, 's', 0))
        .or_else(|| r(311, 4, 's', 16))
}

pub fn from_entry(e: &MatlEntryData) -> Material {
    let mut m = Material::new(&e.material_label, ShaderLabel::parse(&e.shader_label));
    let mut extra = MatlEntryData {
        material_label: e.material_label.clone(),
        shader_label: e.shader_label.clone(),
        blend_states: Vec::new(),
        floats: Vec::new(),
        booleans: Vec::new(),
        vectors: Vec::new(),
        rasterizer_states: Vec::new(),
        samplers: Vec::new(),
        textures: Vec::new(),
        uv_transforms: e.uv_transforms.clone(),
    };
    for p in &e.vectors {
        match param_index(p.param_id) {
            Some(('v', i)) if i < VECTOR_COUNT => {
                m.vectors[i] = Some(Vec4::new(p.data.x, p.data.y, p.data.z, p.data.w))
            }
            _ => extra.vectors.push(p.clone()),
        }
    }
    for p in &e.floats {
        match param_index(p.param_id) {
            Some(('f', i)) if i < FLOAT_COUNT => m.floats[i] = Some(p.data),
            _ => extra.floats.push(p.clone()),
        }
    }
    for p in &e.booleans {
        match param_index(p.param_id) {
            Some(('b', i)) if i < BOOLEAN_COUNT => m.booleans[i] = Some(p.data),
            _ => extra.booleans.push(p.clone()),
        }
    }
    for p in &e.textures {
        match param_index(p.param_id) {
            Some(('t', i)) if i < TEXTURE_COUNT => m.textures[i] = Some(p.data.clone()),
            _ => extra.textures.push(p.clone()),
        }
    }
    for p in &e.samplers {
        match param_index(p.param_id) {
            Some(('s', i)) if i < TEXTURE_COUNT => m.samplers[i] = Some(p.data.clone()),
            _ => extra.samplers.push(p.clone()),
        }
    }
    for p in &e.blend_states {
        if p.param_id == ParamId::BlendState0 {
            m.blend_state = Some(p.data.clone());
        } else {
            extra.blend_states.push(p.clone());
        }
    }
    for p in &e.rasterizer_states {
        if p.param_id == ParamId::RasterizerState0 {
            m.rasterizer_state = Some(p.data.clone());
        } else {
            extra.rasterizer_states.push(p.clone());
        }
    }
    m.extra = Some(extra);
    m
}

/// Reads an ssbh_data_json material file.
pub fn read_json(path: &Path) -> Result<MatlData> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::file(path, e))?;
    serde_json::from_str(&text)
        .map_err(|e| Error::file(path, format!("not an ssbh_data_json material file: {e}")))
}

/// `--materials FILE.json`: replaces the scene's materials by label. Labels not in the scene
/// are reported as warnings (and added, so a mesh renamed to them can use them).
pub fn apply_overrides(scene: &mut Scene, path: &Path) -> Result<usize> {
    let data = read_json(path)?;
    let mut replaced = 0;
    for e in &data.entries {
        let m = from_entry(e);
        match scene.material_index(&m.label) {
            Some(i) => {
                scene.materials[i] = m;
                replaced += 1;
            }
            None => {
                scene.warnings.push(format!(
                    "{}: material '{}' matches no material in {}",
                    path.display(),
                    m.label,
                    scene.name
                ));
                scene.materials.push(m);
            }
        }
    }
    Ok(replaced)
}
