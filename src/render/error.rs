//! What rendering can refuse. Every variant says what was asked and what the limit or the
//! problem is; causes with a type of their own are carried (`#[from]`).
use crate::scene::{SceneError, TextureDimension, TextureFormat};

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("image size {width}x{height} exceeds the device limit {limit}")]
    TooLarge { width: u32, height: u32, limit: u32 },
    #[error("nothing rendered yet")]
    NothingRendered,
    #[error("{what} readback: {got} bytes, expected {want}")]
    Readback {
        what: &'static str,
        got: usize,
        want: usize,
    },
    #[error("the view has {view} samples, the scene needs {scene}")]
    SampleCount { view: u32, scene: u32 },
    #[error("{got} pixels for {width}x{height}")]
    PixelCount { got: usize, width: u32, height: u32 },
    /// A texture the GPU could not take (the upload's own message, naming the texture).
    #[error(transparent)]
    Upload(#[from] crate::gpu::textures::UploadError),
    #[error("creating the post-processing pipelines failed (a compile thread panicked)")]
    PipelineThread,
    #[error("a cube map needs 6 layers, got {dimension:?} with {layers}")]
    NotACube {
        dimension: TextureDimension,
        layers: u32,
    },
    #[error("cube faces must be square, got {width}x{height}")]
    NotSquare { width: u32, height: u32 },
    #[error("a panorama must be a 2D image, got {dimension:?} {width}x{height}")]
    NotAPanorama {
        dimension: TextureDimension,
        width: u32,
        height: u32,
    },
    #[error("panorama {width}x{height} exceeds the device's texture limit {limit}; downscale it")]
    PanoramaTooLarge { width: u32, height: u32, limit: u32 },
    #[error("cube face size {size} exceeds the device limit {limit}")]
    CubeTooLarge { size: u32, limit: u32 },
    #[error("cannot read {0:?} texels")]
    Texels(TextureFormat),
    #[error("{got} bytes of texture data, expected {want}")]
    ShortTexture { got: usize, want: usize },
    #[error("read_cube_mip: needs an Rgba16Float cube with mip {0}")]
    CubeMip(u32),
    #[error(transparent)]
    Scene(#[from] SceneError),
}
