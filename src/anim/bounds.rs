//! Bounds of a mesh in a pose, without skinning its vertices on the CPU.
//!
//! The shadow pass fits its light box to the scene's bounds and the `_sort` pass orders meshes
//! by their centres; an animated fighter leaves its bind-pose box, so both take these instead.
//! A skinned vertex is `Σ wᵢ Sᵢ p`: with weights ≥ 0 summing to 1 that is a convex combination
//! of the `Sᵢ p`, so it lies in the box around every influencing bone's skinning matrix applied
//! to the mesh's bind-pose box. Weights that sum to less than 1 pull a vertex towards the
//! origin, so the origin joins the box then. The result is conservative (never smaller than the
//! skinned mesh), and costs 8 corner transforms per influencing bone.
use glam::{Mat4, Vec3};

use super::pose::Pose;
use super::skin::Binding;

/// What a mesh's posed bounds are computed from; made once at upload.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseBounds {
    /// Bounds of the positions as stored (before the mesh transform).
    pub local: (Vec3, Vec3),
    /// How the mesh follows the skeleton.
    kind: Follows,
}

#[derive(Debug, Clone, PartialEq)]
enum Follows {
    /// Skinned: the bones with a non-zero weight on some vertex, and whether some vertex's
    /// weights sum to less than 1 (or it has none).
    Bones { bones: Vec<usize>, origin: bool },
    /// Rigid: the bone's world matrix replaces the mesh transform.
    Bone(usize),
}

impl PoseBounds {
    /// `None` for a mesh that does not follow the skeleton or has no vertices.
    pub fn new(positions: &[Vec3], binding: &Binding) -> Option<PoseBounds> {
        let local = aabb(positions.iter().copied())?;
        let kind = match binding {
            Binding::Unbound => return None,
            Binding::Rigid { bone } => Follows::Bone(*bone),
            Binding::Skinned(inf) => {
                let mut bones = Vec::new();
                let mut origin = false;
                for (b, w) in inf.bones.iter().zip(&inf.weights) {
                    origin |= w.iter().sum::<f32>() < 1.0 - 1e-4;
                    for (bone, weight) in b.iter().zip(w) {
                        if *weight != 0.0 && !bones.contains(&(*bone as usize)) {
                            bones.push(*bone as usize);
                        }
                    }
                }
                // Vertices no influence names keep their stored position.
                origin |= inf.bones.len() < positions.len();
                Follows::Bones { bones, origin }
            }
        };
        Some(PoseBounds { local, kind })
    }

    /// World bounds in `pose`; `transform` is the mesh transform a skinned mesh is drawn with.
    /// A bone index the pose lacks is skipped (the upload warned about it).
    pub fn posed(&self, pose: &Pose, transform: Mat4) -> (Vec3, Vec3) {
        match &self.kind {
            Follows::Bone(b) => match pose.world.get(*b) {
                Some(world) => transform_box(*world, self.local),
                None => transform_box(transform, self.local),
            },
            Follows::Bones { bones, origin } => {
                let mut result = origin.then_some(union(self.local, (Vec3::ZERO, Vec3::ZERO)));
                for m in bones.iter().filter_map(|b| pose.skinning.get(*b)) {
                    let b = transform_box(*m, self.local);
                    result = Some(result.map_or(b, |r| union(r, b)));
                }
                transform_box(transform, result.unwrap_or(self.local))
            }
        }
    }
}

/// The box around `points`; `None` when there are none.
pub fn aabb(points: impl IntoIterator<Item = Vec3>) -> Option<(Vec3, Vec3)> {
    let mut it = points.into_iter();
    let first = it.next()?;
    Some(it.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p))))
}

/// The box around `m` applied to the eight corners of `b`.
pub fn transform_box(m: Mat4, (lo, hi): (Vec3, Vec3)) -> (Vec3, Vec3) {
    let corner = |i: u32| {
        Vec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    };
    // A box always has corners, so the fallback is never taken.
    aabb((0..8).map(|i| m.transform_point3(corner(i)))).unwrap_or((lo, hi))
}

pub fn union(a: (Vec3, Vec3), b: (Vec3, Vec3)) -> (Vec3, Vec3) {
    (a.0.min(b.0), a.1.max(b.1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anim::VertexInfluences;

    fn pose_of(skinning: Vec<Mat4>) -> Pose {
        Pose {
            local: skinning.clone(),
            world: skinning.clone(),
            skinning_normal: vec![glam::Mat3::IDENTITY; skinning.len()],
            skinning,
        }
    }

    #[test]
    fn a_blend_of_two_bones_stays_inside_the_box_of_both() {
        let positions = [Vec3::new(-1.0, 0.0, 0.0), Vec3::new(1.0, 2.0, 0.5)];
        let binding = Binding::Skinned(VertexInfluences {
            bones: vec![[0, 1, 0, 0]; 2],
            weights: vec![[0.25, 0.75, 0.0, 0.0]; 2],
        });
        let b = PoseBounds::new(&positions, &binding).unwrap();
        let s = [
            Mat4::from_translation(Vec3::new(3.0, 0.0, 0.0)),
            Mat4::from_rotation_z(1.0) * Mat4::from_scale(Vec3::splat(2.0)),
        ];
        let (lo, hi) = b.posed(&pose_of(s.to_vec()), Mat4::IDENTITY);
        for p in positions {
            let skinned = s[0].transform_point3(p) * 0.25 + s[1].transform_point3(p) * 0.75;
            assert!(skinned.cmpge(lo - 1e-5).all() && skinned.cmple(hi + 1e-5).all());
        }
        // And it moved with the bones: the bind box alone would not hold the translated vertex.
        assert!(hi.x > 1.5, "{hi}");
    }

    #[test]
    fn a_rigid_mesh_takes_its_bone_and_weights_short_of_one_include_the_origin() {
        let positions = [Vec3::ONE, Vec3::splat(2.0)];
        let rigid = PoseBounds::new(&positions, &Binding::Rigid { bone: 0 }).unwrap();
        let t = Mat4::from_translation(Vec3::new(0.0, 5.0, 0.0));
        let (lo, hi) = rigid.posed(&pose_of(vec![t]), Mat4::IDENTITY);
        assert_eq!(
            (lo, hi),
            (Vec3::new(1.0, 6.0, 1.0), Vec3::new(2.0, 7.0, 2.0))
        );
        let short = Binding::Skinned(VertexInfluences {
            bones: vec![[0; 4]; 2],
            weights: vec![[0.5, 0.0, 0.0, 0.0]; 2],
        });
        let b = PoseBounds::new(&positions, &short).unwrap();
        let (lo, _) = b.posed(&pose_of(vec![Mat4::IDENTITY]), Mat4::IDENTITY);
        assert_eq!(lo, Vec3::ZERO);
        assert!(PoseBounds::new(&positions, &Binding::Unbound).is_none());
    }
}
