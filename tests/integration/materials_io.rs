//! Issue 13: non-finite material values, label rules, backups that cannot be lost, and the
//! WGSL stack guard.
use crate::common::temp_dir;
use serde_json::json;
use smush_viewer::load::sample_folder::SampleFolder;
use smush_viewer::validate::check_path;
use ssbh_data::matl_data::MatlData;
use std::path::Path;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_smush-viewer"))
}

fn matl(args: &[&std::ffi::OsStr]) -> Output {
    bin().arg("matl").args(args).output().expect("run")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn export(folder: &Path, json: &Path) {
    let o = matl(&[
        "export".as_ref(),
        folder.as_os_str(),
        "-o".as_ref(),
        json.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

fn import(json: &Path, folder: &Path) -> Output {
    matl(&[
        "import".as_ref(),
        json.as_os_str(),
        "-o".as_ref(),
        folder.as_os_str(),
    ])
}

#[test]
fn non_finite_values_are_flagged_by_check_and_round_trip_through_json() {
    let dir = temp_dir("nan_values");
    SampleFolder::new(1, 1)
        .expect("sample")
        .write(&dir)
        .expect("write");
    let numatb = dir.join("model.numatb");
    let mut data = MatlData::from_file(&numatb).expect("read");
    let v = &mut data.entries[0].vectors[0].data;
    (v.x, v.y, v.z) = (f32::NAN, f32::INFINITY, 1e38);
    data.write_to_file(&numatb).expect("write");

    let report = check_path(&dir);
    let nan = report.rule("non-finite-value");
    assert_eq!(nan.len(), 1, "{}", report.to_text());
    assert!(nan[0].message.contains("NaN") && nan[0].message.contains("inf"));
    assert_eq!(report.rule("absurd-value").len(), 1, "{}", report.to_text());
    assert!(report.has_errors());

    let json = dir.join("m.json");
    export(&dir, &json);
    let text = std::fs::read_to_string(&json).expect("json");
    assert!(!text.contains("null"), "{text}");
    assert!(
        text.contains("\"NaN\"") && text.contains("\"inf\""),
        "{text}"
    );
    let o = import(&json, &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    let back = MatlData::from_file(&numatb).expect("read back");
    let v = back.entries[0].vectors[0].data;
    assert!(v.x.is_nan() && v.y == f32::INFINITY && v.z == 1e38);
    assert_eq!(back.entries[0].floats, data.entries[0].floats);
}

fn entries_json(labels: &[&str]) -> serde_json::Value {
    let entry = |l: &str| {
        json!({"material_label": l, "shader_label": "SFX_PBS_0100000008008269_opaque",
            "blend_states": [], "floats": [], "booleans": [], "vectors": [],
            "rasterizer_states": [], "samplers": [], "textures": []})
    };
    json!({"major_version": 1, "minor_version": 6,
        "entries": labels.iter().map(|l| entry(l)).collect::<Vec<_>>()})
}

#[test]
fn labels_must_be_non_empty_and_unique_and_a_file_must_hold_materials() {
    let dir = temp_dir("labels");
    SampleFolder::new(1, 1)
        .expect("sample")
        .write(&dir)
        .expect("write");
    let before = std::fs::read(dir.join("model.numatb")).expect("read");
    for (name, labels, says) in [
        ("empty", vec![""], "empty material_label"),
        ("dup", vec!["a", "a"], "more than once"),
        ("none", vec![], "no materials"),
    ] {
        let json = dir.join(format!("{name}.json"));
        std::fs::write(&json, entries_json(&labels).to_string()).expect("write");
        let o = import(&json, &dir);
        assert_eq!(o.status.code(), Some(1), "{name}");
        assert!(stderr(&o).contains(says), "{name}: {}", stderr(&o));
        assert_eq!(
            std::fs::read(dir.join("model.numatb")).expect("read"),
            before
        );
        // --materials applies the same rules.
        let o = bin()
            .args(["render", "--width", "16", "--height", "16", "-o"])
            .arg(dir.join("r.png"))
            .arg("--materials")
            .arg(&json)
            .arg(&dir)
            .output()
            .expect("run");
        assert_eq!(o.status.code(), Some(1), "{name}");
        assert!(stderr(&o).contains(says), "{name}: {}", stderr(&o));
    }
}

#[test]
fn unknown_shaders_warn_in_render_and_a_missing_pass_fails_check() {
    let dir = temp_dir("shader_labels");
    SampleFolder::new(1, 1)
        .expect("sample")
        .write(&dir)
        .expect("write");
    let numatb = dir.join("model.numatb");
    let mut data = MatlData::from_file(&numatb).expect("read");
    data.entries[0].shader_label = "SFX_PBS_0100000008008269".into();
    data.write_to_file(&numatb).expect("write");
    let report = check_path(&dir);
    assert_eq!(report.rule("missing-pass").len(), 1, "{}", report.to_text());

    data.entries[0].shader_label = "SFX_PBS_ffffffffffffffff_opaque".into();
    data.write_to_file(&numatb).expect("write");
    let o = bin()
        .args(["render", "--width", "16", "--height", "16", "-o"])
        .arg(dir.join("r.png"))
        .arg(&dir)
        .output()
        .expect("run");
    let err = stderr(&o);
    assert!(
        err.contains("not in the game's program table") && err.contains("checkerboard"),
        "{err}"
    );
}

#[test]
fn a_backup_that_cannot_be_written_whole_is_not_kept() {
    let dir = temp_dir("backup_full");
    // A big original (many materials) and a small replacement: the disk "fills" (RLIMIT_FSIZE)
    // while copying the original into the backup, not while writing the new file.
    SampleFolder::new(1, 40)
        .expect("sample")
        .write(&dir)
        .expect("write");
    let numatb = dir.join("model.numatb");
    let original = std::fs::read(&numatb).expect("read");
    assert!(original.len() > 16 * 1024, "{}", original.len());
    let json = dir.join("small.json");
    export(&dir, &json);
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("read")).expect("json");
    v["entries"].as_array_mut().expect("entries").truncate(1);
    std::fs::write(&json, v.to_string()).expect("write");
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&numatb, std::fs::Permissions::from_mode(0o640)).expect("chmod");

    let limited = Command::new("bash")
        .arg("-c")
        .arg(r#"trap '' XFSZ; ulimit -f 16; exec "$0" matl import "$1" -o "$2""#)
        .arg(env!("CARGO_BIN_EXE_smush-viewer"))
        .arg(&json)
        .arg(&dir)
        .output()
        .expect("run");
    assert_eq!(limited.status.code(), Some(1), "{}", stderr(&limited));
    let bak = dir.join("model.numatb.bak");
    assert!(
        !bak.exists() || std::fs::read(&bak).expect("bak") == original,
        "a truncated backup was left"
    );
    assert_eq!(
        std::fs::read(&numatb).expect("read"),
        original,
        "original untouched"
    );
    // With room again, the save keeps the whole original and the file's permissions.
    let o = import(&json, &dir);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read(&bak).expect("bak"), original);
    let mode = std::fs::metadata(&numatb)
        .expect("meta")
        .permissions()
        .mode()
        & 0o777;
    assert_eq!(mode, 0o640);
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .expect("list")
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn saving_through_a_symlink_replaces_its_target_and_keeps_the_link() {
    let dir = temp_dir("backup_link");
    let real = dir.join("real");
    SampleFolder::new(1, 2)
        .expect("sample")
        .write(&real)
        .expect("write");
    let linked = dir.join("linked");
    std::fs::create_dir_all(&linked).expect("dir");
    std::os::unix::fs::symlink(real.join("model.numatb"), linked.join("model.numatb"))
        .expect("link");
    let json = dir.join("m.json");
    export(&real, &json);
    let o = import(&json, &linked);
    assert!(o.status.success(), "{}", stderr(&o));
    let meta = std::fs::symlink_metadata(linked.join("model.numatb")).expect("meta");
    assert!(meta.file_type().is_symlink(), "the link stays a link");
    assert!(
        real.join("model.numatb.bak").is_file(),
        "backup next to the target"
    );
}

#[test]
fn validate_shaders_refuses_a_20000_term_expression_instead_of_overflowing() {
    let dir = temp_dir("wgsl_bomb");
    let expr = vec!["x"; 20_000].join(" + ");
    std::fs::write(
        dir.join("bomb.wgsl"),
        format!("fn f(x: f32) -> f32 {{\n  return {expr};\n}}\n"),
    )
    .expect("write");
    let o = bin()
        .arg("validate-shaders")
        .arg(&dir)
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let all = format!("{}{}", String::from_utf8_lossy(&o.stdout), stderr(&o));
    assert!(all.contains("operators"), "{all}");
    // The library path the viewer's --shader-dir reload uses reports it too.
    let builtin = smush_viewer::gpu::shaders::builtin_set();
    let set = smush_viewer::validate::ShaderSet::from_dir(&dir, &builtin).expect("set");
    let report = smush_viewer::validate::validate_set(
        &set,
        smush_viewer::validate::shaders::default_capabilities(),
        &smush_viewer::validate::Checks {
            backends: false,
            pipelines: &[],
            strict_bindings: false,
        },
    );
    assert!(!report.ok);
    assert!(report.errors().any(|e| e.message.contains("operators")));
}

/// Measures naga's stack use (how `wgsl_guard`'s limits were chosen): run with
/// `PROBE_TERMS=N PROBE_STACK_KB=S cargo test --test integration -- --ignored --exact
/// materials_io::probe_naga_stack`; a stack overflow aborts the process.
#[test]
#[ignore = "a measurement, run by hand"]
fn probe_naga_stack() {
    let var = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<usize>().ok());
    let (Some(terms), Some(kb)) = (var("PROBE_TERMS"), var("PROBE_STACK_KB")) else {
        return;
    };
    let src = format!(
        "fn f(x: f32) -> f32 {{ return {}; }}",
        vec!["x"; terms].join(" + ")
    );
    let ok = std::thread::Builder::new()
        .stack_size(kb << 10)
        .spawn(move || naga::front::wgsl::parse_str(&src).is_ok())
        .expect("spawn")
        .join()
        .expect("join");
    assert!(ok);
}
