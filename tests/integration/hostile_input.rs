//! Issue 25: what a user points the tool at must not crash it, exhaust memory or clobber a
//! file. Output targets that are not regular files; absurd animation lengths; frame lists past
//! the end of an animation.
use crate::common::temp_dir;
use smush_viewer::load::sample_folder::SampleFolder;
use std::io::Read;
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

pub(crate) fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_smush-viewer"));
    c.env_remove("RUST_LOG");
    c
}

/// Runs `cmd`, killing it after `limit` (a hang is a failure, not a stuck test run).
pub(crate) fn run_within(mut cmd: Command, limit: Duration) -> Output {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let started = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            return child.wait_with_output().expect("output");
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let out = child.wait_with_output().expect("output");
            panic!(
                "still running after {limit:?}; stderr: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

pub(crate) fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn mkfifo(path: &Path) {
    let ok = Command::new("mkfifo")
        .arg(path)
        .status()
        .expect("mkfifo")
        .success();
    assert!(ok, "mkfifo {}", path.display());
}

/// Reads a FIFO to its end on another thread (the writer's open waits for this reader).
fn drain(fifo: &Path) -> std::thread::JoinHandle<Vec<u8>> {
    let fifo = fifo.to_path_buf();
    std::thread::spawn(move || {
        let mut bytes = Vec::new();
        std::fs::File::open(&fifo)
            .and_then(|mut f| f.read_to_end(&mut bytes))
            .expect("read the fifo");
        bytes
    })
}

fn is_fifo(p: &Path) -> bool {
    std::fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_fifo())
}

/// Entries of `dir` other than `keep` (temp files, backups).
fn leftovers(dir: &Path, keep: &[&str]) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .expect("read dir")
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            let name = p.file_name().unwrap_or_default().to_string_lossy();
            !keep.iter().any(|k| *k == name)
        })
        .collect()
}

pub(crate) const SMALL: [&str; 4] = ["--width", "64", "--height", "64"];

/// A fresh temporary folder holding the two-material sample model as `model/`.
pub(crate) fn with_model(name: &str) -> (PathBuf, PathBuf) {
    let dir = temp_dir(name);
    let model = dir.join("model");
    SampleFolder::new(2, 2).unwrap().write(&model).unwrap();
    (dir, model)
}

/// The binary with the arguments `args` adds, run to its end within [`LIMIT`].
pub(crate) fn run(args: impl FnOnce(&mut Command) -> &mut Command) -> Output {
    let mut cmd = bin();
    args(&mut cmd);
    run_within(cmd, LIMIT)
}

const LIMIT: Duration = Duration::from_secs(120);

// Before the fix `matl export` read the FIFO to make a backup (and hung there), and `render`
// renamed a regular file over it.
#[test]
fn a_fifo_output_gets_the_bytes_and_stays_a_fifo() {
    let (dir, model) = with_model("fifo_out");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();

    let json_fifo = out.join("materials.json");
    mkfifo(&json_fifo);
    let reader = drain(&json_fifo);
    let o = run(|c| c.args(["matl", "export", "-o"]).arg(&json_fifo).arg(&model));
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value =
        serde_json::from_slice(&reader.join().unwrap()).expect("the reader got JSON");
    assert_eq!(json["entries"].as_array().map(Vec::len), Some(2));
    assert!(is_fifo(&json_fifo), "the FIFO was replaced");

    let png_fifo = out.join("render.png");
    mkfifo(&png_fifo);
    let reader = drain(&png_fifo);
    let o = run(|c| c.arg("render").args(SMALL).arg("-o").arg(&png_fifo));
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::load_from_memory(&reader.join().unwrap()).expect("the reader got a PNG");
    assert_eq!((img.width(), img.height()), (64, 64));
    assert!(is_fifo(&png_fifo), "the FIFO was replaced");
    // No backup, no temporary file beside the FIFOs.
    assert_eq!(
        leftovers(&out, &["materials.json", "render.png"]),
        Vec::<PathBuf>::new()
    );
}

