//! The 3D ring tab: its controls, the mouse (orbit, pan, zoom), the paint
//! callback, and what egui draws over the image (colour bar, the end gap's
//! label, captions). Without a wgpu render state it says so and draws
//! nothing else.

use super::camera::OrbitCamera;
use super::mesh::Mesh;
use super::render::{Ring3dCallback, SceneFrame};
use super::scene::{self, ColourBy, DrawnRing, Scale};
use crate::app::run::run_result::RunResult;
use crate::app::views::colormap::viridis;
use crate::app::views::modes::ModesData;
use crate::app::views::timeline::{nearest_index, stroke_name};
use crate::model::{ModelKind, Params};
use eframe::egui_wgpu;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};
use std::sync::{Arc, Weak};

/// What the view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Show {
    /// The run at the timeline's angle.
    #[default]
    Run,
    /// A natural mode shape, animated.
    Mode,
}

/// The data the view reads (it computes nothing but meshes).
pub struct Ring3dData<'a> {
    /// The last complete run.
    pub run: Option<&'a Arc<RunResult>>,
    /// The edited parameters (the ring of the modes).
    pub params: Option<&'a Params>,
    /// The modes of the edited parameters.
    pub modes: Option<&'a Result<ModesData, String>>,
    /// The timeline's crank angle (°).
    pub angle_deg: f64,
    /// Time (s), for the mode animation.
    pub time_s: f64,
    /// A new run is being computed (the view shows the last finished one).
    pub running: bool,
}

/// The run and the exaggeration a cached liner was built for.
type LinerKey = (Weak<RunResult>, u64);

/// A built scene: ring mesh, drawn ring, two caption lines, legend.
type Built = (Arc<Mesh>, DrawnRing, [String; 2], Option<(ColourBy, Scale)>);

/// What a cached ring mesh was built from. The run is held weakly, so its
/// address cannot be reused by a later run while the key exists.
#[derive(Debug, Clone)]
struct RunKey {
    run: Weak<RunResult>,
    field: usize,
    exaggeration: u64,
    by: ColourBy,
    cycle_scale: bool,
}

impl RunKey {
    fn same(&self, o: &Self) -> bool {
        Weak::ptr_eq(&self.run, &o.run)
            && (self.field, self.exaggeration, self.by, self.cycle_scale)
                == (o.field, o.exaggeration, o.by, o.cycle_scale)
    }
}

/// State of the 3D ring tab.
#[derive(Debug, Clone)]
pub struct Ring3dView {
    /// The renderer was installed (a wgpu render state exists).
    pub gpu: bool,
    /// The camera.
    pub camera: OrbitCamera,
    /// Colour the face by pressure or film.
    pub colour_by: ColourBy,
    /// One colour scale for the whole cycle (else this angle's range).
    pub cycle_scale: bool,
    /// Run or mode.
    pub show: Show,
    /// The animated mode.
    pub mode: usize,
    /// Mode amplitude (bore radii at the largest |u, w|).
    pub mode_amplitude: f64,
    run_cache: Option<(RunKey, Arc<Mesh>, Scale)>,
    liner_cache: Option<(LinerKey, Arc<Mesh>)>,
}

impl Default for Ring3dView {
    fn default() -> Self {
        Self {
            gpu: false,
            camera: OrbitCamera::overview(),
            colour_by: ColourBy::Pressure,
            cycle_scale: false,
            show: Show::Run,
            mode: 3,
            mode_amplitude: 0.08,
            run_cache: None,
            liner_cache: None,
        }
    }
}

/// Visual rate of the mode animation (Hz): the true frequencies are far
/// too fast to watch.
const MODE_SHOWN_HZ: f64 = 0.5;

