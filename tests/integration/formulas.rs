//! The post-processing function and the bloom threshold: GPU passes vs their CPU twins.
use crate::common::*;
use glam::Vec3;
use smush_viewer::load::lut;
use smush_viewer::scene::TextureData;
use smush_viewer::twin;

/// Known HDR colours, including values above 1 and near black.
fn test_colors() -> Vec<Vec3> {
    let mut v = Vec::new();
    for &a in &[0.0f32, 0.02, 0.18, 0.5, 0.9, 1.4] {
        for &b in &[0.05f32, 0.35, 0.8] {
            v.push(Vec3::new(a, b, (a + b) * 0.5));
            v.push(Vec3::new(b, a * 0.5, a));
        }
    }
    v.truncate(32);
    v
}

/// Rounds through f16 exactly as the HDR target stores the values.
fn f16(v: Vec3) -> Vec3 {
    let h = |c: f32| half::f16::from_f32(c).to_f32();
    Vec3::new(h(v.x), h(v.y), h(v.z))
}

/// A graded LUT: red boosted, blue crushed, green inverted a little.
fn graded_lut() -> TextureData {
    let mut t = lut::identity();
    for px in t.data.chunks_exact_mut(4) {
        let (r, g, b) = (
            px[0] as f32 / 255.0,
            px[1] as f32 / 255.0,
            px[2] as f32 / 255.0,
        );
        px[0] = (r.sqrt() * 255.0).round() as u8;
        px[1] = ((0.1 + 0.8 * g) * 255.0).round() as u8;
        px[2] = (b * b * 255.0).round() as u8;
    }
    t
}

fn check_post(lut_data: &TextureData) {
    let mut r = renderer().restoring(Shared::Lut);
    r.set_lut(lut_data).expect("lut");
    let colors = test_colors();
    let (w, h) = (colors.len() as u32, 1);
    let hdr: Vec<[f32; 4]> = colors.iter().map(|c| [c.x, c.y, c.z, 1.0]).collect();
    let mut s = settings(w, h);
    s.bloom = false;
    let img = r.post_process_pixels(w, h, &hdr, &s).expect("post");
    assert_no_gpu_errors(&r);
    // Identity LUT back, and the renderer free for other tests while this one compares.
    drop(r);
    for (i, c) in colors.iter().enumerate() {
        let expected = twin::encode_srgb8(twin::post_processing(f16(*c), lut_data));
        let got = img.get_pixel(i as u32, 0);
        for ch in 0..3 {
            let d = (got[ch] as i32 - expected[ch] as i32).abs();
            assert!(
                d <= 1,
                "colour {c:?}: GPU {:?} vs twin {expected:?} (channel {ch} differs by {d}/255)",
                &got.0[..3]
            );
        }
        assert_eq!(got[3], 255);
    }
}

#[test]
fn post_processing_matches_twin_identity_lut() {
    check_post(&lut::identity());
}

#[test]
fn post_processing_matches_twin_graded_lut() {
    check_post(&graded_lut());
}

/// The shipped neutral strip, decoded by the loader.
fn shipped_neutral() -> TextureData {
    let img = image::open(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/neutral_lut.png"
    ))
    .expect("asset")
    .to_rgba8();
    lut::from_strip(&img).expect("neutral strip")
}

#[test]
fn lut_strip_axes_red_column_green_row_blue_tile() {
    // One strip per axis in which only that channel varies, placed as the published strip
    // lays it out: red = x mod 16, green = y, blue = x div 16.
    for axis in 0..3usize {
        let strip = image::RgbaImage::from_fn(256, 16, |x, y| {
            let index = [x % 16, y, x / 16][axis];
            let mut p = [0, 0, 0, 255];
            p[axis] = (index * 17) as u8;
            image::Rgba(p)
        });
        let t = lut::from_strip(&strip).expect("strip");
        for (i, texel) in t.data.chunks_exact(4).enumerate() {
            // Texel order: red fastest, then green, then blue.
            let index = [i % 16, i / 16 % 16, i / 256][axis];
            let mut expected = [0, 0, 0, 255];
            expected[axis] = (index * 17) as u8;
            assert_eq!(texel, expected, "axis {axis}, texel {i}");
        }
    }
    // The shipped neutral strip decodes to the separable neutral LUT (levels 0, 15, 30, 46, …).
    let shipped = shipped_neutral();
    assert!(shipped.data == lut::neutral().data, "shipped neutral strip");
    assert_eq!(&lut::NEUTRAL_LEVELS[..4], &[0, 15, 30, 46]);
}