// Before the fix a link to /dev/null was resolved and /dev/null itself replaced by a regular
// file (with an empty `/dev/null.bak`): as root, the system's /dev/null.
#[test]
fn a_link_to_a_character_device_is_written_through_and_kept() {
    let (dir, model) = with_model("chardev_out");
    let link = dir.join("sink.json");
    std::os::unix::fs::symlink("/dev/null", &link).unwrap();
    let o = run(|c| c.args(["matl", "export", "-o"]).arg(&link).arg(&model));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    let dev = std::fs::metadata("/dev/null").unwrap();
    assert!(dev.file_type().is_char_device(), "/dev/null was replaced");
    assert!(!Path::new("/dev/null.bak").exists());
    assert!(!dir.join("sink.json.bak").exists());

    let o = run(|c| c.arg("render").args(SMALL).args(["-o", "/dev/null"]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
}

#[test]
fn dash_writes_to_standard_output() {
    let (dir, model) = with_model("stdout_out");
    let o = run(|c| c.args(["matl", "export", "-o", "-"]).arg(&model));
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON on stdout");
    assert_eq!(json["entries"].as_array().map(Vec::len), Some(2));

    let o = run(|c| c.arg("render").args(SMALL).args(["-o", "-"]));
    assert!(o.status.success(), "{}", stderr(&o));
    // Only the image on stdout: the report line goes to stderr.
    let img = image::load_from_memory(&o.stdout).expect("a PNG on stdout");
    assert_eq!((img.width(), img.height()), (64, 64));
    assert!(stderr(&o).contains("standard output"), "{}", stderr(&o));
    assert!(!Path::new("-").exists() && !dir.join("-").exists());
}

#[test]
fn sockets_and_streams_for_many_images_are_refused_before_any_work() {
    let dir = temp_dir("socket_out");
    let socket = dir.join("sock.png");
    let _listener = std::os::unix::net::UnixListener::bind(&socket).unwrap();
    let o = run(|c| c.arg("render").args(SMALL).arg("-o").arg(&socket));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("socket"), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&socket)
        .unwrap()
        .file_type()
        .is_socket());

    let a = dir.join("a");
    let b = dir.join("b");
    SampleFolder::new(2, 2).unwrap().write(&a).unwrap();
    SampleFolder::new(2, 2).unwrap().write(&b).unwrap();
    let o = run(|c| c.args(["matl", "export", "-o"]).arg(&socket).arg(&a));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("socket"), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&socket)
        .unwrap()
        .file_type()
        .is_socket());

    // Several images cannot go to one stream.
    let o = run(|c| {
        c.arg("render")
            .args(SMALL)
            .args(["-o", "-"])
            .arg(&a)
            .arg(&b)
    });
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    // Nor numbered frames (refused before the animation is even read).
    let o = run(|c| {
        c.arg("render").args(SMALL).args([
            "--anim",
            "missing.nuanmb",
            "--frames",
            "0..2",
            "-o",
            "-",
        ])
    });
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--frames"), "{}", stderr(&o));
}

/// The sample animated model (0..2) and copies of its nuanmb with other final frame indices.
fn animated(name: &str, finals: &[f32]) -> (PathBuf, PathBuf, Vec<PathBuf>) {
    use smush_viewer::load::sample_animated::{sample_animation, write_animated};
    let dir = temp_dir(name);
    let model = dir.join("model");
    let anim = write_animated(&model).unwrap();
    let copies = finals
        .iter()
        .map(|&f| {
            let mut data = sample_animation();
            data.final_frame_index = f;
            let path = dir.join(format!("final_{f}.nuanmb"));
            data.write_to_file(&path).unwrap();
            path
        })
        .collect();
    (model, anim, copies)
}

fn render_anim(model: &Path, anim: &Path, extra: &[&str]) -> Output {
    run(|c| {
        c.arg("render")
            .args(SMALL)
            .args(["--msaa", "1", "--quiet"])
            .arg(model)
            .arg("--anim")
            .arg(anim)
            .args(extra)
    })
}

