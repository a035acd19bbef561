//! Mass-conserving cavitation (Jakobsson–Floberg–Olsson, in Elrod and
//! Adams' film-fraction form) on the rigid-surface film (docs/model.md
//! §12.5).
//!
//! # Equations
//!
//! Unknowns: the pressure p ≥ p_c and the film fraction θ ∈ [0, 1] at every
//! node, with (p − p_c)(1 − θ) = 0 (a node is full, θ = 1, or cavitated,
//! p = p_c), and per control volume V_i (the finite volumes of the
//! Swift–Stieber solver)
//!
//! ```text
//! R_i = F_{i+½} − F_{i−½} + V_i ρ_i (θ_i h_i − θ_i⁰ h_i⁰)/Δt = 0
//! F_{i+½} = −k_{i+½} (p_{i+1} − p_i) + (U/2) (ρh)_{i+½} θ_up(i+½)
//! ```
//!
//! k = ρ h̄³/(12 η Δx) the face conductance (zero between two partly filled
//! nodes, Elrod's switch: the gas between them carries no oil), θ_up the
//! film fraction of the face's upstream node (first-order upwind in θ only), θ⁰ the film fraction
//! at the end of the last accepted step and h⁰ = h − Δt ∂h/∂t the film
//! there (backward Euler). Where every node is full (θ = θ⁰ = 1) these are
//! the Swift–Stieber solver's equations term for term, so a flooded film
//! that never reforms has that solver's pressure.
//!
//! # Solution
//!
//! For a given partition into full nodes (unknown p) and cavitated nodes
//! (unknown θ) the equations are linear and tridiagonal in the mixed
//! unknowns (row i involves nodes i − 1, i and i + 1 only), solved
//! exactly by the Thomas algorithm; the partition is then updated (a full
//! node with p < p_c cavitates, a cavitated node with θ > 1 fills) until it
//! no longer changes, so rupture and reformation come out of the solution.
//! The piezo-viscous rheology (η, ρ at the nodes) is a fixed point around
//! that, converged in every solve. Should the two trade places (a zone at
//! an edge's pressure, full or cavitated by a hair as η moves), the
//! partition is held after 40 rheology iterations and the rheology
//! converged on it; the solve is accepted if the held partition breaks the
//! complementarity by at most 2e−3 (θ above 1, or a full node below its
//! cavity pressure as a fraction of the pressure scale), and otherwise
//! fails. Once half the rheology iterations are spent, a change of 1e−6 of
//! the pressure scale is accepted (slowly contracting steps at GPa
//! pressures).
//!
//! # Starvation
//!
//! With an oil supply h_oil on the liner ahead of the ring, the inlet edge
//! node (upstream: the top edge for U > 0) has θ = min(1, 2 h_oil/h_edge),
//! so the inflow is U ρ h_oil per unit length, the flux of the oil layer
//! the liner carries past the ring at U, instead of a flooded (U/2) ρ
//! h_edge. (θ h = h_oil in the film's Couette form (U/2) θ h would take in
//! half the layer's flux: a ring leaving h_left = q_out/U behind would then
//! lose half the oil at every pass.)
//!
//! # Cavity pressure
//!
//! A cavitated zone that reaches a starved edge of the face (a starved
//! inlet's partly filled zone before the meniscus; the cavity behind the
//! film where the liner's film there is thin) is open to the gas at that
//! edge, so its pressure is the edge's; a cavity enclosed by full film, or
//! reaching a flooded edge (which holds oil, not gas: its oil is drawn in
//! by the cavity), is at p_c, the lower edge's gas pressure
//! min(P_top, P_bot): the cavities of a ring film hold the gas around the
//! ring, not a vacuum. Were a cavity next to a flooded edge at that
//! edge's pressure, the zone would have two admissible solutions, that
//! cavity or a full film just below the edge's pressure drawing its oil,
//! and the piezo-viscous iteration alternated between them. A zone open
//! to both edges, both starved (every interior node partly filled), is a
//! path for the gas from the higher edge pressure to the lower: it flows
//! through the gas layer (1 − θ) h, laminar and isothermal, so that p²
//! falls linearly with the layer's cumulative resistance ∫ dx/((1 − θ)
//! h)³. As a node fills, the layer closes there and the zone tends to the
//! split partition (each part at its own edge's pressure), so the load
//! stays continuous where the zone splits in two; one pressure for the
//! whole zone made it jump by (P_top − P_bot) times the upper part's width,
//! and a force balance had no root there. (A cavity
//! below the edges' gas pressure would draw
//! oil in from an edge by pressure flow alone, oil a starved ring does not
//! have; the Swift–Stieber solver's min(p_cav, P_top, P_bot) allows a
//! lower cavitation pressure, the seed's convention.) Where the edge
//! pressures and p_cav agree, as in a steady flooded film with ambient
//! edges, this is the Swift–Stieber solver's condition.
//!
//! Source: Elrod and Adams (1974), "A computer program for cavitation and
//! starvation problems"; Giacopini, Fowell, Dini and Strozzi (2010),
//! J. Tribol. 132:041702 (the complementarity form); Ausas, Jai and Buscaglia
//! (2009), J. Tribol. 131:031702 (upwinding of the film fraction).

