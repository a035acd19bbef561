//! With elastic surfaces, the slopes a force balance's Newton iteration
//! uses, dw_h/dc and dw_a/dc of `Conjunction::loads`, are the derivatives
//! of the coupled (deforming) film's loads: checked against central finite
//! differences, Δc = 1e−4 c (truncation error ~(Δc/c)² ≈ 1e−8 relative;
//! the film's own convergence, 1e−10 of the pressure scale, contributes
//! ~1e−10 c/Δc ≈ 1e−6 relative: tolerance 1e−4), in the weakly coupled
//! regime (Picard iteration) and in the strongly coupled one (dense
//! Newton), piezo-viscous, with asperity contact.

use ringlab::physics::asperity::{AsperityModel, GtFunctions};
use ringlab::physics::conjunction::{Conjunction, FrictionLaw, StationState};
use ringlab::physics::face_profile::FaceProfile;
use ringlab::physics::lubricant::Lubricant;

fn conj() -> Conjunction {
    let b = 1.15e-3;
    let e = AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3);
    Conjunction::new(
        81,
        b,
        &FaceProfile::Parabolic {
            crown_m: 8e-6,
            offset_m: 0.0,
            face_width_m: b,
        },
        AsperityModel {
            sigma_m: 0.4e-6,
            xi_kappa_sigma: 0.00369,
            sigma_over_kappa: 0.0854,
            composite_modulus_pa: e,
            functions: GtFunctions::Polynomial,
        },
        FrictionLaw {
            eyring_stress_pa: 2e6,
            asperity_shear: 0.17,
            shear: ringlab::physics::shear::ShearLaw::Newtonian,
        },
    )
    .with_elastic_modulus(Some(e))
}

fn state(c: f64, u: f64, c0: f64, v0: f64) -> StationState {
    let rate = 2.4e4;
    StationState {
        clearance_m: c,
        squeeze_m_s: v0 + rate * (c - c0),
        dsqueeze_dclearance_1_s: rate,
        sliding_m_s: u,
        p_top_pa: 2.525e6,
        p_bot_pa: 101_325.0,
        p_cav_pa: 0.0,
        rheology: Lubricant::seed_table1().at_temperature(383.15),
        piezo: true,
        rheology_iterations: 0,
    }
}

fn check(label: &str, c: f64, u: f64, c0: f64, v0: f64, dense: bool) {
    check_after(label, &[], c, u, c0, v0, dense)
}

/// `check` after committed steps at the clearances `history` (1° steps at
/// 4000 rpm): the deflection's rate then enters the squeeze term
/// (docs/model.md §12.3), and with it the slopes' terms for it.
fn check_after(label: &str, history: &[f64], c: f64, u: f64, c0: f64, v0: f64, dense: bool) {
    let mut cj = conj();
    let dt = 1.0 / (6.0 * 4000.0);
    for &ch in history {
        cj.set_time_step(dt);
        cj.loads(&state(ch, u, ch, v0)).expect("history film");
        cj.commit_step();
    }
    cj.set_time_step(dt);
    let l = cj.loads(&state(c, u, c0, v0)).expect("film");
    println!(
        "{label}: w_h {:.5e} N/m, w_a {:.4e} N/m, deflection {:.3e} m, Newton steps {}",
        l.w_hydro, l.w_asperity, l.film.deflection_m, l.film.elastic_newton_steps
    );
    assert!(l.film.deflection_m > 0.0);
    assert_eq!(l.film.elastic_newton_steps > 0, dense, "regime");
    let d = 1e-4 * c;
    let lp = cj.loads(&state(c + d, u, c0, v0)).expect("film +");
    let lm = cj.loads(&state(c - d, u, c0, v0)).expect("film −");
    let fd_h = (lp.w_hydro - lm.w_hydro) / (2.0 * d);
    let fd_a = (lp.w_asperity - lm.w_asperity) / (2.0 * d);
    let (eh, ea) = (l.dw_hydro / fd_h - 1.0, l.dw_asperity / fd_a - 1.0);
    println!(
        "  dw_h/dc {:.6e} vs FD {fd_h:.6e} ({eh:.1e}); dw_a/dc {:.6e} vs FD {fd_a:.6e} ({ea:.1e})",
        l.dw_hydro, l.dw_asperity
    );
    assert!(eh.abs() < 1e-4, "{eh}");
    assert!(fd_a != 0.0 && ea.abs() < 1e-4, "{ea}");
}

#[test]
fn load_slopes_match_finite_differences_weak_coupling() {
    check("weak (Picard)", 8e-7, 3.0, 8e-7, -1e-4, false);
}

#[test]
fn load_slopes_match_finite_differences_strong_coupling() {
    check("strong (dense Newton)", 5e-7, 10.0, 5e-7, -1e-4, true);
}

#[test]
fn load_slopes_match_finite_differences_with_the_deflection_rate() {
    // Two committed steps at thicker films (less load, less deflection):
    // the deflection grows into this step, BDF2.
    check_after(
        "strong, deflection rate",
        &[5.3e-7, 5.15e-7],
        5e-7,
        10.0,
        5e-7,
        -1e-4,
        true,
    );
    check_after(
        "weak, deflection rate",
        &[8.4e-7, 8.2e-7],
        8e-7,
        3.0,
        8e-7,
        -1e-4,
        false,
    );
}
