//! docs/model.md §9 with a non-uniform installed contact pressure
//! p_e(θ) = p̄_e (1 + a_n cos n θ) (issue 3): the flexible ring shares the
//! load's order-n departure between its own bending and the film.
//!
//! Closed form (a complete ring on a linear foundation, quasi-static):
//! a radial load q_n cos n θ on an inextensional ring deflects it by
//! u_n = q_n R⁴ / (E I (n² − 1)²), i.e. the ring's radial stiffness to order
//! n is K_n = E I (n² − 1)² / R⁴ (the static limit of Hoppe's frequencies,
//! ω_n² = K_n / (m' (n² + 1)/n²)). On a film of stiffness k = −∂w/∂c the film
//! carries the fraction k / (k + K_n) of the departure and the ring the rest.
//! The ring here has its end gap (free ends, softer than the complete ring
//! to loads symmetric about the gap), and the film is not linear over the
//! ±20 % load swing, so the ring's share 1 − fraction is bounded, not
//! matched: at most the complete ring's share (the gap only softens it; 2 %
//! allowance for the film's non-linearity) and at least 3/4 of it (the
//! 0.25 mm gap is 0.09 % of the circumference: it cannot soften order 2 or 4
//! by a quarter). Measured: 0.88 of the complete ring's share at orders
//! 2 and 4. The rigid ring carries none of it (a uniform film).

use ringlab::model::flexible::FlexibleRing;
use ringlab::model::rigid::Boundary;
use ringlab::model::step_context::StepContext;
use ringlab::model::{Frame, Params};
use ringlab::physics::conjunction::{Conjunction, StationState};
use ringlab::preset::{load_preset, to_params};

/// 0.06 s of steady sliding: many times the film's squeeze time constant
/// (c/k ≈ 1 ms here) and the ring's damped vibration.
const STEPS: usize = 300;

fn params(order: u32, amplitude: f64) -> Params {
    let lp = load_preset(
        concat!(env!("CARGO_MANIFEST_DIR"), "/presets/crf450r_motored.toml"),
        &[],
    )
    .expect("preset");
    let mut p = to_params(&lp).expect("params");
    p.ring.pressure_fourier = vec![(order, amplitude)];
    // A round bore: the pressure distribution alone loads the ring.
    p.bore = Default::default();
    p.piezo_viscous = false;
    p
}

/// Steady sliding at 5 m/s, stepped until the ring's vibration and the
/// squeeze film have died out (quasi-static); returns the carried fraction
/// of the order-n departure and the static film stiffness at the mean
/// clearance.
fn carried_fraction(p: &Params, order: u32, rigid: bool) -> (f64, f64) {
    let mut ring = FlexibleRing::new(p, rigid).expect("ring");
    let temp_k = p.lubricant.reference_temp_k;
    let ctx = StepContext {
        crank_deg: 90.0,
        dt_s: 2.0e-4,
        displacement_m: 0.03,
        elastic_pressure_pa: p.elastic_pressure_at_pa(0.03),
        sliding_m_s: 5.0,
        piston_acceleration_m_s2: 0.0,
        p_chamber_pa: 1.0e5,
        p_crankcase_pa: 1.0e5,
        temp_k,
        rheology: p.lubricant.at_temperature(temp_k),
    };
    let bc = Boundary {
        p_top_pa: 1.0e5,
        p_bot_pa: 1.0e5,
        p_back_pa: 1.0e5,
    };
    let mut frame = Frame::empty(90.0);
    for _ in 0..STEPS {
        ring.step(&ctx, &bc, &mut frame).expect("step");
    }
    let theta = ring.stations_theta_rad().to_vec();
    let trib = ring.tributary_lengths_m();
    let loads = ring.station_loads();
    let extra = ring.elastic_load_departure_n_per_m();
    let len: f64 = trib.iter().sum();
    let w: Vec<f64> = loads.iter().map(|l| l.w_hydro + l.w_asperity).collect();
    let w_mean = w.iter().zip(trib).map(|(a, l)| a * l).sum::<f64>() / len;
    // The steps' own stiffness includes the squeeze (2/Δt ∂w/∂ċ): the
    // static stiffness comes from a separate steady solve at the mean
    // clearance.
    let mut conj = Conjunction::new(
        p.numerics.nodes_x,
        p.ring.face_width_m,
        &p.ring.profile,
        p.asperity_model(),
        p.friction,
    );
    let steady = conj
        .loads(&StationState {
            clearance_m: frame.h_m_m,
            squeeze_m_s: 0.0,
            dsqueeze_dclearance_1_s: 0.0,
            sliding_m_s: ctx.sliding_m_s,
            p_top_pa: bc.p_top_pa,
            p_bot_pa: bc.p_bot_pa,
            p_cav_pa: p.cavitation_pressure_pa,
            rheology: ctx.rheology,
            piezo: false,
            rheology_iterations: 0,
        })
        .expect("steady film");
    let k_mean = -(steady.dw_hydro + steady.dw_asperity);
    // Order-n cosine components of the film load's and the applied load's
    // departures from their means.
    let comp = |v: &[f64], mean: f64| -> f64 {
        theta
            .iter()
            .zip(v)
            .zip(trib)
            .map(|((t, a), l)| (a - mean) * (order as f64 * t).cos() * l)
            .sum::<f64>()
    };
    (comp(&w, w_mean) / comp(extra, 0.0), k_mean)
}

#[test]
fn film_carries_the_closed_form_share_of_a_pressure_distribution() {
    for order in [2_u32, 4] {
        let p = params(order, 0.2);
        let (fraction, k) = carried_fraction(&p, order, false);
        let r = p.ring.centroid_radius_m(p.engine.bore_m);
        let b = p.ring.face_width_m;
        let d = p.ring.radial_thickness_m;
        let ei = p.ring.youngs_modulus_pa * b * d.powi(3) / 12.0;
        let n2 = (order * order) as f64;
        let k_ring = ei * (n2 - 1.0).powi(2) / r.powi(4);
        let closed = k / (k + k_ring);
        println!(
            "order {order}: film stiffness {k:.3e} N/m², ring K_n {k_ring:.3e} N/m², \
             carried {fraction:.4} (complete ring {closed:.4})"
        );
        let share = (1.0 - fraction) / (1.0 - closed);
        println!("order {order}: ring's share / complete ring's share {share:.3}");
        assert!((0.75..=1.02).contains(&share), "order {order}");
        let (rigid_fraction, _) = carried_fraction(&p, order, true);
        println!("order {order}: rigid ring carries {rigid_fraction:.2e}");
        assert!(rigid_fraction.abs() < 1e-6);
    }
}
