//! Entry points from bytes, one per input format, shared by the `cargo fuzz` targets (`fuzz/`)
//! and the corpus replay test (`tests/integration/fuzz_corpus.rs`). Each runs the same code a
//! user's file goes through and returns `Err` for bad input; a panic, hang or unbounded
//! allocation in any of them is a bug.
//! The `Result<_, String>`s are on purpose: the harness only prints the error of whichever
//! loader ran, each of which keeps its own type.
use crate::load::model_folder::{to_scene, ModelFolder};
use ssbh_data::SsbhData;
use std::io::Cursor;
use std::path::Path;

/// The input kinds, named as the fuzz targets and the corpus folders are.
pub const KINDS: [&str; 13] = [
    "gltf",
    "numshb",
    "numdlb",
    "numatb",
    "nusktb",
    "nuhlpb",
    "adjb",
    "nuanmb",
    "nutexb",
    "matl_json",
    "wgsl",
    "stage_light",
    "presets",
];

/// Runs the entry point of `kind` on `data`; `Ok` or `Err` are both fine, the error text is
/// for humans. Unknown kinds are an `Err`. Strings on purpose: the fuzz harness and the corpus
/// replay only print the error of whichever loader ran, whose own type each one keeps.
pub fn run(kind: &str, data: &[u8]) -> Result<(), String> {
    match kind {
        "gltf" => gltf(data),
        "numshb" | "numdlb" | "numatb" | "nusktb" | "adjb" => ssbh(kind, data),
        "nuanmb" => nuanmb(data),
        "nuhlpb" => nuhlpb(data),
        "nutexb" => crate::load::nutexb::parse(data)
            .map(drop)
            .map_err(|e| e.to_string()),
        "matl_json" => matl_json(data),
        "wgsl" => wgsl(data),
        "stage_light" => stage_light(data),
        "presets" => presets(data),
        _ => Err(format!("unknown input kind '{kind}'")),
    }
}

/// A `.glb`/`.gltf` with embedded data only, through the whole loader.
pub fn gltf(data: &[u8]) -> Result<(), String> {
    // Named by what the bytes look like: a .glb must start with its tag, JSON text need not.
    let name = if data.starts_with(b"glTF") {
        "fuzz.glb"
    } else {
        "fuzz.gltf"
    };
    crate::load::gltf::load_bytes(Path::new(name), data, None)
        .map(drop)
        .map_err(|e| e.to_string())
}

/// Parsed as the model folder reads it, its error worded as the user sees it
/// (`ssbh_error::describe`, which walks binrw's error tree: fuzzed too).
fn read<T: SsbhData>(data: &[u8]) -> Result<T, String> {
    T::read(&mut Cursor::new(data))
        .map_err(|e| crate::ssbh_error::describe(e.as_ref(), data.len() as u64))
}

/// One model-folder file, parsed by ssbh_data and built into a scene next to a one-mesh
/// folder (so the mesh ↔ material ↔ skeleton code paths run on it).
pub fn ssbh(kind: &str, data: &[u8]) -> Result<(), String> {
    let mut folder = ModelFolder::default();
    match kind {
        "numshb" => folder.mesh = Some(read(data)?),
        "numdlb" => folder.modl = Some(read(data)?),
        "numatb" => {
            let matl: ssbh_data::matl_data::MatlData = read(data)?;
            // Saving converts back: run the round trip too.
            let materials: Vec<_> = matl
                .entries
                .iter()
                .map(crate::load::matl_json::from_entry)
                .collect();
            let _ = crate::load::matl_json::to_matl(&materials, Some(&matl));
            folder.matl = Some(matl);
        }
        "nusktb" => {
            let skel: ssbh_data::skel_data::SkelData = read(data)?;
            for b in &skel.bones {
                let _ = skel.calculate_world_transform(b);
            }
            folder.skel = Some(skel);
        }
        "adjb" => folder.adj = Some(read(data)?),
        _ => return Err(format!("unknown ssbh kind '{kind}'")),
    }
    let scene = to_scene(&folder);
    crate::load::ensure_drawable(&scene, Path::new("fuzz")).map_err(|e| e.to_string())
}

