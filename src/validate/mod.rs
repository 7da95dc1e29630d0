//! Checks that need no GPU: naga validation of the WGSL ([`shaders`], [`report`]), the four
//! back ends ([`backends`]), the comparison of the shaders' `@group/@binding` declarations with
//! the Rust bind group layouts ([`bindings`]), and `check` (model folders against the game's
//! program table: [`check`], [`material`], [`texture`], [`skinning`]).
pub mod backends;
pub mod bindings;
pub mod check;
pub mod hidden_import;
pub mod material;
pub mod naga_text;
pub mod report;
pub mod shaders;
pub mod skinning;
pub mod texture;
pub mod wgsl_guard;

pub use check::{check_path, check_path_with, CheckReport, Finding, Severity};
pub use report::{validate_set, Checks, Report};
pub use shaders::{Diagnostic, ShaderErrors, ShaderSet, Stage};