// Before the fix 1e9 allocated 40 GB and aborted (exit 134), 1e5 and 1e7 ran for ever and 1e30
// wrapped the frame count to 0 ("the model is outside the view").
#[test]
fn an_absurd_final_frame_is_refused_naming_the_nuanmb() {
    let (model, _, copies) = animated("absurd_final", &[1e5, 1e9, 1e30]);
    let out = model.parent().unwrap().join("out");
    for anim in &copies {
        let name = anim.file_name().unwrap().to_string_lossy().into_owned();
        for (flag, file) in [("--gif", "a.gif"), ("--apng", "a.png")] {
            let target = out.join(file);
            let o = render_anim(&model, anim, &[flag, target.to_str().unwrap()]);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(1), "{name} {flag}: {err}");
            assert!(err.contains(&name) && err.contains("--frames"), "{err}");
            assert!(!err.contains("outside the view"), "{err}");
            assert!(!target.exists(), "{name} {flag} wrote {}", target.display());
        }
        // A part of it still renders.
        let target = out.join("part.gif");
        let o = render_anim(
            &model,
            anim,
            &["--frames", "0..1", "--gif", target.to_str().unwrap()],
        );
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        assert!(target.exists());
        let _ = std::fs::remove_file(&target);
    }
    // `check --anim` reports it.
    let o = bin()
        .args(["check"])
        .arg(&model)
        .arg("--anim")
        .arg(&copies[1])
        .output()
        .unwrap();
    let report = String::from_utf8_lossy(&o.stdout);
    assert!(report.contains("anim-absurd-length"), "{report}");
}

