//! Helper bones (`model.nuhlpb`) against hand-computed poses.
use super::*;
use ssbh_data::hlpb_data::{AimConstraintData, HlpbData, OrientConstraintData};
use ssbh_data::{Vector3, Vector4 as V4};

/// Root; Driver (animated) and Helper (constrained) under it; Tip under Helper; Target up +Y.
fn skeleton() -> SkelData {
    SkelData {
        major_version: 1,
        minor_version: 0,
        bones: vec![
            bone("Root", None, Vec3::ZERO),
            bone("Driver", Some(0), Vec3::new(1.0, 0.0, 0.0)),
            bone("Helper", Some(0), Vec3::new(-1.0, 0.0, 0.0)),
            bone("Tip", Some(2), Vec3::new(0.0, 1.0, 0.0)),
            bone("Target", Some(0), Vec3::new(-1.0, 3.0, 0.0)),
        ],
    }
}

fn orient(target: &str, source: &str, axes: Vec3) -> OrientConstraintData {
    OrientConstraintData {
        name: format!("nuHelperBoneRotateInterp_{target}"),
        parent_bone_name1: "Root".into(),
        parent_bone_name2: "Root".into(),
        source_bone_name: source.into(),
        target_bone_name: target.into(),
        unk_type: 1,
        constraint_axes: Vector3::new(axes.x, axes.y, axes.z),
        quat1: V4::new(0.0, 0.0, 0.0, 1.0),
        quat2: V4::new(0.0, 0.0, 0.0, 1.0),
        range_min: Vector3::new(-180.0, -180.0, -180.0),
        range_max: Vector3::new(180.0, 180.0, 180.0),
    }
}

fn aim(bone: &str, at: &str) -> AimConstraintData {
    AimConstraintData {
        name: format!("nuHelperBoneAim_{bone}"),
        aim_bone_name1: at.into(),
        aim_bone_name2: at.into(),
        aim_type1: "DEFAULT".into(),
        aim_type2: "DEFAULT".into(),
        target_bone_name1: bone.into(),
        target_bone_name2: bone.into(),
        unk1: 0,
        unk2: 1,
        aim: Vector3::new(1.0, 0.0, 0.0),
        up: Vector3::new(0.0, 1.0, 0.0),
        quat1: V4::new(0.0, 0.0, 0.0, 1.0),
        quat2: V4::new(0.0, 0.0, 0.0, 1.0),
    }
}

fn hlpb(orient: Vec<OrientConstraintData>, aim: Vec<AimConstraintData>) -> HlpbData {
    HlpbData {
        major_version: 1,
        minor_version: 0,
        aim_constraints: aim,
        orient_constraints: orient,
    }
}

/// Driver turns `angle` about z over one frame.
fn turn(angle: f32) -> Animation {
    let r = Quat::from_rotation_z(angle);
    let keys = vec![
        xform(Vec3::new(1.0, 0.0, 0.0), Quat::IDENTITY, Vec3::ONE),
        xform(Vec3::new(1.0, 0.0, 0.0), r, Vec3::ONE),
    ];
    let data = anim_data(
        1.0,
        vec![GroupData {
            group_type: GroupType::Transform,
            nodes: vec![node(
                "Driver",
                vec![track("Transform", TrackValues::Transform(keys))],
            )],
        }],
    );
    Animation::from_data(&data).unwrap()
}

