//! Specular cube prefiltering: GPU mips vs the CPU twin (`twin::prefilter`), blur growing with
//! the mip, constant environments staying constant, panorama orientation, bad files.
use crate::common::*;
use glam::{Vec2, Vec3, Vec4};
use smush_viewer::load::environment::{self, Environment};
use smush_viewer::render::prefilter::{
    read_cube_mip, Prefilter, BASE_SIZE, MIP_COUNT, SAMPLE_COUNT,
};
use smush_viewer::scene::{TextureData, TextureDimension, TextureFormat};
use smush_viewer::twin::prefilter::{self as tp, CpuCube};
use smush_viewer::twin::roughness_to_lod;

/// Six faces of `size`² texels from a function of (face, uv).
fn faces(size: u32, f: impl Fn(u32, Vec2) -> Vec4) -> Vec<Vec<Vec4>> {
    (0..6)
        .map(|face| {
            (0..size * size)
                .map(|i| {
                    let uv = (Vec2::new((i % size) as f32, (i / size) as f32) + 0.5) / size as f32;
                    f(face, uv)
                })
                .collect()
        })
        .collect()
}

fn cube_data(size: u32, faces: &[Vec<Vec4>]) -> TextureData {
    let data = faces
        .iter()
        .flatten()
        .flat_map(|v| v.to_array())
        .flat_map(|c| half::f16::from_f32(c).to_le_bytes())
        .collect();
    TextureData {
        width: size,
        height: size,
        depth_or_layers: 6,
        mip_count: 1,
        format: TextureFormat::Rgba16Float,
        dimension: TextureDimension::Cube,
        data,
    }
}

/// Prefilters on the GPU and reads every mip back: `mips[m][face][texel]`.
fn prefilter_gpu(source: &TextureData) -> Vec<Vec<Vec<[f32; 4]>>> {
    let r = renderer();
    let ctx = r.context();
    let p = Prefilter::new(&ctx.device);
    let cube = if source.dimension == TextureDimension::Cube {
        p.from_cube(&ctx.device, &ctx.queue, source)
    } else {
        p.from_equirect(&ctx.device, &ctx.queue, source)
    }
    .expect("prefilter");
    assert_eq!(cube.mip_count, MIP_COUNT);
    assert_eq!(cube.texture.width(), BASE_SIZE);
    let mips = (0..MIP_COUNT)
        .map(|m| read_cube_mip(&ctx.device, &ctx.queue, &cube, m).expect("read"))
        .collect();
    assert_no_gpu_errors(&r);
    mips
}

#[test]
fn mip_roughness_inverts_roughness_to_lod() {
    for i in 0..MIP_COUNT {
        let r = tp::lod_to_roughness(i as f32);
        assert!((0.01..=1.0).contains(&r));
        let lod = roughness_to_lod(r);
        assert!((lod - i as f32).abs() < 1e-3, "mip {i}: r {r} → lod {lod}");
    }
    // Mip 0 is nearly mirror-like, mip 6 nearly fully rough; out-of-range lods clamp.
    assert!(tp::lod_to_roughness(0.0) < 0.08);
    assert!(tp::lod_to_roughness(6.0) > 0.95);
    assert_eq!(tp::lod_to_roughness(-10.0), 0.01);
    assert_eq!(tp::lod_to_roughness(40.0), 1.0);
}

#[test]
fn cube_addressing_round_trips() {
    for face in 0..6 {
        for uv in [
            Vec2::new(0.1, 0.2),
            Vec2::new(0.5, 0.5),
            Vec2::new(0.9, 0.7),
        ] {
            let (f, back) = tp::direction_to_face(tp::cube_direction(face, uv));
            assert_eq!(f, face);
            assert!((back - uv).abs().max_element() < 1e-5);
        }
    }
}

