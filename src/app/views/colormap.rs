//! Perceptual colour map (viridis, sampled at 17 points and interpolated
//! linearly in sRGB, which keeps it monotone in lightness).

use egui::Color32;

const VIRIDIS: [[u8; 3]; 17] = [
    [68, 1, 84],
    [72, 21, 103],
    [72, 38, 119],
    [69, 55, 129],
    [63, 71, 136],
    [57, 85, 140],
    [50, 100, 142],
    [45, 113, 142],
    [39, 127, 142],
    [34, 140, 141],
    [31, 154, 138],
    [37, 167, 130],
    [56, 180, 118],
    [85, 193, 102],
    [121, 204, 80],
    [165, 213, 53],
    [253, 231, 37],
];

/// Viridis at t ∈ [0, 1] (clamped; NaN gives grey).
pub fn viridis(t: f64) -> Color32 {
    if !t.is_finite() {
        return Color32::GRAY;
    }
    let t = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let i = (t.floor() as usize).min(VIRIDIS.len() - 2);
    let f = t - i as f64;
    let a = VIRIDIS[i];
    let b = VIRIDIS[i + 1];
    let mix = |k: usize| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * f).round() as u8;
    Color32::from_rgb(mix(0), mix(1), mix(2))
}

/// An egui colour of a figure colour.
pub fn color32(c: crate::figures::cycle_spec::Rgba) -> Color32 {
    let [r, g, b, a] = c.0;
    Color32::from_rgba_unmultiplied(r, g, b, a)
}

/// The i-th palette colour (the figures' palette), cycling.
pub fn palette(i: usize) -> Color32 {
    color32(crate::figures::cycle_spec::palette(i))
}
