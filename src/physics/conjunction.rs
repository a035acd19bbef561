//! The ring–liner conjunction at one circumferential station: film
//! (Reynolds, §4), asperity contact (Greenwood–Tripp, §5) and friction
//! (§6), all per unit circumferential length.
//!
//! Film shape (docs/model.md §3): h(x) = h_s(x) + c, where the clearance
//! c = h_m + Δ(θ) is the station's local minimum clearance of the profile.
//! With elastic surfaces ([`Conjunction::with_elastic_modulus`]) the film
//! also carries the local deflection δ(x) ≥ 0 of ring face and liner (see
//! `physics::elastic_film` and `reynolds::elastic`): h = c + h_s + δ, and c
//! is then the rigid-body approach of ring and liner, which may be negative
//! (the bodies pressed into each other); the loads, the smallest film and
//! the friction are those of the deformed film, and the asperity load is
//! taken at the deformed film.
//!
//! Friction on the ring along x (seed eqs. 11–16):
//!
//! ```text
//! τ   = −(h/2) ∂p/∂x + φ τ_c,  τ_c = η U / h         (viscous shear on the ring)
//! f_v = ∫ τ (1 − A_e/A) dx                             (φ lubricant-filled fraction)
//! f_b = sign(U) (τ0 ∫ (A_e/A) dx + ζ w_a)             (boundary friction)
//! ```
//!
//! In a cavitated zone ∂p/∂x = 0 and only the filled fraction φ = h_r/h of
//! the gap carries Couette shear. With the Eyring shear law
//! ([`ShearLaw::Eyring`], `physics::shear`) the Couette stress is
//! τ_c = τ0 asinh(η U / (h τ0)) instead.

use super::asperity::{AsperityModel, PreparedAsperity};
use super::face_profile::FaceProfile;
use super::lubricant::RheologyAt;
use super::reynolds::{FilmError, FilmProblem, FilmSummary, ReynoldsSolver};
use super::shear::ShearLaw;

/// The friction constants: boundary friction (τ0, ζ) and the film's shear
/// law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionLaw {
    /// Eyring limiting shear stress τ0 (Pa): the boundary friction's, and
    /// the Eyring shear law's.
    pub eyring_stress_pa: f64,
    /// Asperity shear strength coefficient ζ (−).
    pub asperity_shear: f64,
    /// The film's Couette shear law (Newtonian or Eyring).
    pub shear: ShearLaw,
}

/// Operating state of a station for one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct StationState {
    /// Local minimum clearance c = h_m + Δ (m).
    pub clearance_m: f64,
    /// ∂h/∂t at the station (m/s).
    pub squeeze_m_s: f64,
    /// d(∂h/∂t)/dc (1/s), the implicit time-discretisation coefficient.
    pub dsqueeze_dclearance_1_s: f64,
    /// Sliding velocity U (m/s).
    pub sliding_m_s: f64,
    /// Top-edge pressure (Pa).
    pub p_top_pa: f64,
    /// Bottom-edge pressure (Pa).
    pub p_bot_pa: f64,
    /// Cavitation pressure (Pa).
    pub p_cav_pa: f64,
    /// Rheology at the film temperature.
    pub rheology: RheologyAt,
    /// Piezo-viscous and compressible lubricant.
    pub piezo: bool,
    /// Rheology iterations per evaluation (0: to convergence), see
    /// [`FilmProblem::rheology_iterations`].
    pub rheology_iterations: usize,
}

/// Loads and friction at one station, per unit circumferential length.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StationLoads {
    /// Hydrodynamic load w_h (N/m).
    pub w_hydro: f64,
    /// dw_h/dc (N/m²).
    pub dw_hydro: f64,
    /// Asperity load w_a (N/m).
    pub w_asperity: f64,
    /// dw_a/dc (N/m²).
    pub dw_asperity: f64,
    /// ∫ A_e/A dx: real contact length (m).
    pub contact_length_m: f64,
    /// Viscous friction f_v on the ring (N/m), signed along x.
    pub friction_viscous: f64,
    /// Boundary friction f_b on the ring (N/m), signed along x.
    pub friction_boundary: f64,
    /// Smallest film thickness across the face (m).
    pub h_min_m: f64,
    /// Smallest contact film across the face (m): the separation of the
    /// surfaces' mean planes, negative where their asperities
    /// interpenetrate past full contact (λ < 0, elastic surfaces:
    /// docs/model.md §12.3); h_min_m itself between rigid surfaces.
    pub h_contact_min_m: f64,
    /// Film solve details.
    pub film: FilmSummary,
}

