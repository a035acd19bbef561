//! The two options of the modal ring the coupled film model uses:
//!
//! - Newmark's dissipative member (γ = ½ + α, β = (1 + α)²/4; Hughes, *The
//!   Finite Element Method*, §9.1): for a free undamped mode its
//!   amplification matrix has the spectral radius ρ(ω Δt) of the closed
//!   form below, < 1 for α > 0, so a mode the step cannot resolve
//!   (ω Δt ≫ 1) decays instead of ringing; α = 0 keeps energy
//!   (energy_conservation.rs). Checked: the energy's mean decay rate per
//!   step over 50 steps, (E₅₀/E₀)^(1/100), matches ρ within 0.5 % (the
//!   energy norm is not the one in which the amplification matrix is
//!   normal, so E oscillates by a bounded factor about ρ²ⁿ; its 100th root
//!   is within a fraction of a per cent), and the velocity helper
//!   `newmark_velocity` agrees with the step's own update to round-off.
//! - The mean-radial-motion constraint: ū = Σ ℓ_j u_j / Σ ℓ_j stays zero to
//!   round-off under a uniform load (which otherwise would open the gapped
//!   ring's gap), and a load with no mean on the complete ring gives the
//!   same response with and without it.

use super::common;

use common::{complete_ring, gapped_ring};
use ringlab::physics::ring::{Closure, ModalRing, RingModel};

/// Spectral radius of the undamped Newmark amplification matrix at
/// Ω = ω Δt (Hughes §9.1.2): its eigenvalues λ solve λ² − 2 A₁ λ + A₂ = 0
/// with a = 1 + β Ω², A₁ = 1 − (γ + ½) Ω² / (2a) (half its trace) and
/// A₂ = 1 − (γ − ½) Ω² / a (its determinant).
fn spectral_radius(alpha: f64, omega_dt: f64) -> f64 {
    let gamma = 0.5 + alpha;
    let beta = 0.25 * (1.0 + alpha) * (1.0 + alpha);
    let o2 = omega_dt * omega_dt;
    let a = 1.0 + beta * o2;
    let a1 = 1.0 - 0.5 * (gamma + 0.5) * o2 / a;
    let a2 = 1.0 - (gamma - 0.5) * o2 / a;
    let disc = a1 * a1 - a2;
    if disc < 0.0 {
        a2.sqrt()
    } else {
        (a1.abs() + disc.sqrt()).max((a1.abs() - disc.sqrt()).abs())
    }
}

#[test]
fn dissipative_newmark_damps_unresolved_modes_at_the_closed_form_rate() {
    let model = RingModel::new(gapped_ring(), Closure::Gapped, 36).expect("ring");
    let modes = model.lowest_modes(16).expect("modes");
    let alpha = 0.1;
    let ring = ModalRing::new(&model, &modes, 16, 0.0)
        .and_then(|r| r.with_numerical_dissipation(alpha))
        .expect("modal ring");
    let n = ring.n_stations();
    let m = ring.n_modes();
    let zeros = vec![0.0; n];
    // The highest retained mode alone, displaced, at a step it cannot
    // resolve.
    let i = m - 1;
    let omega = ring.angular_frequencies_rad_s()[i];
    let dt = 10.0 / omega;
    let mut q = vec![0.0; m];
    q[i] = 1e-6;
    let mut state = ring
        .initial_state(&q, &vec![0.0; m], &zeros, &zeros, &zeros)
        .expect("initial");
    let mut next = ring.rest_state();
    let mut ws = ring.workspace();
    let energy = |s: &ringlab::physics::ring::ModalState| {
        ring.strain_energy_j(s).expect("U") + ring.kinetic_energy_j(s).expect("T")
    };
    let e0 = energy(&state);
    let steps = 50;
    let mut u0 = vec![0.0; n];
    let mut v0 = vec![0.0; n];
    let mut a0 = vec![0.0; n];
    let mut u1 = vec![0.0; n];
    let mut v1 = vec![0.0; n];
    let mut worst_velocity = 0.0_f64;
    for _ in 0..steps {
        ring.radial_displacement_into(&state, &mut u0).expect("u");
        ring.radial_velocity_into(&state, &mut v0).expect("v");
        ring.radial_acceleration_into(&state, &mut a0).expect("a");
        ring.step_into(&state, dt, &zeros, &zeros, &zeros, &mut ws, &mut next)
            .expect("step");
        ring.radial_displacement_into(&next, &mut u1).expect("u");
        ring.radial_velocity_into(&next, &mut v1).expect("v");
        let vmax = v1.iter().map(|v| v.abs()).fold(1e-30, f64::max);
        for j in 0..n {
            let (v, _) = ring.newmark_velocity(dt, u1[j], u0[j], v0[j], a0[j]);
            worst_velocity = worst_velocity.max((v - v1[j]).abs() / vmax);
        }
        std::mem::swap(&mut state, &mut next);
    }
    let ratio = energy(&state) / e0;
    let rho = spectral_radius(alpha, omega * dt);
    let rate = ratio.powf(0.5 / steps as f64);
    println!(
        "ω Δt = {:.1}: ρ = {rho:.4}, energy after {steps} steps {ratio:.4e}, decay per step {rate:.4}; \
         velocity helper vs step: {worst_velocity:.1e}",
        omega * dt
    );
    assert!(rho < 0.9);
    assert!((rate / rho - 1.0).abs() < 5e-3, "{rate} vs {rho}");
    assert!(worst_velocity < 1e-10);
    // α = 0 is average acceleration: ρ = 1 at any ω Δt.
    assert!((spectral_radius(0.0, 10.0) - 1.0).abs() < 1e-12);
}

