//! Sampling key frames at a fractional frame.
//!
//! A nuanmb stores one value per frame (ssbh_data decompresses them), so sampling is finding the
//! two neighbouring frames and blending. Fractional frames happen when the render rate differs
//! from the animation rate (the game interpolates at 1/4 speed, `--frame 12.5`, slow playback).
//!
//! - Vectors, translation, scale, floats, UV transforms: linear interpolation.
//! - Rotations: normalised lerp along the shorter arc (not slerp). Neighbouring keys are one game
//!   frame apart, so their angle is small and nlerp differs from slerp by far less than the
//!   compression error of the file, while costing no trigonometry; it is also what ssbh_wgpu
//!   does, so the two viewers agree.
//! - Booleans (visibility, CustomBoolean): the previous key frame, never blended.
//! - A track shorter than the animation holds its last key; a one-key track is constant.
use glam::{Quat, Vec3, Vec4};

/// A frame after clamping to `[0, final_frame]`; `clamped` tells the caller (the CLI warns).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameTime {
    pub frame: f32,
    pub clamped: bool,
}

/// Clamps `frame` to `[0, final_frame]`. A NaN frame becomes 0 and counts as clamped.
pub fn clamp_frame(frame: f32, final_frame: f32) -> FrameTime {
    if frame.is_nan() {
        return FrameTime {
            frame: 0.0,
            clamped: true,
        };
    }
    let c = frame.clamp(0.0, final_frame.max(0.0));
    FrameTime {
        frame: c,
        clamped: c != frame,
    }
}

/// The two key frames around `frame` and the blend factor between them, for `len ≥ 1` keys.
pub(super) fn neighbours(frame: f32, len: usize) -> (usize, usize, f32) {
    let last = len.saturating_sub(1);
    let f = frame.max(0.0);
    let lo = (f.floor() as usize).min(last);
    let hi = (lo + 1).min(last);
    let t = if lo == last { 0.0 } else { f - f.floor() };
    (lo, hi, t)
}

/// Values that blend linearly between key frames.
pub trait Lerp: Copy {
    fn lerp(a: Self, b: Self, t: f32) -> Self;
}

impl Lerp for f32 {
    fn lerp(a: f32, b: f32, t: f32) -> f32 {
        a + (b - a) * t
    }
}

impl Lerp for Vec3 {
    fn lerp(a: Vec3, b: Vec3, t: f32) -> Vec3 {
        a.lerp(b, t)
    }
}

impl Lerp for Vec4 {
    fn lerp(a: Vec4, b: Vec4, t: f32) -> Vec4 {
        a.lerp(b, t)
    }
}

/// Normalised lerp on the shorter arc (q and −q are the same rotation). A degenerate blend
/// (opposite keys, a zero quaternion in the file) falls back to the earlier key.
pub fn nlerp(a: Quat, b: Quat, t: f32) -> Quat {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    let v = Vec4::from(a).lerp(Vec4::from(b), t);
    match v.try_normalize() {
        Some(n) => Quat::from_vec4(n),
        None => a,
    }
}

/// Linear sample of `keys` at `frame`; `None` only for an empty slice.
pub fn linear<T: Lerp>(keys: &[T], frame: f32) -> Option<T> {
    let (lo, hi, t) = neighbours(frame, keys.len());
    Some(T::lerp(*keys.get(lo)?, *keys.get(hi)?, t))
}

/// The key at or before `frame` (step interpolation); `None` only for an empty slice.
pub fn step<T: Copy>(keys: &[T], frame: f32) -> Option<T> {
    let (lo, _, _) = neighbours(frame, keys.len());
    keys.get(lo).copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamps_and_reports_it() {
        assert_eq!(
            clamp_frame(-2.0, 10.0),
            FrameTime {
                frame: 0.0,
                clamped: true
            }
        );
        assert_eq!(
            clamp_frame(12.5, 10.0),
            FrameTime {
                frame: 10.0,
                clamped: true
            }
        );
        assert_eq!(
            clamp_frame(3.25, 10.0),
            FrameTime {
                frame: 3.25,
                clamped: false
            }
        );
        assert!(clamp_frame(f32::NAN, 10.0).clamped);
    }

    #[test]
    fn linear_and_step_between_keys() {
        let keys = [0.0f32, 10.0, 30.0];
        assert_eq!(linear(&keys, 0.5), Some(5.0));
        assert_eq!(linear(&keys, 1.25), Some(15.0));
        // Past the last key the track holds its value.
        assert_eq!(linear(&keys, 7.0), Some(30.0));
        assert_eq!(step(&[false, true, false], 1.9), Some(true));
        assert_eq!(step(&[false, true, false], 0.99), Some(false));
        assert_eq!(linear::<f32>(&[], 1.0), None);
        // A one-key track is constant.
        assert_eq!(linear(&[4.0f32], 3.5), Some(4.0));
    }

    #[test]
    fn nlerp_takes_the_short_way_and_stays_unit() {
        let a = Quat::from_rotation_z(0.0);
        let b = -Quat::from_rotation_z(std::f32::consts::FRAC_PI_2);
        let q = nlerp(a, b, 0.5);
        let expected = Quat::from_rotation_z(std::f32::consts::FRAC_PI_4);
        assert!((q.length() - 1.0).abs() < 1e-6);
        assert!(q.dot(expected).abs() > 1.0 - 1e-6, "{q:?}");
    }
}