impl StationLoads {
    /// A station whose arc lies on two solutions of its film at one
    /// clearance, a share `share_b` ∈ [0, 1] of it on `b`'s and the rest on
    /// `a`'s (the films on either side of a fold of the load, docs/model.md
    /// §12.3): loads, their slopes, friction and contact length are the
    /// share-weighted means (per unit length, so they add along the arc);
    /// the smallest films and the largest pressure are those of the two
    /// together. The film's solve details are the larger share's.
    pub fn mixed(a: &Self, b: &Self, share_b: f64) -> Self {
        let mix = |x: f64, y: f64| (1.0 - share_b) * x + share_b * y;
        // The extremes of the films the arc holds (one only at φ = 0 or 1).
        let smallest = |x: f64, y: f64| match share_b {
            s if s <= 0.0 => x,
            s if s >= 1.0 => y,
            _ => x.min(y),
        };
        let mut film = if share_b > 0.5 { b.film } else { a.film };
        film.load_n_per_m = mix(a.film.load_n_per_m, b.film.load_n_per_m);
        film.p_max_pa = -smallest(-a.film.p_max_pa, -b.film.p_max_pa);
        Self {
            w_hydro: mix(a.w_hydro, b.w_hydro),
            dw_hydro: mix(a.dw_hydro, b.dw_hydro),
            w_asperity: mix(a.w_asperity, b.w_asperity),
            dw_asperity: mix(a.dw_asperity, b.dw_asperity),
            contact_length_m: mix(a.contact_length_m, b.contact_length_m),
            friction_viscous: mix(a.friction_viscous, b.friction_viscous),
            friction_boundary: mix(a.friction_boundary, b.friction_boundary),
            h_min_m: smallest(a.h_min_m, b.h_min_m),
            h_contact_min_m: smallest(a.h_contact_min_m, b.h_contact_min_m),
            film,
        }
    }
}

/// One station's conjunction: the grid, the sampled face profile and the
/// work arrays.
#[derive(Debug, Clone)]
pub struct Conjunction {
    solver: ReynoldsSolver,
    h_s: Vec<f64>,
    /// Undeformed film c + h_s (the solver's input with elastic surfaces).
    h0: Vec<f64>,
    /// Film of the last evaluation (deformed with elastic surfaces).
    h: Vec<f64>,
    /// The asperities' film: `h`, or with elastic surfaces the contact film
    /// (mean-plane separation), of which `h` is the floored Reynolds film.
    h_contact: Vec<f64>,
    asperity: PreparedAsperity,
    friction: FrictionLaw,
    /// The node where h_s = 0 (the profile's apex on the grid).
    apex_node: usize,
}

impl Conjunction {
    /// A conjunction on `nodes_x` nodes across the face of width `face_width_m`.
    pub fn new(
        nodes_x: usize,
        face_width_m: f64,
        profile: &FaceProfile,
        asperity: AsperityModel,
        friction: FrictionLaw,
    ) -> Self {
        let solver = ReynoldsSolver::clustered(nodes_x, face_width_m, profile.apex_m(face_width_m));
        let h_s = profile.sample(solver.nodes_m());
        let h = h_s.clone();
        let apex_node = (0..h_s.len()).fold(0, |a, i| if h_s[i] < h_s[a] { i } else { a });
        Self {
            solver,
            h0: h_s.clone(),
            h_s,
            h_contact: h.clone(),
            h,
            asperity: asperity.prepared(),
            friction,
            apex_node,
        }
    }

    /// The mass-conserving film (Elrod–Adams, `reynolds::mass_conserving`)
    /// with the oil supply `supply_m` ahead of the ring (None: flooded),
    /// if `on`; Swift–Stieber otherwise.
    pub fn with_mass_conserving(mut self, on: bool, supply_m: Option<f64>) -> Self {
        self.solver.set_mass_conserving(on, supply_m);
        self
    }

    /// Whether the film solves also report dw_h/dq
    /// (`FilmSummary::dload_dsqueeze`; one more tridiagonal solve each).
    pub fn with_squeeze_sensitivity(mut self, on: bool) -> Self {
        self.solver.set_squeeze_sensitivity(on);
        self
    }

