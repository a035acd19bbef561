//! Benchmark of the mass-conserving film (docs/model.md §12.5): an
//! oscillating squeeze film between sliding parallel plates, with rupture
//! and reformation every cycle, against its JFO moving-boundary solution.
//!
//! # The problem
//!
//! Parallel plates of width L at a uniform gap h(t) = h_m (1 + ε cos ωt),
//! the liner sliding at U > 0 (the inlet is the top edge, x = 0 here),
//! both edges at the ambient pressure p_a, which is also the cavity's
//! pressure; isoviscous, incompressible oil, flooded inlet. This is the
//! class of test that Optasanu and Bonneau (2000, J. Tribol. 122:162–169)
//! and Ausas, Jai and Buscaglia (2009, J. Tribol. 131:031702) use to
//! validate mass-conserving algorithms in pure squeeze: a uniform gap
//! leaves no wedge term, so everything the film does comes from the
//! squeeze and the film fraction's transport. Their published figures are
//! not reproduced here; the JFO solution of this case is derived below
//! and integrated independently of the solver.
//!
//! # Its JFO solution
//!
//! - **Separation (ḣ > 0).** A full film between p(0) = p_a and a rupture
//!   boundary (p = p_a, p′ = 0) would have p″ = 12 μ ḣ/h³ > 0, hence
//!   p < p_a: the whole film ruptures at once when ḣ turns positive. In
//!   the cavity the oil content q = θ h is carried at U/2 unchanged
//!   (∂q/∂t + (U/2) ∂q/∂x = 0); the flooded inlet feeds q = h(t_in).
//! - **Approach (ḣ < 0).** A full film grows from the inlet. Behind the
//!   reformation front x_f, p = p_a + (6 μ ḣ/h³) x (x − x_f), so the load
//!   is W = ∫(p − p_a) dx = −μ ḣ x_f³/h³ and the flow at the front is
//!   U h/2 − ḣ x_f/2. The oil balance across the moving front, with q_c
//!   the cavity's content just ahead of it, gives
//!   ẋ_f = U/2 − ḣ x_f / (2 (h − q_c)).
//!   It starts self-similarly, x_f = k U s with (k − ½)(k − 1) = ¼ (s the
//!   time since the approach began), and holds x_f = L once the front
//!   reaches the outlet.
//!
//! The reference integrates this ODE by RK4 with q_c traced back along the
//! cavity's characteristics to the inlet or to the last rupture.

use ringlab::physics::lubricant::{Lubricant, RheologyAt};
use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};
use std::f64::consts::PI;

const L: f64 = 1.15e-3;
const U: f64 = 5.0;
const H_MEAN: f64 = 2e-6;
const EPS: f64 = 0.5;
const FREQ_HZ: f64 = 2000.0;
const P_A: f64 = 1e5;
const ETA: f64 = 0.010;

fn period() -> f64 {
    1.0 / FREQ_HZ
}

fn gap(t: f64) -> f64 {
    H_MEAN * (1.0 + EPS * (2.0 * PI * FREQ_HZ * t).cos())
}

fn gap_rate(t: f64) -> f64 {
    -H_MEAN * EPS * 2.0 * PI * FREQ_HZ * (2.0 * PI * FREQ_HZ * t).sin()
}

fn rheology() -> RheologyAt {
    Lubricant {
        viscosity_pa_s: ETA,
        density_kg_m3: 850.0,
        reference_temp_k: 373.15,
        pressure_viscosity_1_pa: 2e-8,
        temperature_viscosity_1_k: 0.04,
        thermal_expansion_1_k: 6.4e-4,
    }
    .at_temperature(373.15)
}

/// The JFO solution: the front's history in each approach half-cycle and
/// the ruptures (time, extent of the full film that ruptured).
struct Reference {
    /// (time, front position) samples of each approach, in order.
    fronts: Vec<Vec<(f64, f64)>>,
    ruptures: Vec<(f64, f64)>,
}

