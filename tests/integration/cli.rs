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

#[test]
fn batch_renders_every_model_and_skips_a_bad_one_with_exit_code_1() {
    let dir = temp_dir("batch_in");
    let out = temp_dir("batch_out");
    std::fs::create_dir_all(dir.join("sub")).expect("dir");
    crate::gltf_import::write_glb(&dir.join("a.glb"), crate::gltf_import::OPAQUE_MATERIAL);
    crate::gltf_import::write_glb(
        &dir.join("sub").join("b.glb"),
        crate::gltf_import::OPAQUE_MATERIAL,
    );
    std::fs::write(dir.join("broken.glb"), b"glTF\x02\0\0\0garbage").expect("write");
    let o = bin()
        .args(["render", "--width", "32", "--height", "32", "-o"])
        .arg(&out)
        .arg(&dir)
        .output()
        .expect("run");
    assert_eq!(
        o.status.code(),
        Some(1),
        "a bad input makes the exit code 1"
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("broken.glb"), "the bad file is named: {err}");
    for name in ["a.png", "sub_b.png"] {
        let img = image::open(out.join(name))
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .to_rgba8();
        assert_eq!(img.dimensions(), (32, 32));
        assert_ne!(
            img.get_pixel(16, 16),
            img.get_pixel(0, 0),
            "{name} shows the model"
        );
    }
    assert!(!out.join("broken.png").exists());
}

#[test]
fn camera_transparent_background_and_lut_options() {
    let dir = temp_dir("options");
    // A LUT that maps everything to black: a 256×16 strip of zeros.
    let lut = dir.join("black.png");
    image::RgbaImage::from_pixel(256, 16, image::Rgba([0, 0, 0, 255]))
        .save(&lut)
        .expect("lut");
    let run = |extra: &[&str], name: &str| {
        let out = dir.join(name);
        let status = bin()
            .args(["render", "--width", "48", "--height", "48", "-o"])
            .arg(&out)
            .args(extra)
            .status()
            .expect("run");
        assert!(status.success(), "{extra:?}");
        image::open(&out).expect("png").to_rgba8()
    };
    let transparent = run(&["--background", "transparent", "--no-bloom"], "t.png");
    assert_eq!(transparent.get_pixel(0, 0)[3], 0, "transparent background");
    assert!(
        transparent.pixels().any(|p| p[3] == 255),
        "the model is opaque"
    );
    // With an all-black LUT the graded model is black (the post-processing function maps
    // through the LUT), while the transparent background stays transparent.
    let lut_arg = lut.to_string_lossy().into_owned();
    let black = run(
        &[
            "--background",
            "transparent",
            "--no-bloom",
            "--lut",
            &lut_arg,
        ],
        "black.png",
    );
    let model: Vec<_> = black.pixels().filter(|p| p[3] == 255).collect();
    assert!(!model.is_empty());
    assert!(
        model.iter().all(|p| p[0] <= 2 && p[1] <= 2 && p[2] <= 2),
        "LUT not applied"
    );
    // A LUT of the wrong size is an error naming the file.
    let bad = dir.join("bad_lut.png");
    image::RgbaImage::new(10, 10).save(&bad).expect("png");
    let o = bin()
        .args(["render", "-o"])
        .arg(dir.join("x.png"))
        .arg("--lut")
        .arg(&bad)
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("bad_lut.png"));
}

#[test]
fn camera_angles_follow_the_documented_convention() {
    use glam::Vec3;
    use smush_viewer::scene::{Camera, Projection};
    let cam = |yaw: f32, pitch: f32| {
        Camera {
            target: Vec3::ZERO,
            yaw_degrees: yaw,
            pitch_degrees: pitch,
            distance: 5.0,
            projection: Projection::Perspective {
                fov_y_degrees: 30.0,
            },
            near: 0.1,
            far: 100.0,
        }
        .eye()
    };
    assert!(
        (cam(0.0, 0.0) - Vec3::new(0.0, 0.0, 5.0)).length() < 1e-5,
        "yaw 0: on +Z"
    );
    assert!(
        (cam(180.0, 0.0) - Vec3::new(0.0, 0.0, -5.0)).length() < 1e-4,
        "yaw 180: on −Z"
    );
    assert!((cam(90.0, 0.0) - Vec3::new(5.0, 0.0, 0.0)).length() < 1e-4);
    assert!(
        (cam(0.0, 90.0) - Vec3::new(0.0, 5.0, 0.0)).length() < 1e-4,
        "pitch 90: above"
    );
}

#[test]
fn lut_files_parse_strip_and_cube() {
    use smush_viewer::load::lut;
    let identity = lut::identity();
    // Strip layout (the published neutral strip): x = red + 16 · blue, y = green.
    let strip = image::RgbaImage::from_fn(256, 16, |x, y| {
        image::Rgba([
            (x % 16 * 17) as u8,
            (y * 17) as u8,
            (x / 16 * 17) as u8,
            255,
        ])
    });
    assert!(
        lut::from_strip(&strip).expect("strip").data == identity.data,
        "strip layout"
    );
    // The shipped neutral_lut.png is not i·17 but the slight contrast curve
    // [0, 15, 30, 46, 64, …] (the reference viewer's default stage LUT), monotonic per axis.
    let shipped = image::open(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/neutral_lut.png"
    ))
    .expect("asset")
    .to_rgba8();
    let shipped = lut::from_strip(&shipped).expect("shipped strip");
    let red: Vec<u8> = (0..16).map(|r| shipped.data[r * 4]).collect();
    assert_eq!(&red[..5], &[0, 15, 30, 46, 64]);
    assert!(red.windows(2).all(|w| w[0] < w[1]) && red[15] == 255);
    // A 2³ identity .cube resamples to the 16³ identity.
    let cube =
        "TITLE \"id\"\nLUT_3D_SIZE 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n";
    assert!(
        lut::parse_cube(cube).expect("cube").data == identity.data,
        ".cube identity"
    );
    assert!(lut::parse_cube("LUT_3D_SIZE 2\n0 0 0\n")
        .expect_err("short")
        .to_string()
        .contains("entries"));
    assert!(lut::parse_cube("LUT_3D_SIZE 2\n0 0 x\n").is_err());
}

