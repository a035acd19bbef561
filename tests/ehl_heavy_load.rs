//! A load that a piezo-viscous ring film with rigid surfaces cannot carry
//! at any clearance (thinning the film raises the load only until the
//! Houpert pressure has no finite solution: the rigid solver reports an
//! unbounded pressure, short of the target) is carried once the surfaces
//! deform.
//!
//! The ring face of the shipped presets (b = 1.15 mm, 8 µm barrel, 81
//! clustered nodes, steel on steel), sliding slowly (0.146 m/s), the film
//! closing at a rate that follows the clearance as an implicit time step's
//! does (∂h/∂t = −0.1 mm/s + 2.4e4 1/s · (c − 0.15 µm)), 25 bar on the
//! chamber side. Target: 20 kN/m of film load (the flexible ring's high
//! spot in a distorted bore near firing TDC asks for loads of this order).

use ringlab::physics::asperity::{AsperityModel, GtFunctions};
use ringlab::physics::face_profile::FaceProfile;
use ringlab::physics::lubricant::{Lubricant, RheologyAt};
use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};

const B: f64 = 1.15e-3;
const N: usize = 81;
const TARGET: f64 = 2.0e4;

fn rheology() -> RheologyAt {
    Lubricant::seed_table1().at_temperature(383.15)
}

fn profile(s: &ReynoldsSolver) -> Vec<f64> {
    FaceProfile::Parabolic {
        crown_m: 8e-6,
        offset_m: 0.0,
        face_width_m: B,
    }
    .sample(s.nodes_m())
}

/// The presets' steel ring on a steel liner: E' and the seed's
/// Greenwood–Tripp surface (σ 0.4 µm, ξκσ 0.00369, σ/κ 0.0854).
fn steel_on_steel() -> (f64, AsperityModel) {
    let e = AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3);
    let asperity = AsperityModel {
        sigma_m: 0.4e-6,
        xi_kappa_sigma: 0.00369,
        sigma_over_kappa: 0.0854,
        composite_modulus_pa: e,
        functions: GtFunctions::Polynomial,
    };
    (e, asperity)
}

fn problem(h: &[f64], c: f64) -> FilmProblem<'_> {
    let rate = 2.4e4;
    FilmProblem {
        h_m: h,
        squeeze_m_s: -1e-4 + rate * (c - 1.5e-7),
        dsqueeze_dshift_1_s: rate,
        sliding_m_s: 0.146,
        p_top_pa: 2.525e6,
        p_bot_pa: 101_325.0,
        p_cav_pa: 0.0,
        rheology: rheology(),
        piezo: true,
        rheology_iterations: 0,
    }
}

