//! The Rust side of the shader interface, generated at build time from `shaders/` (build.rs):
//! - [`bindings`]: wgsl_to_wgpu's structs (every uniform/storage block, `bytemuck` with
//!   compile-time offset checks), constants (`PROGRAM_*`, `RENDER_*`, `DEBUG_*`, ...), vertex
//!   input layouts and override constants. A struct imported by several programs is generated
//!   once, in the module named after its WGSL module (`frame::FrameUniforms`).
//! - [`layouts`]: per program the composed WGSL and its bind group layout entries, reflected from
//!   the `@group/@binding` declarations, and the groups each pipeline uses.
//! - [`programs`]: the one registry of programs and pipelines.
//!
//! Cheap: constants and plain data only. To add a uniform field, edit the WGSL struct: the Rust
//! struct follows at the next build.
pub mod compose;
pub mod programs;
pub mod registry;

#[allow(
    clippy::all,
    clippy::unwrap_used,
    clippy::expect_used,
    dead_code,
    unused_imports,
    non_snake_case,
    non_upper_case_globals,
    missing_docs,
    unreachable_pub
)]
pub mod bindings {
    include!(concat!(env!("OUT_DIR"), "/shader_bindings.rs"));
}

#[allow(clippy::all, dead_code)]
pub mod layouts {
    include!(concat!(env!("OUT_DIR"), "/shader_layouts.rs"));
}

pub use bindings::{frame, material, mesh, shadow_common};
