//! Anti-aliasing choices (issue 23, `render --aa`): each one's edge error against a 4×4
//! supersampled render of the same view, and what FXAA must leave alone. The errors are printed
//! (`-- --nocapture`) for BENCHMARKS.md.
use crate::common::*;
use glam::Vec3;
use smush_viewer::load::demo::sphere;
use smush_viewer::render::{FramePass, Renderer};
use smush_viewer::scene::settings::srgb_to_linear;
use smush_viewer::scene::{AntiAliasing, Background, RenderPass, RenderSettings, Scene};

const N: u32 = 64;
const BACKGROUND: f32 = 0.02;

/// An emissive disc (a finely tessellated sphere seen head-on): edges at every angle.
fn disc() -> Scene {
    let mut scene = Scene::default();
    let m = unlit_material(&mut scene, "disc", RenderPass::Opaque, [235, 150, 60], 255);
    let mut s = sphere("disc", Vec3::ZERO, 0.8, 96, 48);
    s.material = Some(m.label.clone());
    scene.materials.push(m);
    scene.meshes.push(s);
    scene
}

fn picture(w: u32, h: u32, aa: AntiAliasing, background: Background) -> RenderSettings {
    let mut s = settings(w, h);
    s.background = background;
    s.bloom = false;
    s.post_processing = false;
    aa.apply(&mut s);
    s
}

/// Linear RGBA of an sRGB RGBA8 image.
fn linear(img: &image::RgbaImage) -> Vec<[f32; 4]> {
    img.pixels()
        .map(|p| {
            let c = |i: usize| srgb_to_linear(p[i] as f32 / 255.0);
            [c(0), c(1), c(2), p[3] as f32 / 255.0]
        })
        .collect()
}

/// The 4×4 box average of a `4N`-wide linear image (premultiplied while averaging).
fn downsample(big: &[[f32; 4]], n: u32) -> Vec<[f32; 4]> {
    (0..n * n)
        .map(|i| {
            let (x, y) = (i % n, i / n);
            let mut sum = [0.0f32; 4];
            for dy in 0..4 {
                for dx in 0..4 {
                    let p = big[((y * 4 + dy) * n * 4 + x * 4 + dx) as usize];
                    for c in 0..3 {
                        sum[c] += p[c] * p[3];
                    }
                    sum[3] += p[3];
                }
            }
            let a = sum[3] / 16.0;
            let rgb = |c: usize| if a > 0.0 { sum[c] / 16.0 / a } else { 0.0 };
            [rgb(0), rgb(1), rgb(2), a]
        })
        .collect()
}

fn render(r: &mut Renderer, s: &RenderSettings) -> Vec<[f32; 4]> {
    let scene = disc();
    let gpu = r.upload_scene(&scene);
    let img = r.render(&gpu, &front_ortho(1.0), s).expect("render");
    assert_no_gpu_errors(r);
    linear(&img)
}

/// Pixels the edge crosses: partly covered in the supersampled reference.
fn edge_pixels(reference: &[[f32; 4]], inside: [f32; 4], outside: [f32; 4]) -> Vec<usize> {
    let near = |a: [f32; 4], b: [f32; 4]| (0..4).all(|c| (a[c] - b[c]).abs() < 0.01);
    (0..reference.len())
        .filter(|&i| !near(reference[i], inside) && !near(reference[i], outside))
        .collect()
}

fn mean_error(img: &[[f32; 4]], reference: &[[f32; 4]], pixels: &[usize]) -> f32 {
    let sum: f32 = pixels
        .iter()
        .map(|&i| {
            (0..4)
                .map(|c| (img[i][c] - reference[i][c]).abs())
                .sum::<f32>()
        })
        .sum();
    sum / (pixels.len() * 4) as f32
}

/// Edge errors of off, FXAA and MSAA against the supersampled render, over `background`.
fn errors(r: &mut Renderer, background: Background) -> [f32; 3] {
    let reference = downsample(
        &render(r, &picture(4 * N, 4 * N, AntiAliasing::Off, background)),
        N,
    );
    let inside = reference[(N / 2 * N + N / 2) as usize];
    let outside = reference[0];
    let edges = edge_pixels(&reference, inside, outside);
    assert!(edges.len() > 100, "{} edge pixels", edges.len());
    let [off, fxaa, msaa] =
        [AntiAliasing::Off, AntiAliasing::Fxaa, AntiAliasing::Msaa4].map(|aa| {
            mean_error(
                &render(r, &picture(N, N, aa, background)),
                &reference,
                &edges,
            )
        });
    println!("edge error over {background:?} (mean |Δ| linear, {} edge pixels): off {off:.4}, fxaa {fxaa:.4}, 4× msaa {msaa:.4}", edges.len());
    [off, fxaa, msaa]
}

