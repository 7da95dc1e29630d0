//! A `.nuanmb` as typed tracks, read through ssbh_data's `AnimData` (no parser of our own).
//!
//! Reading validates once (no empty tracks, no NaN, value types that fit their group), so sampling
//! afterwards cannot fail. Tracks this viewer does not use (camera groups, pattern indices,
//! parameters it does not know) are kept in [`Animation::ignored`] so `check` and the CLI can say
//! what was skipped instead of dropping it silently.
//!
//! The game's transform rules, as ssbh_data 0.19 exposes them per track:
//! - `compensate_scale`: the bone undoes its immediate parent's scale (not the accumulated one),
//!   as Maya's segment scale compensation does ([`crate::anim::pose`] applies it).
//! - `override_translation/rotation/scale`: that component comes from the skeleton's rest pose
//!   instead of the track (used when one fighter's animation drives another's skeleton).
//! - `override_compensate_scale`: turns scale compensation off for the whole track
//!   (ssbh_lib documents it so, with a note that it may mean scale inheritance instead).
//!
//! ssbh_data 0.19 exposes no inherit-scale or inherit-rotation flag (older ssbh_wgpu code carried
//! an `inherit_scale` per bone; the current API has none), so every bone inherits its parent's
//! full transform.
use std::path::Path;

use crate::scene::params::TextureSlot;
use glam::{Quat, Vec3, Vec4};
use ssbh_data::anim_data::{
    AnimData, GroupType, TrackData, TrackValues, TransformFlags, UvTransform,
};

use super::error::AnimError;
use super::sample::{self, clamp_frame, FrameTime, Lerp};

/// A bone's local transform, decomposed as nuanmb stores it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoneTransform {
    pub translation: Vec3,
    pub rotation: Quat,
    pub scale: Vec3,
}

/// The transform keys of one bone.
#[derive(Debug, Clone)]
pub struct TransformTrack {
    bone: String,
    keys: Vec<BoneTransform>,
    compensate_scale: bool,
    flags: TransformFlags,
}

impl TransformTrack {
    pub fn bone(&self) -> &str {
        &self.bone
    }
    pub fn keys(&self) -> &[BoneTransform] {
        &self.keys
    }
    pub fn flags(&self) -> TransformFlags {
        self.flags
    }
    /// Whether the bone undoes its parent's scale, after the track's override flag.
    pub fn compensate_scale(&self) -> bool {
        self.compensate_scale && !self.flags.override_compensate_scale
    }
    /// A one-key track holds its pose for the whole animation.
    pub fn is_constant(&self) -> bool {
        self.keys.len() == 1
    }
    /// The transform at `frame` (already clamped by the caller, or held at the last key).
    pub fn sample(&self, frame: f32) -> BoneTransform {
        let (lo, hi, w) = sample::neighbours(frame, self.keys.len());
        match (self.keys.get(lo), self.keys.get(hi)) {
            (Some(a), Some(b)) => BoneTransform {
                translation: a.translation.lerp(b.translation, w),
                rotation: sample::nlerp(a.rotation, b.rotation, w),
                scale: a.scale.lerp(b.scale, w),
            },
            // Unreachable: reading refuses empty tracks.
            _ => BoneTransform {
                translation: Vec3::ZERO,
                rotation: Quat::IDENTITY,
                scale: Vec3::ONE,
            },
        }
    }
}

/// Shows or hides the mesh objects a name selects (see [`crate::anim::visibility`]).
#[derive(Debug, Clone)]
pub struct VisibilityTrack {
    name: String,
    keys: Vec<bool>,
}

impl VisibilityTrack {
    /// The node's name: the part of a mesh object's name before `_VIS_`.
    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn keys(&self) -> &[bool] {
        &self.keys
    }
    pub fn sample(&self, frame: f32) -> bool {
        sample::step(&self.keys, frame).unwrap_or(true)
    }
}

/// The material parameter a material track animates.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MaterialParam {
    CustomVector(u32),
    CustomFloat(u32),
    CustomBoolean(u32),
    /// A UV transform track, by its track name (the texture or parameter it moves).
    UvTransform(String),
}

/// The parameter's name as the material and its track spell it (`CustomVector3`), or the UV
/// transform track's name.
impl std::fmt::Display for MaterialParam {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MaterialParam::CustomVector(i) => write!(f, "CustomVector{i}"),
            MaterialParam::CustomFloat(i) => write!(f, "CustomFloat{i}"),
            MaterialParam::CustomBoolean(i) => write!(f, "CustomBoolean{i}"),
            MaterialParam::UvTransform(n) => f.write_str(n),
        }
    }
}

