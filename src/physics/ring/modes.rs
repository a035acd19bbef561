//! Natural modes of the ring: K φ = ω² M φ, mass-normalised (φᵀMφ = 1),
//! rigid-body modes identified, and a wave-number / family classifier.

use faer::{Mat, MatRef, Side};

use super::assembly::{RigidMotion, RingModel};
use super::error::RingError;

/// Whether a mode is one of the three rigid-body motions (ω = 0 exactly) or
/// an elastic mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    /// Rigid-body motion (no strain energy), frequency reported as 0 Hz.
    Rigid(RigidMotion),
    /// Elastic (flexible) mode.
    Flexible,
}

/// Physical family of a mode, from its strain-energy split.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeFamily {
    /// Rigid-body motion.
    RigidBody,
    /// Bending (inextensional) mode: membrane energy E2A2ε² below half of
    /// the strain energy (in practice < 1 % for the ringlab ring).
    Bending,
    /// Extensional mode (breathing n = 0, or membrane-dominated n ≥ 1).
    Extensional,
}

/// Shape classification of one mode (meaningful for [`super::Closure::Complete`];
/// for the gapped ring cos nθ and sin nθ are only nearly orthogonal and the
/// wave number is indicative).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeShapeClass {
    /// Dominant circumferential wave number n (u, w projected onto cos nθ,
    /// sin nθ with the tributary weights; 0 ≤ n ≤ n_stations/2).
    pub wave_number: usize,
    /// Bending, extensional or rigid.
    pub family: ModeFamily,
    /// Fraction of Σℓ(u² + w²) at the stations carried by harmonic n (–, ≤ 1).
    pub wave_purity: f64,
    /// φᵀK_membraneφ / φᵀKφ (–); 0 for rigid modes.
    pub membrane_energy_fraction: f64,
}

/// Natural modes of a [`RingModel`], ascending in frequency, the three
/// rigid-body modes first (indices 0, 1, 2: TranslationX, TranslationY,
/// Rotation). Shapes are mass-normalised: Φᵀ M Φ = I, Φᵀ K Φ = diag(ω²),
/// so a modal coordinate q has units kg^½·m.
#[derive(Debug, Clone)]
pub struct ModeSet {
    omega_rad_s: Vec<f64>,
    kinds: Vec<ModeKind>,
    shapes: Mat<f64>,
    membrane_fraction: Vec<f64>,
    stations_rad: Vec<f64>,
    tributary_m: Vec<f64>,
}

/// Number of rigid-body modes of the free in-plane ring (2 translations and
/// 1 rotation), for both closures.
pub const N_RIGID_MODES: usize = 3;

impl RingModel {
    /// All natural modes (n_dofs of them) of the free–free ring.
    ///
    /// Generalised symmetric problem K φ = ω² M φ, reduced with the Cholesky
    /// factor M = L Lᵀ to the standard A y = ω² y, A = L⁻¹ K L⁻ᵀ,
    /// φ = L⁻ᵀ y (faer self-adjoint eigen-solver); φᵀMφ = yᵀy = 1.
    /// The three lowest eigenvectors are checked to span the exact
    /// rigid-body space and replaced by the exact M-orthonormal rigid basis;
    /// the flexible modes are M-orthogonalised against it.
    pub fn modes(&self) -> Result<ModeSet, RingError> {
        self.lowest_modes(self.n_dofs() - super::modes::N_RIGID_MODES)
    }

