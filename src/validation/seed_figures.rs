//! ringlab's counterparts of the seed's figures, as SVG (units in the axis
//! labels, a legend on every chart): Fig. 3 (motored min film, friction and
//! power of the three models), Fig. 4 (motored mean |friction| over three
//! crank windows), Figs. 6–7 (fired, model iii: min film, ring deflection at
//! the min film, friction and power at 3000–6000 rpm), Fig. 8 (friction and
//! gas power against speed) and Fig. 9 (ring strain energy and its rate).

use super::campaign::{find_model, Campaign, CaseResult, MODELS};
use super::headline::{
    mean_strain_power_w, model_label, DEFLECTION_FLOOR_M, STRAIN_ENERGY_FLOOR_J,
};
use crate::figures::{bar_chart, line_chart, BarGroup, Series};
use crate::model::{Frame, ModelKind};

const X_LABEL: &str = "crank angle (deg, 0 = firing TDC)";
const X_RANGE: (f64, f64) = (-360.0, 360.0);

fn series(label: String, frames: &[Frame], y: impl Fn(&Frame) -> f64) -> Series {
    Series {
        label,
        points: frames.iter().map(|f| (f.crank_deg, y(f))).collect(),
    }
}

fn lambda_lines(sigma_m: f64) -> Vec<(f64, String)> {
    vec![
        (3.0 * sigma_m * 1e6, "λ = 3 (mixed below)".into()),
        (sigma_m * 1e6, "λ = 1 (boundary below)".into()),
    ]
}

fn speed_label(c: &CaseResult) -> String {
    format!("{:.0} rpm", c.speed_rpm)
}

/// Renames a series drawn exactly under a later one (curves equal to 0.1 %
/// of the plotted range), so the legend says why it cannot be seen.
fn mark_hidden(v: &mut [Series]) {
    let span = v
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|y| y.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, y| {
            (a.0.min(y), a.1.max(y))
        });
    let tol = 1e-3 * (span.1 - span.0).abs();
    for i in 0..v.len() {
        for j in (i + 1)..v.len() {
            let same = v[i].points.len() == v[j].points.len()
                && v[i]
                    .points
                    .iter()
                    .zip(&v[j].points)
                    .all(|(a, b)| !(a.1 - b.1).abs().is_nan() && (a.1 - b.1).abs() <= tol);
            if same {
                let under = v[j].label.clone();
                v[i].label = format!("{} (hidden under {under}: the same)", v[i].label);
                break;
            }
        }
    }
}

/// A chart against crank angle over the whole cycle, as (file stem, SVG).
/// Said in a figure's title when its quantity is zero to round-off (the
/// values are then drawn as zero, not as magnified noise).
/// (The load is the same all round the ring, so it does not bend.)
const UNIFORM_NOTE: &str = " — zero (uniform load: no bending)";

/// Whether every finite value is below `floor` in magnitude (the quantity
/// is then zero to round-off).
fn round_off(values: impl IntoIterator<Item = f64>, floor: f64) -> bool {
    values
        .into_iter()
        .all(|v| !v.is_finite() || v.abs() < floor)
}

/// Finite values set to zero.
fn zero_finite<'a>(values: impl IntoIterator<Item = &'a mut f64>) {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .for_each(|v| *v = 0.0);
}

fn crank_chart(
    name: &str,
    title: &str,
    y_label: &str,
    series: &[Series],
    hlines: &[(f64, String)],
) -> (String, String) {
    (
        name.into(),
        line_chart(title, X_LABEL, y_label, series, X_RANGE, hlines),
    )
}

/// One value per model of one preset's cases (NaN where a model is absent).
fn model_values(
    row: &[CaseResult],
    models: &[ModelKind],
    value: impl Fn(&CaseResult) -> f64,
) -> Vec<f64> {
    models
        .iter()
        .map(|m| find_model(row, *m).map_or(f64::NAN, &value))
        .collect()
}