use super::{FilmError, FilmProblem, FilmSummary, ReynoldsSolver, MAX_ACTIVE_SET_STEPS};

/// Rheology fixed-point iterations of one mass-conserving solve.
const MAX_RHEOLOGY_ITERATIONS: usize = 200;
/// The rheology has converged when the pressure moves by less than this
/// fraction of the pressure scale.
const RHEOLOGY_TOL: f64 = 1e-9;
/// Looser acceptance once half the iterations are spent: the slowly
/// contracting, under-relaxed steps of a film at GPa pressures (an
/// elastic contact), whose remaining change (1e−6 of the peak pressure)
/// is far below any load tolerance.
const RHEOLOGY_TOL_LATE: f64 = 1e-6;
/// Rheology iterations after which the partition is held (see
/// `solve_mass_conserving`).
const FREEZE_PARTITION_AFTER: usize = 40;
/// Largest break of the complementarity a held partition may leave: θ at
/// most this far above 1, a full node at most this fraction of the pressure
/// scale below its cavity pressure (a partition degenerate to within the
/// rheology's effect, which at such pressures is a few per cent).
const PARTITION_SLACK: f64 = 2e-3;
/// Partition updates that move every violating node at once; after these,
/// one node per update.
const SINGLE_FLIP_AFTER: usize = 20;
/// Partition updates under the strict rule for the node beyond an edge's
/// cavity (see `mixed_active_set`) before the lenient one.
const STRICT_STEPS: usize = 80;
/// Partition updates of one linear solve, both rules together.
const MAX_PARTITION_STEPS: usize = STRICT_STEPS + MAX_ACTIVE_SET_STEPS;
/// A cavitated node fills where its θ exceeds 1 by more than this.
const FILL_TOL: f64 = 1e-12;

/// The state of the mass-conserving film between solves.
#[derive(Debug, Clone, PartialEq)]
pub struct MassConserving {
    /// Oil film on the liner ahead of the ring (m); None: flooded inlet.
    pub supply_m: Option<f64>,
    /// Length of the current time step (s).
    pub dt_s: f64,
    /// Film fraction at the end of the last accepted step.
    pub theta_old: Vec<f64>,
    /// Film fraction of the last solve.
    pub theta: Vec<f64>,
    /// Cavitated nodes of the last solve.
    cav: Vec<bool>,
    /// Mass flow per unit circumference of the last solve (kg/(m·s)) into
    /// the film at the top edge, out at the bottom edge, and the rate of
    /// change of the oil held in the film.
    pub flow_top_kg_m_s: f64,
    pub flow_bottom_kg_m_s: f64,
    pub storage_kg_m_s: f64,
    /// Inlet edge film fraction of the last solve.
    pub inlet_fraction: f64,
    /// Whether the inlet of the last solve was the top edge (U ≥ 0).
    pub inlet_is_top: bool,
    /// Oil fraction of what flows into the film through each edge face
    /// (top, bottom): 1 where the flow leaves the film or the edge is
    /// flooded, the edge's film fraction h_oil/h_edge where a starved
    /// edge's pressure pushes fluid in (gas with that much oil).
    edge_weight: [f64; 2],
    /// Film fraction of the oil at each edge (top, bottom): 1 flooded,
    /// min(1, 2 h_oil/h_edge) starved.
    edge_fraction: [f64; 2],
    /// The rows of the last partition (lower, diagonal, upper, right-hand
    /// side) and the Thomas algorithm's work and solution.
    a: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: Vec<f64>,
    cp: Vec<f64>,
    dp: Vec<f64>,
    z: Vec<f64>,
    /// Each node's cavity pressure in the current partition (Pa).
    pc: Vec<f64>,
    /// Whether this step's solves hold the first full node beyond a zone
    /// open to a starved edge to p_c only (the lenient rule), instead of to
    /// the zone's pressure (the strict rule). Set where the strict rule's
    /// partition does not settle, and kept until the step is committed: the
    /// edge's gas above any pressure the film between the zones can hold
    /// (a slow ring near a reversal, the top land's gas above the film's),
    /// so that no partition keeps the full nodes at the zone's pressure.
    /// The gas then pushes the oil through: the zone's last node feeds the
    /// full film by pressure flow carrying its film fraction (see
    /// `mixed_active_set`: a bilinear term, linearised by Newton's step
    /// about the last iterate), which vanishes with θ, so that the node is
    /// not emptied below θ = 0. (Restarted
    /// under the strict rule at every rheology iteration, the partition
    /// swapped between the two rules' solutions, and the rheology never
    /// settled.)
    lenient: bool,
    /// The deformed film of the elastic fixed point (m; work array).
    pub(super) film_m: Vec<f64>,
    /// Scratch film of the elastic fixed point (m).
    pub(super) work_m: Vec<f64>,
}

