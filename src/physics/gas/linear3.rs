//! A hand-written 3×3 dense solve for the Newton system of the network.

/// Solves `A x = b` for a 3×3 matrix by Gaussian elimination with partial
/// pivoting. Returns `None` when a pivot is zero, non-finite, or below
/// `1e−14 ×` the largest entry of `A` (numerically singular).
pub(super) fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    let scale = a
        .iter()
        .flat_map(|row| row.iter())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    let tiny = 1e-14 * scale;
    for col in 0..3 {
        let mut pivot_row = col;
        for row in col + 1..3 {
            if a[row][col].abs() > a[pivot_row][col].abs() {
                pivot_row = row;
            }
        }
        let pivot = a[pivot_row][col].abs();
        if pivot.is_nan() || pivot <= tiny {
            return None;
        }
        a.swap(col, pivot_row);
        b.swap(col, pivot_row);
        for row in col + 1..3 {
            let factor = a[row][col] / a[col][col];
            let pivot_row_values = a[col];
            for (v, pv) in a[row].iter_mut().zip(pivot_row_values).skip(col) {
                *v -= factor * pv;
            }
            b[row] -= factor * b[col];
        }
    }
    let mut x = [0.0; 3];
    for row in (0..3).rev() {
        let mut sum = b[row];
        for k in row + 1..3 {
            sum -= a[row][k] * x[k];
        }
        x[row] = sum / a[row][row];
    }
    if x.iter().all(|v| v.is_finite()) {
        Some(x)
    } else {
        None
    }
}
