//! docs/model.md §5 (seed eqs. 8–10, 13–14): Greenwood–Tripp statistical
//! functions. The exact F_n against closed forms at λ = 0 and an
//! independent quadrature; the seed polynomials against the exact values.

use ringlab::physics::asperity::{
    f2_exact, f2_polynomial, f52_exact, f52_polynomial, f_exact_quadrature, AsperityModel,
    GtFunctions,
};

/// Independent reference: adaptive Simpson on s ∈ [λ, λ + 14] of
/// (2π)^(−1/2) (s − λ)^n e^(−s²/2).
fn simpson_ref(n: f64, lambda: f64) -> f64 {
    #[allow(clippy::too_many_arguments)]
    fn adapt(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        b: f64,
        fa: f64,
        fm: f64,
        fb: f64,
        whole: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let m = 0.5 * (a + b);
        let lm = 0.5 * (a + m);
        let rm = 0.5 * (m + b);
        let flm = f(lm);
        let frm = f(rm);
        let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        if depth == 0 || (left + right - whole).abs() < 15.0 * tol {
            return left + right + (left + right - whole) / 15.0;
        }
        adapt(f, a, m, fa, flm, fm, left, tol / 2.0, depth - 1)
            + adapt(f, m, b, fm, frm, fb, right, tol / 2.0, depth - 1)
    }
    let f = |s: f64| {
        (s - lambda).max(0.0).powf(n) * (-0.5 * s * s).exp() / (2.0 * std::f64::consts::PI).sqrt()
    };
    let (a, b) = (lambda, lambda.max(0.0) + 14.0);
    let m = 0.5 * (a + b);
    let whole = (b - a) / 6.0 * (f(a) + 4.0 * f(m) + f(b));
    adapt(&f, a, b, f(a), f(m), f(b), whole, 1e-15, 50)
}

#[test]
fn closed_forms_at_zero() {
    // F_2(0) = 1/2 and F_5/2(0) = 2^(3/4) Γ(7/4) / sqrt(2π) = 0.616634...
    let gamma_7_4 = 0.919_062_526_848_882_9; // Γ(1.75)
    let f52_0 = 2f64.powf(0.75) * gamma_7_4 / (2.0 * std::f64::consts::PI).sqrt();
    assert!(
        (f_exact_quadrature(2.0, 0.0) - 0.5).abs() < 1e-12,
        "{}",
        f_exact_quadrature(2.0, 0.0)
    );
    assert!(
        (f_exact_quadrature(2.5, 0.0) - f52_0).abs() < 1e-12,
        "{} vs {f52_0}",
        f_exact_quadrature(2.5, 0.0)
    );
    assert!((f2_exact(0.0).0 - 0.5).abs() < 1e-10);
    assert!((f52_exact(0.0).0 - f52_0).abs() < 1e-10);
    assert!((f52_0 - 0.61663).abs() < 5e-6, "{f52_0}");
}

