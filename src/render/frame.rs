//! The per-frame uniform block (group 0).
use crate::scene::{Camera, RenderSettings};

/// Bits of `FrameUniforms::flags[0]`, mirrored in shaders/model.wgsl (RENDER_*).
pub mod render_flags {
    pub const DIFFUSE: u32 = 1;
    pub const SPECULAR: u32 = 2;
    pub const EMISSION: u32 = 4;
}

/// The reference viewer's L1 SH ambient coefficients (material_facts.md 6.2).
pub const SH_RED: [f32; 4] = [0.14186, 0.04903, -0.082, 1.11054];
pub const SH_GREEN: [f32; 4] = [0.14717, 0.03699, -0.08283, 1.11036];
pub const SH_BLUE: [f32; 4] = [0.1419, 0.04334, -0.08283, 1.11018];

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub struct FrameUniforms {
    pub view_projection: [[f32; 4]; 4],
    pub eye: [f32; 4],
    pub light_direction: [f32; 4],
    pub light_color: [f32; 4],
    pub sh_red: [f32; 4],
    pub sh_green: [f32; 4],
    pub sh_blue: [f32; 4],
    pub flags: [u32; 4],
}

impl FrameUniforms {
    pub fn new(camera: &Camera, settings: &RenderSettings) -> Self {
        let aspect = settings.width as f32 / settings.height.max(1) as f32;
        let light = settings.light;
        FrameUniforms {
            view_projection: camera.view_projection(aspect).to_cols_array_2d(),
            eye: camera.eye().extend(1.0).to_array(),
            light_direction: light.direction.normalize_or_zero().extend(0.0).to_array(),
            light_color: (light.color * light.intensity).extend(1.0).to_array(),
            sh_red: SH_RED,
            sh_green: SH_GREEN,
            sh_blue: SH_BLUE,
            flags: [
                [
                    (settings.diffuse, render_flags::DIFFUSE),
                    (settings.specular, render_flags::SPECULAR),
                    (settings.emission, render_flags::EMISSION),
                ]
                .iter()
                .filter(|(on, _)| *on)
                .fold(0, |f, (_, bit)| f | bit),
                settings.width,
                settings.height,
                0,
            ],
        }
    }
}
