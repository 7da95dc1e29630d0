//! The skeleton posed at a frame: local, world and skinning matrices per bone.
//!
//! [`Skeleton::new`] validates the nusktb's hierarchy once (a parent index past the end or a
//! cycle is an error) and orders the bones parents first, so posing is one pass over the bones
//! (linear in bone count, whatever order the file lists them in).
//!
//! A bone's animated local matrix is `T · C · R · S` (translation, scale compensation, rotation,
//! scale), where `C` undoes the immediate parent's *local* scale when the track compensates scale
//! (see [`crate::anim::animation`] for the flags). The parent's local scale is its animated scale
//! when it has a track and its rest scale otherwise; ssbh_wgpu uses 1 for an unanimated parent,
//! which differs only for skeletons whose rest pose is scaled. Bones without a track keep their
//! rest matrix exactly (not decomposed and rebuilt, so a static bone carries no rounding).
use std::collections::HashMap;

use glam::{Mat3, Mat4, Vec3};
use ssbh_data::hlpb_data::HlpbData;
use ssbh_data::skel_data::SkelData;

use super::animation::{Animation, BoneTransform};
use super::error::AnimError;
use super::helper_bones::HelperBones;

/// A validated skeleton with its rest pose.
#[derive(Debug, Clone)]
pub struct Skeleton {
    names: Vec<String>,
    parents: Vec<Option<usize>>,
    rest_local: Vec<Mat4>,
    rest_world: Vec<Mat4>,
    inv_rest_world: Vec<Mat4>,
    /// The rest local matrices decomposed, for override flags and scale compensation.
    rest_parts: Vec<BoneTransform>,
    /// Bone indices, every parent before its children.
    order: Vec<usize>,
    index: HashMap<String, usize>,
    /// The `model.nuhlpb` constraints, applied to every animated pose.
    helpers: Option<HelperBones>,
}

