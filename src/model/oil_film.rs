//! The oil-film values of a step with the mass-conserving film
//! (docs/model.md §12.5): inlet and outlet film fractions, the oil flows
//! and the film left on the liner, summed round the ring.

use super::frame::Frame;
use crate::physics::conjunction::Conjunction;

/// Sliding speeds below this (m/s) count as a reversal, where the film left
/// behind, q_out/|U|, is not defined.
const REVERSAL_M_S: f64 = 1e-3;

/// Fills the frame's oil values from the station films, each with the
/// circumferential length it stands for (m); `u` the sliding speed (m/s),
/// `rho` the oil density (kg/m³). Nothing for a Swift–Stieber film.
pub fn fill_oil_frame<'a>(
    films: impl Iterator<Item = (f64, &'a Conjunction)>,
    u: f64,
    rho: f64,
    frame: &mut Frame,
) {
    let (mut len, mut inlet, mut outlet) = (0.0, 0.0, 0.0);
    let (mut top, mut bottom, mut storage) = (0.0, 0.0, 0.0);
    let mut any = false;
    for (l, c) in films {
        let Some((t, b, s, th_in)) = c.oil_flows() else {
            continue;
        };
        any = true;
        let phi = c.film().film_fraction();
        let n = phi.len();
        let out_node = if u >= 0.0 { n - 2 } else { 1 };
        len += l;
        inlet += l * th_in;
        outlet += l * phi[out_node];
        top += l * t;
        bottom += l * b;
        storage += l * s;
    }
    if !any || len <= 0.0 {
        return;
    }
    frame.inlet_film_fraction = inlet / len;
    frame.outlet_film_fraction = outlet / len;
    frame.oil_flow_top_kg_s = top;
    frame.oil_flow_bottom_kg_s = bottom;
    frame.oil_storage_kg_s = storage;
    // Outflow at the trailing edge: the bottom edge for U > 0 (liner moving
    // towards +x), the top edge for U < 0; per unit length, in volume.
    let q_out = if u >= 0.0 { bottom } else { -top } / (len * rho);
    frame.oil_left_m = if u.abs() > REVERSAL_M_S {
        q_out / u.abs()
    } else {
        f64::NAN
    };
}
