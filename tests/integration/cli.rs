//! The binary as a user runs it.
use crate::common::temp_dir;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_smush-viewer"))
}

#[test]
fn readme_demo_command_writes_a_png_that_is_not_one_colour() {
    // The README's demo command is `smush-viewer render -o demo.png` (through cargo run).
    let dir = temp_dir("readme");
    let out = dir.join("demo.png");
    let status = bin()
        .args(["render", "-o"])
        .arg(&out)
        .status()
        .expect("run");
    assert!(status.success());
    let img = image::open(&out).expect("png").to_rgba8();
    assert_eq!(img.dimensions(), (1280, 720));
    let first = *img.get_pixel(0, 0);
    let different = img.pixels().filter(|p| **p != first).count();
    assert!(
        different > 10_000,
        "only {different} pixels differ from the background"
    );
}

#[test]
fn no_matching_adapter_is_a_clear_error_with_exit_code_2() {
    let dir = temp_dir("noadapter");
    let out = bin()
        .args(["render", "-o"])
        .arg(dir.join("x.png"))
        .env("WGPU_ADAPTER_NAME", "no such adapter 1234")
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no Vulkan adapter") && err.contains("mesa-vulkan-drivers"),
        "{err}"
    );
    assert!(!dir.join("x.png").exists());
}

#[test]
fn bad_arguments_exit_2() {
    let out = bin()
        .args(["render", "-o", "x.png", "--camera", "1,2"])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("three numbers"));
}
