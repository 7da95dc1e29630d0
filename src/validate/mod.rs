//! Checks: `check` (model folders against the game's program table: [`check`], [`material`],
//! [`texture`]).
pub mod check;
pub mod material;
pub mod texture;

pub use check::{check_path, CheckReport, Finding, Severity};
