//! The 3D ring view rendered headless through the same renderer the paint
//! callback uses (`Ring3dRenderer::prepare_view`), on the wgpu device
//! egui_kittest makes (`WGPU_BACKEND=gl`: Mesa llvmpipe in CI). The images
//! are read back and checked: ring coverage, the end gap as a break at its
//! projected screen position, and face colours that come from viridis with
//! the hot end where the pressure is highest. The PNGs are written to
//! target/ring3d/ (path printed). A kittest snapshot covers the whole tab
//! (tests/snapshots/ring3d_panel.png), and a harness test the Modes tab's
//! "Animate in 3D" button and the mouse (orbit, zoom, reset).

#![cfg(feature = "gui")]

mod gui_common;

use eframe::egui_wgpu::{self, wgpu};
use ringlab::app::views::colormap::viridis;
use ringlab::app::views::ring3d::camera::OrbitCamera;
use ringlab::app::views::ring3d::mesh::Mesh;
use ringlab::app::views::ring3d::render::{scene_samples, Ring3dRenderer, SceneFrame};
use ringlab::app::views::ring3d::scene::{self, ColourBy, DrawnRing, Scale};
use ringlab::model::{FieldFrame, Params};
use std::sync::Arc;

const BG: [u8; 3] = [10, 10, 10];

struct Image {
    w: u32,
    h: u32,
    rgba: Vec<u8>,
}

impl Image {
    fn px(&self, x: i64, y: i64) -> [u8; 3] {
        let x = x.clamp(0, self.w as i64 - 1) as usize;
        let y = y.clamp(0, self.h as i64 - 1) as usize;
        let k = 4 * (y * self.w as usize + x);
        [self.rgba[k], self.rgba[k + 1], self.rgba[k + 2]]
    }

    fn at(&self, f: [f32; 2]) -> (i64, i64) {
        ((f[0] * self.w as f32) as i64, (f[1] * self.h as f32) as i64)
    }

    fn save(&self, name: &str) {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/ring3d");
        std::fs::create_dir_all(&dir).expect("target/ring3d");
        let path = dir.join(format!("{name}.png"));
        let size = resvg::tiny_skia::IntSize::from_wh(self.w, self.h).expect("size");
        let pm = resvg::tiny_skia::Pixmap::from_vec(self.rgba.clone(), size).expect("pixmap");
        pm.save_png(&path).expect("png");
        println!("ring3d image: {}", path.display());
    }
}

fn diff(a: [u8; 3], b: [u8; 3]) -> i32 {
    (0..3)
        .map(|i| (a[i] as i32 - b[i] as i32).abs())
        .max()
        .unwrap_or(0)
}

/// The colour-map position t of a pixel, allowing for shading (a scale
/// factor), and the distance left: (t, residual).
fn viridis_fit(p: [u8; 3]) -> (f64, f64) {
    let p = p.map(|v| v as f64);
    (0..=200)
        .map(|k| {
            let t = k as f64 / 200.0;
            let c = viridis(t);
            let c = [c.r() as f64, c.g() as f64, c.b() as f64];
            let cc: f64 = c.iter().map(|v| v * v).sum();
            let s = ((0..3).map(|i| p[i] * c[i]).sum::<f64>() / cc).clamp(0.5, 1.3);
            let r = (0..3)
                .map(|i| (p[i] - s * c[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            (t, r)
        })
        .fold(
            (f64::NAN, f64::INFINITY),
            |a, b| if b.1 < a.1 { b } else { a },
        )
}

fn render_state() -> egui_wgpu::RenderState {
    egui_kittest::wgpu::create_render_state(
        egui_kittest::wgpu::default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    )
}

fn render(rs: &egui_wgpu::RenderState, frame: &SceneFrame, w: u32, h: u32) -> Image {
    let (device, queue) = (&rs.device, &rs.queue);
    let mut r = Ring3dRenderer::new(device, rs.target_format, 1, scene_samples(&rs.adapter));
    let mut enc = device.create_command_encoder(&Default::default());
    r.prepare_view(device, queue, &mut enc, 7, frame, [w, h]);
    let tex = r.view_texture(7).expect("the view's image");
    let bpr = (4 * w).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let buf = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: (bpr * h) as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    enc.copy_texture_to_buffer(
        tex.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buf,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(bpr),
                rows_per_image: None,
            },
        },
        wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([enc.finish()]);
    buf.slice(..).map_async(wgpu::MapMode::Read, |_| {});
    device
        .poll(wgpu::PollType::Wait {
            submission_index: None,
            timeout: Some(std::time::Duration::from_secs(60)),
        })
        .expect("GPU finished");
    let data = buf.slice(..).get_mapped_range().expect("mapped");
    let mut rgba = Vec::with_capacity((4 * w * h) as usize);
    for row in 0..h as usize {
        let start = row * bpr as usize;
        rgba.extend_from_slice(&data[start..start + 4 * w as usize]);
    }
    Image { w, h, rgba }
}

/// Mean time (ms) to render and finish one frame (no readback).
fn frame_ms(rs: &egui_wgpu::RenderState, frame: &SceneFrame, w: u32, h: u32, n: u32) -> f64 {
    let (device, queue) = (&rs.device, &rs.queue);
    let mut r = Ring3dRenderer::new(device, rs.target_format, 1, scene_samples(&rs.adapter));
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        let mut enc = device.create_command_encoder(&Default::default());
        r.prepare_view(device, queue, &mut enc, 7, frame, [w, h]);
        queue.submit([enc.finish()]);
        device
            .poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: Some(std::time::Duration::from_secs(60)),
            })
            .expect("GPU finished");
    }
    t0.elapsed().as_secs_f64() * 1e3 / n as f64
}

