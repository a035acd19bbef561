//! Greenwood–Tripp asperity contact (seed eqs. 8–10, 13–14; docs/model.md §5).
//!
//! Per unit apparent area, at the local film ratio λ = h/σ:
//!
//! ```text
//! p_a  = W_a/A = (16√2/15) π (ξκσ)² sqrt(σ/κ) E' F_5/2(λ)     (Pa)
//! a_e  = A_e/A = π² (ξκσ)² F_2(λ)                              (−)
//! 1/E' = (1 − ν1²)/E1 + (1 − ν2²)/E2
//! ```
//!
//! The statistical functions F_n are either the seed's fifth-order
//! polynomials (zero beyond λ = 2.224 and 2.295, clamped at zero where they
//! dip slightly negative just below their cut-offs) or the exact integral
//!
//! ```text
//! F_n(λ) = (2π)^(−1/2) ∫_λ^∞ (s − λ)^n e^(−s²/2) ds
//! ```
//!
//! tabulated once at start-up (Gauss–Legendre quadrature) and interpolated
//! with cubic Hermite polynomials using the exact derivative
//! dF_n/dλ = −n F_(n−1).

use std::sync::OnceLock;

/// Which F_n functions to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GtFunctions {
    /// The seed's fifth-order polynomial fits (eqs. 9 and 14).
    #[default]
    Polynomial,
    /// The exact Greenwood–Tripp integrals.
    Exact,
}

/// Seed eq. 9 cut-off of the F_5/2 polynomial.
pub const LAMBDA_CUT_F52: f64 = 2.224;
/// Seed eq. 14 cut-off of the F_2 polynomial.
pub const LAMBDA_CUT_F2: f64 = 2.295;

const F52_POLY: [f64; 6] = [0.6167, -1.0776, 0.7844, -0.2958, 0.0574, -0.0046];
const F2_POLY: [f64; 6] = [0.5003, -0.8043, 0.5258, -0.1728, 0.0281, -0.0018];

fn horner(c: &[f64; 6], x: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut d = 0.0;
    for &ci in c.iter().rev() {
        d = d * x + v;
        v = v * x + ci;
    }
    (v, d)
}

/// Seed polynomial F_5/2(λ) and its derivative, clamped at zero; below
/// λ = 0 (the mean planes crossing) the exact function's shape, scaled to
/// the polynomial's value at 0 (their slopes there agree within 0.3 %; a
/// C⁰ join).
pub fn f52_polynomial(lambda: f64) -> (f64, f64) {
    if lambda < 0.0 {
        let (e0, _) = table_f52().eval(0.0);
        let (e, de) = table_f52().eval(lambda);
        return (F52_POLY[0] * e / e0, F52_POLY[0] * de / e0);
    }
    if lambda > LAMBDA_CUT_F52 {
        return (0.0, 0.0);
    }
    let (v, d) = horner(&F52_POLY, lambda.max(0.0));
    if v <= 0.0 {
        (0.0, 0.0)
    } else {
        (v, d)
    }
}

/// Seed polynomial F_2(λ) and its derivative, clamped at zero; below
/// λ = 0 the exact function's shape scaled to the polynomial at 0 (slopes
/// within 0.7 %; a C⁰ join).
pub fn f2_polynomial(lambda: f64) -> (f64, f64) {
    if lambda < 0.0 {
        let (e0, _) = table_f2().eval(0.0);
        let (e, de) = table_f2().eval(lambda);
        return (F2_POLY[0] * e / e0, F2_POLY[0] * de / e0);
    }
    if lambda > LAMBDA_CUT_F2 {
        return (0.0, 0.0);
    }
    let (v, d) = horner(&F2_POLY, lambda.max(0.0));
    if v <= 0.0 {
        (0.0, 0.0)
    } else {
        (v, d)
    }
}