#[test]
fn an_orient_constraint_copies_the_source_rotation_and_children_follow() {
    let mut skel = Skeleton::new(&skeleton()).unwrap();
    assert!(skel
        .set_helpers(&hlpb(vec![orient("Helper", "Driver", Vec3::ONE)], vec![]))
        .is_empty());
    let angle = 0.8;
    let pose = skel.pose(&turn(angle), 1.0);
    let r = Mat4::from_rotation_z(angle);
    // Helper keeps its place and takes Driver's rotation; Tip rides along.
    assert_mat(
        pose.world[2],
        Mat4::from_translation(Vec3::new(-1.0, 0.0, 0.0)) * r,
    );
    let tip = pose.world[3].w_axis.truncate();
    let want = Vec3::new(-1.0, 0.0, 0.0) + r.transform_vector3(Vec3::Y);
    assert!((tip - want).length() < EPS, "tip {tip} want {want}");
    // The local matrix agrees with the world one, and skinning follows.
    assert_mat(pose.world[0] * pose.local[2], pose.world[2]);
    assert_mat(
        pose.skinning[2],
        pose.world[2] * skel.rest_world()[2].inverse(),
    );
    // The rest pose is the stored one: no constraint is applied there.
    assert_mat(
        skel.rest_pose().world[2],
        Mat4::from_translation(Vec3::new(-1.0, 0.0, 0.0)),
    );
}

#[test]
fn orient_axes_blend_each_euler_angle() {
    let mut skel = Skeleton::new(&skeleton()).unwrap();
    skel.set_helpers(&hlpb(
        vec![orient("Helper", "Driver", Vec3::new(1.0, 1.0, 0.25))],
        vec![],
    ));
    let pose = skel.pose(&turn(0.8), 1.0);
    let (_, rot, _) = pose.world[2].to_scale_rotation_translation();
    let want = Quat::from_rotation_z(0.2);
    assert!(rot.abs_diff_eq(want, EPS), "{rot:?} want {want:?}");
    // Axes 0: the constraint leaves the bone as animated.
    skel.set_helpers(&hlpb(vec![orient("Helper", "Driver", Vec3::ZERO)], vec![]));
    let pose = skel.pose(&turn(0.8), 1.0);
    assert_mat(
        pose.world[2],
        Mat4::from_translation(Vec3::new(-1.0, 0.0, 0.0)),
    );
}

#[test]
fn an_aim_constraint_points_the_bones_axis_at_its_target() {
    let mut skel = Skeleton::new(&skeleton()).unwrap();
    skel.set_helpers(&hlpb(vec![], vec![aim("Helper", "Target")]));
    let pose = skel.pose(&turn(0.0), 0.0);
    // Target is straight above Helper: +X turns onto +Y, the bone stays where it is.
    let x = pose.world[2].transform_vector3(Vec3::X).normalize();
    assert!((x - Vec3::Y).length() < EPS, "aim axis {x}");
    let at = pose.world[2].w_axis.truncate();
    assert!((at - Vec3::new(-1.0, 0.0, 0.0)).length() < EPS, "{at}");
    // Tip (1 up in Helper's space) now lies 1 along -X.
    let tip = pose.world[3].w_axis.truncate();
    assert!(
        (tip - Vec3::new(-2.0, 0.0, 0.0)).length() < EPS,
        "tip {tip}"
    );
}

#[test]
fn constraints_naming_missing_bones_are_skipped_and_listed() {
    let mut skel = Skeleton::new(&skeleton()).unwrap();
    let skipped = skel.set_helpers(&hlpb(
        vec![orient("Nope", "Driver", Vec3::ONE)],
        vec![aim("Helper", "Gone")],
    ));
    assert_eq!(skipped.len(), 2, "{skipped:?}");
    assert!(skipped[0].contains("Nope") && skipped[1].contains("Gone"));
    assert!(!skel.has_helpers());
}

#[test]
fn a_constrained_bone_under_a_parent_scaled_to_nothing_stays_finite() {
    let mut data = skeleton();
    data.bones[0].transform = Mat4::from_scale(Vec3::ZERO).to_cols_array_2d();
    let mut skel = Skeleton::new(&data).unwrap();
    skel.set_helpers(&hlpb(
        vec![orient("Helper", "Driver", Vec3::ONE)],
        vec![aim("Helper", "Target")],
    ));
    let pose = skel.pose(&turn(0.8), 1.0);
    for (i, m) in pose.local.iter().chain(&pose.world).enumerate() {
        assert!(m.is_finite(), "matrix {i}: {m}");
    }
}