    /// The 3 rigid-body modes plus the lowest `n_flexible` flexible modes
    /// (same solve as [`RingModel::modes`], fewer shapes stored).
    pub fn lowest_modes(&self, n_flexible: usize) -> Result<ModeSet, RingError> {
        let ndof = self.n_dofs();
        let available = ndof - N_RIGID_MODES;
        if n_flexible > available {
            return Err(RingError::TooManyModes {
                requested: n_flexible,
                available,
            });
        }
        let mass = self.mass_matrix();
        let llt = mass.llt(Side::Lower).map_err(|_| RingError::Numerical {
            what: "Cholesky factorisation of the mass matrix",
        })?;
        let l = llt.L();
        let mut x = self.stiffness_matrix().to_owned();
        l.solve_lower_triangular_in_place(x.as_mut());
        let mut a = x.transpose().to_owned();
        l.solve_lower_triangular_in_place(a.as_mut());
        for i in 0..ndof {
            for j in 0..i {
                let m = 0.5 * (a[(i, j)] + a[(j, i)]);
                a[(i, j)] = m;
                a[(j, i)] = m;
            }
        }
        let (lambda, u) = symmetric_eigen(a.as_ref())?;
        let n_modes = N_RIGID_MODES + n_flexible;
        let mut phi = u.subcols(0, n_modes).to_owned();
        l.transpose().solve_upper_triangular_in_place(phi.as_mut());

        // The three lowest eigenvectors must lie in the exact rigid space:
        // Σ_k ‖Rᵀ M φ_k‖² = 3 for k < 3 (each φ_k is M-normalised).
        let rigid = self.rigid_body_basis();
        let m_rigid = mass * rigid; // ndof × 3
        let rigid_content = |phi: MatRef<'_, f64>, k: usize| -> f64 {
            (0..N_RIGID_MODES)
                .map(|r| {
                    let d: f64 = (0..ndof).map(|i| m_rigid[(i, r)] * phi[(i, k)]).sum();
                    d * d
                })
                .sum()
        };
        let content: f64 = (0..N_RIGID_MODES.min(n_modes))
            .map(|k| rigid_content(phi.as_ref(), k))
            .sum();
        if (content - N_RIGID_MODES as f64).abs() > 1e-6 {
            return Err(RingError::Numerical {
                what: "rigid-body modes not separated from the flexible modes",
            });
        }
        for r in 0..N_RIGID_MODES {
            for i in 0..ndof {
                phi[(i, r)] = rigid[(i, r)];
            }
        }
        for k in N_RIGID_MODES..n_modes {
            for r in 0..N_RIGID_MODES {
                let d: f64 = (0..ndof).map(|i| m_rigid[(i, r)] * phi[(i, k)]).sum();
                for i in 0..ndof {
                    phi[(i, k)] -= d * rigid[(i, r)];
                }
            }
        }

        let mut omega_rad_s = vec![0.0; n_modes];
        let mut kinds = vec![ModeKind::Flexible; n_modes];
        kinds[0] = ModeKind::Rigid(RigidMotion::TranslationX);
        kinds[1] = ModeKind::Rigid(RigidMotion::TranslationY);
        kinds[2] = ModeKind::Rigid(RigidMotion::Rotation);
        for (k, om) in omega_rad_s.iter_mut().enumerate().skip(N_RIGID_MODES) {
            *om = lambda[k].max(0.0).sqrt();
        }
        let km_phi = self.membrane_matrix() * &phi;
        let k_phi = self.stiffness_matrix() * &phi;
        let mut membrane_fraction = vec![0.0; n_modes];
        for (k, frac) in membrane_fraction.iter_mut().enumerate().skip(N_RIGID_MODES) {
            let em: f64 = (0..ndof).map(|i| phi[(i, k)] * km_phi[(i, k)]).sum();
            let et: f64 = (0..ndof).map(|i| phi[(i, k)] * k_phi[(i, k)]).sum();
            *frac = if et > 0.0 { em / et } else { 0.0 };
        }
        Ok(ModeSet {
            omega_rad_s,
            kinds,
            shapes: phi,
            membrane_fraction,
            stations_rad: self.stations().to_vec(),
            tributary_m: self.tributary_lengths_m().to_vec(),
        })
    }
}

/// Eigen-decomposition A = U diag(λ) Uᵀ of a symmetric matrix (lower
/// triangle read), eigenvalues ascending.
///
/// faer's default for n ≥ 128 is tridiagonal divide-and-conquer, which on
/// these matrices (eigenvalues spread over 1e7 ... 1e14 rad²/s²) returned
/// the low eigenvalues with absolute errors ~1e-6·‖A‖ (a spurious
/// −8e7 rad²/s² eigenvalue for the 72-element complete ring). The
/// tridiagonal implicit QR algorithm (recursion threshold = ∞) is backward
/// stable, errors ~ε‖A‖, i.e. < 1e-9 relative on the first flexible mode.
fn symmetric_eigen(a: MatRef<'_, f64>) -> Result<(Vec<f64>, Mat<f64>), RingError> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{self, ComputeEigenvectors, SelfAdjointEvdParams};
    let n = a.nrows();
    let mut params = <SelfAdjointEvdParams as faer::Auto<f64>>::auto();
    params.recursion_threshold = usize::MAX;
    let par = faer::Par::Seq;
    let mut u = Mat::<f64>::zeros(n, n);
    let mut s = faer::diag::Diag::<f64>::zeros(n);
    let mut buf = MemBuffer::new(evd::self_adjoint_evd_scratch::<f64>(
        n,
        ComputeEigenvectors::Yes,
        par,
        params.into(),
    ));
    evd::self_adjoint_evd(
        a,
        s.as_mut(),
        Some(u.as_mut()),
        par,
        MemStack::new(&mut buf),
        params.into(),
    )
    .map_err(|_| RingError::Numerical {
        what: "self-adjoint eigen-solve did not converge",
    })?;
    let col = s.column_vector();
    Ok(((0..n).map(|i| col[i]).collect(), u))
}