#[test]
fn an_infinite_final_frame_is_named() {
    let (model, _, copies) = animated("infinite_final", &[f32::INFINITY]);
    let target = model.parent().unwrap().join("inf.png");
    let o = render_anim(&model, &copies[0], &["-o", target.to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("final_inf.nuanmb") && err.contains("inf"),
        "{err}"
    );
}

// Before the fix 0..100 on a 0..2 animation wrote 101 PNGs, 98 of them copies of the last
// frame, and listed all 98 clamped frame numbers.
#[test]
fn frames_past_the_end_are_left_out_with_one_warning() {
    let (model, anim, _) = animated("frames_past_end", &[]);
    let out = model.parent().unwrap().join("frames");
    let o = render_anim(
        &model,
        &anim,
        &[
            "--frames",
            "0..100",
            "-o",
            out.join("f.png").to_str().unwrap(),
        ],
    );
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let mut written: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(written, ["f_0000.png", "f_0001.png", "f_0002.png"]);
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
    assert_eq!(warnings.len(), 1, "{err}");
    assert!(
        warnings[0].contains("0..100") && warnings[0].contains("98"),
        "{err}"
    );
    // None of the range exists: an error, nothing written.
    let late = model.parent().unwrap().join("late");
    let o = render_anim(
        &model,
        &anim,
        &[
            "--frames",
            "5..9",
            "-o",
            late.join("f.png").to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("none"), "{}", stderr(&o));
    assert!(!late.exists());
}

/// Runs `cmd` to its end, sampling the child's peak resident memory (VmHWM, a high-water
/// mark, so a late sample still sees an earlier peak) and calling `watch` while it runs.
fn run_sampled(mut cmd: Command, mut watch: impl FnMut()) -> (Output, u64) {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let started = Instant::now();
    let mut peak_kb = 0;
    loop {
        peak_kb = peak_kb.max(crate::common::peak_rss_kib(child.id()).unwrap_or(0));
        if child.try_wait().expect("wait").is_some() {
            return (child.wait_with_output().expect("output"), peak_kb);
        }
        watch();
        assert!(started.elapsed() < LIMIT, "still running after {LIMIT:?}");
        std::thread::sleep(Duration::from_millis(10));
    }
}

// Before the fix every frame of a sequence was held until the last was rendered, then all were
// encoded and written: 201 frames at 256² peaked ≈ 50 MB above 21 frames, and a kill before
// the end left no frame at all.
#[test]
fn frame_sequences_stream_to_disk_as_they_are_rendered() {
    let (model, anim, _) = animated("streamed_frames", &[]);
    let dir = model.parent().unwrap().to_path_buf();
    let apng = |name: &str, frames: &str| {
        let mut cmd = bin();
        cmd.args(["render", "--width", "256", "--height", "256", "--msaa", "1"])
            .args(["--no-bloom", "--quiet"])
            .arg(&model)
            .arg("--anim")
            .arg(&anim)
            .args(["--frames", frames, "--apng"])
            .arg(dir.join(name));
        let (o, peak) = run_sampled(cmd, || {});
        assert!(o.status.success(), "{}", stderr(&o));
        peak
    };
    let short = apng("short.png", "0..2:0.1");
    let long = apng("long.png", "0..2:0.01");
    // 180 more frames of 256 KB each would be 46 MB; streamed, the peak stays (allowing for
    // the allocator's and the driver's noise).
    assert!(
        long < short + 16 * 1024,
        "peak {long} kB for 201 frames against {short} kB for 21"
    );
    let decoded = image::codecs::png::PngDecoder::new(std::io::BufReader::new(
        std::fs::File::open(dir.join("long.png")).unwrap(),
    ))
    .unwrap();
    use image::AnimationDecoder;
    assert_eq!(decoded.apng().unwrap().into_frames().count(), 201);

    // Numbered frames appear while the run is still going.
    let frames = dir.join("frames");
    let mut cmd = bin();
    cmd.arg("render")
        .args(SMALL)
        .args(["--msaa", "1", "--no-bloom", "--quiet"])
        .arg(&model)
        .arg("--anim")
        .arg(&anim)
        .args(["--frames", "0..2:0.01", "-o"])
        .arg(frames.join("f.png"));
    let mut seen_while_running = false;
    let (o, _) = run_sampled(cmd, || {
        seen_while_running |= frames.join("f_0000.png").exists();
    });
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        seen_while_running,
        "the first frame was written only after the run"
    );
    assert!(frames.join("f_0200.png").exists());
    assert_eq!(
        leftovers(&dir, &["model", "short.png", "long.png", "frames"]),
        Vec::<PathBuf>::new()
    );
}

// Before the fix each of these read /dev/zero until the process passed 4 GB, and a FIFO
// input blocked for ever.
#[test]
fn inputs_that_are_not_regular_files_or_too_large_are_refused_in_a_line() {
    let (dir, model) = with_model("input_limits");
    let fifo = dir.join("input.fifo");
    mkfifo(&fifo);
    let out = dir.join("out.png");
    let o = out.to_str().unwrap();
    let m = model.to_str().unwrap();
    let f = fifo.to_str().unwrap();
    let cube = dir.join("zero.cube");
    std::os::unix::fs::symlink("/dev/zero", &cube).unwrap();
    let c = cube.to_str().unwrap();
    let cases: Vec<Vec<&str>> = vec![
        vec!["render", m, "--anim", "/dev/zero", "-o", o],
        vec!["render", m, "--materials", "/dev/zero", "-o", o],
        vec!["render", m, "--materials", f, "-o", o],
        vec!["render", m, "--lut", "/dev/zero", "-o", o],
        vec!["render", m, "--lut", c, "-o", o],
        vec!["matl", "import", "/dev/zero", "-o", "/dev/null"],
        vec!["matl", "import", f, "-o", "/dev/null"],
        vec!["matl", "export", "/dev/zero", "-o", "/dev/null"],
        vec!["check", m, "--anim", "/dev/zero"],
    ];
    for args in cases {
        let mut cmd = bin();
        cmd.args(&args);
        if args[0] == "render" {
            cmd.args(SMALL);
        }
        let out = run_within(cmd, Duration::from_secs(60));
        let text = format!("{}{}", stderr(&out), String::from_utf8_lossy(&out.stdout));
        assert_ne!(out.status.code(), Some(0), "{args:?}: {text}");
        assert!(text.contains("not a regular file"), "{args:?}: {text}");
    }

    // Over the cap (a sparse file: no disk used).
    let big = dir.join("big.nuanmb");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(300 << 20)
        .unwrap();
    let o = run(|c| {
        c.arg("render")
            .args(SMALL)
            .arg(&model)
            .arg("--anim")
            .arg(&big)
            .arg("-o")
            .arg(&out)
    });
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("256 MiB"), "{}", stderr(&o));

    // A bad value a megabyte long is quoted, not printed whole.
    let json = dir.join("huge_value.json");
    let value = "A".repeat(1 << 20);
    std::fs::write(
        &json,
        format!(r#"{{"major_version":1,"minor_version":6,"entries":"{value}"}}"#),
    )
    .unwrap();
    let o = run(|c| {
        c.args(["matl", "import"])
            .arg(&json)
            .args(["-o", "/dev/null"])
    });
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).len() < 2000,
        "{} bytes of message",
        stderr(&o).len()
    );
}

