//! Lubricant rheology: density (seed eq. 4) and Houpert's viscosity
//! (seed eqs. 5–6), docs/model.md §2.
//!
//! Density, with γ the thermal expansion coefficient (1/K):
//!
//! ```text
//! ρ = ρ0 [1 + 0.6e−9 (p − pa) / (1 + 1.7e−9 (p − pa))] [1 − γ (T − T0)]
//! ```
//!
//! Viscosity (T in kelvin, η∞ = 6.31e−5 Pa·s, Cp = 1.98e8 Pa):
//!
//! ```text
//! η = η0 exp{ ln(η0/η∞) [ ((T − 138)/(T0 − 138))^(−S0) (1 + (p − pa)/Cp)^Z − 1 ] }
//! Z  = α0 Cp / ln(η0/η∞),   S0 = β0 (T0 − 138) / ln(η0/η∞)
//! ```
//!
//! pa = 101 325 Pa is the reference pressure of both relations. Below pa the
//! pressure term is clamped at pa (cavitated and sub-ambient films keep the
//! ambient viscosity and density), which keeps `1 + (p − pa)/Cp` positive.

/// Reference (ambient) pressure of both rheology relations (Pa).
pub const P_REF_PA: f64 = 101_325.0;
/// Houpert's limiting viscosity η∞ (Pa·s).
pub const ETA_INF_PA_S: f64 = 6.31e-5;
/// Houpert's pressure constant Cp (Pa).
pub const CP_PA: f64 = 1.98e8;

/// Lubricant properties at the reference state, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lubricant {
    /// Dynamic viscosity η0 at (pa, T0) (Pa·s).
    pub viscosity_pa_s: f64,
    /// Density ρ0 at (pa, T0) (kg/m³).
    pub density_kg_m3: f64,
    /// Reference temperature T0 (K).
    pub reference_temp_k: f64,
    /// Pressure–viscosity coefficient α0 (1/Pa).
    pub pressure_viscosity_1_pa: f64,
    /// Temperature–viscosity coefficient β0 (1/K).
    pub temperature_viscosity_1_k: f64,
    /// Thermal expansion coefficient γ (1/K).
    pub thermal_expansion_1_k: f64,
}

/// Viscosity evaluator at one temperature: the temperature factor and the
/// exponents are computed once so that the pressure dependence costs one
/// `powf` and one `exp` per node.
#[derive(Debug, Clone, Copy)]
pub struct RheologyAt {
    eta0: f64,
    ln_ratio: f64,
    temp_factor: f64,
    z: f64,
    rho_t: f64,
}

impl Lubricant {
    /// The seed's Table 1 oil (the shipped presets' lubricant): η0 = 10
    /// mPa·s and ρ0 = 806 kg/m³ at T0 = 383.15 K, α0 = 2e−8 1/Pa, β0 =
    /// 0.04 1/K, γ = 6.4e−4 1/K; the tests' reference oil.
    pub fn seed_table1() -> Self {
        Self {
            viscosity_pa_s: 0.010,
            density_kg_m3: 806.0,
            reference_temp_k: 383.15,
            pressure_viscosity_1_pa: 2e-8,
            temperature_viscosity_1_k: 0.04,
            thermal_expansion_1_k: 6.4e-4,
        }
    }

    /// Houpert's piezo-viscous exponent Z = α0 Cp / ln(η0/η∞).
    pub fn z(&self) -> f64 {
        self.pressure_viscosity_1_pa * CP_PA / (self.viscosity_pa_s / ETA_INF_PA_S).ln()
    }

    /// Houpert's thermo-viscous exponent S0 = β0 (T0 − 138) / ln(η0/η∞).
    pub fn s0(&self) -> f64 {
        self.temperature_viscosity_1_k * (self.reference_temp_k - 138.0)
            / (self.viscosity_pa_s / ETA_INF_PA_S).ln()
    }

    /// Prepares the rheology at film temperature `temp_k`.
    pub fn at_temperature(&self, temp_k: f64) -> RheologyAt {
        let ln_ratio = (self.viscosity_pa_s / ETA_INF_PA_S).ln();
        let theta = ((temp_k - 138.0) / (self.reference_temp_k - 138.0)).max(1e-6);
        RheologyAt {
            eta0: self.viscosity_pa_s,
            ln_ratio,
            temp_factor: theta.powf(-self.s0()),
            z: self.z(),
            rho_t: self.density_kg_m3
                * (1.0 - self.thermal_expansion_1_k * (temp_k - self.reference_temp_k)),
        }
    }

    /// Viscosity η(p, T) (Pa·s), seed eq. 5.
    pub fn viscosity_pa_s(&self, p_pa: f64, temp_k: f64) -> f64 {
        self.at_temperature(temp_k).viscosity_pa_s(p_pa)
    }

