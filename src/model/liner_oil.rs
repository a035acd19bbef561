//! Oil transport along the liner (docs/model.md §12.5): the oil film on the
//! liner on a grid over the ring's travel, read by the ring as its supply
//! ahead and overwritten behind it with the film it leaves,
//! h_left = q_out/|U|, pass after pass. Below the ring's BDC position the
//! oil control ring keeps the liner at its own film (a supply boundary).

/// Grid intervals over the stroke.
pub const LINER_NODES: usize = 200;

/// The oil film on the liner along the ring's travel z (0 at the ring's
/// TDC position, the stroke at BDC).
#[derive(Debug, Clone, PartialEq)]
pub struct LinerOil {
    dz_m: f64,
    /// Film at z_k = k Δz, k = 0 … LINER_NODES (m).
    h_m: Vec<f64>,
    /// The oil control ring's film below BDC (m).
    control_m: f64,
}

impl LinerOil {
    /// A liner of stroke `stroke_m` wetted with `initial_m` everywhere, the
    /// oil control ring leaving `control_m` below BDC.
    pub fn new(stroke_m: f64, initial_m: f64, control_m: f64) -> Self {
        Self {
            dz_m: stroke_m / LINER_NODES as f64,
            h_m: vec![initial_m; LINER_NODES + 1],
            control_m,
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

    /// The ring swept from `z0_m` to `z1_m` and left `h_left_m` on the
    /// nodes it passed.
    pub fn deposit(&mut self, z0_m: f64, z1_m: f64, h_left_m: f64) {
        if !(h_left_m.is_finite() && h_left_m >= 0.0) {
            return;
        }
        let (a, b) = (z0_m.min(z1_m), z0_m.max(z1_m));
        for (k, h) in self.h_m.iter_mut().enumerate() {
            let z = k as f64 * self.dz_m;
            if z > a && z <= b {
                *h = h_left_m;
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
        let mut l = LinerOil::new(0.1, 1e-6, 3e-6);
        let dz = 0.1 / LINER_NODES as f64;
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
    }
}
