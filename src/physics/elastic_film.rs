//! Local elastic deflection of ring face and liner across the face width
//! (plane strain of two elastic half-spaces): the influence matrix.
//!
//! ```text
//! δ(x) = −(2/(π E')) ∫ q(s) ln(|x − s|/L) ds,    1/E' = (1 − ν1²)/E1 + (1 − ν2²)/E2
//! ```
//!
//! (Johnson, *Contact Mechanics*, 1985, §2.2: the surface displacement of a
//! half-space under a normal line loading; the two bodies' displacements
//! add, hence the composite modulus.) In plane strain the displacement of a
//! surface point is defined only relative to a datum: δ here is the
//! approach of the surface to the points at a distance L (the face width)
//! from the load, which move with the bodies. With δ ≥ 0 the film is
//! h = c + h_s + δ, where c is the *rigid-body approach* of ring and liner
//! (it may be negative: the bodies pressed into each other) — so a thinner
//! c always means a larger load, and the film carries any load. Another
//! datum L' would shift c by (2W/(πE')) ln(L'/L) for a load W: the face
//! width is the natural one, as the ring's body is no half-space beyond
//! it (its radial thickness is of that order).
//!
//! # Discretisation
//!
//! The pressure q is piecewise linear between the (non-uniform) nodes x_j,
//! q(s) = Σ_j q_j φ_j(s) with hat functions φ_j, and the kernel is
//! integrated exactly over each element: with u = (s − x)/L,
//!
//! ```text
//! ∫ ln|u| du = u ln|u| − u,     ∫ u ln|u| du = (u²/2) ln|u| − u²/4,
//! D_ij = ∫ φ_j(s) ln(|x_i − s|/L) ds,
//! δ_i = (1/E') Σ_j G_ij q_j,    G_ij = −(2/π) D_ij ≥ 0
//! ```
//!
//! so that a piecewise-linear pressure (and in particular a uniform one)
//! produces its exact deflection at the nodes, and a smooth pressure has a
//! second-order error. G (metres) depends only on the grid; it is built
//! once per grid (O(n²)). The deflection relative to the apex node,
//! δ_i − δ_apex, is also offered ([`ElasticFilm::deflection_into`]).

use super::asperity::PreparedAsperity;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};

/// The influence matrix of one face grid and the composite modulus.
#[derive(Debug, Clone, PartialEq)]
pub struct ElasticFilm {
    n: usize,
    apex: usize,
    width_m: f64,
    modulus_pa: f64,
    /// G, row-major n × n (m): the absolute (datum-L) deflection.
    g: Vec<f64>,
    /// Asperity contact whose pressure also deforms the surfaces.
    asperity: Option<PreparedAsperity>,
}

/// u ln|u| − u, with its limit 0 at u = 0.
fn f0(u: f64) -> f64 {
    if u == 0.0 {
        0.0
    } else {
        u * u.abs().ln() - u
    }
}

/// (u²/2) ln|u| − u²/4, with its limit 0 at u = 0.
fn f1(u: f64) -> f64 {
    if u == 0.0 {
        0.0
    } else {
        0.5 * u * u * u.abs().ln() - 0.25 * u * u
    }
}