impl MassConserving {
    /// A full film (θ = 1) on `n` nodes, oil supply `supply_m` (None:
    /// flooded).
    pub fn new(n: usize, supply_m: Option<f64>) -> Self {
        Self {
            supply_m,
            dt_s: f64::INFINITY,
            theta_old: vec![1.0; n],
            theta: vec![1.0; n],
            cav: vec![false; n],
            flow_top_kg_m_s: 0.0,
            flow_bottom_kg_m_s: 0.0,
            storage_kg_m_s: 0.0,
            inlet_fraction: 1.0,
            inlet_is_top: true,
            edge_weight: [1.0; 2],
            edge_fraction: [1.0; 2],
            a: vec![0.0; n],
            b: vec![0.0; n],
            c: vec![0.0; n],
            d: vec![0.0; n],
            cp: vec![0.0; n],
            dp: vec![0.0; n],
            z: vec![0.0; n],
            pc: vec![0.0; n],
            lenient: false,
            film_m: Vec::new(),
            work_m: Vec::new(),
        }
    }

    /// Solves rows 1 … n − 2 of the tridiagonal system a/b/c with
    /// right-hand side d (the edge nodes are in d) into z (Thomas); false
    /// at a zero or non-finite pivot.
    fn solve_rows(&mut self) -> bool {
        let n = self.z.len();
        for i in 1..n - 1 {
            let m = self.b[i]
                - if i > 1 {
                    self.a[i] * self.cp[i - 1]
                } else {
                    0.0
                };
            if !(m.abs() > 0.0 && m.is_finite()) {
                return false;
            }
            self.cp[i] = self.c[i] / m;
            self.dp[i] = (self.d[i]
                - if i > 1 {
                    self.a[i] * self.dp[i - 1]
                } else {
                    0.0
                })
                / m;
        }
        for i in (1..n - 1).rev() {
            self.z[i] = self.dp[i]
                - if i < n - 2 {
                    self.cp[i] * self.z[i + 1]
                } else {
                    0.0
                };
        }
        true
    }

    /// Forgets the last partition (every node full), keeping the committed
    /// film fraction.
    pub fn reset_partition(&mut self) {
        self.cav.iter_mut().for_each(|c| *c = false);
        self.theta.iter_mut().for_each(|t| *t = 1.0);
    }

    /// The last solve becomes the state the next step starts from.
    pub fn commit(&mut self) {
        self.theta_old.copy_from_slice(&self.theta);
        self.lenient = false;
    }

    /// Relative closure of the last solve's oil balance: (in − out −
    /// storage) over the largest of the three (0 for no flow).
    pub fn balance_error(&self) -> f64 {
        let r = self.flow_top_kg_m_s - self.flow_bottom_kg_m_s - self.storage_kg_m_s;
        let scale = self
            .flow_top_kg_m_s
            .abs()
            .max(self.flow_bottom_kg_m_s.abs())
            .max(self.storage_kg_m_s.abs());
        if scale > 0.0 {
            (r / scale).abs()
        } else {
            0.0
        }
    }
}

