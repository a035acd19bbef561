//! Backward-difference history of the clearance h_m for the implicit squeeze
//! and inertia terms (PHYSICS.md §7).
//!
//! - squeeze: BDF2 `ḣ_n = (3h_n − 4h_{n−1} + h_{n−2}) / (2Δt)` once two
//!   earlier values exist, BDF1 `(h_n − h_{n−1})/Δt` with one;
//! - inertia: `ḧ_n = (h_n − 2h_{n−1} + h_{n−2}) / Δt²` (first order; the
//!   ring inertia is about 1 % of the film stiffness at 1° steps, so its
//!   truncation error is negligible).

/// The last two accepted values of a clearance.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct History {
    /// h_{n−1} (m), if any.
    pub h1: Option<f64>,
    /// h_{n−2} (m), if any.
    pub h2: Option<f64>,
    /// h_{n−3} (m), if any (for the predictor only).
    pub h3: Option<f64>,
}

/// ḣ = a h + b and ḧ = c h + d at the new level, for a candidate h.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// dḣ/dh (1/s).
    pub a: f64,
    /// ḣ at h = 0 (m/s).
    pub b: f64,
    /// dḧ/dh (1/s²).
    pub c: f64,
    /// ḧ at h = 0 (m/s²).
    pub d: f64,
}

impl Rates {
    /// ḣ(h) (m/s).
    pub fn velocity(&self, h: f64) -> f64 {
        self.a * h + self.b
    }

    /// ḧ(h) (m/s²).
    pub fn acceleration(&self, h: f64) -> f64 {
        self.c * h + self.d
    }
}

impl History {
    /// Pushes an accepted value.
    pub fn push(&mut self, h: f64) {
        self.h3 = self.h2;
        self.h2 = self.h1;
        self.h1 = Some(h);
    }

    /// The discrete rates for step `dt_s`.
    pub fn rates(&self, dt_s: f64) -> Rates {
        match (self.h1, self.h2) {
            (Some(h1), Some(h2)) => Rates {
                a: 1.5 / dt_s,
                b: (-4.0 * h1 + h2) / (2.0 * dt_s),
                c: 1.0 / (dt_s * dt_s),
                d: (-2.0 * h1 + h2) / (dt_s * dt_s),
            },
            (Some(h1), None) => Rates {
                a: 1.0 / dt_s,
                b: -h1 / dt_s,
                c: 0.0,
                d: 0.0,
            },
            _ => Rates {
                a: 0.0,
                b: 0.0,
                c: 0.0,
                d: 0.0,
            },
        }
    }

    /// A first-guess extrapolation of the next value.
    pub fn predict(&self) -> Option<f64> {
        match (self.h1, self.h2) {
            (Some(h1), Some(h2)) => {
                // Quadratic extrapolation in log h (the clearance varies over
                // decades near the reversals), limited to a factor 2.
                let l1 = h1.ln();
                let l2 = h2.ln();
                let guess = match self.h3 {
                    Some(h3) => 3.0 * l1 - 3.0 * l2 + h3.ln(),
                    None => 2.0 * l1 - l2,
                };
                Some(guess.exp().clamp(0.5 * h1, 2.0 * h1))
            }
            (Some(h1), None) => Some(h1),
            _ => None,
        }
    }
}
