use super::*;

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
