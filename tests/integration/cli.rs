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

#[test]
fn cubemap_option_prefilters_a_panorama_and_bad_files_name_the_file() {
    let dir = temp_dir("cubemap");
    // A bright warm sky panorama changes the metal spheres' reflections.
    let hdr = dir.join("sky.hdr");
    let pano = image::Rgb32FImage::from_fn(64, 32, |_, y| {
        if y < 16 {
            image::Rgb([8.0, 4.0, 1.0])
        } else {
            image::Rgb([0.05, 0.05, 0.05])
        }
    });
    image::DynamicImage::ImageRgb32F(pano)
        .save(&hdr)
        .expect("write hdr");
    let render = |extra: &[&std::ffi::OsStr], out: &std::path::Path| {
        bin()
            .args(["render", "--width", "96", "--height", "64", "-o"])
            .arg(out)
            .args(extra)
            .output()
            .expect("run")
    };
    let (plain, sky) = (dir.join("plain.png"), dir.join("sky.png"));
    assert!(render(&[], &plain).status.success());
    let o = render(&["--cubemap".as_ref(), hdr.as_os_str()], &sky);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) = (
        image::open(&plain).expect("png").to_rgba8(),
        image::open(&sky).expect("png").to_rgba8(),
    );
    let changed = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
    assert!(changed > 500, "only {changed} pixels changed");

    let bad = dir.join("broken.hdr");
    std::fs::write(&bad, b"not an image").expect("write");
    let o = render(&["--cubemap".as_ref(), bad.as_os_str()], &dir.join("x.png"));
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("broken.hdr"), "{err}");
}
