//! Viewport camera control: orbit around the model bounds (not the origin), pan, zoom, frame
//! all, view presets, orthographic toggle and field of view. Produces a `scene::Camera`.
use crate::scene::{Camera, Projection};
use glam::Vec3;

#[derive(Debug, Clone, PartialEq)]
pub struct OrbitCamera {
    pub target: Vec3,
    pub yaw: f32,
    pub pitch: f32,
    pub distance: f32,
    pub fov: f32,
    pub ortho: bool,
    /// The bounds the camera frames (centre, radius).
    pub center: Vec3,
    pub radius: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        let mut c = OrbitCamera {
            target: Vec3::ZERO,
            yaw: 0.0,
            pitch: 0.0,
            distance: 5.0,
            fov: crate::scene::camera::DEFAULT_FOV,
            ortho: false,
            center: Vec3::ZERO,
            radius: 1.0,
        };
        c.frame_all();
        c
    }
}

/// Named views (keys 1, 3 and Ctrl+1 as in Blender; buttons in the View menu).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewPreset {
    Front,
    Side,
    Back,
}

/// The share of the view's height the framed bounding sphere takes. The bloom's coarsest
/// level (1/64 of the game's 1080 rows, blurred a few texels wide) spreads a highlight's glow
/// by roughly a tenth of the frame height on each side; 0.8 leaves that room.
pub const FRAMED_SHARE: f32 = 0.8;

impl OrbitCamera {
    /// Frames bounds (lo, hi); `None` keeps a unit sphere at the origin.
    pub fn set_bounds(&mut self, bounds: Option<(Vec3, Vec3)>) {
        let (lo, hi) = bounds.unwrap_or((Vec3::splat(-1.0), Vec3::splat(1.0)));
        self.center = (lo + hi) * 0.5;
        self.radius = ((hi - lo).length() * 0.5).max(1e-3);
        self.frame_all();
    }

    /// F: the orbit target back to the bounds centre at a distance that shows all of it, with
    /// room for its glow around it: the bounding sphere fills [`FRAMED_SHARE`] of the view's
    /// height, so a bloom halo is not cut by the viewport's edge.
    pub fn frame_all(&mut self) {
        self.target = self.center;
        let half = (self.fov.to_radians() * 0.5).max(1e-3);
        self.distance = self.radius / (half.tan() * FRAMED_SHARE).atan().sin();
    }

    pub fn preset(&mut self, p: ViewPreset) {
        self.yaw = match p {
            ViewPreset::Front => 0.0,
            ViewPreset::Side => 90.0,
            ViewPreset::Back => 180.0,
        };
        self.pitch = 0.0;
        self.frame_all();
    }

    /// Orbit by a pointer delta in points.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.yaw = (self.yaw - dx * 0.4).rem_euclid(360.0);
        self.pitch = (self.pitch + dy * 0.4).clamp(-89.0, 89.0);
    }

    /// Pan in the view plane; `dx, dy` in points, `height` of the viewport in points.
    pub fn pan(&mut self, dx: f32, dy: f32, height: f32) {
        let cam = self.camera(1.0);
        let eye = cam.eye();
        let forward = (self.target - eye).normalize_or_zero();
        let right = forward.cross(Vec3::Y).normalize_or_zero();
        let up = right.cross(forward);
        let world_per_point = self.visible_half_height() * 2.0 / height.max(1.0);
        self.target += (-right * dx + up * dy) * world_per_point;
    }

    /// Zoom by scroll steps (positive = closer).
    pub fn zoom(&mut self, steps: f32) {
        self.distance =
            (self.distance * 0.9f32.powf(steps)).clamp(self.radius * 0.01, self.radius * 200.0);
    }

    fn visible_half_height(&self) -> f32 {
        (self.fov.to_radians() * 0.5).tan() * self.distance
    }

    /// The camera for an aspect ratio (width / height), clip planes around the bounds.
    pub fn camera(&self, aspect: f32) -> Camera {
        let mut half_height = self.visible_half_height();
        if aspect < 1.0 {
            half_height /= aspect;
        }
        let mut cam = Camera {
            target: self.target,
            yaw_degrees: self.yaw,
            pitch_degrees: self.pitch,
            distance: self.distance,
            projection: if self.ortho {
                Projection::Orthographic { half_height }
            } else {
                Projection::Perspective {
                    fov_y_degrees: self.fov,
                }
            },
            near: 0.01,
            far: 100.0,
        };
        cam.fit_clip_planes(
            self.center,
            self.radius + (self.center - self.target).length(),
        );
        cam
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_is_around_the_bounds_centre_and_frame_all_resets_pan() {
        let mut c = OrbitCamera::default();
        c.set_bounds(Some((Vec3::new(9.0, 0.0, 0.0), Vec3::new(11.0, 2.0, 2.0))));
        assert_eq!(c.target, Vec3::new(10.0, 1.0, 1.0));
        let d = (c.camera(1.0).eye() - c.target).length();
        c.orbit(100.0, 30.0);
        assert!(((c.camera(1.0).eye() - c.target).length() - d).abs() < 1e-3);
        c.pan(50.0, 0.0, 100.0);
        assert_ne!(c.target, c.center);
        c.frame_all();
        assert_eq!(c.target, c.center);
        c.preset(ViewPreset::Back);
        assert!(c.camera(1.0).eye().z < c.center.z);
    }

    #[test]
    fn framing_leaves_a_tenth_of_the_height_around_the_bounds_for_glows() {
        let mut c = OrbitCamera::default();
        c.set_bounds(Some((Vec3::splat(-1.0), Vec3::splat(1.0))));
        // The sphere's silhouette radius on screen, as a share of the half-height.
        let half = (c.fov.to_radians() * 0.5).tan();
        let angular = (c.radius / c.distance).asin().tan();
        let share = angular / half;
        assert!((share - FRAMED_SHARE).abs() < 1e-4, "{share}");
        assert!(
            1.0 - share >= 0.2 - 1e-4,
            "a tenth of the height on each side"
        );
    }
}
