//! What the explorer shows, one file per view; the views only read the
//! results they are given (no view calls the solver): the parameter panel
//! ([`params_panel`]), the cycle plots ([`cycle_plots`]), the timeline
//! ([`timeline`]), the ring schematic ([`schematic`]), the polar deflection
//! plot ([`polar`]), the film maps ([`fields`]), the ring's modes
//! ([`modes`]), kept runs and sweeps ([`compare`]), the export tab
//! ([`export`]), the ring's fit to the bore ([`conform_plot`]), the 3D ring
//! ([`ring3d`], wgpu) and the shared colours ([`colormap`]).

pub mod colormap;
pub mod compare;
pub mod conform_plot;
pub mod cycle_plots;
pub mod export;
pub mod fields;
pub mod liner_oil_plot;
pub mod modes;
pub mod params_panel;
pub mod polar;
pub mod ring3d;
pub mod schematic;
pub mod timeline;
