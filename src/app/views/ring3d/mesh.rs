//! Triangle meshes of the 3D ring view: the gapped ring as a solid of its
//! real cross-section (barrel face, flanks, inner face, two end faces) and
//! the liner as an open cylinder. Scene units: the bore radius is 1, z is
//! the ring axis (+z towards the chamber), θ = 0 the middle of the end gap.
//!
//! The ring is swept along an arc parameter s ∈ [0, 1] from one gap end
//! (θ = g/2) to the other (θ = 2π − g/2); the caller gives, per s, the
//! deformation and, per (s, face node), the colour. Nothing here knows the
//! physics: [`super::scene`] maps the results onto these closures.

use std::f64::consts::TAU;

/// One vertex: position, normal, colour (sRGB bytes, alpha).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vertex {
    /// Position (scene units).
    pub pos: [f32; 3],
    /// Unit normal.
    pub normal: [f32; 3],
    /// Colour, sRGB-encoded, straight alpha.
    pub color: [u8; 4],
}

/// Bytes of one vertex in the vertex buffer (3 + 3 floats, 4 bytes).
pub const VERTEX_BYTES: usize = 28;

/// An indexed triangle list.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Triangles, three indices each.
    pub indices: Vec<u32>,
    /// A point to label, if any (the ring: the middle of its end gap).
    pub anchor: Option<[f32; 3]>,
}

impl Mesh {
    /// The vertices as the vertex buffer's bytes (little-endian floats).
    pub fn vertex_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.vertices.len() * VERTEX_BYTES);
        for v in &self.vertices {
            for f in v.pos.iter().chain(&v.normal) {
                out.extend_from_slice(&f.to_le_bytes());
            }
            out.extend_from_slice(&v.color);
        }
        out
    }

    /// The indices as the index buffer's bytes (u32).
    pub fn index_bytes(&self) -> Vec<u8> {
        self.indices.iter().flat_map(|i| i.to_le_bytes()).collect()
    }

    fn push(&mut self, pos: [f64; 3], normal: [f64; 3], color: [u8; 4]) -> u32 {
        let i = self.vertices.len() as u32;
        self.vertices.push(Vertex {
            pos: pos.map(|v| v as f32),
            normal: normal.map(|v| v as f32),
            color,
        });
        i
    }

    /// Joins consecutive rows of `width` vertices starting at `first` into quads.
    fn strip(&mut self, first: u32, width: u32, rows: u32) {
        for k in 0..rows.saturating_sub(1) {
            for i in 0..width.saturating_sub(1) {
                let a = first + k * width + i;
                let b = a + width;
                self.indices
                    .extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
            }
        }
    }
}

/// The ring's drawn cross-section and gap (scene units).
#[derive(Debug, Clone, PartialEq)]
pub struct RingShape {
    /// Radial thickness a / R_bore.
    pub radial_thickness: f64,
    /// Face width b / R_bore.
    pub face_width: f64,
    /// Drawn end gap angle (rad).
    pub gap_rad: f64,
    /// Face nodes across the width: (x, drawn depth of the face below its
    /// apex), x from −b/2 (chamber side, top) to +b/2.
    pub face: Vec<(f64, f64)>,
    /// Segments round the ring.
    pub segments: usize,
}

/// Steel grey of the flanks, inner face and end faces.
pub const STEEL: [u8; 4] = [125, 130, 140, 255];

/// θ (rad) of arc parameter s on a ring with drawn gap `gap_rad`.
pub fn arc_theta(gap_rad: f64, s: f64) -> f64 {
    0.5 * gap_rad + s * (TAU - gap_rad)
}