fn fmt_value(v: f64) -> String {
    let a = v.abs();
    if a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else if a >= 0.1 || a == 0.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

impl Ring3dView {
    /// Shows mode `i` animated (the Modes tab's "Animate in 3D").
    pub fn animate_mode(&mut self, i: usize) {
        self.show = Show::Mode;
        self.mode = i;
    }

    /// Whether the view animates by itself (a mode shape).
    pub fn animating(&self) -> bool {
        self.gpu && self.show == Show::Mode
    }

    /// The tab. `exaggeration` is the deflection factor shared with the
    /// Ring & film tab.
    pub fn ui(&mut self, ui: &mut egui::Ui, data: Ring3dData<'_>, exaggeration: &mut f64) {
        self.controls(ui, &data, exaggeration);
        let avail = ui.available_rect_before_wrap().intersect(ui.clip_rect());
        let size = avail.size().max(Vec2::new(200.0, 150.0));
        let (rect, resp) = ui.allocate_exact_size(size, Sense::click_and_drag());
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
        let text = ui.visuals().text_color();
        let weak = ui.visuals().weak_text_color();
        if !self.gpu {
            painter.text(
                rect.center(),
                Align2::CENTER_CENTER,
                "The 3D view needs a wgpu renderer (GPU, or WebGL2 in a browser); none is available here.\nEvery other tab works.",
                FontId::proportional(14.0),
                text,
            );
            return;
        }
        self.mouse(ui, &resp, rect);
        let built = match self.show {
            Show::Run => self.run_scene(&data, *exaggeration),
            Show::Mode => self.mode_scene(&data),
        };
        let (ring_mesh, drawn, mut caption, legend) = match built {
            Ok(b) => b,
            Err(msg) => {
                painter.text(
                    rect.center(),
                    Align2::CENTER_CENTER,
                    msg,
                    FontId::proportional(14.0),
                    text,
                );
                return;
            }
        };
        if self.show == Show::Run && data.running {
            caption[1].push_str(" · a new run is in progress: this is the last finished one");
        }
        // the free modes do not involve the liner: the ring is shown alone
        let liner = match self.show {
            Show::Run => self.liner(data.run, *exaggeration),
            Show::Mode => Arc::new(Mesh::default()),
        };
        let bg = ui.visuals().extreme_bg_color;
        let ppp = ui.ctx().pixels_per_point();
        let size_px = [
            (rect.width() * ppp).round().max(1.0) as u32,
            (rect.height() * ppp).round().max(1.0) as u32,
        ];
        let gap = ring_mesh.anchor.unwrap_or(drawn.gap_point());
        painter.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            Ring3dCallback {
                key: resp.id.value(),
                scene: SceneFrame {
                    ring: ring_mesh,
                    liner,
                    camera: self.camera,
                    background: [bg.r(), bg.g(), bg.b()],
                },
                size_px,
            },
        ));
        self.overlay(
            &painter, rect, &drawn, gap, &caption, legend, text, weak, bg,
        );
    }

    fn controls(&mut self, ui: &mut egui::Ui, data: &Ring3dData<'_>, exaggeration: &mut f64) {
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.show, Show::Run, "Run at the timeline angle")
                .on_hover_text("the ring of the last run, following the timeline");
            ui.selectable_value(&mut self.show, Show::Mode, "Mode shape")
                .on_hover_text("a natural mode of the ring, animated");
            ui.separator();
            if ui
                .button("Reset view")
                .on_hover_text("the ring from above the end gap's side (or double-click the view)")
                .clicked()
            {
                self.camera = OrbitCamera::overview();
            }
            if ui.button("Whole ring").clicked() {
                self.camera = OrbitCamera::whole();
            }
            if ui
                .button("Face close-up")
                .on_hover_text("look at the ring face beside the end gap")
                .clicked()
            {
                self.camera = OrbitCamera::face_closeup(0.35);
            }
        });
        ui.horizontal(|ui| match self.show {
            Show::Run => {
                ui.label("Face colour:");
                ui.radio_value(&mut self.colour_by, ColourBy::Pressure, "film pressure");
                ui.radio_value(&mut self.colour_by, ColourBy::Film, "film thickness");
                ui.checkbox(&mut self.cycle_scale, "Whole-cycle scale")
                    .on_hover_text("one colour scale for the whole cycle; off: this angle's range");
                ui.add(
                    egui::Slider::new(exaggeration, 10.0..=100000.0)
                        .logarithmic(true)
                        .text("Deflection ×"),
                );
            }
            Show::Mode => {
                let n = match data.modes {
                    Some(Ok(m)) => m.freq_hz.len(),
                    _ => 0,
                };
                if n > 0 {
                    self.mode = self.mode.min(n - 1);
                    ui.add(egui::Slider::new(&mut self.mode, 0..=n - 1).text("Mode"));
                }
                ui.add(
                    egui::Slider::new(&mut self.mode_amplitude, 0.01..=0.3)
                        .text("Amplitude (bore radii)"),
                );
            }
        });
    }

    fn mouse(&mut self, ui: &egui::Ui, resp: &egui::Response, rect: Rect) {
        let shift = ui.input(|i| i.modifiers.shift);
        let d = resp.drag_delta();
        if resp.dragged_by(egui::PointerButton::Secondary)
            || resp.dragged_by(egui::PointerButton::Middle)
            || (resp.dragged_by(egui::PointerButton::Primary) && shift)
        {
            self.camera.pan(d.x, d.y, rect.height());
        } else if resp.dragged_by(egui::PointerButton::Primary) {
            self.camera.orbit(d.x, d.y);
        }
        if resp.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.camera.zoom(scroll);
            }
        }
        if resp.double_clicked() {
            self.camera = OrbitCamera::overview();
        }
    }

    fn liner(&mut self, run: Option<&Arc<RunResult>>, exaggeration: f64) -> Arc<Mesh> {
        let key = (
            run.map(Arc::downgrade).unwrap_or_default(),
            exaggeration.to_bits(),
        );
        if let Some(((w, e), m)) = &self.liner_cache {
            if Weak::ptr_eq(w, &key.0) && *e == key.1 {
                return m.clone();
            }
        }
        let m = Arc::new(scene::liner(run.map(|r| &r.params), exaggeration));
        self.liner_cache = Some((key, m.clone()));
        m
    }

    fn run_scene(&mut self, data: &Ring3dData<'_>, exaggeration: f64) -> Result<Built, String> {
        let Some(run) = data.run else {
            return Err(if data.running {
                "Running: the ring appears when the first run is done.".into()
            } else {
                "No result yet: press Run.".into()
            });
        };
        let r = &run.result;
        let Some(fi) = nearest_index(r.fields.iter().map(|f| f.crank_deg), data.angle_deg) else {
            return Err("This run has no fields captured.".into());
        };
        let field = &r.fields[fi];
        let drawn = DrawnRing::new(&run.params, &r.nodes_x_m);
        let key = RunKey {
            run: Arc::downgrade(run),
            field: fi,
            exaggeration: exaggeration.to_bits(),
            by: self.colour_by,
            cycle_scale: self.cycle_scale,
        };
        let (mesh, scale) = match &self.run_cache {
            Some((k, m, s)) if k.same(&key) => (m.clone(), *s),
            _ => {
                let scale = if self.cycle_scale {
                    Scale::of(self.colour_by, &r.fields)
                } else {
                    Scale::of(self.colour_by, [field])
                };
                let m = Arc::new(scene::run_ring(
                    &drawn,
                    field,
                    &r.stations_theta_rad,
                    self.colour_by,
                    scale,
                    exaggeration,
                ));
                self.run_cache = Some((key, m.clone(), scale));
                (m, scale)
            }
        };
        let max_d = field
            .deflection_m
            .iter()
            .fold(0.0f64, |m, d| m.max((*d as f64).abs()));
        let model = match run.params.model {
            ModelKind::Rigid => {
                "rigid ring (model i): Δ = 0, the 1D film repeated round the ring".to_string()
            }
            k => format!(
                "{} ring: deflection Δ(θ) × {exaggeration:.0} (max |Δ| = {:.3} µm)",
                if k == ModelKind::Blowby {
                    "blow-by, flexible"
                } else {
                    "flexible"
                },
                max_d * 1e6
            ),
        };
        let caption = [
            format!(
                "φ = {:.0}° ({} stroke) · {}",
                field.crank_deg,
                stroke_name(field.crank_deg),
                model
            ),
            format!(
                "true cross-section {:.2} × {:.2} mm; face barrel × {:.0}{}",
                run.params.ring.radial_thickness_m * 1e3,
                run.params.ring.face_width_m * 1e3,
                drawn.profile_factor,
                if run.params.bore_out_of_round() {
                    format!("; bore out of round × {exaggeration:.0}")
                } else {
                    String::new()
                }
            ),
        ];
        Ok((mesh, drawn, caption, Some((self.colour_by, scale))))
    }

    fn mode_scene(&mut self, data: &Ring3dData<'_>) -> Result<Built, String> {
        let Some(p) = data.params else {
            return Err("Fix the parameters to see the ring's modes.".into());
        };
        let m = match data.modes {
            Some(Ok(m)) => m,
            Some(Err(e)) => return Err(e.clone()),
            None => return Err("Fix the parameters to see the ring's modes.".into()),
        };
        let i = self.mode.min(m.freq_hz.len().saturating_sub(1));
        let drawn = DrawnRing::new(p, &[]);
        let phase = (data.time_s * std::f64::consts::TAU * MODE_SHOWN_HZ).sin();
        let mesh = Arc::new(scene::mode_ring(&drawn, m, i, self.mode_amplitude * phase));
        let caption = [
            format!(
                "mode {i}: {:.1} Hz ({}), shown slowed to {MODE_SHOWN_HZ} Hz",
                m.freq_hz.get(i).copied().unwrap_or(f64::NAN),
                m.kind.get(i).copied().unwrap_or("")
            ),
            format!(
                "shape A·sin(ωt)·(u, w), A = {:.2} bore radii at the largest |u, w|; the ring alone (free modes, no liner)",
                self.mode_amplitude
            ),
        ];
        Ok((mesh, drawn, caption, None))
    }

    #[allow(clippy::too_many_arguments)]
    fn overlay(
        &self,
        painter: &egui::Painter,
        rect: Rect,
        drawn: &DrawnRing,
        gap: [f32; 3],
        caption: &[String; 2],
        legend: Option<(ColourBy, Scale)>,
        text: Color32,
        weak: Color32,
        bg: Color32,
    ) {
        let font = FontId::proportional(12.0);
        for (k, line) in caption.iter().enumerate() {
            painter.text(
                rect.left_top() + Vec2::new(8.0, 6.0 + 16.0 * k as f32),
                Align2::LEFT_TOP,
                line,
                font.clone(),
                if k == 0 { text } else { weak },
            );
        }
        let hint = if self.camera.distance > 1.0 && legend.is_some() {
            "the face is only a millimetre or so wide: scroll to zoom in, or Face close-up, to read its colours\n"
        } else {
            ""
        };
        painter.text(
            rect.left_bottom() + Vec2::new(8.0, -6.0),
            Align2::LEFT_BOTTOM,
            format!("{hint}drag: orbit · right/middle or shift-drag: pan · scroll: zoom · double-click: reset"),
            FontId::proportional(11.0),
            weak,
        );
        let aspect = rect.width() / rect.height().max(1.0);
        let gap_col = Color32::from_rgb(214, 39, 40);
        if let Some(f) = self.camera.project(aspect, gap) {
            let at = rect.min + Vec2::new(f[0] * rect.width(), f[1] * rect.height());
            if rect.shrink(4.0).contains(at) {
                let label = at + Vec2::new(24.0, -34.0);
                painter.line_segment(
                    [label + Vec2::new(-2.0, 6.0), at],
                    Stroke::new(1.5, gap_col),
                );
                painter.text(
                    label,
                    Align2::LEFT_BOTTOM,
                    format!(
                        "end gap {:.2} mm (drawn × {:.0})",
                        drawn.gap_m * 1e3,
                        drawn.gap_factor
                    ),
                    font.clone(),
                    gap_col,
                );
            }
        }
        if let Some((by, scale)) = legend {
            colour_bar(painter, rect, by, scale, text, bg);
        }
    }
}

