//! Issue 25, item 6: messages that point the right way. Each test failed before its fix (the
//! old text is quoted in each).
use crate::common::temp_dir;
use crate::hostile_input::{run, stderr, with_model, SMALL};
use smush_viewer::load::sample_animated::write_animated;
use ssbh_data::skel_data::SkelData;

// Before: "the image is one flat colour: the model is outside the view (check --camera…)",
// and `check` said nothing.
#[test]
fn a_zero_bone_is_named_by_render_and_check() {
    let dir = temp_dir("zero_bone");
    let model = dir.join("model");
    let anim = write_animated(&model).unwrap();
    let skel_path = model.join("model.nusktb");
    let mut skel = SkelData::from_file(&skel_path).unwrap();
    let name = skel.bones[0].name.clone();
    skel.bones[0].transform = [[0.0; 4]; 4];
    skel.write_to_file(&skel_path).unwrap();

    let out = run(|c| {
        // Posed, every vertex follows a bone that cannot be inverted.
        c.arg("render")
            .arg(&model)
            .arg("--anim")
            .arg(&anim)
            .args(["--frame", "1", "-o"])
            .arg(dir.join("z.png"))
            .args(SMALL)
    });
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains(&format!("'{name}'")), "{err}");
    assert!(err.contains("zero or singular"), "{err}");
    assert!(!err.contains("outside the view"), "{err}");

    let out = run(|c| c.arg("check").arg(&model));
    let text = String::from_utf8_lossy(&out.stdout).into_owned() + &stderr(&out);
    assert!(text.contains("[degenerate-bone]"), "{text}");
    assert!(text.contains(&name), "{text}");
}

// Before: "the model is outside the view" for a JSON whose entries have `"vectors": []`.
#[test]
fn an_empty_vectors_list_is_named() {
    let (dir, model) = with_model("empty_vectors");
    let json = dir.join("m.json");
    let out = run(|c| c.args(["matl", "export"]).arg(&model).arg("-o").arg(&json));
    assert!(out.status.success(), "{}", stderr(&out));
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    for e in v["entries"].as_array_mut().unwrap() {
        e["vectors"] = serde_json::json!([]);
    }
    std::fs::write(&json, v.to_string()).unwrap();
    let out = run(|c| {
        c.arg("render")
            .arg(&model)
            .arg("--materials")
            .arg(&json)
            .arg("-o")
            .arg(dir.join("e.png"))
            .args(SMALL)
    });
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("empty `vectors` list"), "{err}");
    assert!(err.contains("lacks CustomVector"), "{err}");
    assert!(!err.contains("outside the view"), "{err}");
}

// Before: "aaaa…: no such file or directory".
#[test]
fn an_overlong_path_says_it_is_too_long() {
    let long = "a".repeat(5000);
    let out = run(|c| c.arg("render").arg(&long).arg("-o").arg("/tmp/never.png"));
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("the path is too long"), "{err}");
    assert!(!err.contains("no such file"), "{err}");
}

// Before: "cannot read: no variants matched at 0x10 (bad magic at 0x10: [76, 84, 65, 77])",
// the right magic, quoted from the first format variant tried.
#[test]
fn a_truncated_numatb_or_nuanmb_says_truncated() {
    let (dir, model) = with_model("truncated_ssbh");
    let matl = model.join("model.numatb");
    let bytes = std::fs::read(&matl).unwrap();
    std::fs::write(&matl, &bytes[..300]).unwrap();
    let out = run(|c| c.arg("check").arg(&model));
    let text = String::from_utf8_lossy(&out.stdout).into_owned() + &stderr(&out);
    assert!(
        text.contains("truncated or damaged: a read in its Matl V16 data goes past the end of the file (300 bytes)"),
        "{text}"
    );
    assert!(!text.contains("bad magic"), "{text}");

    let anim_dir = dir.join("anim");
    let anim = write_animated(&anim_dir).unwrap();
    let bytes = std::fs::read(&anim).unwrap();
    std::fs::write(&anim, &bytes[..200]).unwrap();
    let out = run(|c| c.arg("check").arg(&anim_dir).arg("--anim").arg(&anim));
    let text = String::from_utf8_lossy(&out.stdout).into_owned() + &stderr(&out);
    assert!(text.contains("truncated or damaged"), "{text}");
    assert!(text.contains("(200 bytes)"), "{text}");
    assert!(!text.contains("bad magic"), "{text}");

    std::fs::write(&matl, b"not an ssbh file at all, just text").unwrap();
    let out = run(|c| c.arg("check").arg(&model));
    let text = String::from_utf8_lossy(&out.stdout).into_owned() + &stderr(&out);
    assert!(text.contains("not an SSBH file"), "{text}");
}

// Before: "not a valid glTF: expected value at line 1 column 1" for random bytes named .glb.
#[test]
fn random_bytes_named_glb_are_not_called_json() {
    let dir = temp_dir("random_glb");
    let glb = dir.join("r.glb");
    let bytes: Vec<u8> = (0..4096u32)
        .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    std::fs::write(&glb, bytes).unwrap();
    let out = run(|c| c.arg("render").arg(&glb).arg("-o").arg(dir.join("r.png")));
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("not a binary glTF"), "{err}");
    assert!(!err.contains("line 1 column 1"), "{err}");
}

// Before: "meshes[0].primitives[0] attribute Valid(Positions) names accessor 9 …".
#[test]
fn gltf_errors_name_attributes_as_the_spec_does() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/regressions/gltf/position_out_of_range.glb");
    let err = smush_viewer::fuzz::run("gltf", &std::fs::read(path).unwrap()).unwrap_err();
    assert!(err.contains("attribute POSITION names accessor 9"), "{err}");
    assert!(!err.contains("Valid("), "{err}");
}

// Before: "warning: material sample_mat0: texture 'Sample_Col' … not found" without the model,
// in a batch of several.
#[test]
fn batch_warnings_name_their_model_in_one_format() {
    let dir = temp_dir("batch_warnings");
    let root = dir.join("models");
    smush_viewer::load::sample_folder::SampleFolder::new(1, 1)
        .unwrap()
        .write(&root.join("c00"))
        .unwrap();
    smush_viewer::load::sample_folder::SampleFolder::new(1, 1)
        .unwrap()
        .write(&root.join("c01"))
        .unwrap();
    std::fs::remove_file(root.join("c01/sample_col.nutexb")).unwrap();
    let out = run(|c| {
        c.arg("render")
            .arg(&root)
            .arg("-o")
            .arg(dir.join("out/"))
            .args(SMALL)
    });
    let err = stderr(&out);
    assert!(out.status.success(), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.contains("not found")).collect();
    assert!(!lines.is_empty(), "{err}");
    for l in lines {
        assert!(l.starts_with("warning: "), "{l}");
        assert!(l.contains("c01"), "the line does not name its model: {l}");
        assert!(!l.contains("c00"), "{l}");
    }
    assert!(!err.contains("[20"), "a timestamped env_logger line: {err}");
}
