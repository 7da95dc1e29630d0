//! Colour grading LUTs: 16×16×16 RGBA8 unorm 3D textures (material_facts.md 7.2), from a
//! 256×16 strip PNG (the published neutral strip's layout: red = x mod 16, green = y, blue =
//! x div 16, one 16×16 tile per blue level) or a `.cube` file.
use super::{LoadError, TextureError};
use crate::error::Result;
use crate::scene::{TextureData, TextureDimension, TextureFormat};
use std::path::Path;

pub const SIZE: u32 = 16;

fn lut_texture(data: Vec<u8>) -> TextureData {
    TextureData {
        width: SIZE,
        height: SIZE,
        depth_or_layers: SIZE,
        mip_count: 1,
        format: TextureFormat::Rgba8Unorm,
        dimension: TextureDimension::D3,
        data,
    }
}

/// The per-axis levels of the published neutral strip (`assets/neutral_lut.png`) and of the
/// reference viewer's default stage LUT: a slight contrast curve, not index · 17.
pub const NEUTRAL_LEVELS: [u8; 16] = [
    0, 15, 30, 46, 64, 82, 101, 121, 140, 158, 176, 193, 209, 224, 240, 255,
];

/// A separable LUT: texel (r, g, b) = (levels[r], levels[g], levels[b]), red fastest.
fn separable(levels: &[u8; 16]) -> TextureData {
    let mut data = Vec::with_capacity((SIZE * SIZE * SIZE * 4) as usize);
    for b in levels {
        for g in levels {
            for r in levels {
                data.extend_from_slice(&[*r, *g, *b, 255]);
            }
        }
    }
    lut_texture(data)
}

/// The exact identity LUT (value = index · 17): grading that changes no colour.
pub fn identity() -> TextureData {
    separable(&std::array::from_fn(|i| (i * 17) as u8))
}

/// The published neutral LUT (what `assets/neutral_lut.png` decodes to): each output channel
/// follows only its own input axis, through [`NEUTRAL_LEVELS`], a slight S-curve. The default
/// without a stage LUT, as the reference viewer's: the game's neutral grading is this strip,
/// not the identity (darks read about 10% darker than through the identity).
pub fn neutral() -> TextureData {
    separable(&NEUTRAL_LEVELS)
}

/// The strip pixel holding LUT texel (r, g, b): tile b (left to right), column r, row g.
pub fn strip_pixel(r: u32, g: u32, b: u32) -> (u32, u32) {
    (b * SIZE + r, g)
}

/// From a 256×16 strip image laid out as [`strip_pixel`] says, reordered to the 3D texture's
/// red-fastest, then green, then blue texel order.
pub fn from_strip(img: &image::RgbaImage) -> std::result::Result<TextureData, TextureError> {
    if img.width() != SIZE * SIZE || img.height() != SIZE {
        return Err(TextureError::StripSize {
            width: img.width(),
            height: img.height(),
        });
    }
    let mut data = Vec::with_capacity((SIZE * SIZE * SIZE * 4) as usize);
    for b in 0..SIZE {
        for g in 0..SIZE {
            for r in 0..SIZE {
                let (x, y) = strip_pixel(r, g, b);
                let p = img.get_pixel(x, y);
                data.extend_from_slice(&[p[0], p[1], p[2], 255]);
            }
        }
    }
    Ok(lut_texture(data))
}

/// Parses an Adobe/Resolve `.cube` 3D LUT (LUT_3D_SIZE N, red fastest, values 0..1 unless
/// the default domain) and resamples it to 16³ with trilinear interpolation.
pub fn parse_cube(text: &str) -> std::result::Result<TextureData, TextureError> {
    let (size, values) = read_cube(text).map_err(TextureError::CubeSyntax)?;
    Ok(resample_cube(size, &values))
}