    /// The step length the mass-conserving film's storage term uses (s);
    /// nothing for Swift–Stieber.
    pub fn set_time_step(&mut self, dt_s: f64) {
        self.solver.set_time_step(dt_s);
        if let Some(mc) = self.solver.mass_conserving_mut() {
            mc.dt_s = dt_s;
        }
    }

    /// The oil supply ahead of the ring (m; None: flooded), mass-conserving
    /// film.
    pub fn set_oil_supply(&mut self, supply_m: Option<f64>) {
        if let Some(mc) = self.solver.mass_conserving_mut() {
            mc.supply_m = supply_m;
        }
    }

    /// The oil supply ahead of the ring (m): None for a flooded inlet or a
    /// Swift–Stieber film.
    pub fn oil_supply_m(&self) -> Option<f64> {
        self.solver.mass_conserving().and_then(|mc| mc.supply_m)
    }

    /// The last solve's film fraction becomes the one the next step starts
    /// from (mass-conserving film), and its pressure one of the two the
    /// next step's first solve is extrapolated from
    /// ([`ReynoldsSolver::commit_pressure`]).
    pub fn commit_step(&mut self) {
        if let Some(mc) = self.solver.mass_conserving_mut() {
            mc.commit();
        }
        self.solver.commit_deformation();
        self.solver.commit_pressure();
    }

    /// The committed deflection history of elastic surfaces (the squeeze
    /// term's deflection rate).
    pub fn committed_deformation(&self) -> &crate::physics::reynolds::DeformationRate {
        self.solver.committed_deformation()
    }

    /// Replaces the committed deflection history.
    pub fn set_committed_deformation(&mut self, d: &crate::physics::reynolds::DeformationRate) {
        self.solver.set_committed_deformation(d);
    }

    /// The film fraction the current step starts from (mass-conserving).
    pub fn committed_film_fraction(&self) -> Option<&[f64]> {
        self.solver
            .mass_conserving()
            .map(|mc| mc.theta_old.as_slice())
    }

    /// Sets the film fraction the current step starts from (a sub-step's
    /// restart, or a station sharing another's film).
    pub fn set_committed_film_fraction(&mut self, theta: &[f64]) {
        if let Some(mc) = self.solver.mass_conserving_mut() {
            mc.theta_old.copy_from_slice(theta);
        }
    }

    /// Oil flows of the last mass-conserving solve, per unit circumference:
    /// (into the film at the top edge, out at the bottom edge, rate of
    /// change of the oil in the film) (kg/(m·s)) and the inlet edge's film
    /// fraction; None for Swift–Stieber.
    pub fn oil_flows(&self) -> Option<(f64, f64, f64, f64)> {
        self.solver.mass_conserving().map(|mc| {
            (
                mc.flow_top_kg_m_s,
                mc.flow_bottom_kg_m_s,
                mc.storage_kg_m_s,
                mc.inlet_fraction,
            )
        })
    }

    /// Elastic surfaces of composite modulus `composite_modulus_pa` (Pa,
    /// 1/E' = (1 − ν1²)/E1 + (1 − ν2²)/E2, as
    /// [`AsperityModel::composite_modulus`]): the film carries the local
    /// deflection of ring face and liner under the film pressure in excess
    /// of min(P_top, P_bot) plus the asperity pressure (module doc of
    /// `reynolds::elastic`). `None`: rigid surfaces (the default). Builds
    /// the n × n influence matrix once.
    pub fn with_elastic_modulus(mut self, composite_modulus_pa: Option<f64>) -> Self {
        self.set_elastic_modulus(composite_modulus_pa);
        self
    }

    /// As [`Conjunction::with_elastic_modulus`], in place (forgets the warm
    /// start).
    pub fn set_elastic_modulus(&mut self, composite_modulus_pa: Option<f64>) {
        self.solver
            .set_elastic(composite_modulus_pa, self.apex_node, Some(self.asperity));
    }

    /// Whether the film is the mass-conserving one (not Swift–Stieber).
    pub fn is_mass_conserving(&self) -> bool {
        self.solver.mass_conserving().is_some()
    }

    /// Whether the surfaces deform.
    pub fn is_elastic(&self) -> bool {
        self.solver.elastic().is_some()
    }

