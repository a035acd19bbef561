//! The three-volume blow-by network of docs/model.md §8 (seed Fig. 1b): its
//! constants, state queries and the residual of its implicit step.
//!
//! Nodes V1 (top land), V2 (groove behind the ring), V3 (second land), each an
//! isothermal ideal gas `P_i V_i = m_i R T_i`; reservoirs chamber P_ch(t) and
//! crankcase P_cc; six paths ([`GasPath`]), positive from the first-named end
//! to the second. Mass balance
//!
//! ```text
//! C_i dP_i/dt = Σ_k B_ik ṁ_k(P),   C_i = V_i/(R T_i)  (kg/Pa)
//! ```
//!
//! with B the signed incidence (+1 where path k ends in node i, −1 where it
//! starts). The backward-Euler residual and its analytic Jacobian are
//!
//! ```text
//! F_i(P) = P_i − P_i^n − (Δt / C_i) Σ_k B_ik ṁ_k(P, P_ch^{n+1}, P_cc^{n+1})
//! J_ij   = δ_ij − (Δt / C_i) Σ_k B_ik ∂ṁ_k/∂P_j
//!
//!        ┌ 1 + a11   −a12      −a13   ┐   row 1: TopLand, UpperFlank, TopRingGap, RingFace
//!   J =  │ −a21      1 + a22   −a23   │   row 2: UpperFlank, LowerFlank
//!        └ −a31      −a32      1 + a33 ┘   row 3: LowerFlank, TopRingGap, SecondRingGap, RingFace
//! ```
//!
//! The ring-face path ([`face_leak`](mod@super::face_leak)) is a sum over its open stations
//! of the laminar flow ṁ_lam,j = k_j L, L = P1² − P3², in series with the
//! throat orifice ṁ_or,j = A_j O, O the orifice flow per unit area:
//!
//! ```text
//! ṁ_j = a b / (a + b),   a = k_j L,  b = A_j O
//! ∂ṁ_j/∂P = (b² ∂a/∂P + a² ∂b/∂P) / (a + b)²
//! ```
//!
//! (a and b share the sign of P1 − P3; at P1 = P3 both vanish and the slope
//! is the series combination of the two slopes). With no open station the
//! path contributes exact zeros, so the network is bit-for-bit the
//! five-path one.
//!
//! The time step itself is in [`super::step`], Newton in [`super::newton`].

use super::channel::laminar_mass_flow_linearised;
use super::error::GasError;
use super::face_leak::{FaceChannel, FaceLeak};
use super::geometry::GasGeometry;
use super::options::NetworkOptions;
use super::orifice::Orifice;
use super::path::{GasPath, RingSeat, PATH_COUNT};
use super::state::GasState;
use super::work::{path_power_w, specific_work_j_per_kg};
use super::FlowLinearisation;

/// The blow-by network with its geometry-derived constants precomputed.
#[derive(Debug, Clone, PartialEq)]
pub struct GasNetwork {
    pub(super) geometry: GasGeometry,
    pub(super) options: NetworkOptions,
    /// C_i = V_i / (R T_i) (kg/Pa).
    pub(super) capacity: [f64; 3],
    pub(super) temperature_k: [f64; 3],
    /// Laminar conductances (kg/(s·Pa²)).
    pub(super) k_top_land: f64,
    pub(super) k_upper_open: f64,
    pub(super) k_upper_sealed: f64,
    pub(super) k_lower_open: f64,
    pub(super) k_lower_sealed: f64,
    pub(super) gap1: Orifice,
    pub(super) gap2: Orifice,
    /// The orifice law per unit throat area (A = 1 m²) of the face path.
    pub(super) face_unit_orifice: Orifice,
}

/// Boundary pressures, seat-dependent flank conductances and the face
/// path's open stations at one instant.
#[derive(Debug, Clone, Copy)]
pub(super) struct Boundary<'a> {
    pub(super) p_ch: f64,
    pub(super) p_cc: f64,
    pub(super) k_upper: f64,
    pub(super) k_lower: f64,
    pub(super) face: &'a [FaceChannel],
}

/// `Ok` when `value` is a positive finite pressure.
pub(super) fn check_pressure(what: &'static str, value: f64) -> Result<(), GasError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(GasError::InvalidPressure { what, value })
    }
}

impl GasNetwork {
    /// Builds the network with default [`NetworkOptions`]; validates the geometry.
    pub fn new(geometry: GasGeometry) -> Result<Self, GasError> {
        Self::with_options(geometry, NetworkOptions::default())
    }

