//! Modal superposition vs the full-model static solve (brief item 6): a
//! self-equilibrated load f(θ) = f0 (cos 2θ + c cos θ) on the gapped ring
//! (c chosen so Σ ℓ_j f_j cos θ_j = 0; Σ ℓ_j f_j sin θ_j = 0 by symmetry),
//! applied as a step and held, with heavy modal damping (ζ = 1) so the
//! response settles to the quasi-static state q_i = F_i/ω_i². With 3 rigid
//! and 16 flexible modes the station deflection must equal `static_solve`'s
//! to within the modal-truncation error (static contributions of the
//! discarded modes fall like 1/ω_i²); the brief asks for "a few %", the test
//! uses 1 %.

use super::common;

use common::gapped_ring;
use ringlab::physics::ring::{Closure, ModalRing, RingModel};

#[test]
fn settled_modal_response_matches_static_solve() {
    let model = RingModel::new(gapped_ring(), Closure::Gapped, 72).expect("valid ring");
    let theta = model.stations().to_vec();
    let ell = model.tributary_lengths_m().to_vec();
    let f0 = 500.0; // N/m
    let a: f64 = (0..theta.len())
        .map(|j| ell[j] * (2.0 * theta[j]).cos() * theta[j].cos())
        .sum();
    let b: f64 = (0..theta.len())
        .map(|j| ell[j] * theta[j].cos().powi(2))
        .sum();
    let c = -a / b;
    let load: Vec<f64> = theta
        .iter()
        .map(|t| f0 * ((2.0 * t).cos() + c * t.cos()))
        .collect();

    let stat = model.static_solve(&load).expect("static solve");
    let net = stat.net_force_n[0].hypot(stat.net_force_n[1]);
    println!("correction c = {c:.3e}, net force of the load {net:.3e} N");
    assert!(net < 1e-12 * f0, "load not self-equilibrated: {net} N");

    let modes = model.lowest_modes(16).expect("modes");
    let ring = ModalRing::new(&model, &modes, 16, 1.0).expect("modal ring");
    let n = ring.n_stations();
    let zeros = vec![0.0; n];
    let mut state = ring.rest_state();
    let mut next = ring.rest_state();
    let mut ws = ring.workspace();
    // 50 ms ≫ 1/(ζ ω_1) = 0.95 ms for the 167.5 Hz first flexible mode.
    let dt = 2.5e-5;
    for _ in 0..2000 {
        ring.step_into(&state, dt, &load, &zeros, &zeros, &mut ws, &mut next)
            .expect("step");
        std::mem::swap(&mut state, &mut next);
    }
    let u = ring.radial_displacement_at_stations(&state).expect("u");
    let umax = stat.radial_m.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let err = u
        .iter()
        .zip(&stat.radial_m)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    let rigid = state.q[..3].iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    println!(
        "max |u_static| = {umax:.6e} m, max |u_modal − u_static| = {err:.3e} m ({:.3e} relative); max |q_rigid| = {rigid:.1e}",
        err / umax
    );
    assert!(err < 0.01 * umax, "modal {err} vs static {umax}");
}
