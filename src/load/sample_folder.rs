//! Synthetic model folders without game files, written through ssbh_data and nutexb: what the
//! tests, benchmarks and `examples/make_sample_folder.rs` use.
//!
//! A sample holds `meshes` quads (Position0, Normal0, Tangent0, map1, colorSet1) in a grid
//! facing +Z, parented to bone `SampleBone` of a two-bone skeleton, and `materials` materials
//! of the program `SFX_PBS_010000080a008269` (PBR + emission) with every parameter that program
//! reads. Each material is "unlit": black albedo, PRM specular 0, a white emission map and
//! CustomVector3 = twice its colour (the shader halves emission into the scene's scale, which
//! post-processing doubles back), so a pixel of mesh *i* shows exactly
//! [`SampleFolder::color`] of its material in the HDR target (`render --no-post`). Textures: `sample_col` (BC7 sRGB), `sample_prm` (BC7 unorm), `sample_emi`
//! (RGBA8 sRGB) and `sample_cube` (a 6-layer RGBA8 unorm cube with mips). The material names
//! them in another case (`Sample_Col`) to exercise case-insensitive matching.
use crate::error::{Error, Result};
use crate::load::matl_json::to_entry;
use crate::load::nutexb;
use crate::load::program_params::fill_program_params;
use crate::load::LoadError;
use crate::scene::params::{cv, TextureSlot};
use crate::scene::{Material, RenderPass, ShaderLabel, TextureData, TextureFormat};
use crate::shader_db::known;
use glam::Vec4;
use ssbh_data::adj_data::{AdjData, AdjEntryData};
use ssbh_data::matl_data::MatlData;
use ssbh_data::mesh_data::{AttributeData, MeshData, MeshObjectData, VectorData};
use ssbh_data::meshex_data::MeshExData;
use ssbh_data::modl_data::{ModlData, ModlEntryData};
use ssbh_data::skel_data::{BillboardType, BoneData, SkelData};
use std::path::Path;

/// The bone the sample meshes hang from, and its translation.
pub const SAMPLE_BONE: &str = "SampleBone";
pub const SAMPLE_BONE_OFFSET: [f32; 3] = [0.0, 0.5, 0.0];

/// An in-memory model folder: change any part, then [`SampleFolder::write`] it.
#[derive(Debug, Clone)]
pub struct SampleFolder {
    pub mesh: MeshData,
    pub modl: ModlData,
    pub matl: MatlData,
    pub skel: SkelData,
    /// Helper bones (`model.nuhlpb`), written when present.
    pub hlpb: Option<ssbh_data::hlpb_data::HlpbData>,
    pub adj: Option<AdjData>,
    pub meshex: Option<MeshExData>,
    /// File stem → texture.
    pub textures: Vec<(String, TextureData)>,
}

fn attr(name: &str, data: VectorData) -> AttributeData {
    AttributeData {
        name: name.to_string(),
        data,
    }
}

/// One quad of half size `half` centred at (x, y, 0), facing +Z, UVs with v down.
pub fn quad_object(name: &str, subindex: u64, x: f32, y: f32, half: f32) -> MeshObjectData {
    let p = [
        [x - half, y + half, 0.0],
        [x + half, y + half, 0.0],
        [x + half, y - half, 0.0],
        [x - half, y - half, 0.0],
    ];
    MeshObjectData {
        name: name.to_string(),
        subindex,
        parent_bone_name: SAMPLE_BONE.to_string(),
        vertex_indices: vec![0, 2, 1, 0, 3, 2],
        positions: vec![attr("Position0", VectorData::Vector3(p.to_vec()))],
        normals: vec![attr(
            "Normal0",
            VectorData::Vector3(vec![[0.0, 0.0, 1.0]; 4]),
        )],
        tangents: vec![attr(
            "Tangent0",
            VectorData::Vector4(vec![[1.0, 0.0, 0.0, 1.0]; 4]),
        )],
        texture_coordinates: vec![attr(
            "map1",
            VectorData::Vector2(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]),
        )],
        color_sets: vec![attr(
            "colorSet1",
            VectorData::Vector4(vec![[0.5, 0.5, 0.5, 0.5]; 4]),
        )],
        ..MeshObjectData::default()
    }
}

