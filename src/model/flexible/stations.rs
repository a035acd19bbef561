//! The station films of one coupling iteration: which stations share a
//! solve, the solves (in parallel), and the small helpers of the coupling.

use crate::physics::conjunction::{Conjunction, StationLoads, StationState};

/// The smallest film's offset from the mean clearance h: min over the
/// stations of g_j − (u_j − ū) (m), so that c_min = h + offset.
pub(super) fn offset_of(bore_gap: &[f64], u: &[f64], ubar: f64) -> f64 {
    bore_gap
        .iter()
        .zip(u)
        .map(|(g, v)| g - (v - ubar))
        .fold(f64::INFINITY, f64::min)
}

/// The film's restoring stiffness k = −∂(w_h + w_a)/∂c (N/m²) as the
/// ring's Newmark foundation: never negative or zero-crossing (a film whose
/// load falls as it closes — cavitation flipping, a lagged rheology — must
/// not destabilise the ring's matrix; the coupling iteration, not the
/// foundation, carries that load), never above `cap`, and 0 if not finite.
pub(super) fn foundation_stiffness(k: f64, cap: f64) -> f64 {
    if k.is_finite() {
        k.clamp(0.0, cap)
    } else if k > 0.0 {
        cap
    } else {
        0.0
    }
}

/// Σ v_j ℓ_j / total: the mean over the arc of station values with
/// tributary lengths ℓ.
pub(super) fn weighted_mean(v: &[f64], trib: &[f64], total: f64) -> f64 {
    v.iter().zip(trib).map(|(a, l)| a * l).sum::<f64>() / total
}

/// Relative clearance difference (and squeeze difference, relative to
/// clearance/Δt) below which two stations share one film solve. A film's
/// load varies at most as c⁻³ (squeeze), so a shared solve changes a
/// station's load by < 3e−9 relative: four decades under the coupling
/// tolerance and three under the balance tolerance. It makes a uniform ring
/// (round bore, uniform pressure: every station alike to round-off) cost
/// one film solve per iteration, and a ring symmetric about its gap half.
pub const SAME_STATE_TOL: f64 = 1e-9;

/// For each station, the first station with the same state (itself if
/// none): `rep[j] ≤ j`, `rep[rep[j]] == rep[j]`. Only clearance and
/// squeeze can differ: the other fields of a state are the step's, common
/// to all stations.
pub(super) fn group_same_states(states: &[StationState], dt_s: f64, rep: &mut [usize]) {
    for j in 0..states.len() {
        let sj = &states[j];
        rep[j] = (0..j)
            .filter(|&k| rep[k] == k)
            .find(|&k| {
                let sk = &states[k];
                // |c|: with elastic surfaces the clearance (the rigid-body
                // approach) may be negative, and pass through zero, where a
                // purely relative tolerance would split stations that
                // differ by round-off: hence the 1 nm floor of the scale.
                let c = sk.clearance_m.abs() + 1e-9;
                (sj.clearance_m - sk.clearance_m).abs() <= SAME_STATE_TOL * c
                    && (sj.squeeze_m_s - sk.squeeze_m_s).abs() <= SAME_STATE_TOL * c / dt_s
            })
            .unwrap_or(j);
    }
}

/// Fewest distinct station solves worth spreading over threads.
#[cfg(not(target_arch = "wasm32"))]
const MIN_PARALLEL_SOLVES: usize = 4;

