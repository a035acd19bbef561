//! `ringlab run`: one case, written to DIR/cycle.csv and DIR/summary.json.

use super::table::{format_table, sig};
use crate::model::{CycleResult, CycleStepper, FieldCapture, StepStatus};
use crate::output::{cycle_csv, fields_csv, summary_json, write_atomic};
use clap::Args;
use std::path::{Path, PathBuf};

/// Arguments of `ringlab run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Preset file (TOML).
    pub preset: String,
    /// Model: rigid, flexible or blowby (overrides model.kind).
    #[arg(long)]
    pub model: Option<String>,
    /// Override a preset key, e.g. --set engine.speed_rpm=4000 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Output directory (default: out/<preset name>-<model>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also write DIR/fields.csv at these crank angles (deg, comma-separated), or "all".
    #[arg(long, value_name = "ANGLES", allow_hyphen_values = true)]
    pub fields: Option<String>,
    /// Print nothing but errors.
    #[arg(long, short)]
    pub quiet: bool,
}

fn parse_fields(spec: &str) -> anyhow::Result<FieldCapture> {
    if spec.trim() == "all" {
        return Ok(FieldCapture::All);
    }
    let mut v = Vec::new();
    for part in spec.split(',') {
        let a: f64 = part
            .trim()
            .parse()
            .map_err(|_| anyhow::anyhow!("--fields: '{part}' is not a crank angle in degrees (expected e.g. --fields -30,0,15 or --fields all)"))?;
        if !(-360.0..360.0).contains(&a) {
            anyhow::bail!("--fields: {a} is out of range: allowed -360 ≤ crank_deg < 360");
        }
        v.push(a);
    }
    Ok(FieldCapture::At(v))
}

/// Runs the stepper to the end, reporting each finished cycle on stderr.
pub(crate) fn solve_verbose(stepper: CycleStepper, quiet: bool) -> anyhow::Result<CycleResult> {
    solve_keeping_last(stepper, quiet).map_err(|(e, _)| e)
}

/// As [`solve_verbose`]; on a solver failure the error comes with the last
/// complete cycle, if any, so that the work done is not lost.
pub(crate) fn solve_keeping_last(
    mut stepper: CycleStepper,
    quiet: bool,
) -> Result<CycleResult, (anyhow::Error, Option<Box<CycleResult>>)> {
    loop {
        let status = match stepper.step() {
            Ok(s) => s,
            Err(e) => {
                return Err((
                    e.into(),
                    stepper.last_complete_cycle().cloned().map(Box::new),
                ))
            }
        };
        match status {
            StepStatus::Stepped => {}
            StepStatus::CycleDone { cycle, residual } => {
                if !quiet {
                    if residual.is_finite() {
                        eprintln!(
                            "cycle {cycle}: h_m changed by {:.2e} from the previous cycle",
                            residual
                        );
                    } else {
                        eprintln!("cycle {cycle}: done (start-up)");
                    }
                }
            }
            StepStatus::Finished => break,
        }
    }
    stepper.into_result().ok_or_else(|| {
        (
            anyhow::anyhow!("the solver finished without a result"),
            None,
        )
    })
}

fn stem(preset: &str) -> String {
    Path::new(preset)
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "run".into())
}

/// Writes files into `dir` atomically; on a failure removes what this call wrote.
pub(crate) fn write_outputs(dir: &Path, files: &[(&str, String)]) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| {
        anyhow::anyhow!("{}: cannot create the output directory: {e}", dir.display())
    })?;
    let mut written = Vec::new();
    for (name, text) in files {
        let path = dir.join(name);
        if let Err(e) = write_atomic(&path, text.as_bytes()) {
            for p in &written {
                let _ = std::fs::remove_file(p);
            }
            anyhow::bail!("{}: cannot write: {e}", path.display());
        }
        written.push(path);
    }
    Ok(())
}

