//! The mass-conserving film on elastic surfaces (docs/model.md §12.3 and
//! §12.5, `physics::reynolds::mass_conserving_elastic`): the stiff limit is
//! the rigid mass-conserving film bit for bit; a flooded, steady film with
//! ambient edges deforms exactly as the Swift–Stieber elastic film does
//! (the same equations where the film is full, the same rupture condition
//! and the same deflection); and the oil balance still closes at every
//! step of a history with rupture and reformation.

use ringlab::physics::asperity::{AsperityModel, GtFunctions};
use ringlab::physics::conjunction::{Conjunction, FrictionLaw, StationState};
use ringlab::physics::face_profile::FaceProfile;
use ringlab::physics::lubricant::{Lubricant, RheologyAt};

const P_AMB: f64 = 101_325.0;

fn steel() -> f64 {
    AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3)
}

fn conj(mass_conserving: bool) -> Conjunction {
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
            composite_modulus_pa: steel(),
            functions: GtFunctions::Polynomial,
        },
        FrictionLaw {
            eyring_stress_pa: 2e6,
            asperity_shear: 0.17,
            shear: ringlab::physics::shear::ShearLaw::Newtonian,
        },
    )
    .with_mass_conserving(mass_conserving, None)
}

fn rheology() -> RheologyAt {
    Lubricant::seed_table1().at_temperature(393.15)
}

fn state(c: f64, u: f64, squeeze: f64, piezo: bool) -> StationState {
    StationState {
        clearance_m: c,
        squeeze_m_s: squeeze,
        dsqueeze_dclearance_1_s: 0.0,
        sliding_m_s: u,
        p_top_pa: P_AMB,
        p_bot_pa: P_AMB,
        p_cav_pa: P_AMB,
        rheology: rheology(),
        piezo,
        rheology_iterations: 0,
    }
}

/// Steady flooded states from thick films to asperity contact, both
/// sliding directions, isoviscous and piezo-viscous.
fn steady_states() -> Vec<StationState> {
    [
        (2e-6, 8.0, true),
        (8e-7, 8.0, true),
        (4e-7, 8.0, true),
        (8e-7, -5.0, true),
        (4e-7, -5.0, true),
        (2.5e-7, 1.0, true),
        (1.5e-7, 0.3, true),
        (1e-7, 0.1, true),
        (8e-7, 3.0, false),
        (3e-7, 3.0, false),
        (1.5e-7, -0.5, false),
    ]
    .iter()
    .map(|&(c, u, piezo)| state(c, u, 0.0, piezo))
    .collect()
}

/// E' = ∞ and an E' so stiff that the deflection is below the coupling's
/// threshold give the rigid mass-conserving film bit for bit.
#[test]
fn stiff_surfaces_are_the_rigid_mass_conserving_film_bitwise() {
    for e in [Some(f64::INFINITY), Some(1e30)] {
        let mut rigid = conj(true);
        let mut stiff = conj(true).with_elastic_modulus(e);
        for (k, st) in steady_states().iter().enumerate() {
            let a = rigid.evaluate(st).expect("rigid");
            let b = stiff.evaluate(st).expect("stiff");
            assert_eq!(a, b, "state {k}, E' = {e:?}");
            assert_eq!(rigid.film().pressure_pa(), stiff.film().pressure_pa());
            assert_eq!(b.film.deflection_m, 0.0);
        }
    }
}

