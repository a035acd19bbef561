//! Shared helpers of the film tests (included with `mod common_film;`).
#![allow(dead_code)]

use ringlab::physics::lubricant::{Lubricant, RheologyAt};
use ringlab::physics::reynolds::{FilmProblem, ReynoldsSolver};

/// An oil at its reference state: η = 10 mPa·s exactly at ambient pressure.
pub fn rheology() -> RheologyAt {
    Lubricant::seed_table1().at_temperature(383.15)
}

/// An isoviscous, incompressible problem.
pub fn problem<'a>(
    h: &'a [f64],
    u: f64,
    squeeze: f64,
    p_top: f64,
    p_bot: f64,
    p_cav: f64,
) -> FilmProblem<'a> {
    FilmProblem {
        h_m: h,
        squeeze_m_s: squeeze,
        dsqueeze_dshift_1_s: 0.0,
        sliding_m_s: u,
        p_top_pa: p_top,
        p_bot_pa: p_bot,
        p_cav_pa: p_cav,
        rheology: rheology(),
        piezo: false,
        rheology_iterations: 0,
    }
}

/// The smallest deformed film of the last solve (m); the solver must have
/// elastic surfaces.
pub fn min_deformed_film(s: &ReynoldsSolver) -> f64 {
    s.deformed_film_m()
        .expect("elastic surfaces")
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
}
