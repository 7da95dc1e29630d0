//! An orbit camera: yaw/pitch/distance around a target, +Y up.
use glam::{Mat4, Vec3};

/// The vertical field of view (degrees) `render` and the viewer start with.
pub const DEFAULT_FOV: f32 = 30.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// Vertical field of view in degrees.
    Perspective { fov_y_degrees: f32 },
    /// Half the visible height in world units.
    Orthographic { half_height: f32 },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub target: Vec3,
    /// Degrees. Yaw 0, pitch 0 puts the camera on +Z looking toward -Z; yaw 180 on -Z.
    pub yaw_degrees: f32,
    pub pitch_degrees: f32,
    pub distance: f32,
    pub projection: Projection,
    pub near: f32,
    pub far: f32,
}

impl Camera {
    pub fn eye(&self) -> Vec3 {
        let (yaw, pitch) = (
            self.yaw_degrees.to_radians(),
            self.pitch_degrees.to_radians(),
        );
        self.target
            + self.distance
                * Vec3::new(
                    yaw.sin() * pitch.cos(),
                    pitch.sin(),
                    yaw.cos() * pitch.cos(),
                )
    }

    pub fn view(&self) -> Mat4 {
        let eye = self.eye();
        let forward = (self.target - eye).normalize_or_zero();
        // Looking straight up or down: pick a stable up vector.
        let up = if forward.cross(Vec3::Y).length_squared() < 1e-8 {
            Vec3::Z
        } else {
            Vec3::Y
        };
        Mat4::look_at_rh(eye, self.target, up)
    }

    pub fn projection_matrix(&self, aspect: f32) -> Mat4 {
        match self.projection {
            Projection::Perspective { fov_y_degrees } => {
                Mat4::perspective_rh(fov_y_degrees.to_radians(), aspect, self.near, self.far)
            }
            Projection::Orthographic { half_height } => {
                let hw = half_height * aspect;
                Mat4::orthographic_rh(-hw, hw, -half_height, half_height, self.near, self.far)
            }
        }
    }

    pub fn view_projection(&self, aspect: f32) -> Mat4 {
        self.projection_matrix(aspect) * self.view()
    }

    /// A camera that frames a bounding sphere at the given angles.
    pub fn framing(
        center: Vec3,
        radius: f32,
        yaw: f32,
        pitch: f32,
        fov_y_degrees: f32,
        ortho: bool,
    ) -> Self {
        let radius = radius.max(1e-3);
        let half = (fov_y_degrees.to_radians() * 0.5).max(1e-3);
        let distance = radius / half.sin() * 1.05;
        let projection = if ortho {
            Projection::Orthographic {
                half_height: radius * 1.05,
            }
        } else {
            Projection::Perspective { fov_y_degrees }
        };
        Camera {
            target: center,
            yaw_degrees: yaw,
            pitch_degrees: pitch,
            distance,
            projection,
            near: (distance - radius * 2.0).max(distance * 0.01),
            far: distance + radius * 4.0,
        }
    }

    /// Near/far planes that enclose a bounding sphere from the current eye.
    pub fn fit_clip_planes(&mut self, center: Vec3, radius: f32) {
        let d = (self.eye() - center).length();
        self.near = (d - radius * 1.5).max(d.max(radius) * 0.005).max(1e-3);
        self.far = d + radius * 1.5 + 1.0;
    }
}