/// Solves the film at every station that is its own representative (in
/// parallel on native builds) and copies the loads to the others. Every
/// station is solved even after one fails, and the first failure in
/// station order is returned, so that the stations' warm starts, and with
/// them the coupling's next iterates, do not depend on the thread count
/// or timing.
/// `cost_s` holds each station's last solve time (s): the parallel solves
/// split the stations into one contiguous block per thread of about equal
/// cost. (Equal numbers of stations would not do: a ring symmetric about
/// the gap has all its representatives in the first half, so one thread
/// did all the solves and two threads ran slower than one.)
#[cfg_attr(target_arch = "wasm32", allow(unused_variables))]
pub(super) fn solve_stations(
    stations: &mut [Conjunction],
    states: &[StationState],
    rep: &[usize],
    out: &mut [StationLoads],
    cost_s: &mut [f64],
) -> Result<(), crate::physics::reynolds::FilmError> {
    // Threads pay only with several solves to share, and only in blocks:
    // one rayon task per ~5 µs warm solve cost 3× the serial time here
    // (the hand-off per iteration outweighs the solves).
    #[cfg(not(target_arch = "wasm32"))]
    if rep.iter().enumerate().filter(|(j, r)| j == *r).count() >= MIN_PARALLEL_SOLVES {
        use rayon::prelude::*;
        let bounds = balanced_blocks(cost_s, rep, rayon::current_num_threads());
        // The blocks as disjoint slices (explicit: rayon's `with_min_len`
        // refused to split 37 stations into 19 + 18 and ran them on one
        // thread; finer blocks measured slower).
        let mut parts = Vec::with_capacity(bounds.len());
        let (mut s_rest, mut o_rest, mut c_rest) = (stations, &mut out[..], &mut cost_s[..]);
        for w in bounds.windows(2) {
            let len = w[1] - w[0];
            let (s, sr) = std::mem::take(&mut s_rest).split_at_mut(len);
            let (o, or) = std::mem::take(&mut o_rest).split_at_mut(len);
            let (c, cr) = std::mem::take(&mut c_rest).split_at_mut(len);
            parts.push((w[0], s, o, c));
            (s_rest, o_rest, c_rest) = (sr, or, cr);
        }
        // Every block solves all its stations, whatever another block met:
        // a failure that stopped the others part-way would leave a set of
        // updated warm starts that depends on the threads' timing (and the
        // next iterates with it). The first failure in station order is
        // reported.
        let first_failure = parts
            .into_par_iter()
            .map(|(first, s, o, c)| {
                let mut failure = None;
                for i in 0..s.len() {
                    let j = first + i;
                    if rep[j] == j {
                        let t0 = std::time::Instant::now();
                        match s[i].loads(&states[j]) {
                            Ok(l) => o[i] = l,
                            Err(e) => {
                                failure.get_or_insert(e);
                            }
                        }
                        c[i] = t0.elapsed().as_secs_f64();
                    }
                }
                failure
            })
            .collect::<Vec<_>>()
            .into_iter()
            .flatten()
            .next();
        return finish(first_failure, rep, out);
    }
    let mut first_failure = None;
    for (j, (c, o)) in stations.iter_mut().zip(out.iter_mut()).enumerate() {
        if rep[j] == j {
            match c.loads(&states[j]) {
                Ok(l) => *o = l,
                Err(e) => {
                    first_failure.get_or_insert(e);
                }
            }
        }
    }
    finish(first_failure, rep, out)
}

/// The stations' loads shared, or the first failure.
fn finish(
    first_failure: Option<crate::physics::reynolds::FilmError>,
    rep: &[usize],
    out: &mut [StationLoads],
) -> Result<(), crate::physics::reynolds::FilmError> {
    match first_failure {
        Some(e) => Err(e),
        None => {
            copy_shared(rep, out);
            Ok(())
        }
    }
}

/// Block boundaries 0 = b₀ < b₁ < … < b_k = n (k ≤ `blocks`) that split the
/// stations into contiguous blocks of about equal cost: each solved
/// station costs its last solve time (at least 1 ns, so that unknown
/// costs split evenly), a station sharing another's solve nothing.
#[cfg(not(target_arch = "wasm32"))]
fn balanced_blocks(cost_s: &[f64], rep: &[usize], blocks: usize) -> Vec<usize> {
    let n = cost_s.len();
    let own = |j: usize| {
        if rep[j] == j {
            cost_s[j].max(1e-9)
        } else {
            0.0
        }
    };
    let total: f64 = (0..n).map(own).sum();
    let blocks = blocks.clamp(1, n.max(1));
    let mut bounds = vec![0];
    let mut acc = 0.0;
    for j in 0..n {
        acc += own(j);
        let next = bounds.len() as f64 * total / blocks as f64;
        if acc >= next && bounds.len() < blocks && j + 1 < n {
            bounds.push(j + 1);
        }
    }
    bounds.push(n);
    bounds.dedup();
    bounds
}

/// Gives each station that shares a solve its representative's loads.
fn copy_shared(rep: &[usize], out: &mut [StationLoads]) {
    for j in 0..out.len() {
        if rep[j] != j {
            out[j] = out[rep[j]];
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::balanced_blocks;

    /// A ring symmetric about its gap: stations 19–36 share the solves of
    /// 17–0, so an even split by cost puts the boundary near the middle of
    /// the representatives (station 9 or 10), not of the stations.
    #[test]
    fn blocks_balance_the_solves_not_the_stations() {
        let n = 37;
        let rep: Vec<usize> = (0..n).map(|j| if j > 18 { n - 1 - j } else { j }).collect();
        let cost = vec![5e-6; n];
        let b = balanced_blocks(&cost, &rep, 2);
        assert_eq!(b.len(), 3, "{b:?}");
        assert!((9..=11).contains(&b[1]), "{b:?}");
        // Unknown costs (zeros) split evenly; one block is the whole ring.
        assert_eq!(balanced_blocks(&[0.0; 4], &[0, 1, 2, 3], 2), vec![0, 2, 4]);
        assert_eq!(balanced_blocks(&[1.0; 4], &[0, 1, 2, 3], 1), vec![0, 4]);
        // A costly station gets a block of its own.
        let b = balanced_blocks(&[1.0, 1e-6, 1e-6, 1e-6], &[0, 1, 2, 3], 2);
        assert_eq!(b, vec![0, 1, 4]);
    }
}
