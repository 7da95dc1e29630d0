//! Posing an uploaded scene at an animation frame: the bones (GPU skinning and rigid meshes),
//! the visibility tracks and the material tracks, each through cheap `Queue` writes.
//!
//! [`BoundAnimation::new`] matches an animation's tracks to the scene once (names to mesh and
//! material indices, parameter indices checked against the block); [`Renderer::apply_frame`] then
//! costs one write of the pose, one 144-byte write a rigid mesh, a flag a visibility track and
//! one 4–16-byte write a material track: the same O(1) parameter writes the editor's edits use.
//! A UV transform track (`nfTexture0[0]`) writes the CustomVector that transforms its texture's
//! UVs ([`uv_transform_vector`]), so the panel marks that vector animated.
use super::view_builder::{GpuScene, Renderer};
use crate::anim::animation::{uv_transform_as_vector, uv_transform_vector};
use crate::anim::{Animation, FrameTime, MaterialKeys, MaterialParam, MaterialValue, Pose};
use crate::gpu::material::{effective_boolean_of, effective_float_of, effective_vector_of};
use crate::scene::params::{BOOLEAN_COUNT, FLOAT_COUNT, VECTOR_COUNT};
use crate::scene::Scene;
use crate::shader_db::ShaderDatabase;

/// A material track resolved against the scene.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MaterialTarget {
    /// The track's index in [`Animation::materials`].
    pub track: usize,
    /// The scene's material index.
    pub material: usize,
    /// The parameter the track writes: its own, or for a UV transform track the CustomVector
    /// [`uv_transform_vector`] names. Never [`MaterialParam::UvTransform`].
    pub param: MaterialParam,
}

/// An animation with its tracks matched to one scene.
#[derive(Debug, Clone)]
pub struct BoundAnimation {
    pub animation: Animation,
    /// Per uploaded mesh: the visibility track that drives it, if any.
    visibility: Vec<Option<usize>>,
    materials: Vec<MaterialTarget>,
    /// Tracks that name nothing in the scene, or that are not applied (for the user).
    pub warnings: Vec<String>,
}

impl BoundAnimation {
    /// Cheap (CPU only): matches `animation`'s tracks with `scene` (as uploaded into `gpu`).
    pub fn new(animation: Animation, scene: &Scene, gpu: &GpuScene) -> BoundAnimation {
        let mut warnings = Vec::new();
        let visibility = gpu
            .meshes
            .iter()
            .map(|m| animation.visibility_track(&m.name))
            .collect();
        let mut materials = Vec::new();
        for (track, t) in animation.materials.iter().enumerate() {
            let Some(material) = scene.material_index(t.material()) else {
                warnings.push(format!(
                    "material track {}: the model has no material {}",
                    t.param(),
                    t.material()
                ));
                continue;
            };
            let param = match t.param() {
                MaterialParam::UvTransform(name) => {
                    let Some(i) = uv_transform_vector(name) else {
                        warnings.push(format!(
                            "material {}: UV transform track {name} is not applied (it names \
                             no texture slot with a UV transform: nfTexture0[0], …)",
                            t.material(),
                        ));
                        continue;
                    };
                    if let MaterialKeys::UvTransform(keys) = t.keys() {
                        if keys.iter().any(|k| k.rotation != 0.0) {
                            warnings.push(format!(
                                "material {}: UV transform track {name}: its rotation is not \
                                 applied (CustomVector{i} holds scale and translation only)",
                                t.material(),
                            ));
                        }
                    }
                    MaterialParam::CustomVector(i)
                }
                p => p.clone(),
            };
            let fits = match &param {
                MaterialParam::CustomVector(i) => (*i as usize) < VECTOR_COUNT,
                MaterialParam::CustomFloat(i) => (*i as usize) < FLOAT_COUNT,
                MaterialParam::CustomBoolean(i) => (*i as usize) < BOOLEAN_COUNT,
                MaterialParam::UvTransform(_) => false,
            };
            if fits {
                materials.push(MaterialTarget {
                    track,
                    material,
                    param,
                });
            } else {
                warnings.push(format!(
                    "material {}: track {} is out of range and not applied",
                    t.material(),
                    t.param()
                ));
            }
        }
        if let Some(skel) = &scene.skeleton {
            let missing = skel.missing_bones(&animation);
            if !missing.is_empty() {
                warnings.push(format!(
                    "transform tracks name bones the skeleton lacks: {}",
                    missing.join(", ")
                ));
            }
        } else if !animation.transforms.is_empty() {
            warnings
                .push("the model has no skeleton: its transform tracks do not move it".to_string());
        }
        BoundAnimation {
            animation,
            visibility,
            materials,
            warnings,
        }
    }