/// A `model.nuhlpb`, resolved against a chain of bones named after every bone it names and
/// applied to a pose, as an animated model's helper bones are.
pub fn nuhlpb(data: &[u8]) -> Result<(), String> {
    let hlpb: ssbh_data::hlpb_data::HlpbData = read(data)?;
    let mut names: Vec<String> = Vec::new();
    let mut add = |n: &str| {
        if !names.iter().any(|m| m == n) {
            names.push(n.to_string());
        }
    };
    for c in &hlpb.orient_constraints {
        add(&c.source_bone_name);
        add(&c.target_bone_name);
    }
    for c in &hlpb.aim_constraints {
        add(&c.aim_bone_name1);
        add(&c.target_bone_name1);
    }
    let mut skel =
        crate::anim::Skeleton::new(&chain_skeleton(&names)).map_err(|e| e.to_string())?;
    skel.set_helpers(&hlpb);
    let still = ssbh_data::anim_data::AnimData {
        major_version: 2,
        minor_version: 0,
        final_frame_index: 0.0,
        groups: Vec::new(),
    };
    let anim = crate::anim::Animation::from_data(&still).map_err(|e| e.to_string())?;
    let _ = skel.pose(&anim, 0.0);
    Ok(())
}

/// A model animation (`--anim`): validated as `Animation::from_file` does, then sampled at its
/// first, middle and last frames over a skeleton of the bones its tracks name.
pub fn nuanmb(data: &[u8]) -> Result<(), String> {
    let data = crate::ssbh_error::read_anim(data)?;
    let anim = crate::anim::Animation::from_data(&data).map_err(|e| e.to_string())?;
    let mut names: Vec<String> = Vec::new();
    for t in &anim.transforms {
        if !names.iter().any(|n| n == t.bone()) {
            names.push(t.bone().to_string());
        }
    }
    let skel = crate::anim::Skeleton::new(&chain_skeleton(&names)).map_err(|e| e.to_string())?;
    let last = anim.frame_count();
    for f in [0.0, last * 0.5, last] {
        let _ = skel.pose(&anim, f);
    }
    Ok(())
}

/// A stage's `light00.nuanmb`, read as `--stage-render` reads it (at frames 0 and 1).
pub fn stage_light(data: &[u8]) -> Result<(), String> {
    for frame in [0, 1] {
        let mut out = crate::load::stage::StageRender::default();
        crate::load::stage::lights_from_bytes(Path::new("light00.nuanmb"), data, frame, &mut out)
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The viewer's `presets.json`, read as it is at start-up.
pub fn presets(data: &[u8]) -> Result<(), String> {
    let text = std::str::from_utf8(data).map_err(|e| e.to_string())?;
    crate::app::presets::parse_user(Path::new("presets.json"), text)
        .map(drop)
        .map_err(|e| e.to_string())
}

/// Material JSON as `matl import` / `--materials` read it, converted to materials.
pub fn matl_json(data: &[u8]) -> Result<(), String> {
    let text = std::str::from_utf8(data).map_err(|e| e.to_string())?;
    let matl = crate::load::matl_floats::from_str(text).map_err(|e| e.to_string())?;
    crate::load::matl_json::check_labels(&matl)?;
    for e in &matl.entries {
        let m = crate::load::matl_json::from_entry(e);
        let _ = crate::load::matl_json::to_entry(&m, Some(e));
    }
    Ok(())
}

/// WGSL through the guard and naga's parser and validator, as `validate-shaders` runs it.
pub fn wgsl(data: &[u8]) -> Result<(), String> {
    let text = std::str::from_utf8(data).map_err(|e| e.to_string())?;
    crate::validate::wgsl_guard::validate_source(text)
}

/// A chain of bones named `names`, each one unit along X from its parent.
fn chain_skeleton(names: &[String]) -> ssbh_data::skel_data::SkelData {
    let bones = names
        .iter()
        .enumerate()
        .map(|(i, n)| ssbh_data::skel_data::BoneData {
            name: n.clone(),
            transform: glam::Mat4::from_translation(glam::Vec3::X * i as f32).to_cols_array_2d(),
            parent_index: i.checked_sub(1),
            billboard_type: ssbh_data::skel_data::BillboardType::Disabled,
        })
        .collect();
    ssbh_data::skel_data::SkelData {
        major_version: 1,
        minor_version: 0,
        bones,
    }
}
