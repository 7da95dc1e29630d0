//! Loaders: files on disk → `scene` data. Errors name the file and the reason.
pub mod blank;
pub mod builtin;
pub mod demo;
pub mod environment;
pub mod error;
pub mod gltf;
pub mod lut;
pub mod matl_floats;
pub mod matl_json;
pub mod model_folder;
pub mod nutexb;
pub mod program_params;
pub mod sample_animated;
pub mod sample_folder;
pub mod save;
pub mod scene_group;
pub mod stage;
pub mod texture_error;
pub mod texture_export;

pub use error::LoadError;
pub use texture_error::TextureError;

use crate::error::Result;
use crate::scene::Scene;
use std::path::Path;

/// Loads one model from a path: `.gltf`/`.glb` files or a model folder (a directory holding
/// `model.numshb`). Never panics: a bug in a loader becomes this input's error.
pub fn load_model(path: &Path) -> Result<Scene> {
    error::catch_panic(path, "loading", || load_model_unguarded(path))
}

fn load_model_unguarded(path: &Path) -> Result<Scene> {
    crate::limits::metadata(path).map_err(LoadError::from)?;
    if path.is_dir() && model_folder::is_model_folder(path) {
        return model_folder::load(path);
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase());
    match ext.as_deref() {
        Some("gltf") | Some("glb") => gltf::load(path),
        _ if path.is_dir() => Err(LoadError::NotModelFolder {
            path: path.to_path_buf(),
            reason: model_folder::missing_mesh_reason(path),
        }
        .into()),
        _ => Err(LoadError::Unsupported {
            path: path.to_path_buf(),
        }
        .into()),
    }
}

/// Finds the models below a directory (sorted, so batch output is stable): `.gltf`/`.glb`
/// files and model folders. A model folder is one model: the search does not descend into it.
pub fn find_models(dir: &Path) -> Result<Vec<std::path::PathBuf>> {
    if model_folder::is_model_folder(dir) || model_folder::lacks_mesh_file(dir) {
        return Ok(vec![dir.to_path_buf()]);
    }
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(&d).map_err(LoadError::io(&d))?;
        for entry in entries.flatten() {
            let p = entry.path();
            if p.is_dir()
                && (model_folder::is_model_folder(&p) || model_folder::lacks_mesh_file(&p))
            {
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

/// Fails when the scene would render nothing: no mesh with a material and triangles. The
/// reason quotes the first warning (often the missing file that caused it).
pub fn ensure_drawable(scene: &Scene, path: &Path) -> std::result::Result<(), LoadError> {
    let drawable = scene
        .meshes
        .iter()
        .any(|m| m.material.is_some() && !m.indices.is_empty());
    if drawable {
        return Ok(());
    }
    let reason = match scene.warnings.first() {
        Some(w) if scene.meshes.is_empty() => format!("no mesh can be drawn ({w})"),
        Some(w) => format!("no mesh has a material ({w})"),
        None if scene.meshes.is_empty() => "the model has no meshes".to_string(),
        None => "no mesh has a material".to_string(),
    };
    Err(LoadError::NothingToDraw {
        path: path.to_path_buf(),
        reason,
    })
}

/// What `render` would otherwise draw wrongly without a word: materials some mesh uses whose
/// program is not in the game's table (drawn as a checkerboard) or whose shader label has no
/// render pass suffix, and meshes lacking a UV map or colour set their program reads (the
/// yellow checkerboard).
pub fn shader_warnings(scene: &Scene) -> Vec<String> {
    let db = crate::shader_db::ShaderDatabase::get();
    let mut out = Vec::new();
    for m in &scene.materials {
        if !scene
            .meshes
            .iter()
            .any(|mesh| mesh.material.as_ref() == Some(&m.label))
        {
            continue;
        }
        if db.program(&m.shader.program).is_none() {
            out.push(format!(
                "{}: material '{}': shader label '{}' is not in the game's program table; \
                 drawn as a checkerboard",
                scene.name,
                m.label,
                m.shader.to_label()
            ));
        } else if let Some(p) = db.program(&m.shader.program) {
            // What the shader draws as the yellow checkerboard: a UV map or colour set the
            // program reads that the mesh lacks (the rule `check` calls missing-attribute).
            for mesh in scene
                .meshes
                .iter()
                .filter(|mesh| mesh.material.as_ref() == Some(&m.label))
            {
                let missing: Vec<&str> = p
                    .attributes
                    .iter()
                    .map(|(a, _)| a.as_str())
                    // Normals and tangents the renderer fills in; only a missing UV map or
                    // colour set makes the checkerboard.
                    .filter(|a| !matches!(*a, "Position0" | "Normal0" | "Tangent0"))
                    .filter(|a| mesh.has_attribute(a) == Some(false))
                    .collect();
                if !missing.is_empty() {
                    out.push(format!(
                        "{}: mesh '{}': lacks {} required by material '{}' ({}); drawn as a \
                         yellow checkerboard (`check` lists the fix)",
                        scene.name,
                        mesh.name,
                        missing.join(", "),
                        m.label,
                        p.name
                    ));
                }
            }
        }
        if m.shader.pass.is_none() && db.program(&m.shader.program).is_some() {
            out.push(format!(
                "{}: material '{}': shader label '{}' has no render pass suffix \
                 (_opaque, _far, _sort, _near); drawn in the opaque pass",
                scene.name,
                m.label,
                m.shader.to_label()
            ));
        }
    }
    out
}
