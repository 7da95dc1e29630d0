//! Materials in ssbh_data's `MatlData` form: the JSON of ssbh_data_json (`--materials FILE.json`,
//! `matl export|import`) and `model.numatb`. Conversion keeps unmodelled parameters in
//! `Material::extra`; [`to_entry`] is the reverse, for saving.
use crate::error::{Error, Result};
use crate::scene::params::{BOOLEAN_COUNT, FLOAT_COUNT, TEXTURE_COUNT, VECTOR_COUNT};
use crate::scene::{Material, Scene, ShaderLabel};
use glam::Vec4;
use ssbh_data::matl_data::{MatlData, MatlEntryData, ParamData, ParamId};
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

/// The id of CustomVector/CustomFloat/CustomBoolean/Texture/Sampler `index` (kinds as in
/// [`param_index`]: 'v', 'f', 'b', 't', 's'), through ParamId's serde names.
fn param_id(kind: char, index: usize) -> Option<ParamId> {
    let name = match kind {
        'v' => format!("CustomVector{index}"),
        'f' => format!("CustomFloat{index}"),
        'b' => format!("CustomBoolean{index}"),
        't' => format!("Texture{index}"),
        's' => format!("Sampler{index}"),
        _ => return None,
    };
    serde_json::from_value(serde_json::Value::String(name)).ok()
}

/// Merges the typed values with the unmodelled ones, ordered as in `original` (parameters it
/// lacks go last, by id) so that saving an untouched material writes it back unchanged.
fn merged<T: Clone>(
    typed: Vec<ParamData<T>>,
    extra: &[ParamData<T>],
    original: &[ParamData<T>],
) -> Vec<ParamData<T>> {
    let mut all: Vec<ParamData<T>> = typed;
    all.extend(extra.iter().cloned());
    all.sort_by_key(|p| {
        (
            original
                .iter()
                .position(|o| o.param_id == p.param_id)
                .unwrap_or(usize::MAX),
            p.param_id as u64,
        )
    });
    all
}

/// The typed parameters of one kind that are set, with their ids.
fn typed<T>(kind: char, n: usize, get: impl Fn(usize) -> Option<T>) -> Vec<ParamData<T>> {
    (0..n)
        .filter_map(|i| {
            Some(ParamData {
                param_id: param_id(kind, i)?,
                data: get(i)?,
            })
        })
        .collect()
}

/// The reverse of [`from_entry`]: the material as ssbh_data writes it. `original` (the entry
/// read from disk, when there is one) only fixes the order of the parameters.
pub fn to_entry(m: &Material, original: Option<&MatlEntryData>) -> MatlEntryData {
    let empty = MatlEntryData {
        material_label: String::new(),
        shader_label: String::new(),
        blend_states: Vec::new(),
        floats: Vec::new(),
        booleans: Vec::new(),
        vectors: Vec::new(),
        rasterizer_states: Vec::new(),
        samplers: Vec::new(),
        textures: Vec::new(),
        uv_transforms: Vec::new(),
    };
    let extra = m.extra.as_ref().unwrap_or(&empty);
    let orig = original.unwrap_or(&empty);
    let vectors = typed('v', VECTOR_COUNT, |i| {
        m.vectors[i].map(|v| ssbh_data::Vector4::new(v.x, v.y, v.z, v.w))
    });
    let floats = typed('f', FLOAT_COUNT, |i| m.floats[i]);
    let booleans = typed('b', BOOLEAN_COUNT, |i| m.booleans[i]);
    let textures = typed('t', TEXTURE_COUNT, |i| m.textures[i].clone());
    let samplers = typed('s', TEXTURE_COUNT, |i| m.samplers[i].clone());
    let blend = m
        .blend_state
        .clone()
        .map(|data| ParamData {
            param_id: ParamId::BlendState0,
            data,
        })
        .into_iter()
        .collect();
    let raster = m
        .rasterizer_state
        .clone()
        .map(|data| ParamData {
            param_id: ParamId::RasterizerState0,
            data,
        })
        .into_iter()
        .collect();
    MatlEntryData {
        material_label: m.label.clone(),
        shader_label: m.shader.to_label(),
        blend_states: merged(blend, &extra.blend_states, &orig.blend_states),
        floats: merged(floats, &extra.floats, &orig.floats),
        booleans: merged(booleans, &extra.booleans, &orig.booleans),
        vectors: merged(vectors, &extra.vectors, &orig.vectors),
        rasterizer_states: merged(raster, &extra.rasterizer_states, &orig.rasterizer_states),
        samplers: merged(samplers, &extra.samplers, &orig.samplers),
        textures: merged(textures, &extra.textures, &orig.textures),
        uv_transforms: merged(Vec::new(), &extra.uv_transforms, &orig.uv_transforms),
    }
}