fn params() -> Params {
    gui_common::coarse_app()
        .editor
        .params()
        .cloned()
        .expect("default preset")
}

/// The θ (rad) the close-up looks at.
const TC: f64 = 0.9;

/// A synthetic field over 37 stations and 21 face nodes: p peaks at the
/// face centre and ramps from 0 at θ = TC − 0.1 to its top at TC + 0.1;
/// the ring does not deflect.
fn synthetic(p: &Params) -> (FieldFrame, Vec<f64>, Vec<f64>) {
    let b = p.ring.face_width_m;
    let nodes: Vec<f64> = (0..21).map(|i| -0.5 * b + b * i as f64 / 20.0).collect();
    let g = DrawnRing::new(p, &nodes).true_gap_rad;
    let stations: Vec<f64> = (0..721)
        .map(|j| 0.5 * g + (std::f64::consts::TAU - g) * j as f64 / 720.0)
        .collect();
    let mut pp = Vec::new();
    for &th in &stations {
        for &x in &nodes {
            let xi = 2.0 * x / b;
            pp.push((40e6 * (1.0 - xi * xi) * ramp(th)) as f32);
        }
    }
    let n = pp.len();
    let f = FieldFrame {
        crank_deg: 0.0,
        h_m: vec![1e-6; n],
        p_pa: pp,
        cavitated: vec![false; n],
        film_fraction: vec![1.0; n],
        starved: vec![false; n],
        liner_oil_m: Vec::new(),
        deflection_m: vec![0.0; stations.len()],
    };
    (f, nodes, stations)
}

/// The θ dependence of the synthetic field.
fn ramp(th: f64) -> f64 {
    ((th - (TC - 0.1)) / 0.2).clamp(0.0, 1.0)
}

fn frame(ring: Mesh, camera: OrbitCamera) -> SceneFrame {
    SceneFrame {
        ring: Arc::new(ring),
        liner: Arc::new(scene::liner(None, 1.0)),
        camera,
        background: BG,
    }
}