    /// The material tracks that apply, for the viewer's "animated" markers.
    pub fn material_targets(&self) -> &[MaterialTarget] {
        &self.materials
    }

    /// Whether a visibility track drives uploaded mesh `mesh` (an index into `GpuScene::meshes`).
    pub fn drives_visibility(&self, mesh: usize) -> bool {
        self.visibility.get(mesh).is_some_and(Option::is_some)
    }
}

impl Renderer {
    /// Cheap (only a `Queue`): skinned meshes take `pose` in the next frame (one write of the
    /// bone block), rigid meshes their bone's world matrix (one block write each); the shadow
    /// map is redrawn. Mesh centres (the `_sort` order) and the scene bounds (the shadow light
    /// box) are recomputed for the pose on the CPU ([`crate::anim::bounds`]).
    pub fn set_pose(&self, gpu: &mut GpuScene, pose: &Pose) {
        let queue = &self.ctx.queue;
        if let Some(job) = &gpu.skinning {
            job.write_pose(queue, pose);
        }
        for mesh in &gpu.meshes {
            if let Some(world) = mesh.rigid_bone.and_then(|b| pose.world.get(b)) {
                mesh.write_transform(queue, *world);
            }
        }
        for mesh in &mut gpu.meshes {
            if let Some(b) = &mesh.pose_bounds {
                let posed = b.posed(pose, mesh.transform);
                mesh.world_bounds = Some(posed);
                mesh.center = (posed.0 + posed.1) * 0.5;
            }
        }
        gpu.bounds = super::view_builder::drawn_bounds(&gpu.meshes);
        if let Some(lines) = &mut gpu.bones {
            lines.write(queue, &pose.world);
        }
        gpu.pose_generation += 1;
    }

    /// Cheap (only a `Queue`; the pose is computed on the CPU): `gpu` (uploaded from `scene`)
    /// at `frame` of `bound`, clamped to the animation (the result says whether it was). Bones,
    /// visibility and material values; a parameter no track animates keeps its value (an edit
    /// stays), one a track animates is overwritten.
    pub fn apply_frame(
        &self,
        gpu: &mut GpuScene,
        scene: &Scene,
        bound: &BoundAnimation,
        frame: f32,
    ) -> FrameTime {
        let anim = &bound.animation;
        let time = anim.clamp(frame);
        let f = time.frame;
        if let Some(skel) = &scene.skeleton {
            self.set_pose(gpu, &skel.pose(anim, f));
        }
        let mut shown_changed = false;
        for (mesh, track) in gpu.meshes.iter_mut().zip(&bound.visibility) {
            let visible = match track.and_then(|t| anim.visibility.get(t)) {
                Some(t) => t.sample(f),
                None => mesh.rest_visible,
            };
            shown_changed |= visible != mesh.visible;
            mesh.visible = visible;
        }
        if shown_changed {
            // What casts changed: the shadow map is redrawn.
            gpu.pose_generation += 1;
        }
        let db = ShaderDatabase::get();
        let queue = &self.ctx.queue;
        for target in &bound.materials {
            let (Some(track), Some(material), Some(gpu_material)) = (
                anim.materials.get(target.track),
                scene.materials.get(target.material),
                gpu.materials.get(target.material),
            ) else {
                continue;
            };
            let program = db.program(&material.shader.program);
            match (&target.param, track.sample(f)) {
                (MaterialParam::CustomVector(i), MaterialValue::Vector(v)) => {
                    let i = *i as usize;
                    gpu_material.write_vector(queue, i, effective_vector_of(Some(v), program, i));
                }
                (MaterialParam::CustomVector(i), MaterialValue::UvTransform(u)) => {
                    let (i, v) = (*i as usize, uv_transform_as_vector(&u));
                    gpu_material.write_vector(queue, i, effective_vector_of(Some(v), program, i));
                }
                (MaterialParam::CustomFloat(i), MaterialValue::Float(v)) => {
                    let i = *i as usize;
                    gpu_material.write_float(queue, i, effective_float_of(Some(v), program, i));
                }
                (MaterialParam::CustomBoolean(i), MaterialValue::Boolean(v)) => {
                    let i = *i as usize;
                    gpu_material.write_boolean(queue, i, effective_boolean_of(Some(v), program, i));
                }
                _ => {}
            }
        }
        time
    }
}
