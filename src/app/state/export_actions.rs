//! The export tab's actions: the files of a result written to the export
//! folder (desktop) or offered as downloads (web).

use super::*;

impl ExplorerApp {
    pub(super) fn do_export(&mut self, act: ExportAction) {
        let dir = PathBuf::from(&self.export.dir);
        let Some(run) = self.result.clone() else {
            return self.say("nothing to export: run first", true);
        };
        let specs = self.plot_specs();
        let (w, h) = (self.export.width, self.export.height);
        let angle = self.timeline.angle_deg;
        let mut files: Vec<(String, Vec<u8>)> = Vec::new();
        match &act {
            ExportAction::None => return,
            ExportAction::CycleCsv => files.push((
                "cycle.csv".into(),
                export::cycle_csv_text(&run).into_bytes(),
            )),
            ExportAction::FieldsCsv => match export::fields_at_text(&run, angle) {
                Some(t) => files.push((export::fields_name(angle), t.into_bytes())),
                None => return self.say("this run has no fields captured", true),
            },
            ExportAction::SummaryJson => files.push((
                "summary.json".into(),
                export::summary_text(&run).into_bytes(),
            )),
            ExportAction::CompareCsv => files.push((
                "compare.csv".into(),
                self.compare
                    .table_csv(Some(&run.result.summary))
                    .into_bytes(),
            )),
            ExportAction::Svg(id) => {
                if let Some(s) = specs.iter().find(|s| s.id == *id) {
                    files.push((
                        format!("{id}.svg"),
                        crate::figures::plot_svg::plot_svg(s, w, h, Some(angle)).into_bytes(),
                    ));
                }
            }
            #[cfg(target_arch = "wasm32")]
            ExportAction::Png(id) => {
                return self.say(
                    format!("{id}.png: PNG export is desktop only (use SVG)"),
                    true,
                )
            }
            #[cfg(not(target_arch = "wasm32"))]
            ExportAction::Png(id) => {
                if let Some(s) = specs.iter().find(|s| s.id == *id) {
                    let svg = crate::figures::plot_svg::plot_svg(s, w, h, Some(angle));
                    match crate::figures::raster::svg_to_png(&svg, 1.0) {
                        Ok(png) => files.push((format!("{id}.png"), png)),
                        Err(e) => return self.say(format!("{id}.png: {e}"), true),
                    }
                }
            }
            ExportAction::All => {
                files.push((
                    "cycle.csv".into(),
                    export::cycle_csv_text(&run).into_bytes(),
                ));
                files.push((
                    "summary.json".into(),
                    export::summary_text(&run).into_bytes(),
                ));
                files.push((
                    "compare.csv".into(),
                    self.compare
                        .table_csv(Some(&run.result.summary))
                        .into_bytes(),
                ));
                if let Some(t) = export::fields_at_text(&run, angle) {
                    files.push((export::fields_name(angle), t.into_bytes()));
                }
                for s in specs.iter() {
                    files.push((
                        format!("{}.svg", s.id),
                        crate::figures::plot_svg::plot_svg(s, w, h, Some(angle)).into_bytes(),
                    ));
                }
            }
        }
        self.write_files(&dir, &files);
    }
}
