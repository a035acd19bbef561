//! The chamber (cylinder) gas pressure over the cycle, P_chamber(φ).
//!
//! Three sources:
//!
//! - **Motored**: polytropic compression and expansion of the trapped charge
//!   between the BDCs around firing TDC, `P = P_in (V_bdc / V(φ))^n` for
//!   φ ∈ [−180°, 180°]; the intake stroke at `P_in`, the exhaust stroke at
//!   `P_ex`. Valve timing and heat loss beyond the exponent are ignored.
//! - **Wiebe**: a single-zone heat-release synthesis of a fired trace
//!   (Heywood, *Internal Combustion Engine Fundamentals*, §9.2): from the
//!   closed-cycle energy balance with constant γ,
//!   `dP/dφ = (γ − 1)/V dQ/dφ − γ P/V dV/dφ`, and the Wiebe burn fraction
//!   `x_b = 1 − exp(−a ((φ − φ_0)/Δφ)^(m + 1))`, `Q = Q_in x_b`, integrated
//!   with RK4 on a 0.05° grid from IVC at −180° to EVO at 180°. The heat input
//!   is either given or found (secant iteration) so that the trace peaks at a
//!   given pressure.
//! - **Table**: measured points (crank angle, pressure), interpolated
//!   linearly and periodically over the 720° cycle.
//!
//! The cylinder volume is `V(φ) = V_c + (π/4) B² s(φ)`, `V_c = V_d/(r_c − 1)`.

use super::interp::linear_periodic;
use super::kinematics::Kinematics;

/// Cylinder geometry needed for the volume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Bore B (m).
    pub bore_m: f64,
    /// Compression ratio r_c (−).
    pub compression_ratio: f64,
    /// Kinematics (stroke, con-rod).
    pub kinematics: Kinematics,
}

impl Cylinder {
    /// Displaced volume V_d = (π/4) B² · stroke (m³).
    pub fn displaced_volume_m3(&self) -> f64 {
        0.25 * std::f64::consts::PI * self.bore_m.powi(2) * 2.0 * self.kinematics.crank_radius_m
    }

    /// Clearance volume V_c = V_d / (r_c − 1) (m³).
    pub fn clearance_volume_m3(&self) -> f64 {
        self.displaced_volume_m3() / (self.compression_ratio - 1.0)
    }

    /// Cylinder volume V(φ) (m³).
    pub fn volume_m3(&self, phi_rad: f64) -> f64 {
        self.clearance_volume_m3()
            + 0.25
                * std::f64::consts::PI
                * self.bore_m.powi(2)
                * self.kinematics.displacement_m(phi_rad)
    }
}

/// Wiebe heat-release parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wiebe {
    /// Start of combustion φ_0 (deg).
    pub start_deg: f64,
    /// Combustion duration Δφ (deg).
    pub duration_deg: f64,
    /// Shape factor m (−).
    pub shape: f64,
    /// Efficiency parameter a (−), 5 for 99.3 % burnt at the end.
    pub efficiency: f64,
    /// Ratio of specific heats of the charge γ (−).
    pub gamma: f64,
    /// Heat input (J), or the target peak pressure (Pa).
    pub target: WiebeTarget,
}

/// What fixes the amount of heat released.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WiebeTarget {
    /// Total heat released Q_in (J).
    HeatInputJ(f64),
    /// Peak cylinder pressure (Pa); the heat input is found to match it.
    PeakPa(f64),
}

/// A chamber-pressure trace.
#[derive(Debug, Clone, PartialEq)]
pub enum CylinderPressure {
    /// Motored polytropic trace.
    Motored {
        cylinder: Cylinder,
        intake_pa: f64,
        exhaust_pa: f64,
        exponent: f64,
    },
    /// Tabulated trace over the 720° cycle (crank angle in degrees, Pa).
    Table {
        crank_deg: Vec<f64>,
        pressure_pa: Vec<f64>,
    },
}

impl CylinderPressure {
    /// Chamber pressure (Pa) at crank angle `phi_deg` (any angle; periodic
    /// over 720°).
    pub fn at(&self, phi_deg: f64) -> f64 {
        match self {
            Self::Motored {
                cylinder,
                intake_pa,
                exhaust_pa,
                exponent,
            } => {
                let phi = (phi_deg + 360.0).rem_euclid(720.0) - 360.0;
                if phi < -180.0 {
                    *intake_pa
                } else if phi <= 180.0 {
                    let v_bdc = cylinder.volume_m3(std::f64::consts::PI);
                    let v = cylinder.volume_m3(phi.to_radians());
                    intake_pa * (v_bdc / v).powf(*exponent)
                } else {
                    *exhaust_pa
                }
            }
            Self::Table {
                crank_deg,
                pressure_pa,
            } => linear_periodic(crank_deg, pressure_pa, 720.0, phi_deg),
        }
    }