#[test]
fn exact_against_independent_quadrature() {
    for i in 0..=40 {
        let l = 0.1 * i as f64;
        for n in [2.0, 2.5] {
            let a = f_exact_quadrature(n, l);
            let b = simpson_ref(n, l);
            assert!(
                (a - b).abs() < 1e-11 + 1e-9 * b,
                "n = {n}, λ = {l}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn table_interpolation_matches_quadrature() {
    // Cubic Hermite with exact slopes at spacing 0.005: error ~ h⁴ F''''/384 ≈ 1e-12.
    for i in 0..400 {
        let l = 0.0123 + 0.0197 * i as f64;
        let (t52, d52) = f52_exact(l);
        let (t2, _) = f2_exact(l);
        let q52 = f_exact_quadrature(2.5, l);
        let q2 = f_exact_quadrature(2.0, l);
        assert!((t52 - q52).abs() < 1e-10, "F5/2({l}): {t52} vs {q52}");
        assert!((t2 - q2).abs() < 1e-10, "F2({l}): {t2} vs {q2}");
        // dF_5/2/dλ = −5/2 F_3/2
        let dq = -2.5 * f_exact_quadrature(1.5, l);
        assert!((d52 - dq).abs() < 1e-8, "dF5/2({l}): {d52} vs {dq}");
    }
}

#[test]
fn polynomials_against_exact() {
    let mut worst_abs = 0.0_f64;
    for i in 0..=220 {
        let l = 0.01 * i as f64;
        for (poly, exact) in [
            (f52_polynomial(l).0, f52_exact(l).0),
            (f2_polynomial(l).0, f2_exact(l).0),
        ] {
            let abs = (poly - exact).abs();
            worst_abs = worst_abs.max(abs);
            assert!(abs < 0.003, "λ = {l}: polynomial {poly}, exact {exact}");
            if l <= 1.4 {
                assert!(
                    abs / exact < 0.02,
                    "λ = {l}: polynomial {poly}, exact {exact}, {:.2} %",
                    100.0 * abs / exact
                );
            }
        }
    }
    println!("largest |polynomial − exact| for λ ≤ 2.2: {worst_abs:.2e}");
    // Beyond the fits' range they fall well below the exact values
    // (about 22–28 % low at λ = 2 per docs/model.md).
    let low = 1.0 - f52_polynomial(2.0).0 / f52_exact(2.0).0;
    assert!(
        low > 0.15 && low < 0.35,
        "F5/2 polynomial is {:.1} % low at λ = 2",
        100.0 * low
    );
}

#[test]
fn polynomials_clamped_and_cut_off() {
    for i in 0..1000 {
        let l = 0.003 * i as f64;
        assert!(
            f52_polynomial(l).0 >= 0.0 && f2_polynomial(l).0 >= 0.0,
            "negative at λ = {l}"
        );
    }
    assert_eq!(f52_polynomial(2.23).0, 0.0);
    assert_eq!(f2_polynomial(2.3).0, 0.0);
}

#[test]
fn asperity_pressure_formula() {
    // Seed eq. 8 per unit area at λ = 0 with seed Table 1 values.
    let e = AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3);
    assert!((e - 203e9 / (2.0 * 0.91)).abs() < 1.0, "E' = {e}");
    let m = AsperityModel {
        sigma_m: 0.4e-6,
        xi_kappa_sigma: 0.00369,
        sigma_over_kappa: 0.0854,
        composite_modulus_pa: e,
        functions: GtFunctions::Exact,
    };
    let p = m.at(0.0).pressure_pa;
    let expect = 16.0 * 2f64.sqrt() / 15.0
        * std::f64::consts::PI
        * 0.00369f64.powi(2)
        * 0.0854f64.sqrt()
        * e
        * f52_exact(0.0).0;
    assert!(((p - expect) / expect).abs() < 1e-6, "{p} vs {expect}");
}

/// Past full contact (λ < 0, the mean planes crossing; docs/model.md §5):
/// the exact functions are the same Gaussian integrals, continued, and
/// checked against the independent quadrature down to λ = −4; the tables
/// are exact in value and slope across λ = 0. The polynomials continue
/// with the exact shape scaled to their value at 0: continuous at 0 (to
/// round-off), their slopes within 1 % there (a C⁰ join with a kink of
/// 0.3 % for F_5/2 and 0.7 % for F_2, the polynomials' own error at 0),
/// growing monotonically into the contact.
#[test]
fn functions_continue_past_full_contact() {
    // Closed form: F_2(λ) = (1 + λ²) Q(λ) − λ φ(λ), Q the upper normal
    // tail; at λ = −4, Φ(−4) = 3.167124183311992e−5 (tabulated).
    let phi4 = (-8.0_f64).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let f2_m4 = 17.0 * (1.0 - 3.167_124_183_311_992e-5) + 4.0 * phi4;
    assert!(
        (f2_exact(-4.0).0 - f2_m4).abs() < 1e-9,
        "{}",
        f2_exact(-4.0).0
    );
    // The tables against the quadrature they interpolate, off the nodes.
    for i in 0..200 {
        let l = -5.9 + 0.0293 * i as f64;
        for (n, v) in [(2.5, f52_exact(l)), (2.0, f2_exact(l))] {
            let q = f_exact_quadrature(n, l);
            let dq = -n * f_exact_quadrature(n - 1.0, l);
            assert!(
                (v.0 - q).abs() < 1e-10 * q.max(1.0),
                "F_{n}({l}): {} vs {q}",
                v.0
            );
            assert!((v.1 - dq).abs() < 1e-8 * dq.abs().max(1.0), "F'_{n}({l})");
        }
    }
    for (poly, exact) in [
        (
            f52_polynomial as fn(f64) -> (f64, f64),
            f52_exact as fn(f64) -> (f64, f64),
        ),
        (f2_polynomial, f2_exact),
    ] {
        let (below, above) = (poly(-1e-12), poly(1e-12));
        assert!((below.0 - above.0).abs() < 1e-9 * above.0, "value at 0");
        assert!(
            (below.1 / above.1 - 1.0).abs() < 1e-2,
            "slope at 0: {} vs {}",
            below.1,
            above.1
        );
        let mut last = poly(0.0).0;
        for i in 1..=160 {
            let l = -0.05 * i as f64;
            let (v, d) = poly(l);
            assert!(v > last && d < 0.0, "not growing at λ = {l}");
            // The continued shape is the exact one's.
            let ratio = v / exact(l).0;
            assert!((ratio / (poly(0.0).0 / exact(0.0).0) - 1.0).abs() < 1e-12);
            last = v;
        }
    }
}
