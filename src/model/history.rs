//! Backward-difference history of the clearance h_m for the implicit squeeze
//! and inertia terms (docs/model.md §7).
//!
//! - squeeze: BDF2 `ḣ_n = (3h_n − 4h_{n−1} + h_{n−2}) / (2Δt)` once two
//!   earlier values exist, BDF1 `(h_n − h_{n−1})/Δt` with one;
//! - inertia: `ḧ_n = (h_n − 2h_{n−1} + h_{n−2}) / Δt²` (first order; the
//!   ring inertia is about 1 % of the film stiffness at 1° steps, so its
//!   truncation error is negligible).
//!
//! A step may be split into sub-steps where the coupled solve needs it, so
//! the spacing may vary: with ω = Δt_n/Δt_{n−1} the variable-step forms
//! (Hairer, Nørsett & Wanner, *Solving ODEs I*, §III.5) are
//!
//! ```text
//! ḣ_n = [ (1+2ω)/(1+ω) h_n − (1+ω) h_{n−1} + ω²/(1+ω) h_{n−2} ] / Δt_n
//! ḧ_n = 2 [ (h_n − h_{n−1})/Δt_n − (h_{n−1} − h_{n−2})/Δt_{n−1} ] / (Δt_n + Δt_{n−1})
//! ```
//!
//! which are the ones above for ω = 1.

/// The last two accepted values of a clearance.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct History {
    /// h_{n−1} (m), if any.
    pub h1: Option<f64>,
    /// h_{n−2} (m), if any.
    pub h2: Option<f64>,
    /// h_{n−3} (m), if any (for the predictor only).
    pub h3: Option<f64>,
    /// The spacing t_{n−1} − t_{n−2} (s) between h1 and h2, if known
    /// (unknown: taken equal to the coming step).
    pub dt1_s: Option<f64>,
    /// The spacing t_{n−2} − t_{n−3} (s) between h2 and h3, if known.
    pub dt2_s: Option<f64>,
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
    /// Pushes an accepted value reached after a step of `dt_s` (s) from the
    /// last one (the start value: any step, it is not used).
    pub fn push(&mut self, h: f64, dt_s: f64) {
        self.h3 = self.h2;
        self.h2 = self.h1;
        self.dt2_s = self.dt1_s;
        self.dt1_s = self.h2.map(|_| dt_s);
        self.h1 = Some(h);
    }

    /// The discrete rates for step `dt_s`.
    pub fn rates(&self, dt_s: f64) -> Rates {
        match (self.h1, self.h2) {
            (Some(h1), Some(h2)) => {
                let dp = self.dt1_s.unwrap_or(dt_s);
                let w = dt_s / dp;
                Rates {
                    a: (1.0 + 2.0 * w) / ((1.0 + w) * dt_s),
                    b: (-(1.0 + w) * h1 + w * w / (1.0 + w) * h2) / dt_s,
                    c: 2.0 / ((dt_s + dp) * dt_s),
                    d: 2.0 / (dt_s + dp) * (-h1 / dt_s - (h1 - h2) / dp),
                }
            }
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

    /// The stored clearances h1, h2, h3 (m; absent ones left out).
    pub fn values(&self) -> Vec<f64> {
        [self.h1, self.h2, self.h3].into_iter().flatten().collect()
    }

    /// [`History::predict`] of the values shifted by `offset` (m), the
    /// shift taken off again: the extrapolation of a clearance measured
    /// from elsewhere. A distorted bore's ring has h_m = c_min − offset,
    /// offset the (negative) bore gap at its tightest station: h_m is then
    /// dominated by the bore, and a relative (log) extrapolation of h_m
    /// would move c_min by a multiple of itself; extrapolated as c_min it
    /// moves by at most a factor 2.
    pub fn predict_shifted(&self, offset: f64) -> Option<f64> {
        let shifted = History {
            h1: self.h1.map(|h| h + offset),
            h2: self.h2.map(|h| h + offset),
            h3: self.h3.map(|h| h + offset),
            ..*self
        };
        shifted.predict().map(|c| c - offset)
    }

    /// A first-guess extrapolation of the next value (as if the steps were
    /// equal).
    pub fn predict(&self) -> Option<f64> {
        match (self.h1, self.h2) {
            (Some(h1), Some(h2)) if h1 <= 0.0 || h2 <= 0.0 || self.h3.is_some_and(|h| h <= 0.0) => {
                // A clearance that is not positive (the rigid-body approach
                // of elastic surfaces): quadratic extrapolation in h itself,
                // limited to twice the last change.
                let guess = match self.h3 {
                    Some(h3) => 3.0 * h1 - 3.0 * h2 + h3,
                    None => 2.0 * h1 - h2,
                };
                let span = 2.0 * (h1 - h2).abs();
                Some(guess.clamp(h1 - span, h1 + span))
            }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A distorted bore's ring: h_m = c_min − offset with offset = −30 µm,
    /// c_min 20 → 8.26 µm over the last two steps. The log extrapolation of
    /// h_m itself predicts h_m = 29.6 µm, c_min = −0.4 µm (no film); as
    /// c_min it falls by at most a factor 2.
    #[test]
    fn the_shifted_prediction_extrapolates_the_smallest_clearance() {
        let offset = -30e-6;
        let mut h = History::default();
        h.push(20e-6 - offset, 1e-4);
        h.push(8.26e-6 - offset, 1e-4);
        let plain = h.predict().expect("prediction") + offset;
        assert!(plain < 0.0, "plain {plain}");
        let c = h.predict_shifted(offset).expect("prediction") + offset;
        assert!((0.499 * 8.26e-6..8.26e-6).contains(&c), "shifted {c}");
        // Without an offset it is the plain prediction.
        assert_eq!(h.predict_shifted(0.0), h.predict());
    }

    /// The variable-step BDF2 rates are exact for a quadratic h(t), the
    /// uniform ones their ω = 1 case.
    #[test]
    fn variable_step_rates_are_exact_for_a_quadratic() {
        let f = |t: f64| 2.0 + 3.0 * t - 5.0 * t * t;
        let (t2, t1, t0) = (0.0, 0.4, 0.5);
        let mut h = History::default();
        h.push(f(t2), 0.0);
        h.push(f(t1), t1 - t2);
        let r = h.rates(t0 - t1);
        assert!((r.velocity(f(t0)) - (3.0 - 10.0 * t0)).abs() < 1e-12);
        assert!((r.acceleration(f(t0)) - (-10.0)).abs() < 1e-9);
        let mut u = History::default();
        u.push(1.0, 0.1);
        u.push(1.5, 0.1);
        let r = u.rates(0.1);
        assert!((r.a - 1.5 / 0.1).abs() < 1e-12);
        assert!((r.b - (-4.0 * 1.5 + 1.0) / 0.2).abs() < 1e-12);
        assert!((r.c - 100.0).abs() < 1e-9 && (r.d - (-3.0 + 1.0) * 100.0).abs() < 1e-9);
    }

    /// A history through zero (the rigid-body approach of elastic surfaces
    /// may be negative) extrapolates in h itself: a straight line exactly,
    /// and never the logarithm of a negative clearance.
    #[test]
    fn a_clearance_through_zero_extrapolates_linearly() {
        let mut h = History::default();
        for v in [2e-8, 0.5e-8, -1e-8] {
            h.push(v, 1e-4);
        }
        let next = h.predict().expect("a guess");
        assert!((next - (-2.5e-8)).abs() < 1e-20, "{next}");
    }
}
