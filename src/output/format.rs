//! Number formatting shared by the terminal tables, the validation table
//! and the figure labels.

/// A number with `digits` significant figures, or "—" when not finite.
pub fn sig(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return "—".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let mag = v.abs().log10().floor() as i32;
    if mag < -4 {
        // Scientific below 1e−4: fixed decimals would spell out the zeros.
        let decimals = digits.saturating_sub(1);
        return format!("{v:.decimals$e}");
    }
    let decimals = (digits as i32 - 1 - mag).max(0) as usize;
    format!("{v:.decimals$}")
}

/// A number with `decimals` fixed decimals, trailing zeros and a bare
/// decimal point dropped, and "-0" written "0" (axis tick labels).
pub fn fixed_trimmed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s.as_str()
    };
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::{fixed_trimmed, sig};

    #[test]
    fn fixed_decimals_trimmed() {
        assert_eq!(fixed_trimmed(0.25, 4), "0.25");
        assert_eq!(fixed_trimmed(2.0, 4), "2");
        assert_eq!(fixed_trimmed(10000.0, 0), "10000");
        assert_eq!(fixed_trimmed(-0.00001, 4), "0");
        assert_eq!(fixed_trimmed(-2.5, 6), "-2.5");
    }

    #[test]
    fn significant_figures_fixed_then_scientific() {
        assert_eq!(sig(4.56789, 3), "4.57");
        assert_eq!(sig(1234.6, 4), "1235");
        assert_eq!(sig(0.000123456, 3), "0.000123");
        assert_eq!(sig(3.1e-20, 3), "3.10e-20");
        assert_eq!(sig(-2.0e-7, 2), "-2.0e-7");
        assert_eq!(sig(0.0, 3), "0");
        assert_eq!(sig(f64::NAN, 3), "—");
    }
}