/// Exact F_n(λ) by composite Gauss–Legendre quadrature of
/// (2π)^(−1/2) ∫_0^∞ t^n e^(−(t+λ)²/2) dt (t = s − λ), written with t = u²
/// as (2π)^(−1/2) ∫_0^∞ 2 u^(2n+1) e^(−(u²+λ)²/2) du so that the integrand
/// is smooth at the origin for half-integer n; about 1e−14 absolute. Slow
/// (used to build the tables and in tests).
pub fn f_exact_quadrature(n: f64, lambda: f64) -> f64 {
    // Gauss–Legendre 10-point nodes and weights on [−1, 1].
    const X: [f64; 5] = [
        0.148_874_338_981_631_2,
        0.433_395_394_129_247_2,
        0.679_409_568_299_024_4,
        0.865_063_366_688_984_5,
        0.973_906_528_517_171_7,
    ];
    const W: [f64; 5] = [
        0.295_524_224_714_752_9,
        0.269_266_719_309_996_3,
        0.219_086_362_515_982,
        0.149_451_349_150_580_6,
        0.066_671_344_308_688_1,
    ];
    // The integrand is negligible beyond u² + λ = 12 (e^(−72) ≈ 5e−32).
    let u_end = (12.0 - lambda).max(1.0).sqrt();
    let panels = 64;
    let width = u_end / panels as f64;
    let p = 2.0 * n + 1.0;
    let mut sum = 0.0;
    for k in 0..panels {
        let mid = (k as f64 + 0.5) * width;
        for i in 0..5 {
            for sgn in [-1.0, 1.0] {
                let u = mid + sgn * 0.5 * width * X[i];
                sum +=
                    W[i] * 0.5 * width * 2.0 * u.powf(p) * (-0.5 * (u * u + lambda).powi(2)).exp();
            }
        }
    }
    sum / (2.0 * std::f64::consts::PI).sqrt()
}

const TABLE_MAX: f64 = 8.0;
/// The table's lower end: 6σ of interpenetration of the mean planes (the
/// asperity pressure there is ~10³ times its value at λ = 0); below it
/// the last slope is continued linearly.
const TABLE_MIN: f64 = -6.0;
const TABLE_STEP: f64 = 0.005;

struct Table {
    f: Vec<f64>,
    df: Vec<f64>,
}

impl Table {
    fn build(n: f64) -> Self {
        let m = ((TABLE_MAX - TABLE_MIN) / TABLE_STEP).round() as usize + 1;
        let mut f = Vec::with_capacity(m);
        let mut df = Vec::with_capacity(m);
        for i in 0..m {
            let l = TABLE_MIN + i as f64 * TABLE_STEP;
            f.push(f_exact_quadrature(n, l));
            df.push(-n * f_exact_quadrature(n - 1.0, l));
        }
        Self { f, df }
    }

    fn eval(&self, lambda: f64) -> (f64, f64) {
        if lambda >= TABLE_MAX {
            return (0.0, 0.0);
        }
        if lambda < TABLE_MIN {
            let (f0, d0) = (self.f[0], self.df[0]);
            return (f0 + d0 * (lambda - TABLE_MIN), d0);
        }
        let u = (lambda - TABLE_MIN) / TABLE_STEP;
        let i = (u.floor() as usize).min(self.f.len() - 2);
        let t = u - i as f64;
        let (f0, f1) = (self.f[i], self.f[i + 1]);
        let (d0, d1) = (self.df[i] * TABLE_STEP, self.df[i + 1] * TABLE_STEP);
        let t2 = t * t;
        let t3 = t2 * t;
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        let v = h00 * f0 + h10 * d0 + h01 * f1 + h11 * d1;
        let dv = (6.0 * t2 - 6.0 * t) * f0
            + (3.0 * t2 - 4.0 * t + 1.0) * d0
            + (-6.0 * t2 + 6.0 * t) * f1
            + (3.0 * t2 - 2.0 * t) * d1;
        (v, dv / TABLE_STEP)
    }
}

fn table_f52() -> &'static Table {
    static T: OnceLock<Table> = OnceLock::new();
    T.get_or_init(|| Table::build(2.5))
}

fn table_f2() -> &'static Table {
    static T: OnceLock<Table> = OnceLock::new();
    T.get_or_init(|| Table::build(2.0))
}

/// Exact F_5/2(λ) and dF/dλ from the table.
pub fn f52_exact(lambda: f64) -> (f64, f64) {
    table_f52().eval(lambda)
}

/// Exact F_2(λ) and dF/dλ from the table.
pub fn f2_exact(lambda: f64) -> (f64, f64) {
    table_f2().eval(lambda)
}

