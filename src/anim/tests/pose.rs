use super::*;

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
