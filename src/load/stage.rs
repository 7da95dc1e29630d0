//! A stage's render folder (`--stage-render DIR`): `light/light00.nuanmb` (LightChr, LightStg*,
//! sceneAttributesForShaderFX, read through ssbh_data's anim data at one frame: 0, or
//! `--stage-frame N`),
//! `reflection_cubemap.nutexb` (the stage's `#replace_cubemap`) and `color_grading_lut.nutexb`
//! (in DIR, or in `../lut/` as the game lays it out). See material_facts.md 6.1.
//!
//! Fighters are lit by `LightChr` and stage models by their light set's `LightStg N`
//! ([`crate::scene::LightSet`]); of the scene parameters, those whose effect is known reach
//! shading ([`StageRender::lighting`]), the rest are kept for display.
use super::{LoadError, TextureError};
use crate::error::{Error, Result};
use crate::load::nutexb;
use crate::scene::{
    Light, SceneAttributes, StageLighting, TextureData, TextureDimension, TextureFormat,
};
use glam::{Quat, Vec3, Vec4};
use ssbh_data::anim_data::{AnimData, TrackValues};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What a stage render folder provides; every part is optional.
#[derive(Debug, Default)]
pub struct StageRender {
    /// LightChr: the fighter light.
    pub chr_light: Option<Light>,
    /// LightStg0..N in file order.
    pub stage_lights: Vec<(String, Light)>,
    /// sceneAttributesForShaderFX tracks at the frame read (CustomVector0 ..., CustomFloat0 ...).
    pub scene_vectors: BTreeMap<String, Vec4>,
    pub scene_floats: BTreeMap<String, f32>,
    pub scene_bools: BTreeMap<String, bool>,
    pub reflection_cube: Option<TextureData>,
    pub lut: Option<TextureData>,
    /// Files present but unreadable (named, with the reason).
    pub errors: Vec<Error>,
    /// Things read but not as asked (a frame past the light animation's end), for the user.
    pub warnings: Vec<String>,
}

impl StageRender {
    /// The stage lights and the scene parameters shading uses (material_facts.md 6.1, 6.7):
    /// CustomVector8 the rim light's colour, CustomVector5 × CustomVector15 the specular
    /// cube's gain, and CustomVector16's rotation as the shadow's direction when CustomBoolean1
    /// is false. Cheap.
    pub fn lighting(&self) -> StageLighting {
        let v = |name: &str| self.scene_vectors.get(name).copied();
        let mut scene = SceneAttributes::default();
        if let Some(c) = v("CustomVector8") {
            scene.fresnel_color = c;
        }
        let gain = v("CustomVector5").map_or(Vec3::ONE, |c| c.truncate());
        let scale = v("CustomVector15").map_or(Vec3::ONE, |c| c.truncate());
        scene.ibl_gain = gain * scale;
        if self.scene_bools.get("CustomBoolean1") == Some(&false) {
            scene.shadow_direction = v("CustomVector16").and_then(|q| {
                let q = Quat::from_xyzw(q.x, q.y, q.z, q.w);
                (q.length_squared() > 1e-12).then(|| (q.normalize() * Vec3::Z).normalize())
            });
        }
        StageLighting {
            lights: self.stage_lights.clone(),
            scene,
        }
    }
}

/// Track values at `frame`: a track holds a value a frame (a constant one holds one), so a
/// frame past its end reads its last.
fn vector_at(v: &TrackValues, frame: usize) -> Option<Vec4> {
    match v {
        TrackValues::Vector4(v) => v
            .get(frame.min(v.len().saturating_sub(1)))
            .map(|v| Vec4::new(v.x, v.y, v.z, v.w)),
        _ => None,
    }
}

fn bool_at(v: &TrackValues, frame: usize) -> Option<bool> {
    match v {
        TrackValues::Boolean(v) => v.get(frame.min(v.len().saturating_sub(1))).copied(),
        _ => None,
    }
}

fn float_at(v: &TrackValues, frame: usize) -> Option<f32> {
    match v {
        TrackValues::Float(v) => v.get(frame.min(v.len().saturating_sub(1))).copied(),
        _ => None,
    }
}

