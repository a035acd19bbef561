//! The analytic flow derivatives that build the Newton Jacobian
//! (network module docs) against central finite differences.
//!
//! Orifice (seed eqs. 19–21, corrected 20): ∂ṁ/∂P_U = s(Φ − rΦ'),
//! ∂ṁ/∂P_D = sΦ', Φ = C_d f_m, in the choked, subsonic and regularised
//! ranges and in both flow directions. Laminar channel (eq. 17):
//! ∂ṁ/∂P_a = 2kP_a, ∂ṁ/∂P_b = −2kP_b.

use ringlab::physics::gas::{
    critical_pressure_ratio, laminar_mass_flow_linearised, Orifice, DEFAULT_FM_BAND,
};

fn central(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (f(x + h) - f(x - h)) / (2.0 * h)
}

#[test]
fn orifice_derivatives_match_finite_differences() {
    let (gamma, r_gas) = (1.4, 287.05);
    let o = Orifice::new(9.0e-8, gamma, r_gas, DEFAULT_FM_BAND);
    let (t_a, t_b) = (500.0, 450.0);
    let p_up = 20.0e5;
    let r_star = critical_pressure_ratio(gamma);
    // Ratios: deep choked, near r*, subsonic, near the band, inside the band.
    let ratios = [
        0.1,
        0.9 * r_star,
        1.1 * r_star,
        0.8,
        0.99,
        0.9999,
        1.0 - 5.0 * DEFAULT_FM_BAND,
        1.0 - 0.5 * DEFAULT_FM_BAND,
    ];
    let mut worst = 0.0_f64;
    for r in ratios {
        for a_upstream in [true, false] {
            let (p_a, p_b) = if a_upstream {
                (p_up, r * p_up)
            } else {
                (r * p_up, p_up)
            };
            let lin = o.mass_flow_linearised(p_a, t_a, p_b, t_b);
            // Step: small against the distance to the nearest kink (r*, band
            // edge, r = 1), relative 1e−3 of that distance.
            let gap = ((1.0 - r) - DEFAULT_FM_BAND)
                .abs()
                .min((r - r_star).abs())
                .min(1.0 - r);
            let h = (1e-3 * gap * p_up).max(1e-6);
            let da = central(|x| o.mass_flow(x, t_a, p_b, t_b), p_a, h);
            let db = central(|x| o.mass_flow(p_a, t_a, x, t_b), p_b, h);
            let scale = lin.d_dp_a.abs().max(lin.d_dp_b.abs());
            let err = (lin.d_dp_a - da).abs().max((lin.d_dp_b - db).abs()) / scale;
            worst = worst.max(err);
            println!(
                "r = {r:.8}, a upstream {a_upstream}: ∂ṁ/∂Pa {:.6e} (fd {da:.6e}), ∂ṁ/∂Pb {:.6e} (fd {db:.6e}), rel {err:.1e}",
                lin.d_dp_a, lin.d_dp_b
            );
        }
    }
    // Central differences with h = 1e−3 of the distance to the nearest kink:
    // truncation ≲ (h/gap)² ≈ 1e−6 relative, rounding of ṁ over 2h far less.
    // Allow 1e−5.
    assert!(worst < 1e-5, "orifice derivative mismatch {worst:.3e}");
}

#[test]
fn laminar_derivatives_are_exact() {
    let k = 3.0e-14;
    for (p_a, p_b) in [(6.0e6, 5.9e6), (1.0e5, 3.0e6)] {
        let lin = laminar_mass_flow_linearised(k, p_a, p_b);
        let h = 10.0;
        let da = central(
            |x| laminar_mass_flow_linearised(k, x, p_b).mass_flow_kg_s,
            p_a,
            h,
        );
        let db = central(
            |x| laminar_mass_flow_linearised(k, p_a, x).mass_flow_kg_s,
            p_b,
            h,
        );
        let err = ((lin.d_dp_a - da) / da)
            .abs()
            .max(((lin.d_dp_b - db) / db).abs());
        println!(
            "P_a {p_a:.3e}, P_b {p_b:.3e}: 2kPa {:.6e} (fd {da:.6e}), −2kPb {:.6e} (fd {db:.6e})",
            lin.d_dp_a, lin.d_dp_b
        );
        // Quadratic law: central differences are exact up to rounding
        // ε·ṁ/h ≈ 1e−16·1e−1/10 against slopes ≈ 0.3: ≈ 1e−9 relative at most.
        assert!(err < 1e-7, "laminar derivative mismatch {err:.3e}");
    }
}
