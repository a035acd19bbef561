//! A dense LU factorisation with partial pivoting (faer), column-major:
//! the coupled EHL Newton steps and the asperity-contact blocks.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{MatMut, MatRef, Par};

/// A dense LU factorisation with partial pivoting (faer), column-major.
#[derive(Debug, Clone, Default)]
pub(in crate::physics::reynolds) struct DenseLu {
    pub(in crate::physics::reynolds) a: Vec<f64>,
    pub(super) fwd: Vec<usize>,
    pub(super) inv: Vec<usize>,
    pub(in crate::physics::reynolds) m: usize,
}

impl DenseLu {
    /// Factorises in place; false if a pivot is zero or not finite.
    pub(in crate::physics::reynolds) fn factor(&mut self) -> bool {
        let m = self.m;
        if m == 0 {
            return true;
        }
        self.fwd.resize(m, 0);
        self.inv.resize(m, 0);
        let req = factor::lu_in_place_scratch::<usize, f64>(m, m, Par::Seq, Default::default());
        let mut mem = MemBuffer::new(req);
        let mat = MatMut::from_column_major_slice_mut(&mut self.a[..m * m], m, m);
        let _ = factor::lu_in_place(
            mat,
            &mut self.fwd,
            &mut self.inv,
            Par::Seq,
            MemStack::new(&mut mem),
            Default::default(),
        );
        (0..m).all(|k| {
            let d = self.a[k * m + k];
            d.is_finite() && d != 0.0
        })
    }

    /// Solves in place with the last factorisation.
    pub(in crate::physics::reynolds) fn solve(&self, rhs: &mut [f64]) {
        self.solve_many(rhs, 1);
    }

    /// Solves Aᵀ x = b in place with the last factorisation of A.
    pub(super) fn solve_transposed(&self, rhs: &mut [f64]) {
        let m = self.m;
        if m == 0 {
            return;
        }
        let lu = MatRef::from_column_major_slice(&self.a[..m * m], m, m);
        let perm = PermRef::new_checked(&self.fwd[..m], &self.inv[..m], m);
        let req = solve::solve_transpose_in_place_scratch::<usize, f64>(m, 1, Par::Seq);
        let mut mem = MemBuffer::new(req);
        let b = MatMut::from_column_major_slice_mut(&mut rhs[..m], m, 1);
        solve::solve_transpose_in_place(lu, lu, perm, b, Par::Seq, MemStack::new(&mut mem));
    }

    /// Solves in place for `k` right-hand sides (m × k, column-major).
    pub(super) fn solve_many(&self, rhs: &mut [f64], k: usize) {
        let m = self.m;
        if m == 0 || k == 0 {
            return;
        }
        let lu = MatRef::from_column_major_slice(&self.a[..m * m], m, m);
        let perm = PermRef::new_checked(&self.fwd[..m], &self.inv[..m], m);
        let req = solve::solve_in_place_scratch::<usize, f64>(m, k, Par::Seq);
        let mut mem = MemBuffer::new(req);
        let b = MatMut::from_column_major_slice_mut(&mut rhs[..m * k], m, k);
        solve::solve_in_place(lu, lu, perm, b, Par::Seq, MemStack::new(&mut mem));
    }
}
