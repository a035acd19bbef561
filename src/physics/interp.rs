//! Small interpolation helpers shared by the tabulated inputs.

/// Linear interpolation in a strictly increasing table, held constant beyond
/// its ends. `xs` and `ys` have the same, non-zero length (checked by the
/// callers' validation).
pub fn linear_clamped(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len().min(ys.len());
    if n == 0 {
        return f64::NAN;
    }
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let i = xs[..n].partition_point(|&v| v <= x).clamp(1, n - 1);
    let (x0, x1) = (xs[i - 1], xs[i]);
    let t = (x - x0) / (x1 - x0);
    ys[i - 1] + t * (ys[i] - ys[i - 1])
}

/// Linear interpolation in a table that is periodic with period `period`;
/// `xs` strictly increasing and spanning less than one period.
pub fn linear_periodic(xs: &[f64], ys: &[f64], period: f64, x: f64) -> f64 {
    let n = xs.len().min(ys.len());
    if n == 0 {
        return f64::NAN;
    }
    if n == 1 {
        return ys[0];
    }
    let x0 = xs[0];
    let xr = x0 + (x - x0).rem_euclid(period);
    if xr >= xs[n - 1] {
        // wrap segment from the last point to the first point + period
        let span = xs[0] + period - xs[n - 1];
        let t = if span > 0.0 {
            (xr - xs[n - 1]) / span
        } else {
            0.0
        };
        return ys[n - 1] + t * (ys[0] - ys[n - 1]);
    }
    linear_clamped(&xs[..n], &ys[..n], xr)
}
