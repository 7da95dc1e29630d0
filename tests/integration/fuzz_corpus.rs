//! Replays `fuzz/regressions/<kind>/*` — inputs that once crashed, hung or blew up a loader
//! (found by hand for issue 13 or by `cargo fuzz`) — through the same entry points as the
//! fuzz targets (`smush_viewer::fuzz`). Each must return, without a panic, quickly.
use smush_viewer::fuzz;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/regressions")
}

/// The most one input may take (the whole corpus stays within a few seconds).
const PER_INPUT: Duration = Duration::from_secs(2);

#[test]
fn every_regression_input_returns_without_a_panic() {
    let mut replayed = 0;
    let mut failures = Vec::new();
    for kind in fuzz::KINDS {
        let Ok(entries) = std::fs::read_dir(corpus_dir().join(kind)) else {
            continue;
        };
        let mut files: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
        files.sort();
        for file in files {
            let data = std::fs::read(&file).expect("read corpus file");
            let t = Instant::now();
            let outcome = std::panic::catch_unwind(|| fuzz::run(kind, &data));
            let took = t.elapsed();
            match outcome {
                Err(_) => failures.push(format!("{}: panicked", file.display())),
                Ok(_) if took > PER_INPUT => {
                    failures.push(format!("{}: took {took:?}", file.display()))
                }
                Ok(_) => {}
            }
            replayed += 1;
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
    assert!(replayed >= 10, "only {replayed} corpus files found");
}

/// The seeds of the two targets added for issue 25 reach the code they are for: a good light
/// file and both preset formats read, the broken ones fail with their reason.
#[test]
fn stage_light_and_presets_seeds_reach_their_readers() {
    let run = |kind: &str, file: &str| {
        let data = std::fs::read(corpus_dir().join(kind).join(file)).expect("seed");
        fuzz::run(kind, &data)
    };
    assert_eq!(run("stage_light", "two_frames.nuanmb"), Ok(()));
    let none = run("stage_light", "no_lights.nuanmb").unwrap_err();
    assert!(none.contains("no LightChr"), "{none}");
    let cut = run("stage_light", "cut_at_200.nuanmb").unwrap_err();
    assert!(cut.contains("truncated or damaged"), "{cut}");
    // Found by 30 minutes of the stage_light target: a version 1.2 file whose track names
    // a buffer it lacks panicked inside ssbh_data (an unwrap); both animation readers refuse
    // 1.2 now.
    for kind in ["stage_light", "nuanmb"] {
        let v12 = run(kind, "fuzz_v12_buffer_index.nuanmb").unwrap_err();
        assert!(v12.contains("version 1.2"), "{kind}: {v12}");
    }
    assert_eq!(run("presets", "old_format.json"), Ok(()));
    assert_eq!(run("presets", "ssbh_editor.json"), Ok(()));
    assert_eq!(run("presets", "empty_list.json"), Ok(()));
    assert!(run("presets", "not_json.json").is_err());
    let long = run("presets", "long_string.json").unwrap_err();
    assert!(
        long.len() < 1000,
        "the error quotes the 20 kB value whole: {}",
        long.len()
    );
}

#[test]
#[ignore = "writes the hand-made regression inputs into fuzz/regressions (run once)"]
fn write_hand_made_regressions() {
    let gltf = corpus_dir().join("gltf");
    std::fs::create_dir_all(&gltf).expect("dir");
    assert_eq!(crate::bad_input::panicking_gltfs(&gltf).len(), 5);
    let (mut v, bin) = crate::bad_input::quad_value();
    v["nodes"] = serde_json::json!([{"mesh": 0, "children": [1]}, {"children": [0]}]);
    crate::bad_input::write_value(&gltf.join("node_cycle.glb"), &v, &bin);
    let (mut v, bin) = crate::bad_input::quad_value();
    v["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = serde_json::json!(9);
    crate::bad_input::write_value(&gltf.join("position_out_of_range.glb"), &v, &bin);
    let wgsl = corpus_dir().join("wgsl");
    std::fs::create_dir_all(&wgsl).expect("dir");
    let expr = vec!["x"; 5000].join("+");
    std::fs::write(
        wgsl.join("sum_5000_terms.wgsl"),
        format!("fn f(x: f32) -> f32 {{ return {expr}; }}\n"),
    )
    .expect("write");
    let nested = format!("const c = {}1{};\n", "(".repeat(3000), ")".repeat(3000));
    std::fs::write(wgsl.join("nested_3000.wgsl"), nested).expect("write");
    let json = corpus_dir().join("matl_json");
    std::fs::create_dir_all(&json).expect("dir");
    for (name, text) in [
        (
            "null_value.json",
            r#"{"major_version":1,"minor_version":6,"entries":[{"material_label":"a","shader_label":"SFX_PBS_0100000008008269_opaque","blend_states":[],"floats":[{"param_id":"CustomFloat8","data":null}],"booleans":[],"vectors":[],"rasterizer_states":[],"samplers":[],"textures":[]}]}"#,
        ),
        (
            "duplicate_labels.json",
            r#"{"major_version":1,"minor_version":6,"entries":[{"material_label":"a","shader_label":"x","blend_states":[],"floats":[],"booleans":[],"vectors":[],"rasterizer_states":[],"samplers":[],"textures":[]},{"material_label":"a","shader_label":"x","blend_states":[],"floats":[],"booleans":[],"vectors":[],"rasterizer_states":[],"samplers":[],"textures":[]}]}"#,
        ),
        (
            "no_entries.json",
            r#"{"major_version":1,"minor_version":6,"entries":[]}"#,
        ),
    ] {
        std::fs::write(json.join(name), text).expect("write");
    }
}

#[test]
#[ignore = "writes the hand-made nuhlpb inputs into fuzz/regressions (run once)"]
fn write_nuhlpb_regressions() {
    use ssbh_data::hlpb_data::{AimConstraintData, HlpbData, OrientConstraintData};
    use ssbh_data::{Vector3, Vector4};
    let dir = corpus_dir().join("nuhlpb");
    std::fs::create_dir_all(&dir).expect("dir");
    let nan = f32::NAN;
    // A bone aiming at itself along a NaN axis, one following itself with NaN and huge
    // weights, and one constraint naming no bone.
    let hlpb = HlpbData {
        major_version: 1,
        minor_version: 0,
        aim_constraints: vec![AimConstraintData {
            name: "aim_self".into(),
            aim_bone_name1: "A".into(),
            aim_bone_name2: "A".into(),
            aim_type1: "DEFAULT".into(),
            aim_type2: "DEFAULT".into(),
            target_bone_name1: "A".into(),
            target_bone_name2: "A".into(),
            unk1: 0,
            unk2: 1,
            aim: Vector3::new(nan, 0.0, 0.0),
            up: Vector3::new(0.0, nan, 0.0),
            quat1: Vector4::new(nan, nan, nan, nan),
            quat2: Vector4::new(0.0, 0.0, 0.0, 0.0),
        }],
        orient_constraints: vec![
            OrientConstraintData {
                name: "orient_self".into(),
                parent_bone_name1: "".into(),
                parent_bone_name2: "".into(),
                source_bone_name: "B".into(),
                target_bone_name: "B".into(),
                unk_type: 7,
                constraint_axes: Vector3::new(1e30, -1e30, nan),
                quat1: Vector4::new(0.0, 0.0, 0.0, 0.0),
                quat2: Vector4::new(nan, 0.0, 0.0, 1.0),
                range_min: Vector3::new(nan, nan, nan),
                range_max: Vector3::new(-1.0, -1.0, -1.0),
            },
            OrientConstraintData {
                name: "orient_big".into(),
                parent_bone_name1: "".into(),
                parent_bone_name2: "".into(),
                source_bone_name: "A".into(),
                target_bone_name: "C".into(),
                unk_type: 1,
                constraint_axes: Vector3::new(1e30, 1e30, 1e30),
                quat1: Vector4::new(0.0, 0.0, 0.0, 1.0),
                quat2: Vector4::new(0.0, 0.0, 0.0, 1.0),
                range_min: Vector3::new(-180.0, -180.0, -180.0),
                range_max: Vector3::new(180.0, 180.0, 180.0),
            },
        ],
    };
    let path = dir.join("nan_and_self_constraints.nuhlpb");
    hlpb.write_to_file(&path).expect("write");
    let bytes = std::fs::read(&path).expect("read");
    std::fs::write(dir.join("truncated.nuhlpb"), &bytes[..bytes.len() / 2]).expect("write");
}

#[test]
#[ignore = "writes the stage-light and presets seeds into fuzz/regressions (run once)"]
fn write_stage_light_and_presets_seeds() {
    use smush_viewer::load::sample_folder::{write_stage_render_frames, SampleLight};
    let lights = corpus_dir().join("stage_light");
    std::fs::create_dir_all(&lights).expect("dir");
    let tmp = crate::common::temp_dir("stage_light_seed");
    let light = |yaw: f32| SampleLight {
        rotation: glam::Quat::from_rotation_y(yaw).to_array(),
        color: [1.0, 0.9, 0.8, 1.0],
        intensity: 2.0,
    };
    write_stage_render_frames(
        &tmp,
        &[light(0.0), light(1.0)],
        &crate::folder_cli::cube([1, 2, 3, 255]),
        &smush_viewer::load::lut::identity(),
    )
    .expect("stage folder");
    let bytes = std::fs::read(tmp.join("light/light00.nuanmb")).expect("light file");
    std::fs::write(lights.join("two_frames.nuanmb"), &bytes).expect("write");
    std::fs::write(lights.join("cut_at_200.nuanmb"), &bytes[..200]).expect("write");
    let anim = crate::common::temp_dir("stage_light_seed_anim");
    let model_anim = smush_viewer::load::sample_animated::write_animated(&anim).expect("anim");
    std::fs::copy(model_anim, lights.join("no_lights.nuanmb")).expect("copy");

    let presets = corpus_dir().join("presets");
    std::fs::create_dir_all(&presets).expect("dir");
    let long = "x".repeat(20_000);
    for (name, text) in [
        ("empty_list.json", "[]".to_string()),
        (
            "old_format.json",
            r#"[{"name":"shiny","shader":null,"vectors":{"13":[1.0,0.5,0.25,1.0]},"floats":{"8":0.4},"booleans":{"1":true}}]"#.to_string(),
        ),
        (
            "ssbh_editor.json",
            r#"{"major_version":1,"minor_version":6,"entries":[{"material_label":"metal","shader_label":"","blend_states":[],"floats":[{"param_id":"CustomFloat8","data":0.7}],"booleans":[],"vectors":[{"param_id":"CustomVector13","data":{"x":1.0,"y":1.0,"z":1.0,"w":1.0}}],"rasterizer_states":[],"samplers":[],"textures":[]}]}"#.to_string(),
        ),
        ("not_json.json", "{\"entries\": [".to_string()),
        ("long_string.json", format!("{{\"entries\": \"{long}\"}}")),
    ] {
        std::fs::write(presets.join(name), text).expect("write");
    }
}
