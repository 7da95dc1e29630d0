//! smush_viewer: a wgpu renderer and material editor for Super Smash Bros. Ultimate models.
//!
//! Data flows down: `load` (files) → `scene` (CPU data) → `gpu` (upload) → `render` (frames)
//! → front ends (`cli`). `shader_db` (the game's program table) and `twin` (CPU references of
//! the shader formulas) are read by all of them.
pub mod cli;
pub mod error;
pub mod gpu;
pub mod load;
pub mod render;
pub mod scene;
pub mod shader_db;
pub mod twin;
pub mod validate;

pub use error::{Error, Result};