impl ReynoldsSolver {
    /// The mass-conserving film at the problem's film `prob.h_m` (rigid
    /// surfaces), with the state `mc` (film fraction of the last step, time
    /// step, supply); see the module doc.
    pub(super) fn solve_mass_conserving(
        &mut self,
        prob: &FilmProblem<'_>,
        mc: &mut MassConserving,
    ) -> Result<FilmSummary, FilmError> {
        let n = self.n;
        let h = prob.h_m;
        self.check_film(h)?;
        // The cavities hold gas at the lower edge's pressure (see the
        // module doc).
        let p_c = prob.p_top_pa.min(prob.p_bot_pa);
        let scale = prob.p_top_pa.abs().max(prob.p_bot_pa.abs()).max(1.0);
        self.start_pressure(prob);
        // The edges' film fractions (starvation), the inlet's among them.
        let edge_fraction = |j: usize| match mc.supply_m {
            Some(s) => (2.0 * s / h[j]).clamp(0.0, 1.0),
            None => 1.0,
        };
        mc.edge_fraction = [edge_fraction(0), edge_fraction(n - 1)];
        mc.inlet_is_top = prob.sliding_m_s >= 0.0;
        mc.inlet_fraction = mc.edge_fraction[if mc.inlet_is_top { 0 } else { 1 }];
        let mut steps = 0;
        let mut change = 0.0;
        let mut iterations = 0;
        // Under-relaxation of the rheology's fixed point: halved whenever
        // the pressure change grows (a piezo-viscous film near its
        // capacity), so the iteration contracts instead of diverging.
        let mut omega: f64 = 1.0;
        let mut last_change = f64::INFINITY;
        let mut frozen = false;
        for it in 0..MAX_RHEOLOGY_ITERATIONS {
            iterations = it + 1;
            self.update_rheology(prob);
            // (`wedge_upwind` is the elastic coupling's, set by the caller;
            // 0 for rigid surfaces.)
            self.assemble(prob, h, false);
            self.p_old.copy_from_slice(&self.p);
            // A rheology and a partition that keep trading places (a zone
            // whose pressure is an edge's, full or cavitated by a hair as
            // η moves): hold the partition and converge the rheology on it.
            if !frozen && it >= FREEZE_PARTITION_AFTER {
                frozen = true;
                omega = 1.0;
                last_change = f64::INFINITY;
            }
            steps += self.mixed_active_set(prob, mc, p_c, frozen)?;
            change = self
                .p
                .iter()
                .zip(&self.p_old)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / scale.max(self.p.iter().copied().fold(0.0, f64::max));
            let tol = if it >= MAX_RHEOLOGY_ITERATIONS / 2 {
                RHEOLOGY_TOL_LATE
            } else {
                RHEOLOGY_TOL
            };
            // The lenient rule's pushed faces lag the full node's pressure:
            // iterate them to convergence with an isoviscous film too.
            if (!prob.piezo && !mc.lenient) || change < tol {
                break;
            }
            if change > last_change {
                omega = (0.5 * omega).max(1.0 / 16.0);
            }
            last_change = change;
            if omega < 1.0 {
                for i in 1..n - 1 {
                    if !mc.cav[i] {
                        self.p[i] = self.p_old[i] + omega * (self.p[i] - self.p_old[i]);
                    }
                }
            }
        }
        if (prob.piezo || mc.lenient) && change >= RHEOLOGY_TOL_LATE {
            return Err(FilmError::RheologyNotConverged { iterations, change });
        }
        if frozen && self.partition_violation(mc, scale) > PARTITION_SLACK {
            return Err(FilmError::ActiveSetNotConverged { iterations: steps });
        }
        if self.p.iter().any(|v| !v.is_finite()) {
            return Err(FilmError::NonFinite);
        }
        self.have_pressure = true;
        self.mass_flows(prob, mc);
        self.film_fraction.copy_from_slice(&mc.theta);
        for i in 0..n {
            self.active[i] = mc.cav[i];
        }
        let load = self.integrate(&self.p);
        let dload = self.mass_conserving_sensitivity(prob, mc);
        Ok(FilmSummary {
            load_n_per_m: load,
            dload_dshift: dload,
            p_max_pa: self.p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            cavitated_nodes: mc.cav.iter().filter(|&&c| c).count(),
            active_set_steps: steps,
            rheology_iterations: iterations,
            rheology_change: change,
            deflection_m: 0.0,
            elastic_newton_steps: 0,
            dload_dsqueeze: 0.0,
        })
    }

    /// Whether the face between nodes i and i + 1 joins two partly filled
    /// nodes (cavitated, or a starved edge), across which no pressure flow
    /// carries oil.
    fn gas_face(mc: &MassConserving, i: usize, n: usize) -> bool {
        let gas = |j: usize| {
            if j == 0 {
                mc.edge_fraction[0] < 1.0
            } else if j == n - 1 {
                mc.edge_fraction[1] < 1.0
            } else {
                mc.cav[j]
            }
        };
        gas(i) && gas(i + 1)
    }

