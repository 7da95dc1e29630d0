//! Structural material edits: a material added, duplicated, deleted or moved. Unlike a
//! parameter edit (`edit`), the list itself changes, so the GPU materials are built again and
//! every mesh finds its material anew by label.
use super::view_builder::{drawn_bounds, receives_shadow, scene_samples, GpuScene, Renderer};
use crate::scene::Scene;

impl Renderer {
    /// Costly (needs a `Device`: one uniform buffer and bind group per material; pipelines
    /// come from the cache): makes `gpu`'s materials those of `scene` again, after the list
    /// changed, and points each uploaded mesh at its material by label. Returns the problems
    /// found (a material whose bind group failed), for the user.
    pub fn rebuild_materials(&mut self, gpu: &mut GpuScene, scene: &Scene) -> Vec<String> {
        let mut warnings = Vec::new();
        let samples = scene_samples(&scene.materials);
        let (materials, states) =
            self.build_materials(&scene.materials, &gpu.textures, samples, &mut warnings);
        gpu.materials = materials;
        gpu.material_state = states;
        gpu.sample_count = samples;
        gpu.highlighted = None;
        for (mesh, &source) in gpu.meshes.iter_mut().zip(&gpu.mesh_sources) {
            mesh.material = scene
                .meshes
                .get(source)
                .and_then(|m| m.material.as_deref())
                .and_then(|l| scene.material_index(l));
        }
        gpu.receives_shadow = receives_shadow(&scene.materials);
        gpu.bounds = drawn_bounds(&gpu.meshes);
        // What is drawn (and casts a shadow) may have changed.
        gpu.pose_generation += 1;
        warnings
    }
}