impl Skeleton {
    pub fn new(skel: &SkelData) -> Result<Skeleton, AnimError> {
        let count = skel.bones.len();
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); count];
        let mut roots = Vec::new();
        for (i, b) in skel.bones.iter().enumerate() {
            match b.parent_index {
                Some(p) if p >= count => {
                    return Err(AnimError::BadParent {
                        bone: b.name.clone(),
                        index: i,
                        parent: p,
                        count,
                    })
                }
                Some(p) => children[p].push(i),
                None => roots.push(i),
            }
        }
        // Breadth first from the roots: a bone in a cycle is never reached.
        let mut order = roots;
        let mut next = 0;
        while let Some(&i) = order.get(next) {
            order.extend_from_slice(&children[i]);
            next += 1;
        }
        if order.len() < count {
            let mut reached = vec![false; count];
            for &i in &order {
                reached[i] = true;
            }
            let bone = reached
                .iter()
                .position(|r| !r)
                .and_then(|i| skel.bones.get(i))
                .map(|b| b.name.clone())
                .unwrap_or_default();
            return Err(AnimError::ParentCycle { bone });
        }

        let rest_local: Vec<Mat4> = skel
            .bones
            .iter()
            .map(|b| Mat4::from_cols_array_2d(&b.transform))
            .collect();
        let parents: Vec<Option<usize>> = skel.bones.iter().map(|b| b.parent_index).collect();
        let rest_world = world_of(&order, &parents, &rest_local);
        let inv_rest_world = rest_world.iter().map(|m| m.inverse()).collect();
        let rest_parts = rest_local
            .iter()
            .map(|m| {
                let (scale, rotation, translation) = m.to_scale_rotation_translation();
                BoneTransform {
                    translation,
                    rotation,
                    scale,
                }
            })
            .collect();
        let names: Vec<String> = skel.bones.iter().map(|b| b.name.clone()).collect();
        // The first bone of a name wins, as a name lookup in the game would find it first.
        let mut index = HashMap::with_capacity(count);
        for (i, n) in names.iter().enumerate() {
            index.entry(n.clone()).or_insert(i);
        }
        Ok(Skeleton {
            names,
            parents,
            rest_local,
            rest_world,
            inv_rest_world,
            rest_parts,
            order,
            index,
            helpers: None,
        })
    }

    /// Adds the helper bones of a `model.nuhlpb`; returns the constraints it had to skip
    /// (naming bones the skeleton lacks). Cheap.
    pub fn set_helpers(&mut self, data: &HlpbData) -> Vec<String> {
        let (helpers, skipped) = HelperBones::new(data, |n| self.bone_index(n), self.names.len());
        self.helpers = (!helpers.is_empty()).then_some(helpers);
        skipped
    }

    /// Several skeletons as one (the model folders of one scene): bones of later parts follow
    /// those of earlier ones, their indices moved by the bones before them (the offsets are
    /// returned, one per part). A bone name lookup finds the first part's bone first, so an
    /// animation made for the first model (the fighter's body) drives it.
    pub fn concat(parts: &[&Skeleton]) -> (Skeleton, Vec<usize>) {
        let mut out = Skeleton {
            names: Vec::new(),
            parents: Vec::new(),
            rest_local: Vec::new(),
            rest_world: Vec::new(),
            inv_rest_world: Vec::new(),
            rest_parts: Vec::new(),
            order: Vec::new(),
            index: HashMap::new(),
            helpers: None,
        };
        let mut offsets = Vec::with_capacity(parts.len());
        for s in parts {
            let offset = out.names.len();
            offsets.push(offset);
            out.names.extend(s.names.iter().cloned());
            out.parents
                .extend(s.parents.iter().map(|p| p.map(|p| p + offset)));
            out.rest_local.extend_from_slice(&s.rest_local);
            out.rest_world.extend_from_slice(&s.rest_world);
            out.inv_rest_world.extend_from_slice(&s.inv_rest_world);
            out.rest_parts.extend_from_slice(&s.rest_parts);
            out.order.extend(s.order.iter().map(|i| i + offset));
            for (i, n) in s.names.iter().enumerate() {
                out.index.entry(n.clone()).or_insert(i + offset);
            }
        }
        if parts.iter().any(|s| s.helpers.is_some()) {
            let each: Vec<_> = parts
                .iter()
                .map(|s| (s.helpers.as_ref(), s.len()))
                .collect();
            out.helpers = Some(HelperBones::concat(&each));
        }
        (out, offsets)
    }

    /// Whether animated poses apply helper-bone constraints.
    pub fn has_helpers(&self) -> bool {
        self.helpers.is_some()
    }

    pub fn len(&self) -> usize {
        self.names.len()
    }
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }
    pub fn bone_index(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }
    pub fn names(&self) -> &[String] {
        &self.names
    }
    pub fn parent(&self, bone: usize) -> Option<usize> {
        self.parents.get(bone).copied().flatten()
    }
    pub fn rest_world(&self) -> &[Mat4] {
        &self.rest_world
    }

    /// Bones whose rest transform (in model space) is not finite or not invertible: a
    /// zero-scale or all-zero matrix in the nusktb. Skinning divides by it, so the vertices
    /// that follow such a bone go to infinity or collapse, and nothing of them is drawn.
    /// Cheap (the inverses are made once, in [`Skeleton::new`]).
    pub fn degenerate_bones(&self) -> Vec<usize> {
        (0..self.len())
            .filter(|&i| {
                let (w, inv) = (self.rest_world[i], self.inv_rest_world[i]);
                !w.is_finite() || !inv.is_finite() || w.determinant() == 0.0
            })
            .collect()
    }

    /// The rest pose (what a model shows with no animation): skinning matrices are identity.
    /// Helper bones are not applied: this is the pose the files store.
    pub fn rest_pose(&self) -> Pose {
        Pose::from_local(self, self.rest_local.clone(), None)
    }

    /// The pose at `frame` (clamped to the animation; [`Animation::clamp`] says whether it was),
    /// helper bones applied ([`super::helper_bones`]).
    pub fn pose(&self, anim: &Animation, frame: f32) -> Pose {
        let f = anim.clamp(frame).frame;
        // Per bone: the sampled track (after its override flags) and whether it compensates
        // scale, or None to keep the rest matrix.
        let mut animated: Vec<Option<(BoneTransform, bool)>> = vec![None; self.len()];
        for t in &anim.transforms {
            let Some(i) = self.bone_index(t.bone()) else {
                continue;
            };
            let s = t.sample(f);
            let flags = t.flags();
            let rest = self.rest_parts[i];
            let parts = BoneTransform {
                translation: pick(flags.override_translation, rest.translation, s.translation),
                rotation: pick(flags.override_rotation, rest.rotation, s.rotation),
                scale: pick(flags.override_scale, rest.scale, s.scale),
            };
            animated[i] = Some((parts, t.compensate_scale()));
        }
        let local_scale = |i: usize| match animated[i] {
            Some((t, _)) => t.scale,
            None => self.rest_parts[i].scale,
        };
        let local = (0..self.len())
            .map(|i| {
                let Some((t, compensate)) = animated[i] else {
                    return self.rest_local[i];
                };
                let compensation = match self.parent(i) {
                    Some(p) if compensate => safe_recip(local_scale(p)),
                    _ => Vec3::ONE,
                };
                Mat4::from_translation(t.translation)
                    * Mat4::from_scale(compensation)
                    * Mat4::from_quat(t.rotation)
                    * Mat4::from_scale(t.scale)
            })
            .collect();
        Pose::from_local(self, local, self.helpers.as_ref())
    }

    /// Bones the animation's transform tracks name but the skeleton lacks (ignored when
    /// posing; `check` warns about them).
    pub fn missing_bones<'a>(&self, anim: &'a Animation) -> Vec<&'a str> {
        anim.transforms
            .iter()
            .map(|t| t.bone())
            .filter(|b| self.bone_index(b).is_none())
            .collect()
    }
}