impl ElasticFilm {
    /// The influence matrix on the strictly increasing `nodes_m` (m), with
    /// `apex_node` the profile's apex (for the apex-relative deflection),
    /// composite modulus `composite_modulus_pa` (Pa, > 0).
    /// `asperity`: the Greenwood–Tripp contact whose pressure, at the local
    /// deformed film, is added to the film pressure that deforms the
    /// surfaces (None: film pressure only).
    pub fn new(
        nodes_m: &[f64],
        apex_node: usize,
        composite_modulus_pa: f64,
        asperity: Option<PreparedAsperity>,
    ) -> Self {
        let n = nodes_m.len();
        let apex = apex_node.min(n.saturating_sub(1));
        let width = (nodes_m[n - 1] - nodes_m[0]).max(f64::MIN_POSITIVE);
        let inv_w = 1.0 / width;
        // D row by row, then G = (2/π)(D_a − D_i).
        let mut d = vec![0.0; n * n];
        for i in 0..n {
            let row = &mut d[i * n..(i + 1) * n];
            for j in 0..n - 1 {
                let (a, b) = (nodes_m[j], nodes_m[j + 1]);
                let ua = (a - nodes_m[i]) * inv_w;
                let ub = (b - nodes_m[i]) * inv_w;
                let du = ub - ua;
                // ∫ ln|u| du and ∫ (u − ua) ln|u| du over [ua, ub], × L and L².
                let i0 = f0(ub) - f0(ua);
                let i1 = f1(ub) - f1(ua) - ua * i0;
                // Hat of node j: (ub − u)/du; of node j + 1: (u − ua)/du.
                row[j] += width * (i0 - i1 / du);
                row[j + 1] += width * (i1 / du);
            }
        }
        let two_pi = 2.0 / std::f64::consts::PI;
        let g: Vec<f64> = d.iter().map(|v| -two_pi * v).collect();
        Self {
            n,
            apex,
            width_m: width,
            modulus_pa: composite_modulus_pa,
            g,
            asperity,
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the grid is empty (never, for a built matrix).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The profile's apex node (the reference of [`Self::deflection_into`]).
    pub fn apex_node(&self) -> usize {
        self.apex
    }

    /// Composite modulus E' (Pa).
    pub fn composite_modulus_pa(&self) -> f64 {
        self.modulus_pa
    }

    /// The asperity contact included in the deforming pressure.
    pub fn asperity(&self) -> Option<&PreparedAsperity> {
        self.asperity.as_ref()
    }

    /// Row i of G (m): δ_i = (1/E') Σ_j G_ij q_j.
    #[inline]
    pub fn row(&self, i: usize) -> &[f64] {
        &self.g[i * self.n..(i + 1) * self.n]
    }

    /// δ_i − δ_apex (m) at every node for the nodal pressure `q_pa` (Pa),
    /// written into `out`: the change of the film's shape.
    pub fn deflection_into(&self, q_pa: &[f64], out: &mut [f64]) {
        self.absolute_deflection_into(q_pa, out);
        let a = out[self.apex];
        out[..self.n].iter_mut().for_each(|v| *v -= a);
    }

    /// δ_i (m), the approach to the datum at distance L, at every node for
    /// the nodal pressure `q_pa` (Pa), written into `out`.
    pub fn absolute_deflection_into(&self, q_pa: &[f64], out: &mut [f64]) {
        self.apply(q_pa, 0, self.n - 1, 1.0 / self.modulus_pa, out);
    }

    /// out = scale · G q with q zero outside the nodes lo..=hi (faer's
    /// SIMD matrix–vector product); out = 0 if lo > hi.
    pub(crate) fn apply(&self, q: &[f64], lo: usize, hi: usize, scale: f64, out: &mut [f64]) {
        apply_rows(&self.g, self.n, q, lo, hi, scale, out);
    }

    /// An upper bound (m) of max_x δ over the face (so also of
    /// max δ − min δ, as δ ≥ 0) for any pressure q ≥ 0 with ∫ q dx =
    /// `load_n_per_m` and max q = `q_max_pa`: the deflection is largest
    /// where q is concentrated, −∫ q ln(|x − s|/L) ds ≤ W (1 + ln(2L/ℓ))
    /// with ℓ = W/q_max (all of q in a block of width ℓ centred on x), so
    ///
    /// ```text
    /// max δ ≤ (2 W/(π E')) (1 + ln(2 L/ℓ)).
    /// ```
    ///
    /// The same holds for the discrete deflection of the nodal values (the
    /// piecewise-linear q has the trapezoidal integral and the nodal
    /// maximum). O(1): the cheap test before any O(n²) work.
    pub fn variation_bound_m(&self, load_n_per_m: f64, q_max_pa: f64) -> f64 {
        if !(load_n_per_m > 0.0 && q_max_pa > 0.0) {
            return 0.0;
        }
        let ell = (load_n_per_m / q_max_pa).min(self.width_m);
        2.0 * load_n_per_m / (std::f64::consts::PI * self.modulus_pa)
            * (1.0 + (2.0 * self.width_m / ell).ln())
    }
}

/// out = scale · A q for the row-major n × n matrix `a`, with q zero
/// outside lo..=hi; out = 0 if lo > hi.
pub(crate) fn apply_rows(
    a: &[f64],
    n: usize,
    q: &[f64],
    lo: usize,
    hi: usize,
    scale: f64,
    out: &mut [f64],
) {
    let out = &mut out[..n];
    if lo > hi {
        out.iter_mut().for_each(|v| *v = 0.0);
        return;
    }
    let m = hi - lo + 1;
    let lhs = MatRef::from_row_major_slice(&a[..n * n], n, n).subcols(lo, m);
    let rhs = MatRef::from_column_major_slice(&q[lo..=hi], m, 1);
    let dst = MatMut::from_column_major_slice_mut(out, n, 1);
    matmul(dst, Accum::Replace, lhs, rhs, scale, Par::Seq);
}

/// Σ a_i b_i, in four independent partial sums (vectorisable).
#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut s = [0.0; 4];
    let chunks = n / 4;
    for k in 0..chunks {
        for l in 0..4 {
            s[l] += a[4 * k + l] * b[4 * k + l];
        }
    }
    let mut t = (s[0] + s[1]) + (s[2] + s[3]);
    for k in 4 * chunks..n {
        t += a[k] * b[k];
    }
    t
}