    /// The gas pressure along a cavitated zone open to both edges (every
    /// interior node partly filled, both edges starved): the gas flows
    /// from the higher edge pressure to the lower through the gas layer
    /// (1 − θ) h the partial film leaves, laminar and isothermal, so that
    /// p² falls linearly with the layer's cumulative resistance
    /// ∫ dx/((1 − θ) h)³ (the face-leakage law of docs/model.md §12.4 in
    /// each interval, with θ the larger of its two nodes'). As one node
    /// fills (θ → 1) its intervals close and the pressure tends to the
    /// upper edge's on one side of it and the lower edge's on the other:
    /// the partition with that node full, so that the load is continuous
    /// where the zone splits in two (a single pressure for the whole zone
    /// made it jump by (P_top − P_bot) times the upper zone's width).
    fn through_zone_pressure(
        &self,
        mc: &MassConserving,
        h: &[f64],
        p_top: f64,
        p_bot: f64,
        pc: &mut [f64],
    ) {
        let n = self.n;
        if p_top == p_bot {
            return;
        }
        let theta = |j: usize| {
            if j == 0 {
                mc.edge_fraction[0]
            } else if j == n - 1 {
                mc.edge_fraction[1]
            } else {
                mc.theta[j]
            }
        };
        // Cumulative resistance from the top edge to each node (1/m²).
        // (1 − θ) is floored at 1e−12 so that a nearly full node's
        // intervals stay finite (their resistance then dominates).
        let mut cum = Vec::with_capacity(n);
        cum.push(0.0);
        for j in 0..n - 1 {
            let open = (1.0 - theta(j).max(theta(j + 1))).max(1e-12);
            let gap = open * 0.5 * (h[j] + h[j + 1]);
            let last = cum[j];
            cum.push(last + self.dxh[j] / (gap * gap * gap));
        }
        let total = cum[n - 1];
        if !total.is_finite() || total <= 0.0 {
            return;
        }
        let (a, b) = (p_top * p_top, p_bot * p_bot);
        for i in 1..n - 1 {
            pc[i] = (a + (b - a) * cum[i] / total).max(0.0).sqrt();
        }
    }

    /// θ at node j: the inlet fraction at the inlet edge, 1 at the other
    /// edge, the unknown or 1 inside.
    fn theta_at(mc: &MassConserving, j: usize, n: usize) -> f64 {
        let inlet = if mc.inlet_is_top { 0 } else { n - 1 };
        if j == inlet {
            mc.inlet_fraction
        } else if j == 0 || j == n - 1 {
            1.0
        } else {
            mc.theta[j]
        }
    }

