//! `ringlab._ringlab`: the compiled core of the Python package (the
//! package's `ringlab/__init__.py` wraps it). Each function takes a preset
//! path or TOML text and `key=value` overrides exactly as the command line
//! does, and raises `ringlab.RinglabError` with the message the command
//! line prints. The solver runs with the GIL released, in slices of steps
//! between which Ctrl-C (a pending Python signal) cancels it.

use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use ringlab::model::{CycleResult, CycleStepper, FieldCapture, Params, StepStatus};
use ringlab::output::{columns_for, summary_json};
use ringlab::preset::{load_preset, parse_preset, to_params, LoadedPreset};
use std::path::PathBuf;

pyo3::create_exception!(
    _ringlab,
    RinglabError,
    PyException,
    "A bad preset, key or value, or a run that cannot go on: the message the command line prints."
);

/// Steps between checks for Ctrl-C (about 5–300 ms of solving).
const STEPS_PER_SLICE: usize = 50;

fn err(e: impl std::fmt::Display) -> PyErr {
    RinglabError::new_err(e.to_string())
}

/// The preset from a path, or from TOML text when `is_text` (data files it
/// names are then read relative to `base_dir`), with the overrides.
fn loaded(
    preset: &str,
    is_text: bool,
    base_dir: Option<&str>,
    sets: &[String],
) -> PyResult<LoadedPreset> {
    if is_text {
        let dir = PathBuf::from(base_dir.unwrap_or("."));
        parse_preset("<preset dict>", preset, dir, sets).map_err(err)
    } else {
        load_preset(preset, sets).map_err(err)
    }
}

fn params_of(
    preset: &str,
    is_text: bool,
    base_dir: Option<&str>,
    sets: &[String],
) -> PyResult<Params> {
    let lp = loaded(preset, is_text, base_dir, sets)?;
    to_params(&lp).map_err(err)
}

/// Runs the stepper to the end with the GIL released, checking for
/// signals (Ctrl-C) between slices.
fn solve(py: Python<'_>, mut stepper: CycleStepper) -> PyResult<CycleResult> {
    loop {
        let finished = py.allow_threads(|| -> Result<bool, String> {
            for _ in 0..STEPS_PER_SLICE {
                match stepper.step().map_err(|e| e.to_string())? {
                    StepStatus::Finished => return Ok(true),
                    StepStatus::Stepped | StepStatus::CycleDone { .. } => {}
                }
            }
            Ok(false)
        });
        match finished {
            Ok(true) => break,
            Ok(false) => py.check_signals()?,
            Err(e) => return Err(RinglabError::new_err(e)),
        }
    }
    stepper
        .into_result()
        .ok_or_else(|| RinglabError::new_err("the solver finished without a result"))
}

/// What [`run`] returns: (summary.json text, cycle.csv column names, the
/// columns, fields.csv text or None).
type RunOutput = (String, Vec<String>, Vec<Vec<f64>>, Option<String>);

/// The modes of [`modes`]: (frequencies Hz, kinds, station angles °,
/// radial shapes, tangential shapes).
type ModesOutput = (
    Vec<f64>,
    Vec<String>,
    Vec<f64>,
    Vec<Vec<f64>>,
    Vec<Vec<f64>>,
);

/// Runs one case. Returns (summary.json text, column names, columns,
/// fields.csv text or None). `fields`: None, "all" or a list of crank
/// angles (°) whose film fields to keep.
#[pyfunction]
#[pyo3(signature = (preset, sets, is_text=false, base_dir=None, fields=None))]
fn run(
    py: Python<'_>,
    preset: &str,
    sets: Vec<String>,
    is_text: bool,
    base_dir: Option<&str>,
    fields: Option<Vec<f64>>,
) -> PyResult<RunOutput> {
    let params = params_of(preset, is_text, base_dir, &sets)?;
    let model = params.model;
    let mut stepper = CycleStepper::new(params).map_err(err)?;
    let capture = fields.as_ref().map(|a| {
        if a.iter().any(|v| v.is_nan()) {
            FieldCapture::All
        } else {
            FieldCapture::At(a.clone())
        }
    });
    if let Some(c) = capture {
        stepper.set_field_capture(c);
    }
    let t0 = std::time::Instant::now();
    let mut result = solve(py, stepper)?;
    result.summary.wall_time_s = t0.elapsed().as_secs_f64();
    let cols: Vec<_> = columns_for(model, &result.frames).collect();
    let names = cols.iter().map(|c| c.name.to_string()).collect();
    let values = cols
        .iter()
        .map(|c| result.frames.iter().map(|f| (c.get)(f)).collect())
        .collect();
    let fields_csv = fields.map(|_| ringlab::output::fields_csv(&result));
    Ok((summary_json(&result.summary), names, values, fields_csv))
}