impl Reference {
    /// `cycles` cycles from a full film at t = 0 (h at its largest), each
    /// approach integrated in `steps` RK4 steps.
    fn new(cycles: usize, steps: usize) -> Self {
        let t_half = 0.5 * period();
        // The first approach keeps the initial full film: x_f = L.
        let mut me = Self {
            fronts: vec![vec![(0.0, L), (t_half, L)]],
            ruptures: vec![(t_half, L)],
        };
        let k_start = (1.5 + 1.25f64.sqrt()) / 2.0;
        for c in 1..cycles {
            let t_a = c as f64 * period();
            let last = me.ruptures.len() - 1;
            let rhs = |me: &Self, t: f64, x: f64| {
                let q = me.cavity_content(x, t, last);
                0.5 * U - gap_rate(t) * x / (2.0 * (gap(t) - q))
            };
            let s0 = 1e-6 * period();
            let (mut t, mut x) = (t_a + s0, k_start * U * s0);
            let dt = (t_half - s0) / steps as f64;
            let mut path = vec![(t_a, 0.0), (t, x)];
            for _ in 0..steps {
                if x >= L {
                    t += dt;
                    path.push((t, L));
                    continue;
                }
                let k1 = rhs(&me, t, x);
                let k2 = rhs(&me, t + 0.5 * dt, x + 0.5 * dt * k1);
                let k3 = rhs(&me, t + 0.5 * dt, x + 0.5 * dt * k2);
                let k4 = rhs(&me, t + dt, x + dt * k3);
                let next = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                t += dt;
                x = next.min(L);
                path.push((t, x));
            }
            me.ruptures.push((t_a + t_half, x));
            me.fronts.push(path);
        }
        me
    }

    /// q = θ h at x in the cavity at time t, where rupture `k` is the last
    /// before t.
    fn cavity_content(&self, x: f64, t: f64, k: usize) -> f64 {
        let (t_r, x_r) = self.ruptures[k];
        let x0 = x - 0.5 * U * (t - t_r);
        if x0 < 0.0 {
            gap(t - 2.0 * x / U)
        } else if x0 <= x_r || k == 0 {
            gap(t_r)
        } else {
            self.cavity_content(x0, t_r, k - 1)
        }
    }

    /// Front position at t in approach `c` (linear between the samples).
    fn front(&self, c: usize, t: f64) -> f64 {
        let path = &self.fronts[c];
        let j = path
            .partition_point(|&(s, _)| s < t)
            .clamp(1, path.len() - 1);
        let (t0, x0) = path[j - 1];
        let (t1, x1) = path[j];
        x0 + (x1 - x0) * ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
    }

    /// Film load above ambient (N/m) at t in cycle c: −μ ḣ x_f³/h³ while
    /// the film closes, 0 while it opens.
    fn load(&self, c: usize, t: f64) -> f64 {
        let s = t - c as f64 * period();
        if s >= 0.5 * period() {
            return 0.0;
        }
        let xf = self.front(c, t);
        -ETA * gap_rate(t) * xf.powi(3) / gap(t).powi(3)
    }
}

/// What the solver gives over the last of `cycles` cycles on `n` nodes with
/// `steps` time steps per cycle: (time, load above ambient, front) per
/// step, the largest relative oil-balance error of any step, and the film
/// fraction at three quarters of the last cycle (mid-separation) with its
/// time.
type History = (Vec<(f64, f64, f64)>, f64, (f64, Vec<f64>));
fn solver_history(n: usize, steps: usize, cycles: usize) -> History {
    let mut s = ReynoldsSolver::new(n, L);
    s.set_mass_conserving(true, None);
    let dt = period() / steps as f64;
    let mut out = Vec::new();
    let mut worst_balance: f64 = 0.0;
    let mut snapshot = (0.0, Vec::new());
    for k in 1..=cycles * steps {
        let t = k as f64 * dt;
        let h = vec![gap(t); n];
        // The backward difference, so that h⁰ = h − Δt ∂h/∂t is the last
        // step's gap exactly.
        let squeeze = (gap(t) - gap(t - dt)) / dt;
        let prob = FilmProblem {
            h_m: &h,
            squeeze_m_s: squeeze,
            dsqueeze_dshift_1_s: 1.0 / dt,
            sliding_m_s: U,
            p_top_pa: P_A,
            p_bot_pa: P_A,
            p_cav_pa: P_A,
            rheology: rheology(),
            piezo: false,
            rheology_iterations: 0,
        };
        s.mass_conserving_mut().expect("on").dt_s = dt;
        let sum = s.solve(&prob).expect("the film solves");
        let st = s.mass_conserving().expect("on");
        worst_balance = worst_balance.max(st.balance_error());
        if k > (cycles - 1) * steps {
            // The front: the first node from the inlet that is not full
            // (the film is full from the inlet to there).
            let first_cav = st
                .theta
                .iter()
                .skip(1)
                .position(|&th| th < 1.0)
                .map_or(n - 1, |j| j + 1);
            let front = L * (first_cav as f64 - 0.5).max(0.0) / (n - 1) as f64;
            out.push((t, sum.load_n_per_m - P_A * L, front.min(L)));
        }
        if k == (cycles - 1) * steps + 3 * steps / 4 {
            snapshot = (t, st.theta.clone());
        }
        s.mass_conserving_mut().expect("on").commit();
    }
    (out, worst_balance, snapshot)
}

