//! The headline section of docs/validation.md cannot drift from the code:
//! the headline table (docs/model.md §11, the seed's reported results against
//! ringlab's) is regenerated from the shipped presets with all three models
//! and compared with the copy between that file's markers and with
//! `assets/validation/headline.md`. Numbers must agree to within one unit
//! in their last printed digit (four significant figures): a value sitting
//! on a rounding boundary may round either way, anything more is a change.
//! The committed figures must be the set the command writes.

use ringlab::validation::headline::{compare_tables, headline_markdown, readme_block};
use ringlab::validation::run_campaign;
use ringlab::validation::seed_figures::seed_figures;
use std::path::Path;

const REGENERATE: &str =
    "cargo run --release -- figures --reproduce-seed --out assets/validation --scale 1.5 --readme docs/validation.md";

#[test]
fn headline_table_and_figures_match_the_committed_ones() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let campaign = run_campaign(&root.join("presets"), &|_| {}).expect("the campaign runs");
    let table = headline_markdown(&campaign);
    println!("{table}");

    let doc = std::fs::read_to_string(root.join("docs/validation.md")).expect("docs/validation.md");
    let block = readme_block(&doc).expect("docs/validation.md has the headline-table markers");
    if let Err(e) = compare_tables(block, &table) {
        panic!(
            "docs/validation.md's headline table is stale ({e}); regenerate with\n  {REGENERATE}"
        );
    }
    let committed = std::fs::read_to_string(root.join("assets/validation/headline.md"))
        .expect("assets/validation/headline.md");
    if let Err(e) = compare_tables(&committed, &table) {
        panic!("assets/validation/headline.md is stale ({e}); regenerate with\n  {REGENERATE}");
    }

    let figures = seed_figures(&campaign);
    assert_eq!(figures.len(), 12, "Figs. 3a–c, 4, 6a–b, 7a–b, 8a–b, 9a–b");
    for (name, svg) in &figures {
        for ext in ["svg", "png"] {
            let p = root.join("assets/validation").join(format!("{name}.{ext}"));
            assert!(
                p.is_file(),
                "{} is missing; regenerate with\n  {REGENERATE}",
                p.display()
            );
        }
        assert!(svg.contains("(seed Fig. "), "{name} names its seed figure");
        // Every chart has a y-axis label with a unit in parentheses.
        assert!(
            svg.contains("(µm")
                || svg.contains("(N)")
                || svg.contains("(W)")
                || svg.contains("(nm")
                || svg.contains("(nJ)")
                || svg.contains("(µW)"),
            "{name} has a unit on its axis"
        );
    }
}