/// The `.cube` file's size and its size³ entries, red fastest. The error is this parser's own
/// wording of a syntax problem (no foreign cause to carry); `parse_cube` types it as
/// [`TextureError::CubeSyntax`].
fn read_cube(text: &str) -> std::result::Result<(usize, Vec<[f32; 3]>), String> {
    let mut size = 0usize;
    let mut min = [0.0f32; 3];
    let mut max = [1.0f32; 3];
    let mut values: Vec<[f32; 3]> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || line.starts_with("TITLE") {
            continue;
        }
        let mut words = line.split_whitespace();
        let first = words.next().unwrap_or_default();
        let floats = |words: std::str::SplitWhitespace| -> std::result::Result<Vec<f32>, String> {
            words
                .map(|w| {
                    w.parse::<f32>()
                        .map_err(|_| format!("line {}: '{w}' is not a number", n + 1))
                })
                .collect()
        };
        match first {
            "LUT_3D_SIZE" => {
                size = words
                    .next()
                    .and_then(|w| w.parse().ok())
                    .ok_or(format!("line {}: bad LUT_3D_SIZE", n + 1))?;
                if !(2..=256).contains(&size) {
                    return Err(format!(
                        "line {}: LUT_3D_SIZE {size} out of range 2..256",
                        n + 1
                    ));
                }
            }
            "LUT_1D_SIZE" => return Err("1D .cube LUTs are not supported; use a 3D LUT".into()),
            "DOMAIN_MIN" | "DOMAIN_MAX" => {
                let v = floats(words)?;
                if v.len() != 3 {
                    return Err(format!("line {}: {first} needs 3 numbers", n + 1));
                }
                let dst = if first == "DOMAIN_MIN" {
                    &mut min
                } else {
                    &mut max
                };
                dst.copy_from_slice(&v);
            }
            _ => {
                let mut v = vec![first
                    .parse::<f32>()
                    .map_err(|_| format!("line {}: unknown keyword '{first}'", n + 1))?];
                v.extend(floats(words)?);
                if v.len() != 3 {
                    return Err(format!("line {}: expected 3 numbers", n + 1));
                }
                values.push([v[0], v[1], v[2]]);
            }
        }
    }
    if min != [0.0; 3] || max != [1.0; 3] {
        return Err("only DOMAIN_MIN 0 0 0 / DOMAIN_MAX 1 1 1 .cube files are supported".into());
    }
    if size == 0 {
        return Err("no LUT_3D_SIZE line".into());
    }
    if values.len() != size * size * size {
        return Err(format!(
            "{} entries for LUT_3D_SIZE {size} (expected {})",
            values.len(),
            size * size * size
        ));
    }
    Ok((size, values))
}

/// Trilinear resampling of a size³ LUT to the 16³ one the shaders read.
fn resample_cube(size: usize, values: &[[f32; 3]]) -> TextureData {
    let at = |r: usize, g: usize, b: usize| values[r + g * size + b * size * size];
    let sample = |x: f32, y: f32, z: f32| -> [f32; 3] {
        let s = (size - 1) as f32;
        let (fx, fy, fz) = (x * s, y * s, z * s);
        let (x0, y0, z0) = (
            fx.floor() as usize,
            fy.floor() as usize,
            fz.floor() as usize,
        );
        let (x1, y1, z1) = (
            (x0 + 1).min(size - 1),
            (y0 + 1).min(size - 1),
            (z0 + 1).min(size - 1),
        );
        let (tx, ty, tz) = (fx - x0 as f32, fy - y0 as f32, fz - z0 as f32);
        let mut out = [0.0; 3];
        for (c, o) in out.iter_mut().enumerate() {
            let l = |a: f32, b: f32, t: f32| a + (b - a) * t;
            let c00 = l(at(x0, y0, z0)[c], at(x1, y0, z0)[c], tx);
            let c10 = l(at(x0, y1, z0)[c], at(x1, y1, z0)[c], tx);
            let c01 = l(at(x0, y0, z1)[c], at(x1, y0, z1)[c], tx);
            let c11 = l(at(x0, y1, z1)[c], at(x1, y1, z1)[c], tx);
            *o = l(l(c00, c10, ty), l(c01, c11, ty), tz);
        }
        out
    };
    let mut data = Vec::with_capacity((SIZE * SIZE * SIZE * 4) as usize);
    for b in 0..SIZE {
        for g in 0..SIZE {
            for r in 0..SIZE {
                let v = sample(r as f32 / 15.0, g as f32 / 15.0, b as f32 / 15.0);
                data.extend(v.iter().map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8));
                data.push(255);
            }
        }
    }
    lut_texture(data)
}

/// Loads `--lut FILE`: a 256×16 strip image, a `.cube` file or a `color_grading_lut.nutexb`.
pub fn load(path: &Path) -> Result<TextureData> {
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("nutexb"))
    {
        return crate::load::stage::lut_from_nutexb(path);
    }
    let is_cube = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("cube"));
    if is_cube {
        let text = crate::limits::CUBE_LUT.read_text(path)?;
        Ok(parse_cube(&text).map_err(LoadError::texture(path))?)
    } else {
        crate::limits::IMAGE.check(path)?;
        let img = image::open(path)
            .map_err(LoadError::texture(path))?
            .to_rgba8();
        Ok(from_strip(&img).map_err(LoadError::texture(path))?)
    }
}
