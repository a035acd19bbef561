//! Validated model parameters, SI throughout. Built from a preset (see
//! `crate::preset`), read by the cycle stepper.

use crate::physics::asperity::{AsperityModel, GtFunctions};
use crate::physics::bore::{elastic_pressure_change_pa, BoreDistortion};
use crate::physics::conjunction::FrictionLaw;
use crate::physics::cylinder_pressure::{Cylinder, CylinderPressure};
use crate::physics::face_profile::FaceProfile;
use crate::physics::kinematics::Kinematics;
use crate::physics::liner_temperature::LinerTemperature;
use crate::physics::lubricant::Lubricant;

/// Which of the seed's three models runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ModelKind {
    /// (i) rigid ring, chamber pressure behind it.
    #[default]
    Rigid,
    /// (ii) flexible ring, chamber pressure behind it.
    Flexible,
    /// (iii) flexible ring with the gas blow-by network.
    Blowby,
}

impl ModelKind {
    /// The preset spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Rigid => "rigid",
            Self::Flexible => "flexible",
            Self::Blowby => "blowby",
        }
    }

    /// Parses the preset spelling.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "rigid" => Some(Self::Rigid),
            "flexible" => Some(Self::Flexible),
            "blowby" => Some(Self::Blowby),
            _ => None,
        }
    }
}

/// Engine geometry and speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineParams {
    /// Bore B (m).
    pub bore_m: f64,
    /// Stroke (m).
    pub stroke_m: f64,
    /// Connecting-rod length (m).
    pub conrod_m: f64,
    /// Crank speed (rpm).
    pub speed_rpm: f64,
    /// Compression ratio (−).
    pub compression_ratio: f64,
}

impl EngineParams {
    /// Slider–crank kinematics.
    pub fn kinematics(&self) -> Kinematics {
        Kinematics::new(self.stroke_m, self.conrod_m, self.speed_rpm)
    }

    /// Cylinder geometry.
    pub fn cylinder(&self) -> Cylinder {
        Cylinder {
            bore_m: self.bore_m,
            compression_ratio: self.compression_ratio,
            kinematics: self.kinematics(),
        }
    }
}

/// The compression ring.
#[derive(Debug, Clone, PartialEq)]
pub struct RingParams {
    /// Face width b (axial height) (m).
    pub face_width_m: f64,
    /// Radial thickness d (m).
    pub radial_thickness_m: f64,
    /// Free end gap (m).
    pub free_gap_m: f64,
    /// Closed (installed) end gap (m).
    pub closed_gap_m: f64,
    /// Face profile h_s(x).
    pub profile: FaceProfile,
    /// Young's modulus E2 (Pa).
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio ν2 (−).
    pub poisson: f64,
    /// Density ρ2 (kg/m³).
    pub density_kg_m3: f64,
    /// Elastic (tension) pressure p_e (Pa): from the gaps, or set directly.
    /// With a pressure distribution this is its circumferential mean p̄_e.
    pub elastic_pressure_pa: f64,
    /// Installed contact-pressure distribution of a ring whose free shape
    /// is not the uniform-pressure one: Fourier terms (order n, relative
    /// amplitude a_n) of p_e(θ) = p̄_e (1 + Σ a_n cos n θ), θ from the gap.
    /// Empty: uniform pressure. Only the flexible ring resolves it; the
    /// rigid ring (one station) carries the mean.
    pub pressure_fourier: Vec<(u32, f64)>,
    /// Modal damping ratio of the flexible modes (−).
    pub modal_damping_ratio: f64,
}

impl RingParams {
    /// Centroid radius R2 = B/2 − d/2 (m).
    pub fn centroid_radius_m(&self, bore_m: f64) -> f64 {
        0.5 * bore_m - 0.5 * self.radial_thickness_m
    }

    /// Relative departure of the installed contact pressure from its mean,
    /// Σ a_n cos n θ (−), at ring angle θ (rad) from the gap.
    pub fn pressure_shape(&self, theta_rad: f64) -> f64 {
        self.pressure_fourier
            .iter()
            .map(|&(n, a)| a * (n as f64 * theta_rad).cos())
            .sum()
    }

    /// Mass per unit circumferential length m' = ρ2 b d (kg/m).
    pub fn mass_per_length_kg_m(&self) -> f64 {
        self.density_kg_m3 * self.face_width_m * self.radial_thickness_m
    }
}

/// The oil film on the liner along the stroke (docs/model.md §12.5).
#[derive(Debug, Clone, PartialEq)]
pub struct SupplyProfile {
    /// Distance from the ring's TDC position (m), strictly increasing.
    pub z_m: Vec<f64>,
    /// Oil film there (m), ≥ 0.
    pub h_m: Vec<f64>,
}

impl SupplyProfile {
    /// The film at `z_m`, linear between the points and constant beyond
    /// the ends.
    pub fn at(&self, z_m: f64) -> f64 {
        crate::physics::interp::linear_clamped(&self.z_m, &self.h_m, z_m)
    }
}

/// Oil transport along the liner (docs/model.md §12.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OilTransport {
    /// Film the liner starts with (m).
    pub initial_m: f64,
    /// Film the oil control ring leaves wherever it passes (m).
    pub control_m: f64,
    /// Distance of the oil control ring below the top ring (m).
    pub control_offset_m: f64,
}

/// Cavitation treatment of the film.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CavitationModel {
    /// Swift–Stieber (Reynolds) exit condition, as a complementarity problem.
    #[default]
    SwiftStieber,
    /// Elrod–Adams / JFO: film fraction and pressure as a complementarity,
    /// mass conserved through rupture and reformation (docs/model.md §12.5).
    MassConserving,
}

