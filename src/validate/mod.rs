//! Checks that need no GPU: naga validation of the WGSL ([`shaders`], [`report`]), the four
//! back ends ([`backends`]) and the comparison of the shaders' `@group/@binding` declarations
//! with the Rust bind group layouts ([`bindings`]).
pub mod backends;
pub mod bindings;
pub mod report;
pub mod shaders;

pub use report::{validate_set, Checks, Report};
pub use shaders::{Diagnostic, ShaderErrors, ShaderSet, Stage};
