//! In-plane elastodynamics of the compression ring (docs/model.md §9; seed
//! paper eqs. 24–25, Lang's curved beam): finite-element model, modes,
//! modal-superposition dynamics for the coupled cycle solver, a static
//! solve, and the static contact of the installed ring with a distorted
//! bore.
//!
//! # Conventions (SI throughout)
//!
//! θ (rad) runs along the ring, θ = 0 at the middle of the end gap; the arc
//! is θ ∈ [θ_g/2, 2π − θ_g/2]. u(θ, t) is the radial displacement of the
//! centroid line, **outward (towards the liner) positive**; w(θ, t) the
//! tangential displacement, positive towards increasing θ. Loads f_R are per
//! unit length of the centroid line R2 dθ (N/m), outward positive. (The
//! seed prints eqs. 24–25 with u inward; substituting u → −u gives the same
//! energy, so every frequency and every |deflection| is the same.)
//!
//! # Model: Lang's thin curved beam, from its energy
//!
//! For a thin ring of centroid radius R2, with rotary inertia and shear
//! deformation neglected (seed §2.3 assumptions), the centroid strain and the
//! change of curvature are (' = ∂/∂θ)
//!
//!   ε = (w' + u)/R2,   ψ = (w − u')/R2 (section rotation),
//!   κ = ψ'/R2 = (w' − u'')/R2²,
//!
//! and the energies are
//!
//!   U = ½ ∫ (E2 A2 ε² + E2 I2 κ²) R2 dθ,   T = ½ ∫ ρ2 A2 (u̇² + ẇ²) R2 dθ,
//!   δW = ∫ (f_R δu + f_p δw) R2 dθ.
//!
//! Hamilton's principle gives, after integrating by parts,
//!
//!   ρ2A2 ü = −(E2A2/R2²)(w' + u) + (E2I2/R2⁴)(w''' − u'''') + f_R,
//!   ρ2A2 ẅ =  (E2A2/R2²)(w'' + u') + (E2I2/R2⁴)(w'' − u''') + f_p,
//!
//! and with u = −u_seed these are exactly seed eqs. 24 and 25. The natural
//! boundary conditions at the free ends are N = E2A2 ε = 0, M = E2I2 κ = 0
//! and zero transverse shear: free–free needs no constraint in the weak form.
//! Uniform expansion gives κ = 0 (thin ring: hoop stress only), and the rigid
//! motions (u, w) = (cos θ, −sin θ), (sin θ, cos θ), (0, R2) give ε = κ = 0.
//!
//! # Discretisation: C¹ curved-beam finite elements (not finite differences)
//!
//! Equal elements of angle h; per node the DOFs (u, u', w, w'); on each
//! element both u and w are Hermite-interpolated in the space
//! span{1, s, 1 − cos s, s − sin s} (s = local angle). Why:
//!
//! * it is the cubic-Hermite element (same C¹ continuity and convergence
//!   rate, κ needs u'' so u must be C¹), but it contains cos θ and sin θ
//!   exactly, so the three rigid-body modes have exactly zero strain energy
//!   (a polynomial cubic element gives them spurious small stiffness, which
//!   would leave the free–free K non-singular and the rigid frequencies
//!   merely "small");
//! * interpolating w with the same order as u (w' ∈ the space's derivative
//!   set) keeps membrane locking negligible: with 5° elements the element
//!   length (4 mm) is comparable to d, and the bending frequencies converge
//!   to the exact Lang values (tests: Hoppe, convergence);
//! * the free ends, the closed ring (last node joined to the first), point
//!   and distributed loads, and a consistent mass all come for free, with
//!   no ghost points (the seed's central differences need fictitious nodes
//!   to impose the free-end conditions on a 4th-order system).
//!
//! Mass and stiffness are integrated with 6-point Gauss quadrature (exact for
//! these integrands to round-off). M is the consistent mass of u and w
//! (rotary inertia neglected). Dense matrices: 72 elements give 292 DOFs.
//!
//! # Sources
//!
//! Lang's curved-beam equations as printed in the seed (its ref. \[50\]) for
//! eqs. 24–25; Hoppe (1871), as in Love's *Mathematical Theory of
//! Elasticity*, for the ring frequencies; Newmark (1959) and Hughes, *The
//! Finite Element Method*, for the average-acceleration rule; inertia relief as in NASTRAN
//! (`INREL`) for the free–free static solve.
//!
//! # What is here
//!
//! * [`RingGeometry`], [`Closure`]: input, derived A2, I2, m'.
//! * [`RingModel`]: mesh, stations, M, K, rigid basis, [`RingModel::modes`],
//!   [`RingModel::static_solve`].
//! * [`ModeSet`]: frequencies (Hz), mass-normalised shapes, rigid modes
//!   flagged, [`ModeSet::classify`] (wave number, bending/extensional).
//! * [`ModalRing`]: rigid + lowest flexible modes, Newmark average
//!   acceleration with a station foundation (film stiffness/damping),
//!   allocation-free [`ModalRing::step_into`].
//! * [`RingModel::conform`]: the installed ring pressed into a distorted
//!   bore, no film (contact load, gaps, [`Conformity`]).

mod assembly;
mod conform;
mod element;
mod error;
mod geometry;
mod modal_dynamics;
mod modes;
mod static_solve;

pub use assembly::RigidMotion;
pub use assembly::RingModel;
pub use assembly::DEFAULT_ELEMENTS;
pub use assembly::MAX_ELEMENTS;
pub use assembly::MIN_ELEMENTS;
pub use conform::ConformSolver;
pub use conform::Conformity;
pub use conform::RingFloat;
pub use error::RingError;
pub use geometry::Closure;
pub use geometry::RingGeometry;
pub use modal_dynamics::ModalRing;
pub use modal_dynamics::ModalState;
pub use modal_dynamics::ModalWorkspace;
pub use modes::ModeFamily;
pub use modes::ModeKind;
pub use modes::ModeSet;
pub use modes::ModeShapeClass;
pub use modes::N_RIGID_MODES;
pub use static_solve::StaticSolution;
