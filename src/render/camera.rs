//! The pinhole camera: where the eye is, where it looks, and how wide.

use glam::DVec3;
use thiserror::Error;

/// A pinhole camera. `fov_deg` is the **vertical** field of view (the horizontal one follows
/// from the aspect ratio `width / height`), as in most scene formats.
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    /// Eye position, m.
    pub position: DVec3,
    /// A point the camera looks at, m.
    pub look_at: DVec3,
    /// World direction that is "up" in the image (z for a room); need not be exact.
    pub up: DVec3,
    /// Vertical field of view, degrees, in (0, 180).
    pub fov_deg: f64,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
}

/// Why a camera cannot be used.
#[derive(Debug, Error, PartialEq)]
pub enum CameraError {
    /// `look_at` equals `position`.
    #[error("camera look_at equals its position, so it looks nowhere")]
    NoDirection,
    /// `up` is parallel to the view direction.
    #[error("camera up vector is parallel to the view direction")]
    UpParallel,
    /// The field of view is outside (0, 180) degrees.
    #[error("camera fov_deg = {0} is outside (0, 180)")]
    BadFov(f64),
    /// Zero or huge image.
    #[error(
        "image size {0} x {1}: it must be 1 to {max} pixels per side",
        max = crate::scene::MAX_IMAGE_SIDE_PX
    )]
    BadSize(u32, u32),
    /// A coordinate is NaN or infinite.
    #[error("camera has a non-finite coordinate")]
    NotFinite,
}

/// The camera's orthonormal frame, ready for projection.
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Eye, m.
    pub eye: DVec3,
    /// Unit right, up and forward axes.
    pub right: DVec3,
    /// Unit image-up axis.
    pub up: DVec3,
    /// Unit viewing direction.
    pub forward: DVec3,
    /// tan(fov/2) vertically.
    pub tan_half_v: f64,
    /// tan(fov/2) horizontally.
    pub tan_half_h: f64,
    /// Pixels.
    pub width: u32,
    /// Pixels.
    pub height: u32,
}

impl Camera {
    /// Check the camera and build its frame.
    pub fn view(&self) -> Result<View, CameraError> {
        let all = [self.position, self.look_at, self.up];
        if all.iter().any(|v| !v.is_finite()) || !self.fov_deg.is_finite() {
            return Err(CameraError::NotFinite);
        }
        if !(self.fov_deg > 0.0 && self.fov_deg < 180.0) {
            return Err(CameraError::BadFov(self.fov_deg));
        }
        let max = crate::scene::MAX_IMAGE_SIDE_PX;
        if self.width == 0 || self.height == 0 || self.width > max || self.height > max {
            return Err(CameraError::BadSize(self.width, self.height));
        }
        let d = self.look_at - self.position;
        if d.length() < 1e-12 {
            return Err(CameraError::NoDirection);
        }
        let forward = d.normalize();
        let r = forward.cross(self.up);
        if r.length() < 1e-9 * self.up.length().max(1e-300) || self.up.length() == 0.0 {
            return Err(CameraError::UpParallel);
        }
        let right = r.normalize();
        let up = right.cross(forward);
        let tan_half_v = (self.fov_deg.to_radians() / 2.0).tan();
        let aspect = f64::from(self.width) / f64::from(self.height);
        Ok(View {
            eye: self.position,
            right,
            up,
            forward,
            tan_half_v,
            tan_half_h: tan_half_v * aspect,
            width: self.width,
            height: self.height,
        })
    }
}

impl View {
    /// World point to camera space: (right, up, depth along forward), m.
    pub fn to_camera(&self, p: DVec3) -> DVec3 {
        let d = p - self.eye;
        DVec3::new(d.dot(self.right), d.dot(self.up), d.dot(self.forward))
    }

    /// Camera-space point (depth > 0) to continuous pixel coordinates: x to the right from
    /// the left edge, y down from the top edge; pixel (i, j) has its centre at (i+0.5, j+0.5).
    pub fn to_pixel(&self, c: DVec3) -> (f64, f64) {
        let xn = c.x / (c.z * self.tan_half_h);
        let yn = c.y / (c.z * self.tan_half_v);
        (
            (xn + 1.0) * 0.5 * f64::from(self.width),
            (1.0 - yn) * 0.5 * f64::from(self.height),
        )
    }

    /// World point to pixel coordinates, or `None` behind the eye.
    pub fn project(&self, p: DVec3) -> Option<(f64, f64)> {
        let c = self.to_camera(p);
        (c.z > 0.0).then(|| self.to_pixel(c))
    }

    /// The view as Radiance's `VIEW=` header line reads it (a perspective `-vtv` view with
    /// the full horizontal and vertical angles), so that evalglare and pvalue's ray tools
    /// know where each pixel looks.
    pub fn radiance_view(&self) -> String {
        let v = |d: DVec3| format!("{} {} {}", d.x, d.y, d.z);
        let full_deg = |t: f64| 2.0 * t.atan().to_degrees();
        format!(
            "-vtv -vp {} -vd {} -vu {} -vh {} -vv {} -vo 0 -va 0 -vs 0 -vl 0",
            v(self.eye),
            v(self.forward),
            v(self.up),
            full_deg(self.tan_half_h),
            full_deg(self.tan_half_v)
        )
    }

    /// The unit world direction of the ray through continuous pixel coordinates (x, y).
    pub fn ray_dir(&self, x: f64, y: f64) -> DVec3 {
        let xn = 2.0 * x / f64::from(self.width) - 1.0;
        let yn = 1.0 - 2.0 * y / f64::from(self.height);
        (self.forward + self.right * (xn * self.tan_half_h) + self.up * (yn * self.tan_half_v))
            .normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam() -> Camera {
        Camera {
            position: DVec3::new(0.0, 0.0, 1.0),
            look_at: DVec3::new(0.0, 5.0, 1.0),
            up: DVec3::Z,
            fov_deg: 90.0,
            width: 200,
            height: 100,
        }
    }

    #[test]
    fn projects_and_casts_consistently() {
        let v = cam().view().unwrap();
        assert!((v.right - DVec3::X).length() < 1e-12);
        let p = DVec3::new(0.7, 3.0, 1.4);
        let (x, y) = v.project(p).unwrap();
        let dir = v.ray_dir(x, y);
        let want = (p - v.eye).normalize();
        assert!((dir - want).length() < 1e-12);
        // The look-at point is the image centre.
        let (cx, cy) = v.project(cam().look_at).unwrap();
        assert!((cx - 100.0).abs() < 1e-9 && (cy - 50.0).abs() < 1e-9);
    }

    #[test]
    fn rejects_bad_cameras() {
        let mut c = cam();
        c.up = DVec3::Y;
        assert_eq!(c.view().unwrap_err(), CameraError::UpParallel);
        let mut c = cam();
        c.fov_deg = 180.0;
        assert!(matches!(c.view(), Err(CameraError::BadFov(_))));
        let mut c = cam();
        c.look_at = c.position;
        assert_eq!(c.view().unwrap_err(), CameraError::NoDirection);
    }
}
