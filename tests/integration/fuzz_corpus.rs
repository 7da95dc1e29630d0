//! Replays `fuzz/regressions/<kind>/*` — inputs that once crashed, hung or blew up a loader
//! (found by hand for issue 13 or by `cargo fuzz`) — through the same entry points as the
//! fuzz targets (`smush_viewer::load::fuzz`). Each must return, without a panic, quickly.
use smush_viewer::load::fuzz;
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
