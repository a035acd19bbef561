//! Foundation stiffness on the complete ring (brief item 6): a uniform
//! radial foundation k (N/m²) and a load f0 cos nθ. For u = U cos nθ,
//! w = W sin nθ Lang's static equations with the foundation reduce to the
//! 2 × 2 system (a = EA/R², c = EI/R⁴)
//!
//!   [a + c n⁴ + k, a n + c n³; a n + c n³, (a + c) n²] [U; W] = [f0; 0],
//!
//! whose closed form is U = f0 / (K_n + k) with the static modal stiffness
//! K_n = a c (n² − 1)²/(a + c) (→ E I (n² − 1)²/R⁴ inextensible). The
//! modal ring (3 rigid + 16 flexible, ζ = 1, load held until settled) must
//! reproduce U from the projected foundation Φᵀ diag(k ℓ) Φ. The one
//! visible difference is modal truncation: the n-th extensional mode
//! (≈ 20 kHz and up, not among the 16 retained) carries a static share
//! ≈ α (n² − 1)² n²/(n² + 1)² of U, α = I/(AR²) = 4.8e-4: measured −1.7e-4
//! (n = 2) to −3.6e-4 (n = 4) at k = 0, less with the foundation (which
//! stiffens only the bending mode). FE discretisation is < 1e-5. Tolerance
//! 1e-3.

use super::common;

use common::{complete_ring, COMPLETE};
use ringlab::physics::ring::{ModalRing, RingModel};

fn settled_amplitude(ring: &ModalRing, theta: &[f64], n: usize, f0: f64, k: f64) -> f64 {
    let ns = ring.n_stations();
    let nf = n as f64;
    let load: Vec<f64> = theta.iter().map(|t| f0 * (nf * t).cos()).collect();
    let kf = vec![k; ns];
    let cf = vec![0.0; ns];
    let mut state = ring.rest_state();
    let mut next = ring.rest_state();
    let mut ws = ring.workspace();
    // 20 ms ≫ 1/(ζ ω) = 0.06 ms for the n = 3 mode (2.9 kHz).
    for _ in 0..1000 {
        ring.step_into(&state, 2e-5, &load, &kf, &cf, &mut ws, &mut next)
            .expect("step");
        std::mem::swap(&mut state, &mut next);
    }
    let u = ring.radial_displacement_at_stations(&state).expect("u");
    let num: f64 = u.iter().zip(theta).map(|(u, t)| u * (nf * t).cos()).sum();
    let den: f64 = theta.iter().map(|t| (nf * t).cos().powi(2)).sum();
    num / den
}

#[test]
fn uniform_foundation_adds_to_modal_stiffness() {
    let g = complete_ring();
    let model = RingModel::new(g, COMPLETE, 72).expect("valid ring");
    let modes = model.lowest_modes(16).expect("modes");
    let ring = ModalRing::new(&model, &modes, 16, 1.0).expect("modal ring");
    let theta = model.stations().to_vec();
    let r = g.centroid_radius_m;
    let a = g.youngs_modulus_pa * g.area_m2() / (r * r);
    let c = g.youngs_modulus_pa * g.second_moment_m4() / r.powi(4);
    let f0 = 100.0;
    for n in [2_usize, 3, 4] {
        let nf = n as f64;
        let kn = a * c * (nf * nf - 1.0).powi(2) / (a + c);
        for k in [0.0, kn, 10.0 * kn] {
            let exact = f0 / (kn + k);
            let got = settled_amplitude(&ring, &theta, n, f0, k);
            let rel = got / exact - 1.0;
            println!(
                "n = {n}, K_n = {kn:.4e} N/m², k = {k:.4e}: U = {got:.6e} m, closed form {exact:.6e} m ({rel:+.2e})"
            );
            assert!(rel.abs() < 1e-3, "n = {n}, k = {k}: {got} vs {exact}");
        }
    }
}