/// Steel surfaces, steady, flooded, ambient edges: where the film is full
/// the mass-conserving equations are the Swift–Stieber ones and the
/// rupture condition is the same, so both elastic solvers must find the
/// same deformed film and pressure. Tolerance 1e−6 of the peak pressure and
/// of the load: the mass-conserving fixed point stops at a film change of
/// 1e−9 of the smallest film and the rheology at 1e−9 of the pressure
/// scale, amplified by the piezo-viscous pressure's steep response to h;
/// the Swift–Stieber coupling converges to 1e−10. The states must deform
/// (the comparison is not vacuous).
#[test]
fn flooded_steady_elastic_film_is_the_swift_stieber_one() {
    let mut ss = conj(false).with_elastic_modulus(Some(steel()));
    let mut mc = conj(true).with_elastic_modulus(Some(steel()));
    let mut deformed = 0;
    for (k, st) in steady_states().iter().enumerate() {
        let a = ss.evaluate(st).expect("Swift–Stieber");
        let b = mc.evaluate(st).expect("mass-conserving");
        let peak = a.film.p_max_pa - P_AMB;
        let worst = ss
            .film()
            .pressure_pa()
            .iter()
            .zip(mc.film().pressure_pa())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "state {k}: defl {:.3e} / {:.3e} m, p {worst:.3e} of {peak:.3e} Pa",
            a.film.deflection_m, b.film.deflection_m
        );
        assert!(worst <= 1e-6 * peak, "state {k}: {worst} Pa of {peak}");
        let dw = (a.w_hydro - b.w_hydro).abs() / (a.w_hydro - P_AMB * 1.15e-3).abs();
        assert!(dw <= 1e-6, "state {k}: load {} vs {}", a.w_hydro, b.w_hydro);
        let dd = (a.film.deflection_m - b.film.deflection_m).abs();
        assert!(
            dd <= 1e-6 * a.film.deflection_m.max(1e-15),
            "state {k}: deflection"
        );
        if b.film.deflection_m > 1e-3 * st.clearance_m {
            deformed += 1;
        }
    }
    assert!(deformed >= 6, "{deformed} states deform");
}

/// A squeeze–slide history on steel surfaces: the film closes into
/// asperity contact and opens, the sliding reverses, cavities open and
/// reform; the oil balance (in − out − storage) of every step closes to
/// 1e−10 of the flows (the node equations telescope whatever the film),
/// and the surfaces deform during it. (The history stays above 0.3 µm:
/// at a prescribed clearance a faster closing film has no finite
/// piezo-viscous solution on rigid surfaces either; a force balance opens
/// the clearance instead.)
#[test]
fn elastic_oil_balance_closes_every_step() {
    let mut mc = conj(true).with_elastic_modulus(Some(steel()));
    let dt = 1e-5;
    mc.set_time_step(dt);
    let mut c: f64 = 1.2e-6;
    let (mut deformed, mut reformed, mut prev_cav) = (0, false, 0);
    for k in 0..200 {
        let t = k as f64 * dt;
        let squeeze = -1.5e-3 * (2.0 * std::f64::consts::PI * 500.0 * t).sin();
        let u = 6.0 * (2.0 * std::f64::consts::PI * 250.0 * t).cos();
        c = (c + dt * squeeze).max(3e-7);
        let mut st = state(c, u, squeeze, true);
        st.dsqueeze_dclearance_1_s = 1.0 / dt;
        let l = mc
            .evaluate(&st)
            .unwrap_or_else(|e| panic!("step {k} at c = {c:e}: {e}"));
        let (top, bottom, storage, _) = mc.oil_flows().expect("mass-conserving");
        // Against the flows, or 1e−4 kg/(m·s) (a fiftieth of the oil the
        // sliding carries, ρ U h ≈ 5e−3) at a reversal, where all three
        // vanish.
        let scale = top.abs().max(bottom.abs()).max(storage.abs()).max(1e-4);
        assert!(
            (top - bottom - storage).abs() <= 1e-10 * scale,
            "step {k}: balance {} of {scale}",
            top - bottom - storage
        );
        if l.film.deflection_m > 0.0 {
            deformed += 1;
        }
        let cav = l.film.cavitated_nodes;
        reformed |= cav < prev_cav;
        prev_cav = cav;
        mc.commit_step();
    }
    assert!(deformed >= 20, "{deformed} steps deform");
    assert!(reformed, "a cavity reforms");
}
