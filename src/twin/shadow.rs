//! CPU twins of the variance shadow map (shaders/shadow.wgsl, shaders/shadow_common.wgsl).
use glam::{Mat4, Vec3};

/// shaders/shadow_common.wgsl `variance_shadow` (material_facts.md 6.7): 1 lit, 0 shadowed.
pub fn variance_shadow(m1: f32, m2: f32, z: f32) -> f32 {
    let variance = (m2 - m1 * m1 + 0.001).clamp(0.0, 1.0);
    let t = (z - m1).max(0.0);
    (variance / (variance + t * t)).powi(4)
}

/// shaders/shadow.wgsl `fs_moments`: (E[d], E[d²]) of a 2×2 block of depths.
pub fn moments(depths: [f32; 4]) -> (f32, f32) {
    let m1 = depths.iter().sum::<f32>() * 0.25;
    let m2 = depths.iter().map(|d| d * d).sum::<f32>() * 0.25;
    (m1, m2)
}

/// shaders/shadow_common.wgsl `shadow_coords`: moments-map uv (top-left origin) and depth.
pub fn shadow_coords(light_view_projection: Mat4, world: Vec3) -> Vec3 {
    let ndc = light_view_projection.project_point3(world);
    Vec3::new(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5, ndc.z)
}