/// Surface and material data of the Greenwood–Tripp model, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AsperityModel {
    /// Composite RMS roughness σ (m).
    pub sigma_m: f64,
    /// Roughness parameter ξκσ (−).
    pub xi_kappa_sigma: f64,
    /// Asperity slope parameter σ/κ (−).
    pub sigma_over_kappa: f64,
    /// Composite modulus E' (Pa), seed eq. 10.
    pub composite_modulus_pa: f64,
    /// Polynomial or exact statistical functions.
    pub functions: GtFunctions,
}

/// Asperity contact at one point of the face.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AsperityPoint {
    /// Asperity pressure W_a/A (Pa).
    pub pressure_pa: f64,
    /// d(W_a/A)/dh (Pa/m), ≤ 0.
    pub dpressure_dh: f64,
    /// Real-to-apparent area ratio A_e/A (−).
    pub area_fraction: f64,
}

impl AsperityModel {
    /// Composite modulus E' from the liner (1) and ring (2) moduli and
    /// Poisson ratios, seed eq. 10.
    pub fn composite_modulus(e1_pa: f64, nu1: f64, e2_pa: f64, nu2: f64) -> f64 {
        1.0 / ((1.0 - nu1 * nu1) / e1_pa + (1.0 - nu2 * nu2) / e2_pa)
    }

    /// Load coefficient (16√2/15) π (ξκσ)² sqrt(σ/κ) E' (Pa).
    pub fn load_coefficient_pa(&self) -> f64 {
        16.0 * std::f64::consts::SQRT_2 / 15.0
            * std::f64::consts::PI
            * self.xi_kappa_sigma.powi(2)
            * self.sigma_over_kappa.sqrt()
            * self.composite_modulus_pa
    }

    /// Area coefficient π² (ξκσ)² (−).
    pub fn area_coefficient(&self) -> f64 {
        std::f64::consts::PI.powi(2) * self.xi_kappa_sigma.powi(2)
    }

    /// F_5/2(λ), dF_5/2/dλ and F_2(λ) with the chosen functions.
    pub fn functions_at(&self, lambda: f64) -> (f64, f64, f64) {
        match self.functions {
            GtFunctions::Polynomial => {
                let (f52, d52) = f52_polynomial(lambda);
                (f52, d52, f2_polynomial(lambda).0)
            }
            GtFunctions::Exact => {
                let (f52, d52) = f52_exact(lambda);
                (f52, d52, f2_exact(lambda).0)
            }
        }
    }

    /// Contact at local film thickness `h_m` (m).
    #[inline]
    pub fn at(&self, h_m: f64) -> AsperityPoint {
        self.prepared().at(h_m)
    }

    /// The model with its coefficients computed once, for loops over nodes.
    pub fn prepared(&self) -> PreparedAsperity {
        PreparedAsperity {
            inv_sigma: 1.0 / self.sigma_m,
            load: self.load_coefficient_pa(),
            area: self.area_coefficient(),
            functions: self.functions,
            cutoff: match self.functions {
                GtFunctions::Polynomial => LAMBDA_CUT_F2.max(LAMBDA_CUT_F52),
                GtFunctions::Exact => TABLE_MAX,
            },
        }
    }
}

/// [`AsperityModel`] with its constant coefficients evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedAsperity {
    inv_sigma: f64,
    load: f64,
    area: f64,
    functions: GtFunctions,
    cutoff: f64,
}

impl PreparedAsperity {
    /// σ (m).
    pub fn sigma_m(&self) -> f64 {
        1.0 / self.inv_sigma
    }

    /// Contact at local film thickness `h_m` (m).
    #[inline]
    pub fn at(&self, h_m: f64) -> AsperityPoint {
        let lambda = h_m * self.inv_sigma;
        if lambda >= self.cutoff {
            return AsperityPoint::default();
        }
        let (f52, d52, f2) = match self.functions {
            GtFunctions::Polynomial => {
                let (f52, d52) = f52_polynomial(lambda);
                (f52, d52, f2_polynomial(lambda).0)
            }
            GtFunctions::Exact => {
                let (f52, d52) = f52_exact(lambda);
                (f52, d52, f2_exact(lambda).0)
            }
        };
        AsperityPoint {
            pressure_pa: self.load * f52,
            dpressure_dh: self.load * d52 * self.inv_sigma,
            area_fraction: self.area * f2,
        }
    }
}