/// Numerical controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumericsParams {
    /// Crank-angle step (deg); 720 must be an integer multiple of it.
    pub crank_step_deg: f64,
    /// Nodes across the face.
    pub nodes_x: usize,
    /// Circumferential stations (flexible ring).
    pub nodes_theta: usize,
    /// Largest number of engine cycles.
    pub max_cycles: usize,
    /// Periodicity tolerance on h_m between cycles (relative).
    pub periodicity_tol: f64,
    /// Force-balance tolerance (relative to the applied load).
    pub balance_tol: f64,
}

/// Every input of the model, validated, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Engine geometry and speed.
    pub engine: EngineParams,
    /// Ring geometry and material.
    pub ring: RingParams,
    /// Liner Young's modulus E1 (Pa).
    pub liner_youngs_modulus_pa: f64,
    /// Liner Poisson's ratio ν1 (−).
    pub liner_poisson: f64,
    /// The bore's departure from a circle along the stroke (distortion
    /// orders ≥ 2, a measured map, radial thermal growth).
    pub bore: BoreDistortion,
    /// Lubricant rheology at its reference state.
    pub lubricant: Lubricant,
    /// Piezo-viscous, compressible film (false: isoviscous, incompressible).
    pub piezo_viscous: bool,
    /// Cavitation pressure (Pa, absolute).
    pub cavitation_pressure_pa: f64,
    /// Cavitation model.
    pub cavitation: CavitationModel,
    /// Oil film on the liner ahead of the ring (m), mass-conserving film;
    /// None: a fully flooded inlet.
    pub oil_supply_m: Option<f64>,
    /// Oil film on the liner along the stroke, in place of a uniform
    /// `oil_supply_m`; None: uniform (or flooded).
    pub oil_supply_profile: Option<SupplyProfile>,
    /// Oil transport along the liner; None: no transport.
    pub oil_transport: Option<OilTransport>,
    /// Liner temperature along the stroke.
    pub liner_temperature: LinerTemperature,
    /// Composite RMS roughness σ (m).
    pub sigma_m: f64,
    /// Roughness parameter ξκσ (−).
    pub xi_kappa_sigma: f64,
    /// Slope parameter σ/κ (−).
    pub sigma_over_kappa: f64,
    /// Greenwood–Tripp function choice.
    pub gt_functions: GtFunctions,
    /// Local elastic deflection δ of ring face and liner in the film
    /// (elastohydrodynamics); false: rigid surfaces.
    pub elastic_deflection: bool,
    /// Friction constants: boundary friction (τ0, ζ) and the film's shear
    /// law (Newtonian or Eyring).
    pub friction: FrictionLaw,
    /// Chamber pressure trace.
    pub chamber_pressure: CylinderPressure,
    /// Crankcase pressure (Pa).
    pub crankcase_pressure_pa: f64,
    /// Numerical controls.
    pub numerics: NumericsParams,
    /// Which model runs.
    pub model: ModelKind,
    /// Crevice network geometry (model iii).
    pub gas: crate::physics::gas::GasGeometry,
}

impl Params {
    /// The Greenwood–Tripp model of the surfaces.
    pub fn asperity_model(&self) -> AsperityModel {
        AsperityModel {
            sigma_m: self.sigma_m,
            xi_kappa_sigma: self.xi_kappa_sigma,
            sigma_over_kappa: self.sigma_over_kappa,
            composite_modulus_pa: AsperityModel::composite_modulus(
                self.liner_youngs_modulus_pa,
                self.liner_poisson,
                self.ring.youngs_modulus_pa,
                self.ring.poisson,
            ),
            functions: self.gt_functions,
        }
    }

    /// The composite modulus E' the film's surfaces deflect with (Pa), or
    /// None for rigid surfaces.
    pub fn film_elastic_modulus_pa(&self) -> Option<f64> {
        self.elastic_deflection
            .then(|| self.asperity_model().composite_modulus_pa)
    }

    /// Bore circumference πB (m): whole-ring values are per-length values × this.
    pub fn circumference_m(&self) -> f64 {
        std::f64::consts::PI * self.engine.bore_m
    }

    /// Bore radius deviation e(θ, z) (m, outward) at ring angle θ (rad)
    /// with the ring at its TDC position (z = 0).
    pub fn bore_deviation_m(&self, theta_rad: f64) -> f64 {
        self.bore.deviation_m(theta_rad, 0.0)
    }

    /// Bore radius deviation e(θ, z) (m, outward) at ring angle θ (rad) and
    /// axial position z (m below the ring's TDC position).
    pub fn bore_deviation_at_m(&self, theta_rad: f64, z_m: f64) -> f64 {
        self.bore.deviation_m(theta_rad, z_m)
    }

    /// Whether the bore is out of round anywhere along the stroke.
    pub fn bore_out_of_round(&self) -> bool {
        !self.bore.is_round()
    }

    /// The ring's mean elastic pressure p̄_e (Pa) with the ring at axial
    /// position z (m): the installed value less the fall caused by the
    /// bore's radial thermal growth there (`physics::bore`, order 0).
    pub fn elastic_pressure_at_pa(&self, z_m: f64) -> f64 {
        let g0 = self.bore.growth_at_m(z_m);
        if g0 == 0.0 {
            return self.ring.elastic_pressure_pa;
        }
        let r2 = self.ring.centroid_radius_m(self.engine.bore_m);
        let i2 = self.ring.face_width_m * self.ring.radial_thickness_m.powi(3) / 12.0;
        self.ring.elastic_pressure_pa
            + elastic_pressure_change_pa(
                self.ring.youngs_modulus_pa,
                i2,
                self.ring.face_width_m,
                r2,
                g0,
            )
    }

    /// Crank steps per 720° cycle.
    pub fn steps_per_cycle(&self) -> usize {
        (720.0 / self.numerics.crank_step_deg).round() as usize
    }
}