/// The CustomVector3 that makes the sample's emission show `color` in the HDR target: twice
/// its rgb (the shader's emission scale is [`crate::twin::EMISSION_SCALE`]), alpha as is.
pub fn emission_for(color: Vec4) -> Vec4 {
    (color.truncate() / crate::twin::EMISSION_SCALE).extend(color.w)
}

/// The sample material `label` whose emission shows `color` in the HDR target (CustomVector3
/// = 2 × its rgb, alpha as is).
pub fn sample_material(label: &str, color: Vec4) -> Material {
    let mut m = Material::new(
        label,
        ShaderLabel::new(known::PBR_EMISSIVE_UV, RenderPass::Opaque),
    )
    .with_texture(TextureSlot::Col, "Sample_Col")
    .with_texture(TextureSlot::Prm, "sample_PRM")
    .with_texture(TextureSlot::Emi, "sample_emi")
    .with_texture(
        TextureSlot::Nor,
        "/common/shader/sfxpbs/fighter/default_normal",
    )
    .with_texture(TextureSlot::SpecularCube, "sample_cube")
    .with_vector(cv::EMISSION_COLOR, emission_for(color));
    fill_program_params(&mut m);
    m
}

fn solid_rgba(size: u32, rgba: [u8; 4]) -> Vec<u8> {
    rgba.repeat((size * size) as usize)
}

/// The numdlb: mesh *i* uses material *i* mod the material count.
fn sample_modl(objects: &[MeshObjectData], mats: &[Material]) -> ModlData {
    ModlData {
        major_version: 1,
        minor_version: 7,
        model_name: "model".into(),
        skeleton_file_name: "model.nusktb".into(),
        material_file_names: vec!["model.numatb".into()],
        animation_file_name: None,
        mesh_file_name: "model.numshb".into(),
        entries: objects
            .iter()
            .enumerate()
            .map(|(i, o)| ModlEntryData {
                mesh_object_name: o.name.clone(),
                mesh_object_subindex: o.subindex,
                material_label: mats[i % mats.len()].label.clone(),
            })
            .collect(),
    }
}

/// Two bones: the root and the one unskinned sample meshes hang from.
fn sample_skel() -> SkelData {
    let bone = |name: &str, t: [f32; 3], parent: Option<usize>| BoneData {
        name: name.into(),
        transform: glam::Mat4::from_translation(t.into()).to_cols_array_2d(),
        parent_index: parent,
        billboard_type: BillboardType::Disabled,
    };
    SkelData {
        major_version: 1,
        minor_version: 0,
        bones: vec![
            bone("Trans", [0.0; 3], None),
            bone(SAMPLE_BONE, SAMPLE_BONE_OFFSET, Some(0)),
        ],
    }
}

/// The folder's textures: BC7 Col and PRM, an RGBA emission map and a cube map.
fn sample_textures() -> Result<Vec<(String, TextureData)>> {
    let built = |name: &str| {
        let what = format!("sample texture {name}");
        move |source| LoadError::Builtin { what, source }
    };
    let bc = |name: &str, rgba: [u8; 4], f: TextureFormat| {
        nutexb::encode_rgba8(16, 16, 1, &solid_rgba(16, rgba), f).map_err(built(name))
    };
    let mut cube = Vec::new();
    for face in 0..6u8 {
        cube.extend(solid_rgba(8, [40 + face * 30, 120, 200 - face * 30, 255]));
    }
    Ok(vec![
        (
            "sample_col".into(),
            bc("sample_col", [0, 0, 0, 255], TextureFormat::Bc7Srgb)?,
        ),
        (
            "sample_prm".into(),
            bc("sample_prm", [0, 255, 255, 0], TextureFormat::Bc7Unorm)?,
        ),
        (
            "sample_emi".into(),
            nutexb::encode_rgba8(8, 8, 1, &solid_rgba(8, [255; 4]), TextureFormat::Rgba8Srgb)
                .map_err(built("sample_emi"))?,
        ),
        (
            "sample_cube".into(),
            nutexb::encode_rgba8(8, 8, 6, &cube, TextureFormat::Rgba8Unorm)
                .map_err(built("sample_cube"))?,
        ),
    ])
}