#[test]
fn load_beyond_the_rigid_limit_is_carried() {
    let (e, asperity) = steel_on_steel();
    let mut rigid = ReynoldsSolver::clustered(N, B, 0.0);
    let hs = profile(&rigid);
    let apex = (0..N).fold(0, |k, i| if hs[i] < hs[k] { i } else { k });
    // Rigid surfaces: the load grows as the film thins until the pressure
    // has no finite solution, well short of the target.
    let mut c = 3e-7;
    let mut rigid_max: f64 = 0.0;
    let c_fail = loop {
        let h: Vec<f64> = hs.iter().map(|v| v + c).collect();
        match rigid.solve(&problem(&h, c)) {
            Ok(f) => rigid_max = rigid_max.max(f.load_n_per_m),
            Err(e) => {
                assert!(e.is_unbounded_pressure(), "{e}");
                break c;
            }
        }
        c *= 0.99;
        assert!(c > 1e-8, "rigid film never failed");
    };
    println!("rigid: largest load {rigid_max:.4e} N/m; no finite pressure from c = {c_fail:.4e} m");
    // The clearance is thinned in 1 % steps: the largest load found is
    // within a few per cent of the rigid film's limit.
    assert!(rigid_max < 0.75 * TARGET);
    // Elastic surfaces (with the asperity pressure deforming them too).
    let mut elastic = ReynoldsSolver::clustered(N, B, 0.0);
    elastic.set_elastic(Some(e), apex, Some(asperity.prepared()));
    let h: Vec<f64> = hs.iter().map(|v| v + 1.5e-7).collect();
    let (film, c) = elastic
        .solve_at_load(&problem(&h, 1.5e-7), TARGET)
        .expect("elastic film at the target load");
    let p = elastic.pressure_pa();
    println!(
        "elastic: load {:.6e} N/m at c = {c:.4e} m, p_max {:.3e} Pa, deflection {:.3e} m",
        film.load_n_per_m, film.p_max_pa, film.deflection_m
    );
    assert!(p.iter().all(|v| v.is_finite()));
    assert!((film.load_n_per_m / TARGET - 1.0).abs() < 1e-9);
    // The clearance is the rigid-body approach (docs/model.md §12.3): the
    // load falls as it grows, also on this heavily loaded, squeezed film,
    // so a clearance-driven force balance can use it. (With the smallest
    // film as the clearance, this film stood on a branch where the load
    // grew with the clearance.)
    assert!(film.dload_dshift < 0.0, "dw/dc {}", film.dload_dshift);
    println!("dw/dc of the loaded film: {:.3e} N/m²", film.dload_dshift);
}

/// Where the load falls with the clearance (dw/dc < 0), the film
/// at a prescribed load and the film at the clearance that load gives are
/// the same solution: the load comes back to 1e−6 (the Newton tolerance
/// of the pressure, 1e−10 of its scale, times the load's sensitivity).
#[test]
fn load_and_clearance_formulations_agree() {
    let e = AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3);
    let mut s = ReynoldsSolver::clustered(N, B, 0.0);
    let hs = profile(&s);
    let apex = (0..N).fold(0, |k, i| if hs[i] < hs[k] { i } else { k });
    s.set_elastic(Some(e), apex, None);
    let w = 6.0e3;
    let h: Vec<f64> = hs.iter().map(|v| v + 1.5e-7).collect();
    let (film, c) = s
        .solve_at_load(&problem(&h, 1.5e-7), w)
        .expect("load-prescribed");
    println!(
        "W {w:.3e} N/m: c {c:.5e} m, dw/dc {:.3e} N/m²",
        film.dload_dshift
    );
    assert!(film.dload_dshift < 0.0);
    let h: Vec<f64> = hs.iter().map(|v| v + c).collect();
    let mut fresh = ReynoldsSolver::clustered(N, B, 0.0);
    fresh.set_elastic(Some(e), apex, None);
    let at_c = fresh.solve(&problem(&h, c)).expect("film at the clearance");
    let rel = at_c.load_n_per_m / w - 1.0;
    println!(
        "film at c: load {:.6e} N/m ({rel:.2e}), dw/dc {:.3e}",
        at_c.load_n_per_m, at_c.dload_dshift
    );
    assert!(rel.abs() < 1e-6);
    assert!((at_c.dload_dshift / film.dload_dshift - 1.0).abs() < 1e-3);
}

