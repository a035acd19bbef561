//! The rate of change of the surfaces' local deflection in the squeeze
//! term (elastic surfaces; docs/model.md §12.3).
//!
//! With elastic surfaces the film is h_i = c + h_s,i + d_i, d_i = s δ_i the
//! (blended) deflection, plus, past full contact, the lift of the film's
//! floor (the Reynolds film h_i is the contact film floored at a fraction
//! of σ, `elastic::floored`): d_i = h_i − h_m,i. The film's local rate of
//! change is
//!
//! ```text
//! ∂h_i/∂t = ċ + ∂d_i/∂t,   ∂d_i/∂t = a d_i + (b₁ d_i,n + b₂ d_i,n−1)
//! ```
//!
//! with ċ the clearance's squeeze rate (`FilmProblem::squeeze_m_s`) and the
//! deflection's rate from the last two committed steps by the same
//! backward difference as the clearance (`model::history`): BDF2 with
//! variable steps (w = Δt/Δt_n),
//! a = (1 + 2w)/((1 + w)Δt), b₁ = −(1 + w)/Δt, b₂ = w²/((1 + w)Δt);
//! BDF1 (a = 1/Δt, b₁ = −1/Δt) with one committed step, and none (a
//! quasi-static first step) without. In a heavily loaded contact the
//! clearance c falls as the load rises while the film itself hardly
//! thins (the deflection grows instead): without ∂d/∂t the squeeze term
//! would see the whole approach ċ as a thinning film.
//!
//! In the Newton system ∂F_i/∂h_i gains V_i ρ_i a (through the film, which
//! moves with the pressure by dh/dp) and ∂F_i/∂c at fixed film loses it
//! (d = h − c − h_s). Rigid surfaces: d ≡ 0 and nothing changes. The
//! mass-conserving film keeps the clearance's uniform rate (its own
//! time discretisation; not coupled to the deflection's history).

use super::ReynoldsSolver;

/// The committed deflections and the current step's coefficients.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DeformationRate {
    /// d = h − h_m of the last committed step and of the one before (m).
    d_n: Vec<f64>,
    d_nm1: Vec<f64>,
    /// How many committed steps are kept (0–2).
    kept: u8,
    /// Whether the rate enters the squeeze term: elastic surfaces with the
    /// Swift–Stieber film (`ReynoldsSolver::update_deformation_use`).
    pub(super) enabled: bool,
    /// Length of the last committed step and of the current one (s).
    dt_n_s: f64,
    dt_s: f64,
    /// a of the current step (1/s), 0 while no step is kept.
    pub(super) a_1_s: f64,
    /// b₁ d_n + b₂ d_(n−1) of the current step (m/s).
    pub(super) history_m_s: Vec<f64>,
}

impl DeformationRate {
    /// Whether the rate enters the squeeze term (elastic Swift–Stieber
    /// films); a history not in use need not be shared or compared.
    pub fn in_use(&self) -> bool {
        self.enabled
    }

    /// Whether `other` holds the same history to a relative `tol` of the
    /// larger deflection (and the same steps): two stations whose films
    /// agree to round-off may share a solve.
    pub fn agrees_with(&self, other: &DeformationRate, tol: f64) -> bool {
        if self.kept != other.kept
            || self.d_n.len() != other.d_n.len()
            || self.d_nm1.len() != other.d_nm1.len()
            || self.dt_n_s != other.dt_n_s
        {
            return false;
        }
        let scale = self
            .d_n
            .iter()
            .chain(&self.d_nm1)
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let limit = tol * scale;
        self.d_n
            .iter()
            .zip(&other.d_n)
            .chain(self.d_nm1.iter().zip(&other.d_nm1))
            .all(|(a, b)| (a - b).abs() <= limit)
    }

    /// Coefficients of the current step of length `dt_s`.
    pub(super) fn set_time_step(&mut self, dt_s: f64) {
        self.dt_s = dt_s;
        let n = self.d_n.len();
        self.history_m_s.resize(n, 0.0);
        match self.kept {
            0 => {
                self.a_1_s = 0.0;
                self.history_m_s.iter_mut().for_each(|v| *v = 0.0);
            }
            1 => {
                self.a_1_s = 1.0 / dt_s;
                for (h, d) in self.history_m_s.iter_mut().zip(&self.d_n) {
                    *h = -d / dt_s;
                }
            }
            _ => {
                let w = dt_s / self.dt_n_s;
                self.a_1_s = (1.0 + 2.0 * w) / ((1.0 + w) * dt_s);
                let b1 = -(1.0 + w) / dt_s;
                let b2 = w * w / ((1.0 + w) * dt_s);
                for i in 0..n {
                    self.history_m_s[i] = b1 * self.d_n[i] + b2 * self.d_nm1[i];
                }
            }
        }
    }

