//! The lubricant's shear law: the Couette (sliding) shear stress a film of
//! thickness h carries at the sliding speed U, docs/model.md §6.
//!
//! - Newtonian (seed eq. 16, the default): τ_c = η U / h.
//! - Eyring (Ree–Eyring sinh law, the form of Johnson & Tevaarwerk's
//!   traction model, *Proc. R. Soc. A* 356, 1977): the shear rate
//!   γ̇ = U / h of a Couette film and its stress are related by
//!   η γ̇ = τ0 sinh(τ / τ0), so
//!
//!   ```text
//!   τ_c = τ0 asinh(η U / (h τ0))
//!   ```
//!
//!   with τ0 the Eyring stress (`surface.eyring_stress_mpa`, the same τ0 as
//!   the boundary friction's). It is Newtonian where η U / h ≪ τ0 (the
//!   relative difference is (ηU/(hτ0))²/6) and grows only logarithmically
//!   beyond: a piezo-viscous film at GPa pressures, whose Newtonian
//!   viscosity is 10⁶–10⁹ times the ambient one, no longer gives a shear
//!   stress of the order of its pressure.
//!
//! The Poiseuille part −(h/2) ∂p/∂x of the wall stress stays Newtonian
//! (the Reynolds equation is Newtonian); it matters in the inlet and the
//! outlet, where the viscosity is near the ambient one.

/// How the film's sliding (Couette) shear stress follows from the shear rate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ShearLaw {
    /// τ_c = η U / h (seed eq. 16).
    #[default]
    Newtonian,
    /// τ_c = τ0 asinh(η U / (h τ0)), τ0 the Eyring stress.
    Eyring,
}

impl ShearLaw {
    /// The Couette shear stress (Pa) on the ring of a film of viscosity
    /// `eta_pa_s` and thickness `h_m` > 0 at the sliding speed `u_m_s`
    /// (signed as U), with the Eyring stress `tau0_pa` (> 0 for
    /// [`ShearLaw::Eyring`]; a non-positive τ0 falls back to Newtonian).
    pub fn couette_stress_pa(self, eta_pa_s: f64, u_m_s: f64, h_m: f64, tau0_pa: f64) -> f64 {
        let newtonian = eta_pa_s * u_m_s / h_m;
        match self {
            ShearLaw::Newtonian => newtonian,
            ShearLaw::Eyring if tau0_pa > 0.0 => tau0_pa * (newtonian / tau0_pa).asinh(),
            ShearLaw::Eyring => newtonian,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Below τ0 the Eyring stress is the Newtonian one to the series
    /// τ0 asinh(s) = τ0 (s − s³/6 + …) with s = ηU/(hτ0): at s = 1e-3 the
    /// relative difference is s²/6 = 1.7e-7 (tolerance 1e-6, round-off far
    /// below); far above, τ0 ln(2s) within τ0/(4s²) (asinh(s) − ln(2s) =
    /// 1/(4s²) + O(s⁻⁴)). The sign follows U.
    #[test]
    fn eyring_is_newtonian_below_tau0_and_logarithmic_far_above() {
        let tau0 = 2.0e6;
        let (eta, h) = (0.01, 1.0e-6);
        // s = 1e-3: U = s τ0 h / η = 0.2 m/s.
        let u = 1e-3 * tau0 * h / eta;
        let n = ShearLaw::Newtonian.couette_stress_pa(eta, u, h, tau0);
        let e = ShearLaw::Eyring.couette_stress_pa(eta, u, h, tau0);
        assert!((n - eta * u / h).abs() <= 1e-12 * n);
        assert!(((e - n) / n).abs() < 1e-6, "{e} {n}");
        assert!(e < n);
        // s = 1e4 (a piezo-viscous film at GPa pressure).
        let eta_hi = 1e4 * tau0 * h / 10.0;
        let e_hi = ShearLaw::Eyring.couette_stress_pa(eta_hi, 10.0, h, tau0);
        let log = tau0 * (2.0e4_f64).ln();
        assert!((e_hi - log).abs() <= tau0 / (4.0 * 1e8) + 1e-9 * log);
        let neg = ShearLaw::Eyring.couette_stress_pa(eta_hi, -10.0, h, tau0);
        assert_eq!(neg, -e_hi);
        // Without an Eyring stress the law cannot act: Newtonian.
        assert_eq!(
            ShearLaw::Eyring.couette_stress_pa(eta, u, h, 0.0),
            ShearLaw::Newtonian.couette_stress_pa(eta, u, h, 0.0)
        );
    }

    /// The Eyring law inverts the sinh relation η γ̇ = τ0 sinh(τ/τ0) of a
    /// Couette film (γ̇ = U/h) to round-off, across ten decades of s.
    #[test]
    fn eyring_stress_satisfies_the_sinh_law() {
        let tau0 = 3.0e6;
        let h = 2.0e-7;
        for k in -5..=5 {
            let s = 10f64.powi(k);
            let eta = 0.01;
            let u = s * tau0 * h / eta;
            let tau = ShearLaw::Eyring.couette_stress_pa(eta, u, h, tau0);
            let back = tau0 * (tau / tau0).sinh();
            assert!(
                ((back - eta * u / h) / (eta * u / h)).abs() < 1e-12,
                "s = {s}"
            );
        }
    }
}