/// The key frames of a material track; the variant always fits the [`MaterialParam`].
#[derive(Debug, Clone, PartialEq)]
pub enum MaterialKeys {
    Vector(Vec<Vec4>),
    Float(Vec<f32>),
    Boolean(Vec<bool>),
    UvTransform(Vec<UvTransform>),
}

/// One sampled material value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MaterialValue {
    Vector(Vec4),
    Float(f32),
    Boolean(bool),
    UvTransform(UvTransform),
}

impl Lerp for UvTransform {
    fn lerp(a: UvTransform, b: UvTransform, t: f32) -> UvTransform {
        let l = |x: f32, y: f32| f32::lerp(x, y, t);
        UvTransform {
            scale_u: l(a.scale_u, b.scale_u),
            scale_v: l(a.scale_v, b.scale_v),
            rotation: l(a.rotation, b.rotation),
            translate_u: l(a.translate_u, b.translate_u),
            translate_v: l(a.translate_v, b.translate_v),
        }
    }
}

/// One animated parameter of one material (by the material's label in the numatb).
#[derive(Debug, Clone)]
pub struct MaterialTrack {
    material: String,
    param: MaterialParam,
    keys: MaterialKeys,
}

impl MaterialTrack {
    pub fn material(&self) -> &str {
        &self.material
    }
    pub fn param(&self) -> &MaterialParam {
        &self.param
    }
    pub fn keys(&self) -> &MaterialKeys {
        &self.keys
    }
    pub fn sample(&self, frame: f32) -> MaterialValue {
        match &self.keys {
            MaterialKeys::Vector(k) => {
                MaterialValue::Vector(sample::linear(k, frame).unwrap_or(Vec4::ZERO))
            }
            MaterialKeys::Float(k) => MaterialValue::Float(sample::linear(k, frame).unwrap_or(0.0)),
            MaterialKeys::Boolean(k) => {
                MaterialValue::Boolean(sample::step(k, frame).unwrap_or(false))
            }
            MaterialKeys::UvTransform(k) => {
                MaterialValue::UvTransform(sample::linear(k, frame).unwrap_or_default())
            }
        }
    }
}

/// A track the reader skipped, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IgnoredTrack {
    pub group: &'static str,
    pub node: String,
    pub track: String,
    pub reason: &'static str,
}

/// The most frames "the whole animation" may mean (`render --gif/--apng` without `--frames`;
/// `check --anim` warns beyond it): 10,000 frames is 2.8 minutes at the game's 60 fps, longer
/// than any motion the game plays. A longer range must be asked for with `--frames`.
pub const MAX_WHOLE_FRAMES: usize = 10_000;

/// A nuanmb's tracks, validated.
#[derive(Debug, Clone)]
pub struct Animation {
    /// The index of the last frame (`frame count − 1`); frames are sampled in `[0, final_frame]`.
    pub final_frame: f32,
    pub transforms: Vec<TransformTrack>,
    pub visibility: Vec<VisibilityTrack>,
    pub materials: Vec<MaterialTrack>,
    pub ignored: Vec<IgnoredTrack>,
}

impl Animation {
    /// Reads a `.nuanmb` file.
    pub fn from_file(path: &Path) -> Result<Animation, AnimError> {
        let bytes = crate::limits::ANIMATION.read(path)?;
        let data = crate::ssbh_error::read_anim(&bytes).map_err(|reason| AnimError::Read {
            path: path.to_path_buf(),
            reason,
        })?;
        Animation::from_data(&data).map_err(|e| AnimError::InFile {
            path: path.to_path_buf(),
            source: Box::new(e),
        })
    }

    /// Whether playing the whole animation means more than [`MAX_WHOLE_FRAMES`] frames (a
    /// final frame index of 1e9 is a damaged or hand-edited file, not a motion).
    pub fn is_absurdly_long(&self) -> bool {
        self.frame_count() > MAX_WHOLE_FRAMES as f32
    }

    /// Converts and validates ssbh_data's animation.
    pub fn from_data(data: &AnimData) -> Result<Animation, AnimError> {
        let final_frame = data.final_frame_index;
        if !final_frame.is_finite() || final_frame < 0.0 {
            return Err(AnimError::BadFinalFrame(final_frame));
        }
        let mut anim = Animation {
            final_frame,
            transforms: Vec::new(),
            visibility: Vec::new(),
            materials: Vec::new(),
            ignored: Vec::new(),
        };
        for group in &data.groups {
            let gname = group_name(group.group_type);
            for node in &group.nodes {
                for track in &node.tracks {
                    let ctx = Ctx {
                        group: gname,
                        node: &node.name,
                        track,
                    };
                    if track.values.is_empty() {
                        return Err(ctx.err_empty());
                    }
                    match group.group_type {
                        GroupType::Transform => anim.add_transform(&ctx)?,
                        GroupType::Visibility => anim.add_visibility(&ctx)?,
                        GroupType::Material => anim.add_material(&ctx)?,
                        GroupType::Camera => anim.ignore(&ctx, "camera animation is not used"),
                    }
                }
            }
        }
        Ok(anim)
    }

