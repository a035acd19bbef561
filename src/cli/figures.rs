//! `ringlab figures`: SVG and PNG figures of a run directory (cycle plots)
//! or of a sweep table (the loss bar chart of seed Fig. 8); with
//! `--reproduce-seed`, the seed's figures from the shipped presets.

use super::run::write_outputs;
use crate::figures::cycle_spec::{cycle_specs, CycleTable, Source};
use crate::figures::plot_svg::plot_svg;
use crate::figures::raster::svg_to_png;
use crate::figures::{bar_chart, BarGroup};
use clap::Args;
use std::path::{Path, PathBuf};

/// Arguments of `ringlab figures`.
#[derive(Debug, Args)]
pub struct FiguresArgs {
    /// A run directory (with cycle.csv), a sweep.csv, or a preset to run first.
    #[arg(
        required_unless_present = "reproduce_seed",
        conflicts_with = "reproduce_seed"
    )]
    pub input: Option<PathBuf>,
    /// Run the shipped presets with all three models and write the
    /// counterparts of the seed's Figs. 3, 4 and 6–9 and the headline table.
    #[arg(long)]
    pub reproduce_seed: bool,
    /// With --reproduce-seed: the folder holding the shipped presets.
    #[arg(long, default_value = "presets", requires = "reproduce_seed")]
    pub presets: PathBuf,
    /// With --reproduce-seed: also rewrite the headline table between the
    /// markers in this Markdown file (e.g. --readme docs/validation.md).
    #[arg(long, requires = "reproduce_seed")]
    pub readme: Option<PathBuf>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// PNG scale factor (1 = 900 × 540 px).
    #[arg(long, default_value_t = 2.0)]
    pub scale: f32,
}

/// A CSV with a header row, as columns of text.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

fn read_csv(path: &Path) -> anyhow::Result<Csv> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| anyhow::anyhow!("{}: cannot read: {e}", path.display()))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .ok_or_else(|| anyhow::anyhow!("{}: empty file", path.display()))?
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect();
    Ok(Csv { header, rows })
}

impl Csv {
    fn col(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    fn num(&self, row: &[String], name: &str) -> f64 {
        self.col(name).map_or(f64::NAN, |i| Self::at(row, i))
    }

    /// Column `i` of `row` as a number (NaN if absent or not a number).
    fn at(row: &[String], i: usize) -> f64 {
        row.get(i).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
    }
}

pub(crate) fn emit(
    files: &mut Vec<(String, String, Vec<u8>)>,
    name: &str,
    svg: String,
    scale: f32,
) -> anyhow::Result<()> {
    let png = svg_to_png(&svg, scale).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    files.push((name.to_string(), svg, png));
    Ok(())
}

/// A cycle.csv read back as the explorer's cycle table: the same columns
/// by the same names.
impl CycleTable for Csv {
    fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.col(name)?;
        Some(self.rows.iter().map(|r| Self::at(r, i)).collect())
    }
}

/// Size of the cycle figures (px at scale 1).
const CYCLE_FIGURE_PX: (u32, u32) = (900, 540);

/// The cycle plots of a run directory: the explorer's plots
/// ([`cycle_specs`]) from its cycle.csv, by the explorer's SVG writer.
fn run_figures(
    dir: &Path,
    scale: f32,
    files: &mut Vec<(String, String, Vec<u8>)>,
) -> anyhow::Result<()> {
    let c = read_csv(&dir.join("cycle.csv"))?;
    // σ for the λ bands: h_min / λ_min at any step (both columns are the
    // same film's).
    let h = c.column("h_min_um").unwrap_or_default();
    let l = c.column("lambda_min").unwrap_or_default();
    let sigma_um = h
        .iter()
        .zip(&l)
        .map(|(h, l)| h / l)
        .find(|s| s.is_finite() && *s > 0.0)
        .unwrap_or(f64::NAN);
    let source = Source {
        name: "",
        table: &c,
        dashed: false,
        color: None,
    };
    let (w, h) = CYCLE_FIGURE_PX;
    for spec in cycle_specs(&[source], sigma_um) {
        emit(
            files,
            &format!("cycle_{}", spec.id),
            plot_svg(&spec, w, h, None),
            scale,
        )?;
    }
    Ok(())
}

