//! The mass-conserving (Elrod–Adams / JFO) film of
//! `physics::reynolds::mass_conserving` (docs/model.md §12.5).

mod common_film;

use common_film::problem;
use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};

const B: f64 = 1.15e-3;
const CROWN: f64 = 8e-6;
const P_AMB: f64 = 1e5;

/// Parabolic barrel face of crown 8 µm over half the width, clearance c.
fn film(solver: &ReynoldsSolver, c: f64) -> Vec<f64> {
    solver
        .nodes_m()
        .iter()
        .map(|&x| c + CROWN * (2.0 * x / B).powi(2))
        .collect()
}

fn solver(n: usize) -> ReynoldsSolver {
    ReynoldsSolver::clustered(n, B, 0.0)
}

/// Steady, flooded, no reformation inside the film: the mass-conserving
/// equations are the Swift–Stieber ones where the film is full and the
/// rupture condition is the same complementarity (docs/model.md §12.5), so
/// the pressure agrees to the linear solves' round-off (1e−12 of the peak:
/// both are exact tridiagonal solves of the same rows). Isoviscous and
/// piezo-viscous (the latter converged to 1e−9 of the pressure scale in
/// both solvers, hence 1e−7 there).
#[test]
fn steady_flooded_film_has_the_swift_stieber_pressure() {
    for piezo in [false, true] {
        let mut ss = solver(81);
        let mut mc = solver(81);
        mc.set_mass_conserving(true, None);
        let h = film(&ss, 1e-6);
        let mut prob: FilmProblem<'_> = problem(&h, 8.0, 0.0, P_AMB, P_AMB, P_AMB);
        prob.piezo = piezo;
        let a = ss.solve(&prob).expect("Swift–Stieber");
        let b = mc.solve(&prob).expect("mass-conserving");
        let peak = a.p_max_pa - P_AMB;
        let worst = ss
            .pressure_pa()
            .iter()
            .zip(mc.pressure_pa())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        let tol = if piezo { 1e-7 } else { 1e-12 };
        assert!(
            worst <= tol * peak,
            "piezo {piezo}: {worst} Pa of {peak} Pa"
        );
        assert!(((a.load_n_per_m - b.load_n_per_m) / a.load_n_per_m).abs() <= tol);
        // The divergent half cavitates: the film fraction falls below 1
        // there and is 1 where the film is full.
        let theta = mc.film_fraction();
        assert!(theta.iter().any(|&t| t < 0.9), "a cavitated zone");
        for (t, &cav) in theta.iter().zip(mc.cavitated()) {
            assert!((0.0..=1.0).contains(t));
            if !cav {
                assert_eq!(*t, 1.0);
            }
        }
    }
}

/// Discrete mass balance (in − out − storage) of every step of a
/// squeeze–slide history with rupture and reformation, and summed over it:
/// the node equations telescope, so the balance closes to the linear
/// solve's round-off (1e−10 of the flows).
#[test]
fn the_oil_balance_closes_every_step() {
    let mut mc = solver(81);
    mc.set_mass_conserving(true, None);
    let dt = 1e-5;
    let (mut c, mut sum_in, mut sum_out, mut sum_store) = (1.5e-6, 0.0, 0.0, 0.0);
    let mut reformed = false;
    let mut prev_cav = 0;
    for k in 0..200 {
        let t = k as f64 * dt;
        // The film closes and opens, and the sliding reverses.
        let squeeze = 2e-2 * (2.0 * std::f64::consts::PI * 500.0 * t).cos() * 1e-3 * 50.0;
        let u = 6.0 * (2.0 * std::f64::consts::PI * 250.0 * t).cos();
        c = (c + dt * squeeze).max(2e-7);
        let h = film(&mc, c);
        let mut prob = problem(&h, u, squeeze, P_AMB, P_AMB, P_AMB);
        prob.dsqueeze_dshift_1_s = 1.0 / dt;
        mc.mass_conserving_mut().expect("on").dt_s = dt;
        mc.solve(&prob).expect("solves");
        let st = mc.mass_conserving().expect("on");
        assert!(
            st.balance_error() < 1e-10,
            "step {k}: {}",
            st.balance_error()
        );
        sum_in += st.flow_top_kg_m_s * dt;
        sum_out += st.flow_bottom_kg_m_s * dt;
        sum_store += st.storage_kg_m_s * dt;
        let cav = st.theta.iter().filter(|&&t| t < 1.0).count();
        reformed |= cav < prev_cav;
        prev_cav = cav;
        mc.mass_conserving_mut().expect("on").commit();
    }
    assert!(reformed, "the history reforms a cavitated zone");
    let scale = sum_in.abs().max(sum_out.abs()).max(sum_store.abs());
    assert!(
        (sum_in - sum_out - sum_store).abs() <= 1e-10 * scale,
        "cycle balance {} of {scale}",
        sum_in - sum_out - sum_store
    );
}

