//! Non-finite numbers in material JSON. JSON has no NaN or infinity: serde_json writes them as
//! `null`, which no reader (ssbh_data_json included) accepts back. Here they are the strings
//! `"NaN"`, `"inf"` and `"-inf"` (Rust's own spelling) wherever a material number goes —
//! CustomFloat values, CustomVector x/y/z/w, sampler LOD bias and border colour, rasterizer
//! depth bias, UV transforms. `matl export` writes them so and every material JSON reader here
//! (`matl import`, `--materials`) reads them back, so such a file round-trips unchanged.
use serde_json::Value;
use ssbh_data::matl_data::MatlData;
use std::collections::HashMap;

/// Every material number with its JSON pointer (`/entries/0/vectors/2/data/x`).
fn float_fields(data: &mut MatlData) -> Vec<(String, &mut f32)> {
    let mut out = Vec::new();
    for (e, entry) in data.entries.iter_mut().enumerate() {
        for (i, p) in entry.floats.iter_mut().enumerate() {
            out.push((format!("/entries/{e}/floats/{i}/data"), &mut p.data));
        }
        for (i, p) in entry.vectors.iter_mut().enumerate() {
            let v = &mut p.data;
            for (k, f) in [
                ("x", &mut v.x),
                ("y", &mut v.y),
                ("z", &mut v.z),
                ("w", &mut v.w),
            ] {
                out.push((format!("/entries/{e}/vectors/{i}/data/{k}"), f));
            }
        }
        for (i, p) in entry.samplers.iter_mut().enumerate() {
            let base = format!("/entries/{e}/samplers/{i}/data");
            let s = &mut p.data;
            out.push((format!("{base}/lod_bias"), &mut s.lod_bias));
            let c = &mut s.border_color;
            for (k, f) in [
                ("r", &mut c.r),
                ("g", &mut c.g),
                ("b", &mut c.b),
                ("a", &mut c.a),
            ] {
                out.push((format!("{base}/border_color/{k}"), f));
            }
        }
        for (i, p) in entry.rasterizer_states.iter_mut().enumerate() {
            let f = &mut p.data.depth_bias;
            out.push((
                format!("/entries/{e}/rasterizer_states/{i}/data/depth_bias"),
                f,
            ));
        }
        for (i, p) in entry.uv_transforms.iter_mut().enumerate() {
            let t = &mut p.data;
            let base = format!("/entries/{e}/uv_transforms/{i}/data");
            for (k, f) in [
                ("scale_u", &mut t.scale_u),
                ("scale_v", &mut t.scale_v),
                ("rotation", &mut t.rotation),
                ("translate_u", &mut t.translate_u),
                ("translate_v", &mut t.translate_v),
            ] {
                out.push((format!("{base}/{k}"), f));
            }
        }
    }
    out
}

/// Whether a pointer names a material number (the positions [`float_fields`] lists).
fn is_float_pointer(pointer: &str) -> bool {
    let s: Vec<&str> = pointer.split('/').collect();
    match s.as_slice() {
        ["", "entries", _, "floats", _, "data"] => true,
        ["", "entries", _, "vectors", _, "data", k] => ["x", "y", "z", "w"].contains(k),
        ["", "entries", _, "samplers", _, "data", "lod_bias"] => true,
        ["", "entries", _, "samplers", _, "data", "border_color", k] => {
            ["r", "g", "b", "a"].contains(k)
        }
        ["", "entries", _, "rasterizer_states", _, "data", "depth_bias"] => true,
        ["", "entries", _, "uv_transforms", _, "data", _] => true,
        _ => false,
    }
}

fn spelling(f: f32) -> &'static str {
    if f.is_nan() {
        "NaN"
    } else if f > 0.0 {
        "inf"
    } else {
        "-inf"
    }
}

/// The three spellings [`to_value`] writes, and only those (the README's rule).
fn parse_special(s: &str) -> Option<f32> {
    match s {
        "NaN" => Some(f32::NAN),
        "inf" => Some(f32::INFINITY),
        "-inf" => Some(f32::NEG_INFINITY),
        _ => None,
    }
}

/// Another spelling of a non-finite number (`nan`, `Infinity`, `+inf`, …): refused with the
/// spelling to use, rather than read one way here and another by other tools.
fn near_special(s: &str) -> Option<&'static str> {
    match s.to_ascii_lowercase().trim() {
        "nan" | "+nan" | "-nan" => Some("NaN"),
        "inf" | "+inf" | "infinity" | "+infinity" => Some("inf"),
        "-inf" | "-infinity" => Some("-inf"),
        _ => None,
    }
}

/// Why material JSON cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum FloatsError {
    #[error(transparent)]
    Json(#[from] serde_json::Error),
    #[error("{found:?} at {pointer}: write a non-finite number exactly as \"NaN\", \"inf\" or \"-inf\" (here {want:?})")]
    Spelling {
        found: String,
        pointer: String,
        want: &'static str,
    },
}

/// The JSON of `data`, non-finite numbers as strings.
pub fn to_value(data: &MatlData) -> serde_json::Result<Value> {
    let mut value = serde_json::to_value(data)?;
    let mut copy = data.clone();
    for (pointer, f) in float_fields(&mut copy) {
        if !f.is_finite() {
            if let Some(slot) = value.pointer_mut(&pointer) {
                *slot = Value::String(spelling(*f).to_string());
            }
        }
    }
    Ok(value)
}