fn sweep_figures(
    path: &Path,
    scale: f32,
    files: &mut Vec<(String, String, Vec<u8>)>,
) -> anyhow::Result<()> {
    let c = read_csv(path)?;
    let first_summary = c.col("mean_power_friction_W").ok_or_else(|| {
        anyhow::anyhow!(
            "{}: not a sweep table (no mean_power_friction_W column)",
            path.display()
        )
    })?;
    let keys: Vec<String> = c.header[..first_summary].to_vec();
    let model_col = keys.iter().position(|k| k == "model.kind");
    let group_keys: Vec<usize> = (0..keys.len()).filter(|&i| Some(i) != model_col).collect();
    let group_of = |r: &[String]| {
        group_keys
            .iter()
            .map(|&i| r[i].clone())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut groups: Vec<String> = Vec::new();
    let mut models: Vec<String> = Vec::new();
    for r in &c.rows {
        let g = group_of(r);
        if !groups.contains(&g) {
            groups.push(g);
        }
        let m = model_col.map_or("run".to_string(), |i| r[i].clone());
        if !models.contains(&m) {
            models.push(m);
        }
    }
    // Bars: friction power per model, then gas power where a model has it.
    let mut labels: Vec<String> = models.iter().map(|m| format!("friction, {m}")).collect();
    let gas_models: Vec<String> = models
        .iter()
        .filter(|m| {
            c.rows.iter().any(|r| {
                model_col.is_none_or(|i| &r[i] == *m) && c.num(r, "mean_power_gas_W").is_finite()
            })
        })
        .cloned()
        .collect();
    labels.extend(gas_models.iter().map(|m| format!("gas, {m}")));
    let value = |g: &str, m: &str, col: &str| {
        c.rows
            .iter()
            .find(|r| group_of(r) == g && model_col.is_none_or(|i| r[i] == m))
            .map_or(f64::NAN, |r| c.num(r, col))
    };
    let bars: Vec<BarGroup> = groups
        .iter()
        .map(|g| BarGroup {
            label: g.clone(),
            values: models
                .iter()
                .map(|m| value(g, m, "mean_power_friction_W"))
                .chain(gas_models.iter().map(|m| value(g, m, "mean_power_gas_W")))
                .collect(),
        })
        .collect();
    let x_label = if group_keys.len() == 1 {
        keys[group_keys[0]].clone()
    } else {
        group_keys
            .iter()
            .map(|&i| keys[i].clone())
            .collect::<Vec<_>>()
            .join(", ")
    };
    emit(
        files,
        "losses",
        bar_chart(
            "Cycle-mean power losses of the top ring",
            &x_label,
            "mean power loss (W)",
            &labels,
            &bars,
        ),
        scale,
    )?;
    Ok(())
}

/// The `--scale` check of `ringlab figures` (either form).
pub fn check_scale(a: &FiguresArgs) -> anyhow::Result<()> {
    if !(a.scale > 0.0 && a.scale <= 8.0) {
        anyhow::bail!("--scale {} is out of range: allowed (0, 8]", a.scale);
    }
    Ok(())
}

/// `ringlab figures INPUT` (without an input, `ringlab figures
/// --reproduce-seed`: see [`super::reproduce`]).
pub fn figures(a: &FiguresArgs) -> anyhow::Result<()> {
    check_scale(a)?;
    let mut files = Vec::new();
    let Some(input) = a.input.as_ref() else {
        anyhow::bail!("ringlab figures needs an input (a run directory, sweep.csv or a preset)");
    };
    if input.is_dir() {
        run_figures(input, a.scale, &mut files)?;
    } else if input.extension().is_some_and(|e| e == "csv") {
        sweep_figures(input, a.scale, &mut files)?;
    } else if input.extension().is_some_and(|e| e == "toml") {
        let run_dir = a.out.join("run");
        super::run::run(&super::run::RunArgs {
            preset: input.to_string_lossy().to_string(),
            model: None,
            sets: vec![],
            out: Some(run_dir.clone()),
            fields: None,
            quiet: true,
        })?;
        run_figures(&run_dir, a.scale, &mut files)?;
    } else {
        anyhow::bail!(
            "{}: expected a run directory, a sweep .csv or a preset .toml",
            input.display()
        );
    }
    write_figure_files(&a.out, &files, &[])
}

/// Writes each figure as NAME.svg and NAME.png (and the extra text files)
/// into `out`, atomically, and says what it wrote.
pub(crate) fn write_figure_files(
    out: &Path,
    files: &[(String, String, Vec<u8>)],
    extra: &[(&str, String)],
) -> anyhow::Result<()> {
    let svg_names: Vec<String> = files.iter().map(|f| format!("{}.svg", f.0)).collect();
    let mut refs: Vec<(&str, String)> = svg_names
        .iter()
        .zip(files)
        .map(|(n, f)| (n.as_str(), f.1.clone()))
        .collect();
    refs.extend(extra.iter().cloned());
    write_outputs(out, &refs)?;
    for (name, _, png) in files {
        let path = out.join(format!("{name}.png"));
        crate::output::write_atomic(&path, png)
            .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))?;
    }
    println!(
        "wrote {} figures (SVG and PNG) to {}: {}",
        files.len(),
        out.display(),
        files
            .iter()
            .map(|f| f.0.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}
