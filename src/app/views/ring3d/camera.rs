//! The orbit camera of the 3D ring view and the small matrix algebra it
//! needs (column-major 4×4, right-handed, z up, wgpu's 0…1 depth range).
//!
//! Scene units: the bore radius is 1; the ring axis is z (+z towards the
//! chamber); θ = 0 (the middle of the end gap) lies on +x.

/// A column-major 4×4 matrix: `m[c][r]`.
pub type Mat4 = [[f32; 4]; 4];

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalize(a: [f32; 3]) -> [f32; 3] {
    let l = dot(a, a).sqrt().max(1e-12);
    [a[0] / l, a[1] / l, a[2] / l]
}

/// The product a·b.
pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut m = [[0.0; 4]; 4];
    for (c, col) in m.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    m
}

/// The clip-space position of a point.
pub fn transform(m: &Mat4, p: [f32; 3]) -> [f32; 4] {
    let mut out = [0.0; 4];
    for (r, o) in out.iter_mut().enumerate() {
        *o = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
    }
    out
}

/// An orbit camera: it looks at `target` from `distance` along the
/// direction given by `yaw` (about z, from +x) and `pitch` (above the ring
/// plane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    /// Azimuth of the eye about z (rad), 0 on +x (the end gap).
    pub yaw: f32,
    /// Elevation of the eye above the ring plane (rad).
    pub pitch: f32,
    /// Distance from the target (bore radii).
    pub distance: f32,
    /// The point looked at.
    pub target: [f32; 3],
    /// Vertical field of view (rad).
    pub fov_y: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self::overview()
    }
}

impl OrbitCamera {
    /// The default view: the near half of the ring large, the end gap
    /// in front, the far half receding inside the liner.
    pub fn overview() -> Self {
        Self {
            yaw: 0.45,
            pitch: 0.34,
            distance: 2.3,
            target: [0.5, 0.1, -0.06],
            fov_y: 35f32.to_radians(),
        }
    }

    /// The whole ring and liner from above.
    pub fn whole() -> Self {
        Self {
            yaw: 0.35,
            pitch: 0.5,
            distance: 4.0,
            target: [0.0, 0.0, -0.05],
            fov_y: 35f32.to_radians(),
        }
    }

    /// Close to the ring face at angle `theta` (rad) on the ring, slightly
    /// above it, so that the face width fills a good part of the view.
    pub fn face_closeup(theta: f32) -> Self {
        Self {
            yaw: theta + 0.25,
            pitch: 0.3,
            distance: 0.3,
            target: [theta.cos(), theta.sin(), 0.0],
            fov_y: 35f32.to_radians(),
        }
    }

    /// The eye position.
    pub fn eye(&self) -> [f32; 3] {
        let (cp, sp) = (self.pitch.cos(), self.pitch.sin());
        let d = self.distance;
        [
            self.target[0] + d * cp * self.yaw.cos(),
            self.target[1] + d * cp * self.yaw.sin(),
            self.target[2] + d * sp,
        ]
    }

    /// The camera's right, up and backward unit vectors.
    pub fn basis(&self) -> ([f32; 3], [f32; 3], [f32; 3]) {
        let back = normalize(sub(self.eye(), self.target));
        let right = normalize(cross([0.0, 0.0, 1.0], back));
        let up = cross(back, right);
        (right, up, back)
    }

    /// The view matrix (world → eye).
    pub fn view(&self) -> Mat4 {
        let eye = self.eye();
        let (s, u, b) = self.basis();
        [
            [s[0], u[0], b[0], 0.0],
            [s[1], u[1], b[1], 0.0],
            [s[2], u[2], b[2], 0.0],
            [-dot(s, eye), -dot(u, eye), -dot(b, eye), 1.0],
        ]
    }

    /// The perspective projection for a viewport of width/height `aspect`.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let near = (self.distance * 0.02).max(1e-4);
        let far = self.distance + 4.0;
        let f = 1.0 / (0.5 * self.fov_y).tan();
        let a = aspect.max(1e-3);
        [
            [f / a, 0.0, 0.0, 0.0],
            [0.0, f, 0.0, 0.0],
            [0.0, 0.0, far / (near - far), -1.0],
            [0.0, 0.0, near * far / (near - far), 0.0],
        ]
    }

    /// Projection × view.
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        mul(&self.projection(aspect), &self.view())
    }

    /// Where a world point lands in the viewport, as fractions (0, 0) top
    /// left to (1, 1) bottom right; None behind the eye.
    pub fn project(&self, aspect: f32, p: [f32; 3]) -> Option<[f32; 2]> {
        let c = transform(&self.view_proj(aspect), p);
        if c[3] <= 1e-6 {
            return None;
        }
        Some([0.5 + 0.5 * c[0] / c[3], 0.5 - 0.5 * c[1] / c[3]])
    }

    /// Orbits by a drag of (dx, dy) points.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * 0.008;
        self.pitch = (self.pitch + dy * 0.008).clamp(-1.5, 1.5);
    }

    /// Pans by a drag of (dx, dy) points in a view `height` points tall.
    pub fn pan(&mut self, dx: f32, dy: f32, height: f32) {
        let (r, u, _) = self.basis();
        let k = 2.0 * self.distance * (0.5 * self.fov_y).tan() / height.max(1.0);
        for i in 0..3 {
            self.target[i] += k * (-dx * r[i] + dy * u[i]);
        }
    }

    /// Zooms by a scroll of `scroll` points (positive: closer).
    pub fn zoom(&mut self, scroll: f32) {
        self.distance = (self.distance * (-scroll * 0.003).exp()).clamp(0.03, 20.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_projects_to_the_centre() {
        let c = OrbitCamera::overview();
        let p = c.project(1.5, c.target).expect("in front");
        assert!((p[0] - 0.5).abs() < 1e-5 && (p[1] - 0.5).abs() < 1e-5);
        // +z (the chamber side) is up on the screen
        let up = c
            .project(1.5, [c.target[0], c.target[1], c.target[2] + 0.1])
            .expect("in front");
        assert!(up[1] < 0.5);
    }
}