    /// Commits the step's deflection `d` (m).
    pub(super) fn commit(&mut self, d: impl Iterator<Item = f64>) {
        std::mem::swap(&mut self.d_n, &mut self.d_nm1);
        self.d_n.clear();
        self.d_n.extend(d);
        if self.d_nm1.len() != self.d_n.len() {
            self.kept = 0;
        }
        self.kept = (self.kept + 1).min(2);
        self.dt_n_s = self.dt_s;
        // Until the next step's length is known, the next step as long.
        self.set_time_step(self.dt_s);
    }

    /// Forgets the history (a new film, a restart).
    pub(super) fn reset(&mut self) {
        self.kept = 0;
        self.a_1_s = 0.0;
        self.history_m_s.iter_mut().for_each(|v| *v = 0.0);
    }
}

impl ReynoldsSolver {
    /// a (1/s) of the deflection's rate where it enters the squeeze term:
    /// elastic Swift–Stieber films only (0 otherwise).
    pub(super) fn deformation_rate_1_s(&self) -> f64 {
        if self.deformation.enabled {
            self.deformation.a_1_s
        } else {
            0.0
        }
    }

    /// The deflection's rate at node i for the film `h` over the undeformed
    /// `h0` (m/s): a (h_i − h0_i) + history_i; 0 for rigid surfaces.
    #[inline]
    pub(super) fn deformation_rate_at(&self, i: usize, h: f64, h0: f64) -> f64 {
        let a = self.deformation_rate_1_s();
        if a == 0.0 {
            return 0.0;
        }
        a * (h - h0) + self.deformation.history_m_s.get(i).copied().unwrap_or(0.0)
    }

    /// Whether the deflection's rate enters the squeeze term (elastic
    /// surfaces with the Swift–Stieber film); forgets its history. Called
    /// whenever the film's kind changes. (The solves take the elastic
    /// coupling and the mass-conserving state out of the solver while they
    /// run, so the flag is kept apart.)
    pub(super) fn update_deformation_use(&mut self) {
        self.deformation.enabled = self.elastic.is_some() && self.mass_conserving.is_none();
        self.deformation.reset();
    }

    /// The committed deflection history (to share or restore).
    pub fn committed_deformation(&self) -> &DeformationRate {
        &self.deformation
    }

    /// Replaces the committed deflection history (a station that shared
    /// another's solve, a step retried from its start); keeps whether the
    /// rate is in use.
    pub fn set_committed_deformation(&mut self, d: &DeformationRate) {
        let enabled = self.deformation.enabled;
        self.deformation.clone_from(d);
        self.deformation.enabled = enabled;
    }

    /// Sets the length of the coming step (s).
    pub fn set_time_step(&mut self, dt_s: f64) {
        if dt_s > 0.0 && dt_s.is_finite() {
            self.deformation.set_time_step(dt_s);
        }
    }