/// A light node at `frame`: colour = CustomVector0.rgb × CustomFloat0, direction = rotation
/// applied to +Z.
fn light_of(tracks: &[ssbh_data::anim_data::TrackData], frame: usize) -> Light {
    let mut light = Light::default();
    for t in tracks {
        match t.name.as_str() {
            "Transform" => {
                if let TrackValues::Transform(v) = &t.values {
                    if let Some(tr) = v.get(frame.min(v.len().saturating_sub(1))) {
                        let r = tr.rotation;
                        let q = Quat::from_xyzw(r.x, r.y, r.z, r.w);
                        if q.length_squared() > 1e-12 {
                            light.direction = (q.normalize() * Vec3::Z).normalize();
                        }
                    }
                }
            }
            "CustomVector0" => {
                if let Some(c) = vector_at(&t.values, frame) {
                    light.color = c.truncate();
                }
            }
            "CustomFloat0" => {
                if let Some(f) = float_at(&t.values, frame) {
                    light.intensity = f;
                }
            }
            _ => {}
        }
    }
    light
}

/// The lights of a `light00.nuanmb` at `frame`.
pub fn read_lights(path: &Path, frame: usize, out: &mut StageRender) -> Result<()> {
    let bytes = crate::limits::ANIMATION.read(path)?;
    lights_from_bytes(path, &bytes, frame, out)
}

/// [`read_lights`] of the file's bytes (`path` names it in messages).
pub fn lights_from_bytes(
    path: &Path,
    bytes: &[u8],
    frame: usize,
    out: &mut StageRender,
) -> Result<()> {
    let anim = crate::ssbh_error::read_anim(bytes)
        .map_err(|e| LoadError::invalid(path, format!("cannot read: {e}")))?;
    let last = anim.final_frame_index.max(0.0) as usize;
    if frame > last {
        out.warnings.push(format!(
            "{}: frame {frame} is past the light animation's last frame {last}; frame {last} is used",
            path.display()
        ));
    }
    lights_at(&anim, frame.min(last), out);
    if out.chr_light.is_none() && out.stage_lights.is_empty() {
        return Err(LoadError::invalid(
            path,
            "has no LightChr or LightStg0.. node: not a stage's light animation",
        )
        .into());
    }
    Ok(())
}

/// The lights of a parsed `light00.nuanmb` at frame 0.
pub fn lights_from(anim: &AnimData, out: &mut StageRender) {
    lights_at(anim, 0, out);
}

/// The lights of a parsed `light00.nuanmb` (LightChr, LightStg*, scene attributes) at `frame`.
pub fn lights_at(anim: &AnimData, frame: usize, out: &mut StageRender) {
    for node in anim.groups.iter().flat_map(|g| &g.nodes) {
        if node.name == "LightChr" {
            out.chr_light = Some(light_of(&node.tracks, frame));
        } else if node.name.starts_with("LightStg") {
            out.stage_lights
                .push((node.name.clone(), light_of(&node.tracks, frame)));
        } else if node.name == "sceneAttributesForShaderFX" {
            for t in &node.tracks {
                if let Some(v) = vector_at(&t.values, frame) {
                    out.scene_vectors.insert(t.name.clone(), v);
                } else if let Some(f) = float_at(&t.values, frame) {
                    out.scene_floats.insert(t.name.clone(), f);
                } else if let Some(b) = bool_at(&t.values, frame) {
                    out.scene_bools.insert(t.name.clone(), b);
                }
            }
        }
    }
}

/// A `color_grading_lut.nutexb` as the renderer's 16³ RGBA8 unorm LUT.
pub fn lut_from_nutexb(path: &Path) -> Result<TextureData> {
    let mut t = nutexb::read(path)?;
    if t.format.is_compressed() || t.format == TextureFormat::R8Unorm {
        t = t.decode().map_err(LoadError::texture(path))?;
    }
    if t.dimension != TextureDimension::D3
        || t.width != crate::load::lut::SIZE
        || t.height != crate::load::lut::SIZE
        || t.depth_or_layers != crate::load::lut::SIZE
    {
        return Err(LoadError::texture(path)(TextureError::LutSize {
            width: t.width,
            height: t.height,
            depth: t.depth_or_layers,
            dimension: t.dimension,
        })
        .into());
    }
    // The LUT holds data, not colour: read it as stored whatever the format's sRGB flag says.
    let len = t.format.mip_bytes(t.width, t.height, t.depth_or_layers);
    t.data.truncate(len);
    t.mip_count = 1;
    t.format = match t.format {
        TextureFormat::Rgba8Srgb => TextureFormat::Rgba8Unorm,
        TextureFormat::Bgra8Unorm | TextureFormat::Bgra8Srgb => {
            for px in t.data.chunks_exact_mut(4) {
                px.swap(0, 2);
            }
            TextureFormat::Rgba8Unorm
        }
        f => f,
    };
    Ok(t)
}