#[test]
fn ring_renders_with_gap_and_colour_map() {
    let rs = render_state();
    let p = params();
    let (field, nodes, stations) = synthetic(&p);
    let drawn = DrawnRing::new(&p, &nodes);
    let scale = Scale::of(ColourBy::Pressure, [&field]);
    let mesh = scene::run_ring(&drawn, &field, &stations, ColourBy::Pressure, scale, 2000.0);
    println!(
        "ring mesh: {} vertices, {} triangles; MSAA {}",
        mesh.vertices.len(),
        mesh.indices.len() / 3,
        scene_samples(&rs.adapter)
    );
    let (w, h) = (640u32, 400u32);
    let aspect = w as f32 / h as f32;

    // 1. the overview: coverage and the gap
    let cam = OrbitCamera::overview();
    let img = render(&rs, &frame(mesh.clone(), cam), w, h);
    img.save("overview");
    let drawn_px = img
        .rgba
        .chunks(4)
        .filter(|c| diff([c[0], c[1], c[2]], BG) > 40)
        .count();
    let cover = drawn_px as f64 / (w * h) as f64;
    println!("overview coverage {cover:.3}");
    assert!(
        (0.02..0.6).contains(&cover),
        "coverage {cover:.3}: blank or flooded frame"
    );
    let gap_at = img.at(cam.project(aspect, drawn.gap_point()).expect("gap in view"));
    assert!(
        diff(img.px(gap_at.0, gap_at.1), BG) < 40,
        "the end gap at {gap_at:?} is not a break in the ring: {:?}",
        img.px(gap_at.0, gap_at.1)
    );
    for side in [-1.0, 1.0] {
        let th = side * (0.5 * drawn.shape.gap_rad + 0.08);
        let q = img.at(cam
            .project(aspect, drawn.face_point(th))
            .expect("face in view"));
        let near: Vec<i32> = (-1..=1)
            .flat_map(|dy| (-1..=1).map(move |dx| (dx, dy)))
            .map(|(dx, dy)| diff(img.px(q.0 + dx, q.1 + dy), BG))
            .collect();
        assert!(
            near.iter().any(|&d| d > 40),
            "no ring beside the gap at θ = {th:.2} ({q:?})"
        );
    }

    let ms = frame_ms(&rs, &frame(mesh.clone(), cam), 960, 600, 10);
    println!(
        "frame time {ms:.1} ms at 960×600 on {:?} ({})",
        rs.adapter.get_info().backend,
        rs.adapter.get_info().name
    );

    // 2. a close-up of the face: colours from viridis, hot where p is high
    let tc = TC as f32;
    let cam = OrbitCamera::face_closeup(tc);
    let img = render(&rs, &frame(mesh.clone(), cam), w, h);
    img.save("face_closeup");
    let sample = |th: f32, z: f32, r: f32| {
        let q = img.at(cam
            .project(aspect, [r * th.cos(), r * th.sin(), z])
            .expect("face in view"));
        let fit = viridis_fit(img.px(q.0, q.1));
        println!(
            "θ = {th:.3}, z = {z:.4}: {:?} → t = {:.2}, residual {:.1}",
            img.px(q.0, q.1),
            fit.0,
            fit.1
        );
        fit
    };
    let half = 0.5 * drawn.shape.face_width as f32;
    // the face at ξ = 0.7 of the half width lies 0.49 of the edge depth in
    let r_edge = 1.0 - 0.49 * drawn.shape.face[0].1 as f32;
    let cold = sample(tc - 0.12, 0.0, 1.0);
    let lo = sample(tc - 0.05, 0.0, 1.0);
    let mid = sample(tc, 0.0, 1.0);
    let hi = sample(tc + 0.05, 0.0, 1.0);
    let hot = sample(tc + 0.12, 0.0, 1.0);
    let edge = sample(tc, 0.7 * half, r_edge);
    for (name, f) in [
        ("cold", cold),
        ("θ−", lo),
        ("θ", mid),
        ("θ+", hi),
        ("hot", hot),
        ("edge", edge),
    ] {
        assert!(
            f.1 < 40.0,
            "{name}: the face colour is not from the colour map ({f:?})"
        );
    }
    assert!(
        hot.0 > 0.85,
        "the highest pressure must show the hot end: {hot:?}"
    );
    assert!(
        cold.0 < 0.15,
        "zero pressure must show the cold end: {cold:?}"
    );
    for (th, f) in [(tc - 0.05, lo), (tc, mid), (tc + 0.05, hi)] {
        let want = ramp(th as f64);
        assert!(
            (f.0 - want).abs() < 0.12,
            "at θ = {th:.2}: t = {:.2}, want {want:.2}",
            f.0
        );
    }
    assert!(
        edge.0 < mid.0 - 0.1,
        "the face edge (lower p) must be colder than its centre: {edge:?} {mid:?}"
    );

    // 3. the gap close up: a break between two coloured end faces
    let cam = OrbitCamera {
        yaw: 0.0,
        pitch: 0.2,
        distance: 0.35,
        target: [1.0, 0.0, 0.0],
        fov_y: 35f32.to_radians(),
    };
    let img = render(&rs, &frame(mesh.clone(), cam), w, h);
    img.save("gap_closeup");
    let g = img.at(cam.project(aspect, drawn.gap_point()).expect("gap"));
    assert!(
        diff(img.px(g.0, g.1), BG) < 40,
        "gap not open: {:?}",
        img.px(g.0, g.1)
    );
    for side in [-1.0f64, 1.0] {
        let th = side * (0.5 * drawn.shape.gap_rad + 0.01);
        let q = img.at(cam.project(aspect, drawn.face_point(th)).expect("end"));
        let fit = viridis_fit(img.px(q.0, q.1));
        assert!(
            fit.1 < 40.0,
            "ring end at θ = {th:.3}: {:?}",
            img.px(q.0, q.1)
        );
    }

    // 4. a mode shape moves the ring
    let modes = ringlab::app::views::modes::compute_modes(&p).expect("modes");
    let plain = DrawnRing::new(&p, &[]);
    let rest = render(
        &rs,
        &frame(
            scene::mode_ring(&plain, &modes, 3, 0.0),
            OrbitCamera::overview(),
        ),
        w,
        h,
    );
    let moved = render(
        &rs,
        &frame(
            scene::mode_ring(&plain, &modes, 3, 0.1),
            OrbitCamera::overview(),
        ),
        w,
        h,
    );
    moved.save("mode3");
    let changed = rest
        .rgba
        .chunks(4)
        .zip(moved.rgba.chunks(4))
        .filter(|(a, b)| diff([a[0], a[1], a[2]], [b[0], b[1], b[2]]) > 40)
        .count();
    assert!(
        changed > 500,
        "mode 3 at amplitude 0.1 changed only {changed} pixels"
    );
}

