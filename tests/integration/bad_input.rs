//! Issue 13: malformed glTF, honest exit codes, the output contract, labels, messages.
use crate::common::temp_dir;
use crate::gltf_import::{glb, gltf_json, quad_buffer, OPAQUE_MATERIAL};
use serde_json::{json, Value};
use smush_viewer::load;
use smush_viewer::load::sample_folder::SampleFolder;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_smush-viewer"));
    c.env_remove("RUST_LOG");
    c
}

fn run(args: &[&std::ffi::OsStr]) -> Output {
    bin().args(args).output().expect("run")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The tests' quad glTF as JSON, to break one field at a time.
pub fn quad_value() -> (Value, Vec<u8>) {
    let (buf, ranges) = quad_buffer();
    let text = gltf_json(None, buf.len(), &ranges, OPAQUE_MATERIAL, "");
    (serde_json::from_str(&text).expect("json"), buf)
}

pub fn write_value(path: &Path, v: &Value, bin: &[u8]) {
    std::fs::write(path, glb(&v.to_string(), bin)).expect("write");
}

/// The quad with `edit` applied, written as `dir/name.glb`.
fn broken(dir: &Path, name: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
    let (mut v, buf) = quad_value();
    edit(&mut v);
    let p = dir.join(format!("{name}.glb"));
    write_value(&p, &v, &buf);
    p
}

/// The four panics of issue 13 item 1, each as a file.
pub fn panicking_gltfs(dir: &Path) -> Vec<PathBuf> {
    vec![
        // indices → a float VEC3 accessor.
        broken(dir, "indices_vec3", |v| {
            v["meshes"][0]["primitives"][0]["indices"] = json!(0)
        }),
        // TEXCOORD_0 / COLOR_0 → a u16 SCALAR accessor.
        broken(dir, "texcoord_scalar", |v| {
            v["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = json!(4)
        }),
        broken(dir, "color_scalar", |v| {
            v["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = json!(4)
        }),
        // No accessors at all.
        broken(dir, "no_accessors", |v| v["accessors"] = json!([])),
        // An index accessor with count 0.
        broken(dir, "index_count_0", |v| {
            v["accessors"][4]["count"] = json!(0)
        }),
    ]
}

#[test]
fn malformed_gltf_accessors_are_errors_naming_the_file_not_panics() {
    let dir = temp_dir("bad_accessors");
    for path in panicking_gltfs(&dir) {
        let err = load::load_model(&path)
            .expect_err("malformed accessor must fail")
            .to_string();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        assert!(err.contains(name), "{err}");
        assert!(
            !err.contains("internal error"),
            "validated, not caught: {err}"
        );
    }
}

#[test]
fn a_batch_goes_on_past_inputs_that_used_to_panic() {
    let dir = temp_dir("bad_batch_in");
    let out = temp_dir("bad_batch_out");
    let bad = panicking_gltfs(&dir);
    crate::gltf_import::write_glb(&dir.join("zz_good.glb"), OPAQUE_MATERIAL);
    let o = run(&[
        "render".as_ref(),
        "--width".as_ref(),
        "32".as_ref(),
        "--height".as_ref(),
        "32".as_ref(),
        "-o".as_ref(),
        out.as_os_str(),
        dir.as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    for p in &bad {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        assert!(err.contains(name), "{name} not reported: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    let img = image::open(out.join("zz_good.png")).expect("the good input rendered");
    assert_eq!(img.width(), 32);
}

#[test]
fn node_cycles_are_found_structurally_and_many_nodes_load_fast() {
    let dir = temp_dir("cycles");
    let cyclic = broken(&dir, "cycle", |v| {
        v["nodes"] = json!([{"mesh": 0, "children": [1]}, {"children": [0]}]);
    });
    let t = std::time::Instant::now();
    let err = load::load_model(&cyclic).expect_err("cycle").to_string();
    assert!(err.contains("cycle") && err.contains("cycle.glb"), "{err}");
    assert!(t.elapsed().as_secs_f32() < 1.0, "{:?}", t.elapsed());

    // 100k flat nodes under one root, a mesh on every 1000th.
    let flat = broken(&dir, "flat", |v| {
        let n = 100_000;
        let mut nodes = vec![json!({"children": (1..n).collect::<Vec<_>>()})];
        nodes.extend((1..n).map(|i| {
            if i % 1000 == 0 {
                json!({"mesh": 0, "translation": [i as f32 * 0.001, 0, 0]})
            } else {
                json!({})
            }
        }));
        v["nodes"] = Value::Array(nodes);
    });
    let t = std::time::Instant::now();
    let scene = load::load_model(&flat).expect("flat loads");
    assert_eq!(scene.meshes.len(), 99);
    assert!(t.elapsed().as_secs_f32() < 2.0, "{:?}", t.elapsed());

    // 100k nodes each drawing the quad: merged per material, rendered within seconds.
    let all = broken(&dir, "flat_all", |v| {
        let n = 100_000;
        let mut nodes = vec![json!({"children": (1..n).collect::<Vec<_>>()})];
        nodes.extend((1..n).map(|i| json!({"mesh": 0, "translation": [(i % 300) as f32 * 2.5, (i / 300) as f32 * 2.5, 0]})));
        v["nodes"] = Value::Array(nodes);
    });
    let t = std::time::Instant::now();
    let scene = load::load_model(&all).expect("loads");
    assert_eq!(scene.meshes.len(), 1, "merged into one mesh per material");
    assert_eq!(scene.meshes[0].positions.len(), 4 * 99_999);
    assert!(
        t.elapsed().as_secs_f32() < 2.0,
        "load took {:?}",
        t.elapsed()
    );
    let t = std::time::Instant::now();
    let (status, peak_kib) = peak_memory_of(
        bin()
            .args(["render", "--width", "32", "--height", "32", "-o"])
            .arg(dir.join("all.png"))
            .arg(&all),
    );
    assert!(status.success(), "render of 100k nodes: {status}");
    assert!(
        t.elapsed().as_secs_f32() < 20.0,
        "render took {:?}",
        t.elapsed()
    );
    // Issue 13's budget: < 400 MB for the whole process, GPU stack (lavapipe) included.
    assert!(
        peak_kib * 1024 < 400_000_000,
        "peak resident memory {peak_kib} KiB (> 400 MB) for 100k nodes"
    );
}

/// Runs `cmd` and samples its peak resident set (`VmHWM` in /proc, KiB) until it exits: the
/// largest value read, so at most a few milliseconds of the very end can be missed.
fn peak_memory_of(cmd: &mut Command) -> (std::process::ExitStatus, u64) {
    let mut child = cmd
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    let mut peak = 0;
    loop {
        peak = peak.max(crate::common::peak_rss_kib(child.id()).unwrap_or(0));
        if let Some(status) = child.try_wait().expect("wait") {
            assert!(peak > 0, "no memory reading of process {}", child.id());
            return (status, peak);
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
}

fn render_args(out: &Path, extra: &[&std::ffi::OsStr]) -> Output {
    let mut c = bin();
    c.args(["render", "--width", "32", "--height", "32", "-o"])
        .arg(out)
        .args(extra);
    c.output().expect("run")
}

#[test]
fn nothing_rendered_is_exit_1_and_impossible_arguments_exit_2() {
    let dir = temp_dir("exit_codes");
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).expect("dir");
    let o = render_args(&dir.join("out"), &[empty.as_os_str()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("no models found"), "{}", stderr(&o));

    // A model folder without model.numshb, and one without model.numatb.
    let no_mesh = dir.join("no_mesh");
    SampleFolder::new(1, 1)
        .expect("sample")
        .write(&no_mesh)
        .expect("write");
    std::fs::remove_file(no_mesh.join("model.numshb")).expect("rm");
    let o = render_args(&dir.join("a.png"), &[no_mesh.as_os_str()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("model.numshb is missing"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("a.png").exists());

    let no_matl = dir.join("no_matl");
    SampleFolder::new(1, 1)
        .expect("sample")
        .write(&no_matl)
        .expect("write");
    std::fs::remove_file(no_matl.join("model.numatb")).expect("rm");
    let o = render_args(&dir.join("b.png"), &[no_matl.as_os_str()]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("nothing to draw") && err.contains("model.numatb is missing"),
        "{err}"
    );
    assert!(!dir.join("b.png").exists());

    // Impossible arguments: refused before any work.
    for (flag, value, says) in [
        ("--width", "0", "0"),
        ("--height", "0", "0"),
        ("--camera", "0,0,0", "distance"),
        ("--camera", "0,0", "yaw,pitch,distance"),
        ("--fov", "0", "degrees"),
    ] {
        let o = bin()
            .args(["render", "-o", "x.png", flag, value])
            .output()
            .expect("run");
        assert_eq!(o.status.code(), Some(2), "{flag} {value}");
        assert!(stderr(&o).contains(says), "{flag} {value}: {}", stderr(&o));
    }

    // A camera that looks away from the model renders a flat image: an error, no file.
    let o = render_args(
        &dir.join("away.png"),
        &[
            "--target".as_ref(),
            "1000,0,0".as_ref(),
            "--fov".as_ref(),
            "1".as_ref(),
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("outside the view"), "{}", stderr(&o));
    assert!(!dir.join("away.png").exists());
}

#[test]
fn view_screenshot_of_a_model_that_fails_to_load_is_exit_1() {
    let dir = temp_dir("view_shot");
    let o = run(&[
        "view".as_ref(),
        "--screenshot".as_ref(),
        dir.join("s.png").as_os_str(),
        dir.join("missing.glb").as_os_str(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("missing.glb: no such file"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("s.png").exists());
}

#[test]
fn output_contract_one_model_and_an_image_name_is_that_file() {
    let dir = temp_dir("contract");
    let folder = dir.join("c00");
    SampleFolder::new(1, 1)
        .expect("sample")
        .write(&folder)
        .expect("write");
    let glb_path = dir.join("quad.glb");
    crate::gltf_import::write_glb(&glb_path, OPAQUE_MATERIAL);
    for (input, out) in [
        (&folder, dir.join("one.png")),
        (&folder, dir.join("a/b/c.png")),
        (&folder, dir.join("x.jpg")),
        (&glb_path, dir.join("g.png")),
    ] {
        let o = render_args(&out, &[input.as_os_str()]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert!(out.is_file(), "{} is a file", out.display());
        assert_eq!(image::open(&out).expect("image").width(), 32);
        assert_eq!(stdout(&o).trim(), format!("wrote {}", out.display()));
        let temps = std::fs::read_dir(out.parent().expect("dir"))
            .expect("list")
            .flatten()
            .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            .count();
        assert_eq!(temps, 0, "no temporary file left");
    }
    // Quiet: nothing on stdout.
    let o = render_args(
        &dir.join("q.png"),
        &["--quiet".as_ref(), folder.as_os_str()],
    );
    assert!(o.status.success() && o.stdout.is_empty());
    // A directory name: the model's image inside it.
    let o = render_args(&dir.join("thumbs"), &[glb_path.as_os_str()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("thumbs/quad.png").is_file());
    // Several models with an image name: refused, nothing written.
    let o = render_args(
        &dir.join("many.png"),
        &[folder.as_os_str(), glb_path.as_os_str()],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("several models"), "{}", stderr(&o));
    assert!(!dir.join("many.png").exists());
    let o = render_args(&dir.join("x.bmp"), &[folder.as_os_str()]);
    assert_eq!(o.status.code(), Some(2));
    // A batch prints one summary line.
    let o = render_args(
        &dir.join("batch"),
        &[folder.as_os_str(), glb_path.as_os_str()],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.starts_with("rendered 2 of 2 model(s) into") && out.lines().count() == 1,
        "{out}"
    );
}

#[test]
fn messages_are_one_line_without_colour_and_name_what_is_missing() {
    let dir = temp_dir("messages");
    // A nonexistent path is "no such file", not "unsupported file type".
    let o = render_args(&dir.join("x.png"), &[dir.join("nope.glb").as_os_str()]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("nope.glb: no such file or directory"), "{err}");
    // A .gltf whose .bin is missing names the .bin.
    let (buf, ranges) = quad_buffer();
    let text = gltf_json(
        Some("quad_data.bin"),
        buf.len(),
        &ranges,
        OPAQUE_MATERIAL,
        "",
    );
    let gltf = dir.join("split.gltf");
    std::fs::write(&gltf, text).expect("write");
    let o = render_args(&dir.join("y.png"), &[gltf.as_os_str()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("quad_data.bin"), "{}", stderr(&o));
    // A corrupt numshb: one line, no escape codes, also in check --json.
    let folder = dir.join("corrupt");
    SampleFolder::new(1, 1)
        .expect("sample")
        .write(&folder)
        .expect("write");
    std::fs::write(
        folder.join("model.numshb"),
        b"HBSS\x40\0\0\0garbage-garbage-garbage",
    )
    .expect("w");
    let o = render_args(&dir.join("z.png"), &[folder.as_os_str()]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        !err.contains('\u{1b}') && err.contains("model.numshb"),
        "{err}"
    );
    assert!(
        err.contains("not a known SSBH file: the type tag at 0x10 is none of"),
        "the reason, not the trace's decoration: {err}"
    );
    let o = run(&["check".as_ref(), "--json".as_ref(), folder.as_os_str()]);
    assert!(!stdout(&o).contains("\\u001b"), "{}", stdout(&o));
    // -v shows the full trace.
    let o = bin()
        .args(["-v", "render", "-o"])
        .arg(dir.join("z.png"))
        .arg(&folder)
        .output()
        .expect("run");
    assert!(stderr(&o).lines().count() > 1, "{}", stderr(&o));
}

#[test]
fn headless_runs_without_xdg_runtime_dir_print_nothing_alarming() {
    let dir = temp_dir("xdg");
    let o = bin()
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("NODEVICE_SELECT")
        .args(["render", "--width", "32", "--height", "32", "-o"])
        .arg(dir.join("d.png"))
        .output()
        .expect("run");
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stderr.is_empty(), "stderr: {}", stderr(&o));
}

#[test]
fn the_gl_backend_is_refused_with_exit_2_and_a_short_message() {
    let o = bin()
        .env("WGPU_BACKEND", "gl")
        .args([
            "render",
            "--width",
            "32",
            "--height",
            "32",
            "-o",
            "never.png",
        ])
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).lines().count() <= 4, "{}", stderr(&o));
    assert!(!Path::new("never.png").exists());
}