    /// Builds the network with explicit options; validates both.
    pub fn with_options(geometry: GasGeometry, options: NetworkOptions) -> Result<Self, GasError> {
        geometry.validate()?;
        options.validate()?;
        let g = &geometry;
        let r = g.r_gas_j_per_kg_k;
        let volumes = g.volumes_m3();
        let temperature_k = g.temperatures_k();
        let capacity = [
            volumes[0] / (r * temperature_k[0]),
            volumes[1] / (r * temperature_k[1]),
            volumes[2] / (r * temperature_k[2]),
        ];
        let t1 = g.top_land_temperature_k;
        let t2 = g.groove_temperature_k;
        let eta1 = g.viscosity.viscosity_pa_s(t1);
        let eta2 = g.viscosity.viscosity_pa_s(t2);
        let open = g.side_clearance_m;
        let sealed = g.flank_residual_height_m;
        Ok(Self {
            geometry,
            options,
            capacity,
            temperature_k,
            k_top_land: g.top_land_channel().conductance(eta1, r, t1),
            k_upper_open: g.upper_flank_channel(open).conductance(eta2, r, t2),
            k_upper_sealed: g.upper_flank_channel(sealed).conductance(eta2, r, t2),
            k_lower_open: g.lower_flank_channel(open).conductance(eta2, r, t2),
            k_lower_sealed: g.lower_flank_channel(sealed).conductance(eta2, r, t2),
            gap1: Orifice::new(g.ring_gap_area_m2(), g.gamma, r, options.fm_band),
            gap2: Orifice::new(g.second_ring_gap_area_m2(), g.gamma, r, options.fm_band),
            face_unit_orifice: Orifice::new(1.0, g.gamma, r, options.fm_band),
        })
    }

    /// The validated geometry.
    pub fn geometry(&self) -> &GasGeometry {
        &self.geometry
    }

    /// The numerical options.
    pub fn options(&self) -> &NetworkOptions {
        &self.options
    }

    /// Node capacities C_i = V_i/(R T_i) (kg/Pa), so that m_i = C_i P_i.
    pub fn capacities_kg_per_pa(&self) -> [f64; 3] {
        self.capacity
    }

    /// Starting state: V1 and V2 (open to the chamber over the top land and
    /// the ring's flanks) at `p_chamber_pa`, V3 at `p_crankcase_pa` (Pa); the
    /// boundary fields hold the same two pressures.
    pub fn initial_state(
        &self,
        p_chamber_pa: f64,
        p_crankcase_pa: f64,
    ) -> Result<GasState, GasError> {
        check_pressure("chamber pressure", p_chamber_pa)?;
        check_pressure("crankcase pressure", p_crankcase_pa)?;
        Ok(GasState::new(
            [p_chamber_pa, p_chamber_pa, p_crankcase_pa],
            p_chamber_pa,
            p_crankcase_pa,
        ))
    }

    /// Node masses m_i = P_i V_i/(R T_i) (kg).
    pub fn masses_kg(&self, state: &GasState) -> [f64; 3] {
        let p = state.pressure_pa;
        [
            self.capacity[0] * p[0],
            self.capacity[1] * p[1],
            self.capacity[2] * p[2],
        ]
    }

    /// Σ_i m_i (kg).
    pub fn total_mass_kg(&self, state: &GasState) -> f64 {
        self.masses_kg(state).iter().sum()
    }

    /// State from node masses (kg), P_i = m_i R T_i / V_i, with the boundary
    /// pressures (Pa) of the same instant.
    pub fn state_from_masses(
        &self,
        masses_kg: [f64; 3],
        p_chamber_pa: f64,
        p_crankcase_pa: f64,
    ) -> Result<GasState, GasError> {
        let state = GasState::new(
            [
                masses_kg[0] / self.capacity[0],
                masses_kg[1] / self.capacity[1],
                masses_kg[2] / self.capacity[2],
            ],
            p_chamber_pa,
            p_crankcase_pa,
        );
        self.check_state(&state)?;
        Ok(state)
    }

    /// Mass flows (kg/s, signed, order [`GasPath::ALL`]) and path powers (W)
    /// at `state` (its node and boundary pressures) with the ring on `seat`
    /// and the face path `face` ([`FaceLeak::sealed`] for none).
    pub fn flows(
        &self,
        state: &GasState,
        seat: RingSeat,
        face: &FaceLeak,
    ) -> Result<([f64; PATH_COUNT], [f64; PATH_COUNT]), GasError> {
        self.check_state(state)?;
        let b = self.boundary(state.chamber_pa, state.crankcase_pa, seat, face.channels());
        let m = self.mass_flows(&state.pressure_pa, &b);
        Ok((m, self.path_powers(&state.pressure_pa, &b, &m)))
    }