#[test]
fn fxaa_and_msaa_bring_edges_closer_to_a_supersampled_render() {
    let mut r = renderer();
    for background in [
        Background::Color(Vec3::splat(BACKGROUND)),
        Background::Transparent,
    ] {
        let [off, fxaa, msaa] = errors(&mut r, background);
        assert!(
            fxaa <= 0.75 * off,
            "FXAA edge error {fxaa} vs {off} without AA ({background:?})"
        );
        assert!(
            msaa <= 0.5 * off,
            "MSAA edge error {msaa} vs {off} without AA ({background:?})"
        );
    }
}

#[test]
fn fxaa_leaves_flat_areas_alone_and_runs_one_pass_after_post() {
    let mut r = renderer();
    let bg = Background::Color(Vec3::splat(BACKGROUND));
    let off = render(&mut r, &picture(N, N, AntiAliasing::Off, bg));
    let fxaa = render(&mut r, &picture(N, N, AntiAliasing::Fxaa, bg));
    let stats = r.last_frame_stats().expect("a frame").clone();
    // Pixels whose 5×5 neighbourhood is flat in the unfiltered image are untouched.
    let flat = |i: usize| {
        let (x, y) = ((i as u32 % N) as i32, (i as u32 / N) as i32);
        (-2..=2).all(|dy| {
            (-2..=2).all(|dx| {
                let (nx, ny) = (
                    (x + dx).clamp(0, N as i32 - 1),
                    (y + dy).clamp(0, N as i32 - 1),
                );
                let j = (ny as u32 * N + nx as u32) as usize;
                (0..4).all(|c| (off[j][c] - off[i][c]).abs() < 1e-3)
            })
        })
    };
    let mut checked = 0;
    for i in (0..off.len()).filter(|&i| flat(i)) {
        for c in 0..4 {
            assert!(
                (off[i][c] - fxaa[i][c]).abs() < 2e-3,
                "flat pixel {i}: {:?} became {:?}",
                off[i],
                fxaa[i]
            );
        }
        checked += 1;
    }
    assert!(checked > 1000, "{checked} flat pixels");
    // Post writes the graded target, then one fullscreen FXAA pass writes the output; the
    // model pass has one sample per pixel.
    let aa = stats.of(FramePass::Antialias);
    assert_eq!(
        (aa.passes, aa.fullscreen_draws),
        (1, 1),
        "{}",
        stats.table()
    );
    assert_eq!(stats.of(FramePass::Main).pixels, u64::from(N * N));
}

#[test]
fn the_default_anti_aliasing_follows_the_adapter() {
    assert_eq!(AntiAliasing::default_for(true), AntiAliasing::Fxaa);
    assert_eq!(AntiAliasing::default_for(false), AntiAliasing::Msaa4);
    for aa in AntiAliasing::ALL {
        let mut s = RenderSettings::default();
        aa.apply(&mut s);
        assert_eq!(s.anti_aliasing(), aa);
        assert_eq!(AntiAliasing::from_name(aa.name()), Some(aa));
    }
}

/// `render --aa`: the default on lavapipe (a software adapter) is FXAA, `--aa msaa` and
/// `--msaa 4` draw 4 samples, and `--aa` with `--msaa` is refused before any work.
#[test]
fn render_aa_option_picks_the_pass_and_refuses_a_conflict() {
    let bin = env!("CARGO_BIN_EXE_smush-viewer");
    let dir = temp_dir("cli_aa");
    let run = |extra: &[&str]| {
        std::process::Command::new(bin)
            .args([
                "render",
                "--width",
                "64",
                "--height",
                "64",
                "--profile",
                "-o",
            ])
            .arg(dir.join("aa.png"))
            .args(extra)
            .output()
            .unwrap()
    };
    let counts = |o: &std::process::Output| {
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    let model_line = |stderr: &str| {
        stderr
            .lines()
            .filter(|l| l.contains("opaque+far+sort") && l.contains("fullscreen-eq"))
            .map(str::to_string)
            .next()
            .unwrap_or_default()
    };
    let default = counts(&run(&[]));
    assert!(
        default.lines().any(|l| l.trim_start().starts_with("fxaa")),
        "lavapipe's default is FXAA: {default}"
    );
    assert!(
        model_line(&default).contains(" 1.00 fullscreen-eq"),
        "{default}"
    );
    for msaa in [&["--aa", "msaa"][..], &["--msaa", "4"][..]] {
        let out = counts(&run(msaa));
        assert!(
            model_line(&out).contains(" 4.00 fullscreen-eq"),
            "{msaa:?}: {out}"
        );
        assert!(
            !out.lines().any(|l| l.trim_start().starts_with("fxaa")),
            "{out}"
        );
    }
    let off = counts(&run(&["--aa", "off"]));
    assert!(
        !off.lines().any(|l| l.trim_start().starts_with("fxaa")),
        "{off}"
    );
    let both = run(&["--aa", "fxaa", "--msaa", "4"]);
    assert_eq!(both.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&both.stderr).contains("--msaa"));
}
