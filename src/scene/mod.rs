//! Plain CPU scene data: no wgpu here. Loaders produce it, `gpu` uploads it, the editor edits it.
pub mod camera;
pub mod command_line;
pub mod debug;
pub mod error;
pub mod lighting;
pub mod material;
pub mod mesh;
pub mod param_docs;
pub mod params;
pub mod part;
pub mod settings;
pub mod texture;

pub use camera::{Camera, Projection};
pub use debug::{DebugMode, Toggles, Transition};
pub use error::SceneError;
pub use lighting::{LightSet, SceneAttributes, StageLighting};
pub use material::{Material, RenderPass, ShaderLabel};
pub use mesh::{ColorSet, Mesh, UvSet};
pub use part::ScenePart;
pub use settings::{AntiAliasing, Background, Light, RenderSettings};
pub use texture::{TextureData, TextureDimension, TextureFormat};

use glam::Vec3;
use std::collections::HashMap;

/// One model (a glTF file, a model folder or the demo): meshes, the materials they name and the
/// textures the materials name.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    pub name: String,
    pub meshes: Vec<Mesh>,
    pub materials: Vec<Material>,
    /// Keyed by lower-case texture name without extension (names match case-insensitively).
    pub textures: HashMap<String, TextureData>,
    /// Non-fatal problems found while loading (missing textures, unsupported features).
    pub warnings: Vec<String>,
    /// The model's skeleton (`model.nusktb`), which skinned and rigid meshes follow; `None`
    /// for glTF, the demo, or a folder without a readable skeleton.
    pub skeleton: Option<crate::anim::Skeleton>,
    /// The model folders a scene of several is made of (`load::scene_group`), in order;
    /// empty for a scene of one model.
    pub parts: Vec<ScenePart>,
}

impl Scene {
    pub fn material(&self, label: &str) -> Option<&Material> {
        self.materials.iter().find(|m| m.label == label)
    }

    pub fn material_index(&self, label: &str) -> Option<usize> {
        self.materials.iter().position(|m| m.label == label)
    }

    pub fn add_texture(&mut self, name: &str, data: TextureData) {
        self.textures.insert(name.to_ascii_lowercase(), data);
    }

    /// Axis-aligned bounds of all meshes in world space, `None` for an empty scene.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let mut result: Option<(Vec3, Vec3)> = None;
        for mesh in &self.meshes {
            if let Some((lo, hi)) = mesh.world_bounds() {
                result = Some(match result {
                    Some((a, b)) => (a.min(lo), b.max(hi)),
                    None => (lo, hi),
                });
            }
        }
        result
    }
}
