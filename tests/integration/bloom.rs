//! Bloom of a small highlight: the same glow (energy, shape) at any output size and sub-pixel
//! position (issue 12: the glow popped between 480, 500, 512… px and looked square).
use crate::common::*;
use smush_viewer::scene::settings::srgb_to_linear;
use smush_viewer::scene::Background;

/// Dim opaque background, linear.
const BACKGROUND: f32 = 0.02;
/// The highlight's HDR value (thresholded to ≈45) and radius as a fraction of the image width.
const HIGHLIGHT: f32 = 8.0;
const RADIUS: f32 = 0.015;

/// A disc of radius `RADIUS · w` centred `offset` pixels right/down of the image centre, with
/// 8×8 subsamples per pixel for its area coverage, over the dim background.
fn highlight(w: u32, h: u32, offset: (f32, f32)) -> Vec<[f32; 4]> {
    let (cx, cy) = (w as f32 * 0.5 + offset.0, h as f32 * 0.5 + offset.1);
    let r = RADIUS * w as f32;
    (0..w * h)
        .map(|i| {
            let (x, y) = ((i % w) as f32, (i / w) as f32);
            let mut inside = 0;
            for s in 0..64 {
                let sx = x + ((s % 8) as f32 + 0.5) / 8.0 - cx;
                let sy = y + ((s / 8) as f32 + 0.5) / 8.0 - cy;
                inside += (sx * sx + sy * sy <= r * r) as u32;
            }
            let c = BACKGROUND + (HIGHLIGHT - BACKGROUND) * inside as f32 / 64.0;
            [c, c, c, 1.0]
        })
        .collect()
}

/// Mean over the output pixels of (bloom on − bloom off), linear: the light bloom adds, per
/// pixel so that sizes compare. Colour grading off (it is tested on its own).
fn bloom_energy(r: &mut smush_viewer::render::Renderer, w: u32, h: u32, offset: (f32, f32)) -> f64 {
    let hdr = highlight(w, h, offset);
    let mut s = settings(w, h);
    s.background = Background::Color(glam::Vec3::splat(BACKGROUND));
    s.post_processing = false;
    let linear_sum = |img: &image::RgbaImage| -> f64 {
        img.pixels()
            .map(|p| srgb_to_linear(p[0] as f32 / 255.0) as f64)
            .sum()
    };
    s.bloom = true;
    let on = r.post_process_pixels(w, h, &hdr, &s).expect("bloom on");
    s.bloom = false;
    let off = r.post_process_pixels(w, h, &hdr, &s).expect("bloom off");
    assert_no_gpu_errors(r);
    (linear_sum(&on) - linear_sum(&off)) / (w * h) as f64
}

/// Largest relative spread (max − min) / mean of `values`.
fn spread(values: &[f64]) -> f64 {
    let max = values.iter().cloned().fold(f64::MIN, f64::max);
    let min = values.iter().cloned().fold(f64::MAX, f64::min);
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    (max - min) / mean
}

#[test]
fn bloom_energy_is_the_same_at_every_output_size() {
    let mut r = renderer();
    // Sizes with the remainders (mod 4, 8, 64) of the demo's 480…800 px, where the glow
    // alternated between a halo, nothing and a big square.
    let sizes = [96u32, 100, 108, 112, 120, 128, 134, 140, 150, 160];
    let energy: Vec<f64> = sizes
        .iter()
        .map(|&n| bloom_energy(&mut r, n, n, (0.0, 0.0)))
        .collect();
    let s = spread(&energy);
    assert!(
        s <= 0.10,
        "bloom energy varies by {:.0} % across sizes {sizes:?}: {energy:?}",
        s * 100.0
    );
    assert!(energy.iter().all(|e| *e > 1e-4), "no bloom: {energy:?}");
}

#[test]
fn bloom_energy_is_the_same_at_every_sub_pixel_position() {
    let mut r = renderer();
    // A quarter-pixel walk across one threshold texel (4 px) in x, y and diagonally.
    let offsets: Vec<(f32, f32)> = (0..8)
        .flat_map(|i| {
            let d = i as f32 * 0.5;
            [(d, 0.0), (0.0, d), (d, d)]
        })
        .collect();
    let energy: Vec<f64> = offsets
        .iter()
        .map(|&o| bloom_energy(&mut r, 128, 128, o))
        .collect();
    let s = spread(&energy);
    assert!(
        s <= 0.10,
        "bloom energy varies by {:.0} % across sub-pixel shifts {offsets:?}: {energy:?}",
        s * 100.0
    );
}

/// Bilinear read of a `w`-wide single-channel image at (x, y) in texel-centre coordinates.
fn bilinear(img: &[f32], w: usize, x: f32, y: f32) -> f32 {
    let (x0, y0) = (x.floor() as usize, y.floor() as usize);
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    let at = |x: usize, y: usize| img[y * w + x];
    let top = at(x0, y0) * (1.0 - fx) + at(x0 + 1, y0) * fx;
    let bottom = at(x0, y0 + 1) * (1.0 - fx) + at(x0 + 1, y0 + 1) * fx;
    top * (1.0 - fy) + bottom * fy
}

#[test]
fn bloom_glow_of_a_small_highlight_is_round() {
    let mut r = renderer();
    let n = 256u32;
    let hdr = highlight(n, n, (0.0, 0.0));
    let mut s = settings(n, n);
    s.post_processing = false;
    r.post_process_pixels(n, n, &hdr, &s).expect("bloom");
    let (bw, bh, bloom) = r.read_bloom().expect("read bloom");
    assert_no_gpu_errors(&r);
    let red: Vec<f32> = bloom.iter().map(|p| p[0]).collect();
    // The highlight's centre in bloom texels (texel centres at i + 0.5).
    let (cx, cy) = (bw as f32 * 0.5 - 0.5, bh as f32 * 0.5 - 0.5);
    let peak = bilinear(&red, bw as usize, cx, cy);
    assert!(peak > 0.05, "the highlight does not bloom: peak {peak}");
    // Falloff along the four axes and the four diagonals, out to where the glow is ~2 % of
    // its peak: a round glow falls off alike in every direction.
    let mut worst = (0.0f32, 0.0f32, 0.0f32);
    for step in 2..=24 {
        let d = step as f32;
        let q = d / std::f32::consts::SQRT_2;
        let axis = [(d, 0.0), (-d, 0.0), (0.0, d), (0.0, -d)];
        let diagonal = [(q, q), (-q, q), (q, -q), (-q, -q)];
        let mean = |dirs: &[(f32, f32)]| {
            dirs.iter()
                .map(|(dx, dy)| bilinear(&red, bw as usize, cx + dx, cy + dy))
                .sum::<f32>()
                / dirs.len() as f32
        };
        let (a, g) = (mean(&axis), mean(&diagonal));
        if a.max(g) < 0.02 * peak {
            break;
        }
        let relative = (a - g).abs() / a.max(g);
        if relative > worst.0 {
            worst = (relative, d, a / peak);
        }
    }
    assert!(
        worst.0 <= 0.10,
        "the glow is not round: along the axes and the diagonals it differs by {:.0} % at {} \
         bloom texels (where it is {:.0} % of the peak)",
        worst.0 * 100.0,
        worst.1,
        worst.2 * 100.0
    );
}