// Before the fix a non-square cube reached wgpu ("Validation Error … width and height must be
// equal for Cube", the file never named); a broken light file, a 2D texture as the cube or a
// wrong-size LUT only warned with exit 0; with --stage-light a broken light file said exit 2;
// a light file without lights was used silently.
#[test]
fn a_stage_folder_file_that_cannot_be_used_is_an_error_naming_it() {
    use crate::folder_cli::{cube, solid_lut};
    use smush_viewer::load::nutexb::{encode_rgba8, write};
    use smush_viewer::load::sample_folder::{write_stage_render, SampleLight};
    use smush_viewer::scene::TextureFormat;
    let light = SampleLight {
        rotation: [0.0, 0.0, 0.0, 1.0],
        color: [1.0, 1.0, 1.0, 1.0],
        intensity: 1.0,
    };
    let fresh = |name: &str| {
        let dir = temp_dir(name);
        write_stage_render(
            &dir,
            light,
            &cube([60, 60, 60, 255]),
            &solid_lut([0, 255, 0]),
        )
        .unwrap();
        dir
    };
    let render_stage = |stage: &Path, extra: &[&str]| {
        run(|c| {
            c.arg("render")
                .args(SMALL)
                .arg("--stage-render")
                .arg(stage)
                .args(extra)
                .arg("-o")
                .arg(stage.join("out.png"))
        })
    };
    // The sample folder itself renders.
    let good = fresh("stage_good");
    let o = render_stage(&good, &[]);
    assert!(o.status.success(), "{}", stderr(&o));

    let not_square = fresh("stage_not_square");
    let t = encode_rgba8(8, 4, 6, &[9u8; 8 * 4 * 6 * 4], TextureFormat::Rgba8Unorm).unwrap();
    write(&not_square.join("reflection_cubemap.nutexb"), &t).unwrap();
    let flat = fresh("stage_flat_cube");
    let t = encode_rgba8(8, 8, 1, &[9u8; 8 * 8 * 4], TextureFormat::Rgba8Unorm).unwrap();
    write(&flat.join("reflection_cubemap.nutexb"), &t).unwrap();
    let bad_lut = fresh("stage_bad_lut");
    let t = encode_rgba8(8, 8, 1, &[9u8; 8 * 8 * 4], TextureFormat::Rgba8Unorm).unwrap();
    write(&bad_lut.join("color_grading_lut.nutexb"), &t).unwrap();
    let broken_light = fresh("stage_broken_light");
    std::fs::write(
        broken_light.join("light/light00.nuanmb"),
        b"not an animation",
    )
    .unwrap();
    let no_lights = fresh("stage_no_lights");
    let mut empty = smush_viewer::load::sample_animated::sample_animation();
    empty.groups.clear();
    empty
        .write_to_file(no_lights.join("light/light00.nuanmb"))
        .unwrap();
    for (dir, file, extra) in [
        (&not_square, "reflection_cubemap.nutexb", &[][..]),
        (&flat, "reflection_cubemap.nutexb", &[]),
        (&bad_lut, "color_grading_lut.nutexb", &[]),
        (&broken_light, "light00.nuanmb", &[]),
        (
            &broken_light,
            "light00.nuanmb",
            &["--stage-light", "0:10,20"],
        ),
        (&no_lights, "light00.nuanmb", &[]),
    ] {
        let o = render_stage(dir, extra);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{file} {extra:?}: {err}");
        assert!(err.contains(file), "{file}: {err}");
        assert!(!err.contains("Validation Error"), "{err}");
        assert!(!dir.join("out.png").exists(), "{file}: rendered anyway");
    }
}

