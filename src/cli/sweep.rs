//! `ringlab sweep`: the cartesian product of `--vary key=v1,v2,...` lists,
//! run in parallel, one summary row per case in DIR/sweep.csv.

use super::run::write_outputs;
use super::table::{format_table, sig};
use crate::model::{CycleStepper, Summary};
use clap::Args;
use rayon::prelude::*;
use std::path::PathBuf;

/// Arguments of `ringlab sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Preset file (TOML).
    pub preset: String,
    /// A key and its values, e.g. --vary engine.speed_rpm=3000,4000 (repeatable).
    #[arg(long = "vary", value_name = "KEY=V1,V2,...", required = true)]
    pub vary: Vec<String>,
    /// Fixed overrides applied to every case (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Output directory (default: out/<preset name>-sweep).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The summary columns of a sweep table: (header, value).
pub fn summary_columns(s: &Summary) -> Vec<(&'static str, f64)> {
    vec![
        ("mean_power_friction_W", s.mean_power_friction_W),
        ("mean_power_viscous_W", s.mean_power_viscous_W),
        ("mean_power_boundary_W", s.mean_power_boundary_W),
        ("boundary_share", s.boundary_share),
        ("energy_friction_J", s.energy_friction_J),
        ("fmep_friction_kPa", s.fmep_friction_kPa),
        ("min_h_um", s.min_h_um),
        ("min_h_crank_deg", s.min_h_crank_deg),
        ("mean_abs_friction_m45_45_N", s.mean_abs_friction_m45_45_N),
        ("mean_abs_friction_m45_0_N", s.mean_abs_friction_m45_0_N),
        ("mean_abs_friction_0_45_N", s.mean_abs_friction_0_45_N),
        ("mean_strain_energy_J", s.mean_strain_energy_J),
        ("mean_power_gas_W", s.mean_power_gas_W),
        ("gas_to_friction_ratio", s.gas_to_friction_ratio),
        ("blowby_kg_per_cycle", s.blowby_kg_per_cycle),
        ("blowby_l_min", s.blowby_l_min),
        ("cycles", s.cycles as f64),
        ("periodicity_residual", s.periodicity_residual),
        ("wall_time_s", s.wall_time_s),
    ]
}

/// `ringlab sweep`.
pub fn sweep(a: &SweepArgs) -> anyhow::Result<()> {
    let mut axes: Vec<(String, Vec<String>)> = Vec::new();
    for v in &a.vary {
        let (k, vals) = v.split_once('=').ok_or_else(|| {
            anyhow::anyhow!("--vary {v}: expected key=v1,v2,... e.g. engine.speed_rpm=3000,4000")
        })?;
        let vals: Vec<String> = vals
            .split(',')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect();
        if vals.is_empty() {
            anyhow::bail!("--vary {v}: no values given");
        }
        axes.push((k.trim().to_string(), vals));
    }
    // Cartesian product, first axis slowest.
    let mut cases: Vec<Vec<(String, String)>> = vec![vec![]];
    for (k, vals) in &axes {
        cases = cases
            .into_iter()
            .flat_map(|c| {
                vals.iter().map(move |v| {
                    let mut c2 = c.clone();
                    c2.push((k.clone(), v.clone()));
                    c2
                })
            })
            .collect();
    }
    // Validate every case before running any.
    let mut prepared = Vec::new();
    for case in &cases {
        let mut sets = a.sets.clone();
        sets.extend(case.iter().map(|(k, v)| format!("{k}={v}")));
        let (_, params) = super::load_params(&a.preset, None, &sets)?;
        prepared.push((case.clone(), params));
    }
    eprintln!("sweep: {} cases", prepared.len());
    let results: Vec<anyhow::Result<Summary>> = prepared
        .into_par_iter()
        .map(|(case, params)| {
            let t0 = std::time::Instant::now();
            let label = case
                .iter()
                .map(|(k, v)| format!("{k}={v}"))
                .collect::<Vec<_>>()
                .join(" ");
            let stepper = CycleStepper::new(params)?;
            let mut r = super::run::solve_verbose(stepper, true)
                .map_err(|e| anyhow::anyhow!("case {label}: {e}"))?;
            r.summary.wall_time_s = t0.elapsed().as_secs_f64();
            Ok(r.summary)
        })
        .collect();
    let mut summaries = Vec::new();
    for r in results {
        summaries.push(r?);
    }
    let keys: Vec<String> = axes.iter().map(|(k, _)| k.clone()).collect();
    let mut csv = keys.join(",");
    let cols = summary_columns(&summaries[0]);
    for (h, _) in &cols {
        csv.push(',');
        csv.push_str(h);
    }
    csv.push('\n');
    let mut rows = Vec::new();
    for (case, s) in cases.iter().zip(&summaries) {
        let vals: Vec<String> = case.iter().map(|(_, v)| v.clone()).collect();
        csv.push_str(&vals.join(","));
        for (_, v) in summary_columns(s) {
            csv.push(',');
            csv.push_str(&if v.is_finite() {
                format!("{v:.6e}")
            } else {
                "nan".into()
            });
        }
        csv.push('\n');
        let mut row = vals.clone();
        row.push(sig(s.mean_power_friction_W, 4));
        row.push(format!("{:.0}", 100.0 * s.boundary_share));
        row.push(sig(s.min_h_um, 3));
        row.push(sig(s.mean_abs_friction_m45_45_N, 4));
        row.push(sig(s.mean_power_gas_W, 4));
        row.push(sig(s.gas_to_friction_ratio, 3));
        row.push(format!("{}", s.cycles));
        rows.push(row);
    }
    let dir = a.out.clone().unwrap_or_else(|| {
        let stem = std::path::Path::new(&a.preset)
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "sweep".into());
        PathBuf::from("out").join(format!("{stem}-sweep"))
    });
    write_outputs(&dir, &[("sweep.csv", csv)])?;
    let mut header = keys.clone();
    header.extend(
        [
            "P_fric_W",
            "boundary_%",
            "min_h_um",
            "|f|_-45_45_N",
            "P_gas_W",
            "gas/fric",
            "cycles",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    print!("{}", format_table(&header, &rows));
    println!("wrote {}", dir.join("sweep.csv").display());
    Ok(())
}