/// Parses material JSON, reading `"NaN"`, `"inf"`, `"-inf"` where a number goes (another
/// spelling is an error); each non-finite value read is logged as a warning (the game draws
/// such a material black, white or not at all).
pub fn from_str(text: &str) -> Result<MatlData, FloatsError> {
    let mut value: Value = serde_json::from_str(text)?;
    let mut specials = HashMap::new();
    let mut misspelt = None;
    collect_specials(&mut value, &mut String::new(), &mut specials, &mut misspelt);
    if let Some(e) = misspelt {
        return Err(e);
    }
    if let Some(first) = specials.keys().min() {
        log::warn!(
            "{} non-finite material value(s) (the first at {first}): the game shades them \
             black, white or not at all",
            specials.len()
        );
    }
    let mut data: MatlData = serde_json::from_value(value)?;
    for (pointer, f) in float_fields(&mut data) {
        if let Some(v) = specials.get(&pointer) {
            *f = *v;
        }
    }
    Ok(data)
}

/// Replaces special strings at number positions by 0 (patched after parsing); the first
/// misspelt one goes to `misspelt`.
fn collect_specials(
    v: &mut Value,
    pointer: &mut String,
    out: &mut HashMap<String, f32>,
    misspelt: &mut Option<FloatsError>,
) {
    let len = pointer.len();
    match v {
        Value::String(s) if is_float_pointer(pointer) => {
            if let Some(f) = parse_special(s) {
                out.insert(pointer.clone(), f);
                *v = Value::from(0.0);
            } else if let (Some(want), None) = (near_special(s), &misspelt) {
                *misspelt = Some(FloatsError::Spelling {
                    found: crate::limits::excerpt(s, 40),
                    pointer: pointer.clone(),
                    want,
                });
            }
        }
        Value::Array(items) => {
            for (i, item) in items.iter_mut().enumerate() {
                pointer.push_str(&format!("/{i}"));
                collect_specials(item, pointer, out, misspelt);
                pointer.truncate(len);
            }
        }
        Value::Object(map) => {
            for (k, item) in map.iter_mut() {
                pointer.push('/');
                pointer.push_str(k);
                collect_specials(item, pointer, out, misspelt);
                pointer.truncate(len);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ssbh_data::matl_data::{MatlEntryData, ParamData, ParamId};

    #[test]
    fn non_finite_values_round_trip_and_labels_named_nan_stay_text() {
        let entry = MatlEntryData {
            material_label: "NaN".into(),
            shader_label: "SFX_PBS_0100000008008269_opaque".into(),
            blend_states: Vec::new(),
            floats: vec![ParamData::new(ParamId::CustomFloat8, f32::INFINITY)],
            booleans: Vec::new(),
            vectors: vec![ParamData::new(
                ParamId::CustomVector0,
                ssbh_data::Vector4::new(f32::NAN, f32::NEG_INFINITY, 1e38, 0.5),
            )],
            rasterizer_states: Vec::new(),
            samplers: Vec::new(),
            textures: Vec::new(),
            uv_transforms: Vec::new(),
        };
        let data = MatlData {
            major_version: 1,
            minor_version: 6,
            entries: vec![entry],
        };
        let text = serde_json::to_string(&to_value(&data).expect("json")).expect("text");
        assert!(!text.contains("null"), "{text}");
        assert!(
            text.contains(r#""x":"NaN""#) && text.contains(r#""y":"-inf""#),
            "{text}"
        );
        let back = from_str(&text).expect("parse");
        let (e, v) = (&back.entries[0], back.entries[0].vectors[0].data);
        assert_eq!(e.material_label, "NaN");
        assert!(v.x.is_nan() && v.y == f32::NEG_INFINITY && v.z == 1e38 && v.w == 0.5);
        assert_eq!(e.floats[0].data, f32::INFINITY);
    }

    #[test]
    fn only_the_three_documented_spellings_are_read() {
        let doc = |x: &str| {
            format!(
                r#"{{"major_version":1,"minor_version":6,"entries":[{{"material_label":"a",
                "shader_label":"SFX_PBS_0100000008008269_opaque","blend_states":[],
                "floats":[{{"param_id":"CustomFloat8","data":{x}}}],"booleans":[],"vectors":[],
                "rasterizer_states":[],"samplers":[],"textures":[],"uv_transforms":[]}}]}}"#
            )
        };
        for (ok, want) in [
            ("\"NaN\"", f32::NAN),
            ("\"inf\"", f32::INFINITY),
            ("\"-inf\"", f32::NEG_INFINITY),
        ] {
            let d = from_str(&doc(ok)).expect(ok);
            let got = d.entries[0].floats[0].data;
            assert!(
                got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                "{ok}"
            );
        }
        for (bad, want) in [
            ("\"nan\"", "NaN"),
            ("\"Infinity\"", "inf"),
            ("\"+inf\"", "inf"),
            ("\"-Infinity\"", "-inf"),
        ] {
            let e = from_str(&doc(bad)).expect_err(bad).to_string();
            assert!(
                e.contains(want) && e.contains("/entries/0/floats/0/data"),
                "{bad}: {e}"
            );
        }
    }
}
