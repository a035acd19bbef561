//! The one SVG writer of the cycle plots ([`PlotSpec`]), for the explorer's
//! export and `ringlab figures` alike: axes with their units, ticks, grid,
//! the λ bands, stroke labels, legend and the cursor. Written by hand (no
//! dependency): it is plain text.

use super::cycle_spec::{nice_ticks, y_range, PlotSpec, Rgba, STROKES};
use std::fmt::Write as _;

fn rgb(c: Rgba) -> String {
    c.hex()
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn fmt(v: f64) -> String {
    crate::output::fixed_trimmed(v, 4)
}

/// The plot as an SVG document of `width` × `height` px.
pub fn plot_svg(spec: &PlotSpec, width: u32, height: u32, cursor_deg: Option<f64>) -> String {
    let (w, h) = (width.max(200) as f64, height.max(150) as f64);
    let (ml, mr, mt, mb) = (70.0, 20.0, 34.0, 48.0);
    let (pw, ph) = (w - ml - mr, h - mt - mb);
    let (x0, x1) = (-360.0, 360.0);
    let (y0, y1) = y_range(spec);
    let sx = |x: f64| ml + (x - x0) / (x1 - x0) * pw;
    let sy = |y: f64| mt + (1.0 - (y - y0) / (y1 - y0)) * ph;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="DejaVu Sans, sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="20" font-size="14" font-weight="bold">{}</text>"#,
        ml,
        esc(&spec.title)
    );
    let _ = writeln!(
        s,
        r#"<defs><clipPath id="plot"><rect x="{ml}" y="{mt}" width="{pw}" height="{ph}"/></clipPath></defs>"#
    );
    for b in &spec.bands {
        let (ya, yb) = (sy(b.hi.min(y1)), sy(b.lo.max(y0)));
        if yb > ya {
            let _ = writeln!(
                s,
                r#"<rect x="{ml}" y="{}" width="{pw}" height="{}" fill="{}" fill-opacity="{:.2}"><title>{}</title></rect>"#,
                fmt(ya),
                fmt(yb - ya),
                rgb(b.color),
                b.color.opacity() * 2.0,
                esc(&b.name)
            );
        }
    }
    for x in nice_ticks(x0, x1, 8) {
        let _ = writeln!(
            s,
            r##"<line x1="{0}" y1="{mt}" x2="{0}" y2="{1}" stroke="#dddddd"/>"##,
            fmt(sx(x)),
            fmt(mt + ph)
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            fmt(sx(x)),
            fmt(mt + ph + 16.0),
            fmt(x)
        );
    }
    for y in nice_ticks(y0, y1, 5) {
        let _ = writeln!(
            s,
            r##"<line x1="{ml}" y1="{0}" x2="{1}" y2="{0}" stroke="#dddddd"/>"##,
            fmt(sy(y)),
            fmt(ml + pw)
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{}</text>"#,
            fmt(ml - 6.0),
            fmt(sy(y) + 4.0),
            fmt(y)
        );
    }
    for (lo, hi, name) in STROKES {
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" fill="#777777">{name}</text>"##,
            fmt(sx(0.5 * (lo + hi))),
            fmt(mt + 14.0)
        );
        if lo > x0 {
            let _ = writeln!(
                s,
                r##"<line x1="{0}" y1="{mt}" x2="{0}" y2="{1}" stroke="#aaaaaa"/>"##,
                fmt(sx(lo)),
                fmt(mt + ph)
            );
        }
    }
    for ser in &spec.series {
        let mut d = String::new();
        let mut pen = false;
        for p in &ser.points {
            if p[1].is_finite() {
                let _ = write!(
                    d,
                    "{}{},{} ",
                    if pen { "L" } else { "M" },
                    fmt(sx(p[0])),
                    fmt(sy(p[1]))
                );
                pen = true;
            } else {
                pen = false;
            }
        }
        let dash = if ser.dashed {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="none" stroke="{}" stroke-width="1.5"{dash} clip-path="url(#plot)"><title>{}</title></path>"#,
            d.trim_end(),
            rgb(ser.color),
            esc(&ser.name)
        );
    }
    if let Some(c) = cursor_deg {
        let _ = writeln!(
            s,
            r##"<line x1="{0}" y1="{mt}" x2="{0}" y2="{1}" stroke="#555555" stroke-dasharray="3 3"/>"##,
            fmt(sx(c)),
            fmt(mt + ph)
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{ml}" y="{mt}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        fmt(ml + pw / 2.0),
        fmt(h - 10.0),
        esc(&spec.x_label)
    );
    let _ = writeln!(
        s,
        r#"<text x="16" y="{0}" text-anchor="middle" transform="rotate(-90 16 {0})">{1}</text>"#,
        fmt(mt + ph / 2.0),
        esc(&spec.y_label)
    );
    let mut ly = mt + 22.0;
    let lx = ml + pw - 170.0;
    let _ = writeln!(
        s,
        r##"<rect x="{}" y="{}" width="164" height="{}" fill="white" fill-opacity="0.85" stroke="#cccccc"/>"##,
        fmt(lx - 6.0),
        fmt(ly + 2.0),
        fmt(16.0 * spec.series.len() as f64 + 4.0)
    );
    for ser in &spec.series {
        let _ = writeln!(
            s,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{}" stroke-width="2"/>"#,
            fmt(lx),
            fmt(ly + 10.0),
            fmt(lx + 18.0),
            fmt(ly + 10.0),
            rgb(ser.color)
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}">{}</text>"#,
            fmt(lx + 24.0),
            fmt(ly + 14.0),
            esc(&ser.name)
        );
        ly += 16.0;
    }
    s.push_str("</svg>\n");
    s
}
