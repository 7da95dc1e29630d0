//! Animation on the CPU: nuanmb tracks, the posed skeleton, skinning and mesh visibility.
//!
//! Data flows `Animation` (a `.nuanmb` read by ssbh_data) + `Skeleton` (a `.nusktb`) → `Pose`
//! at a frame (local, world and skinning matrices) → `skin` (vertices moved by the pose). The
//! GPU skinning pass uploads the same skinning matrices and influences, and its tests compare
//! against [`skin::skin`]; the CLI and viewer sample frames through [`Animation::clamp`], so a
//! frame outside the animation is clamped and reported rather than extrapolated.
//!
//! [`bounds`] gives a mesh's box in a pose (the shadow light box and the `_sort` order follow
//! the animation with it). [`helper_bones`] applies the `model.nuhlpb` constraints to each
//! animated pose.
pub mod animation;
pub mod bounds;
pub mod error;
pub mod helper_bones;
pub mod pose;
pub mod sample;
pub mod skin;
pub mod visibility;

#[cfg(test)]
mod tests;

pub use animation::{
    Animation, BoneTransform, IgnoredTrack, MaterialKeys, MaterialParam, MaterialTrack,
    MaterialValue, TransformTrack, VisibilityTrack, MAX_WHOLE_FRAMES,
};
pub use error::AnimError;
pub use pose::{Pose, Skeleton};
pub use sample::FrameTime;
pub use skin::{bind, skin, Binding, MeshBinding, SkinVertices, VertexInfluences, MAX_INFLUENCES};
pub use visibility::{default_visible, visibility_key, visible_at};
