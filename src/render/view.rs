//! Per-view resources: everything whose size or camera belongs to one view (targets, the bloom
//! chain's and post pass's bind groups, the frame block and light array, the grid block). One renderer draws
//! any number of views of different sizes in a frame: the viewport plus thumbnails or layer
//! exports, each its own [`View`].
use super::bloom::BloomBindings;
use super::targets::FrameTargets;

pub struct View {
    pub(crate) targets: FrameTargets,
    pub(super) bloom: BloomBindings,
    pub(super) post: wgpu::BindGroup,
    /// The LUT generation `post` was made with ([`super::Renderer::set_lut`] bumps it).
    pub(super) lut_generation: u64,
    /// The frame block and light array (group 0).
    pub(super) frame: super::lights::FrameBlock,
    pub(super) grid: super::grid::GridBindings,
    /// What its last frame recorded ([`super::Renderer::encode_frame`] fills it).
    pub(super) stats: super::recorder::FrameStats,
    /// The graded target FXAA reads, made by the view's first FXAA frame.
    pub(super) fxaa: Option<super::fxaa::FxaaBindings>,
}

impl View {
    pub fn width(&self) -> u32 {
        self.targets.hdr.width
    }

    pub fn height(&self) -> u32 {
        self.targets.hdr.height
    }

    /// Cheap: what the view's last frame recorded (passes, draws, pixels, creations).
    pub fn stats(&self) -> &super::recorder::FrameStats {
        &self.stats
    }

    pub fn samples(&self) -> u32 {
        self.targets.samples
    }

    /// The final image (sRGB RGBA8) as a plain `Rgba8Unorm` view, for display (egui).
    pub fn output_display(&self) -> &wgpu::TextureView {
        &self.targets.output_display
    }
}