/// Every figure of the campaign as (file stem, SVG text).
pub fn seed_figures(c: &Campaign) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let zero_line = [(0.0, String::new())];
    let sigma = c.motored.first().map_or(f64::NAN, |x| x.sigma_m);
    let mot = |y: &dyn Fn(&Frame) -> f64| -> Vec<Series> {
        let mut v: Vec<Series> = c
            .motored
            .iter()
            .map(|x| series(model_label(x.model).into(), &x.result.frames, y))
            .collect();
        mark_hidden(&mut v);
        v
    };
    out.push(crank_chart(
        "fig3a_motored_min_film",
        "Motored: smallest film thickness (seed Fig. 3a)",
        "minimum film thickness (µm)",
        &mot(&|f| f.h_min_m * 1e6),
        &lambda_lines(sigma),
    ));
    out.push(crank_chart(
        "fig3b_motored_friction",
        "Motored: ring friction, positive towards the crankcase (seed Fig. 3b)",
        "friction force (N)",
        &mot(&|f| f.friction_total_n),
        &zero_line,
    ));
    out.push(crank_chart(
        "fig3c_motored_power",
        "Motored: friction power loss (seed Fig. 3c)",
        "friction power (W)",
        &mot(&|f| f.power_friction_w),
        &[],
    ));
    let windows = ["−45…45°", "−45…0° (compression)", "0…45° (expansion)"];
    let groups: Vec<BarGroup> = windows
        .iter()
        .enumerate()
        .map(|(i, w)| BarGroup {
            label: (*w).into(),
            values: c
                .motored
                .iter()
                .map(|x| {
                    let s = &x.result.summary;
                    [
                        s.mean_abs_friction_m45_45_N,
                        s.mean_abs_friction_m45_0_N,
                        s.mean_abs_friction_0_45_N,
                    ][i]
                })
                .collect(),
        })
        .collect();
    let labels: Vec<String> = c
        .motored
        .iter()
        .map(|x| model_label(x.model).into())
        .collect();
    out.push((
        "fig4_motored_mean_friction".into(),
        bar_chart(
            "Motored: mean |friction| near firing TDC (seed Fig. 4)",
            "crank-angle window",
            "mean |friction| (N)",
            &labels,
            &groups,
        ),
    ));
    let full = c.fired_model(ModelKind::Blowby);
    let sigma_f = full.first().map_or(sigma, |x| x.sigma_m);
    let fired = |y: &dyn Fn(&Frame) -> f64| -> Vec<Series> {
        full.iter()
            .map(|x| series(speed_label(x), &x.result.frames, y))
            .collect()
    };
    out.push(crank_chart(
        "fig6a_fired_min_film",
        "Fired, model (iii): smallest film thickness (seed Fig. 6a)",
        "minimum film thickness (µm)",
        &fired(&|f| f.h_min_m * 1e6),
        &lambda_lines(sigma_f),
    ));
    let mut deflection = fired(&|f| f.deflection_at_hmin_m * 1e9);
    let mut title =
        "Fired, model (iii): ring deflection Δ at the smallest film (seed Fig. 6b)".to_string();
    let ys = deflection.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    if round_off(ys, DEFLECTION_FLOOR_M * 1e9) {
        zero_finite(
            deflection
                .iter_mut()
                .flat_map(|s| s.points.iter_mut().map(|p| &mut p.1)),
        );
        title.push_str(UNIFORM_NOTE);
    }
    out.push(crank_chart(
        "fig6b_fired_deflection",
        &title,
        "deflection Δ (nm, + away from the liner)",
        &deflection,
        &zero_line,
    ));
    out.push(crank_chart(
        "fig7a_fired_friction",
        "Fired, model (iii): ring friction, positive towards the crankcase (seed Fig. 7a)",
        "friction force (N)",
        &fired(&|f| f.friction_total_n),
        &zero_line,
    ));
    out.push(crank_chart(
        "fig7b_fired_power",
        "Fired, model (iii): friction power loss (seed Fig. 7b)",
        "friction power (W)",
        &fired(&|f| f.power_friction_w),
        &[],
    ));
    let speed_groups = |vals: &dyn Fn(&[CaseResult]) -> Vec<f64>| -> Vec<BarGroup> {
        c.fired
            .iter()
            .filter_map(|row| {
                row.first().map(|x| BarGroup {
                    label: speed_label(x),
                    values: vals(row),
                })
            })
            .collect()
    };
    let labels_of = |models: &[ModelKind]| -> Vec<String> {
        models.iter().map(|m| model_label(*m).into()).collect()
    };
    out.push((
        "fig8a_friction_power_vs_speed".into(),
        bar_chart(
            "Fired: cycle-mean friction power loss (seed Fig. 8a)",
            "engine speed",
            "mean friction power (W)",
            &labels_of(&MODELS),
            &speed_groups(&|row| {
                model_values(row, &MODELS, |x| x.result.summary.mean_power_friction_W)
            }),
        ),
    ));
    out.push((
        "fig8b_gas_power_vs_speed".into(),
        bar_chart(
            "Fired, model (iii): cycle-mean gas and friction power loss (seed Fig. 8b)",
            "engine speed",
            "mean power loss (W)",
            &["gas (blow-by)".into(), "friction".into()],
            &speed_groups(&|row| {
                find_model(row, ModelKind::Blowby).map_or(vec![f64::NAN; 2], |x| {
                    vec![
                        x.result.summary.mean_power_gas_W,
                        x.result.summary.mean_power_friction_W,
                    ]
                })
            }),
        ),
    ));
    let flex_models = [ModelKind::Flexible, ModelKind::Blowby];
    // Both strain figures are zero to round-off when the energy is.
    let mut energy = speed_groups(&|row| {
        model_values(row, &flex_models, |x| {
            x.result.summary.mean_strain_energy_J * 1e9
        })
    });
    let mut power = speed_groups(&|row| {
        model_values(row, &flex_models, |x| {
            mean_strain_power_w(&x.result.frames) * 1e6
        })
    });
    let mut title_a = "Fired: cycle-mean ring in-plane strain energy (seed Fig. 9a)".to_string();
    let mut title_b =
        "Fired: cycle-mean |dU/dt| of the ring strain energy (seed Fig. 9b)".to_string();
    let es = energy.iter().flat_map(|g| g.values.iter().copied());
    if round_off(es, STRAIN_ENERGY_FLOOR_J * 1e9) {
        zero_finite(
            energy
                .iter_mut()
                .chain(power.iter_mut())
                .flat_map(|g| g.values.iter_mut()),
        );
        title_a.push_str(UNIFORM_NOTE);
        title_b.push_str(UNIFORM_NOTE);
    }
    out.push((
        "fig9a_strain_energy_vs_speed".into(),
        bar_chart(
            &title_a,
            "engine speed",
            "mean strain energy (nJ)",
            &labels_of(&flex_models),
            &energy,
        ),
    ));
    out.push((
        "fig9b_strain_power_vs_speed".into(),
        bar_chart(
            &title_b,
            "engine speed",
            "mean |dU/dt| (µW)",
            &labels_of(&flex_models),
            &power,
        ),
    ));
    out
}
