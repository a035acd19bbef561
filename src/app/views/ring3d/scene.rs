//! What the 3D ring view draws, from the model's data: the drawn shape of
//! the ring (true cross-section, the barrel face and the end gap
//! exaggerated by stated factors), its colours (film pressure or film
//! thickness at the face nodes, viridis; cavitated nodes grey), its
//! deflection Δ(θ) × the user's factor (r = R − kΔ, Δ > 0 opens the film)
//! or a mode shape A·sin(ωt)·(u, w), and the liner (out of round × the
//! same factor where the bore is).

use super::mesh::{arc_theta, liner_mesh, ring_mesh, Mesh, RingShape};
use crate::app::views::colormap::viridis;
use crate::app::views::modes::ModesData;
use crate::model::{FieldFrame, Params};

/// The smallest drawn end gap (rad): a closed gap of a few tenths of a
/// millimetre is invisible at the scale of the bore.
pub const MIN_DRAWN_GAP_RAD: f64 = 3.0 * std::f64::consts::PI / 180.0;

/// Drawn depth of the face profile at its edges, as a fraction of the
/// radial thickness (the barrel is exaggerated to this).
const PROFILE_DRAWN_FRACTION: f64 = 0.12;

/// Radial clearance drawn between the ring face and the liner (bore radii),
/// so the two surfaces do not fight for the same depth.
pub const LINER_OFFSET: f64 = 0.004;

/// Half the drawn liner height (bore radii).
pub const LINER_HALF_HEIGHT: f64 = 0.3;

/// The field the ring face is coloured by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ColourBy {
    /// Film pressure p(x, θ).
    #[default]
    Pressure,
    /// Film thickness h(x, θ).
    Film,
}

impl ColourBy {
    /// Legend title.
    pub fn title(self) -> &'static str {
        match self {
            Self::Pressure => "film pressure p",
            Self::Film => "film thickness h",
        }
    }

    /// Unit of the legend's values.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Pressure => "MPa",
            Self::Film => "µm",
        }
    }

    /// The value at index k of a field, in the legend's unit; NaN for a
    /// cavitated pressure node.
    pub fn value(self, f: &FieldFrame, k: usize) -> f64 {
        match self {
            Self::Pressure => {
                if f.cavitated.get(k).copied().unwrap_or(false) {
                    f64::NAN
                } else {
                    f.p_pa.get(k).map_or(f64::NAN, |v| *v as f64 / 1e6)
                }
            }
            Self::Film => f.h_m.get(k).map_or(f64::NAN, |v| *v as f64 * 1e6),
        }
    }
}

/// The range of the colour scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// Value at the cold end.
    pub lo: f64,
    /// Value at the hot end.
    pub hi: f64,
}