/// Runs many cases (each a list of overrides) in parallel on all cores,
/// with the GIL released; returns each case's summary.json text, or the
/// first failure's message (naming the case).
#[pyfunction]
#[pyo3(signature = (preset, cases, is_text=false, base_dir=None))]
fn run_many(
    py: Python<'_>,
    preset: &str,
    cases: Vec<Vec<String>>,
    is_text: bool,
    base_dir: Option<&str>,
) -> PyResult<Vec<String>> {
    use rayon::prelude::*;
    // Validate every case before running any, as `ringlab sweep` does.
    let params = cases
        .iter()
        .map(|sets| params_of(preset, is_text, base_dir, sets))
        .collect::<PyResult<Vec<_>>>()?;
    let out: Result<Vec<String>, String> = py.allow_threads(|| {
        params
            .into_par_iter()
            .zip(cases.par_iter())
            .map(|(p, sets)| {
                let t0 = std::time::Instant::now();
                let mut r = ringlab::model::solve(p)
                    .map_err(|e| format!("case {}: {e}", sets.join(" ")))?;
                r.summary.wall_time_s = t0.elapsed().as_secs_f64();
                Ok(summary_json(&r.summary))
            })
            .collect()
    });
    out.map_err(RinglabError::new_err)
}

/// The preset file as JSON text (its TOML tables as objects), after the
/// overrides; the same checks as the command line.
#[pyfunction]
#[pyo3(signature = (preset, sets, is_text=false, base_dir=None))]
fn preset_json(
    preset: &str,
    sets: Vec<String>,
    is_text: bool,
    base_dir: Option<&str>,
) -> PyResult<String> {
    let lp = loaded(preset, is_text, base_dir, &sets)?;
    to_params(&lp).map_err(err)?;
    let value = toml::Value::try_from(&lp.file).map_err(err)?;
    serde_json::to_string(&value).map_err(err)
}

/// TOML text from a preset given as JSON text (a dict from
/// [`preset_json`], edited).
#[pyfunction]
fn toml_from_json(json: &str) -> PyResult<String> {
    let value: toml::Value = serde_json::from_str(json).map_err(err)?;
    toml::to_string(&value).map_err(err)
}

/// The installed ring's in-plane modes: (frequencies Hz, kinds, station
/// angles °, radial shapes, tangential shapes).
#[pyfunction]
#[pyo3(signature = (preset, sets, count=8, is_text=false, base_dir=None))]
fn modes(
    preset: &str,
    sets: Vec<String>,
    count: usize,
    is_text: bool,
    base_dir: Option<&str>,
) -> PyResult<ModesOutput> {
    if count == 0 || count > 200 {
        return Err(err(format!(
            "--count {count} is out of range: allowed 1 … 200"
        )));
    }
    let params = params_of(preset, is_text, base_dir, &sets)?;
    let model = ringlab::model::flexible::ring_model(&params).map_err(err)?;
    let set = model
        .lowest_modes(count)
        .map_err(|e| err(format!("ring modes: {e}")))?;
    let theta = model.stations().iter().map(|t| t.to_degrees()).collect();
    let mut f = Vec::new();
    let mut kinds = Vec::new();
    let mut u = Vec::new();
    let mut w = Vec::new();
    for i in 0..set.len() {
        f.push(set.frequency_hz(i).unwrap_or(f64::NAN));
        kinds.push(match set.kind(i) {
            Some(ringlab::physics::ring::ModeKind::Rigid(_)) => "rigid body".to_string(),
            _ => "flexible".to_string(),
        });
        u.push(set.radial_shape(i).unwrap_or_default());
        w.push(set.tangential_shape(i).unwrap_or_default());
    }
    Ok((f, kinds, theta, u, w))
}

/// `ringlab conform` into `out_dir` (its files: conform.csv, .json, .svg,
/// .png), the command line's own code and messages.
#[pyfunction]
#[pyo3(signature = (preset, sets, out_dir, z_mm=None, back_pressure_bar=None))]
fn conform(
    py: Python<'_>,
    preset: &str,
    sets: Vec<String>,
    out_dir: &str,
    z_mm: Option<f64>,
    back_pressure_bar: Option<f64>,
) -> PyResult<()> {
    let mut args: Vec<String> = vec!["ringlab".into(), "conform".into(), preset.into()];
    for s in sets {
        args.push("--set".into());
        args.push(s);
    }
    if let Some(z) = z_mm {
        args.extend(["--z-mm".into(), z.to_string()]);
    }
    if let Some(p) = back_pressure_bar {
        args.extend(["--back-pressure-bar".into(), p.to_string()]);
    }
    args.extend(["--out".into(), out_dir.into()]);
    py.allow_threads(|| ringlab::cli::run_cli(args.iter().map(std::ffi::OsString::from)))
        .map_err(|e| RinglabError::new_err(format!("{e:#}")))
}

/// The summary columns of `ringlab sweep`'s sweep.csv, after the keys.
#[pyfunction]
fn sweep_columns() -> Vec<&'static str> {
    ringlab::cli::SWEEP_SUMMARY_COLUMNS.to_vec()
}

#[pymodule]
fn _ringlab(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("RinglabError", m.py().get_type::<RinglabError>())?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(run_many, m)?)?;
    m.add_function(wrap_pyfunction!(preset_json, m)?)?;
    m.add_function(wrap_pyfunction!(toml_from_json, m)?)?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add_function(wrap_pyfunction!(conform, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_columns, m)?)?;
    Ok(())
}
