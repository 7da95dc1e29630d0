//! Upload of scene data to the GPU: buffers, textures, samplers, one uniform block per
//! material and a pipeline cache. Calls that need the `Device` are marked costly in their docs;
//! those that only need the `Queue` are cheap.
pub mod context;
pub mod counters;
pub mod error_log;
pub mod hot_reload;
pub mod material;
pub mod mesh;
pub mod pipelines;
pub mod shaders;
pub mod textures;

pub use context::GpuContext;
pub use error_log::GpuError;

/// HDR colour target format (material_facts.md 9.5).
pub const HDR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Final output: the post-processing function writes linear values, the sRGB encode is the target's.
pub const OUTPUT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
