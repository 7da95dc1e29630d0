//! CPU twins of the shader formulas. Each mirrors one WGSL function (named in its doc) so tests
//! can render on the GPU and compare read-back pixels with the same formula computed here.
use crate::scene::TextureData;
use glam::Vec3;

/// shaders/bloom.wgsl `bloom_threshold` (guide, Bloom).
pub fn bloom_threshold(c: Vec3) -> Vec3 {
    let component_max = c.max_element().max(0.001);
    let scale = (0.925 * -0.5 + component_max).max(0.0);
    c / component_max * scale * 6.0
}

/// shaders/model.wgsl `roughness_to_lod` (guide, Specular Cube).
pub fn roughness_to_lod(roughness: f32) -> f32 {
    let r = roughness.max(0.01);
    let r2 = r * r;
    ((1.0 / r2) * 2.0 - 2.0).log2() * -0.4545 + 4.0
}

/// shaders/material_model.wgsl `prm_specular` (guide, PRM → Specular; Hair Materials).
pub fn prm_specular(prm_a: f32, use_prm_alpha: bool, anisotropic_rotation: bool) -> f32 {
    if use_prm_alpha && !anisotropic_rotation {
        prm_a
    } else {
        0.16
    }
}

/// shaders/model.wgsl `specular_f0` (guide, PRM → Specular).
pub fn specular_f0(albedo: Vec3, specular: f32, metalness: f32) -> Vec3 {
    Vec3::splat(specular * 0.2).lerp(albedo, metalness)
}

/// Trilinear sample of a 16³ RGBA8 LUT with clamp-to-edge, as the GPU sampler does.
pub fn sample_lut(lut: &TextureData, uvw: Vec3) -> Vec3 {
    let n = lut.width as usize;
    let texel = |x: usize, y: usize, z: usize| {
        let i = ((z * n + y) * n + x) * 4;
        Vec3::new(
            lut.data[i] as f32,
            lut.data[i + 1] as f32,
            lut.data[i + 2] as f32,
        ) / 255.0
    };
    let coord = |c: f32| {
        let f = (c * n as f32 - 0.5).clamp(0.0, (n - 1) as f32);
        let i0 = f.floor() as usize;
        (i0, (i0 + 1).min(n - 1), f - i0 as f32)
    };
    let (x0, x1, tx) = coord(uvw.x);
    let (y0, y1, ty) = coord(uvw.y);
    let (z0, z1, tz) = coord(uvw.z);
    let c00 = texel(x0, y0, z0).lerp(texel(x1, y0, z0), tx);
    let c10 = texel(x0, y1, z0).lerp(texel(x1, y1, z0), tx);
    let c01 = texel(x0, y0, z1).lerp(texel(x1, y0, z1), tx);
    let c11 = texel(x0, y1, z1).lerp(texel(x1, y1, z1), tx);
    c00.lerp(c10, ty).lerp(c01.lerp(c11, ty), tz)
}

/// shaders/post.wgsl `post_processing` (guide, Post Processing → Code Sample).
pub fn post_processing(linear: Vec3, lut: &TextureData) -> Vec3 {
    let srgb = linear.max(Vec3::ZERO).powf(0.454545);
    let uvw = srgb * 0.9375 + Vec3::splat(0.03125);
    let graded = sample_lut(lut, uvw);
    let result = ((graded - srgb) * 0.99961 + srgb) * 1.3703;
    result.max(Vec3::ZERO).powf(2.2)
}

/// The sRGB encode the output target applies, to 8 bits.
pub fn encode_srgb8(linear: Vec3) -> [u8; 3] {
    let e =
        |c: f32| (crate::scene::settings::linear_to_srgb(c.clamp(0.0, 1.0)) * 255.0).round() as u8;
    [e(linear.x), e(linear.y), e(linear.z)]
}

// ---- material model (shaders/material_model.wgsl), same names ----

use glam::{Vec2, Vec4};

pub fn transform_uv(uv: Vec2, t: Vec4) -> Vec2 {
    Vec2::new(t.x * (uv.x - t.z), 1.0 - t.y * (1.0 - uv.y - t.w))
}

pub fn scrolled(t: Vec4, scroll: bool, seconds: f32) -> Vec4 {
    if scroll {
        Vec4::new(t.x, t.y, t.z * seconds, t.w * seconds)
    } else {
        t
    }
}

pub fn sprite_sheet_uv(uv: Vec2, sheet: Vec4, select_mode: bool, frame_index: f32) -> Vec2 {
    let cols = sheet.x.round().max(1.0);
    let rows = sheet.y.round().max(1.0);
    let fps = sheet.z.round().max(1.0);
    let count = sheet.w.round().max(1.0);
    let mut out = uv;
    let index = if select_mode {
        out /= Vec2::new(cols, rows);
        (fps - 1.0) % count
    } else {
        (frame_index / fps).floor() % count
    };
    out.x += (index % cols) / cols;
    out.y += (index / cols).floor() / rows;
    out
}

/// The game's colour-set scales (colorSet1..7).
pub fn scale_color_set(which: u32, raw: Vec4) -> Vec4 {
    match which {
        1 | 3 | 4 => raw * 2.0,
        2 => (raw.truncate() * raw.truncate() * 7.0).extend(raw.w),
        5 => raw * 3.0,
        _ => raw,
    }
}