    /// Density ρ(p, T) (kg/m³), seed eq. 4.
    pub fn density_kg_m3(&self, p_pa: f64, temp_k: f64) -> f64 {
        self.at_temperature(temp_k).density_kg_m3(p_pa)
    }
}

impl RheologyAt {
    /// Viscosity at pressure `p_pa` (Pa·s).
    #[inline]
    pub fn viscosity_pa_s(&self, p_pa: f64) -> f64 {
        let dp = (p_pa - P_REF_PA).max(0.0);
        let pf = pressure_factor(dp / CP_PA, self.z);
        self.eta0 * (self.ln_ratio * (self.temp_factor * pf - 1.0)).exp()
    }

    /// Density at pressure `p_pa` (kg/m³).
    #[inline]
    pub fn density_kg_m3(&self, p_pa: f64) -> f64 {
        let dp = (p_pa - P_REF_PA).max(0.0);
        self.rho_t * (1.0 + 0.6e-9 * dp / (1.0 + 1.7e-9 * dp))
    }

    /// Viscosity, its pressure slope, density and its pressure slope:
    /// (η, dη/dp, ρ, dρ/dp) in (Pa·s, s, kg/m³, kg/(m³·Pa)). The slopes are
    /// zero below pa, where both relations are clamped.
    #[inline]
    pub fn with_slopes(&self, p_pa: f64) -> (f64, f64, f64, f64) {
        let (eta, deta, rho, drho, _) = self.with_slopes_and_log(p_pa);
        (eta, deta, rho, drho)
    }

    /// [`RheologyAt::with_slopes`] and ln(η/η0) (−), which the viscosity's
    /// exponent gives for free.
    #[inline]
    pub fn with_slopes_and_log(&self, p_pa: f64) -> (f64, f64, f64, f64, f64) {
        let dp = p_pa - P_REF_PA;
        if dp <= 0.0 {
            let e = self.ln_ratio * (self.temp_factor - 1.0);
            return (self.eta0 * e.exp(), 0.0, self.rho_t, 0.0, e);
        }
        let base = 1.0 + dp / CP_PA;
        let pf = pressure_factor(dp / CP_PA, self.z);
        let e = self.ln_ratio * (self.temp_factor * pf - 1.0);
        let eta = self.eta0 * e.exp();
        let deta = eta * self.ln_ratio * self.temp_factor * self.z * pf / (CP_PA * base);
        let den = 1.0 + 1.7e-9 * dp;
        let rho = self.rho_t * (1.0 + 0.6e-9 * dp / den);
        let drho = self.rho_t * 0.6e-9 / (den * den);
        (eta, deta, rho, drho, e)
    }

    /// Viscosity at the ambient pressure and this temperature (Pa·s).
    pub fn ambient_viscosity_pa_s(&self) -> f64 {
        self.viscosity_pa_s(P_REF_PA)
    }
}

/// Below this reduced pressure x = (p − pa)/Cp (≈ 10 MPa) the pressure
/// factor (1 + x)^Z is summed as its binomial series.
const SERIES_LIMIT: f64 = 0.05;

/// (1 + x)^z for x ≥ 0 and 0 < z < 1 (Houpert's pressure factor): for
/// x < [`SERIES_LIMIT`] by the binomial series Σ C(z, k) x^k, whose terms
/// fall at least as fast as x^k (|C(z, k)| ≤ 1 for 0 < z < 1), summed
/// until a term no longer changes the sum (at most 14 terms at x = 0.05,
/// where 0.05^14 < 1e−18); above, `powf`. The series is several times
/// cheaper than `powf` and agrees with it to round-off (a few ulp, checked
/// in the tests), and most nodes of a ring film are below 10 MPa.
#[inline]
fn pressure_factor(x: f64, z: f64) -> f64 {
    if !(x < SERIES_LIMIT && (0.0..1.0).contains(&z)) {
        return (1.0 + x).powf(z);
    }
    let mut sum = 1.0;
    let mut term = 1.0;
    let mut k = 0.0;
    while k < 20.0 {
        term *= (z - k) / (k + 1.0) * x;
        let next = sum + term;
        if next == sum {
            break;
        }
        sum = next;
        k += 1.0;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::pressure_factor;

    /// The series agrees with `powf` to a few ulp over the series range
    /// and the Z of real oils (0.4–0.9), and is exact at x = 0.
    #[test]
    fn pressure_factor_matches_powf() {
        for &z in &[0.4, 0.6, 0.7817404998395735, 0.9] {
            assert_eq!(pressure_factor(0.0, z), 1.0);
            for i in 0..=5000 {
                let x = 0.05 * i as f64 / 5000.0;
                let exact = (1.0 + x).powf(z);
                let got = pressure_factor(x, z);
                assert!(
                    ((got - exact) / exact).abs() < 8.0 * f64::EPSILON,
                    "x = {x}, z = {z}: {got} vs {exact}"
                );
            }
        }
    }
}