    /// The Reynolds solver (pressure field, nodes) of the last evaluation.
    pub fn film(&self) -> &ReynoldsSolver {
        &self.solver
    }

    /// Film thickness at the nodes of the last evaluation (m): the deformed
    /// film with elastic surfaces.
    pub fn film_thickness_m(&self) -> &[f64] {
        &self.h
    }

    /// The sampled face profile h_s at the nodes (m).
    pub fn profile_m(&self) -> &[f64] {
        &self.h_s
    }

    /// Forgets the film solver's warm start.
    pub fn reset(&mut self) {
        self.solver.reset();
    }

    /// Solves the film and the asperity contact at the given state: the
    /// loads and their slopes (friction is left at zero; see
    /// [`Conjunction::friction`]).
    pub fn loads(&mut self, st: &StationState) -> Result<StationLoads, FilmError> {
        if self.is_elastic() {
            return self.loads_elastic(st);
        }
        for (h, hs) in self.h.iter_mut().zip(&self.h_s) {
            *h = hs + st.clearance_m;
        }
        let film = self.solver.solve(&FilmProblem {
            h_m: &self.h,
            squeeze_m_s: st.squeeze_m_s,
            dsqueeze_dshift_1_s: st.dsqueeze_dclearance_1_s,
            sliding_m_s: st.sliding_m_s,
            p_top_pa: st.p_top_pa,
            p_bot_pa: st.p_bot_pa,
            p_cav_pa: st.p_cav_pa,
            rheology: st.rheology,
            piezo: st.piezo,
            rheology_iterations: st.rheology_iterations,
        })?;
        let n = self.h.len();
        let w = self.solver.weights_m();
        let mut w_a = 0.0;
        let mut dw_a = 0.0;
        let mut h_min = f64::INFINITY;
        for i in 0..n {
            let wgt = w[i];
            let h = self.h[i];
            h_min = h_min.min(h);
            let a = self.asperity.at(h);
            w_a += wgt * a.pressure_pa;
            dw_a += wgt * a.dpressure_dh;
        }
        Ok(StationLoads {
            w_hydro: film.load_n_per_m,
            dw_hydro: film.dload_dshift,
            w_asperity: w_a,
            dw_asperity: dw_a,
            h_min_m: h_min,
            h_contact_min_m: h_min,
            film,
            ..StationLoads::default()
        })
    }

    /// [`Conjunction::loads`] with elastic surfaces: the solver deforms the
    /// film; the asperity load and its slope dw_a/dc = Σ w_i p_a'(h_i)
    /// dh_i/dc follow the deformed film.
    fn loads_elastic(&mut self, st: &StationState) -> Result<StationLoads, FilmError> {
        for (h, hs) in self.h0.iter_mut().zip(&self.h_s) {
            *h = hs + st.clearance_m;
        }
        let film = self.solver.solve(&FilmProblem {
            h_m: &self.h0,
            squeeze_m_s: st.squeeze_m_s,
            dsqueeze_dshift_1_s: st.dsqueeze_dclearance_1_s,
            sliding_m_s: st.sliding_m_s,
            p_top_pa: st.p_top_pa,
            p_bot_pa: st.p_bot_pa,
            p_cav_pa: st.p_cav_pa,
            rheology: st.rheology,
            piezo: st.piezo,
            rheology_iterations: st.rheology_iterations,
        })?;
        if let Some(h) = self.solver.deformed_film_m() {
            self.h.copy_from_slice(h);
        }
        if let Some(h) = self.solver.contact_film_m() {
            self.h_contact.copy_from_slice(h);
        }
        let w = self.solver.weights_m();
        let dh = self.solver.film_sensitivity();
        let mut w_a = 0.0;
        let mut dw_a = 0.0;
        let mut h_min = f64::INFINITY;
        let mut h_contact_min = f64::INFINITY;
        for (i, (&h, &wgt)) in self.h_contact.iter().zip(w).enumerate() {
            h_min = h_min.min(h.max(0.0));
            h_contact_min = h_contact_min.min(h);
            let a = self.asperity.at(h);
            w_a += wgt * a.pressure_pa;
            dw_a += wgt * a.dpressure_dh * dh.map_or(1.0, |d| d[i]);
        }
        Ok(StationLoads {
            w_hydro: film.load_n_per_m,
            dw_hydro: film.dload_dshift,
            w_asperity: w_a,
            dw_asperity: dw_a,
            h_min_m: h_min,
            h_contact_min_m: h_contact_min,
            film,
            ..StationLoads::default()
        })
    }

