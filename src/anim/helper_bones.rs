//! Helper bones (`model.nuhlpb`): bones the game turns every frame to follow or aim at other
//! bones (twist bones in arms, eyes, cloth), after the animation and before skinning.
//!
//! The rules, as ssbh_lib documents the fields and ssbh_wgpu evaluates them:
//! - **Order.** The animated local matrices give every world matrix once, unconstrained; then
//!   the bones are visited again parents first, and each bone's local matrix takes its first
//!   orient constraint, then its first aim constraint, before its world matrix is recomputed
//!   from its parent's (already constrained) one. So children follow a constrained bone, and a
//!   source bone later in the order is read unconstrained.
//! - **Orient** (`target_bone_name` follows `source_bone_name`): both world rotations are taken
//!   apart into Euler angles (R = Rz·Ry·Rx) and blended per axis, θ = θ_target + c·(θ_source −
//!   θ_target) with c = `constraint_axes` (1 = the source's angle); the bone keeps its world
//!   translation and scale.
//! - **Aim** (`target_bone_name1` aims at `aim_bone_name1`): the bone's `aim` axis (usually +X),
//!   taken to world space, is turned along the shortest arc onto the direction to the aim bone.
//!   ssbh_wgpu applies that turn on the right of the local rotation, which equals this only
//!   while the bone's world rotation is the identity; here it turns the world rotation, which
//!   is what pointing the axis at the bone means.
//!
//! Not used, as by every tool we know: `up`, `quat1`/`quat2`, `aim_type*`, `unk*`, the `*2`
//! bone names, `unk_type`, `range_min`/`range_max` (documented as always ±180) and
//! `parent_bone_name*`. The rest pose ([`super::Skeleton::rest_pose`]) is the stored one,
//! unconstrained, so a model without an animation shows exactly its files.
use glam::{EulerRot, Mat4, Quat, Vec3};
use ssbh_data::hlpb_data::HlpbData;

/// The constraints of one skeleton, bone names resolved to indices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HelperBones {
    /// Per bone: its first orient constraint and its first aim constraint.
    per_bone: Vec<(Option<Orient>, Option<Aim>)>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Orient {
    source: usize,
    axes: Vec3,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Aim {
    at: usize,
    axis: Vec3,
}

impl HelperBones {
    /// Resolves `data` against the bone names; constraints naming a bone the skeleton lacks are
    /// skipped and listed in the second value (for warnings and `check`).
    pub fn new(
        data: &HlpbData,
        bone_index: impl Fn(&str) -> Option<usize>,
        bone_count: usize,
    ) -> (HelperBones, Vec<String>) {
        let mut per_bone = vec![(None, None); bone_count];
        let mut unknown = Vec::new();
        let mut find = |name: &str, constraint: &str| {
            let i = bone_index(name);
            if i.is_none() {
                unknown.push(format!("{constraint}: no bone {name}"));
            }
            i
        };
        for c in &data.orient_constraints {
            let (Some(target), Some(source)) = (
                find(&c.target_bone_name, &c.name),
                find(&c.source_bone_name, &c.name),
            ) else {
                continue;
            };
            let a = &c.constraint_axes;
            let slot = &mut per_bone[target].0;
            if slot.is_none() && Vec3::new(a.x, a.y, a.z).is_finite() {
                *slot = Some(Orient {
                    source,
                    axes: Vec3::new(a.x, a.y, a.z),
                });
            }
        }
        for c in &data.aim_constraints {
            let (Some(bone), Some(at)) = (
                find(&c.target_bone_name1, &c.name),
                find(&c.aim_bone_name1, &c.name),
            ) else {
                continue;
            };
            let axis = Vec3::new(c.aim.x, c.aim.y, c.aim.z);
            let slot = &mut per_bone[bone].1;
            if slot.is_none() && axis.is_finite() && axis.length_squared() > 1e-12 {
                *slot = Some(Aim { at, axis });
            }
        }
        (HelperBones { per_bone }, unknown)
    }

    /// The constraints of several skeletons laid end to end (`Skeleton::concat`): each part's
    /// bone indices move by the bones before it; `bone_counts` gives each part's count, and a
    /// part without helper bones is `None`.
    pub fn concat(parts: &[(Option<&HelperBones>, usize)]) -> HelperBones {
        let mut per_bone = Vec::new();
        for (h, count) in parts {
            let offset = per_bone.len();
            match h {
                Some(h) => per_bone.extend(h.per_bone.iter().map(|(o, a)| {
                    (
                        o.map(|o| Orient {
                            source: o.source + offset,
                            ..o
                        }),
                        a.map(|a| Aim {
                            at: a.at + offset,
                            ..a
                        }),
                    )
                })),
                None => per_bone.extend(std::iter::repeat_n((None, None), *count)),
            }
        }
        HelperBones { per_bone }
    }

    /// Whether any constraint was resolved.
    pub fn is_empty(&self) -> bool {
        self.per_bone
            .iter()
            .all(|(o, a)| o.is_none() && a.is_none())
    }

    /// Applies the constraints to `local` and `world` (world already computed from `local`
    /// without them), visiting bones in `order` (parents first).
    pub fn apply(
        &self,
        order: &[usize],
        parents: &[Option<usize>],
        local: &mut [Mat4],
        world: &mut [Mat4],
    ) {
        for &i in order {
            let parent = parents[i].map_or(Mat4::IDENTITY, |p| world[p]);
            let mut w = parent * local[i];
            // A parent scaled to nothing (the game hides parts that way) has no inverse to
            // take the constrained matrix back to local space; the bone is hidden anyway.
            let invertible = parent.determinant().abs() > 1e-12;
            if let Some((orient, aim)) = self.per_bone.get(i).filter(|_| invertible) {
                if let Some(o) = orient {
                    w = oriented(w, world[o.source], o.axes);
                }
                if let Some(a) = aim {
                    w = aimed(w, world[a.at].w_axis.truncate(), a.axis);
                }
                if orient.is_some() || aim.is_some() {
                    local[i] = parent.inverse() * w;
                }
            }
            world[i] = w;
        }
    }
}

/// `target` with its world rotation blended per Euler axis towards `source`'s.
fn oriented(target: Mat4, source: Mat4, axes: Vec3) -> Mat4 {
    let (scale, rot, pos) = target.to_scale_rotation_translation();
    let (_, src_rot, _) = source.to_scale_rotation_translation();
    let (tz, ty, tx) = rot.to_euler(EulerRot::ZYX);
    let (sz, sy, sx) = src_rot.to_euler(EulerRot::ZYX);
    let mix = |t: f32, s: f32, c: f32| t + c * (s - t);
    let blended = Quat::from_euler(
        EulerRot::ZYX,
        mix(tz, sz, axes.z),
        mix(ty, sy, axes.y),
        mix(tx, sx, axes.x),
    );
    Mat4::from_scale_rotation_translation(scale, blended, pos)
}

/// `bone` turned about its own origin so that its `axis` points at `target` (world space).
/// Unchanged when the target sits on the bone's origin.
fn aimed(bone: Mat4, target: Vec3, axis: Vec3) -> Mat4 {
    let pos = bone.w_axis.truncate();
    let from = bone.transform_vector3(axis).normalize_or_zero();
    let to = (target - pos).normalize_or_zero();
    if from == Vec3::ZERO || to == Vec3::ZERO {
        return bone;
    }
    let turn = Quat::from_rotation_arc(from, to);
    Mat4::from_translation(pos) * Mat4::from_quat(turn) * Mat4::from_translation(-pos) * bone
}
