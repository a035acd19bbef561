//! One curved-beam element: trigonometric Hermite interpolation of u and w
//! in θ and its exactly integrated (6-point Gauss) mass and stiffness.
//!
//! On an element of angle h, with local angle s = θ − θ_a ∈ [0, h], both u(s)
//! and w(s) lie in the 4-dimensional space
//!
//!   V = span{1, s, 1 − cos s, s − sin s}
//!
//! interpolated from (f, df/dθ) at the two end nodes (Hermite, C¹ across
//! nodes). V behaves like the cubic polynomials for small h (1 − cos s ≈ s²/2,
//! s − sin s ≈ s³/6, so the convergence rate is that of cubic Hermite) but,
//! unlike cubics, it contains cos θ and sin θ exactly, so the rigid
//! translations (u, w) = (cos θ, −sin θ), (sin θ, cos θ) and the rotation
//! (0, R2) have exactly zero strain energy: K has an exact 3-dimensional null
//! space and the rigid-body modes come out at 0 Hz to round-off.

use super::geometry::RingGeometry;

/// DOFs per node: (u, du/dθ, w, dw/dθ), in m, m/rad, m, m/rad.
pub(super) const DOFS_PER_NODE: usize = 4;
/// DOFs per element (two nodes).
pub(super) const ELEMENT_DOFS: usize = 2 * DOFS_PER_NODE;
/// Element DOF positions of the four Hermite coefficients of u: (u_a, u'_a, u_b, u'_b).
const U_DOFS: [usize; 4] = [0, 1, 4, 5];
/// Element DOF positions of the four Hermite coefficients of w: (w_a, w'_a, w_b, w'_b).
const W_DOFS: [usize; 4] = [2, 3, 6, 7];

/// 6-point Gauss–Legendre abscissae on [−1, 1] (exact to degree 11; the
/// integrands here are products of two members of V and their derivatives,
/// polynomial-like of degree ≤ 6, so the quadrature is exact to round-off).
const GAUSS_X: [f64; 6] = [
    -0.932_469_514_203_152,
    -0.661_209_386_466_264_5,
    -0.238_619_186_083_196_9,
    0.238_619_186_083_196_9,
    0.661_209_386_466_264_5,
    0.932_469_514_203_152,
];
/// Weights matching [`GAUSS_X`].
const GAUSS_W: [f64; 6] = [
    0.171_324_492_379_170_4,
    0.360_761_573_048_138_6,
    0.467_913_934_572_691,
    0.467_913_934_572_691,
    0.360_761_573_048_138_6,
    0.171_324_492_379_170_4,
];

/// 1 − cos s without cancellation (= 2 sin²(s/2)).
fn one_minus_cos(s: f64) -> f64 {
    let h = (0.5 * s).sin();
    2.0 * h * h
}

/// s − sin s without cancellation (Taylor series to s¹³ for |s| < 0.5,
/// truncation < 1e-17 relative there).
fn s_minus_sin(s: f64) -> f64 {
    if s.abs() < 0.5 {
        let s2 = s * s;
        s * s2
            * (1.0 / 6.0
                - s2 * (1.0 / 120.0
                    - s2 * (1.0 / 5040.0
                        - s2 * (1.0 / 362_880.0
                            - s2 * (1.0 / 39_916_800.0 - s2 / 6_227_020_800.0)))))
    } else {
        s - s.sin()
    }
}

/// Hermite basis of V on an element of angle h (0 < h < 2π).
///
/// N_k(s) = a0 + a1 s + a2 (1 − cos s) + a3 (s − sin s), k = 0..3 for the
/// nodal values (f_a, f'_a, f_b, f'_b).
#[derive(Debug, Clone, Copy)]
pub(super) struct TrigHermite {
    coef: [[f64; 4]; 4],
}

impl TrigHermite {
    /// Builds the basis; `h` must lie in (0, 2π) (checked by the caller
    /// through the element count).
    pub(super) fn new(h: f64) -> Self {
        // With a0 = f_a, a1 = f'_a the end conditions at s = h read
        //   [c t; sn c] [a2; a3] = [f_b − f_a − h f'_a; f'_b − f'_a],
        // c = 1 − cos h, t = h − sin h, sn = sin h, det = c² − sn·t > 0.
        let c = one_minus_cos(h);
        let t = s_minus_sin(h);
        let sn = h.sin();
        let det = c * c - sn * t;
        let solve = |r1: f64, r2: f64| ((c * r1 - t * r2) / det, (c * r2 - sn * r1) / det);
        let (a2_fa, a3_fa) = solve(-1.0, 0.0);
        let (a2_da, a3_da) = solve(-h, -1.0);
        let (a2_fb, a3_fb) = solve(1.0, 0.0);
        let (a2_db, a3_db) = solve(0.0, 1.0);
        Self {
            coef: [
                [1.0, 0.0, a2_fa, a3_fa],
                [0.0, 1.0, a2_da, a3_da],
                [0.0, 0.0, a2_fb, a3_fb],
                [0.0, 0.0, a2_db, a3_db],
            ],
        }
    }