    /// Largest pressure of the trace (Pa) and where (deg), sampled at 0.1°.
    pub fn peak(&self) -> (f64, f64) {
        let mut best = (f64::NEG_INFINITY, 0.0);
        for i in 0..7200 {
            let phi = -360.0 + 0.1 * i as f64;
            let p = self.at(phi);
            if p > best.0 {
                best = (p, phi);
            }
        }
        best
    }

    /// Synthesises a fired trace with a Wiebe heat release (see module doc).
    pub fn wiebe(cylinder: Cylinder, intake_pa: f64, exhaust_pa: f64, w: &Wiebe) -> Self {
        let q_in = match w.target {
            WiebeTarget::HeatInputJ(q) => q,
            WiebeTarget::PeakPa(peak) => wiebe_heat_for_peak(&cylinder, intake_pa, w, peak),
        };
        let (deg, p) = wiebe_closed_cycle(&cylinder, intake_pa, w, q_in);
        let mut crank_deg = Vec::with_capacity(deg.len() + 4);
        let mut pressure_pa = Vec::with_capacity(deg.len() + 4);
        crank_deg.push(-360.0);
        pressure_pa.push(intake_pa);
        crank_deg.extend_from_slice(&deg);
        pressure_pa.extend_from_slice(&p);
        // Blow-down to the exhaust pressure over 10° after EVO at 180°.
        crank_deg.push(190.0);
        pressure_pa.push(exhaust_pa);
        crank_deg.push(359.9);
        pressure_pa.push(exhaust_pa);
        // Replace the value at exactly −180 (start of the closed cycle)
        // continuity: the table is strictly increasing by construction.
        Self::Table {
            crank_deg,
            pressure_pa,
        }
    }
}

const WIEBE_STEP_DEG: f64 = 0.05;

fn wiebe_rate(cyl: &Cylinder, w: &Wiebe, q_in: f64, phi_deg: f64, p: f64) -> f64 {
    // dP/dφ per degree.
    let v = cyl.volume_m3(phi_deg.to_radians());
    let h = 1e-4;
    let dv = (cyl.volume_m3((phi_deg + h).to_radians())
        - cyl.volume_m3((phi_deg - h).to_radians()))
        / (2.0 * h);
    let dq = if phi_deg > w.start_deg && phi_deg < w.start_deg + w.duration_deg {
        let y = (phi_deg - w.start_deg) / w.duration_deg;
        let m1 = w.shape + 1.0;
        q_in * w.efficiency * m1 / w.duration_deg
            * y.powf(w.shape)
            * (-w.efficiency * y.powf(m1)).exp()
    } else {
        0.0
    };
    (w.gamma - 1.0) / v * dq - w.gamma * p / v * dv
}

fn wiebe_closed_cycle(
    cyl: &Cylinder,
    intake_pa: f64,
    w: &Wiebe,
    q_in: f64,
) -> (Vec<f64>, Vec<f64>) {
    let n = (360.0 / WIEBE_STEP_DEG).round() as usize;
    let mut deg = Vec::with_capacity(n + 1);
    let mut pr = Vec::with_capacity(n + 1);
    let mut p = intake_pa;
    let mut phi = -180.0;
    deg.push(phi);
    pr.push(p);
    let hs = WIEBE_STEP_DEG;
    for _ in 0..n {
        let k1 = wiebe_rate(cyl, w, q_in, phi, p);
        let k2 = wiebe_rate(cyl, w, q_in, phi + 0.5 * hs, p + 0.5 * hs * k1);
        let k3 = wiebe_rate(cyl, w, q_in, phi + 0.5 * hs, p + 0.5 * hs * k2);
        let k4 = wiebe_rate(cyl, w, q_in, phi + hs, p + hs * k3);
        p += hs / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        phi += hs;
        deg.push(phi);
        pr.push(p);
    }
    (deg, pr)
}

fn wiebe_peak(cyl: &Cylinder, intake_pa: f64, w: &Wiebe, q_in: f64) -> f64 {
    let (_, p) = wiebe_closed_cycle(cyl, intake_pa, w, q_in);
    p.into_iter().fold(f64::NEG_INFINITY, f64::max)
}

fn wiebe_heat_for_peak(cyl: &Cylinder, intake_pa: f64, w: &Wiebe, peak_pa: f64) -> f64 {
    // Peak pressure grows monotonically (and nearly linearly) with Q_in:
    // secant iteration from two guesses.
    let mut q0 = 0.0;
    let mut f0 = wiebe_peak(cyl, intake_pa, w, q0) - peak_pa;
    let mut q1 = 1000.0;
    let mut f1 = wiebe_peak(cyl, intake_pa, w, q1) - peak_pa;
    for _ in 0..40 {
        if (f1 - f0).abs() < 1e-12 {
            break;
        }
        let q2 = (q1 - f1 * (q1 - q0) / (f1 - f0)).max(0.0);
        q0 = q1;
        f0 = f1;
        q1 = q2;
        f1 = wiebe_peak(cyl, intake_pa, w, q1) - peak_pa;
        if f1.abs() < 1e-6 * peak_pa {
            break;
        }
    }
    q1
}