impl Scale {
    /// The scale over some fields (pressure from 0).
    pub fn of<'a>(by: ColourBy, fields: impl IntoIterator<Item = &'a FieldFrame>) -> Self {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for f in fields {
            for k in 0..f.h_m.len().max(f.p_pa.len()) {
                let v = by.value(f, k);
                if v.is_finite() {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
        if by == ColourBy::Pressure {
            lo = lo.min(0.0);
        }
        if !lo.is_finite() || !hi.is_finite() {
            return Self { lo: 0.0, hi: 1.0 };
        }
        if hi - lo < 1e-9 {
            hi = lo + 1e-6;
        }
        Self { lo, hi }
    }

    /// The colour of a value (grey where NaN).
    pub fn colour(&self, v: f64) -> [u8; 4] {
        let c = viridis((v - self.lo) / (self.hi - self.lo));
        [c.r(), c.g(), c.b(), 255]
    }
}

/// The ring as drawn, with the factors that were applied.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawnRing {
    /// Shape handed to the mesh.
    pub shape: RingShape,
    /// True closed end gap (m).
    pub gap_m: f64,
    /// True gap angle (rad) at the centroid radius.
    pub true_gap_rad: f64,
    /// Drawn gap ÷ true gap.
    pub gap_factor: f64,
    /// Drawn ÷ true depth of the barrel face.
    pub profile_factor: f64,
    /// Bore radius (m): the scene's unit of length.
    pub bore_radius_m: f64,
}

/// A round number (1, 2 or 5 × 10ⁿ) not above `v`.
fn nice_floor(v: f64) -> f64 {
    if !(v.is_finite() && v > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(v.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&c| c <= v)
        .unwrap_or(p)
}

impl DrawnRing {
    /// The drawn ring of some parameters, with the face sampled at
    /// `nodes_x_m` (or 25 even nodes when empty).
    pub fn new(p: &Params, nodes_x_m: &[f64]) -> Self {
        let rb = 0.5 * p.engine.bore_m;
        let ring = &p.ring;
        let b = ring.face_width_m;
        let nodes: Vec<f64> = if nodes_x_m.len() >= 2 {
            nodes_x_m.to_vec()
        } else {
            (0..25).map(|i| -0.5 * b + b * i as f64 / 24.0).collect()
        };
        let depth: Vec<f64> = ring.profile.sample(&nodes);
        let max_depth = depth.iter().copied().fold(0.0, f64::max);
        let wanted = PROFILE_DRAWN_FRACTION * ring.radial_thickness_m;
        let profile_factor = if max_depth > 0.0 && max_depth < wanted {
            nice_floor(wanted / max_depth)
        } else {
            1.0
        };
        let true_gap_rad = ring.closed_gap_m / ring.centroid_radius_m(p.engine.bore_m);
        let gap_rad = true_gap_rad.max(MIN_DRAWN_GAP_RAD);
        Self {
            shape: RingShape {
                radial_thickness: ring.radial_thickness_m / rb,
                face_width: b / rb,
                gap_rad,
                face: nodes
                    .iter()
                    .zip(&depth)
                    .map(|(x, d)| (x / rb, d * profile_factor / rb))
                    .collect(),
                segments: 240,
            },
            gap_m: ring.closed_gap_m,
            true_gap_rad,
            gap_factor: gap_rad / true_gap_rad.max(1e-12),
            profile_factor,
            bore_radius_m: rb,
        }
    }

    /// The true θ (rad) at arc parameter s (the stations of the model span
    /// the true gap's ends).
    pub fn true_theta(&self, s: f64) -> f64 {
        arc_theta(self.true_gap_rad, s)
    }

    /// Where the middle of the end gap is on the face (scene units).
    pub fn gap_point(&self) -> [f32; 3] {
        [1.0, 0.0, 0.0]
    }

    /// A point on the face centre line at θ (rad).
    pub fn face_point(&self, theta: f64) -> [f32; 3] {
        [theta.cos() as f32, theta.sin() as f32, 0.0]
    }
}

/// Linear interpolation of station values at θ (clamped at the ends; one
/// station means a uniform value).
pub fn at_theta(stations: &[f64], values: impl Fn(usize) -> f64, theta: f64) -> f64 {
    match stations.len() {
        0 => f64::NAN,
        1 => values(0),
        n => {
            let j = stations.partition_point(|&t| t < theta).clamp(1, n - 1);
            let (t0, t1) = (stations[j - 1], stations[j]);
            let w = if t1 > t0 {
                ((theta - t0) / (t1 - t0)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            values(j - 1) * (1.0 - w) + values(j) * w
        }
    }
}

/// The ring at one step of a run: coloured by `by` on `scale`, deflected
/// by Δ × `exaggeration`.
pub fn run_ring(
    ring: &DrawnRing,
    field: &FieldFrame,
    stations: &[f64],
    by: ColourBy,
    scale: Scale,
    exaggeration: f64,
) -> Mesh {
    let nx = ring.shape.face.len();
    let ns = stations.len().max(1);
    let have_field = field.h_m.len() >= nx * ns && field.p_pa.len() >= nx * ns;
    let k = exaggeration / ring.bore_radius_m;
    ring_mesh(
        &ring.shape,
        |s| {
            let th = ring.true_theta(s);
            let d = at_theta(
                stations,
                |j| field.deflection_m.get(j).map_or(0.0, |v| *v as f64),
                th,
            );
            (-k * d, 0.0)
        },
        |s, i| {
            if !have_field {
                return super::mesh::STEEL;
            }
            let th = ring.true_theta(s);
            let v = at_theta(stations, |j| by.value(field, j * nx + i), th);
            scale.colour(v)
        },
    )
}

/// The ring deformed by mode `i` at amplitude `a` (× the mode's max |u, w|
/// = 1, in bore radii), plain steel.
pub fn mode_ring(ring: &DrawnRing, modes: &ModesData, i: usize, a: f64) -> Mesh {
    let (Some(u), Some(w)) = (modes.radial.get(i), modes.tangential.get(i)) else {
        return ring_mesh(&ring.shape, |_| (0.0, 0.0), |_, _| super::mesh::STEEL);
    };
    let st = &modes.stations_rad;
    let shade = [120u8, 160, 215, 255];
    ring_mesh(
        &ring.shape,
        |s| {
            let th = ring.true_theta(s);
            let ur = at_theta(st, |j| u.get(j).copied().unwrap_or(0.0), th);
            let wt = at_theta(st, |j| w.get(j).copied().unwrap_or(0.0), th);
            (a * ur, a * wt)
        },
        |_, _| shade,
    )
}

/// The liner: round, or out of round × `exaggeration` (mean removed).
pub fn liner(p: Option<&Params>, exaggeration: f64) -> Mesh {
    match p.filter(|p| p.bore_out_of_round()) {
        Some(p) => {
            let rb = 0.5 * p.engine.bore_m;
            let n = 360;
            let mean = (0..n)
                .map(|k| p.bore_deviation_m(std::f64::consts::TAU * k as f64 / n as f64))
                .sum::<f64>()
                / n as f64;
            let k = exaggeration / rb;
            liner_mesh(LINER_OFFSET, LINER_HALF_HEIGHT, |th| {
                k * (p.bore_deviation_m(th) - mean)
            })
        }
        None => liner_mesh(LINER_OFFSET, LINER_HALF_HEIGHT, |_| 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_and_nice_numbers() {
        let st = [0.0, 1.0, 2.0];
        assert!((at_theta(&st, |j| j as f64 * 10.0, 1.5) - 15.0).abs() < 1e-12);
        assert_eq!(at_theta(&st, |j| j as f64, 9.0), 2.0);
        assert_eq!(at_theta(&[3.0], |_| 7.0, 0.0), 7.0);
        assert_eq!(nice_floor(340.0), 200.0);
        assert_eq!(nice_floor(60.0), 50.0);
    }
}
