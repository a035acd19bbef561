//! The Wiebe single-zone synthesis (Heywood §9.2) behind the fired presets:
//! with no heat release it reduces to isentropic compression and expansion
//! P V^γ = const; with heat release the trace peaks at the requested
//! pressure after TDC.

use ringlab::physics::cylinder_pressure::{Cylinder, CylinderPressure, Wiebe, WiebeTarget};
use ringlab::physics::kinematics::Kinematics;

fn cyl() -> Cylinder {
    Cylinder {
        bore_m: 0.096,
        compression_ratio: 12.0,
        kinematics: Kinematics::new(0.0621, 0.107, 4000.0),
    }
}

fn wiebe(target: WiebeTarget) -> Wiebe {
    Wiebe {
        start_deg: -20.0,
        duration_deg: 54.0,
        shape: 2.0,
        efficiency: 5.0,
        gamma: 1.32,
        target,
    }
}

#[test]
fn no_heat_is_isentropic() {
    let c = cyl();
    let p = CylinderPressure::wiebe(c, 1e5, 1e5, &wiebe(WiebeTarget::HeatInputJ(0.0)));
    let v_bdc = c.volume_m3(std::f64::consts::PI);
    for deg in [-150.0, -90.0, -30.0, 0.0, 45.0, 120.0] {
        let exact = 1e5 * (v_bdc / c.volume_m3(f64::to_radians(deg))).powf(1.32);
        let got = p.at(deg);
        // RK4 at 0.05° steps: error far below 1e−6 relative.
        assert!(
            ((got - exact) / exact).abs() < 1e-6,
            "{deg}°: {got} vs {exact}"
        );
    }
}

#[test]
fn peak_matches_target() {
    let p = CylinderPressure::wiebe(cyl(), 1e5, 1.1e5, &wiebe(WiebeTarget::PeakPa(55e5)));
    let (peak, at) = p.peak();
    println!("peak {:.3} bar at {at:.1}°", peak / 1e5);
    assert!(((peak - 55e5) / 55e5).abs() < 1e-3);
    assert!(at > 0.0 && at < 40.0, "peak at {at}°");
    // Exhaust stroke at the exhaust pressure.
    assert!((p.at(270.0) - 1.1e5).abs() < 1.0);
}