/// The clearance at which the film carries `w` (N/m), by bisection.
fn clearance_at_load(supply: Option<f64>, w: f64) -> (f64, usize) {
    let (mut lo, mut hi): (f64, f64) = (5e-8, 2e-5);
    let mut onset = 0;
    for _ in 0..80 {
        let c = (lo * hi).sqrt();
        let mut s = solver(161);
        s.set_mass_conserving(true, supply);
        let h = film(&s, c);
        let prob = problem(&h, 8.0, 0.0, P_AMB, P_AMB, P_AMB);
        let load = s.solve(&prob).expect("solves").load_n_per_m - P_AMB * B;
        onset = s
            .pressure_pa()
            .iter()
            .position(|&p| p > P_AMB * (1.0 + 1e-6))
            .unwrap_or(0);
        if load > w {
            lo = c;
        } else {
            hi = c;
        }
    }
    ((lo * hi).sqrt(), onset)
}

/// Starving the inlet (PHYSICS §12.5: θ h = h_oil at the inlet edge) moves
/// the pressure onset towards the contact and, at a fixed load, thins the
/// film monotonically; a supply thicker than the inlet gap is flooded.
#[test]
fn starvation_moves_the_onset_in_and_thins_the_film() {
    let w = 300.0;
    let (c_flooded, onset_flooded) = clearance_at_load(None, w);
    let (c_thick, _) = clearance_at_load(Some(1e-3), w);
    assert!(((c_thick - c_flooded) / c_flooded).abs() < 1e-9);
    let mut last = (c_flooded, onset_flooded);
    for supply_um in [2.0, 1.0, 0.6, 0.3] {
        let (c, onset) = clearance_at_load(Some(supply_um * 1e-6), w);
        assert!(c < last.0, "{supply_um} µm: film {c} not below {}", last.0);
        assert!(
            onset >= last.1,
            "{supply_um} µm: onset node {onset} before {}",
            last.1
        );
        last = (c, onset);
    }
    assert!(
        last.1 > onset_flooded,
        "the onset moved towards the contact"
    );
}

/// Grid refinement of the starved film (0.5 µm supply, 0.4 µm clearance):
/// the load converges, the error against 1281 nodes shrinking by at least
/// 1.5× per doubling (about first order is expected: the film fraction is
/// upwinded and the meniscus falls between nodes; measured 2.3, 2.5, 3.1)
/// and the change from 321 to 641 nodes below 2 % (measured 0.14 %; the
/// default 81-node grid is 1.2 % from the finest).
#[test]
fn starved_load_converges_under_refinement() {
    let load = |n: usize| {
        let mut s = solver(n);
        s.set_mass_conserving(true, Some(0.5e-6));
        let h = film(&s, 0.4e-6);
        let prob = problem(&h, 8.0, 0.0, P_AMB, P_AMB, P_AMB);
        s.solve(&prob).expect("solves").load_n_per_m - P_AMB * B
    };
    let w: Vec<f64> = [81, 161, 321, 641, 1281].iter().map(|&n| load(n)).collect();
    let reference = w[4];
    let err: Vec<f64> = w[..4].iter().map(|v| (v - reference).abs()).collect();
    for k in 0..3 {
        assert!(err[k] >= 1.5 * err[k + 1], "errors {err:?} (loads {w:?})");
    }
    assert!((w[3] - w[2]).abs() / w[3] < 0.02, "loads {w:?}");
}

