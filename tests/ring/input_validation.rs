//! Typed errors instead of panics for everything a user controls (brief:
//! "no unwrap/expect/panic on anything a user can influence"): geometry
//! values, closure/gap combinations, element counts, slice lengths,
//! non-finite loads, time step, damping ratio, retained-mode count.

use super::common;

use common::{complete_ring, gapped_ring};
use ringlab::physics::ring::{
    Closure, ModalRing, RingError, RingModel, MAX_ELEMENTS, MIN_ELEMENTS,
};

#[test]
fn bad_geometry_is_rejected() {
    let mut g = gapped_ring();
    g.centroid_radius_m = -1.0;
    let e = RingModel::new(g, Closure::Gapped, 72).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        RingError::NotPositive {
            name: "centroid_radius_m",
            ..
        }
    ));

    let mut g = gapped_ring();
    g.youngs_modulus_pa = f64::NAN;
    let e = RingModel::new(g, Closure::Gapped, 72).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        RingError::NotPositive {
            name: "youngs_modulus_pa",
            ..
        }
    ));

    let mut g = gapped_ring();
    g.radial_thickness_m = 0.1;
    let e = RingModel::new(g, Closure::Gapped, 72).unwrap_err();
    println!("{e}");
    assert!(matches!(e, RingError::ThicknessNotBelowRadius { .. }));

    for bad in [-0.1, 0.5, f64::INFINITY] {
        let mut g = gapped_ring();
        g.gap_angle_rad = bad;
        let e = RingModel::new(g, Closure::Gapped, 72).unwrap_err();
        println!("{e}");
        assert!(matches!(e, RingError::GapAngleOutOfRange { .. }));
    }
    let e = RingModel::new(complete_ring(), Closure::Gapped, 72).unwrap_err();
    println!("{e}");
    assert_eq!(e, RingError::ZeroGapOnGappedRing);
    let e = RingModel::new(gapped_ring(), Closure::Complete, 72).unwrap_err();
    println!("{e}");
    assert!(matches!(e, RingError::GapOnCompleteRing { .. }));
}

#[test]
fn bad_element_counts_are_rejected() {
    for n in [0, MIN_ELEMENTS - 1, MAX_ELEMENTS + 1, usize::MAX] {
        let e = RingModel::new(gapped_ring(), Closure::Gapped, n).unwrap_err();
        println!("{e}");
        assert!(matches!(e, RingError::ElementCount { found, .. } if found == n));
    }
    assert!(RingModel::new(complete_ring(), Closure::Complete, MIN_ELEMENTS).is_ok());
}

#[test]
fn bad_solver_inputs_are_rejected() {
    let model = RingModel::new(gapped_ring(), Closure::Gapped, 24).expect("valid");
    let n = model.n_stations();
    let e = model.static_solve(&vec![0.0; n - 1]).unwrap_err();
    println!("{e}");
    assert!(matches!(e, RingError::LengthMismatch { .. }));
    let mut load = vec![0.0; n];
    load[3] = f64::NAN;
    let e = model.static_solve(&load).unwrap_err();
    println!("{e}");
    assert_eq!(
        e,
        RingError::NonFinite {
            name: "load_n_per_m",
            index: 3
        }
    );

    let modes = model.lowest_modes(4).expect("modes");
    let e = ModalRing::new(&model, &modes, 5, 0.0).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        RingError::TooManyModes {
            requested: 5,
            available: 4
        }
    ));
    let e = ModalRing::new(&model, &modes, 4, -0.1).unwrap_err();
    println!("{e}");
    assert!(matches!(e, RingError::InvalidDampingRatio { .. }));
    let e = model.lowest_modes(model.n_dofs()).unwrap_err();
    println!("{e}");
    assert!(matches!(e, RingError::TooManyModes { .. }));

    let other = RingModel::new(gapped_ring(), Closure::Gapped, 30).expect("valid");
    let e = ModalRing::new(&other, &modes, 4, 0.0).unwrap_err();
    println!("{e}");
    assert!(matches!(e, RingError::ModeSetMismatch { .. }));

    let ring = ModalRing::new(&model, &modes, 4, 0.02).expect("modal ring");
    let s = ring.rest_state();
    let z = vec![0.0; n];
    for dt in [0.0, -1e-5, f64::NAN] {
        let e = ring.step(&s, dt, &z, &z, &z).unwrap_err();
        println!("{e}");
        assert!(matches!(e, RingError::InvalidTimeStep { .. }));
    }
    let e = ring.step(&s, 1e-5, &z[1..], &z, &z).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        RingError::LengthMismatch {
            name: "load_n_per_m",
            ..
        }
    ));
    let mut short = s.clone();
    short.q.pop();
    let e = ring.step(&short, 1e-5, &z, &z, &z).unwrap_err();
    println!("{e}");
    assert!(matches!(e, RingError::LengthMismatch { .. }));
    // A strongly negative foundation stiffness makes the Newmark matrix
    // indefinite: reported, not a panic or a NaN state.
    let k = vec![-1e12; n];
    let e = ring.step(&s, 1e-3, &z, &k, &z).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        RingError::ModalSystemNotPositiveDefinite { .. }
    ));
}
