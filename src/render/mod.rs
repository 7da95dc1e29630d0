//! One frame = ordered passes ([`passes`]): compute slot → shadow → `_opaque` → `_far` →
//! `_sort` (back to front) → bloom → `_near` → overlays → colour grading, into a [`View`]'s
//! targets, then readback. [`Renderer`] (view_builder.rs) prepares and records a frame.
pub mod animate;
pub mod bloom;
pub mod bones;
pub mod draw_lists;
pub mod edit;
pub mod error;
pub mod floor;
pub mod frame;
pub mod fullscreen;
pub mod fxaa;
pub mod grid;
pub mod interfaces;
pub mod lights;
mod material_list;
pub mod overlay;
pub mod passes;
pub mod post;
pub mod prefilter;
pub mod readback;
pub mod recorder;
pub mod shadow;
pub mod shadow_probe;
pub mod skinning;
pub mod targets;
pub mod view;
pub mod view_builder;

pub use animate::BoundAnimation;
pub use error::RenderError;
pub use passes::{ComputeJob, FramePass};
pub use recorder::{FrameStats, PassStats};
pub use view::View;
pub use view_builder::{FrameProfile, GpuScene, Renderer, Timing, MEASURED, WARM_UP};