    /// Commits the last solve's film departure h − h_m (the deflection in
    /// use, plus the film floor's lift past full contact) as the step's
    /// (elastic surfaces; none for rigid ones).
    pub fn commit_deformation(&mut self) {
        let Some(c) = self.elastic.as_ref() else {
            return;
        };
        if !self.have_pressure || self.deformation.dt_s <= 0.0 {
            self.deformation.reset();
            return;
        }
        self.deformation.commit(c.departure_in_use());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What a step commits is what the rate differentiates: the Reynolds
    /// film's departure h − h_m from the undeformed film, at every node,
    /// also past full contact, where the film is held at its floor and the
    /// departure exceeds the deflection s δ by the floor's lift (with s δ
    /// committed, such a node read the lift as a film opening at a·lift).
    /// A ring face pressed 0.1 µm into the liner, sliding slowly: the
    /// committed history must equal h − h_m to round-off, and differ from
    /// the contact film's departure h_c − h_m (= s δ) somewhere.
    #[test]
    fn the_committed_history_is_the_films_departure_past_full_contact() {
        use crate::physics::asperity::{AsperityModel, GtFunctions};
        use crate::physics::face_profile::FaceProfile;
        use crate::physics::lubricant::Lubricant;
        use crate::physics::reynolds::FilmProblem;
        let b = 1.15e-3;
        let e = AsperityModel::composite_modulus(203e9, 0.3, 203e9, 0.3);
        let asperity = AsperityModel {
            sigma_m: 0.6e-6,
            xi_kappa_sigma: 0.004,
            sigma_over_kappa: 0.0854,
            composite_modulus_pa: e,
            functions: GtFunctions::Polynomial,
        };
        let mut s = ReynoldsSolver::clustered(81, b, 0.0);
        let hs = FaceProfile::Parabolic {
            crown_m: 8e-6,
            offset_m: 0.0,
            face_width_m: b,
        }
        .sample(s.nodes_m());
        let apex = (0..81).fold(0, |k, i| if hs[i] < hs[k] { i } else { k });
        s.set_elastic(Some(e), apex, Some(asperity.prepared()));
        let h_m: Vec<f64> = hs.iter().map(|v| v - 0.1e-6).collect();
        let prob = FilmProblem {
            h_m: &h_m,
            squeeze_m_s: 0.0,
            dsqueeze_dshift_1_s: 0.0,
            sliding_m_s: 0.02,
            p_top_pa: 5e6,
            p_bot_pa: 101_325.0,
            p_cav_pa: 0.0,
            rheology: Lubricant::seed_table1().at_temperature(383.15),
            piezo: true,
            rheology_iterations: 0,
        };
        s.set_time_step(1e-5);
        s.solve(&prob).expect("film");
        s.commit_deformation();
        let h = s.deformed_film_m().expect("elastic").to_vec();
        let hc = s.contact_film_m().expect("elastic").to_vec();
        assert!(hc.iter().any(|&v| v < 0.0), "the mean planes must meet");
        let d = &s.committed_deformation().d_n;
        let mut lifted = 0;
        for i in 0..81 {
            let want = h[i] - h_m[i];
            assert!(
                (d[i] - want).abs() <= 1e-15,
                "node {i}: {} against {want}",
                d[i]
            );
            if (want - (hc[i] - h_m[i])).abs() > 1e-9 {
                lifted += 1;
            }
        }
        assert!(lifted > 0, "no node past full contact");
    }

    /// The backward differences are exact for a deflection linear in time
    /// (BDF1) and quadratic in time (BDF2, variable steps), and give no rate
    /// to a deflection that stays put (a + b₁ + b₂ = 0): the film's local
    /// rate is then the clearance's alone.
    #[test]
    fn backward_differences_are_exact_for_low_order_histories() {
        let d = |t: f64| [1e-7 + 3e-4 * t - 2.0 * t * t, -5e-8 + 1e-3 * t * t];
        let rate = |t: f64| [3e-4 - 4.0 * t, 2e-3 * t];
        let (dt1, dt2) = (4e-5, 2.5e-5);
        let mut r = DeformationRate::default();
        r.set_time_step(dt1);
        assert_eq!(r.a_1_s, 0.0, "quasi-static before any committed step");
        r.commit(d(0.0).into_iter());
        // One step kept: BDF1, exact for a linear history.
        r.set_time_step(dt1);
        let lin = |t: f64| 1e-7 + 3e-4 * t;
        let mut r1 = DeformationRate::default();
        r1.set_time_step(dt1);
        r1.commit([lin(0.0)].into_iter());
        r1.set_time_step(dt1);
        let v = r1.a_1_s * lin(dt1) + r1.history_m_s[0];
        assert!((v / 3e-4 - 1.0).abs() < 1e-9, "BDF1 {v}");
        // Two steps kept, unequal: BDF2, exact for a quadratic history.
        r.commit(d(dt1).into_iter());
        r.set_time_step(dt2);
        let t = dt1 + dt2;
        for (i, (&di, &vi)) in d(t).iter().zip(&rate(t)).enumerate() {
            let got = r.a_1_s * di + r.history_m_s[i];
            assert!(
                (got - vi).abs() < 1e-9 * vi.abs().max(1e-3),
                "node {i}: {got} vs {vi}"
            );
        }
        // A deflection that stays put has no rate.
        let mut s = DeformationRate::default();
        s.set_time_step(dt1);
        s.commit([2e-7].into_iter());
        s.commit([2e-7].into_iter());
        s.set_time_step(dt2);
        let still = s.a_1_s * 2e-7 + s.history_m_s[0];
        assert!(still.abs() < 1e-12 * 2e-7 * s.a_1_s, "{still}");
    }
}
