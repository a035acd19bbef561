//! A monkey test of the explorer: a seeded stream of random clicks, drags,
//! scrolls, key presses and typed text over the whole window, every tab
//! included, with runs started (and, by later clicks, cancelled) on the way.
//! It must never panic, and after every event the app must be in a
//! consistent state: the parameters either validate or say why not, the
//! run's progress is a fraction, the timeline's angle is a crank angle, a
//! shown result has frames, and an error is never silent. Native file
//! dialogs are turned off (they would wait for a person); exports go to a
//! temporary directory.

mod gui_common;
use egui::{Event, Key, Modifiers, PointerButton, Pos2, Vec2};
use egui_kittest::kittest::Queryable;
use gui_common::{coarse_app, window};

/// xorshift64*: a small deterministic generator (the seed fixes the run).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn pos(&mut self) -> Pos2 {
        Pos2::new(self.unit() * 1280.0, self.unit() * 800.0)
    }
}

const KEYS: [Key; 12] = [
    Key::Space,
    Key::Enter,
    Key::Escape,
    Key::Tab,
    Key::Backspace,
    Key::ArrowLeft,
    Key::ArrowRight,
    Key::ArrowUp,
    Key::ArrowDown,
    Key::Home,
    Key::End,
    Key::Delete,
];

const TEXTS: [&str; 8] = ["0", "4000", "-1", "1e9", "abc", "0.5", "", "nan"];

/// The primary button pressed or released at `pos`.
fn primary(h: &egui_kittest::Harness<'_, ringlab::app::ExplorerApp>, pos: Pos2, pressed: bool) {
    h.event(Event::PointerButton {
        pos,
        button: PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    });
}

fn check(h: &egui_kittest::Harness<'_, ringlab::app::ExplorerApp>, step: usize) {
    let app = h.state();
    assert!(
        app.editor.params().is_some() || app.editor.problem().is_some(),
        "step {step}: the parameters neither validate nor say why"
    );
    let f = app.runner.fraction;
    assert!((0.0..=1.0).contains(&f), "step {step}: progress {f}");
    let a = app.timeline.angle_deg;
    assert!(
        a.is_finite() && (-360.0..=360.0).contains(&a),
        "step {step}: angle {a}"
    );
    if let Some(r) = &app.result {
        assert!(
            !r.result.frames.is_empty(),
            "step {step}: a result without frames"
        );
    }
    if app.status.error {
        assert!(!app.status.text.is_empty(), "step {step}: a silent error");
    }
}

#[test]
fn thousands_of_random_events_leave_a_consistent_app() {
    ringlab::app::platform::dialogs::set_dialogs_enabled(false);
    let dir = tempfile::tempdir().expect("tempdir");
    let mut app = coarse_app();
    app.export.dir = dir.path().display().to_string();
    let mut h = window(app);
    h.run_steps(2);
    let mut rng = Rng(0x5EED_2026_1218_0001);
    let tabs = [
        "Cycle plots",
        "Ring & film",
        "3D ring",
        "Modes",
        "Compare",
        "Export",
    ];
    let mut runs_started = 0;
    for step in 0..3000 {
        // Now and then jump to a tab or press Run, so that every view and
        // the runner are exercised whatever the random positions hit.
        match rng.below(40) {
            0 => {
                if let Some(n) = h.query_by_label(tabs[rng.below(tabs.len() as u64) as usize]) {
                    n.click();
                }
            }
            1 => {
                if let Some(n) = h.query_by_label("Run") {
                    n.click();
                    runs_started += 1;
                }
            }
            _ => {}
        }
        let p = rng.pos();
        match rng.below(10) {
            0..=3 => {
                h.event(Event::PointerMoved(p));
                primary(&h, p, true);
                primary(&h, p, false);
            }
            4 => {
                let q = p + Vec2::new(rng.unit() * 200.0 - 100.0, rng.unit() * 200.0 - 100.0);
                h.event(Event::PointerMoved(p));
                primary(&h, p, true);
                h.step();
                h.event(Event::PointerMoved(q));
                primary(&h, q, false);
            }
            5 => {
                h.event(Event::PointerMoved(p));
                h.event(Event::MouseWheel {
                    unit: egui::MouseWheelUnit::Point,
                    delta: Vec2::new(0.0, rng.unit() * 120.0 - 60.0),
                    modifiers: Modifiers::NONE,
                    phase: egui::TouchPhase::Move,
                    source: egui::MouseWheelSource::Wheel,
                });
            }
            6 | 7 => h.key_press(KEYS[rng.below(KEYS.len() as u64) as usize]),
            _ => h.event(Event::Text(
                TEXTS[rng.below(TEXTS.len() as u64) as usize].to_string(),
            )),
        }
        h.step();
        check(&h, step);
    }
    // Let the last run end (or stay cancelled) and look once more.
    for _ in 0..2000 {
        if !h.state().runner.is_running() {
            break;
        }
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    h.run_steps(2);
    check(&h, 3000);
    assert!(runs_started > 10, "{runs_started} runs started");
}