/// The numbers of the first `N` non-comment lines of a recorded station
/// state in `tests/data/` (lists in brackets, separated by commas or
/// spaces).
fn recorded_state<const N: usize>(file: &str) -> [Vec<f64>; N] {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("state file");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    std::array::from_fn(|_| {
        lines
            .next()
            .expect("a line of the state")
            .trim_matches(|c| c == '[' || c == ']')
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|v| !v.is_empty())
            .map(|v| v.parse().expect("number"))
            .collect()
    })
}

/// A state where the partition and the piezo-viscous rheology trade places
/// (recorded from the flexible ring on the distorted motored preset near
/// TDC: a zone at the top edge's 25 bar, full or cavitated by a hair as η
/// moves): without holding the partition the rheology's fixed point never
/// converged (0.17 of the pressure scale after 200 iterations). The solve
/// must now converge with the partition held, leave the complementarity
/// broken by at most the stated slack (θ ≤ 1 + 2e−3; a full node at most
/// 2e−3 of the pressure scale below its cavity pressure), and close the
/// oil balance to round-off (1e−10) all the same.
#[test]
fn a_partition_that_trades_places_with_the_rheology_is_held() {
    let [x, h, theta_old, s] = recorded_state::<4>("mc_held_partition_state.txt");
    let mut solver = ReynoldsSolver::with_nodes(x);
    solver.set_mass_conserving(true, None);
    let st = solver.mass_conserving_mut().expect("on");
    st.theta_old.copy_from_slice(&theta_old);
    st.dt_s = s[4];
    let mut prob: FilmProblem<'_> = problem(&h, s[0], s[1], s[2], s[3], 0.0);
    prob.piezo = true;
    let sum = solver
        .solve(&prob)
        .expect("converges with the partition held");
    assert!(sum.load_n_per_m.is_finite() && sum.load_n_per_m > 0.0);
    let st = solver.mass_conserving().expect("on");
    assert!(st.balance_error() < 1e-10, "balance {}", st.balance_error());
    let scale = s[2].max(s[3]);
    for (i, (&th, &cav)) in st.theta.iter().zip(solver.cavitated()).enumerate() {
        if cav {
            assert!(th <= 1.0 + 2e-3, "node {i}: θ = {th}");
        }
    }
    let p_c = s[2].min(s[3]);
    for (i, (&p, &cav)) in solver
        .pressure_pa()
        .iter()
        .zip(solver.cavitated())
        .enumerate()
    {
        if !cav {
            assert!(p >= p_c - 2e-3 * scale, "node {i}: p = {p}");
        }
    }
}

/// A state where the top land's gas stands above any pressure the film can
/// hold (recorded from the flexible ring on the motored preset at 7935 rpm,
/// 1.336 µm supply, 0.31° after TDC: the gap opening slowly, 25 bar at the
/// starved top edge, 1 bar at the starved bottom edge, the oil between the
/// two zones a pad of two nodes). Under the strict rule alone the partition
/// never settled (1842 updates). Under the lenient rule (docs/model.md
/// §12.5, *Cavity pressure*) the gas pushes the oil through: the solve must
/// converge, keep the top zone at the top land's pressure, keep every film
/// fraction in [0, 1] (the pushed face carries the zone node's θ, so it
/// cannot be emptied below 0), and close the oil balance to round-off
/// (1e−10: the same face flux leaves one node and enters the other).
#[test]
fn a_starved_edges_gas_pushes_the_oil_through_and_conserves_it() {
    let [x, h, theta_old, s, t] = recorded_state::<5>("mc_gas_push_state.txt");
    let rheology = ringlab::physics::lubricant::Lubricant {
        viscosity_pa_s: 9.3634e-3,
        density_kg_m3: 806.0,
        reference_temp_k: 383.15,
        pressure_viscosity_1_pa: 2e-8,
        temperature_viscosity_1_k: 0.04,
        thermal_expansion_1_k: 6.4e-4,
    }
    .at_temperature(273.15 + t[2]);
    let mut solver = ReynoldsSolver::with_nodes(x);
    solver.set_mass_conserving(true, Some(t[0]));
    let st = solver.mass_conserving_mut().expect("on");
    st.theta_old.copy_from_slice(&theta_old);
    st.dt_s = t[1];
    let mut prob: FilmProblem<'_> = problem(&h, s[1], s[0], s[2], s[3], 0.0);
    prob.rheology = rheology;
    prob.piezo = true;
    let sum = solver.solve(&prob).expect("the lenient rule settles");
    let st = solver.mass_conserving().expect("on");
    assert!(st.balance_error() < 1e-10, "balance {}", st.balance_error());
    assert!(st.theta.iter().all(|&th| (0.0..=1.0 + 1e-12).contains(&th)));
    // The top zone (nodes 1..40, the film thicker than at the pad) holds
    // the top land's gas; the load is at least that over the zone.
    for i in 1..40 {
        assert_eq!(solver.pressure_pa()[i], s[2], "node {i}");
    }
    assert!(
        sum.load_n_per_m > 0.5 * s[2] * 1.15e-3,
        "load {}",
        sum.load_n_per_m
    );
}