    /// Values, first and second θ-derivatives of the four basis functions at s.
    pub(super) fn eval(&self, s: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let (sin_s, cos_s) = s.sin_cos();
        let p = [1.0, s, one_minus_cos(s), s_minus_sin(s)];
        let dp = [0.0, 1.0, sin_s, one_minus_cos(s)];
        let ddp = [0.0, 0.0, cos_s, sin_s];
        let mut n = [0.0; 4];
        let mut dn = [0.0; 4];
        let mut ddn = [0.0; 4];
        for k in 0..4 {
            let a = &self.coef[k];
            for i in 0..4 {
                n[k] += a[i] * p[i];
                dn[k] += a[i] * dp[i];
                ddn[k] += a[i] * ddp[i];
            }
        }
        (n, dn, ddn)
    }
}

/// Element matrices (8 × 8, DOF order u_a, u'_a, w_a, w'_a, u_b, u'_b, w_b, w'_b).
///
/// * mass      M_e = ∫ ρ2 A2 (N_uᵀN_u + N_wᵀN_w) R2 dθ (translational inertia only),
/// * membrane  K_m = ∫ E2 A2 B_εᵀB_ε R2 dθ, ε = (w' + u)/R2,
/// * bending   K_b = ∫ E2 I2 B_κᵀB_κ R2 dθ, κ = (w' − u'')/R2².
#[derive(Debug, Clone)]
pub(super) struct ElementMatrices {
    pub(super) mass: [[f64; ELEMENT_DOFS]; ELEMENT_DOFS],
    pub(super) membrane: [[f64; ELEMENT_DOFS]; ELEMENT_DOFS],
    pub(super) bending: [[f64; ELEMENT_DOFS]; ELEMENT_DOFS],
}

/// Element matrices of one element of angle `h` (rad). All elements of a
/// uniform mesh share them: the polar DOFs make the element frame-invariant.
pub(super) fn element_matrices(geom: &RingGeometry, h: f64) -> ElementMatrices {
    let r = geom.centroid_radius_m;
    let ea = geom.youngs_modulus_pa * geom.area_m2();
    let ei = geom.youngs_modulus_pa * geom.second_moment_m4();
    let rho_a = geom.mass_per_length_kg_m();
    let basis = TrigHermite::new(h);
    let mut out = ElementMatrices {
        mass: [[0.0; ELEMENT_DOFS]; ELEMENT_DOFS],
        membrane: [[0.0; ELEMENT_DOFS]; ELEMENT_DOFS],
        bending: [[0.0; ELEMENT_DOFS]; ELEMENT_DOFS],
    };
    for (x, wq) in GAUSS_X.iter().zip(GAUSS_W.iter()) {
        let s = 0.5 * h * (1.0 + x);
        // ds along the centroid = R2 dθ; dθ = h/2 dξ.
        let jac = 0.5 * h * wq * r;
        let (n, dn, ddn) = basis.eval(s);
        let mut nu = [0.0; ELEMENT_DOFS];
        let mut nw = [0.0; ELEMENT_DOFS];
        let mut b_eps = [0.0; ELEMENT_DOFS];
        let mut b_kap = [0.0; ELEMENT_DOFS];
        for k in 0..4 {
            nu[U_DOFS[k]] = n[k];
            nw[W_DOFS[k]] = n[k];
            b_eps[U_DOFS[k]] = n[k] / r;
            b_eps[W_DOFS[k]] = dn[k] / r;
            b_kap[U_DOFS[k]] = -ddn[k] / (r * r);
            b_kap[W_DOFS[k]] = dn[k] / (r * r);
        }
        for i in 0..ELEMENT_DOFS {
            for j in 0..ELEMENT_DOFS {
                out.mass[i][j] += jac * rho_a * (nu[i] * nu[j] + nw[i] * nw[j]);
                out.membrane[i][j] += jac * ea * b_eps[i] * b_eps[j];
                out.bending[i][j] += jac * ei * b_kap[i] * b_kap[j];
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The basis interpolates its nodal data (Kronecker property).
    #[test]
    fn hermite_basis_is_interpolating() {
        let h = 0.087;
        let b = TrigHermite::new(h);
        let (n0, d0, _) = b.eval(0.0);
        let (n1, d1, _) = b.eval(h);
        let expect_n0 = [1.0, 0.0, 0.0, 0.0];
        let expect_d0 = [0.0, 1.0, 0.0, 0.0];
        let expect_n1 = [0.0, 0.0, 1.0, 0.0];
        let expect_d1 = [0.0, 0.0, 0.0, 1.0];
        for k in 0..4 {
            assert!(
                (n0[k] - expect_n0[k]).abs() < 1e-12,
                "N({k})(0) = {}",
                n0[k]
            );
            assert!(
                (d0[k] - expect_d0[k]).abs() < 1e-10,
                "N'({k})(0) = {}",
                d0[k]
            );
            assert!(
                (n1[k] - expect_n1[k]).abs() < 1e-12,
                "N({k})(h) = {}",
                n1[k]
            );
            assert!(
                (d1[k] - expect_d1[k]).abs() < 1e-10,
                "N'({k})(h) = {}",
                d1[k]
            );
        }
    }

    /// The series branch agrees with the direct formula just below the
    /// switch (where the direct formula has lost only ~2 digits).
    #[test]
    fn s_minus_sin_series_matches_direct_formula() {
        for s in [0.3, 0.45, 0.499_999] {
            let a = s_minus_sin(s);
            let b = s - f64::sin(s);
            assert!((a - b).abs() < 1e-16, "s = {s}: series {a} vs direct {b}");
        }
    }
}
