//! Issue 25, item 9: what a newcomer meets first: `view` without a display, `view --screenshot`
//! on a folder of several models, `view --anim`. Each failed before its fix.
use crate::common::temp_dir;
use crate::hostile_input::{bin, run_within, stderr};
use smush_viewer::load::sample_animated::write_animated;
use smush_viewer::load::sample_folder::SampleFolder;
use std::path::Path;
use std::process::{Command, Output};
use std::time::Duration;

const LIMIT: Duration = Duration::from_secs(180);

/// `view ARGS --screenshot OUT` in a 640×400 window under Xvfb; `None` when no X server can
/// start here (outside CI).
fn view_shot(dir: &Path, args: &[&std::ffi::OsStr], out: &Path) -> Option<Output> {
    let ci = std::env::var_os("CI").is_some();
    if Command::new("xvfb-run").arg("--help").output().is_err() {
        assert!(!ci, "CI is set but xvfb-run is missing");
        eprintln!("SKIPPED: xvfb-run not found");
        return None;
    }
    let mut c = Command::new("xvfb-run");
    c.args(["-a", "-s", "-screen 0 800x600x24"])
        .arg(env!("CARGO_BIN_EXE_smush-viewer"))
        .arg("view")
        .args(args)
        .args(["--width", "640", "--height", "400", "--screenshot"])
        .arg(out)
        .env("SMUSH_VIEWER_NO_STATE", "1")
        .env("XDG_CONFIG_HOME", dir);
    let o = run_within(c, LIMIT);
    if !o.status.success() && !ci && stderr(&o).contains("xvfb-run: error") {
        eprintln!("SKIPPED: Xvfb could not start");
        return None;
    }
    Some(o)
}

// Before: "smush-viewer view: winit EventLoopError: os error at /root/.cargo/registry/…/
// linux/mod.rs:765: neither WAYLAND_DISPLAY nor …".
#[test]
fn view_without_a_display_says_what_to_do_in_one_line() {
    let mut c = bin();
    c.arg("view")
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET");
    let o = run_within(c, LIMIT);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("xvfb-run") && err.contains("render"), "{err}");
    assert!(!err.contains(".rs:"), "{err}");
}

// Before: `view DIR` opened a folder of several model folders, `view --screenshot DIR`
// refused it as "not a model folder".
#[test]
fn view_screenshot_opens_a_folder_of_several_models() {
    let dir = temp_dir("view_several");
    let root = dir.join("fighter");
    for slot in ["c00", "c01"] {
        SampleFolder::new(1, 1)
            .unwrap()
            .write(&root.join(slot))
            .unwrap();
    }
    let out = dir.join("shot.png");
    let Some(o) = view_shot(&dir, &[root.as_os_str()], &out) else {
        return;
    };
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (640, 400));

    // A folder of several in which one model is broken still fails the screenshot.
    std::fs::write(root.join("c01/model.numshb"), b"broken").unwrap();
    let o = view_shot(&dir, &[root.as_os_str()], &dir.join("broken.png")).unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("c01"), "{}", stderr(&o));
}

// Before: `view` had no `--anim`.
#[test]
fn view_anim_opens_the_animation_at_its_frame() {
    let dir = temp_dir("view_anim");
    let model = dir.join("model");
    let anim = write_animated(&model).unwrap();
    let still = dir.join("still.png");
    let posed = dir.join("posed.png");
    let Some(o) = view_shot(&dir, &[model.as_os_str()], &still) else {
        return;
    };
    assert!(o.status.success(), "{}", stderr(&o));
    let args = [
        model.as_os_str(),
        "--anim".as_ref(),
        anim.as_os_str(),
        "--frame".as_ref(),
        "2".as_ref(),
    ];
    let o = view_shot(&dir, &args, &posed).unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let (a, b) = (
        image::open(&still).unwrap().to_rgba8(),
        image::open(&posed).unwrap().to_rgba8(),
    );
    let changed = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > 24))
        .count();
    // The body moves and darkens at frame 2, and the timeline appears.
    assert!(changed > 2000, "only {changed} pixels differ");

    let bad = dir.join("bad.nuanmb");
    std::fs::write(&bad, b"not an animation").unwrap();
    let o = view_shot(
        &dir,
        &[model.as_os_str(), "--anim".as_ref(), bad.as_os_str()],
        &dir.join("bad.png"),
    )
    .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("bad.nuanmb"), "{}", stderr(&o));
}

// Before: under the default bloom the red checks glowed over the black ones into a solid red
// shape (the black checks read ≈ (200, 0, 0)).
#[test]
fn an_error_checkerboard_reads_as_one_in_a_default_render() {
    let dir = temp_dir("checker_bloom");
    let model = dir.join("model");
    SampleFolder::new(1, 1).unwrap().write(&model).unwrap();
    let json = dir.join("unknown.json");
    let o =
        crate::hostile_input::run(|c| c.args(["matl", "export"]).arg(&model).arg("-o").arg(&json));
    assert!(o.status.success(), "{}", stderr(&o));
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    for e in v["entries"].as_array_mut().unwrap() {
        e["shader_label"] = "SFX_PBS_ffffffffffffffff_opaque".into();
    }
    std::fs::write(&json, v.to_string()).unwrap();
    let png = dir.join("checker.png");
    let o = crate::hostile_input::run(|c| {
        c.arg("render")
            .arg(&model)
            .arg("--materials")
            .arg(&json)
            .args(["--width", "128", "--height", "128", "-o"])
            .arg(&png)
    });
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&png).unwrap().to_rgba8();
    let red = img
        .pixels()
        .filter(|p| p[0] > 150 && p[1] < 40 && p[2] < 40)
        .count();
    let black = img
        .pixels()
        .filter(|p| p.0[..3].iter().all(|c| *c < 30))
        .count();
    assert!(red > 500, "only {red} red pixels");
    // Half the checks are black (≈ 0.55 of the red count here; the edges pick up a little
    // glow and anti-aliasing); before, none were.
    assert!(
        black as f32 > 0.4 * red as f32,
        "{black} black pixels against {red} red: the checks glow into each other"
    );
}

// Issue 28 item 6: `view --backend`, with the GL refusal explained as `render` explains it.
#[test]
fn view_refuses_the_gl_backend_before_opening_a_window() {
    for (args, env) in [
        (vec!["view", "--backend", "gl"], None),
        (vec!["view"], Some("gl")),
    ] {
        let mut c = bin();
        c.args(&args);
        if let Some(e) = env {
            c.env("WGPU_BACKEND", e);
        }
        let o = run_within(c, LIMIT);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("needs Vulkan, Metal or DX12") && err.contains("fix:"),
            "{err}"
        );
    }
    let o = run_within(
        {
            let mut c = bin();
            c.args(["view", "--backend", "opengl"]);
            c
        },
        LIMIT,
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("vulkan, metal, dx12, gl"),
        "{}",
        stderr(&o)
    );
}
