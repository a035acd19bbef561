//! Oil transport along the liner (docs/model.md §12.5): the oil film on the
//! liner on a grid over the ring's travel, read by the ring as its supply
//! ahead and overwritten behind it with the film it leaves,
//! h_left = q_out/|U|, pass after pass.
//!
//! The oil control ring travels a fixed offset d below the top ring and
//! leaves its own film h_oc wherever it passes (the second ring between
//! them is not modelled). On the downstroke it leads, so the top ring
//! finds h_oc ahead wherever the oil control ring has been this stroke;
//! on the upstroke the top ring leads and finds what it left on the
//! downstroke, and the oil control ring resets the liner behind it. Over
//! the first d of travel below TDC, which the oil control ring never
//! reaches, the liner carries only what the top ring leaves, pass after
//! pass; below the top ring's BDC position it holds h_oc (the supply
//! boundary).

use super::params::OilTransport;

/// Grid intervals over the stroke.
pub const LINER_NODES: usize = 200;

/// The oil film on the liner along the ring's travel z (0 at the ring's
/// TDC position, the stroke at BDC).
#[derive(Debug, Clone, PartialEq)]
pub struct LinerOil {
    dz_m: f64,
    /// Film at z_k = k Δz, k = 0 … LINER_NODES (m).
    h_m: Vec<f64>,
    /// The oil control ring's film (m).
    control_m: f64,
    /// Its offset below the top ring (m).
    offset_m: f64,
}

impl LinerOil {
    /// A liner of stroke `stroke_m` wetted with the transport's initial
    /// film everywhere.
    pub fn new(stroke_m: f64, t: &OilTransport) -> Self {
        Self {
            dz_m: stroke_m / LINER_NODES as f64,
            h_m: vec![t.initial_m; LINER_NODES + 1],
            control_m: t.control_m,
            offset_m: t.control_offset_m,
        }
    }

    /// The film just ahead of a ring at `z_m` travelling at `dz_dt` (m/s,
    /// positive towards BDC): the next grid node in its direction of
    /// travel; beyond BDC the oil control ring's film, above TDC the film
    /// at TDC.
    pub fn ahead(&self, z_m: f64, dz_dt: f64) -> f64 {
        let x = z_m / self.dz_m;
        let k = if dz_dt > 0.0 {
            x.floor() as i64 + 1
        } else if dz_dt < 0.0 {
            x.ceil() as i64 - 1
        } else {
            x.round() as i64
        };
        if k > LINER_NODES as i64 {
            self.control_m
        } else {
            self.h_m[k.max(0) as usize]
        }
    }

    /// The top ring swept from `z0_m` to `z1_m` and left `h_left_m` on the
    /// nodes it passed; the oil control ring swept the same distance d
    /// further down and left its film. The leading ring sweeps first, so
    /// where the two overlap in one step the trailing ring's film stays.
    pub fn deposit(&mut self, z0_m: f64, z1_m: f64, h_left_m: f64) {
        let d = self.offset_m;
        let control = self.control_m;
        if z1_m >= z0_m {
            self.sweep(z0_m + d, z1_m + d, control);
            self.sweep(z0_m, z1_m, h_left_m);
        } else {
            self.sweep(z0_m, z1_m, h_left_m);
            self.sweep(z0_m + d, z1_m + d, control);
        }
    }

    /// Sets the nodes between `z0_m` and `z1_m` (the end the sweep left
    /// out, the end it reached in) to `h_m`.
    fn sweep(&mut self, z0_m: f64, z1_m: f64, h_m: f64) {
        if !(h_m.is_finite() && h_m >= 0.0) {
            return;
        }
        let down = z1_m >= z0_m;
        for (k, h) in self.h_m.iter_mut().enumerate() {
            let z = k as f64 * self.dz_m;
            let passed = if down {
                z > z0_m && z <= z1_m
            } else {
                z >= z1_m && z < z0_m
            };
            if passed {
                *h = h_m;
            }
        }
    }

    /// The film on the grid (m).
    pub fn values(&self) -> &[f64] {
        &self.h_m
    }

    /// Mean film over the ring's travel (m).
    pub fn mean_m(&self) -> f64 {
        self.h_m.iter().sum::<f64>() / self.h_m.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_ahead_and_leaves_behind() {
        let dz = 0.1 / LINER_NODES as f64;
        let t = OilTransport {
            initial_m: 1e-6,
            control_m: 3e-6,
            control_offset_m: 100.0 * dz,
        };
        let mut l = LinerOil::new(0.1, &t);
        // Moving down from 10.2 Δz: ahead is node 11, behind are 10 and 9.
        assert_eq!(l.ahead(10.2 * dz, 1.0), 1e-6);
        l.deposit(9.5 * dz, 10.2 * dz, 0.5e-6);
        assert_eq!(l.values()[10], 0.5e-6);
        assert_eq!(l.values()[9], 1e-6);
        assert_eq!(l.values()[11], 1e-6);
        // Moving up from 10.2 Δz: ahead is node 10.
        assert_eq!(l.ahead(10.2 * dz, -1.0), 0.5e-6);
        // Below BDC: the oil control ring's film.
        assert_eq!(l.ahead(0.1, 1.0), 3e-6);
        // The oil control ring swept 109.5 … 110.2 Δz with the top ring.
        assert_eq!(l.values()[110], 3e-6);
        assert_eq!(l.values()[109], 1e-6);
    }

    /// On the downstroke the oil control ring leads and the top ring reads
    /// its film; on the upstroke the top ring reads what it left and the
    /// oil control ring resets the liner behind it; near TDC (within the
    /// offset) only the top ring's film is there.
    #[test]
    fn the_oil_control_ring_leads_down_and_trails_up() {
        let dz = 0.1 / LINER_NODES as f64;
        let t = OilTransport {
            initial_m: 1e-6,
            control_m: 3e-6,
            control_offset_m: 20.0 * dz,
        };
        let mut l = LinerOil::new(0.1, &t);
        // Down from TDC to BDC in steps of 0.5 Δz, leaving 0.4 µm.
        let mut z = 0.0;
        while z < 0.1 {
            let z1 = (z + 0.5 * dz).min(0.1);
            if z1 >= 20.0 * dz && z1 + 0.5 * dz < 0.1 {
                assert_eq!(l.ahead(z1, 1.0), 3e-6, "down at {}", z1 / dz);
            }
            l.deposit(z, z1, 0.4e-6);
            z = z1;
        }
        assert!(l.values()[1..].iter().all(|&h| h == 0.4e-6));
        // Up again, leaving 0.2 µm: ahead is the downstroke's 0.4 µm.
        while z > 0.0 {
            let z1 = (z - 0.5 * dz).max(0.0);
            if z1 > dz {
                assert_eq!(l.ahead(z1, -1.0), 0.4e-6, "up at {}", z1 / dz);
            }
            l.deposit(z, z1, 0.2e-6);
            z = z1;
        }
        for (k, &h) in l.values().iter().enumerate() {
            // Node 20 is at the offset: the oil control ring reaches it
            // as the top ring reaches TDC.
            let want = if k >= 20 { 3e-6 } else { 0.2e-6 };
            assert_eq!(h, want, "node {k}");
        }
    }
}
