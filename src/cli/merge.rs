//! `ringlab merge DIR... --out DIR`: joins the sweep.csv tables of the
//! shards of one `ringlab sweep --shard K/N` run into the whole sweep's
//! sweep.csv, rows in product order, as the unsharded sweep writes it.
//! Every shard must come from the same sweep (preset, `--vary`, `--set`
//! and N alike), and every case of the product must be there exactly once:
//! a missing or doubled case is named by its index and its key values.

use super::run::write_outputs;
use super::sweep::{csv_header, parse_axes, product, ShardMeta};
use clap::Args;
use std::path::{Path, PathBuf};

/// Arguments of `ringlab merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shards' output directories (each with sweep.csv and shard.json).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output directory for the merged sweep.csv.
    #[arg(long)]
    pub out: PathBuf,
}

/// One shard read back: its definition and its data rows.
struct Shard {
    dir: PathBuf,
    meta: ShardMeta,
    header: String,
    rows: Vec<String>,
}

fn read_shard(dir: &Path) -> anyhow::Result<Shard> {
    let meta_path = dir.join("shard.json");
    let text = std::fs::read_to_string(&meta_path).map_err(|e| {
        anyhow::anyhow!(
            "{}: {e} (is {} the output of `ringlab sweep --shard K/N`?)",
            meta_path.display(),
            dir.display()
        )
    })?;
    let meta: ShardMeta = serde_json::from_str(&text)
        .map_err(|e| anyhow::anyhow!("{}: not a shard description: {e}", meta_path.display()))?;
    let csv_path = dir.join("sweep.csv");
    let csv = std::fs::read_to_string(&csv_path)
        .map_err(|e| anyhow::anyhow!("{}: {e}", csv_path.display()))?;
    let mut lines = csv.lines();
    let header = lines
        .next()
        .ok_or_else(|| anyhow::anyhow!("{}: empty file", csv_path.display()))?
        .to_string();
    let rows: Vec<String> = lines
        .filter(|l| !l.trim().is_empty())
        .map(str::to_string)
        .collect();
    if rows.len() != meta.cases.len() {
        anyhow::bail!(
            "{}: {} rows, but {} lists {} cases",
            csv_path.display(),
            rows.len(),
            meta_path.display(),
            meta.cases.len()
        );
    }
    Ok(Shard {
        dir: dir.to_path_buf(),
        meta,
        header,
        rows,
    })
}

/// The merged sweep.csv text of `shards`, or the reason they do not form
/// one whole sweep.
fn merge_shards(shards: &[Shard]) -> anyhow::Result<String> {
    let first = shards
        .first()
        .ok_or_else(|| anyhow::anyhow!("no shard directories given"))?;
    let m0 = &first.meta;
    for s in shards {
        let m = &s.meta;
        let same = m.shards == m0.shards
            && m.cases_total == m0.cases_total
            && m.vary == m0.vary
            && m.set == m0.set
            && m.preset == m0.preset
            && s.header == first.header;
        if !same {
            anyhow::bail!(
                "{} and {} are shards of different sweeps (preset, --vary, --set, the number of shards or the columns differ)",
                first.dir.display(),
                s.dir.display()
            );
        }
    }
    let axes = parse_axes(&m0.vary)?;
    let keys: Vec<String> = axes.iter().map(|(k, _)| k.clone()).collect();
    if first.header != csv_header(&keys) {
        anyhow::bail!(
            "{}/sweep.csv: its columns are not those of this ringlab's sweep.csv",
            first.dir.display()
        );
    }
    let cases = product(&axes);
    if cases.len() != m0.cases_total {
        anyhow::bail!(
            "{}/shard.json: {} cases, but its --vary lists make {}",
            first.dir.display(),
            m0.cases_total,
            cases.len()
        );
    }
    let label = |i: usize| {
        cases.get(i).map_or_else(
            || format!("case {i} (beyond the {} cases)", cases.len()),
            |c| {
                let kv: Vec<String> = c.iter().map(|(k, v)| format!("{k}={v}")).collect();
                format!("case {i} ({})", kv.join(", "))
            },
        )
    };
    let mut slot: Vec<Option<(&Path, &str)>> = vec![None; m0.cases_total];
    for s in shards {
        for (&i, row) in s.meta.cases.iter().zip(&s.rows) {
            match slot.get_mut(i) {
                None => anyhow::bail!("{}: {} is not in the sweep", s.dir.display(), label(i)),
                Some(Some((other, _))) => anyhow::bail!(
                    "{} is doubled: in {} and in {}",
                    label(i),
                    other.display(),
                    s.dir.display()
                ),
                Some(v) => *v = Some((s.dir.as_path(), row.as_str())),
            }
        }
    }
    let missing: Vec<usize> = (0..slot.len()).filter(|&i| slot[i].is_none()).collect();
    if let Some(&i) = missing.first() {
        anyhow::bail!(
            "{} of {} cases are missing, the first {}: run its shard ({}/{}) and merge again",
            missing.len(),
            m0.cases_total,
            label(i),
            i % m0.shards + 1,
            m0.shards
        );
    }
    let mut out = first.header.clone();
    out.push('\n');
    for (_, row) in slot.into_iter().flatten() {
        out.push_str(row);
        out.push('\n');
    }
    Ok(out)
}

/// `ringlab merge`.
pub fn merge(a: &MergeArgs) -> anyhow::Result<()> {
    let shards = a
        .dirs
        .iter()
        .map(|d| read_shard(d))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let csv = merge_shards(&shards)?;
    let n = csv.lines().count() - 1;
    write_outputs(&a.out, &[("sweep.csv", csv)])?;
    println!(
        "merged {} shards: {n} cases, wrote {}",
        shards.len(),
        a.out.join("sweep.csv").display()
    );
    Ok(())
}
