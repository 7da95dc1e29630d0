//! End-to-end tests: a two-bone skeleton and a nuanmb built with ssbh_data, written to a file
//! and read back through [`Animation::from_file`], checked against hand-computed values.
use std::f32::consts::FRAC_1_SQRT_2;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use glam::{Mat4, Quat, Vec3, Vec4};
use ssbh_data::anim_data::{AnimData, GroupData, GroupType, TrackData, TrackValues, Transform};
use ssbh_data::mesh_data::{
    AttributeData, BoneInfluence, MeshObjectData, VectorData, VertexWeight,
};
use ssbh_data::skel_data::{BillboardType, BoneData, SkelData};
use ssbh_data::Vector4;

use super::*;

mod helpers;
mod pose;
mod skinning;
mod tracks;

pub(super) const EPS: f32 = 1e-4;

pub(super) fn bone(name: &str, parent: Option<usize>, translation: Vec3) -> BoneData {
    BoneData {
        name: name.to_string(),
        transform: Mat4::from_translation(translation).to_cols_array_2d(),
        parent_index: parent,
        billboard_type: BillboardType::Disabled,
    }
}

/// Root at (1, 0, 0); Arm 2 units above it.
pub(super) fn two_bones() -> SkelData {
    SkelData {
        major_version: 1,
        minor_version: 0,
        bones: vec![
            bone("Root", None, Vec3::new(1.0, 0.0, 0.0)),
            bone("Arm", Some(0), Vec3::new(0.0, 2.0, 0.0)),
        ],
    }
}

pub(super) use crate::load::sample_animated::{node, track, transform as xform};

pub(super) fn anim_data(final_frame_index: f32, groups: Vec<GroupData>) -> AnimData {
    AnimData {
        major_version: 2,
        minor_version: 0,
        final_frame_index,
        groups,
    }
}

/// Three frames: Root slides +2 in x per frame; Arm turns 90° about z by frame 1; a blink mesh
/// shows from frame 1, the body hides at frame 2; CustomVector13 darkens from 1 to 0; a
/// constant CustomFloat8.
pub(super) fn sample_anim() -> AnimData {
    let r90 = Quat::from_rotation_z(std::f32::consts::FRAC_PI_2);
    let id = Quat::IDENTITY;
    let root: Vec<Transform> = [1.0, 3.0, 5.0]
        .iter()
        .map(|x| xform(Vec3::new(*x, 0.0, 0.0), id, Vec3::ONE))
        .collect();
    let arm: Vec<Transform> = [id, r90, r90]
        .iter()
        .map(|r| xform(Vec3::new(0.0, 2.0, 0.0), *r, Vec3::ONE))
        .collect();
    let grey = |v: f32| Vector4::new(v, v, v, 1.0);
    anim_data(
        2.0,
        vec![
            GroupData {
                group_type: GroupType::Transform,
                nodes: vec![
                    node(
                        "Root",
                        vec![track("Transform", TrackValues::Transform(root))],
                    ),
                    node("Arm", vec![track("Transform", TrackValues::Transform(arm))]),
                ],
            },
            GroupData {
                group_type: GroupType::Visibility,
                nodes: vec![
                    node(
                        "HeadBlink",
                        vec![track(
                            "Visibility",
                            TrackValues::Boolean(vec![false, true, true]),
                        )],
                    ),
                    node(
                        "Body",
                        vec![track(
                            "Visibility",
                            TrackValues::Boolean(vec![true, true, false]),
                        )],
                    ),
                ],
            },
            GroupData {
                group_type: GroupType::Material,
                nodes: vec![node(
                    "skin_mat",
                    vec![
                        track(
                            "CustomVector13",
                            TrackValues::Vector4(vec![grey(1.0), grey(0.5), grey(0.0)]),
                        ),
                        track("CustomFloat8", TrackValues::Float(vec![0.25])),
                    ],
                )],
            },
        ],
    )
}

/// A fresh path per call: the tests run in parallel and must not share files.
pub(super) fn temp_path(name: &str) -> PathBuf {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("smush_anim_{}_{n}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    dir.join(name)
}

/// The sample animation after a trip through a `.nuanmb` file.
pub(super) fn read_back() -> Animation {
    let path = temp_path("sample.nuanmb");
    sample_anim().write_to_file(&path).unwrap();
    let anim = Animation::from_file(&path).unwrap();
    let _ = path.parent().map(std::fs::remove_dir_all);
    anim
}

pub(super) fn close3(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() <= EPS
}

#[track_caller]
pub(super) fn assert_v3(a: Vec3, b: Vec3) {
    assert!(close3(a, b), "{a} != {b}");
}

#[track_caller]
pub(super) fn assert_mat(a: Mat4, b: Mat4) {
    assert!(a.abs_diff_eq(b, EPS), "{a} != {b}");
}

pub(super) fn one_bone_anim(track: TrackData, parent_scale: Option<Vec3>) -> (Skeleton, Animation) {
    let skel = Skeleton::new(&two_bones()).unwrap();
    // "Tail" is not in the skeleton: posing ignores it.
    let tail = xform(Vec3::ZERO, Quat::IDENTITY, Vec3::ONE);
    let tail = node(
        "Tail",
        vec![self::track("Transform", TrackValues::Transform(vec![tail]))],
    );
    let mut nodes = vec![node("Arm", vec![track]), tail];
    if let Some(s) = parent_scale {
        let t = xform(Vec3::new(1.0, 0.0, 0.0), Quat::IDENTITY, s);
        nodes.push(node(
            "Root",
            vec![self::track("Transform", TrackValues::Transform(vec![t]))],
        ));
    }
    let data = anim_data(
        0.0,
        vec![GroupData {
            group_type: GroupType::Transform,
            nodes,
        }],
    );
    (skel, Animation::from_data(&data).unwrap())
}