    /// The partition loop: solve the mixed tridiagonal system, move nodes
    /// between full and cavitated, until the partition holds.
    fn mixed_active_set(
        &mut self,
        prob: &FilmProblem<'_>,
        mc: &mut MassConserving,
        p_c: f64,
        frozen: bool,
    ) -> Result<usize, FilmError> {
        let n = self.n;
        let h = prob.h_m;
        let u2 = 0.5 * prob.sliding_m_s;
        let upwind_left = prob.sliding_m_s >= 0.0;
        let dt = mc.dt_s;
        // A cavitated zone that reaches a starved edge (a starved inlet's
        // partly filled zone, the cavity behind the film) is open to the gas
        // at that edge and takes its pressure; a cavity enclosed by full
        // film, or reaching a flooded edge (oil, not gas), is at p_c.
        let mut pc = std::mem::take(&mut mc.pc);
        // Start from the last partition (warm), the edges always full.
        let [frac_top, frac_bot] = mc.edge_fraction;
        let weights = |p: &[f64]| {
            [
                if p[0] > p[1] { frac_top } else { 1.0 },
                if p[n - 1] > p[n - 2] { frac_bot } else { 1.0 },
            ]
        };
        mc.edge_weight = weights(&self.p);
        for step in 1..=MAX_PARTITION_STEPS {
            pc.iter_mut().for_each(|v| *v = p_c);
            // The zones, and the first full node beyond each: the pressure
            // it would take, were it to empty (it must not fall below the
            // zone's, or it would drain the zone's oil by pressure flow).
            // Should that partition not settle, the first full node is held
            // to p_c only, for the rest of the step (the lenient rule, see
            // `MassConserving::lenient`).
            if step == STRICT_STEPS + 1 {
                mc.lenient = true;
            }
            let strict = !mc.lenient;
            // A flooded edge holds oil, not gas: no cavity is open to it.
            let top_zone = if frac_top < 1.0 { 1..n - 1 } else { 1..1 };
            for i in top_zone {
                if !mc.cav[i] {
                    if strict {
                        pc[i] = prob.p_top_pa;
                    }
                    break;
                }
                pc[i] = prob.p_top_pa;
            }
            let bottom_zone = if frac_bot < 1.0 { 1..n - 1 } else { 1..1 };
            for i in bottom_zone.rev() {
                if !mc.cav[i] {
                    if strict {
                        pc[i] = pc[i].max(prob.p_bot_pa);
                    }
                    break;
                }
                pc[i] = prob.p_bot_pa;
            }
            // A zone open to both starved edges: the gas flows through it.
            let through = frac_top < 1.0 && frac_bot < 1.0 && mc.cav[1..n - 1].iter().all(|&c| c);
            if through {
                self.through_zone_pressure(mc, h, prob.p_top_pa, prob.p_bot_pa, &mut pc);
            }
            for i in 1..n - 1 {
                // No pressure flow between two partly filled nodes (Elrod's
                // switch): the gas between them carries no oil.
                let km = if Self::gas_face(mc, i - 1, n) {
                    0.0
                } else {
                    self.k_half[i - 1]
                };
                let kp = if Self::gas_face(mc, i, n) {
                    0.0
                } else {
                    self.k_half[i]
                };
                let rm = u2 * self.couette_half[i - 1];
                let rp = u2 * self.couette_half[i];
                let vol = self.wgt[i] * self.rho[i];
                // Time term V ρ (θ h − θ⁰ h⁰)/Δt, h⁰ = h − Δt ∂h/∂t.
                let (th_coef, th_const) = if dt.is_finite() {
                    (
                        vol * h[i] / dt,
                        -vol * mc.theta_old[i] * (h[i] - dt * prob.squeeze_m_s) / dt,
                    )
                } else {
                    // Steady: only the squeeze of a full film, V ρ ∂h/∂t.
                    (0.0, vol * prob.squeeze_m_s)
                };
                // Coefficients of p_j and θ_j in R_i.
                // The edge faces' pressure flow carries the edge's oil
                // fraction inwards.
                let km = if i == 1 { km * mc.edge_weight[0] } else { km };
                let kp = if i == n - 2 {
                    kp * mc.edge_weight[1]
                } else {
                    kp
                };
                let mut t_coef = [0.0, th_coef, 0.0];
                if upwind_left {
                    t_coef[1] += rp;
                    t_coef[0] -= rm;
                } else {
                    t_coef[2] += rp;
                    t_coef[1] -= rm;
                }
                // Under the lenient rule a zone's gas pushes its last node's
                // oil into the full film: that face's pressure flow carries
                // the node's film fraction, F = k (p_zone − p_full) θ_zone,
                // linearised about the last iterate (p⁰_full, θ⁰_zone):
                // F ≈ k (p_zone − p⁰_full) θ_zone − k θ⁰_zone (p_full −
                // p⁰_full), Newton's step for the bilinear term, so that
                // the iterate converges quadratically (lagging p_full alone
                // contracted by only ~0.75 per iteration where the pushed
                // pad was wide). The same face flux enters both rows.
                let (mut km, mut kp) = (km, kp);
                let mut p_extra = [0.0; 3];
                let mut c_extra = 0.0;
                if mc.lenient {
                    let zone = |j: usize| j >= 1 && j <= n - 2 && mc.cav[j] && pc[j] > p_c;
                    let full = |j: usize| j >= 1 && j <= n - 2 && !mc.cav[j];
                    let po = &self.p_old;
                    let th0 = &mc.theta;
                    // Face i+½, +F in row i.
                    if zone(i) && full(i + 1) && pc[i] > po[i + 1] {
                        t_coef[1] += kp * (pc[i] - po[i + 1]);
                        p_extra[2] -= kp * th0[i];
                        c_extra += kp * th0[i] * po[i + 1];
                        kp = 0.0;
                    } else if full(i) && zone(i + 1) && pc[i + 1] > po[i] {
                        // F = −k (p_zone − p_full) θ_zone (towards i).
                        t_coef[2] -= kp * (pc[i + 1] - po[i]);
                        p_extra[1] += kp * th0[i + 1];
                        c_extra -= kp * th0[i + 1] * po[i];
                        kp = 0.0;
                    }
                    // Face i−½, −F in row i.
                    if zone(i - 1) && full(i) && pc[i - 1] > po[i] {
                        t_coef[0] -= km * (pc[i - 1] - po[i]);
                        p_extra[1] += km * th0[i - 1];
                        c_extra -= km * th0[i - 1] * po[i];
                        km = 0.0;
                    } else if full(i - 1) && zone(i) && pc[i] > po[i - 1] {
                        t_coef[1] += km * (pc[i] - po[i - 1]);
                        p_extra[0] -= km * th0[i];
                        c_extra += km * th0[i] * po[i - 1];
                        km = 0.0;
                    }
                }
                let p_coef = [-km + p_extra[0], km + kp + p_extra[1], -kp + p_extra[2]];
                let (mut lo, mut di, mut up, mut rhs) = (0.0, 0.0, 0.0, -th_const - c_extra);
                for (slot, j) in [i - 1, i, i + 1].into_iter().enumerate() {
                    let boundary = j == 0 || j == n - 1;
                    let coef = if boundary {
                        // Known p and θ.
                        rhs -= p_coef[slot] * self.p[j] + t_coef[slot] * Self::theta_at(mc, j, n);
                        0.0
                    } else if mc.cav[j] {
                        rhs -= p_coef[slot] * pc[j];
                        t_coef[slot]
                    } else {
                        rhs -= t_coef[slot];
                        p_coef[slot]
                    };
                    match slot {
                        0 => lo = coef,
                        1 => di = coef,
                        _ => up = coef,
                    }
                }
                mc.a[i] = lo;
                mc.b[i] = di;
                mc.c[i] = up;
                mc.d[i] = rhs;
            }
            if !mc.solve_rows() {
                mc.pc = pc;
                return Err(FilmError::NonFinite);
            }
            // Nodes that break their side of the complementarity, with how
            // far (θ − 1, or (p_c − p) over the pressure scale).
            let mut flips: Vec<(usize, f64)> = Vec::new();
            for i in 1..n - 1 {
                let z = mc.z[i];
                if mc.cav[i] {
                    self.p[i] = pc[i];
                    mc.theta[i] = z.max(0.0);
                    if z > 1.0 + FILL_TOL {
                        flips.push((i, z - 1.0));
                    }
                } else {
                    self.p[i] = z;
                    mc.theta[i] = 1.0;
                    if z < pc[i] {
                        flips.push((i, (pc[i] - z) / pc[i].abs().max(1.0)));
                    }
                }
            }
            // All at once at first; should the partition not settle (the
            // inlet zone's pressure follows the partition), one node at a
            // time, the worst first, which cannot cycle for long.
            if (step > SINGLE_FLIP_AFTER && step <= STRICT_STEPS
                || step > STRICT_STEPS + SINGLE_FLIP_AFTER)
                && flips.len() > 1
            {
                let worst = flips.iter().copied().fold((0, f64::NEG_INFINITY), |a, b| {
                    if b.1 > a.1 {
                        b
                    } else {
                        a
                    }
                });
                flips = vec![worst];
            }
            let w = weights(&self.p);
            // A held partition is solved once, as it stands.
            if frozen || (flips.is_empty() && w == mc.edge_weight) {
                // The gas pressure of a zone open to both edges follows the
                // film fractions just found (the oil rows do not see it:
                // no pressure flow between partly filled nodes).
                if through {
                    self.through_zone_pressure(mc, h, prob.p_top_pa, prob.p_bot_pa, &mut pc);
                    self.p[1..n - 1].copy_from_slice(&pc[1..n - 1]);
                }
                mc.theta[0] = Self::theta_at(mc, 0, n);
                mc.theta[n - 1] = Self::theta_at(mc, n - 1, n);
                mc.pc = pc;
                return Ok(step);
            }
            mc.edge_weight = w;
            for (i, _) in flips {
                mc.cav[i] = !mc.cav[i];
            }
        }
        mc.pc = pc;
        Err(FilmError::ActiveSetNotConverged {
            iterations: MAX_PARTITION_STEPS,
        })
    }