/// The rest value when the override flag is set, the track's otherwise.
fn pick<T>(overridden: bool, rest: T, animated: T) -> T {
    if overridden {
        rest
    } else {
        animated
    }
}

/// 1/s per axis; a zero scale (the game hides parts by scaling them to 0) compensates as 1
/// rather than producing infinities.
fn safe_recip(s: Vec3) -> Vec3 {
    let r = |x: f32| if x.abs() > 1e-8 { 1.0 / x } else { 1.0 };
    Vec3::new(r(s.x), r(s.y), r(s.z))
}

fn world_of(order: &[usize], parents: &[Option<usize>], local: &[Mat4]) -> Vec<Mat4> {
    let mut world = local.to_vec();
    for &i in order {
        if let Some(p) = parents[i] {
            world[i] = world[p] * local[i];
        }
    }
    world
}

/// The matrices of a posed skeleton, indexed like the nusktb's bones.
#[derive(Debug, Clone)]
pub struct Pose {
    /// Each bone relative to its parent.
    pub local: Vec<Mat4>,
    /// Each bone in model space: what rigid meshes parented to the bone follow.
    pub world: Vec<Mat4>,
    /// `world × inverse(rest world)`: moves a bind-pose vertex with the bone.
    pub skinning: Vec<Mat4>,
    /// The normal matrix of each skinning matrix (see [`normal_matrix`]).
    pub skinning_normal: Vec<Mat3>,
}

impl Pose {
    /// The pose of `local`, with `helpers`' constraints applied before the skinning matrices
    /// are made (once).
    fn from_local(skel: &Skeleton, mut local: Vec<Mat4>, helpers: Option<&HelperBones>) -> Pose {
        let mut world = world_of(&skel.order, &skel.parents, &local);
        if let Some(h) = helpers {
            h.apply(&skel.order, &skel.parents, &mut local, &mut world);
        }
        let mut pose = Pose {
            local,
            world,
            skinning: Vec::new(),
            skinning_normal: Vec::new(),
        };
        pose.update_skinning(skel);
        pose
    }

    /// The skinning and normal matrices from the world ones.
    fn update_skinning(&mut self, skel: &Skeleton) {
        self.skinning = self
            .world
            .iter()
            .zip(&skel.inv_rest_world)
            .map(|(w, inv)| *w * *inv)
            .collect();
        self.skinning_normal = self
            .skinning
            .iter()
            .map(|m| normal_matrix(Mat3::from_mat4(*m)))
            .collect();
    }
}

/// The matrix that carries normals under `m`: the inverse transpose, which keeps normals
/// perpendicular to the surface under non-uniform scale. It is computed as the cofactor matrix
/// divided by the determinant; for a (near) singular `m`, a bone scaled to zero, the cofactor
/// matrix is used undivided, which points the same way and stays finite. Normals are
/// normalised after blending, so the overall length does not matter.
pub fn normal_matrix(m: Mat3) -> Mat3 {
    let (c0, c1, c2) = (m.x_axis, m.y_axis, m.z_axis);
    let cofactor = Mat3::from_cols(c1.cross(c2), c2.cross(c0), c0.cross(c1));
    let det = c0.dot(c1.cross(c2));
    if det.abs() > 1e-12 {
        cofactor * (1.0 / det)
    } else {
        cofactor
    }
}