impl SampleFolder {
    /// The colour material `j` shows (in HDR; its CustomVector3 is twice it): distinct, well
    /// inside (0, 1).
    pub fn color(j: usize) -> Vec4 {
        let t = j as f32 * 0.618_034;
        let f = |o: f32| 0.15 + 0.7 * (((t + o).fract() * std::f32::consts::TAU).sin() * 0.5 + 0.5);
        Vec4::new(f(0.0), f(0.33), f(0.67), 1.0)
    }

    /// `meshes` quads, mesh *i* using material *i* mod `materials`. Costly: BC-encodes the
    /// textures (a few ms).
    pub fn new(meshes: usize, materials: usize) -> Result<Self> {
        let materials = materials.max(1);
        let cols = (meshes as f32).sqrt().ceil().max(1.0) as usize;
        let objects: Vec<MeshObjectData> = (0..meshes)
            .map(|i| {
                let (cx, cy) = ((i % cols) as f32, (i / cols) as f32);
                let center = (cols as f32 - 1.0) * 0.5;
                quad_object(
                    &format!("sample_mesh{i}"),
                    0,
                    cx - center,
                    center - cy,
                    0.45,
                )
            })
            .collect();
        let mats: Vec<Material> = (0..materials)
            .map(|j| sample_material(&format!("sample_mat{j}"), Self::color(j)))
            .collect();
        let modl = sample_modl(&objects, &mats);
        let skel = sample_skel();
        let textures = sample_textures()?;
        let meshex = MeshExData::from_mesh_objects(&objects);
        Ok(SampleFolder {
            mesh: MeshData {
                major_version: 1,
                minor_version: 10,
                objects,
            },
            modl,
            matl: MatlData {
                major_version: 1,
                minor_version: 6,
                entries: mats.iter().map(|m| to_entry(m, None)).collect(),
            },
            skel,
            hlpb: None,
            adj: None,
            meshex: Some(meshex),
            textures,
        })
    }

    /// Adds `model.adjb` entries (computed from the faces) for every mesh object.
    pub fn with_adjacency(mut self) -> Self {
        self.adj = Some(AdjData {
            entries: self
                .mesh
                .objects
                .iter()
                .enumerate()
                .map(|(i, o)| AdjEntryData::from_mesh_object(i, o))
                .collect(),
        });
        self
    }

    /// Writes every file into `dir` (created if needed).
    pub fn write(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| Error::file(dir, e))?;
        let enc =
            |p: &Path, e: &dyn std::fmt::Display| Error::file(p, format!("cannot write: {e}"));
        let p = dir.join("model.numshb");
        self.mesh.write_to_file(&p).map_err(|e| enc(&p, &e))?;
        let p = dir.join("model.numdlb");
        self.modl.write_to_file(&p).map_err(|e| enc(&p, &e))?;
        let p = dir.join("model.numatb");
        self.matl.write_to_file(&p).map_err(|e| enc(&p, &e))?;
        let p = dir.join("model.nusktb");
        self.skel.write_to_file(&p).map_err(|e| enc(&p, &e))?;
        if let Some(h) = &self.hlpb {
            let p = dir.join("model.nuhlpb");
            h.write_to_file(&p).map_err(|e| enc(&p, &e))?;
        }
        if let Some(adj) = &self.adj {
            let p = dir.join("model.adjb");
            adj.write_to_file(&p).map_err(|e| enc(&p, &e))?;
        }
        if let Some(ex) = &self.meshex {
            let p = dir.join("model.numshexb");
            ex.write_to_file(&p).map_err(|e| enc(&p, &e))?;
        }
        for (name, t) in &self.textures {
            nutexb::write(&dir.join(format!("{name}.nutexb")), t)?;
        }
        Ok(())
    }
}

/// Converts a PNG to a `.nutexb` with mips: BC7 sRGB for colour maps, BC7 unorm for data
/// maps (NOR, PRM). Costly (BC encoding).
pub fn png_to_nutexb(png: &Path, out: &Path, srgb: bool) -> Result<()> {
    let img = image::open(png)
        .map_err(|e| Error::file(png, e))?
        .to_rgba8();
    let format = if srgb {
        TextureFormat::Bc7Srgb
    } else {
        TextureFormat::Bc7Unorm
    };
    let t = nutexb::encode_rgba8(img.width(), img.height(), 1, img.as_raw(), format)
        .map_err(|e| Error::file(png, e))?;
    nutexb::write(out, &t)
}

