//! End-to-end tests: a two-bone skeleton and a nuanmb built with ssbh_data, written to a file
//! and read back through [`Animation::from_file`], checked against hand-computed values.
use std::f32::consts::FRAC_1_SQRT_2;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use glam::{Mat4, Quat, Vec3, Vec4};
use ssbh_data::anim_data::{
    AnimData, GroupData, GroupType, NodeData, TrackData, TrackValues, Transform, TransformFlags,
};
use ssbh_data::mesh_data::{
    AttributeData, BoneInfluence, MeshObjectData, VectorData, VertexWeight,
};
use ssbh_data::skel_data::{BillboardType, BoneData, SkelData};
use ssbh_data::{Vector3, Vector4};

use super::*;

const EPS: f32 = 1e-4;

fn bone(name: &str, parent: Option<usize>, translation: Vec3) -> BoneData {
    BoneData {
        name: name.to_string(),
        transform: Mat4::from_translation(translation).to_cols_array_2d(),
        parent_index: parent,
        billboard_type: BillboardType::Disabled,
    }
}

/// Root at (1, 0, 0); Arm 2 units above it.
fn two_bones() -> SkelData {
    SkelData {
        major_version: 1,
        minor_version: 0,
        bones: vec![
            bone("Root", None, Vec3::new(1.0, 0.0, 0.0)),
            bone("Arm", Some(0), Vec3::new(0.0, 2.0, 0.0)),
        ],
    }
}

fn xform(t: Vec3, r: Quat, s: Vec3) -> Transform {
    Transform {
        translation: Vector3::new(t.x, t.y, t.z),
        rotation: Vector4::new(r.x, r.y, r.z, r.w),
        scale: Vector3::new(s.x, s.y, s.z),
    }
}

fn track(name: &str, values: TrackValues) -> TrackData {
    TrackData {
        name: name.to_string(),
        compensate_scale: false,
        transform_flags: TransformFlags::default(),
        values,
    }
}

fn node(name: &str, tracks: Vec<TrackData>) -> NodeData {
    NodeData {
        name: name.to_string(),
        tracks,
    }
}

