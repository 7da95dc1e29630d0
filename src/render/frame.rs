//! The per-frame uniform block (group 0; the light array beside it is in `lights.rs`).
use crate::scene::{Camera, RenderSettings};

/// The reference viewer's L1 SH ambient coefficients (material_facts.md 6.2).
pub const SH_RED: [f32; 4] = [0.14186, 0.04903, -0.082, 1.11054];
pub const SH_GREEN: [f32; 4] = [0.14717, 0.03699, -0.08283, 1.11036];
pub const SH_BLUE: [f32; 4] = [0.1419, 0.04334, -0.08283, 1.11018];

/// The frame block (shaders/frame.wgsl, generated): filled here once per frame.
pub use crate::shader_interface::frame::FrameUniforms;

impl FrameUniforms {
    /// For a view of `size` (width, height) px; `settings`' own size is not used.
    pub fn new(camera: &Camera, settings: &RenderSettings, size: (u32, u32)) -> Self {
        let aspect = size.0 as f32 / size.1.max(1) as f32;
        let scene = &settings.stage.scene;
        FrameUniforms {
            view_projection: camera.view_projection(aspect).to_cols_array_2d(),
            eye: camera.eye().extend(settings.time_seconds).to_array(),
            fresnel_color: scene.fresnel_color.to_array(),
            ibl_gain: scene.ibl_gain.extend(1.0).to_array(),
            sh_red: SH_RED,
            sh_green: SH_GREEN,
            sh_blue: SH_BLUE,
            flags: [
                settings.toggles.bits(),
                settings.debug_mode.code(),
                settings.transition.map(|(t, _)| t.code()).unwrap_or(0),
                settings.channel_mask as u32,
            ],
            params: [
                settings
                    .transition
                    .map(|(_, x)| x.clamp(0.0, 1.0))
                    .unwrap_or(0.0),
                0.0,
                0.0,
                0.0,
            ],
        }
    }
}