#[test]
fn cubemap_option_takes_a_nutexb_cube_map() {
    use smush_viewer::scene::{TextureData, TextureDimension, TextureFormat};
    let dir = temp_dir("cubemap_nutexb");
    // A 16² cube: +Y (sky) bright orange, the rest dark.
    let mut data = Vec::new();
    for face in 0..6 {
        let c = if face == 2 {
            [255, 160, 40, 255]
        } else {
            [10, 10, 10, 255]
        };
        for _ in 0..16 * 16 {
            data.extend_from_slice(&c);
        }
    }
    let cube = TextureData {
        width: 16,
        height: 16,
        depth_or_layers: 6,
        mip_count: 1,
        format: TextureFormat::Rgba8Srgb,
        dimension: TextureDimension::Cube,
        data,
    };
    let path = dir.join("env.nutexb");
    smush_viewer::load::nutexb::write(&path, &cube).expect("write nutexb");
    let render = |extra: &[&std::ffi::OsStr], out: &std::path::Path| {
        bin()
            .args(["render", "--width", "64", "--height", "48", "-o"])
            .arg(out)
            .args(extra)
            .output()
            .expect("run")
    };
    let (plain, env) = (dir.join("plain.png"), dir.join("env.png"));
    assert!(render(&[], &plain).status.success());
    let o = render(&["--cubemap".as_ref(), path.as_os_str()], &env);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) = (
        image::open(&plain).expect("png").to_rgba8(),
        image::open(&env).expect("png").to_rgba8(),
    );
    assert!(
        a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count() > 100,
        "the cube did not change the reflections"
    );
}

#[derive(clap::Parser)]
struct RenderCommand {
    #[command(flatten)]
    render: smush_viewer::cli::RenderArgs,
}

/// The viewer's "Copy as command line": the command, split as a shell would and parsed by
/// `render`'s own arguments, gives back the size, camera, light, background, toggles, debug
/// view and MSAA it was made from, and the paths (with spaces) survive the quoting.
#[test]
fn the_copied_command_line_parses_back_to_the_same_view() {
    use clap::Parser;
    use glam::Vec3;
    use smush_viewer::scene::{Background, Camera, DebugMode, Light, Projection, RenderSettings};
    let mut s = RenderSettings {
        width: 200,
        height: 100,
        background: Background::parse("#336699").unwrap(),
        bloom: false,
        grid: true,
        debug_mode: DebugMode::Normals,
        msaa: 1,
        light: Light {
            direction: Light::direction_from_yaw_pitch(30.0, 40.0),
            color: Vec3::new(1.0, 2.0, 3.0),
            intensity: 2.0,
        },
        ..Default::default()
    };
    s.toggles.shadows = false;
    s.toggles.rim = false;
    let camera = Camera {
        target: Vec3::new(1.0, 2.0, -3.0),
        yaw_degrees: 20.0,
        pitch_degrees: -10.0,
        distance: 5.0,
        projection: Projection::Perspective {
            fov_y_degrees: 40.0,
        },
        near: 0.1,
        far: 100.0,
    };
    let input = std::path::Path::new("my models/mario c00");
    let line = smush_viewer::cli::render_command(
        Some(input),
        std::path::Path::new("out dir/mario.png"),
        &camera,
        &s,
    );
    let words = shlex::split(&line).unwrap_or_else(|| panic!("unquotable: {line}"));
    assert_eq!(&words[..2], ["smush-viewer", "render"], "{line}");
    let parsed = RenderCommand::try_parse_from(
        std::iter::once("smush-viewer".to_string()).chain(words[2..].iter().cloned()),
    )
    .unwrap_or_else(|e| panic!("{line}: {e}"))
    .render;
    assert_eq!(parsed.inputs, [input.to_path_buf()]);
    assert_eq!(
        parsed.output.as_deref(),
        Some(std::path::Path::new("out dir/mario.png"))
    );
    assert_eq!(parsed.camera, Some(Vec3::new(20.0, -10.0, 5.0)));
    assert_eq!(parsed.target, Some(camera.target));
    assert_eq!(parsed.fov, 40.0);
    let back = smush_viewer::cli::settings_for(&parsed);
    assert_eq!((back.width, back.height), (200, 100));
    assert_eq!(back.background, s.background, "{line}");
    assert_eq!(
        (back.bloom, back.grid, back.debug_mode, back.msaa),
        (false, true, DebugMode::Normals, 1)
    );
    assert_eq!(back.toggles, s.toggles);
    assert!(
        (back.light.direction - s.light.direction).length() < 1e-5,
        "{line}"
    );
    assert_eq!(
        (back.light.color, back.light.intensity),
        (s.light.color, 2.0)
    );
    // Defaults stay off the line.
    assert!(
        !line.contains("--no-post") && !line.contains("--no-diffuse"),
        "{line}"
    );
}