    /// How far the last solution breaks the complementarity: the largest of
    /// θ − 1 at a cavitated node and (p_c − p)/scale at a full one.
    fn partition_violation(&self, mc: &MassConserving, scale: f64) -> f64 {
        let n = self.n;
        (1..n - 1)
            .map(|i| {
                if mc.cav[i] {
                    mc.theta[i] - 1.0
                } else {
                    (mc.pc[i] - self.p[i]) / scale
                }
            })
            .fold(0.0, f64::max)
    }

    /// The oil flows of the solution: in at the top edge, out at the
    /// bottom edge (face fluxes F_½ and F_{n−3/2} of the node equations,
    /// kg/(m·s)) and the rate of change of the oil in the film.
    fn mass_flows(&self, prob: &FilmProblem<'_>, mc: &mut MassConserving) {
        let n = self.n;
        let u2 = 0.5 * prob.sliding_m_s;
        let flux = |i: usize| {
            let up = if prob.sliding_m_s >= 0.0 { i } else { i + 1 };
            let w = if i == 0 {
                mc.edge_weight[0]
            } else if i == n - 2 {
                mc.edge_weight[1]
            } else {
                1.0
            };
            let g = if Self::gas_face(mc, i, n) { 0.0 } else { 1.0 };
            -g * w * self.k_half[i] * (self.p[i + 1] - self.p[i])
                + u2 * self.couette_half[i] * Self::theta_at(mc, up, n)
        };
        let (top, bottom) = (flux(0), flux(n - 2));
        mc.flow_top_kg_m_s = top;
        mc.flow_bottom_kg_m_s = bottom;
        let h = prob.h_m;
        let dt = mc.dt_s;
        mc.storage_kg_m_s = (1..n - 1)
            .map(|i| {
                let vol = self.wgt[i] * self.rho[i];
                if dt.is_finite() {
                    vol * (mc.theta[i] * h[i] - mc.theta_old[i] * (h[i] - dt * prob.squeeze_m_s))
                        / dt
                } else {
                    vol * prob.squeeze_m_s
                }
            })
            .sum();
    }