    /// The number of frames (`final_frame + 1`).
    pub fn frame_count(&self) -> f32 {
        self.final_frame + 1.0
    }

    /// Clamps a requested frame to the animation (the flag lets the CLI warn).
    pub fn clamp(&self, frame: f32) -> FrameTime {
        clamp_frame(frame, self.final_frame)
    }

    pub fn transform_track(&self, bone: &str) -> Option<&TransformTrack> {
        self.transforms.iter().find(|t| t.bone == bone)
    }

    /// Every material value at `frame`, for the parameter writes of the renderer and viewer.
    pub fn material_values(
        &self,
        frame: f32,
    ) -> impl Iterator<Item = (&str, &MaterialParam, MaterialValue)> + '_ {
        let f = self.clamp(frame).frame;
        self.materials
            .iter()
            .map(move |t| (t.material.as_str(), &t.param, t.sample(f)))
    }

    fn ignore(&mut self, ctx: &Ctx, reason: &'static str) {
        self.ignored.push(IgnoredTrack {
            group: ctx.group,
            node: ctx.node.to_string(),
            track: ctx.track.name.clone(),
            reason,
        });
    }

    fn add_transform(&mut self, ctx: &Ctx) -> Result<(), AnimError> {
        let TrackValues::Transform(values) = &ctx.track.values else {
            return Err(ctx.wrong_type("transform"));
        };
        if self.transforms.iter().any(|t| t.bone == ctx.node) {
            self.ignore(
                ctx,
                "a second transform track for the same bone (the first one is used)",
            );
            return Ok(());
        }
        let mut keys = Vec::with_capacity(values.len());
        for (frame, v) in values.iter().enumerate() {
            let t = BoneTransform {
                translation: Vec3::from(v.translation.to_array()),
                rotation: Quat::from_array(v.rotation.to_array()),
                scale: Vec3::from(v.scale.to_array()),
            };
            let finite = t.translation.is_finite() && t.rotation.is_finite() && t.scale.is_finite();
            if !finite {
                return Err(ctx.non_finite(frame));
            }
            keys.push(t);
        }
        self.transforms.push(TransformTrack {
            bone: ctx.node.to_string(),
            keys,
            compensate_scale: ctx.track.compensate_scale,
            flags: ctx.track.transform_flags,
        });
        Ok(())
    }

    fn add_visibility(&mut self, ctx: &Ctx) -> Result<(), AnimError> {
        let TrackValues::Boolean(values) = &ctx.track.values else {
            return Err(ctx.wrong_type("boolean"));
        };
        self.visibility.push(VisibilityTrack {
            name: ctx.node.to_string(),
            keys: values.clone(),
        });
        Ok(())
    }

    fn add_material(&mut self, ctx: &Ctx) -> Result<(), AnimError> {
        let name = ctx.track.name.as_str();
        let (param, keys) = match (&ctx.track.values, parse_param(name)) {
            (TrackValues::UvTransform(v), _) => {
                if v.iter().any(|u| !uv_finite(u)) {
                    return Err(ctx.non_finite(first_bad(v, uv_finite)));
                }
                (
                    MaterialParam::UvTransform(name.to_string()),
                    MaterialKeys::UvTransform(v.clone()),
                )
            }
            (TrackValues::Vector4(v), Some(p @ MaterialParam::CustomVector(_))) => {
                let k: Vec<Vec4> = v.iter().map(|x| Vec4::from(x.to_array())).collect();
                if let Some(i) = k.iter().position(|x| !x.is_finite()) {
                    return Err(ctx.non_finite(i));
                }
                (p, MaterialKeys::Vector(k))
            }
            (TrackValues::Float(v), Some(p @ MaterialParam::CustomFloat(_))) => {
                if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                    return Err(ctx.non_finite(i));
                }
                (p, MaterialKeys::Float(v.clone()))
            }
            (TrackValues::Boolean(v), Some(p @ MaterialParam::CustomBoolean(_))) => {
                (p, MaterialKeys::Boolean(v.clone()))
            }
            (_, Some(p)) => {
                let expected = match p {
                    MaterialParam::CustomVector(_) => "vector4",
                    MaterialParam::CustomFloat(_) => "float",
                    _ => "boolean",
                };
                return Err(ctx.wrong_type(expected));
            }
            (TrackValues::PatternIndex(_), None) => {
                self.ignore(ctx, "texture pattern animation is not supported");
                return Ok(());
            }
            (_, None) => {
                self.ignore(
                    ctx,
                    "not a CustomVector0-63, CustomFloat0-19 or CustomBoolean0-19 parameter",
                );
                return Ok(());
            }
        };
        self.materials.push(MaterialTrack {
            material: ctx.node.to_string(),
            param,
            keys,
        });
        Ok(())
    }
}