fn mean_u(ring: &ModalRing, u: &[f64]) -> f64 {
    let l = ring.tributary_lengths_m();
    u.iter().zip(l).map(|(a, b)| a * b).sum::<f64>() / l.iter().sum::<f64>()
}

#[test]
fn mean_radial_constraint_holds_the_mean_and_leaves_zero_mean_loads_alone() {
    // A uniform load on the gapped ring: free, it opens the gap (ū grows);
    // constrained, ū stays at round-off.
    let model = RingModel::new(gapped_ring(), Closure::Gapped, 36).expect("ring");
    let modes = model.lowest_modes(16).expect("modes");
    let free = ModalRing::new(&model, &modes, 16, 0.05).expect("modal ring");
    let held = free.clone().without_mean_radial_motion();
    let load = vec![100.0; free.n_stations()]; // N/m outward
    let run = |ring: &ModalRing, load: &[f64]| {
        let k = vec![1e6; ring.n_stations()];
        let zeros = vec![0.0; ring.n_stations()];
        let mut s = ring.rest_state();
        let mut next = ring.rest_state();
        let mut ws = ring.workspace();
        for _ in 0..200 {
            ring.step_into(&s, 1e-5, load, &k, &zeros, &mut ws, &mut next)
                .expect("step");
            std::mem::swap(&mut s, &mut next);
        }
        ring.radial_displacement_at_stations(&s).expect("u")
    };
    let u_free = run(&free, &load);
    let u_held = run(&held, &load);
    let umax = u_free.iter().map(|v| v.abs()).fold(0.0, f64::max);
    println!(
        "uniform load: ū free {:.3e} m, held {:.3e} m (max |u| free {umax:.3e} m)",
        mean_u(&free, &u_free),
        mean_u(&held, &u_held)
    );
    assert!(mean_u(&free, &u_free).abs() > 0.1 * umax);
    assert!(mean_u(&held, &u_held).abs() < 1e-12 * umax);

    // A cos 2θ load on the complete ring has no mean and excites no mean
    // motion: the constraint force is zero and the response unchanged.
    let model = RingModel::new(complete_ring(), Closure::Complete, 36).expect("ring");
    let modes = model.lowest_modes(16).expect("modes");
    let free = ModalRing::new(&model, &modes, 16, 0.05).expect("modal ring");
    let held = free.clone().without_mean_radial_motion();
    let theta = model.stations();
    let load: Vec<f64> = theta.iter().map(|t| 100.0 * (2.0 * t).cos()).collect();
    let a = run(&free, &load);
    let b = run(&held, &load);
    let amax = a.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let diff = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    println!("cos 2θ load, complete ring: max |u| {amax:.3e} m, change {diff:.3e} m");
    assert!(diff < 1e-9 * amax);
}
