//! `ringlab sweep`: the cartesian product of `--vary key=v1,v2,...` lists,
//! run in parallel, one summary row per case in DIR/sweep.csv.
//!
//! With `--shard K/N` only the K-th of N deterministic parts of the product
//! runs (cases K−1, K−1+N, K−1+2N, … in product order, so that shards mix
//! cheap and dear cases alike), and DIR/shard.json records which cases
//! they were; `ringlab merge` ([`super::merge`]) joins the shards' tables
//! into the whole sweep's, checking that no case is missing or doubled.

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
    /// Run only part K of N of the cases (K = 1…N), for batch schedulers
    /// (a Slurm array task, a Kubernetes indexed job, GNU parallel); join
    /// the parts with `ringlab merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
}

/// Parses `--shard K/N` into (K, N), 1 ≤ K ≤ N.
pub fn parse_shard(text: &str) -> anyhow::Result<(usize, usize)> {
    let bad = || {
        anyhow::anyhow!(
            "--shard {text}: expected K/N with whole numbers 1 ≤ K ≤ N, e.g. --shard 2/8 (a 0-based task index i is --shard $((i+1))/N)"
        )
    };
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    let k: usize = k.trim().parse().map_err(|_| bad())?;
    let n: usize = n.trim().parse().map_err(|_| bad())?;
    if k == 0 || n == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

/// The `--vary` axes: (key, values), in the order given.
pub fn parse_axes(vary: &[String]) -> anyhow::Result<Vec<(String, Vec<String>)>> {
    let mut axes: Vec<(String, Vec<String>)> = Vec::new();
    for v in vary {
        let (k, vals) = v.split_once('=').ok_or_else(|| {
            anyhow::anyhow!("--vary {v}: expected key=v1,v2,... e.g. engine.speed_rpm=3000,4000")
        })?;
        let vals: Vec<String> = split_values(vals)
            .into_iter()
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect();
        if vals.is_empty() {
            anyhow::bail!("--vary {v}: no values given");
        }
        axes.push((k.trim().to_string(), vals));
    }
    Ok(axes)
}

/// Splits `v1,v2,...` at the commas outside brackets, so that a list key
/// takes list values: `liner.out_of_round_amplitudes_um=[18,12,0],[18,12,20]`
/// is two values.
fn split_values(vals: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, ch) in vals.char_indices() {
        match ch {
            '[' => depth += 1,
            ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(&vals[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&vals[start..]);
    out
}

/// A CSV field: quoted (RFC 4180) where it holds a comma or a quote, as a
/// list value does.
fn csv_field(v: &str) -> String {
    if v.contains(',') || v.contains('"') {
        format!("\"{}\"", v.replace('"', "\"\""))
    } else {
        v.to_string()
    }
}

/// The cartesian product of the axes, first axis slowest: each case's
/// (key, value) pairs.
pub fn product(axes: &[(String, Vec<String>)]) -> Vec<Vec<(String, String)>> {
    let mut cases: Vec<Vec<(String, String)>> = vec![vec![]];
    for (k, vals) in axes {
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
    cases
}

/// The header line of sweep.csv for these axes.
pub fn csv_header(keys: &[String]) -> String {
    let mut csv = keys.join(",");
    for h in SUMMARY_COLUMNS {
        csv.push(',');
        csv.push_str(h);
    }
    csv
}

/// One row of sweep.csv: the case's values, then its summary.
fn csv_row(case: &[(String, String)], s: &Summary) -> String {
    let vals: Vec<String> = case.iter().map(|(_, v)| csv_field(v)).collect();
    let mut row = vals.join(",");
    for (_, v) in summary_columns(s) {
        row.push(',');
        row.push_str(&if v.is_finite() {
            format!("{v:.6e}")
        } else {
            "nan".into()
        });
    }
    row
}

/// The summary columns of sweep.csv, after the varied keys.
pub const SUMMARY_COLUMNS: [&str; 22] = [
    "mean_power_friction_W",
    "mean_power_viscous_W",
    "mean_power_boundary_W",
    "boundary_share",
    "energy_friction_J",
    "fmep_friction_kPa",
    "min_h_um",
    "min_h_crank_deg",
    "mean_abs_friction_m45_45_N",
    "mean_abs_friction_m45_0_N",
    "mean_abs_friction_0_45_N",
    "mean_strain_energy_J",
    "mean_power_gas_W",
    "gas_to_friction_ratio",
    "blowby_kg_per_cycle",
    "blowby_l_min",
    "top_ring_forward_l_min",
    "top_ring_reverse_l_min",
    "face_leak_share",
    "cycles",
    "periodicity_residual",
    "wall_time_s",
];

/// The summary columns of a sweep table: (header, value).
pub fn summary_columns(s: &Summary) -> Vec<(&'static str, f64)> {
    let values = [
        s.mean_power_friction_W,
        s.mean_power_viscous_W,
        s.mean_power_boundary_W,
        s.boundary_share,
        s.energy_friction_J,
        s.fmep_friction_kPa,
        s.min_h_um,
        s.min_h_crank_deg,
        s.mean_abs_friction_m45_45_N,
        s.mean_abs_friction_m45_0_N,
        s.mean_abs_friction_0_45_N,
        s.mean_strain_energy_J,
        s.mean_power_gas_W,
        s.gas_to_friction_ratio,
        s.blowby_kg_per_cycle,
        s.blowby_l_min,
        s.top_ring_forward_l_min,
        s.top_ring_reverse_l_min,
        s.face_leak_share,
        s.cycles as f64,
        s.periodicity_residual,
        s.wall_time_s,
    ];
    SUMMARY_COLUMNS.into_iter().zip(values).collect()
}

/// `ringlab sweep`.
pub fn sweep(a: &SweepArgs) -> anyhow::Result<()> {
    let axes = parse_axes(&a.vary)?;
    let shard = a.shard.as_deref().map(parse_shard).transpose()?;
    let all = product(&axes);
    let total = all.len();
    // This shard's cases, by their index in the whole product.
    let chosen: Vec<usize> = match shard {
        Some((k, n)) => (k - 1..total).step_by(n).collect(),
        None => (0..total).collect(),
    };
    let cases: Vec<Vec<(String, String)>> = chosen.iter().map(|&i| all[i].clone()).collect();
    // Validate every case of the whole sweep before running any (a shard
    // too: a bad case stops every shard alike, before any work is done).
    let mut prepared = Vec::new();
    let mut next = chosen.iter().peekable();
    for (i, case) in all.iter().enumerate() {
        let mut sets = a.sets.clone();
        sets.extend(case.iter().map(|(k, v)| format!("{k}={v}")));
        let (_, params) = super::load_params(&a.preset, None, &sets)?;
        if next.peek() == Some(&&i) {
            next.next();
            prepared.push((case.clone(), params));
        }
    }
    match shard {
        Some((k, n)) => eprintln!("sweep: shard {k}/{n}: {} of {total} cases", prepared.len()),
        None => eprintln!("sweep: {} cases", prepared.len()),
    }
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
    let mut csv = csv_header(&keys);
    csv.push('\n');
    let mut rows = Vec::new();
    for (case, s) in cases.iter().zip(&summaries) {
        csv.push_str(&csv_row(case, s));
        csv.push('\n');
        let vals: Vec<String> = case.iter().map(|(_, v)| v.clone()).collect();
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
    let mut files = vec![("sweep.csv", csv)];
    if let Some((k, n)) = shard {
        let meta = ShardMeta {
            shard: k,
            shards: n,
            cases_total: total,
            cases: chosen.clone(),
            preset: a.preset.clone(),
            vary: a.vary.clone(),
            set: a.sets.clone(),
        };
        files.push(("shard.json", serde_json::to_string_pretty(&meta)? + "\n"));
    }
    write_outputs(&dir, &files)?;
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

/// DIR/shard.json of a `--shard K/N` sweep: which cases of the whole
/// product its sweep.csv holds (row r is case `cases[r]`), and the
/// sweep's definition, which every shard of one sweep must share.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShardMeta {
    /// K (1…N).
    pub shard: usize,
    /// N.
    pub shards: usize,
    /// Cases in the whole product.
    pub cases_total: usize,
    /// This shard's cases (0-based, in product order).
    pub cases: Vec<usize>,
    /// The preset as given on the command line.
    pub preset: String,
    /// The `--vary` arguments.
    pub vary: Vec<String>,
    /// The `--set` arguments.
    pub set: Vec<String>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn list_values_are_split_outside_brackets_and_quoted_in_the_csv() {
        let axes = parse_axes(&[
            "liner.out_of_round_amplitudes_um=[18,12,0], [18,12,20]".to_string(),
            "engine.speed_rpm=3000,4000".to_string(),
        ])
        .expect("axes");
        assert_eq!(axes[0].1, vec!["[18,12,0]", "[18,12,20]"]);
        assert_eq!(axes[1].1, vec!["3000", "4000"]);
        assert_eq!(product(&axes).len(), 4);
        assert_eq!(csv_field("[18,12,0]"), "\"[18,12,0]\"");
        assert_eq!(csv_field("4000"), "4000");
        assert_eq!(csv_field("a\"b,c"), "\"a\"\"b,c\"");
    }
}
