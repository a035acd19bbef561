//! The network's flow paths and the ring's seat in its groove (docs/model.md §8,
//! seed Fig. 1b).
//!
//! ```text
//! k  path (GasPath)   positive direction   law
//! 0  TopLand          chamber → V1         laminar channel, eq. 17, T = T1
//! 1  UpperFlank       V1 → V2              laminar channel, eq. 17, T = T2
//! 2  LowerFlank       V2 → V3              laminar channel, eq. 17, T = T2
//! 3  TopRingGap       V1 → V3              orifice, eqs. 19–21, T_U upstream node
//! 4  SecondRingGap    V3 → crankcase       orifice, T_U = T3 or T_cc
//! 5  RingFace         V1 → V3              past the ring face where the film
//!                                          does not seal: laminar in series
//!                                          with an orifice ([`face_leak`](mod@super::face_leak))
//! ```

/// Number of flow paths in the network.
pub const PATH_COUNT: usize = 6;

/// Which groove flank the top ring rests on during a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RingSeat {
    /// Ring pressed against the upper groove flank (lifted, e.g. by inertia
    /// near TDC of exhaust/intake): the upper flank V1 → V2 is sealed to the
    /// residual height, the lower flank V2 → V3 is open to the side clearance.
    Upper,
    /// Ring resting on the lower groove flank (pushed down by gas pressure,
    /// the usual state in compression and power): the lower flank V2 → V3 is
    /// sealed to the residual height, the upper flank V1 → V2 is open to the
    /// side clearance.
    Lower,
}

/// The six flow paths, in the order of every `[f64; PATH_COUNT]` array of
/// this module. Positive flow runs from the first-named end to the second.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GasPath {
    /// Chamber → V1 through the top land clearance (laminar, seed eq. 17).
    TopLand,
    /// V1 → V2 over the ring's upper flank (laminar, seed eq. 17).
    UpperFlank,
    /// V2 → V3 under the ring's lower flank (laminar, seed eq. 17).
    LowerFlank,
    /// V1 → V3 through the top ring end gap (orifice, seed eqs. 19–21).
    TopRingGap,
    /// V3 → crankcase through the second ring gap (orifice, seed eqs. 19–21).
    SecondRingGap,
    /// V1 → V3 between the ring face and the liner, round the part of the
    /// circumference where the oil film does not seal
    /// ([`face_leak`](mod@super::face_leak)); zero where it seals everywhere.
    RingFace,
}

impl GasPath {
    /// All paths in array order.
    pub const ALL: [GasPath; PATH_COUNT] = [
        GasPath::TopLand,
        GasPath::UpperFlank,
        GasPath::LowerFlank,
        GasPath::TopRingGap,
        GasPath::SecondRingGap,
        GasPath::RingFace,
    ];

    /// Index of this path in the `[f64; PATH_COUNT]` arrays.
    pub fn index(self) -> usize {
        match self {
            GasPath::TopLand => 0,
            GasPath::UpperFlank => 1,
            GasPath::LowerFlank => 2,
            GasPath::TopRingGap => 3,
            GasPath::SecondRingGap => 4,
            GasPath::RingFace => 5,
        }
    }

    /// Short label with its positive direction, e.g. "chamber→V1".
    pub fn label(self) -> &'static str {
        match self {
            GasPath::TopLand => "chamber→V1",
            GasPath::UpperFlank => "V1→V2",
            GasPath::LowerFlank => "V2→V3",
            GasPath::TopRingGap => "V1→V3",
            GasPath::SecondRingGap => "V3→crankcase",
            GasPath::RingFace => "V1→V3 (face)",
        }
    }

    /// The path's ends as node indices (`None` = reservoir: chamber at the
    /// start of `TopLand`, crankcase at the end of `SecondRingGap`).
    pub(super) fn ends(self) -> (Option<usize>, Option<usize>) {
        match self {
            GasPath::TopLand => (None, Some(0)),
            GasPath::UpperFlank => (Some(0), Some(1)),
            GasPath::LowerFlank => (Some(1), Some(2)),
            GasPath::TopRingGap => (Some(0), Some(2)),
            GasPath::SecondRingGap => (Some(2), None),
            GasPath::RingFace => (Some(0), Some(2)),
        }
    }
}
