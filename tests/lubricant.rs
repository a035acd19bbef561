//! docs/model.md §2 (seed eqs. 4–6): Houpert's viscosity reduces to η0 at the
//! reference state, its pressure slope there is α0 η0 and its temperature
//! slope −β0 η0; Dowson–Higginson density is ρ0 there.

use ringlab::physics::lubricant::{Lubricant, P_REF_PA};

fn oil() -> Lubricant {
    Lubricant::seed_table1()
}

#[test]
fn reference_state() {
    let l = oil();
    let eta = l.viscosity_pa_s(P_REF_PA, 383.15);
    let rho = l.density_kg_m3(P_REF_PA, 383.15);
    assert!((eta - 0.010).abs() < 1e-15, "η = {eta}");
    assert!((rho - 806.0).abs() < 1e-12, "ρ = {rho}");
}

#[test]
fn pressure_slope_is_alpha_eta() {
    let l = oil();
    // Forward difference (the relations are clamped below pa): error
    // ~ η'' dp/2 ≈ α² η dp / 2 = 2e-12 relative at dp = 10 Pa.
    let dp = 10.0;
    let slope = (l.viscosity_pa_s(P_REF_PA + dp, 383.15) - l.viscosity_pa_s(P_REF_PA, 383.15)) / dp;
    let expect = 2e-8 * 0.010;
    assert!(
        ((slope - expect) / expect).abs() < 1e-6,
        "dη/dp = {slope}, α0η0 = {expect}"
    );
}

#[test]
fn temperature_slope_is_minus_beta_eta() {
    let l = oil();
    let dt = 1e-3;
    let slope = (l.viscosity_pa_s(P_REF_PA, 383.15 + dt) - l.viscosity_pa_s(P_REF_PA, 383.15 - dt))
        / (2.0 * dt);
    let expect = -0.04 * 0.010;
    // Central difference: error ~ η''' dt²/6, far below 1e-6 relative.
    assert!(
        ((slope - expect) / expect).abs() < 1e-6,
        "dη/dT = {slope}, −β0η0 = {expect}"
    );
}

#[test]
fn slopes_match_values() {
    let l = oil();
    let r = l.at_temperature(373.15);
    for p in [2e5, 1e6, 1e7, 5e7, 1e8] {
        let (eta, deta, rho, drho) = r.with_slopes(p);
        let h = p * 1e-6;
        let deta_n = (r.viscosity_pa_s(p + h) - r.viscosity_pa_s(p - h)) / (2.0 * h);
        let drho_n = (r.density_kg_m3(p + h) - r.density_kg_m3(p - h)) / (2.0 * h);
        assert!((eta - r.viscosity_pa_s(p)).abs() < 1e-15 * eta.max(1.0));
        assert!((rho - r.density_kg_m3(p)).abs() < 1e-12);
        assert!(
            ((deta - deta_n) / deta).abs() < 1e-6,
            "p = {p}: dη/dp {deta} vs {deta_n}"
        );
        assert!(
            ((drho - drho_n) / drho).abs() < 1e-6,
            "p = {p}: dρ/dp {drho} vs {drho_n}"
        );
    }
}

#[test]
fn density_limit_and_expansion() {
    let l = oil();
    // As p → ∞ the Dowson–Higginson factor tends to 1 + 0.6/1.7.
    let rho_inf = l.density_kg_m3(1e15, 383.15);
    assert!(
        (rho_inf / 806.0 - (1.0 + 0.6 / 1.7)).abs() < 1e-6,
        "{rho_inf}"
    );
    // Thermal expansion: ρ(T0 + 10 K) = ρ0 (1 − 10 γ).
    let rho_hot = l.density_kg_m3(P_REF_PA, 393.15);
    assert!((rho_hot - 806.0 * (1.0 - 6.4e-3)).abs() < 1e-9, "{rho_hot}");
}
