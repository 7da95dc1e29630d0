//! One frame = ordered passes: `_opaque` → `_far` → `_sort` (back to front) → bloom → `_near`
//! → colour grading, then readback. [`Renderer`] (view_builder.rs) runs a frame.
pub mod bloom;
pub mod edit;
pub mod frame;
pub mod fullscreen;
pub mod interfaces;
pub mod post;
pub mod prefilter;
pub mod readback;
pub mod shadow;
pub mod shadow_probe;
pub mod targets;
pub mod view_builder;

pub use view_builder::{GpuScene, Renderer};