#[test]
fn ring3d_panel_snapshot() {
    let rs = render_state();
    assert!(ringlab::app::views::ring3d::install(Some(&rs)));
    let mut app = gui_common::app_with_result();
    app.ring3d.gpu = true;
    app.timeline.angle_deg = 8.0;
    let mut h = egui_kittest::Harness::builder()
        .with_size([900.0, 620.0])
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
        .build_ui_state(
            |ui, app: &mut ringlab::app::ExplorerApp| {
                egui::CentralPanel::default().show(ui, |ui| app.ring3d_tab(ui));
            },
            app,
        );
    h.run_steps(3);
    h.snapshot("ring3d_panel");
}

#[test]
fn modes_button_and_mouse_drive_the_3d_view() {
    use egui::{Event, Modifiers, PointerButton, Pos2};
    use egui_kittest::kittest::Queryable;
    use ringlab::app::views::ring3d::Show;
    use ringlab::app::Tab;

    let mut app = gui_common::app_with_result();
    app.tab = Tab::Modes;
    app.modes_view.animate = false;
    let mut h = gui_common::window(app);
    h.run_steps(2);
    h.get_by_label("Animate in 3D").click();
    h.run_steps(2);
    assert_eq!(h.state().tab, Tab::Ring3d);
    assert_eq!(h.state().ring3d.show, Show::Mode);
    assert!(!h.state().ring3d.gpu, "no renderer was installed here");

    // with a renderer the view takes the mouse: a drag orbits, a scroll zooms
    h.state_mut().ring3d.gpu = true;
    h.state_mut().ring3d.show = Show::Run;
    h.run_steps(2);
    let before = h.state().ring3d.camera;
    let at = Pos2::new(800.0, 450.0);
    let button = |pressed| Event::PointerButton {
        pos: at,
        button: PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    };
    h.input_mut().events.push(Event::PointerMoved(at));
    h.step();
    h.input_mut().events.push(button(true));
    h.step();
    for k in 1..=6 {
        let p = at + egui::vec2(12.0 * k as f32, 4.0 * k as f32);
        h.input_mut().events.push(Event::PointerMoved(p));
        h.step();
    }
    h.input_mut().events.push(button(false));
    h.step();
    let orbited = h.state().ring3d.camera;
    assert!(
        (orbited.yaw - before.yaw).abs() > 0.1 && (orbited.pitch - before.pitch).abs() > 0.02,
        "a drag must orbit: {before:?} → {orbited:?}"
    );
    h.input_mut().events.push(Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, 120.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: Modifiers::NONE,
    });
    h.run_steps(20);
    let zoomed = h.state().ring3d.camera;
    assert!(
        zoomed.distance < orbited.distance * 0.9,
        "a scroll must zoom in: {zoomed:?}"
    );
    h.get_by_label("Reset view").click();
    h.run_steps(2);
    assert_eq!(
        h.state().ring3d.camera,
        ringlab::app::views::ring3d::camera::OrbitCamera::overview()
    );
}
