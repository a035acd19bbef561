//! Command-line front end: argument parsing and the subcommands. Each
//! subcommand validates everything before it writes anything.

mod bench;
mod conform;
mod figures;
pub mod keys;
mod merge;
mod modes;
mod reproduce;
mod run;
mod sweep;
mod table;

pub use sweep::SUMMARY_COLUMNS as SWEEP_SUMMARY_COLUMNS;

use clap::{Parser, Subcommand};
use std::ffi::OsString;

/// ringlab: piston compression ring tribodynamics.
#[derive(Debug, Parser)]
#[command(name = "ringlab", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Runs one case and writes DIR/cycle.csv and DIR/summary.json.
    Run(run::RunArgs),
    /// Runs a set of cases varying preset keys; one summary row per case.
    Sweep(sweep::SweepArgs),
    /// Joins the tables of the shards of one `sweep --shard K/N` into DIR/sweep.csv.
    Merge(merge::MergeArgs),
    /// SVG and PNG figures of a run directory, a sweep table or a preset.
    Figures(figures::FiguresArgs),
    /// The installed ring's in-plane natural frequencies and mode shapes.
    Modes(modes::ModesArgs),
    /// The installed ring's static fit to the (distorted) bore, no film:
    /// contact load and gap around the ring (DIR/conform.csv, .json, .svg, .png).
    Conform(conform::ConformArgs),
    /// Times the solver: one Reynolds solve and whole cycles.
    Bench(bench::BenchArgs),
    /// Prints the reference of every preset key (Markdown).
    Keys(keys::KeysArgs),
}

/// Parses the arguments and runs the command.
pub fn run_cli<I, T>(args: I) -> anyhow::Result<()>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            // --help and --version are not errors.
            if matches!(
                e.kind(),
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion
            ) {
                print!("{e}");
                return Ok(());
            }
            let text = e.render().to_string();
            return Err(anyhow::anyhow!(
                "{}",
                text.trim_end().trim_start_matches("error: ")
            ));
        }
    };
    match cli.command {
        Some(Command::Run(a)) => run::run(&a),
        Some(Command::Sweep(a)) => sweep::sweep(&a),
        Some(Command::Merge(a)) => merge::merge(&a),
        Some(Command::Modes(a)) => modes::modes(&a),
        Some(Command::Conform(a)) => conform::conform(&a),
        Some(Command::Figures(a)) => match a.input {
            Some(_) => figures::figures(&a),
            None => figures::check_scale(&a).and_then(|()| reproduce::reproduce_seed(&a)),
        },
        Some(Command::Bench(a)) => bench::bench(&a),
        Some(Command::Keys(a)) => keys::keys(&a),
        None => {
            println!("ringlab: give a command (run, sweep, modes, conform, figures, bench); see `ringlab --help`.");
            println!("Example: ringlab run presets/crf450r_motored.toml");
            Ok(())
        }
    }
}

/// Loads a preset with overrides (and an optional model override) into
/// parameters.
pub(crate) fn load_params(
    preset: &str,
    model: Option<&str>,
    sets: &[String],
) -> anyhow::Result<(crate::preset::LoadedPreset, crate::model::Params)> {
    let mut all = sets.to_vec();
    if let Some(m) = model {
        all.push(format!("model.kind={m}"));
    }
    let lp = crate::preset::load_preset(preset, &all)?;
    let params = crate::preset::to_params(&lp)?;
    Ok((lp, params))
}
