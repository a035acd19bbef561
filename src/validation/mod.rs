//! The seed paper's results reproduced by ringlab: the shipped presets run
//! with the three models ([`campaign`](crate::validation::campaign)), the headline numbers beside the
//! seed's claims ([`headline`](crate::validation::headline)) and the counterparts of the seed's Figs. 3,
//! 4 and 6–9 ([`seed_figures`](crate::validation::seed_figures)). `ringlab figures --reproduce-seed` drives
//! it; `tests/validation_headline.rs` checks the committed table against a
//! fresh run so the published table cannot drift from the code.

pub mod campaign;
pub mod headline;
pub mod robustness;
pub mod seed_figures;

pub use campaign::{find_model, run_campaign, Campaign, CaseResult};