    /// Adds viscous and boundary friction (and the real contact length) to
    /// `loads`, from the film of the last [`Conjunction::loads`] call at the
    /// same state.
    pub fn friction(&self, st: &StationState, loads: &mut StationLoads) {
        let n = self.h.len();
        let w = self.solver.weights_m();
        let eta = self.solver.viscosity_pa_s();
        let phi = self.solver.film_fraction();
        let mut ae = 0.0;
        let mut fv = 0.0;
        let elastic = self.is_elastic();
        for i in 0..n {
            let wgt = w[i];
            let h = self.h[i];
            let hc = if elastic { self.h_contact[i] } else { h };
            let frac = self.asperity.at(hc).area_fraction.min(1.0);
            ae += wgt * frac;
            let dpdx = self.solver.pressure_gradient_pa_m(i);
            let couette = self.friction.shear.couette_stress_pa(
                eta[i],
                st.sliding_m_s,
                h,
                self.friction.eyring_stress_pa,
            );
            let tau = -0.5 * h * dpdx + phi[i] * couette;
            fv += wgt * tau * (1.0 - frac);
        }
        let sign_u = if st.sliding_m_s > 0.0 {
            1.0
        } else if st.sliding_m_s < 0.0 {
            -1.0
        } else {
            0.0
        };
        loads.contact_length_m = ae;
        loads.friction_viscous = fv;
        loads.friction_boundary = sign_u
            * (self.friction.eyring_stress_pa * ae
                + self.friction.asperity_shear * loads.w_asperity);
    }

    /// Loads and friction at the given state.
    pub fn evaluate(&mut self, st: &StationState) -> Result<StationLoads, FilmError> {
        let mut l = self.loads(st)?;
        self.friction(st, &mut l);
        Ok(l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `StationLoads::mixed`: an arc a share φ on one film and 1 − φ on the
    /// other carries the share-weighted loads and friction (they are per
    /// unit length), and shows the thinner film and the higher peak of the
    /// two; φ = 0 and φ = 1 give either film back exactly.
    #[test]
    fn a_mixed_station_weighs_loads_by_share_and_keeps_the_extremes() {
        let open = StationLoads {
            w_hydro: 5.0e4,
            w_asperity: 1.0e3,
            friction_viscous: 20.0,
            friction_boundary: 2.0,
            contact_length_m: 1e-5,
            h_min_m: 5e-8,
            h_contact_min_m: 5e-8,
            film: FilmSummary {
                load_n_per_m: 5.0e4,
                p_max_pa: 3.0e8,
                ..FilmSummary::default()
            },
            ..StationLoads::default()
        };
        let collapsed = StationLoads {
            w_hydro: 2.0e3,
            w_asperity: 2.6e4,
            friction_viscous: 4.0,
            friction_boundary: 30.0,
            contact_length_m: 4e-4,
            h_min_m: 0.0,
            h_contact_min_m: -6.3e-7,
            film: FilmSummary {
                load_n_per_m: 2.0e3,
                p_max_pa: 1.0e8,
                ..FilmSummary::default()
            },
            ..StationLoads::default()
        };
        let m = StationLoads::mixed(&open, &collapsed, 0.25);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
        assert!(close(m.w_hydro, 0.75 * 5.0e4 + 0.25 * 2.0e3));
        assert!(close(m.w_asperity, 0.75 * 1.0e3 + 0.25 * 2.6e4));
        assert!(close(m.friction_viscous, 0.75 * 20.0 + 0.25 * 4.0));
        assert!(close(m.friction_boundary, 0.75 * 2.0 + 0.25 * 30.0));
        assert!(close(m.contact_length_m, 0.75 * 1e-5 + 0.25 * 4e-4));
        assert!(close(m.film.load_n_per_m, m.w_hydro));
        assert_eq!(m.h_min_m, 0.0);
        assert_eq!(m.h_contact_min_m, -6.3e-7);
        assert_eq!(m.film.p_max_pa, 3.0e8);
        assert_eq!(StationLoads::mixed(&open, &collapsed, 0.0), open);
        assert_eq!(StationLoads::mixed(&open, &collapsed, 1.0), collapsed);
    }
}
