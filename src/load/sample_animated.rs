//! An animated sample model folder and its `.nuanmb`, written with ssbh_data: what the
//! animation tests, benchmarks and `examples/make_sample_folder.rs --animated` use.
//!
//! The skeleton is the sample's: `Trans` at the origin, `SampleBone` 0.5 above it. Two quads
//! facing +Z, with the sample's unlit materials (a pixel shows its material's CustomVector3):
//! - [`BODY`], skinned: its left vertices follow `Trans` alone, its right ones half `Trans`,
//!   half `SampleBone`; centred at [`BODY_CENTER`].
//! - [`BALL`], rigid under `SampleBone` (its vertices in the bone's space); centred at
//!   [`BALL_CENTER`] in the rest pose.
//!
//! The animation ([`sample_animation`], three frames, 0..2):
//! - `Trans` slides +[`SLIDE`] in x a frame (both quads move with it);
//! - `SampleBone` turns about z: 0°, 0°, 90° (the body's right edge bends at frame 2);
//! - visibility: `Ball` shown at frames 0 and 1, hidden at frame 2;
//! - material `anim_body`: CustomVector3 (its emission colour) is [`BODY_COLOR`] at frames 0
//!   and 1 and a quarter of it at frame 2; CustomVector13 goes 1 → 0.5 → 0.5 (the unlit
//!   material's albedo is black, so it changes nothing on screen: the test reads the block).
use super::sample_folder::{quad_object, sample_material, SampleFolder, SAMPLE_BONE};
use crate::error::{Error, Result};
use crate::load::matl_json::to_entry;
use crate::scene::Material;
use glam::{Quat, Vec3, Vec4};
use ssbh_data::anim_data::{
    AnimData, GroupData, GroupType, NodeData, TrackData, TrackValues, Transform, TransformFlags,
};
use ssbh_data::matl_data::MatlData;
use ssbh_data::mesh_data::{BoneInfluence, MeshData, VertexWeight};
use ssbh_data::meshex_data::MeshExData;
use ssbh_data::modl_data::ModlEntryData;
use ssbh_data::{Vector3, Vector4};
use std::path::{Path, PathBuf};

pub const BODY: &str = "Body_VIS_O_OBJShape";
pub const BALL: &str = "Ball_VIS_O_OBJShape";
pub const BODY_MATERIAL: &str = "anim_body";
pub const BALL_MATERIAL: &str = "anim_ball";
pub const BODY_CENTER: [f32; 2] = [-0.5, 0.0];
pub const BALL_CENTER: [f32; 2] = [0.5, 0.0];
/// Half the size of each quad.
pub const HALF: f32 = 0.25;
/// How far `Trans` moves in x each frame.
pub const SLIDE: f32 = 0.25;
/// The file name [`write_animated`] gives the animation, beside the model files.
pub const ANIM_FILE: &str = "sample_anim.nuanmb";
pub const BODY_COLOR: Vec4 = Vec4::new(0.8, 0.6, 0.2, 1.0);
pub const BALL_COLOR: Vec4 = Vec4::new(0.2, 0.5, 0.8, 1.0);
/// The body's emission colour factor at frame 2.
pub const DARKER: f32 = 0.25;

/// A nuanmb transform key (ssbh_data's types from glam's).
pub fn transform(t: Vec3, r: Quat, s: Vec3) -> Transform {
    Transform {
        translation: Vector3::new(t.x, t.y, t.z),
        rotation: Vector4::new(r.x, r.y, r.z, r.w),
        scale: Vector3::new(s.x, s.y, s.z),
    }
}

fn xform(t: Vec3, r: Quat) -> Transform {
    transform(t, r, Vec3::ONE)
}

/// A track without scale compensation or override flags.
pub fn track(name: &str, values: TrackValues) -> TrackData {
    TrackData {
        name: name.to_string(),
        compensate_scale: false,
        transform_flags: TransformFlags::default(),
        values,
    }
}

pub fn node(name: &str, tracks: Vec<TrackData>) -> NodeData {
    NodeData {
        name: name.to_string(),
        tracks,
    }
}