#[test]
fn prefiltered_mips_match_the_twin() {
    // One bright face (+Y) over faces with distinct gradients, so direction errors show.
    let size = 16;
    let src = faces(size, |face, uv| {
        if face == 2 {
            Vec4::new(8.0, 6.0, 4.0, 1.0)
        } else {
            Vec4::new(0.1 + 0.1 * face as f32, uv.x, uv.y * 0.5, 1.0)
        }
    });
    let gpu = prefilter_gpu(&cube_data(size, &src));
    let cpu = CpuCube::new(size, &src);
    let mut worst = 0.0f32;
    let mut compared = 0;
    for mip in 0..MIP_COUNT {
        let n = BASE_SIZE >> mip;
        let step = (n / 8).max(1);
        for face in 0..6u32 {
            for y in (0..n).step_by(step as usize) {
                for x in (0..n).step_by(step as usize) {
                    let expected =
                        tp::prefilter_texel(&cpu, BASE_SIZE, mip, face, x, y, SAMPLE_COUNT);
                    let got = gpu[mip as usize][face as usize][(y * n + x) as usize];
                    let got = Vec3::new(got[0], got[1], got[2]);
                    // Tolerance: 1% + 0.005 (f16 storage, the GPU's filtering weight precision
                    // and its corner handling in seamless cube filtering).
                    let err =
                        ((got - expected).abs() / (expected.abs() * 0.01 + 0.005)).max_element();
                    worst = worst.max(err);
                    assert!(
                        err <= 1.0,
                        "mip {mip} face {face} texel ({x},{y}): GPU {got} vs twin {expected}"
                    );
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 1000, "{compared}");
    eprintln!("prefilter vs twin: worst error {worst:.3} of the tolerance");
}

/// Solid angle of texel (x, y) on an n² face (exact, from the corners' projected areas).
fn texel_solid_angle(n: u32, x: u32, y: u32) -> f32 {
    let area = |a: f32, b: f32| (a * b).atan2((a * a + b * b + 1.0).sqrt());
    let c = |i: u32| 2.0 * i as f32 / n as f32 - 1.0;
    let (x0, x1, y0, y1) = (c(x), c(x + 1), c(y), c(y + 1));
    area(x0, y0) - area(x0, y1) - area(x1, y0) + area(x1, y1)
}

#[test]
fn rougher_mips_are_blurrier() {
    // A small bright spot (2×2 texels at the +Z face centre) on a dark environment.
    let size = 32;
    let src = faces(size, |face, uv| {
        let spot = face == 4 && (uv - Vec2::splat(0.5)).abs().max_element() < 1.0 / size as f32;
        Vec4::new(if spot { 200.0 } else { 0.05 }, 0.05, 0.05, 1.0)
    });
    let gpu = prefilter_gpu(&cube_data(size, &src));
    let mut prev_peak_ratio = f32::MAX;
    let mut prev_spread = 0.0;
    let mut energy = Vec::new();
    for (mip, faces) in gpu.iter().enumerate() {
        let n = BASE_SIZE >> mip;
        let peak = faces.iter().flatten().map(|p| p[0]).fold(0.0, f32::max);
        let (mut total, mut spread) = (0.0, 0.0);
        for face in faces {
            for (i, p) in face.iter().enumerate() {
                let w = texel_solid_angle(n, i as u32 % n, i as u32 / n);
                total += p[0] * w;
                if p[0] > 0.1 * peak {
                    spread += w;
                }
            }
        }
        let mean = total / (4.0 * std::f32::consts::PI);
        let ratio = peak / mean;
        eprintln!("mip {mip}: peak {peak:.2}, mean {mean:.4}, peak/mean {ratio:.1}, spread {spread:.4} sr");
        // The peak falls with every mip down to 2×2 faces; a 1×1 face (mip 6) holds only the
        // face-centre direction, which is the spot's own, so its peak is not comparable.
        if mip < 6 {
            assert!(
                ratio < prev_peak_ratio,
                "mip {mip} is not blurrier: {ratio} ≥ {prev_peak_ratio}"
            );
        }
        // (Saturates at 2π sr, the hemisphere around the spot, in the roughest mips.)
        assert!(
            spread >= prev_spread - 1e-4,
            "mip {mip}: spread {spread} < {prev_spread}"
        );
        prev_peak_ratio = ratio;
        prev_spread = spread;
        energy.push(mean);
    }
    // Blurring moves energy; it never creates any. It loses some: the split-sum kernel is
    // normalised per output direction (Σ N·L), not per source texel, so a lone spot's
    // mean drops as the lobe widens (about 25% by mip 6 here).
    for e in &energy {
        assert!(
            *e <= energy[0] * 1.01 && *e > energy[0] * 0.6,
            "energy {energy:?}"
        );
    }
    assert!(
        prev_spread > 1.0,
        "the roughest mip still concentrates the light"
    );
}

fn assert_constant(gpu: &[Vec<Vec<[f32; 4]>>], value: Vec3, rel: f32) {
    for (mip, faces) in gpu.iter().enumerate() {
        for (face, texels) in faces.iter().enumerate() {
            for p in texels {
                let got = Vec3::new(p[0], p[1], p[2]);
                assert!(
                    ((got - value).abs() / value).max_element() <= rel,
                    "mip {mip} face {face}: {got} ≠ {value}"
                );
            }
        }
    }
}

#[test]
fn constant_environment_stays_constant_at_every_mip() {
    let c = Vec4::new(0.75, 2.5, 0.125, 1.0);
    let gpu = prefilter_gpu(&cube_data(16, &faces(16, |_, _| c)));
    // f16 storage: 2^-11 relative.
    assert_constant(&gpu, c.truncate(), 1e-3);
    // The same through the panorama path (Rgba32Float input).
    let (w, h) = (64, 32);
    let data: Vec<u8> = (0..w * h)
        .flat_map(|_| c.to_array())
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let pano = TextureData {
        width: w,
        height: h,
        depth_or_layers: 1,
        mip_count: 1,
        format: TextureFormat::Rgba32Float,
        dimension: TextureDimension::D2,
        data,
    };
    assert_constant(&prefilter_gpu(&pano), c.truncate(), 2e-3);
}

#[test]
fn panorama_sky_is_up_and_its_centre_faces_the_front() {
    // Sky (top half) bright blue-white, ground dark; a red band around u = 0.5 (world −Z).
    let (w, h) = (128u32, 64u32);
    let mut img = image::Rgb32FImage::new(w, h);
    for (x, y, p) in img.enumerate_pixels_mut() {
        let u = (x as f32 + 0.5) / w as f32;
        *p = if (u - 0.5).abs() < 0.06 && y > h / 4 && y < 3 * h / 4 {
            image::Rgb([6.0, 0.0, 0.0])
        } else if y < h / 2 {
            image::Rgb([3.0, 3.0, 4.0])
        } else {
            image::Rgb([0.2, 0.15, 0.1])
        };
    }
    let dir = temp_dir("pano");
    let path = dir.join("sky.hdr");
    image::DynamicImage::ImageRgb32F(img)
        .save(&path)
        .expect("write hdr");
    let Environment::Panorama(pano) = environment::load(&path).expect("load") else {
        panic!("an .hdr is a panorama");
    };
    let gpu = prefilter_gpu(&pano);
    let centre = |mip: usize, face: usize| {
        let n = BASE_SIZE as usize >> mip;
        gpu[mip][face][(n / 2) * n + n / 2]
    };
    // Cube +Y (what the model reads for an upward reflection) is sky, −Y ground.
    assert!(centre(0, 2)[2] > 3.5, "{:?}", centre(0, 2));
    assert!(centre(0, 3)[2] < 0.2, "{:?}", centre(0, 3));
    // World −Z (panorama centre) is cube +Z under the model's lookup; the band is there only.
    assert!(
        centre(0, 4)[0] > 5.0 && centre(0, 4)[1] < 0.5,
        "{:?}",
        centre(0, 4)
    );
    // Cube −Z (world +Z, behind the viewer) is plain horizon: no red.
    assert!(centre(0, 5)[0] < centre(0, 5)[2], "{:?}", centre(0, 5));
    // Rough mips mix sky into the horizon faces but keep up brighter than down.
    assert!(centre(4, 2)[2] > centre(4, 3)[2] * 3.0);
}

#[test]
fn bad_environment_files_are_errors_naming_the_file() {
    let dir = temp_dir("badenv");
    let garbage = dir.join("broken.hdr");
    std::fs::write(&garbage, b"#?RADIANCE\nthis is not a radiance file").expect("write");
    let tiny = dir.join("tiny.png");
    image::RgbaImage::new(1, 1).save(&tiny).expect("write");
    let cases = [
        (dir.join("missing.hdr"), ""),
        (garbage, ""),
        (tiny, "only 1x1"),
        (dir.join("scene.exr"), "OpenEXR"),
        (dir.join("notes.txt"), "unsupported"),
    ];
    for (path, reason) in cases {
        let err = environment::load(&path).expect_err("must fail").to_string();
        assert!(
            err.contains(&path.display().to_string()) && err.contains(reason),
            "{err}"
        );
    }
    // A non-cube TextureData is refused by the prefilter, not a panic or a wgpu error.
    let r = renderer();
    let ctx = r.context();
    let p = Prefilter::new(&ctx.device);
    let flat = TextureData::solid([1, 2, 3, 4], false);
    assert!(p.from_cube(&ctx.device, &ctx.queue, &flat).is_err());
    assert_no_gpu_errors(&r);
}

#[test]
fn rendering_reads_the_prefiltered_cube_through_replace_cubemap() {
    use smush_viewer::load::demo::pbr_material;
    use smush_viewer::scene::{RenderPass, Scene};
    use smush_viewer::shader_db::known;
    // A chrome quad facing the camera: its colour is direct specular + the environment × F,
    // so with constant environments c the HDR pixel is a + b·c, linear in c.
    let mut scene = Scene::default();
    let m = pbr_material(
        &mut scene,
        "chrome",
        known::PBR,
        RenderPass::Opaque,
        [200, 200, 200, 255],
        [1.0, 0.2, 1.0, 0.5],
    );
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(1.0));
    let mut r = renderer().restoring(Shared::StageCube);
    let mut pixel_for = |c: f32| {
        let ctx = r.context();
        let cube = Prefilter::new(&ctx.device)
            .from_cube(
                &ctx.device,
                &ctx.queue,
                &cube_data(8, &faces(8, |_, _| Vec4::splat(c))),
            )
            .expect("prefilter");
        r.set_stage_cube_texture(cube);
        let s = settings(16, 16);
        let hdr = render_hdr(&mut r, &scene, &front_ortho(2.0), &s);
        pixel(&hdr, 16, 8, 8)
    };
    let (p1, p2, p3) = (pixel_for(0.5), pixel_for(1.0), pixel_for(2.0));
    // The built-in stage cube back before the checks.
    drop(r);
    for ch in 0..3 {
        assert!(p2[ch] > p1[ch] && p3[ch] > p2[ch], "{p1:?} {p2:?} {p3:?}");
        let slope = (p3[ch] - p1[ch]) / (p2[ch] - p1[ch]);
        // (2 − 0.5) / (1 − 0.5) = 3; f16 target rounding.
        assert!((slope - 3.0).abs() < 0.05, "channel {ch}: slope {slope}");
    }
}
