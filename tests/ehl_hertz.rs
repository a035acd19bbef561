//! Elastic film, heavily loaded and slow: the pressure tends to Hertz's
//! line contact (Johnson, *Contact Mechanics*, §4.2) for the face's
//! equivalent radius. Symmetric parabolic barrel h_s = c_crown (2x/b)²,
//! R_x = b²/(8 c_crown); for a load w' per unit length and composite
//! modulus E' (1/E' = Σ (1 − ν²)/E):
//!
//! ```text
//! a = √(4 w' R_x/(π E')),   p_max = 2 w'/(π a)
//! ```
//!
//! Isoviscous, incompressible lubricant sliding at 10 mm/s: the film
//! (~2 nm) is negligible against the elastic approach (a²/(2R_x) ≈ 0.5 µm),
//! so the surfaces conform as in dry contact. The clearance that carries
//! w' is found with the load prescribed (`ReynoldsSolver::solve_at_load`:
//! Newton on the film with the load equation bordered on and the clearance
//! an unknown, continued in the load from a lightly loaded film), which
//! is how heavily loaded EHL contacts are solved: the film hardly depends
//! on the load there, so at a fixed clearance the load is too sensitive to
//! it for a bracket to be useful.

mod common_film;

use ringlab::physics::lubricant::{Lubricant, RheologyAt};
use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};
use std::f64::consts::PI;

const PA: f64 = 101_325.0;
const E: f64 = 111.5e9;
const B: f64 = 1.15e-3;
const CROWN: f64 = 8e-6;

#[test]
fn slow_heavy_contact_is_hertzian() {
    let r = B * B / (8.0 * CROWN);
    // Half-width b/8: 106 nodes of the 401-node clustered grid span it.
    let a = B / 8.0;
    let w = PI * E * a * a / (4.0 * r);
    let n = 401;
    let mut s = ReynoldsSolver::clustered(n, B, 0.0);
    let x = s.nodes_m().to_vec();
    s.set_elastic(Some(E), n / 2, None);
    let rheology = Lubricant::seed_table1().at_temperature(383.15);
    let hs: Vec<f64> = x.iter().map(|&v| CROWN * (2.0 * v / B).powi(2)).collect();
    // A trial clearance of 1 µm (the load-prescribed solve shifts it).
    let h: Vec<f64> = hs.iter().map(|v| v + 1e-6).collect();
    fn prob(h: &[f64], rheology: RheologyAt) -> FilmProblem<'_> {
        FilmProblem {
            h_m: h,
            squeeze_m_s: 0.0,
            dsqueeze_dshift_1_s: 0.0,
            sliding_m_s: 1e-2,
            p_top_pa: PA,
            p_bot_pa: PA,
            p_cav_pa: PA,
            rheology,
            piezo: false,
            rheology_iterations: 0,
        }
    }
    // The load of the pressure above ambient is w'.
    let (film, c) = s
        .solve_at_load(&prob(&h, rheology), w + PA * B)
        .expect("load-prescribed elastic film");
    let q: Vec<f64> = s.pressure_pa().iter().map(|p| p - PA).collect();
    assert!(q.iter().all(|v| v.is_finite()));
    // Half-width from the second moment: for Hertz ∫q x² dx / ∫q dx = a²/4.
    let w_num = s.integrate(&q);
    let m2 = s.integrate(
        &q.iter()
            .zip(&x)
            .map(|(v, xx)| v * xx * xx)
            .collect::<Vec<_>>(),
    );
    let a_num = (4.0 * m2 / w_num).sqrt();
    let p_num = q.iter().copied().fold(0.0, f64::max);
    let a_h = (4.0 * w * r / (PI * E)).sqrt();
    let p_h = 2.0 * w / (PI * a_h);
    let (ea, ep) = (a_num / a_h - 1.0, p_num / p_h - 1.0);
    println!(
        "w' {w:.4e} N/m, R_x {r:.4e} m, film c {c:.3e} m: a {a_num:.5e} vs Hertz {a_h:.5e} \
         ({:+.2} %), p_max {p_num:.5e} vs {p_h:.5e} Pa ({:+.2} %), {} Newton steps",
        100.0 * ea,
        100.0 * ep,
        film.elastic_newton_steps
    );
    assert!(((film.load_n_per_m - PA * B) / w - 1.0).abs() < 1e-9);
    // Within 5 %: the film and the discretisation (the √ edges of the
    // Hertz pressure on a first-order node set) cost a few tenths of a per
    // cent here.
    assert!(ea.abs() < 0.05 && ep.abs() < 0.05, "{ea} {ep}");
    // The clearance is the rigid-body approach (the bodies pressed into
    // each other, c < 0). The film is nanometres thin, so the deflection at
    // the centre closes it: c ≈ −δ(0). For the Hertz pressure the half-space
    // approach relative to the datum at distance L (the face width) is
    // δ(0) = (2 w'/(π E')) (ln(2L/a) + ½) (Johnson §2.2 with
    // ∫ √(1 − t²) ln|t| dt = −(π/2)(ln 2 + ½) over [−1, 1]); within 2 %
    // (the pressure's own 5 % tolerance enters δ(0) diluted by the log).
    let h_min = common_film::min_deformed_film(&s);
    let l = x[n - 1] - x[0];
    let approach = 2.0 * w / (PI * E) * ((2.0 * l / a_h).ln() + 0.5);
    let ec = (h_min - c) / approach - 1.0;
    println!(
        "approach −c {:.5e} m vs Hertz {approach:.5e} m ({:+.2} %), film {h_min:.3e} m",
        -c,
        100.0 * ec
    );
    assert!(c < 0.0 && h_min < 0.01 * approach);
    assert!(ec.abs() < 0.02, "{ec}");
}