    /// dw_h/dδ for a uniform shift δ of the film at the converged partition
    /// and rheology (the pressure's own change only: the rheology is held).
    fn mass_conserving_sensitivity(&self, prob: &FilmProblem<'_>, mc: &mut MassConserving) -> f64 {
        let n = self.n;
        let h = prob.h_m;
        let u2 = 0.5 * prob.sliding_m_s;
        let upwind_left = prob.sliding_m_s >= 0.0;
        let dt = mc.dt_s;
        // −∂R_i/∂δ at fixed unknowns, into mc.d (the partition's own
        // right-hand side is no longer needed); the matrix is mc.a/b/c of
        // the last (converged) partition.
        let inlet = if upwind_left { 0 } else { n - 1 };
        let dtheta_in = if mc.inlet_fraction < 1.0 {
            -mc.inlet_fraction / h[inlet]
        } else {
            0.0
        };
        for i in 1..n - 1 {
            let hm = 0.5 * (h[i - 1] + h[i]);
            let hp = 0.5 * (h[i] + h[i + 1]);
            let pj = |j: usize| self.p[j];
            let th = |j: usize| Self::theta_at(mc, j, n);
            let rho_m = self.rhoh_half[i - 1] / hm;
            let rho_p = self.rhoh_half[i] / hp;
            let (up_p, up_m) = if upwind_left { (i, i - 1) } else { (i + 1, i) };
            let gm = if Self::gas_face(mc, i - 1, n) {
                0.0
            } else {
                1.0
            };
            let gp = if Self::gas_face(mc, i, n) { 0.0 } else { 1.0 };
            let wm = gm * if i == 1 { mc.edge_weight[0] } else { 1.0 };
            let wp = gp * if i == n - 2 { mc.edge_weight[1] } else { 1.0 };
            let mut dr = 3.0 * wm * self.k_half[i - 1] / hm * (pj(i) - pj(i - 1))
                + 3.0 * wp * self.k_half[i] / hp * (pj(i) - pj(i + 1))
                + u2 * (rho_p * th(up_p) - rho_m * th(up_m));
            if up_m == inlet {
                dr -= u2 * self.couette_half[i - 1] * dtheta_in;
            }
            if up_p == inlet {
                dr += u2 * self.couette_half[i] * dtheta_in;
            }
            let vol = self.wgt[i] * self.rho[i];
            dr += if dt.is_finite() {
                vol * (mc.theta[i] - mc.theta_old[i] * (1.0 - dt * prob.dsqueeze_dshift_1_s)) / dt
            } else {
                vol * prob.dsqueeze_dshift_1_s
            };
            mc.d[i] = -dr;
        }
        // The same matrix solved at the partition's end: its pivots passed.
        mc.solve_rows();
        (1..n - 1)
            .filter(|&i| !mc.cav[i])
            .map(|i| self.wgt[i] * mc.z[i])
            .sum()
    }
}