fn uv_finite(u: &UvTransform) -> bool {
    [
        u.scale_u,
        u.scale_v,
        u.rotation,
        u.translate_u,
        u.translate_v,
    ]
    .iter()
    .all(|x| x.is_finite())
}

fn first_bad<T>(v: &[T], ok: fn(&T) -> bool) -> usize {
    v.iter().position(|x| !ok(x)).unwrap_or(0)
}

/// `CustomVector31` → `CustomVector(31)`, within the ranges the numatb has (0–63, 0–19, 0–19).
pub fn parse_param(name: &str) -> Option<MaterialParam> {
    let num = |prefix: &str, max: u32| -> Option<u32> {
        let n: u32 = name.strip_prefix(prefix)?.parse().ok()?;
        (n <= max).then_some(n)
    };
    num("CustomVector", 63)
        .map(MaterialParam::CustomVector)
        .or_else(|| num("CustomFloat", 19).map(MaterialParam::CustomFloat))
        .or_else(|| num("CustomBoolean", 19).map(MaterialParam::CustomBoolean))
}

/// The CustomVector a UV transform track moves, from its name, or `None` when the name is not
/// understood.
///
/// Game files name these tracks after a texture slot: `nfTexture0[0]`, `nfTexture1[0]` (Mario's
/// eyes), or `DiffuseUVTransform` (taken as Texture0). No renderer we know applies them; this
/// tool maps slot N onto the UV transform of the UV set Texture N samples
/// ([`TextureSlot::uv_transform`]: CV6, CV31 or CV32), the transform the game's programs read,
/// as (scale_u, scale_v, translate_u, translate_v). The value's rotation has no place there and
/// is reported when non-zero.
pub fn uv_transform_vector(track_name: &str) -> Option<u32> {
    let slot = if track_name == "DiffuseUVTransform" {
        0
    } else {
        let rest = track_name.strip_prefix("nf").unwrap_or(track_name);
        let digits = rest.strip_prefix("Texture")?;
        let end = digits
            .find(|c: char| !c.is_ascii_digit())
            .unwrap_or(digits.len());
        let tail = &digits[end..];
        // `[0]` or nothing; `.PatternIndex` tracks are a different kind.
        if !(tail.is_empty() || tail.starts_with('[') && tail.ends_with(']')) {
            return None;
        }
        digits[..end].parse().ok()?
    };
    TextureSlot::from_index(slot)?
        .uv_transform()
        .map(|i| i as u32)
}

/// A UV transform value as the CustomVector [`uv_transform_vector`] names.
pub fn uv_transform_as_vector(u: &UvTransform) -> Vec4 {
    Vec4::new(u.scale_u, u.scale_v, u.translate_u, u.translate_v)
}

fn group_name(g: GroupType) -> &'static str {
    match g {
        GroupType::Transform => "Transform",
        GroupType::Visibility => "Visibility",
        GroupType::Material => "Material",
        GroupType::Camera => "Camera",
    }
}

fn type_name(v: &TrackValues) -> &'static str {
    match v {
        TrackValues::Transform(_) => "transform",
        TrackValues::UvTransform(_) => "UV transform",
        TrackValues::Float(_) => "float",
        TrackValues::PatternIndex(_) => "pattern index",
        TrackValues::Boolean(_) => "boolean",
        TrackValues::Vector4(_) => "vector4",
    }
}

/// Where a track sits, for error messages.
struct Ctx<'a> {
    group: &'static str,
    node: &'a str,
    track: &'a TrackData,
}

impl Ctx<'_> {
    fn err_empty(&self) -> AnimError {
        AnimError::EmptyTrack {
            group: self.group,
            node: self.node.to_string(),
            track: self.track.name.clone(),
        }
    }
    fn wrong_type(&self, expected: &'static str) -> AnimError {
        AnimError::WrongValueType {
            group: self.group,
            node: self.node.to_string(),
            track: self.track.name.clone(),
            found: type_name(&self.track.values),
            expected,
        }
    }
    fn non_finite(&self, frame: usize) -> AnimError {
        AnimError::NonFinite {
            group: self.group,
            node: self.node.to_string(),
            track: self.track.name.clone(),
            frame,
        }
    }
}