    /// The ring-face path's flow V1 → V3 (kg/s) and its derivatives with
    /// respect to P1 and P3 (kg/(s·Pa)) at `p1_pa`, `p3_pa` (Pa), as the
    /// Newton Jacobian uses them (module docs): each open station of `face`
    /// the laminar channel in series with its throat orifice.
    pub fn face_flow(&self, face: &FaceLeak, p1_pa: f64, p3_pa: f64) -> FlowLinearisation {
        self.face_linearised(face.channels(), p1_pa, p3_pa)
    }

    /// Checks the node and boundary pressures of a state.
    pub(super) fn check_state(&self, state: &GasState) -> Result<(), GasError> {
        const NAMES: [&str; 3] = [
            "state pressure P1",
            "state pressure P2",
            "state pressure P3",
        ];
        for (what, p) in NAMES.iter().zip(state.pressure_pa) {
            check_pressure(what, p)?;
        }
        check_pressure("state chamber pressure", state.chamber_pa)?;
        check_pressure("state crankcase pressure", state.crankcase_pa)
    }

    /// Flank conductances (upper, lower) for a seat (kg/(s·Pa²)).
    pub(super) fn flank_conductances(&self, seat: RingSeat) -> (f64, f64) {
        match seat {
            RingSeat::Lower => (self.k_upper_open, self.k_lower_sealed),
            RingSeat::Upper => (self.k_upper_sealed, self.k_lower_open),
        }
    }

