//! Elastic surfaces in the film solve: the limit E' → ∞ (and the option
//! off) reproduces the rigid-surface solver exactly (bitwise), over a
//! sequence of warm-started evaluations that covers isoviscous and
//! piezo-viscous films, converged and lagged rheology, cavitation and
//! squeeze. The rigid path itself is checked against closed forms by
//! `reynolds_closed_forms`, `reynolds_cavitation` and `reynolds_grid`.

use ringlab::physics::asperity::{AsperityModel, GtFunctions};
use ringlab::physics::conjunction::{Conjunction, FrictionLaw, StationLoads, StationState};
use ringlab::physics::face_profile::FaceProfile;
use ringlab::physics::lubricant::Lubricant;

fn conj() -> Conjunction {
    let b = 1.15e-3;
    Conjunction::new(
        81,
        b,
        &FaceProfile::Parabolic {
            crown_m: 8e-6,
            offset_m: 0.1e-3,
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

/// A sequence of states: clearances from thick to thin (asperity contact),
/// sliding both ways, closing and opening squeeze, isoviscous and
/// piezo-viscous, converged and lagged rheology.
fn states() -> Vec<StationState> {
    let rheology = Lubricant::seed_table1().at_temperature(393.15);
    let mut out = Vec::new();
    for (k, &c) in [3e-6, 1e-6, 6e-7, 4e-7, 2.5e-7, 8e-7, 2e-6]
        .iter()
        .enumerate()
    {
        for &(u, sq) in &[(5.0, -2e-4), (-3.0, 1e-4), (0.2, -3e-4)] {
            out.push(StationState {
                clearance_m: c,
                squeeze_m_s: sq,
                dsqueeze_dclearance_1_s: 2.4e4,
                sliding_m_s: u,
                p_top_pa: 3.0e6,
                p_bot_pa: 101_325.0,
                p_cav_pa: 0.0,
                rheology,
                piezo: k % 3 != 2,
                rheology_iterations: k % 2,
            });
        }
    }
    out
}

fn run(mut c: Conjunction) -> Vec<(StationLoads, Vec<f64>, Vec<f64>)> {
    states()
        .iter()
        .enumerate()
        .map(|(k, st)| {
            let l = c.evaluate(st).unwrap_or_else(|e| panic!("state {k}: {e}"));
            (
                l,
                c.film().pressure_pa().to_vec(),
                c.film_thickness_m().to_vec(),
            )
        })
        .collect()
}

/// E' = ∞ (and an E' so stiff that the deflection is below round-off of
/// the film) gives the rigid solver's results bit for bit: the cheap
/// deflection bound is then below the threshold and the coupling is
/// skipped.
#[test]
fn stiff_surfaces_are_the_rigid_solver_bitwise() {
    let rigid = run(conj());
    assert_eq!(rigid.len(), 21);
    for e in [None, Some(f64::INFINITY), Some(1e30)] {
        let elastic = run(conj().with_elastic_modulus(e));
        for (k, (a, b)) in rigid.iter().zip(&elastic).enumerate() {
            assert_eq!(a.0, b.0, "state {k}, E' = {e:?}: loads differ");
            assert_eq!(a.1, b.1, "state {k}, E' = {e:?}: pressures differ");
            assert_eq!(a.2, b.2, "state {k}, E' = {e:?}: films differ");
            assert_eq!(b.0.film.deflection_m, 0.0);
        }
    }
}

/// With the steel modulus the same states do deform (the test above is not
/// vacuous). The clearance is the rigid-body approach: the film pressure
/// only pushes the surfaces apart (δ ≥ 0, §12.3 with the datum at one face
/// width), so the deformed film is nowhere thinner than the rigid-body
/// film c + h_s, and its smallest value is the reported one.
#[test]
fn steel_surfaces_deform_and_open_the_film() {
    let e = AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3);
    let elastic = run(conj().with_elastic_modulus(Some(e)));
    let deformed = elastic
        .iter()
        .filter(|r| r.0.film.deflection_m > 0.0)
        .count();
    println!("{deformed} of {} states deform", elastic.len());
    assert!(deformed >= 5);
    let profile = conj().profile_m().to_vec();
    for ((l, _, h), st) in elastic.iter().zip(states()) {
        let h_min = h.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(l.h_min_m, h_min);
        for (hi, hs) in h.iter().zip(&profile) {
            assert!(*hi >= hs + st.clearance_m, "film {hi} below c + h_s");
        }
    }
}