// Before the fix: a write error named the hidden temporary file (`/proc/.x.json.123.tmp`),
// `check` said "bad.nuanmb: bad.nuanmb: …" and "cannot be read: cannot read: …", and
// WGPU_BACKEND=gl said to install a Vulkan driver.
#[test]
fn messages_name_what_the_user_named_once() {
    let (dir, model) = with_model("messages");
    let o = run(|c| {
        c.args(["matl", "export", "-o", "/proc/smush_x.json"])
            .arg(&model)
    });
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("/proc/smush_x.json:") && !err.contains(".tmp"),
        "{err}"
    );

    let bad = dir.join("bad.nuanmb");
    std::fs::write(&bad, b"junk").unwrap();
    std::fs::write(model.join("model.numatb"), b"junk").unwrap();
    let o = bin()
        .arg("check")
        .arg(&model)
        .arg("--anim")
        .arg(&bad)
        .output()
        .unwrap();
    let report = String::from_utf8_lossy(&o.stdout).into_owned();
    let name = bad.display().to_string();
    assert!(report.contains(&name), "{report}");
    assert!(!report.contains(&format!("{name}: {name}")), "{report}");
    assert!(!report.contains("cannot be read: cannot read"), "{report}");

    let o = run(|c| {
        c.env("WGPU_BACKEND", "gl")
            .arg("render")
            .args(SMALL)
            .arg("-o")
            .arg(dir.join("gl.png"))
    });
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    // (A machine without any GL adapter gets the no-adapter message instead.)
    if err.contains("OpenGL adapter") {
        assert!(err.contains("unset WGPU_BACKEND"), "{err}");
        assert!(!err.contains("install a Vulkan driver"), "{err}");
    }
}

// Before the fix `render` drew the yellow checkerboard and said nothing; only `check` told.
#[test]
fn render_names_a_missing_attribute_it_draws_as_a_checkerboard() {
    let dir = temp_dir("missing_attr_render");
    let mut s = SampleFolder::new(2, 2).unwrap();
    s.mesh.objects[0].texture_coordinates.clear();
    let model = dir.join("model");
    s.write(&model).unwrap();
    let o = run(|c| {
        c.arg("render")
            .args(SMALL)
            .arg(&model)
            .arg("-o")
            .arg(dir.join("out.png"))
    });
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.contains("checkerboard")).collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(
        lines[0].starts_with("warning:") && lines[0].contains("map1"),
        "{err}"
    );
}

/// Hidden entries of `dir` (temporary files start with a dot).
fn hidden(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .expect("read dir")
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        })
        .collect()
}

// Before the fix a process that died between creating its temporary file and the rename
// (here: the writer is forgotten, so no destructor runs, as under kill -9) left
// `.NAME.PID.tmp` behind; 6 of 40 killed `matl import`s did.
#[test]
fn a_writer_that_dies_mid_write_leaves_no_temporary_file() {
    use std::io::Write;
    let dir = temp_dir("killed_writer");
    let path = dir.join("out.bin");
    std::fs::write(&path, b"old").unwrap();
    let mut f = smush_viewer::load::save::StreamingFile::create(&path).unwrap();
    f.write_all(&[7u8; 100_000]).unwrap();
    std::mem::forget(f);
    assert_eq!(hidden(&dir), Vec::<PathBuf>::new());
    assert_eq!(std::fs::read(&path).unwrap(), b"old");
    // A committed one still replaces the file, with its permissions.
    let mut f = smush_viewer::load::save::StreamingFile::create(&path).unwrap();
    f.write_all(b"new").unwrap();
    f.commit().unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"new");
    assert_eq!(hidden(&dir), Vec::<PathBuf>::new());
}

#[test]
fn killed_matl_imports_leave_no_hidden_files_and_a_whole_numatb() {
    let (dir, model) = with_model("killed_import");
    let json = dir.join("m.json");
    let o = run(|c| c.args(["matl", "export"]).arg(&model).arg("-o").arg(&json));
    assert!(o.status.success(), "{}", stderr(&o));
    let original = std::fs::read(model.join("model.numatb")).unwrap();
    // What a whole import writes, into a copy of the folder.
    let copy = dir.join("copy");
    std::fs::create_dir_all(&copy).unwrap();
    std::fs::copy(model.join("model.numatb"), copy.join("model.numatb")).unwrap();
    let o = run(|c| c.args(["matl", "import"]).arg(&json).arg("-o").arg(&copy));
    assert!(o.status.success(), "{}", stderr(&o));
    let imported = std::fs::read(copy.join("model.numatb")).unwrap();
    for i in 0..12u64 {
        let mut child = bin()
            .args(["matl", "import"])
            .arg(&json)
            .arg("-o")
            .arg(&model)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(3 + (i * 7) % 40));
        let _ = child.kill();
        let _ = child.wait();
    }
    assert_eq!(hidden(&model), Vec::<PathBuf>::new());
    // Whatever the kill hit, the numatb is the old one or the new one, whole.
    let now = std::fs::read(model.join("model.numatb")).unwrap();
    assert!(now == original || now == imported, "a partial numatb");
}
