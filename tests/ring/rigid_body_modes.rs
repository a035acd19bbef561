//! Rigid-body modes of the free in-plane ring (brief item 4): exactly three
//! (two translations and a rotation) for both the gapped and the complete
//! ring, flagged, at 0 Hz, with K r = 0 to round-off (the trigonometric
//! Hermite element contains cos θ, sin θ exactly), mass-normalised, and a
//! translation whose radial shape is cos θ/√m_ring (m_ring = ρ A R (2π − θ_g),
//! the ring's mass). The first flexible mode is well above 0.

use super::common;

use common::{complete_ring, gapped_ring};
use ringlab::physics::ring::{
    Closure, ModeKind, RigidMotion, RingGeometry, RingModel, N_RIGID_MODES,
};

fn check(g: RingGeometry, closure: Closure) {
    let model = RingModel::new(g, closure, 72).expect("valid ring");
    let modes = model.lowest_modes(4).expect("modes");
    let kinds: Vec<_> = (0..modes.len()).filter_map(|i| modes.kind(i)).collect();
    println!(
        "{closure:?}: kinds {kinds:?}, f = {:?} Hz",
        modes.frequencies_hz()
    );
    assert_eq!(
        &kinds[..N_RIGID_MODES],
        &[
            ModeKind::Rigid(RigidMotion::TranslationX),
            ModeKind::Rigid(RigidMotion::TranslationY),
            ModeKind::Rigid(RigidMotion::Rotation)
        ]
    );
    assert!(kinds[N_RIGID_MODES..]
        .iter()
        .all(|k| *k == ModeKind::Flexible));
    assert!(modes.frequencies_hz()[..3].iter().all(|f| *f == 0.0));
    assert!(modes.frequency_hz(3).is_some_and(|f| f > 100.0));

    let k = model.stiffness_matrix();
    let m = model.mass_matrix();
    let phi = modes.shapes();
    let ndof = model.n_dofs();
    let kmax = (0..ndof).map(|i| k[(i, i)]).fold(0.0, f64::max);
    let kphi = k * phi;
    let mphi = m * phi;
    for r in 0..N_RIGID_MODES {
        let kr = (0..ndof).map(|i| kphi[(i, r)].abs()).fold(0.0, f64::max);
        let rmax = (0..ndof).map(|i| phi[(i, r)].abs()).fold(0.0, f64::max);
        let rel = kr / (kmax * rmax);
        println!("  rigid {r}: max|K r| / (max K_ii · max|r|) = {rel:.2e}");
        // Exact null space: only round-off of the assembly (~1e-16 × the
        // number of contributions per row) remains.
        assert!(rel < 1e-12, "rigid mode {r} has strain energy: {rel}");
    }
    for a in 0..modes.len() {
        for b in 0..modes.len() {
            let d: f64 = (0..ndof).map(|i| phi[(i, a)] * mphi[(i, b)]).sum();
            let expect = if a == b { 1.0 } else { 0.0 };
            assert!((d - expect).abs() < 1e-9, "φ{a}ᵀMφ{b} = {d}");
        }
    }
    let mass = g.mass_per_length_kg_m() * g.centroid_radius_m * g.arc_angle_rad(closure);
    let u0 = modes.radial_shape(0).expect("mode 0");
    let err = model
        .stations()
        .iter()
        .zip(&u0)
        .map(|(t, u)| (u * mass.sqrt() - t.cos()).abs())
        .fold(0.0, f64::max);
    println!("  ring mass {mass:.6e} kg, max |u_Tx √m − cos θ| = {err:.2e}");
    assert!(err < 1e-9, "translation shape off by {err}");
}

#[test]
fn gapped_ring_has_three_exact_rigid_modes() {
    check(gapped_ring(), Closure::Gapped);
}

#[test]
fn complete_ring_has_three_exact_rigid_modes() {
    check(complete_ring(), Closure::Complete);
}