fn anim_data(final_frame_index: f32, groups: Vec<GroupData>) -> AnimData {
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
fn sample_anim() -> AnimData {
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
fn temp_path(name: &str) -> PathBuf {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("smush_anim_{}_{n}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    dir.join(name)
}

/// The sample animation after a trip through a `.nuanmb` file.
fn read_back() -> Animation {
    let path = temp_path("sample.nuanmb");
    sample_anim().write_to_file(&path).unwrap();
    let anim = Animation::from_file(&path).unwrap();
    let _ = path.parent().map(std::fs::remove_dir_all);
    anim
}

fn close3(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() <= EPS
}

#[track_caller]
fn assert_v3(a: Vec3, b: Vec3) {
    assert!(close3(a, b), "{a} != {b}");
}

#[track_caller]
fn assert_mat(a: Mat4, b: Mat4) {
    assert!(a.abs_diff_eq(b, EPS), "{a} != {b}");
}

#[test]
fn file_round_trip_keeps_every_track() {
    let anim = read_back();
    assert_eq!(anim.final_frame, 2.0);
    assert_eq!(anim.frame_count(), 3.0);
    assert_eq!(anim.transforms.len(), 2);
    assert_eq!(anim.transform_track("Arm").map(|t| t.keys().len()), Some(3));
    assert_eq!(anim.visibility.len(), 2);
    assert_eq!(anim.materials.len(), 2);
    assert!(anim.ignored.is_empty(), "{:?}", anim.ignored);
    let m = &anim.materials[0];
    assert_eq!(m.material(), "skin_mat");
    assert_eq!(m.param(), &MaterialParam::CustomVector(13));
}

#[test]
fn world_transforms_match_hand_computed() {
    let skel = Skeleton::new(&two_bones()).unwrap();
    let rest = skel.rest_pose();
    assert_mat(
        rest.world[1],
        Mat4::from_translation(Vec3::new(1.0, 2.0, 0.0)),
    );
    assert_mat(rest.skinning[1], Mat4::IDENTITY);

    let anim = read_back();
    let pose = skel.pose(&anim, 1.0);
    let r90 = Mat4::from_rotation_z(std::f32::consts::FRAC_PI_2);
    assert_mat(
        pose.world[0],
        Mat4::from_translation(Vec3::new(3.0, 0.0, 0.0)),
    );
    assert_mat(
        pose.world[1],
        Mat4::from_translation(Vec3::new(3.0, 2.0, 0.0)) * r90,
    );
    // Skinning = world × inverse rest world.
    assert_mat(
        pose.skinning[1],
        Mat4::from_translation(Vec3::new(3.0, 2.0, 0.0))
            * r90
            * Mat4::from_translation(Vec3::new(-1.0, -2.0, 0.0)),
    );
}

#[test]
fn fractional_frames_interpolate() {
    let skel = Skeleton::new(&two_bones()).unwrap();
    let anim = read_back();
    let pose = skel.pose(&anim, 0.5);
    // Root halfway between x = 1 and 3; Arm halfway to 90°, so its tip (one unit up the arm)
    // is at 45°.
    assert_v3(pose.world[0].w_axis.truncate(), Vec3::new(2.0, 0.0, 0.0));
    let tip = pose.world[1].transform_point3(Vec3::Y);
    assert_v3(
        tip,
        Vec3::new(2.0 - FRAC_1_SQRT_2, 2.0 + FRAC_1_SQRT_2, 0.0),
    );

    let values: Vec<_> = anim.material_values(0.5).collect();
    assert_eq!(values[0].0, "skin_mat");
    match values[0].2 {
        MaterialValue::Vector(v) => assert!(v.abs_diff_eq(Vec4::new(0.75, 0.75, 0.75, 1.0), EPS)),
        other => panic!("{other:?}"),
    }
    // The one-key track is constant.
    assert_eq!(values[1].2, MaterialValue::Float(0.25));
    let late: Vec<_> = anim.material_values(1.75).collect();
    assert_eq!(late[1].2, MaterialValue::Float(0.25));
}

#[test]
fn frames_outside_clamp_and_say_so() {
    let skel = Skeleton::new(&two_bones()).unwrap();
    let anim = read_back();
    assert!(anim.clamp(5.0).clamped);
    assert!(anim.clamp(-1.0).clamped);
    assert!(!anim.clamp(2.0).clamped);
    assert!(skel.missing_bones(&anim).is_empty());
    let after = skel.pose(&anim, 5.0);
    assert_v3(after.world[0].w_axis.truncate(), Vec3::new(5.0, 0.0, 0.0));
    let before = skel.pose(&anim, -1.0);
    assert_v3(before.world[0].w_axis.truncate(), Vec3::new(1.0, 0.0, 0.0));
}

fn skinned_object() -> MeshObjectData {
    let weight = |w: f32| {
        vec![VertexWeight {
            vertex_index: 0,
            vertex_weight: w,
        }]
    };
    MeshObjectData {
        name: "Body_VIS_O_OBJShape".to_string(),
        positions: vec![AttributeData {
            name: "Position0".to_string(),
            data: VectorData::Vector3(vec![[1.0, 3.0, 0.0]]),
        }],
        normals: vec![AttributeData {
            name: "Normal0".to_string(),
            data: VectorData::Vector4(vec![[1.0, 0.0, 0.0, 0.0]]),
        }],
        tangents: vec![AttributeData {
            name: "Tangent0".to_string(),
            data: VectorData::Vector4(vec![[0.0, 1.0, 0.0, -1.0]]),
        }],
        bone_influences: vec![
            BoneInfluence {
                bone_name: "Root".to_string(),
                vertex_weights: weight(0.5),
            },
            BoneInfluence {
                bone_name: "Arm".to_string(),
                vertex_weights: weight(0.5),
            },
        ],
        ..Default::default()
    }
}

#[test]
fn vertex_weighted_half_and_half_moves_between_the_bones() {
    let skel = Skeleton::new(&two_bones()).unwrap();
    let anim = read_back();
    let pose = skel.pose(&anim, 1.0);
    let object = skinned_object();
    let bound = bind(&object, &skel, 1).unwrap();
    assert!(bound.unknown_bones.is_empty());
    let input = SkinVertices::from_object(&object);
    let out = skin(&object.name, &input, &bound.binding, &pose).unwrap();
    // Root alone moves (1,3,0) to (3,3,0); Arm alone turns it about (3,2,0) to (2,2,0).
    assert_v3(out.positions[0], Vec3::new(2.5, 2.5, 0.0));
    assert_v3(out.normals[0], Vec3::new(FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0));
    assert!(out.tangents[0].abs_diff_eq(Vec4::new(-FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0, -1.0), EPS));

    // At rest, skinning leaves the vertex where it is.
    let rest = skin(&object.name, &input, &bound.binding, &skel.rest_pose()).unwrap();
    assert_v3(rest.positions[0], Vec3::new(1.0, 3.0, 0.0));
}

#[test]
fn rigid_mesh_follows_its_parent_bone() {
    let skel = Skeleton::new(&two_bones()).unwrap();
    let anim = read_back();
    let object = MeshObjectData {
        name: "Sword".to_string(),
        parent_bone_name: "Arm".to_string(),
        positions: vec![AttributeData {
            name: "Position0".to_string(),
            data: VectorData::Vector3(vec![[0.0, 1.0, 0.0]]),
        }],
        ..Default::default()
    };
    let bound = bind(&object, &skel, 1).unwrap();
    assert_eq!(bound.binding, Binding::Rigid { bone: 1 });
    let input = SkinVertices::from_object(&object);
    // The vertex is stored in the bone's space: at rest it sits one unit above the Arm.
    let rest = skin(&object.name, &input, &bound.binding, &skel.rest_pose()).unwrap();
    assert_v3(rest.positions[0], Vec3::new(1.0, 3.0, 0.0));
    let moved = skin(&object.name, &input, &bound.binding, &skel.pose(&anim, 1.0)).unwrap();
    assert_v3(moved.positions[0], Vec3::new(2.0, 2.0, 0.0));

    // An unknown parent bone is reported and the mesh is drawn as stored.
    let lost = MeshObjectData {
        parent_bone_name: "Nope".to_string(),
        ..object
    };
    let bound = bind(&lost, &skel, 1).unwrap();
    assert_eq!(bound.binding, Binding::Unbound);
    assert_eq!(bound.unknown_bones, vec!["Nope".to_string()]);
}

#[test]
fn bad_parents_are_errors() {
    let mut skel = two_bones();
    skel.bones[1].parent_index = Some(5);
    match Skeleton::new(&skel) {
        Err(AnimError::BadParent {
            bone,
            parent,
            count,
            ..
        }) => {
            assert_eq!((bone.as_str(), parent, count), ("Arm", 5, 2));
        }
        other => panic!("{other:?}"),
    }
    let mut cycle = two_bones();
    cycle.bones[0].parent_index = Some(1);
    assert!(matches!(
        Skeleton::new(&cycle),
        Err(AnimError::ParentCycle { .. })
    ));
    let mut own = two_bones();
    own.bones[1].parent_index = Some(1);
    match Skeleton::new(&own) {
        Err(e @ AnimError::ParentCycle { .. }) => assert!(e.to_string().contains("Arm")),
        other => panic!("{other:?}"),
    }
}

#[test]
fn children_listed_before_parents_still_pose() {
    // The file order does not have to put parents first.
    let skel = SkelData {
        major_version: 1,
        minor_version: 0,
        bones: vec![
            bone("Arm", Some(1), Vec3::new(0.0, 2.0, 0.0)),
            bone("Root", None, Vec3::new(1.0, 0.0, 0.0)),
        ],
    };
    let skel = Skeleton::new(&skel).unwrap();
    assert_v3(
        skel.rest_world()[0].w_axis.truncate(),
        Vec3::new(1.0, 2.0, 0.0),
    );
}

#[test]
fn visibility_track_overrides_the_rest_rule() {
    let anim = read_back();
    let blink = "HeadBlink_VIS_O_OBJShape";
    let body = "Body_VIS_O_OBJShape";
    let eye = "EyeLHalfblink_VIS_O_OBJShape";
    // At rest: the blink and half-blink faces hide, the body shows.
    assert!(!visible_at(blink, None, 0.0));
    assert!(!visible_at(eye, None, 0.0));
    assert!(visible_at(body, None, 0.0));
    // The track shows the blink mesh from frame 1 (booleans take the previous key)...
    assert!(!visible_at(blink, Some(&anim), 0.9));
    assert!(visible_at(blink, Some(&anim), 1.0));
    // ...and hides the body at frame 2, also when asked past the end.
    assert!(visible_at(body, Some(&anim), 1.9));
    assert!(!visible_at(body, Some(&anim), 2.0));
    assert!(!visible_at(body, Some(&anim), 9.0));
    // Case does not matter; a mesh no track names keeps the rest rule.
    assert_eq!(
        anim.visibility_at("headblink_vis_o_objshape", 1.0),
        Some(true)
    );
    assert!(!visible_at(eye, Some(&anim), 1.0));
    // A track names the whole key, not a prefix of it.
    assert_eq!(anim.visibility_at("BodyArmor_VIS_O_OBJShape", 2.0), None);
}

fn one_bone_anim(track: TrackData, parent_scale: Option<Vec3>) -> (Skeleton, Animation) {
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

#[test]
fn scale_compensation_undoes_the_parent_scale_unless_overridden() {
    let arm = xform(Vec3::new(0.0, 2.0, 0.0), Quat::IDENTITY, Vec3::ONE);
    let mut t = track("Transform", TrackValues::Transform(vec![arm]));
    t.compensate_scale = true;
    let (skel, anim) = one_bone_anim(t.clone(), Some(Vec3::splat(2.0)));
    let pose = skel.pose(&anim, 0.0);
    // The parent's scale still moves the child's origin, but not its size.
    assert_v3(pose.world[1].w_axis.truncate(), Vec3::new(1.0, 4.0, 0.0));
    assert!((pose.world[1].x_axis.length() - 1.0).abs() < EPS);

    t.transform_flags.override_compensate_scale = true;
    let (skel, anim) = one_bone_anim(t, Some(Vec3::splat(2.0)));
    let pose = skel.pose(&anim, 0.0);
    assert!((pose.world[1].x_axis.length() - 2.0).abs() < EPS);
}

#[test]
fn override_flags_take_the_rest_pose() {
    let arm = xform(
        Vec3::new(9.0, 9.0, 9.0),
        Quat::from_rotation_x(1.0),
        Vec3::ONE,
    );
    let mut t = track("Transform", TrackValues::Transform(vec![arm]));
    t.transform_flags.override_translation = true;
    let (skel, anim) = one_bone_anim(t, None);
    assert_eq!(skel.missing_bones(&anim), vec!["Tail"]);
    let pose = skel.pose(&anim, 0.0);
    // Translation from the skeleton (2 up), rotation still from the track.
    assert_v3(pose.local[1].w_axis.truncate(), Vec3::new(0.0, 2.0, 0.0));
    assert_v3(
        pose.local[1].transform_vector3(Vec3::Y),
        Quat::from_rotation_x(1.0) * Vec3::Y,
    );
}

#[test]
fn normals_stay_perpendicular_under_non_uniform_scale() {
    let arm = xform(
        Vec3::new(0.0, 2.0, 0.0),
        Quat::IDENTITY,
        Vec3::new(2.0, 1.0, 1.0),
    );
    let (skel, anim) = one_bone_anim(track("Transform", TrackValues::Transform(vec![arm])), None);
    let pose = skel.pose(&anim, 0.0);
    let input = SkinVertices {
        positions: vec![Vec3::new(1.0, 2.0, 0.0)],
        // A surface along (1, 1, 0) with its normal in the xy plane.
        normals: vec![Vec3::new(1.0, -1.0, 0.0).normalize()],
        tangents: vec![Vec4::new(FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0, 1.0)],
    };
    let binding = Binding::Skinned(VertexInfluences {
        bones: vec![[1, 0, 0, 0]],
        weights: vec![[1.0, 0.0, 0.0, 0.0]],
    });
    let out = skin("m", &input, &binding, &pose).unwrap();
    let (n, t) = (out.normals[0], out.tangents[0].truncate());
    assert!(n.dot(t).abs() < EPS, "n {n} t {t}");
    assert!((n.length() - 1.0).abs() < EPS && (t.length() - 1.0).abs() < EPS);
    // A bone scaled to zero collapses its vertices without NaN.
    let zero = xform(Vec3::ZERO, Quat::IDENTITY, Vec3::ZERO);
    let (skel, anim) = one_bone_anim(track("Transform", TrackValues::Transform(vec![zero])), None);
    let out = skin("m", &input, &binding, &skel.pose(&anim, 0.0)).unwrap();
    assert!(out.positions[0].is_finite() && out.normals[0].is_finite());
}

#[test]
fn influences_keep_the_four_largest_and_report_the_rest() {
    let skel = Skeleton::new(&two_bones()).unwrap();
    let inf = |bone: &str, w: f32| BoneInfluence {
        bone_name: bone.to_string(),
        vertex_weights: vec![VertexWeight {
            vertex_index: 0,
            vertex_weight: w,
        }],
    };
    let object = MeshObjectData {
        name: "m".to_string(),
        bone_influences: vec![
            inf("Root", 0.1),
            inf("Arm", 0.4),
            inf("Root", 0.05),
            inf("Arm", 0.3),
            inf("Root", 0.15),
            inf("Ghost", 0.5),
        ],
        ..Default::default()
    };
    let bound = bind(&object, &skel, 1).unwrap();
    assert_eq!(bound.truncated_vertices, 1);
    assert_eq!(bound.unknown_bones, vec!["Ghost".to_string()]);
    let Binding::Skinned(v) = bound.binding else {
        panic!("not skinned");
    };
    assert_eq!(v.weights[0], [0.4, 0.3, 0.15, 0.1]);
    assert_eq!(v.bones[0], [1, 1, 0, 0]);

    let bad = MeshObjectData {
        bone_influences: vec![BoneInfluence {
            bone_name: "Arm".to_string(),
            vertex_weights: vec![VertexWeight {
                vertex_index: 7,
                vertex_weight: 1.0,
            }],
        }],
        ..object
    };
    assert!(matches!(
        bind(&bad, &skel, 1),
        Err(AnimError::InfluenceVertex {
            vertex: 7,
            count: 1,
            ..
        })
    ));
}

#[test]
fn broken_animations_are_typed_errors() {
    let vis = |values| {
        anim_data(
            2.0,
            vec![GroupData {
                group_type: GroupType::Visibility,
                nodes: vec![node("Body", vec![track("Visibility", values)])],
            }],
        )
    };
    assert!(matches!(
        Animation::from_data(&vis(TrackValues::Boolean(Vec::new()))),
        Err(AnimError::EmptyTrack { .. })
    ));
    assert!(matches!(
        Animation::from_data(&vis(TrackValues::Float(vec![1.0]))),
        Err(AnimError::WrongValueType {
            expected: "boolean",
            ..
        })
    ));
    assert!(matches!(
        Animation::from_data(&anim_data(-1.0, Vec::new())),
        Err(AnimError::BadFinalFrame(_))
    ));
    let nan = xform(Vec3::new(f32::NAN, 0.0, 0.0), Quat::IDENTITY, Vec3::ONE);
    let data = anim_data(
        0.0,
        vec![GroupData {
            group_type: GroupType::Transform,
            nodes: vec![node(
                "Arm",
                vec![track("Transform", TrackValues::Transform(vec![nan]))],
            )],
        }],
    );
    assert!(matches!(
        Animation::from_data(&data),
        Err(AnimError::NonFinite { frame: 0, .. })
    ));

    // A file that is not a nuanmb: the error names the file.
    let path = temp_path("broken.nuanmb");
    std::fs::write(&path, b"not an animation").unwrap();
    let err = Animation::from_file(&path).unwrap_err();
    let _ = path.parent().map(std::fs::remove_dir_all);
    assert!(matches!(err, AnimError::Read { .. }));
    assert!(err.to_string().contains("broken.nuanmb"), "{err}");
}

#[test]
fn unknown_material_tracks_are_listed_not_dropped() {
    let data = anim_data(
        0.0,
        vec![GroupData {
            group_type: GroupType::Material,
            nodes: vec![node(
                "mat",
                vec![
                    track(
                        "CustomVector99",
                        TrackValues::Vector4(vec![Vector4::new(1.0, 0.0, 0.0, 1.0)]),
                    ),
                    track("Texture0", TrackValues::PatternIndex(vec![1])),
                    track("CustomFloat3", TrackValues::Boolean(vec![true])),
                ],
            )],
        }],
    );
    // A known parameter with the wrong value type is an error...
    assert!(matches!(
        Animation::from_data(&data),
        Err(AnimError::WrongValueType {
            expected: "float",
            ..
        })
    ));
    // ...parameters it does not know are skipped and listed.
    let mut ok = data;
    ok.groups[0].nodes[0].tracks.pop();
    let anim = Animation::from_data(&ok).unwrap();
    assert!(anim.materials.is_empty());
    assert_eq!(anim.ignored.len(), 2);
    assert_eq!(anim.ignored[0].track, "CustomVector99");
}
