//! `render --anim`: frames as numbered PNGs, animated GIF and APNG, clamped frames, a broken
//! nuanmb, and the argument refusals; pixels of the written files show the tracks.
use crate::common::*;
use smush_viewer::load::sample_animated::{self as sample, write_animated};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_smush-viewer"))
}

/// `render DIR --anim ANIM` with small, ungraded, unbloomed images (pixels are the sRGB of
/// the materials' colours) and `extra`.
fn render(dir: &Path, anim: &Path, extra: &[&str]) -> Output {
    bin()
        .args([
            "render",
            "--width",
            "64",
            "--height",
            "64",
            "--no-bloom",
            "--no-post",
        ])
        .args(["--msaa", "1", "--camera", "0,0,6", "--quiet"])
        .arg(dir)
        .arg("--anim")
        .arg(anim)
        .args(extra)
        .output()
        .unwrap()
}

fn srgb(c: glam::Vec4) -> [u8; 3] {
    let e = |x: f32| {
        let s = if x <= 0.003_130_8 {
            x * 12.92
        } else {
            1.055 * x.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0).round() as u8
    };
    [e(c.x), e(c.y), e(c.z)]
}

/// Pixels within 6 of `color`'s sRGB.
fn count(img: &image::RgbaImage, color: glam::Vec4) -> usize {
    let want = srgb(color);
    img.pixels()
        .filter(|p| (0..3).all(|i| (p[i] as i32 - want[i] as i32).abs() <= 6))
        .count()
}

/// The mean x of the pixels showing `color`.
fn mean_x(img: &image::RgbaImage, color: glam::Vec4) -> f32 {
    let want = srgb(color);
    let xs: Vec<f32> = img
        .enumerate_pixels()
        .filter(|(_, _, p)| (0..3).all(|i| (p[i] as i32 - want[i] as i32).abs() <= 6))
        .map(|(x, _, _)| x as f32)
        .collect();
    assert!(!xs.is_empty(), "no pixel of {want:?}");
    xs.iter().sum::<f32>() / xs.len() as f32
}

fn setup(name: &str) -> (PathBuf, PathBuf) {
    let dir = temp_dir(name);
    let model = dir.join("model");
    let anim = write_animated(&model).unwrap();
    (dir, anim)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn frames_write_one_numbered_png_each_showing_the_tracks() {
    let (dir, anim) = setup("anim_cli_frames");
    let out = dir.join("out/walk.png");
    let o = render(
        &dir.join("model"),
        &anim,
        &["--frames", "0..2", "-o", out.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("XDG_RUNTIME_DIR"), "{}", stderr(&o));
    let frames: Vec<image::RgbaImage> = (0..3)
        .map(|i| {
            let p = dir.join(format!("out/walk_{i:04}.png"));
            image::open(&p)
                .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
                .to_rgba8()
        })
        .collect();
    assert!(!dir.join("out/walk.png").exists());
    // Trans slides SLIDE a frame: the ball's centre moves right between frames 0 and 1.
    let moved = mean_x(&frames[1], sample::BALL_COLOR) - mean_x(&frames[0], sample::BALL_COLOR);
    assert!(moved > 1.0, "the ball moved {moved} px");
    // Frame 2: the ball is hidden, the body darker (CustomVector3 × DARKER).
    assert!(count(&frames[0], sample::BALL_COLOR) > 20);
    assert_eq!(
        count(&frames[2], sample::BALL_COLOR),
        0,
        "ball hidden at frame 2"
    );
    let darker = (sample::BODY_COLOR * sample::DARKER).truncate().extend(1.0);
    assert!(count(&frames[2], darker) > 20, "body darker at frame 2");
    assert_eq!(count(&frames[2], sample::BODY_COLOR), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn gif_and_apng_hold_every_frame_at_the_asked_rate() {
    let (dir, anim) = setup("anim_cli_gif");
    let gif = dir.join("walk.gif");
    let o = render(&dir.join("model"), &anim, &["--gif", gif.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    use image::AnimationDecoder;
    let file = std::io::BufReader::new(std::fs::File::open(&gif).unwrap());
    let frames = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    // The whole animation without --frames: frames 0, 1, 2.
    assert_eq!(frames.len(), 3);
    let (num, den) = frames[0].delay().numer_denom_ms();
    // 60 fps: GIF's hundredths of a second round it to 20 ms.
    assert!(
        (num as f32 / den as f32 - 20.0).abs() < 0.5,
        "{num}/{den} ms"
    );
    assert!(count(frames[0].buffer(), sample::BALL_COLOR) > 20);
    assert_eq!(count(frames[2].buffer(), sample::BALL_COLOR), 0);

    let apng = dir.join("walk.png");
    let o = render(
        &dir.join("model"),
        &anim,
        &[
            "--apng",
            apng.to_str().unwrap(),
            "--fps",
            "30",
            "--frames",
            "0..2:0.5",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&apng).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let control = reader.info().animation_control.unwrap();
    assert_eq!(control.num_frames, 5, "0, 0.5, 1, 1.5, 2");
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    reader.next_frame(&mut buf).unwrap();
    let fc = reader.info().frame_control.unwrap();
    assert_eq!((fc.delay_num, fc.delay_den), (1, 30));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_frame_past_the_end_is_clamped_with_a_warning() {
    let (dir, anim) = setup("anim_cli_clamp");
    let out = dir.join("late.png");
    let o = render(
        &dir.join("model"),
        &anim,
        &["--frame", "7.5", "-o", out.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("7.5") && err.contains("clamped"), "{err}");
    // Clamped to the last frame: the ball is hidden.
    let img = image::open(&out).unwrap().to_rgba8();
    assert_eq!(count(&img, sample::BALL_COLOR), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_broken_nuanmb_is_named_and_the_model_renders_in_its_bind_pose() {
    let (dir, _) = setup("anim_cli_broken");
    let bad = dir.join("broken.nuanmb");
    std::fs::write(&bad, b"not an animation").unwrap();
    let out = dir.join("rest.png");
    let o = render(
        &dir.join("model"),
        &bad,
        &["--frame", "2", "-o", out.to_str().unwrap()],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("broken.nuanmb"), "{}", stderr(&o));
    // The bind pose: the ball is there (frame 2 would hide it).
    let img = image::open(&out).unwrap().to_rgba8();
    assert!(count(&img, sample::BALL_COLOR) > 20);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn frame_options_without_an_animation_or_with_bad_values_are_refused() {
    let dir = temp_dir("anim_cli_refuse");
    for args in [
        vec!["render", "--frame", "3", "-o", "x.png"],
        vec!["render", "--frames", "0..3", "-o", "x.png"],
        vec![
            "render", "--anim", "a.nuanmb", "--frames", "3..1", "-o", "x.png",
        ],
        vec![
            "render", "--anim", "a.nuanmb", "--fps", "0", "--gif", "x.gif",
        ],
        vec![
            "render", "--anim", "a.nuanmb", "--gif", "x.gif", "-o", "y.png",
        ],
        vec!["render", "--anim", "a.nuanmb", "--gif", "x.png"],
    ] {
        let o = bin().current_dir(&dir).args(&args).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    }
    let _ = std::fs::remove_dir_all(&dir);
}
