//! One model folder of a scene made of several (a fighter's body and its weapon folders drawn
//! together, `load::scene_group`): which materials and meshes came from it, and the names
//! merging had to change so that saving gives the folder back its own.
use super::Material;
use std::ops::Range;
use std::path::PathBuf;

#[derive(Debug, Clone, PartialEq)]
pub struct ScenePart {
    /// The model folder.
    pub dir: PathBuf,
    /// Short name (the folder above the costume slot: `body`, `fireball`).
    pub name: String,
    /// Its materials in `Scene::materials`.
    pub materials: Range<usize>,
    /// Its meshes in `Scene::meshes`.
    pub meshes: Range<usize>,
    /// Material labels renamed because an earlier folder used them: (in the scene, own).
    pub renamed_labels: Vec<(String, String)>,
    /// Texture names renamed because an earlier folder had another texture of that name:
    /// (in the scene, own).
    pub renamed_textures: Vec<(String, String)>,
}

impl ScenePart {
    /// The folder's materials as its own `model.numatb` names them (labels and texture names
    /// back from the scene's), for saving into [`ScenePart::dir`].
    pub fn own_materials(&self, scene_materials: &[Material]) -> Vec<Material> {
        let back = |renames: &[(String, String)], name: &str| {
            renames
                .iter()
                .find(|(merged, _)| merged == name)
                .map(|(_, own)| own.clone())
        };
        scene_materials
            .get(self.materials.clone())
            .unwrap_or_default()
            .iter()
            .map(|m| {
                let mut m = m.clone();
                if let Some(own) = back(&self.renamed_labels, &m.label) {
                    m.label = own;
                }
                for t in m.textures.iter_mut().flatten() {
                    if let Some(own) = back(&self.renamed_textures, t) {
                        *t = own;
                    }
                }
                m
            })
            .collect()
    }
}
