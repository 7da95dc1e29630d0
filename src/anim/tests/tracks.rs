use super::*;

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

#[test]
fn scale_compensation_and_flags_survive_the_file() {
    let keys = |n: usize| {
        (0..n)
            .map(|i| xform(Vec3::new(i as f32, 0.0, 0.0), Quat::IDENTITY, Vec3::ONE))
            .collect::<Vec<_>>()
    };
    // A short (direct) track and a long one ssbh_data compresses.
    for frames in [3usize, 40] {
        let mut t = track("Transform", TrackValues::Transform(keys(frames)));
        t.compensate_scale = true;
        t.transform_flags.override_rotation = true;
        let data = anim_data(
            frames as f32 - 1.0,
            vec![GroupData {
                group_type: GroupType::Transform,
                nodes: vec![node("Arm", vec![t])],
            }],
        );
        let path = temp_path("flags.nuanmb");
        data.write_to_file(&path).unwrap();
        let anim = Animation::from_file(&path).unwrap();
        let _ = path.parent().map(std::fs::remove_dir_all);
        let arm = anim.transform_track("Arm").unwrap();
        assert!(arm.compensate_scale(), "{frames} frames");
        assert!(arm.flags().override_rotation);
        assert_eq!(arm.keys().len(), frames);
        let mid = arm.sample(1.5).translation.x;
        assert!((mid - 1.5).abs() < 1e-3, "{frames} frames: {mid}");
    }
}

#[test]
fn uv_transform_tracks_name_the_vector_of_their_texture_slots_uv_set() {
    use crate::anim::animation::{uv_transform_as_vector, uv_transform_vector};
    // Texture0 (Col) and Texture5 (Emi) sample map1, Texture1 (Col2) uvSet, Texture12 uvSet1.
    for (name, want) in [
        ("nfTexture0[0]", Some(6)),
        ("nfTexture5[0]", Some(6)),
        ("DiffuseUVTransform", Some(6)),
        ("nfTexture1[0]", Some(31)),
        ("Texture12", Some(32)),
        // A cube map has no UVs; pattern indices are another kind of track; junk is junk.
        ("nfTexture2[0]", None),
        ("nfTexture0[0].PatternIndex", None),
        ("nfTexture99[0]", None),
        ("Texturex", None),
        ("CustomVector6", None),
    ] {
        assert_eq!(uv_transform_vector(name), want, "{name}");
    }
    let u = ssbh_data::anim_data::UvTransform {
        scale_u: 2.0,
        scale_v: 3.0,
        rotation: 0.5,
        translate_u: 0.25,
        translate_v: -0.5,
    };
    assert_eq!(
        uv_transform_as_vector(&u),
        glam::Vec4::new(2.0, 3.0, 0.25, -0.5)
    );
}