/// The ring solid. `deform(s)` gives (outward radial displacement, extra θ)
/// in scene units and rad; `face_color(s, i)` the colour of face node i.
pub fn ring_mesh(
    shape: &RingShape,
    deform: impl Fn(f64) -> (f64, f64),
    face_color: impl Fn(f64, usize) -> [u8; 4],
) -> Mesh {
    let n = shape.segments.max(8);
    let nf = shape.face.len().max(2);
    let face: Vec<(f64, f64)> = if shape.face.len() >= 2 {
        shape.face.clone()
    } else {
        let h = 0.5 * shape.face_width;
        vec![(-h, 0.0), (h, 0.0)]
    };
    let half = 0.5 * shape.face_width;
    let a = shape.radial_thickness;
    let mut m = Mesh::default();
    let frames: Vec<(f64, f64, f64)> = (0..=n)
        .map(|k| {
            let s = k as f64 / n as f64;
            let (dr, dth) = deform(s);
            (s, arc_theta(shape.gap_rad, s) + dth, 1.0 + dr)
        })
        .collect();
    let at = |th: f64, r: f64, z: f64| [r * th.cos(), r * th.sin(), z];
    let radial = |th: f64, nr: f64, nz: f64| [nr * th.cos(), nr * th.sin(), nz];
    // the face: node i at depth d_i, normal from the profile's slope
    let first = m.vertices.len() as u32;
    for &(s, th, r) in &frames {
        for i in 0..nf {
            let (x, d) = face[i];
            let (xa, da) = face[i.saturating_sub(1)];
            let (xb, db) = face[(i + 1).min(nf - 1)];
            let slope = if xb > xa { (db - da) / (xb - xa) } else { 0.0 };
            let l = (1.0 + slope * slope).sqrt();
            m.push(
                at(th, r - d, -x),
                radial(th, 1.0 / l, -slope / l),
                face_color(s, i),
            );
        }
    }
    m.strip(first, nf as u32, (n + 1) as u32);
    // the flanks and inner face, each a strip two vertices wide
    let top_outer = r_at(&face, 0);
    let bottom_outer = r_at(&face, nf - 1);
    let sides: [([f64; 2], [f64; 2], [f64; 2]); 3] = [
        // (r offsets inner→outer, z pair, normal (r, z))
        ([-bottom_outer, -a], [-half, -half], [0.0, -1.0]),
        ([-a, -a], [-half, half], [-1.0, 0.0]),
        ([-a, -top_outer], [half, half], [0.0, 1.0]),
    ];
    for (dr, z, nrm) in sides {
        let first = m.vertices.len() as u32;
        for &(_, th, r) in &frames {
            for j in 0..2 {
                m.push(at(th, r + dr[j], z[j]), radial(th, nrm[0], nrm[1]), STEEL);
            }
        }
        m.strip(first, 2, (n + 1) as u32);
    }
    // the end faces at the gap: the section polygon, fanned from its centre
    let mut ends = Vec::new();
    for (k, sign) in [(0usize, -1.0), (n, 1.0)] {
        let (_, th, r) = frames[k];
        ends.push(at(th, r, 0.0));
        let normal = [-sign * th.sin(), sign * th.cos(), 0.0];
        let centre = m.push(at(th, r - 0.5 * a, 0.0), normal, STEEL);
        let mut ring: Vec<[f64; 2]> = face.iter().map(|&(x, d)| [r - d, -x]).collect();
        ring.push([r - a, -half]);
        ring.push([r - a, half]);
        let first = m.vertices.len() as u32;
        for p in &ring {
            m.push(at(th, p[0], p[1]), normal, STEEL);
        }
        let len = ring.len() as u32;
        for i in 0..len {
            m.indices
                .extend_from_slice(&[centre, first + i, first + (i + 1) % len]);
        }
    }
    if let [a, b] = ends.as_slice() {
        m.anchor = Some([0, 1, 2].map(|i| (0.5 * (a[i] + b[i])) as f32));
    }
    m
}

fn r_at(face: &[(f64, f64)], i: usize) -> f64 {
    face.get(i).map_or(0.0, |f| f.1)
}

/// The liner: a cylinder of radius `1 + offset + dev(θ)` from z = −h to h,
/// more opaque in a thin band at each rim so its extent reads.
pub fn liner_mesh(offset: f64, half_height: f64, dev: impl Fn(f64) -> f64) -> Mesh {
    let n = 160usize;
    let band = 0.015 * half_height.max(0.1) / 0.35;
    let rows = [
        (-half_height, 110u8),
        (-half_height + band, 110),
        (-half_height + 1.5 * band, 40),
        (half_height - 1.5 * band, 40),
        (half_height - band, 110),
        (half_height, 110),
    ];
    let mut m = Mesh::default();
    for &(z, alpha) in &rows {
        for k in 0..=n {
            let th = TAU * k as f64 / n as f64;
            let r = 1.0 + offset + dev(th);
            m.push(
                [r * th.cos(), r * th.sin(), z],
                [th.cos(), th.sin(), 0.0],
                [205, 218, 235, alpha],
            );
        }
    }
    m.strip(0, (n + 1) as u32, rows.len() as u32);
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_mesh_is_closed_and_indexed() {
        let shape = RingShape {
            radial_thickness: 0.07,
            face_width: 0.024,
            gap_rad: 0.05,
            face: (0..5).map(|i| (-0.012 + 0.006 * i as f64, 0.0)).collect(),
            segments: 60,
        };
        let m = ring_mesh(&shape, |_| (0.0, 0.0), |_, _| [255, 0, 0, 255]);
        assert!(m.indices.len() % 3 == 0);
        assert!(m.indices.iter().all(|&i| (i as usize) < m.vertices.len()));
        // no vertex inside the gap
        let g = shape.gap_rad * 0.5 - 1e-6;
        assert!(m
            .vertices
            .iter()
            .all(|v| (v.pos[1] as f64).atan2(v.pos[0] as f64).abs() >= g));
        assert_eq!(m.vertex_bytes().len(), m.vertices.len() * VERTEX_BYTES);
    }
}