pub fn blend_layer(base: Vec3, layer: Vec3, factor: f32, additive: bool) -> Vec3 {
    if additive {
        base + layer * factor
    } else {
        base.lerp(layer, factor.clamp(0.0, 1.0))
    }
}

/// `channels`: the program's read mask of the layer texture (1 = read), rgba.
pub fn layer_factor(alpha: f32, channels: Vec4, mask: f32, masked: bool) -> f32 {
    if masked {
        mask
    } else if channels.w != 0.0 {
        alpha
    } else if channels.truncate() != Vec3::ZERO {
        1.0
    } else {
        0.0
    }
}

pub fn nor_tangent_normal(nor: Vec2) -> Vec3 {
    let x = 2.0 * nor.x - 1.0;
    let y = 2.0 * nor.y - 1.0;
    Vec3::new(x, y, (1.0 - x * x - y * y).max(0.0).sqrt())
}

pub fn combine_dual_nor(nor1: Vec2, nor2: Vec2) -> Vec2 {
    nor1 + nor2 - Vec2::ONE
}

pub fn fresnel_schlick(cos_theta: f32, f0: Vec3) -> Vec3 {
    f0 + (Vec3::ONE - f0) * (1.0 - cos_theta.clamp(0.0, 1.0)).powi(5)
}

pub fn ggx_distribution(n_dot_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    a2 / (std::f32::consts::PI * d * d)
}

pub fn smith_visibility(n_dot_l: f32, n_dot_v: f32, alpha: f32) -> f32 {
    let k = alpha * 0.5;
    let gl = n_dot_l / (n_dot_l * (1.0 - k) + k);
    let gv = n_dot_v / (n_dot_v * (1.0 - k) + k);
    gl * gv / (4.0 * n_dot_l * n_dot_v).max(1e-4)
}

pub fn skin_shading(n_dot_l: f32, sss_blend: f32, wrap: f32) -> f32 {
    let skin = (n_dot_l * wrap * 0.5 + 0.5).clamp(0.0, 1.0);
    n_dot_l.max(0.0) + (skin - n_dot_l.max(0.0)) * sss_blend
}

/// The scene's scale of emission and of the specular cube term: half, which the guide's
/// post-processing doubles back (shaders/model.wgsl, docs/design.md).
pub const EMISSION_SCALE: f32 = 0.5;
pub const CUBE_SCALE: f32 = 0.5;

pub fn diffuse_direct(light: Vec3, albedo: Vec3, shading: f32) -> Vec3 {
    light * albedo * shading / (std::f32::consts::PI * std::f32::consts::PI)
}

/// (rim colour, blend weight).
pub fn rim_light(
    rim: Vec4,
    albedo: Vec3,
    tint: f32,
    ambient: Vec3,
    n_dot_v: f32,
    n_dot_l: f32,
    occlusion: f32,
) -> (Vec3, f32) {
    let color =
        rim.truncate() * ambient * Vec3::ONE.lerp(albedo, tint).clamp(Vec3::ZERO, Vec3::ONE);
    let w = (1.0 - n_dot_v.clamp(0.0, 1.0)).powi(5) * rim.w * 0.6 * occlusion * n_dot_l.max(0.0);
    (color, w.clamp(0.0, 1.0))
}

pub fn angle_fade_alpha(n_dot_v: f32, cf19: f32, f0: f32) -> f32 {
    let n = cf19 + 1.0;
    let f0_ior = ((1.0 - n) / (1.0 + n)).powi(2);
    (f0_ior + (1.0 - f0_ior) * (1.0 - n_dot_v.clamp(0.0, 1.0)).powi(5)).max(f0)
}

pub fn transition_factor(nor_b: f32, threshold: f32) -> f32 {
    if nor_b >= 1.0 - threshold {
        1.0
    } else {
        0.0
    }
}

/// The SH ambient of shaders/model.wgsl `sh_ambient` with the frame's coefficients.
pub fn sh_ambient(n: Vec3) -> Vec3 {
    use crate::render::frame::{SH_BLUE, SH_GREEN, SH_RED};
    let v = n.extend(1.0);
    Vec3::new(
        v.dot(Vec4::from(SH_RED)),
        v.dot(Vec4::from(SH_GREEN)),
        v.dot(Vec4::from(SH_BLUE)),
    )
}

pub fn ggx_anisotropic(
    n_dot_h: f32,
    t_dot_h: f32,
    b_dot_h: f32,
    roughness: f32,
    anisotropy: f32,
) -> f32 {
    let r = roughness.max(0.01);
    let ax = (r * r * (1.0 + anisotropy)).max(0.0001);
    let ay = (r * r / (1.0 + anisotropy)).max(0.0001);
    let d = (t_dot_h * t_dot_h) / (ax * ax) + (b_dot_h * b_dot_h) / (ay * ay) + n_dot_h * n_dot_h;
    1.0 / (std::f32::consts::PI * ax * ay * d * d)
}
pub mod prefilter;
pub mod shadow;
