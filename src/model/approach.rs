//! The rigid-body approach allowance of the ring models' force balance
//! with elastic surfaces (docs/model.md §12.3).

/// The rigid-body approach allowance per unit line load, H/W (m per N/m),
/// of a step with elastic surfaces (composite modulus `composite_modulus_pa`,
/// None for rigid surfaces: 0). There a station's clearance c is the
/// rigid-body approach of ring and liner (`physics::elastic_film`), which
/// turns negative where the bodies are pressed into each other, while the
/// force balances' brackets and step limits work on a positive,
/// multiplicative measure of the smallest clearance. They use c_min + H
/// instead, with H twice the bound of the half-space approach under the
/// load W gathered on one face element (b/n_x wide,
/// `ElasticFilm::variation_bound_m`):
///
/// ```text
/// H = 2 · (2 W/(π E')) (1 + ln(2 n_x)),
/// ```
///
/// W the whole ring's load on the station with the shortest arc (the
/// flexible ring; |applied| · πD/ℓ_min) or the ring's line load (the
/// rigid ring in a round bore): no station's film can need a deeper
/// approach. Zero for rigid surfaces, where the clearance is the film and
/// stays positive.
pub fn approach_per_load_m(composite_modulus_pa: Option<f64>, nodes_x: usize) -> f64 {
    composite_modulus_pa.map_or(0.0, |e| {
        2.0 * (2.0 / (std::f64::consts::PI * e)) * (1.0 + (2.0 * nodes_x as f64).ln())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// H = (H/W) W must exceed the approach a film can need: Hertz's line contact
    /// (docs/model.md §12.3, `tests/ehl_hertz.rs`) under the whole load,
    /// −c = (2w/(πE'))(ln(2L/a) + ½), from light to heavy loads on the
    /// shipped face (b = 1.15 mm, 8 µm barrel: R_x = b²/(8 c_crown)).
    #[test]
    fn the_allowance_exceeds_the_hertz_approach() {
        let (b, crown, e) = (1.15e-3, 8e-6, 1.115e11);
        let r = b * b / (8.0 * crown);
        for w in [1e2, 1e3, 1e4, 1e5, 1e6] {
            let a = (4.0 * w * r / (PI * e)).sqrt().min(b / 2.0);
            let hertz = 2.0 * w / (PI * e) * ((2.0 * b / a).ln() + 0.5);
            let h = approach_per_load_m(Some(e), 81) * w;
            assert!(h > hertz, "w {w}: H {h} vs Hertz approach {hertz}");
        }
    }
}
