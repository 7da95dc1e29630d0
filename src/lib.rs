//! smush_viewer: a wgpu renderer and material editor for Super Smash Bros. Ultimate models.
//!
//! Data flows down: `load` (files) → `scene` (CPU data) → `gpu` (upload) → `render` (frames)
//! → front ends (`cli`). `shader_db` (the game's program table), `shader_interface` (the Rust
//! side of the WGSL, generated at build time, and the shader registry) and `twin` (CPU
//! references of the shader formulas) are read by all of them.
pub mod anim;
pub mod app;
pub mod cli;
pub mod error;
pub mod error_text;
pub mod fuzz;
pub mod gpu;
pub mod limits;
pub mod load;
pub mod render;
pub mod scene;
pub mod shader_db;
pub mod shader_interface;
pub mod ssbh_error;
pub mod twin;
pub mod validate;

pub use error::{Error, Result};