#[test]
fn neutral_strip_keeps_hues_on_the_gpu() {
    // Saturated colours through the shipped neutral strip: yellow stays yellow (it turned
    // magenta when green was read from the tile), and so on for each pair of channels.
    let neutral = shipped_neutral();
    let colors = [
        Vec3::new(0.8, 0.8, 0.0),
        Vec3::new(0.8, 0.0, 0.8),
        Vec3::new(0.0, 0.8, 0.8),
        Vec3::new(0.0, 0.6, 0.0),
        Vec3::new(0.0, 0.0, 0.6),
    ];
    let mut r = renderer().restoring(Shared::Lut);
    r.set_lut(&neutral).expect("lut");
    let hdr: Vec<[f32; 4]> = colors.iter().map(|c| [c.x, c.y, c.z, 1.0]).collect();
    let mut s = settings(colors.len() as u32, 1);
    s.bloom = false;
    let img = r
        .post_process_pixels(colors.len() as u32, 1, &hdr, &s)
        .expect("post");
    assert_no_gpu_errors(&r);
    drop(r);
    for (i, c) in colors.iter().enumerate() {
        let got = img.get_pixel(i as u32, 0);
        for ch in 0..3 {
            if c[ch] > 0.0 {
                assert!(got[ch] > 200, "{c:?} came out {:?}", &got.0[..3]);
            } else {
                assert!(got[ch] < 30, "{c:?} came out {:?}", &got.0[..3]);
            }
        }
        let expected = twin::encode_srgb8(twin::post_processing(f16(*c), &neutral));
        for ch in 0..3 {
            assert!((got[ch] as i32 - expected[ch] as i32).abs() <= 1, "{c:?}");
        }
    }
}

#[test]
fn post_processing_with_identity_lut_brightens_like_the_guide_says() {
    // The guide: a 180/255 albedo-like value appears almost white after post-processing.
    let l = lut::identity();
    let grey = twin::post_processing(
        Vec3::splat(smush_viewer::scene::settings::srgb_to_linear(180.0 / 255.0)),
        &l,
    );
    assert!(grey.x > 0.85, "{grey:?}");
}

#[test]
fn bloom_threshold_matches_twin() {
    let mut r = renderer();
    let quadrants = [
        Vec3::new(0.3, 0.3, 0.3),
        Vec3::new(1.0, 0.5, 0.2),
        Vec3::new(2.0, 2.0, 2.0),
        Vec3::new(0.6, 0.9, 0.1),
    ];
    let (w, h) = (64u32, 64u32);
    let hdr: Vec<[f32; 4]> = (0..w * h)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            let q = quadrants[((y >= h / 2) as usize) * 2 + (x >= w / 2) as usize];
            [q.x, q.y, q.z, 1.0]
        })
        .collect();
    let (bw, bh, out) = r.bloom_threshold_pixels(w, h, &hdr).expect("threshold");
    assert_no_gpu_errors(&r);
    // The chain is sized for the game's 1080-row frame (270 rows at 1/4) at any output size.
    assert_eq!(
        (bw, bh),
        smush_viewer::render::targets::bloom_level_size(w, h, 4)
    );
    // Upsampled: a texel's filter reaches one input pixel (bw / w texels) each side.
    let reach = (bw / w + 2) as i64;
    for y in 0..bh {
        for x in 0..bw {
            // Only texels whose footprint lies inside one quadrant.
            let near = |v: u32, n: u32| (v as i64 - (n / 2) as i64).abs() <= reach;
            if near(x, bw) || near(y, bh) {
                continue;
            }
            let q = quadrants[((y >= bh / 2) as usize) * 2 + (x >= bw / 2) as usize];
            let expected = twin::bloom_threshold(f16(q));
            let got = out[(y * bw + x) as usize];
            for ch in 0..3 {
                let tol = (1.0 / 255.0f32).max(expected[ch].abs() * 2e-3);
                assert!(
                    (got[ch] - expected[ch]).abs() <= tol,
                    "{q:?} at ({x},{y}): GPU {got:?} vs twin {expected:?}"
                );
            }
        }
    }
    // The threshold really cuts: a 0.3 grey gives no bloom, a 2.0 white a lot.
    assert_eq!(twin::bloom_threshold(Vec3::splat(0.3)), Vec3::ZERO);
    assert!(twin::bloom_threshold(Vec3::splat(2.0)).x > 8.0);
}