/// A heavily loaded film asked for from cold in a short (sub-)step: the
/// squeeze rate tied to the clearance by 1.5/Δt = 3.8e5 1/s (Δt ≈ 4 µs),
/// the rigid-body approach −0.75 µm, sliding at 1.44 m/s (the failing
/// station of a rigid ring on the distorted motored preset near TDC, 46 kN/m).
/// The load continuation that reaches the clearance must not tie the squeeze
/// to its trial clearances (a micrometre away that is a squeeze of 0.4 m/s,
/// a different film, and the path failed): the solution at c does not
/// depend on d(∂h/∂t)/dc, so it must be found, and be the same, with the
/// slope and without it (to the Newton tolerance, 1e−10 of the pressure
/// scale; 1e−8 on the load leaves room for the different paths).
#[test]
fn a_cold_heavily_loaded_film_in_a_short_step_is_found() {
    let (e, asperity) = steel_on_steel();
    let solve = |dsq: f64| {
        let mut s = ReynoldsSolver::clustered(N, B, 0.0);
        let hs = profile(&s);
        let apex = (0..N).fold(0, |k, i| if hs[i] < hs[k] { i } else { k });
        s.set_elastic(Some(e), apex, Some(asperity.prepared()));
        let c = -7.5e-7;
        let h: Vec<f64> = hs.iter().map(|v| v + c).collect();
        let prob = FilmProblem {
            h_m: &h,
            squeeze_m_s: 0.0,
            dsqueeze_dshift_1_s: dsq,
            sliding_m_s: 1.4434,
            p_top_pa: 2.2176e6,
            p_bot_pa: 101_325.0,
            p_cav_pa: 0.0,
            rheology: rheology(),
            piezo: true,
            rheology_iterations: 0,
        };
        let film = s.solve(&prob).map_err(|e| e.to_string());
        let h_min = s
            .deformed_film_m()
            .map(|h| h.iter().copied().fold(f64::INFINITY, f64::min));
        (film, h_min)
    };
    let (tied, h_tied) = solve(3.8e5);
    let (free, h_free) = solve(0.0);
    let tied = tied.expect("film with the squeeze tied to the clearance");
    let free = free.expect("film with the squeeze held");
    println!(
        "load {:.6e} / {:.6e} N/m, h_min {:?} / {:?} m",
        tied.load_n_per_m, free.load_n_per_m, h_tied, h_free
    );
    assert!(tied.load_n_per_m > 4e4, "an EHL film carries it");
    assert!((tied.load_n_per_m / free.load_n_per_m - 1.0).abs() < 1e-8);
    // An EHL film, not a closed contact (Pan–Hamrock gives 0.14 µm here).
    let h = h_tied.expect("elastic surfaces");
    assert!(h > 0.1e-6 && h < 0.2e-6, "h_min {h}");
}

/// The largest load of the squeezed rigid film converges under grid
/// refinement (docs/model.md §4: the face's fluidity is the logarithmic
/// mean of its nodes'): thinned in 0.5 % steps of the clearance, the
/// largest load before the pressure has no finite solution at 81, 161 and
/// 321 nodes lies within 2.5 %, 1 % and 0.5 % of the one at 641 nodes
/// (measured −1.5 %, −0.4 %, −0.07 %; with the arithmetic mean of the
/// viscosity +6.1 % at 81 nodes, with the arithmetic mean of the
/// fluidities +59 %). The 0.5 % steps of the clearance resolve the limit
/// to about 1 % of the load; the bounds add that to the discretisation
/// error.
#[test]
fn the_rigid_films_largest_load_converges_with_the_grid() {
    let largest = |n: usize| {
        let mut s = ReynoldsSolver::clustered(n, B, 0.0);
        let hs = profile(&s);
        let (mut c, mut w_max) = (3e-7_f64, 0.0_f64);
        loop {
            let h: Vec<f64> = hs.iter().map(|v| v + c).collect();
            match s.solve(&problem(&h, c)) {
                Ok(f) => w_max = w_max.max(f.load_n_per_m),
                Err(e) => {
                    assert!(e.is_unbounded_pressure(), "{e}");
                    return w_max;
                }
            }
            c *= 0.995;
            assert!(c > 1e-8, "the rigid film never failed at {n} nodes");
        }
    };
    let fine = largest(641);
    for (n, tol) in [(81, 0.025), (161, 0.01), (321, 0.005)] {
        let w = largest(n);
        println!(
            "{n} nodes: largest load {w:.5e} N/m ({:+.2} % of 641 nodes)",
            100.0 * (w / fine - 1.0)
        );
        assert!(
            (w / fine - 1.0).abs() < tol,
            "{n} nodes: {w:e} against {fine:e}"
        );
    }
}