    pub(super) fn boundary<'a>(
        &self,
        p_ch: f64,
        p_cc: f64,
        seat: RingSeat,
        face: &'a [FaceChannel],
    ) -> Boundary<'a> {
        let (k_upper, k_lower) = self.flank_conductances(seat);
        Boundary {
            p_ch,
            p_cc,
            k_upper,
            k_lower,
            face,
        }
    }

    /// Every path's flow and its derivatives w.r.t. its two end pressures.
    pub(super) fn linearise(
        &self,
        p: &[f64; 3],
        b: &Boundary<'_>,
    ) -> [FlowLinearisation; PATH_COUNT] {
        let [t1, _, t3] = self.temperature_k;
        let t_cc = self.geometry.crankcase_temperature_k;
        [
            laminar_mass_flow_linearised(self.k_top_land, b.p_ch, p[0]),
            laminar_mass_flow_linearised(b.k_upper, p[0], p[1]),
            laminar_mass_flow_linearised(b.k_lower, p[1], p[2]),
            self.gap1.mass_flow_linearised(p[0], t1, p[2], t3),
            self.gap2.mass_flow_linearised(p[2], t3, b.p_cc, t_cc),
            self.face_linearised(b.face, p[0], p[2]),
        ]
    }

    /// The ring-face path V1 → V3 (module docs): Σ_j over the open stations
    /// of the laminar channel in series with its throat orifice, with exact
    /// derivatives. Exact zeros when no station is open.
    fn face_linearised(&self, face: &[FaceChannel], p1: f64, p3: f64) -> FlowLinearisation {
        if face.is_empty() {
            return FlowLinearisation::default();
        }
        let [t1, _, t3] = self.temperature_k;
        // Per unit conductance (L = P1² − P3²) and per unit throat area (O).
        let lam = laminar_mass_flow_linearised(1.0, p1, p3);
        let ori = self.face_unit_orifice.mass_flow_linearised(p1, t1, p3, t3);
        let mut out = FlowLinearisation::default();
        for c in face {
            let (k, area) = (c.conductance_kg_s_pa2, c.throat_area_m2);
            let (a, a1, a3) = (k * lam.mass_flow_kg_s, k * lam.d_dp_a, k * lam.d_dp_b);
            let (b, b1, b3) = (
                area * ori.mass_flow_kg_s,
                area * ori.d_dp_a,
                area * ori.d_dp_b,
            );
            let den = a + b;
            if den != 0.0 {
                let inv2 = 1.0 / (den * den);
                out.mass_flow_kg_s += a * b / den;
                out.d_dp_a += (b * b * a1 + a * a * b1) * inv2;
                out.d_dp_b += (b * b * a3 + a * a * b3) * inv2;
            } else {
                // P1 = P3: ṁ_j ≈ a' b' / (a' + b') (P1 − P3), both slopes
                // of one sign.
                let series = |x: f64, y: f64| if x + y != 0.0 { x * y / (x + y) } else { 0.0 };
                out.d_dp_a += series(a1, b1);
                out.d_dp_b += series(a3, b3);
            }
        }
        out
    }

    /// Path mass flows only (kg/s).
    pub(super) fn mass_flows(&self, p: &[f64; 3], b: &Boundary<'_>) -> [f64; PATH_COUNT] {
        self.linearise(p, b).map(|l| l.mass_flow_kg_s)
    }

    /// Path powers |ṁ_k| W_d,k (W, seed eqs. 22–23); T_U of a channel is its
    /// wall temperature, of an orifice and of the ring face (V1 ↔ V3, like
    /// the end gap) the upstream side's.
    pub(super) fn path_powers(
        &self,
        p: &[f64; 3],
        b: &Boundary<'_>,
        m: &[f64; PATH_COUNT],
    ) -> [f64; PATH_COUNT] {
        let g = &self.geometry;
        let (gamma, r) = (g.gamma, g.r_gas_j_per_kg_k);
        let [t1, t2, t3] = self.temperature_k;
        let t_gap1 = if p[0] >= p[2] { t1 } else { t3 };
        let t_gap2 = if p[2] >= b.p_cc {
            t3
        } else {
            g.crankcase_temperature_k
        };
        let ends = [
            (b.p_ch, p[0], t1),
            (p[0], p[1], t2),
            (p[1], p[2], t2),
            (p[0], p[2], t_gap1),
            (p[2], b.p_cc, t_gap2),
            (p[0], p[2], t_gap1),
        ];
        let mut out = [0.0; PATH_COUNT];
        for (o, ((pa, pb, tu), mk)) in out.iter_mut().zip(ends.iter().zip(m)) {
            *o = path_power_w(*mk, specific_work_j_per_kg(*pa, *pb, *tu, gamma, r));
        }
        out
    }

    /// Net mass inflow of each node (kg/s) and its Jacobian ∂/∂P_j (kg/(s·Pa)).
    fn net_inflow(lin: &[FlowLinearisation; PATH_COUNT]) -> ([f64; 3], [[f64; 3]; 3]) {
        let mut q = [0.0; 3];
        let mut dq = [[0.0; 3]; 3];
        for (path, l) in GasPath::ALL.iter().zip(lin) {
            let (a, b) = path.ends();
            if let Some(i) = b {
                q[i] += l.mass_flow_kg_s;
                if let Some(j) = a {
                    dq[i][j] += l.d_dp_a;
                }
                dq[i][i] += l.d_dp_b;
            }
            if let Some(i) = a {
                q[i] -= l.mass_flow_kg_s;
                dq[i][i] -= l.d_dp_a;
                if let Some(j) = b {
                    dq[i][j] -= l.d_dp_b;
                }
            }
        }
        (q, dq)
    }

    /// Net mass inflow of each node (kg/s) from the path flows alone.
    pub(super) fn net_mass_flow(m: &[f64; PATH_COUNT]) -> [f64; 3] {
        let mut q = [0.0; 3];
        for (path, mk) in GasPath::ALL.iter().zip(m) {
            let (a, b) = path.ends();
            if let Some(i) = b {
                q[i] += mk;
            }
            if let Some(i) = a {
                q[i] -= mk;
            }
        }
        q
    }

    /// Backward-Euler residual F (Pa), its Jacobian J and the path flows at `p`.
    pub(super) fn residual(
        &self,
        p: &[f64; 3],
        p_old: &[f64; 3],
        dt: f64,
        b: &Boundary<'_>,
    ) -> ([f64; 3], [[f64; 3]; 3], [f64; PATH_COUNT]) {
        let lin = self.linearise(p, b);
        let (q, dq) = Self::net_inflow(&lin);
        let mut f = [0.0; 3];
        let mut jac = [[0.0; 3]; 3];
        for (i, (fi, row)) in f.iter_mut().zip(jac.iter_mut()).enumerate() {
            let w = dt / self.capacity[i];
            *fi = p[i] - p_old[i] - w * q[i];
            for (jij, dqij) in row.iter_mut().zip(dq[i]) {
                *jij = -w * dqij;
            }
            row[i] += 1.0;
        }
        (f, jac, lin.map(|l| l.mass_flow_kg_s))
    }
}
