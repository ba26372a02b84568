//! The orbit camera: yaw and pitch around a target at a distance, with a
//! vertical field of view. Degenerate settings are clamped to the nearest
//! usable ones here, once, so no shader ever sees a NaN matrix.

use glam::{Mat4, Vec3};
use serde::{Deserialize, Serialize};

/// An orbit camera. Angles in degrees; yaw 0 and pitch 0 look along −z from +z.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OrbitCamera {
    /// Rotation around the vertical axis, degrees; positive moves the eye towards +x.
    pub yaw: f32,
    /// Elevation above the horizontal plane, degrees, kept inside ±89.9.
    pub pitch: f32,
    /// Distance from the eye to the target, in model units (models fit the unit sphere).
    pub distance: f32,
    /// Vertical field of view, degrees, kept inside 0.01…179.9.
    pub fov_y: f32,
    /// Near clipping distance.
    pub near: f32,
    /// Far clipping distance.
    pub far: f32,
    /// The point the camera orbits and looks at.
    pub target: [f32; 3],
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self { yaw: 30.0, pitch: 20.0, distance: 3.0, fov_y: 45.0, near: 0.05, far: 100.0, target: [0.0; 3] }
    }
}

impl OrbitCamera {
    const MIN_DISTANCE: f32 = 1e-4;

    /// The eye position in world space.
    pub(crate) fn eye(&self) -> Vec3 {
        let (yaw, pitch) =
            (finite_or(self.yaw, 0.0).to_radians(), finite_or(self.pitch, 0.0).clamp(-89.9, 89.9).to_radians());
        let distance = finite_or(self.distance, 3.0).max(Self::MIN_DISTANCE);
        let direction = Vec3::new(pitch.cos() * yaw.sin(), pitch.sin(), pitch.cos() * yaw.cos());
        Vec3::from(self.target) + distance * direction
    }

    /// The world-to-view matrix (right-handed, y up).
    pub fn view(&self) -> Mat4 {
        Mat4::look_at_rh(self.eye(), Vec3::from(self.target), Vec3::Y)
    }

    /// The view-to-clip matrix for an `aspect` of width over height (depth 0…1).
    pub(crate) fn projection(&self, aspect: f32) -> Mat4 {
        let fov = finite_or(self.fov_y, 45.0).clamp(0.01, 179.9).to_radians();
        let near = finite_or(self.near, 0.05).max(1e-5);
        // near = far would divide by zero: keep the far plane a little beyond.
        let far = finite_or(self.far, 100.0).max(near * 1.001 + 1e-5);
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
        Mat4::perspective_rh(fov, aspect, near, far)
    }
}

fn finite_or(value: f32, fallback: f32) -> f32 {
    if value.is_finite() { value } else { fallback }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degenerate_settings_still_give_finite_matrices() {
        let cases = [
            OrbitCamera { distance: 0.0, ..Default::default() },
            OrbitCamera { fov_y: 0.0, ..Default::default() },
            OrbitCamera { fov_y: 179.0, ..Default::default() },
            OrbitCamera { near: 1.0, far: 1.0, ..Default::default() },
            OrbitCamera { pitch: 90.0, ..Default::default() },
            OrbitCamera { yaw: f32::NAN, ..Default::default() },
        ];
        for camera in cases {
            let matrix = camera.projection(1.5) * camera.view();
            assert!(matrix.is_finite(), "{camera:?} gives {matrix}");
        }
    }

    #[test]
    fn default_eye_is_at_the_distance() {
        let camera = OrbitCamera::default();
        assert!((camera.eye().length() - 3.0).abs() < 1e-5);
    }
}
