//! `ringlab modes`: the installed ring's in-plane natural frequencies and
//! mode shapes (free–free curved beam with its closed end gap).

use super::run::write_outputs;
use crate::model::flexible::ring_model;
use crate::physics::ring::ModeKind;
use clap::Args;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `ringlab modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Preset file (TOML).
    pub preset: String,
    /// Number of flexible modes.
    #[arg(long, default_value_t = 8)]
    pub count: usize,
    /// Override a preset key (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Output directory (default: out/<preset name>-modes).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `ringlab modes`.
pub fn modes(a: &ModesArgs) -> anyhow::Result<()> {
    let (_, params) = super::load_params(&a.preset, None, &a.sets)?;
    if a.count == 0 || a.count > 200 {
        anyhow::bail!("--count {} is out of range: allowed 1 … 200", a.count);
    }
    let model = ring_model(&params)?;
    let set = model
        .lowest_modes(a.count)
        .map_err(|e| anyhow::anyhow!("ring modes: {e}"))?;
    let theta = model.stations().to_vec();
    let mut csv = String::from("mode,frequency_hz,kind,theta_deg,u_shape,w_shape\n");
    println!(
        "in-plane modes of the installed ring ({} elements, closed gap {} mm, free–free):",
        params.numerics.nodes_theta,
        params.ring.closed_gap_m * 1e3
    );
    println!("{:>5}  {:>12}  kind", "mode", "frequency_Hz");
    for i in 0..set.len() {
        let f = set.frequency_hz(i).unwrap_or(f64::NAN);
        let kind = match set.kind(i) {
            Some(ModeKind::Rigid(_)) => "rigid body",
            _ => "flexible",
        };
        println!("{i:>5}  {f:>12.2}  {kind}");
        let u = set.radial_shape(i).unwrap_or_default();
        let w = set.tangential_shape(i).unwrap_or_default();
        for (j, th) in theta.iter().enumerate() {
            let _ = writeln!(
                csv,
                "{i},{f:.6e},{kind},{:.4},{:.6e},{:.6e}",
                th.to_degrees(),
                u.get(j).copied().unwrap_or(f64::NAN),
                w.get(j).copied().unwrap_or(f64::NAN)
            );
        }
    }
    let dir = a.out.clone().unwrap_or_else(|| {
        let stem = std::path::Path::new(&a.preset)
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "ring".into());
        PathBuf::from("out").join(format!("{stem}-modes"))
    });
    write_outputs(&dir, &[("modes.csv", csv)])?;
    println!("wrote {}", dir.join("modes.csv").display());
    Ok(())
}