impl ModeSet {
    /// Number of modes held (rigid included).
    pub fn len(&self) -> usize {
        self.omega_rad_s.len()
    }

    /// True when no mode is held (never, for a set built by [`RingModel::modes`]).
    pub fn is_empty(&self) -> bool {
        self.omega_rad_s.is_empty()
    }

    /// Number of flexible modes held.
    pub fn n_flexible(&self) -> usize {
        self.len().saturating_sub(N_RIGID_MODES)
    }

    /// Number of DOFs of the model the shapes belong to.
    pub fn n_dofs(&self) -> usize {
        self.shapes.nrows()
    }

    /// Number of stations of the model the shapes belong to.
    pub fn n_stations(&self) -> usize {
        self.stations_rad.len()
    }

    /// Natural angular frequencies ω_i (rad/s), 0 for the rigid modes.
    pub fn angular_frequencies_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }

    /// Natural frequency f_i = ω_i / 2π (Hz) of mode i.
    pub fn frequency_hz(&self, i: usize) -> Option<f64> {
        self.omega_rad_s
            .get(i)
            .map(|w| w / (2.0 * std::f64::consts::PI))
    }

    /// All natural frequencies (Hz), rigid modes first (0 Hz).
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.omega_rad_s
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// Rigid or flexible.
    pub fn kind(&self, i: usize) -> Option<ModeKind> {
        self.kinds.get(i).copied()
    }

    /// Mass-normalised shapes, n_dofs × len (DOF layout of [`RingModel`]).
    pub fn shapes(&self) -> MatRef<'_, f64> {
        self.shapes.as_ref()
    }

    /// Radial shape u of mode i at the stations (m per unit modal
    /// coordinate, i.e. m/(kg^½·m) = kg^−½), outward positive.
    pub fn radial_shape(&self, i: usize) -> Option<Vec<f64>> {
        self.station_field(i, 0)
    }

    /// Tangential shape w of mode i at the stations (kg^−½), towards
    /// increasing θ.
    pub fn tangential_shape(&self, i: usize) -> Option<Vec<f64>> {
        self.station_field(i, 2)
    }

    fn station_field(&self, i: usize, offset: usize) -> Option<Vec<f64>> {
        if i >= self.len() {
            return None;
        }
        Some(
            (0..self.n_stations())
                .map(|j| self.shapes[(4 * j + offset, i)])
                .collect(),
        )
    }

    /// Classifies mode i: dominant wave number n (largest weighted
    /// projection of (u, w) at the stations onto cos nθ, sin nθ) and family
    /// (bending if its membrane energy is < ½ of its strain energy).
    pub fn classify(&self, i: usize) -> Option<ModeShapeClass> {
        let kind = self.kind(i)?;
        let u = self.radial_shape(i)?;
        let w = self.tangential_shape(i)?;
        let theta = &self.stations_rad;
        let ell = &self.tributary_m;
        let total_len: f64 = ell.iter().sum();
        let total: f64 = (0..theta.len())
            .map(|j| ell[j] * (u[j] * u[j] + w[j] * w[j]))
            .sum();
        let mut best = (0_usize, -1.0_f64);
        for n in 0..=theta.len() / 2 {
            let nf = n as f64;
            let (mut cu, mut su, mut cw, mut sw, mut cc, mut ss) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            for j in 0..theta.len() {
                let (s, c) = (nf * theta[j]).sin_cos();
                cu += ell[j] * u[j] * c;
                su += ell[j] * u[j] * s;
                cw += ell[j] * w[j] * c;
                sw += ell[j] * w[j] * s;
                cc += ell[j] * c * c;
                ss += ell[j] * s * s;
            }
            let floor = 1e-9 * total_len;
            let mut p = 0.0;
            if cc > floor {
                p += (cu * cu + cw * cw) / cc;
            }
            if ss > floor {
                p += (su * su + sw * sw) / ss;
            }
            if p > best.1 {
                best = (n, p);
            }
        }
        let membrane = self.membrane_fraction.get(i).copied().unwrap_or(0.0);
        let family = match kind {
            ModeKind::Rigid(_) => ModeFamily::RigidBody,
            ModeKind::Flexible if membrane < 0.5 => ModeFamily::Bending,
            ModeKind::Flexible => ModeFamily::Extensional,
        };
        Some(ModeShapeClass {
            wave_number: best.0,
            family,
            wave_purity: if total > 0.0 { best.1 / total } else { 0.0 },
            membrane_energy_fraction: membrane,
        })
    }

    pub(super) fn tributary_m(&self) -> &[f64] {
        &self.tributary_m
    }
}