/// The errors over the last cycle against the reference.
struct Errors {
    /// Relative L2 error of the load.
    load: f64,
    /// Largest error of the front while the film closes (fraction of L).
    front: f64,
    /// Largest error of the film fraction in mid-separation.
    theta: f64,
    /// Largest relative oil-balance error of any step.
    balance: f64,
}

fn errors(n: usize, steps: usize) -> Errors {
    const CYCLES: usize = 3;
    let reference = Reference::new(CYCLES, 20_000);
    let (hist, balance, (t_snap, theta)) = solver_history(n, steps, CYCLES);
    let c = CYCLES - 1;
    let (mut num, mut den, mut front_err): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for &(t, w, xf) in &hist {
        let w_ref = reference.load(c, t);
        num += (w - w_ref).powi(2);
        den += w_ref.powi(2);
        let s = t - c as f64 * period();
        if s < 0.5 * period() {
            front_err = front_err.max((xf - reference.front(c, t)).abs() / L);
        }
    }
    // Mid-separation the whole film is cavitated: θ = q/h with q carried
    // from the inlet and the last rupture (at the interior nodes: the edge
    // nodes hold the flooded edges' θ = 1).
    let last = reference.ruptures.len() - 1;
    let theta_err = theta
        .iter()
        .enumerate()
        .take(n - 1)
        .skip(1)
        .map(|(i, &th)| {
            let x = L * i as f64 / (n - 1) as f64;
            (th - reference.cavity_content(x, t_snap, last) / gap(t_snap)).abs()
        })
        .fold(0.0, f64::max);
    Errors {
        load: (num / den).sqrt(),
        front: front_err,
        theta: theta_err,
        balance,
    }
}

/// The reference is converged: halving its RK4 step moves the front's
/// arrival at the outlet by less than 1e−6 of the period.
#[test]
fn reference_front_is_converged() {
    let arrival = |steps: usize| {
        let r = Reference::new(3, steps);
        let path = &r.fronts[2];
        path.iter()
            .find(|&&(_, x)| x >= L)
            .expect("reaches the outlet")
            .0
    };
    let (a, b) = (arrival(10_000), arrival(20_000));
    assert!(((a - b) / period()).abs() < 1e-6, "{a} vs {b}");
    // The front crosses the face in about 0.31 of the period (a sanity
    // check of the case: it moves for most of the approach).
    let s = (b - 2.0 * period()) / period();
    assert!((0.2..0.45).contains(&s), "arrival at {s} T");
}

/// The solver's load history and reformation front against the JFO
/// solution, on 81 … 321 nodes with the time step refined with the grid
/// (the scheme is first order in both: upwinded film fraction, backward
/// Euler). The oil balance of every step closes to round-off (1e−9: the
/// Thomas solves at a cavitated-node row scale of 1e5).
///
/// Measured: load 1.9, 1.0, 0.51 % and front 3.5, 1.8, 0.93 % of the
/// width on 81, 161, 321 nodes, halving with each doubling as a
/// first-order scheme should. Tolerances: every doubling cuts the load
/// and front errors by at least 1.8 (first order: 2, less a margin for
/// the front's node-sized steps); on 81 nodes, the default grid, the load
/// is within 2.5 % and the front within 4 % of the width; on 321 nodes
/// within 0.7 % and 1.2 %; the film fraction in mid-separation within 0.03
/// at every interior node (measured 0.023, 0.013, 0.007: the upwinded
/// film fraction smears the kink in its profile, where the oil fed in
/// since the rupture meets the ruptured film).
#[test]
fn oscillating_squeeze_matches_the_jfo_solution() {
    let mut last: Option<Errors> = None;
    for (n, steps) in [(81, 400), (161, 800), (321, 1600)] {
        let e = errors(n, steps);
        eprintln!(
            "n {n}: load L2 {:.4}, front {:.4} L, theta {:.4}, balance {:.1e}",
            e.load, e.front, e.theta, e.balance
        );
        assert!(e.balance < 1e-9, "n {n}: oil balance {}", e.balance);
        assert!(e.theta < 0.03, "n {n}: film fraction error {}", e.theta);
        if let Some(prev) = &last {
            assert!(
                prev.load / e.load >= 1.8,
                "n {n}: load {} after {}",
                e.load,
                prev.load
            );
            assert!(
                prev.front / e.front >= 1.8,
                "n {n}: front {} after {}",
                e.front,
                prev.front
            );
        }
        if n == 81 {
            assert!(
                e.load < 0.025 && e.front < 0.04,
                "81 nodes: {} {}",
                e.load,
                e.front
            );
        }
        if n == 321 {
            assert!(
                e.load < 0.007 && e.front < 0.012,
                "321 nodes: {} {}",
                e.load,
                e.front
            );
        }
        last = Some(e);
    }
}
