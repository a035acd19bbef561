//! `ringlab figures --reproduce-seed`: runs the validation campaign and
//! writes the seed-figure counterparts (SVG and PNG), `headline.md`, and
//! optionally the same table into the README between its markers.

use super::figures::{emit, write_figure_files, FiguresArgs};
use crate::validation::headline::{headline_markdown, readme_block_span, README_BEGIN, README_END};
use crate::validation::seed_figures::seed_figures;
use crate::validation::{run_campaign, CaseResult};
use std::path::Path;
use std::time::Instant;

/// Reads a README and locates its headline-table block.
fn read_readme(path: &Path) -> anyhow::Result<(String, std::ops::Range<usize>)> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| anyhow::anyhow!("{}: cannot read: {e}", path.display()))?;
    let span = readme_block_span(&text).map_err(|missing| {
        anyhow::anyhow!(
            "{}: the line {missing} is missing; add the two lines\n{README_BEGIN}\n{README_END}\nwhere the table belongs",
            path.display()
        )
    })?;
    Ok((text, span))
}

/// Replaces the text between the README markers with `table`.
fn splice_readme(path: &Path, table: &str) -> anyhow::Result<()> {
    let (text, span) = read_readme(path)?;
    let new = format!(
        "{}\n{}\n{}",
        &text[..span.start],
        table.trim_end(),
        &text[span.end..]
    );
    crate::output::write_atomic(path, new.as_bytes())
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))
}

/// `ringlab figures --reproduce-seed`.
pub fn reproduce_seed(a: &FiguresArgs) -> anyhow::Result<()> {
    if !a.presets.is_dir() {
        anyhow::bail!(
            "{}: not a folder of presets (give --presets DIR, the folder with crf450r_motored.toml)",
            a.presets.display()
        );
    }
    // A README without its markers fails now, before minutes of solving
    // and before anything is written.
    if let Some(readme) = &a.readme {
        read_readme(readme)?;
    }
    let t0 = Instant::now();
    eprintln!(
        "running 15 cases (5 presets × 3 models) from {} ...",
        a.presets.display()
    );
    let report = |c: &CaseResult| {
        let s = &c.result.summary;
        eprintln!(
            "  done {} {}: {} cycles{} ({:.0} s since the start)",
            c.preset,
            c.model.as_str(),
            s.cycles,
            match s.period_cycles {
                1 => "",
                2 => ", alternating in pairs",
                _ => ", NOT periodic",
            },
            t0.elapsed().as_secs_f64()
        );
    };
    let campaign = run_campaign(&a.presets, &report)?;
    let mut files = Vec::new();
    for (name, svg) in seed_figures(&campaign) {
        emit(&mut files, &name, svg, a.scale)?;
    }
    let table = headline_markdown(&campaign);
    write_figure_files(&a.out, &files, &[("headline.md", table.clone())])?;
    print!("{table}");
    if let Some(readme) = &a.readme {
        splice_readme(readme, &table)?;
        println!("updated the headline table in {}", readme.display());
    }
    eprintln!("finished in {:.0} s", t0.elapsed().as_secs_f64());
    Ok(())
}