/// Writes a PNG-free cube map nutexb from six RGBA8 faces (+X −X +Y −Y +Z −Z).
pub fn write_cube(out: &Path, size: u32, faces: &[u8]) -> Result<()> {
    let t = nutexb::encode_rgba8(size, size, 6, faces, TextureFormat::Rgba8Unorm)
        .map_err(|e| Error::file(out, e))?;
    nutexb::write(out, &t)
}

/// A stage render folder's light: LightChr's rotation (xyzw), colour (CustomVector0) and
/// strength (CustomFloat0).
#[derive(Debug, Clone, Copy)]
pub struct SampleLight {
    pub rotation: [f32; 4],
    pub color: [f32; 4],
    pub intensity: f32,
}

/// Writes a stage render folder: `light/light00.nuanmb` (LightChr plus one LightStg0 and
/// sceneAttributesForShaderFX), `reflection_cubemap.nutexb` (`cube`, 6 layers) and
/// `color_grading_lut.nutexb` (`lut`, 16³).
pub fn write_stage_render(
    dir: &Path,
    light: SampleLight,
    cube: &TextureData,
    lut: &TextureData,
) -> Result<()> {
    write_stage_render_frames(dir, &[light], cube, lut)
}

/// [`write_stage_render`] with an animated light: LightChr and LightStg0 take `frames[i]` at
/// frame i (the light nuanmb has `frames.len()` frames).
pub fn write_stage_render_frames(
    dir: &Path,
    frames: &[SampleLight],
    cube: &TextureData,
    lut: &TextureData,
) -> Result<()> {
    use ssbh_data::anim_data::{
        AnimData, GroupData, GroupType, NodeData, TrackData, TrackValues, Transform,
    };
    let track = |name: &str, values: TrackValues| TrackData {
        name: name.into(),
        compensate_scale: false,
        transform_flags: Default::default(),
        values,
    };
    let v4 = |c: [f32; 4]| ssbh_data::Vector4::new(c[0], c[1], c[2], c[3]);
    let light_node = |name: &str| NodeData {
        name: name.into(),
        tracks: vec![
            track(
                "Transform",
                TrackValues::Transform(
                    frames
                        .iter()
                        .map(|l| Transform {
                            scale: ssbh_data::Vector3::new(25.0, 25.0, 25.0),
                            rotation: v4(l.rotation),
                            translation: ssbh_data::Vector3::new(0.0, 0.0, 0.0),
                        })
                        .collect(),
                ),
            ),
            track(
                "CustomVector0",
                TrackValues::Vector4(frames.iter().map(|l| v4(l.color)).collect()),
            ),
            track(
                "CustomFloat0",
                TrackValues::Float(frames.iter().map(|l| l.intensity).collect()),
            ),
        ],
    };
    let anim = AnimData {
        major_version: 2,
        minor_version: 0,
        final_frame_index: frames.len().saturating_sub(1) as f32,
        groups: vec![GroupData {
            group_type: GroupType::Transform,
            nodes: vec![
                light_node("LightChr"),
                light_node("LightStg0"),
                NodeData {
                    name: "sceneAttributesForShaderFX".into(),
                    tracks: vec![track(
                        "CustomVector8",
                        TrackValues::Vector4(vec![v4([1.0, 1.0, 1.0, 1.0])]),
                    )],
                },
            ],
        }],
    };
    let light_dir = dir.join("light");
    std::fs::create_dir_all(&light_dir).map_err(|e| Error::file(&light_dir, e))?;
    let p = light_dir.join("light00.nuanmb");
    anim.write_to_file(&p)
        .map_err(|e| Error::file(&p, format!("cannot write: {e}")))?;
    nutexb::write(&dir.join("reflection_cubemap.nutexb"), cube)?;
    nutexb::write(&dir.join("color_grading_lut.nutexb"), lut)
}