fn first_existing(candidates: &[PathBuf]) -> Option<&PathBuf> {
    candidates.iter().find(|p| p.is_file())
}

/// Reads a stage render folder with its lights at frame 0 ([`read_at`]).
pub fn read(dir: &Path) -> Result<StageRender> {
    read_at(dir, 0)
}

/// Reads a stage render folder, its lights at `frame` of the light animation. Fails only when
/// `dir` is not a directory; broken files are listed in `errors`.
pub fn read_at(dir: &Path, frame: usize) -> Result<StageRender> {
    if !dir.is_dir() {
        return Err(LoadError::NotStageFolder {
            path: dir.to_path_buf(),
        }
        .into());
    }
    let mut out = StageRender::default();
    let lights = [
        dir.join("light").join("light00.nuanmb"),
        dir.join("light").join("light_00.nuanmb"),
    ];
    if let Some(p) = first_existing(&lights) {
        if let Err(e) = read_lights(p, frame, &mut out) {
            out.errors.push(e);
        }
    }
    let cube = dir.join("reflection_cubemap.nutexb");
    if cube.is_file() {
        match nutexb::read(&cube) {
            Ok(t) if t.dimension == TextureDimension::Cube && t.width != t.height => {
                out.errors.push(
                    LoadError::texture(&cube)(TextureError::CubeNotSquare {
                        width: t.width,
                        height: t.height,
                    })
                    .into(),
                )
            }
            Ok(t) if t.dimension == TextureDimension::Cube => out.reflection_cube = Some(t),
            Ok(t) => out.errors.push(
                LoadError::texture(&cube)(TextureError::NotACube {
                    dimension: t.dimension,
                    layers: t.depth_or_layers,
                })
                .into(),
            ),
            Err(e) => out.errors.push(e),
        }
    }
    let luts = [
        dir.join("color_grading_lut.nutexb"),
        dir.join("..").join("lut").join("color_grading_lut.nutexb"),
    ];
    if let Some(p) = first_existing(&luts) {
        match lut_from_nutexb(p) {
            Ok(t) => out.lut = Some(t),
            Err(e) => out.errors.push(e),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scene_parameters_that_reach_shading() {
        let mut s = StageRender::default();
        assert_eq!(s.lighting().scene, SceneAttributes::default());
        s.scene_vectors
            .insert("CustomVector8".into(), Vec4::new(0.5, 0.6, 0.7, 0.8));
        s.scene_vectors
            .insert("CustomVector5".into(), Vec4::new(2.0, 1.0, 0.5, 1.0));
        s.scene_vectors
            .insert("CustomVector15".into(), Vec4::new(0.5, 0.5, 2.0, 1.0));
        let q = Quat::from_rotation_x(0.4);
        s.scene_vectors
            .insert("CustomVector16".into(), Vec4::from_array(q.to_array()));
        // CustomBoolean1 true (or absent): the shadow comes from LightStg0, not CustomVector16.
        s.scene_bools.insert("CustomBoolean1".into(), true);
        let l = s.lighting();
        assert_eq!(l.scene.fresnel_color, Vec4::new(0.5, 0.6, 0.7, 0.8));
        assert_eq!(l.scene.ibl_gain, Vec3::new(1.0, 0.5, 1.0));
        assert_eq!(l.scene.shadow_direction, None);
        s.scene_bools.insert("CustomBoolean1".into(), false);
        let d = s.lighting().scene.shadow_direction.unwrap_or_default();
        assert!((d - q * Vec3::Z).length() < 1e-5, "{d}");
    }
}