/// A starved film whose every interior node is partly filled, one of them
/// nearly full, between a starved top edge at 1.10 bar and a starved
/// bottom edge at 1.013 bar (recorded from the rigid ring on the fired
/// 4000 rpm preset at 2227 rpm with oil transport, 352°). As the clearance
/// closes, that node fills and splits the zone in two. The zone open to
/// both edges carries the gas from one to the other through the layer
/// (1 − θ) h (docs/model.md §12.5, *Cavity pressure*), so that its pressure
/// tends to the split partition's as the node fills: the load must be
/// continuous across the split. With one pressure for the whole zone the
/// load jumped there by 4.6 N/m, 1.4 % of the ring's load, and the force
/// balance had no root. Bisected to 1e−15 of the clearance, the load may
/// differ across the split by the filling node's own share only: its
/// pressure (the oil's, once full; the gas's at mid-resistance, while
/// filling) lies between the edge pressures, so at most (P_top − P_bot)
/// times its control volume, 0.06 N/m here (0.024 N/m found; 4.6 N/m
/// without the rule), a discretisation error that falls with the node
/// spacing (the rest of the top zone's pressure
/// approaches the edge's as the cube of 1 − θ at the filling node). The
/// oil balance closes to 1e−10.
#[test]
fn a_zone_open_to_both_starved_edges_splits_without_a_jump_in_load() {
    let [x, prof, theta_old, sq, s, t] = recorded_state::<6>("mc_through_zone_state.txt");
    let rheology = ringlab::physics::lubricant::Lubricant {
        viscosity_pa_s: 9.2976e-3,
        density_kg_m3: 806.0,
        reference_temp_k: 383.15,
        pressure_viscosity_1_pa: 2e-8,
        temperature_viscosity_1_k: 0.04,
        thermal_expansion_1_k: 6.4e-4,
    }
    .at_temperature(t[2]);
    // (load, any interior node full) at clearance c, from a cold start.
    let at = |c: f64| {
        let h: Vec<f64> = prof.iter().map(|v| c + v).collect();
        let mut solver = ReynoldsSolver::with_nodes(x.clone());
        solver.set_mass_conserving(true, Some(t[0]));
        let st = solver.mass_conserving_mut().expect("on");
        st.theta_old.copy_from_slice(&theta_old);
        st.dt_s = t[1];
        let mut prob: FilmProblem<'_> = problem(&h, s[0], sq[0] * c + sq[1], s[1], s[2], 0.0);
        prob.rheology = rheology;
        prob.piezo = true;
        let sum = solver.solve(&prob).expect("converges");
        let st = solver.mass_conserving().expect("on");
        assert!(st.balance_error() < 1e-10, "balance {}", st.balance_error());
        let n = x.len();
        let full = (1..n - 1).find(|&i| !solver.cavitated()[i]);
        (sum.load_n_per_m, full)
    };
    let (mut lo, mut hi) = (4.000e-7, 4.025e-7);
    assert!(
        at(lo).1.is_some() && at(hi).1.is_none(),
        "the split lies in the bracket"
    );
    while hi - lo > 1e-15 * hi {
        let mid = 0.5 * (lo + hi);
        if at(mid).1.is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let ((w_lo, full), (w_hi, _)) = (at(lo), at(hi));
    let i = full.expect("split");
    let tol = (s[1] - s[2]) * 0.5 * (x[i + 1] - x[i - 1]);
    assert!(
        (w_lo - w_hi).abs() <= tol,
        "load {w_lo} N/m split, {w_hi} N/m open: jump {} > {tol}",
        (w_lo - w_hi).abs()
    );
}