/// `ringlab run`.
pub fn run(a: &RunArgs) -> anyhow::Result<()> {
    let capture = a.fields.as_deref().map(parse_fields).transpose()?;
    let (_lp, params) = super::load_params(&a.preset, a.model.as_deref(), &a.sets)?;
    let model = params.model;
    let dir = a.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(format!("{}-{}", stem(&a.preset), model.as_str()))
    });
    let mut stepper = CycleStepper::new(params.clone())?;
    if let Some(c) = capture.clone() {
        stepper.set_field_capture(c);
    }
    let t0 = std::time::Instant::now();
    let mut result = match solve_keeping_last(stepper, a.quiet) {
        Ok(r) => r,
        Err((e, None)) => return Err(e),
        Err((e, Some(mut last))) => {
            // Keep the work: the last complete cycle, marked as such.
            last.summary.wall_time_s = t0.elapsed().as_secs_f64();
            let files = [
                ("cycle.csv", cycle_csv(&last, model)),
                ("summary.json", summary_json(&last.summary)),
            ];
            write_outputs(&dir, &files)?;
            return Err(anyhow::anyhow!(
                "{e:#}\nthe run stopped in cycle {}; its last complete cycle ({}, not periodic) was written to {}",
                last.summary.cycles + 1,
                last.summary.cycles,
                dir.display()
            ));
        }
    };
    result.summary.wall_time_s = t0.elapsed().as_secs_f64();
    let mut files = vec![
        ("cycle.csv", cycle_csv(&result, model)),
        ("summary.json", summary_json(&result.summary)),
    ];
    if capture.is_some() {
        files.push(("fields.csv", fields_csv(&result)));
    }
    write_outputs(&dir, &files)?;
    if !a.quiet {
        print_report(&result, &params);
        println!(
            "wrote {}",
            files
                .iter()
                .map(|(n, _)| dir.join(n).display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}

fn print_report(r: &CycleResult, p: &crate::model::Params) {
    let s = &r.summary;
    println!(
        "ringlab run: model {}, {} rpm, p_e = {:.3} MPa, {} steps/cycle, {} nodes across the face",
        s.model,
        s.speed_rpm,
        p.ring.elastic_pressure_pa / 1e6,
        s.steps_per_cycle,
        p.numerics.nodes_x
    );
    let header: Vec<String> = [
        "crank_deg",
        "p_chamber_bar",
        "U_m_s",
        "h_min_um",
        "lambda",
        "W_asp_N",
        "f_total_N",
        "P_fric_W",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let every = (30.0 / p.numerics.crank_step_deg).round().max(1.0) as usize;
    let rows: Vec<Vec<String>> = r
        .frames
        .iter()
        .step_by(every)
        .map(|f| {
            vec![
                format!("{:.0}", f.crank_deg),
                sig(f.p_chamber_pa / 1e5, 3),
                format!("{:.2}", f.sliding_velocity_m_s),
                sig(f.h_min_m * 1e6, 3),
                sig(f.lambda_min, 3),
                sig(f.w_asperity_n, 3),
                format!("{:.3}", f.friction_total_n),
                sig(f.power_friction_w, 3),
            ]
        })
        .collect();
    print!("{}", format_table(&header, &rows));
    println!(
        "mean friction power {} W (viscous {} W, boundary {} W = {} %), energy {} J/cycle, FMEP {} kPa",
        sig(s.mean_power_friction_W, 4),
        sig(s.mean_power_viscous_W, 4),
        sig(s.mean_power_boundary_W, 4),
        // Two significant figures: a share of 0.54 % is not "1 %".
        sig(100.0 * s.boundary_share, 2),
        sig(s.energy_friction_J, 4),
        sig(s.fmep_friction_kPa, 3)
    );
    println!(
        "min film {} µm (λ = {}) at {:.0}°; mixed (λ < 3) over {:.0} % of the cycle",
        sig(s.min_h_um, 3),
        sig(s.min_lambda, 3),
        s.min_h_crank_deg,
        100.0 * s.fraction_mixed
    );
    if s.min_contact_film_um <= 0.0 {
        println!(
            "full contact: the mean planes meet over {} % of the cycle, the asperities interpenetrating by up to {} µm \
             and carrying the load there (the film equation sees a floored film)",
            sig(100.0 * s.fraction_full_contact, 2),
            sig(-s.min_contact_film_um, 3)
        );
    }
    println!(
        "mean |friction|: −45…45° {} N, −45…0° {} N, 0…45° {} N",
        sig(s.mean_abs_friction_m45_45_N, 4),
        sig(s.mean_abs_friction_m45_0_N, 4),
        sig(s.mean_abs_friction_0_45_N, 4)
    );
    if s.mean_power_gas_W.is_finite() {
        println!(
            "gas power loss {} W ({}× the friction power), blow-by {:.3e} kg/cycle = {} L/min (101 325 Pa, 293.15 K); ring on its lower flank {:.0} % of the cycle",
            sig(s.mean_power_gas_W, 4),
            sig(s.gas_to_friction_ratio, 3),
            s.blowby_kg_per_cycle,
            sig(s.blowby_l_min, 3),
            100.0 * s.fraction_lower_flank
        );
        let face = if s.mean_face_open_fraction > 0.0 {
            format!(
                "face path {} % of the forward and {} % of the reverse gas, open over {} % of the ring on average",
                sig(100.0 * share(s.face_forward_kg_per_cycle, s.top_ring_forward_kg_per_cycle), 3),
                sig(100.0 * share(s.face_reverse_kg_per_cycle, s.top_ring_reverse_kg_per_cycle), 3),
                sig(100.0 * s.mean_face_open_fraction, 3)
            )
        } else {
            "the ring face sealed all cycle".to_string()
        };
        println!(
            "past the top ring: {} L/min into the second land, {} L/min back (reverse blow-by); {face}",
            sig(s.top_ring_forward_l_min, 3),
            sig(s.top_ring_reverse_l_min, 3),
        );
    }
    if s.mean_strain_energy_J.is_finite() {
        println!(
            "ring strain energy: cycle mean {:.3e} J; film–ring coupling {:.1} iterations per step (max {})",
            s.mean_strain_energy_J, s.mean_coupling_iterations, s.max_coupling_iterations
        );
    }
    if s.steps_at_load_jump > 0 {
        println!(
            "{} steps accepted at a jump of the film's load, up to {} % of the load left unbalanced (docs/model.md §9)",
            s.steps_at_load_jump,
            sig(100.0 * s.max_load_jump_fraction, 2)
        );
    }
    if s.steps_mixed_at_fold > 0 {
        println!(
            "{} steps balanced across a fold of a high spot's film (held open or collapsed onto its asperities) by mixing the two, the load jumping by up to {} % there (docs/model.md §9)",
            s.steps_mixed_at_fold,
            sig(100.0 * s.max_fold_jump_fraction, 2)
        );
    }
    println!(
        "{} cycles ({}), {} steps, {:.1} force-balance iterations per step, {:.3} s",
        s.cycles,
        s.periodicity_text(),
        s.steps,
        s.mean_balance_iterations,
        s.wall_time_s
    );
}

/// `part / whole`, 0 where the whole is not positive (no gas went that way).
fn share(part: f64, whole: f64) -> f64 {
    if whole > 0.0 {
        part / whole
    } else {
        0.0
    }
}
