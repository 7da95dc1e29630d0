//! Loaders: files on disk → `scene` data. Errors name the file and the reason.
pub mod builtin;
pub mod demo;
pub mod environment;
pub mod gltf;
pub mod lut;
pub mod matl_json;
pub mod model_folder;
pub mod nutexb;
pub mod program_params;
pub mod sample_folder;
pub mod save;
pub mod stage;

use crate::error::{Error, Result};
use crate::scene::Scene;
use std::path::Path;

/// Loads one model from a path: `.gltf`/`.glb` files or a model folder (a directory holding
/// `model.numshb`).
pub fn load_model(path: &Path) -> Result<Scene> {
    if path.is_dir() && model_folder::is_model_folder(path) {
        return model_folder::load(path);
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    match ext.as_deref() {
        Some("gltf") | Some("glb") => gltf::load(path),
        _ if path.is_dir() => Err(Error::file(
            path,
            "not a model folder (no model.numshb); pass a model folder, .gltf or .glb",
        )),
        _ => Err(Error::file(
            path,
            "unsupported file type (expected .gltf or .glb)",
        )),
    }
}

/// Finds the models below a directory (sorted, so batch output is stable): `.gltf`/`.glb`
/// files and model folders. A model folder is one model: the search does not descend into it.
pub fn find_models(dir: &Path) -> Result<Vec<std::path::PathBuf>> {
    if model_folder::is_model_folder(dir) {
        return Ok(vec![dir.to_path_buf()]);
    }
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(&d).map_err(|e| Error::file(&d, e))?;
        for entry in entries.flatten() {
            let p = entry.path();
            if p.is_dir() && model_folder::is_model_folder(&p) {
                out.push(p);
            } else if p.is_dir() {
                stack.push(p);
            } else if matches!(
                p.extension()
                    .and_then(|e| e.to_str())
                    .map(|e| e.to_ascii_lowercase())
                    .as_deref(),
                Some("gltf") | Some("glb")
            ) {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}