/// The scene's materials as `MatlData`; `original` (the file they came from) keeps each
/// material's parameter order and the file version.
pub fn to_matl(materials: &[Material], original: Option<&MatlData>) -> MatlData {
    MatlData {
        major_version: original.map(|o| o.major_version).unwrap_or(1),
        minor_version: original.map(|o| o.minor_version).unwrap_or(6),
        entries: materials
            .iter()
            .map(|m| {
                let orig =
                    original.and_then(|o| o.entries.iter().find(|e| e.material_label == m.label));
                to_entry(m, orig)
            })
            .collect(),
    }
}

/// Writes an ssbh_data_json material file (pretty JSON), atomically. Non-finite numbers are
/// written as `"NaN"`, `"inf"`, `"-inf"` ([`super::matl_floats`]).
pub fn write_json(path: &Path, data: &MatlData) -> Result<()> {
    let text = super::matl_floats::to_value(data)
        .and_then(|v| serde_json::to_string_pretty(&v))
        .map_err(|e| Error::file(path, e))?;
    crate::load::save::write_atomic(path, text.as_bytes())
}

/// Reads an ssbh_data_json material file (non-finite numbers as in [`write_json`]).
pub fn read_json(path: &Path) -> Result<MatlData> {
    let text = crate::limits::MATERIAL_JSON.read_text(path)?;
    parse_json(path, &text)
}

/// [`read_json`] of the file's text (`path` names it in messages). Costs no I/O.
pub fn parse_json(path: &Path, text: &str) -> Result<MatlData> {
    super::matl_floats::from_str(text).map_err(|e| {
        // serde quotes a bad value whole (a 1 MB string): quote the start of it.
        let e = crate::limits::excerpt(&e.to_string(), 300);
        Error::file(path, format!("not an ssbh_data_json material file: {e}"))
    })
}

/// Reads a material file and checks its labels ([`check_labels`]): what `matl import` and
/// `--materials` accept.
pub fn read_json_checked(path: &Path) -> Result<MatlData> {
    let data = read_json(path)?;
    check_labels(&data).map_err(|e| super::LoadError::invalid(path, e))?;
    Ok(data)
}

/// Material labels must be non-empty and unique (the game and this tool would each pick a
/// different one of two equal labels), and a file must hold at least one material. The rule is
/// ours (no foreign cause): the reason text becomes `LoadError::Invalid` with the path.
pub fn check_labels(data: &MatlData) -> std::result::Result<(), String> {
    if data.entries.is_empty() {
        return Err("no materials (entries is empty)".to_string());
    }
    let mut seen = std::collections::HashSet::new();
    for (i, e) in data.entries.iter().enumerate() {
        if e.material_label.trim().is_empty() {
            return Err(format!("entry {i} has an empty material_label"));
        }
        if !seen.insert(e.material_label.as_str()) {
            return Err(format!(
                "material_label '{}' is used more than once (entry {i}); labels must be unique",
                e.material_label
            ));
        }
    }
    Ok(())
}

/// `--materials FILE.json`: replaces the scene's materials by label. Labels not in the scene
/// are reported as warnings (and added, so a mesh renamed to them can use them).
pub fn apply_overrides(scene: &mut Scene, path: &Path) -> Result<usize> {
    let data = read_json_checked(path)?;
    let mut replaced = 0;
    for e in &data.entries {
        let m = from_entry(e);
        match scene.material_index(&m.label) {
            Some(i) => {
                let had = scene.materials[i].vectors.iter().flatten().count();
                if e.vectors.is_empty() && had > 0 {
                    scene.warnings.push(format!(
                        "{}: material '{}' has an empty `vectors` list (the model's has {had}): \
                         every CustomVector reads zero",
                        path.display(),
                        m.label
                    ));
                }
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
