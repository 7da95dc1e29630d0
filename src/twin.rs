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

pub mod prefilter;
pub mod shadow;