fn colour_bar(
    painter: &egui::Painter,
    rect: Rect,
    by: ColourBy,
    scale: Scale,
    text: Color32,
    bg: Color32,
) {
    let h = (rect.height() * 0.5).clamp(80.0, 260.0);
    let bar = Rect::from_min_size(
        Pos2::new(rect.right() - 78.0, rect.center().y - 0.5 * h),
        Vec2::new(14.0, h),
    );
    let panel = Rect::from_min_max(
        Pos2::new(rect.right() - 150.0, bar.top() - 26.0),
        Pos2::new(rect.right() - 2.0, bar.bottom() + 26.0),
    );
    painter.rect_filled(panel, 4.0, bg.gamma_multiply(0.85));
    let n = 48;
    for k in 0..n {
        let t0 = k as f32 / n as f32;
        let slice = Rect::from_min_max(
            Pos2::new(bar.left(), bar.bottom() - (t0 + 1.0 / n as f32) * h - 0.5),
            Pos2::new(bar.right(), bar.bottom() - t0 * h),
        );
        painter.rect_filled(slice, 0.0, viridis((t0 + 0.5 / n as f32) as f64));
    }
    painter.rect_stroke(bar, 0.0, Stroke::new(1.0, text), egui::StrokeKind::Outside);
    for k in 0..=4 {
        let t = k as f64 / 4.0;
        let y = bar.bottom() - t as f32 * h;
        painter.line_segment(
            [Pos2::new(bar.right(), y), Pos2::new(bar.right() + 4.0, y)],
            Stroke::new(1.0, text),
        );
        painter.text(
            Pos2::new(bar.right() + 6.0, y),
            Align2::LEFT_CENTER,
            fmt_value(scale.lo + t * (scale.hi - scale.lo)),
            FontId::proportional(11.0),
            text,
        );
    }
    painter.text(
        Pos2::new(rect.right() - 8.0, bar.top() - 6.0),
        Align2::RIGHT_BOTTOM,
        format!("{} ({})", by.title(), by.unit()),
        FontId::proportional(12.0),
        text,
    );
    if by == ColourBy::Pressure {
        painter.text(
            Pos2::new(rect.right() - 8.0, bar.bottom() + 8.0),
            Align2::RIGHT_TOP,
            "grey: cavitated",
            FontId::proportional(11.0),
            text,
        );
    }
}