/// The sample's animation (see the module docs).
pub fn sample_animation() -> AnimData {
    let slide: Vec<Transform> = (0..3)
        .map(|f| xform(Vec3::new(SLIDE * f as f32, 0.0, 0.0), Quat::IDENTITY))
        .collect();
    let r90 = Quat::from_rotation_z(std::f32::consts::FRAC_PI_2);
    let bone_offset = Vec3::from(super::sample_folder::SAMPLE_BONE_OFFSET);
    let turn: Vec<Transform> = [Quat::IDENTITY, Quat::IDENTITY, r90]
        .iter()
        .map(|r| xform(bone_offset, *r))
        .collect();
    let v4 = |v: Vec4| Vector4::new(v.x, v.y, v.z, v.w);
    let grey = |g: f32| Vector4::new(g, g, g, 1.0);
    let darker = (BODY_COLOR * DARKER).truncate().extend(1.0);
    AnimData {
        major_version: 2,
        minor_version: 0,
        final_frame_index: 2.0,
        groups: vec![
            GroupData {
                group_type: GroupType::Transform,
                nodes: vec![
                    node(
                        "Trans",
                        vec![track("Transform", TrackValues::Transform(slide))],
                    ),
                    node(
                        SAMPLE_BONE,
                        vec![track("Transform", TrackValues::Transform(turn))],
                    ),
                ],
            },
            GroupData {
                group_type: GroupType::Visibility,
                nodes: vec![node(
                    "Ball",
                    vec![track(
                        "Visibility",
                        TrackValues::Boolean(vec![true, true, false]),
                    )],
                )],
            },
            GroupData {
                group_type: GroupType::Material,
                nodes: vec![node(
                    BODY_MATERIAL,
                    vec![
                        track(
                            "CustomVector3",
                            TrackValues::Vector4(
                                [BODY_COLOR, BODY_COLOR, darker]
                                    .map(|c| v4(super::sample_folder::emission_for(c)))
                                    .to_vec(),
                            ),
                        ),
                        track(
                            "CustomVector13",
                            TrackValues::Vector4(vec![grey(1.0), grey(0.5), grey(0.5)]),
                        ),
                    ],
                )],
            },
        ],
    }
}

/// The animated sample folder (see the module docs). Costly: BC-encodes the textures.
pub fn animated_folder() -> Result<SampleFolder> {
    let mut s = SampleFolder::new(0, 1)?;
    let mut body = quad_object(BODY, 0, BODY_CENTER[0], BODY_CENTER[1], HALF);
    body.parent_bone_name = String::new();
    // quad_object's vertex order: top-left, top-right, bottom-right, bottom-left.
    let w = |v: u32, weight: f32| VertexWeight {
        vertex_index: v,
        vertex_weight: weight,
    };
    body.bone_influences = vec![
        BoneInfluence {
            bone_name: "Trans".into(),
            vertex_weights: vec![w(0, 1.0), w(1, 0.5), w(2, 0.5), w(3, 1.0)],
        },
        BoneInfluence {
            bone_name: SAMPLE_BONE.into(),
            vertex_weights: vec![w(1, 0.5), w(2, 0.5)],
        },
    ];
    let offset = super::sample_folder::SAMPLE_BONE_OFFSET;
    // Rigid: stored in the bone's space.
    let ball = quad_object(
        BALL,
        0,
        BALL_CENTER[0] - offset[0],
        BALL_CENTER[1] - offset[1],
        HALF,
    );
    let objects = vec![body, ball];
    let mats: Vec<Material> = vec![
        sample_material(BODY_MATERIAL, BODY_COLOR),
        sample_material(BALL_MATERIAL, BALL_COLOR),
    ];
    s.modl.entries = objects
        .iter()
        .zip(&mats)
        .map(|(o, m)| ModlEntryData {
            mesh_object_name: o.name.clone(),
            mesh_object_subindex: o.subindex,
            material_label: m.label.clone(),
        })
        .collect();
    s.matl = MatlData {
        major_version: 1,
        minor_version: 6,
        entries: mats.iter().map(|m| to_entry(m, None)).collect(),
    };
    s.meshex = Some(MeshExData::from_mesh_objects(&objects));
    s.mesh = MeshData {
        major_version: 1,
        minor_version: 10,
        objects,
    };
    Ok(s)
}

/// Writes the animated folder into `dir` and its animation as `dir/`[`ANIM_FILE`]; returns the
/// animation's path.
pub fn write_animated(dir: &Path) -> Result<PathBuf> {
    animated_folder()?.write(dir)?;
    let path = dir.join(ANIM_FILE);
    sample_animation()
        .write_to_file(&path)
        .map_err(|e| Error::file(&path, format!("cannot write: {e}")))?;
    Ok(path)
}
