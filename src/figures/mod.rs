//! Figures as SVG (the source) and PNG (rendered from it). The cycle plots
//! are specified once ([`cycle_spec`]) from a run's cycle table and written
//! by one SVG writer ([`plot_svg`]) for the explorer's export and
//! `ringlab figures` alike; [`chart`] draws the command line's other
//! figures (the seed's comparison figures and the sweep's loss bars).

pub mod chart;
pub mod cycle_spec;
pub mod plot_svg;
#[cfg(not(target_arch = "wasm32"))]
pub mod raster;

pub use chart::{bar_chart, line_chart, stack_vertically, BarGroup, Series};
