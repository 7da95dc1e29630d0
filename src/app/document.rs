//! An open model: its scene, its GPU upload, and what was last saved.
use crate::load;
use crate::render::{GpuScene, Renderer};
use crate::scene::Scene;
use std::path::{Path, PathBuf};

pub struct Document {
    /// `None` for the built-in demo scene.
    pub path: Option<PathBuf>,
    pub scene: Scene,
    pub gpu: GpuScene,
    /// The materials as last loaded or saved, for the modified marker.
    pub saved: Vec<crate::scene::Material>,
}

impl Document {
    /// Costly: uploads the scene (meshes, textures, one block per material).
    pub fn new(path: Option<PathBuf>, scene: Scene, renderer: &mut Renderer) -> Self {
        let gpu = renderer.upload_scene(&scene);
        Document {
            path,
            saved: scene.materials.clone(),
            scene,
            gpu,
        }
    }

    pub fn title(&self) -> String {
        match &self.path {
            Some(p) => p
                .file_name()
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_else(|| p.display().to_string()),
            None => "demo".to_string(),
        }
    }

    pub fn material_modified(&self, i: usize) -> bool {
        self.saved.get(i) != self.scene.materials.get(i)
    }

    pub fn is_modified(&self) -> bool {
        self.saved != self.scene.materials
    }

    /// Meshes that use material `i`, by index.
    pub fn meshes_of(&self, i: usize) -> Vec<usize> {
        let Some(label) = self.scene.materials.get(i).map(|m| m.label.as_str()) else {
            return Vec::new();
        };
        (0..self.scene.meshes.len())
            .filter(|&m| self.scene.meshes[m].material.as_deref() == Some(label))
            .collect()
    }
}

/// CPU side of opening a model (parse + decode), run on a worker thread so the window keeps
/// drawing. A `<model>.materials.json` saved by the editor is applied on top.
pub fn load_scene(path: &Path) -> crate::Result<Scene> {
    let mut scene = load::load_model(path)?;
    let json = super::save::json_path(Some(path));
    if json.is_file() {
        load::matl_json::apply_overrides(&mut scene, &json)?;
    }
    Ok(scene)
}
