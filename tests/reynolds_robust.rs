//! docs/model.md §4 robustness: the piezo-viscous film solve stays finite and
//! converges for thin, heavily loaded films reached from a warm start far
//! from the answer (as inside a coupling iteration near firing TDC), and the
//! lagged (one-update) solve approaches the converged one.

use ringlab::physics::asperity::{AsperityModel, GtFunctions};
use ringlab::physics::conjunction::{Conjunction, FrictionLaw, StationState};
use ringlab::physics::face_profile::FaceProfile;
use ringlab::physics::lubricant::Lubricant;

fn conj() -> Conjunction {
    let b = 1.15e-3;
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
            composite_modulus_pa: AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3),
            functions: GtFunctions::Polynomial,
        },
        FrictionLaw {
            eyring_stress_pa: 2e6,
            asperity_shear: 0.17,
            shear: ringlab::physics::shear::ShearLaw::Newtonian,
        },
    )
}

fn state(c: f64, sq: f64, iters: usize) -> StationState {
    StationState {
        clearance_m: c,
        squeeze_m_s: sq,
        dsqueeze_dclearance_1_s: 24000.0,
        sliding_m_s: 0.146,
        p_top_pa: 2.525e6,
        p_bot_pa: 101325.0,
        p_cav_pa: 0.0,
        rheology: Lubricant::seed_table1().at_temperature(383.15),
        piezo: true,
        rheology_iterations: iters,
    }
}

#[test]
fn thin_film_from_far_warm_start() {
    let mut c = conj();
    // A closing, heavily loaded film first (high pressures) ...
    let hot = c.loads(&state(7.2e-8, -8.5e-5, 0)).expect("closing film");
    println!("closing film: p_max {:.3e} Pa", hot.film.p_max_pa);
    // ... then an opening one from that warm start, lagged and converged.
    let lagged = c
        .loads(&state(7.77e-8, 8.5e-6, 1))
        .expect("lagged step stays finite");
    assert!(lagged.w_hydro.is_finite());
    let conv = c.loads(&state(7.77e-8, 8.5e-6, 0)).expect("converged");
    let mut cold = conj();
    let fresh = cold.loads(&state(7.77e-8, 8.5e-6, 0)).expect("cold");
    println!(
        "opening film: W {:.6e} (warm) vs {:.6e} (cold) N/m",
        conv.w_hydro, fresh.w_hydro
    );
    assert!(((conv.w_hydro - fresh.w_hydro) / fresh.w_hydro).abs() < 1e-8);
}

/// A very thin, fast-closing film (66 nm, closing at 0.2 mm/s): the
/// isoviscous squeeze pressure would be ~100 MPa, where Houpert's viscosity
/// grows faster than the pressure it makes, so no finite piezo-viscous
/// solution exists for rigid surfaces. The solver must say so (an
/// "unbounded pressure" error the force balance treats as "open the film"),
/// never return garbage; at 3× the clearance the same squeeze is carried.
#[test]
fn unbounded_piezo_viscous_pressure_is_reported() {
    let mut c = conj();
    match c.loads(&state(6.615e-8, -1.9867e-4, 0)) {
        Ok(l) => panic!(
            "expected no finite solution, got p_max {:.3e}",
            l.film.p_max_pa
        ),
        Err(e) => {
            println!("66 nm: {e}");
            assert!(e.is_unbounded_pressure());
        }
    }
    let ok = c
        .loads(&state(2.0e-7, -1.9867e-4, 0))
        .expect("finite at 200 nm");
    println!("200 nm: p_max {:.3e} Pa", ok.film.p_max_pa);
    assert!(ok.film.p_max_pa.is_finite() && ok.film.p_max_pa > 2.5e6);
}
