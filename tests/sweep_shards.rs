//! `ringlab sweep --shard K/N` and `ringlab merge`: the shards of a sweep
//! cover the whole sweep exactly, and merging them gives the unsharded
//! sweep.csv row for row (every column but the wall time, which is a
//! measurement); a missing, doubled or foreign shard is refused with a
//! message naming the case or the directories.

mod common_cli;
use common_cli::{ringlab, PRESET};
use std::path::Path;

const VARY_SPEED: &str = "engine.speed_rpm=1500,2000,2500";
const VARY_MODEL: &str = "model.kind=rigid,flexible";

fn sweep(out: &Path, shard: Option<&str>) {
    let out = out.to_str().expect("utf-8 path");
    let mut args = vec![
        "sweep", PRESET, "--vary", VARY_SPEED, "--vary", VARY_MODEL, "--out", out,
    ];
    if let Some(s) = shard {
        args.extend(["--shard", s]);
    }
    let (ok, _, err) = ringlab(&args);
    assert!(ok, "sweep {shard:?} failed: {err}");
}

/// The rows of a sweep.csv without the wall-time column.
fn rows_without_wall_time(path: &Path) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(path).expect("sweep.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let wall = header
        .iter()
        .position(|h| *h == "wall_time_s")
        .expect("a wall_time_s column");
    lines
        .map(|l| {
            l.split(',')
                .enumerate()
                .filter(|(i, _)| *i != wall)
                .map(|(_, v)| v.to_string())
                .collect()
        })
        .collect()
}

#[test]
fn shards_cover_the_sweep_exactly() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    sweep(&d.join("full"), None);
    for k in 1..=4 {
        // Four shards of six cases: the fourth holds one, the others two
        // (round robin in product order: 0, 4 | 1, 5 | 2 | 3).
        sweep(&d.join(format!("s{k}")), Some(&format!("{k}/4")));
    }
    let meta: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(d.join("s2/shard.json")).expect("shard.json"),
    )
    .expect("json");
    assert_eq!(meta["cases"], serde_json::json!([1, 5]));
    assert_eq!(meta["cases_total"], 6);
    let shard_dirs: Vec<String> = (1..=4)
        .map(|k| d.join(format!("s{k}")).to_string_lossy().to_string())
        .collect();
    let merged = d.join("merged");
    let mut args = vec!["merge"];
    args.extend(shard_dirs.iter().map(String::as_str));
    args.extend(["--out", merged.to_str().expect("utf-8")]);
    let (ok, out, err) = ringlab(&args);
    assert!(ok, "merge failed: {err}");
    assert!(out.contains("6 cases"), "{out}");
    let full = rows_without_wall_time(&d.join("full/sweep.csv"));
    let joined = rows_without_wall_time(&merged.join("sweep.csv"));
    assert_eq!(full.len(), 6);
    assert_eq!(full, joined);

    // A missing shard: the first missing case is named, with its shard.
    let m2 = d.join("m2");
    let (ok, _, err) = ringlab(&[
        "merge",
        &shard_dirs[0],
        &shard_dirs[2],
        &shard_dirs[3],
        "--out",
        m2.to_str().expect("utf-8"),
    ]);
    assert!(!ok);
    assert!(
        err.contains("case 1 (engine.speed_rpm=1500, model.kind=flexible)")
            && err.contains("(2/4)"),
        "{err}"
    );
    assert!(!m2.join("sweep.csv").exists(), "nothing written on failure");
    // A doubled shard.
    let (ok, _, err) = ringlab(&[
        "merge",
        &shard_dirs[0],
        &shard_dirs[0],
        "--out",
        m2.to_str().expect("utf-8"),
    ]);
    assert!(!ok);
    assert!(err.contains("is doubled"), "{err}");
}

#[test]
fn shards_of_another_sweep_and_bad_shard_numbers_are_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    sweep(&d.join("a"), Some("1/2"));
    let b = d.join("b");
    let (ok, _, err) = ringlab(&[
        "sweep",
        PRESET,
        "--vary",
        "engine.speed_rpm=1500,3000",
        "--shard",
        "2/2",
        "--out",
        b.to_str().expect("utf-8"),
    ]);
    assert!(ok, "{err}");
    let (ok, _, err) = ringlab(&[
        "merge",
        d.join("a").to_str().expect("utf-8"),
        b.to_str().expect("utf-8"),
        "--out",
        d.join("m").to_str().expect("utf-8"),
    ]);
    assert!(!ok);
    assert!(err.contains("shards of different sweeps"), "{err}");
    for bad in ["0/3", "4/3", "2", "a/b"] {
        let (ok, _, err) = ringlab(&["sweep", PRESET, "--vary", VARY_SPEED, "--shard", bad]);
        assert!(!ok);
        assert!(
            err.contains(&format!("--shard {bad}: expected K/N")),
            "{bad}: {err}"
        );
    }
    // Not a shard directory.
    let (ok, _, err) = ringlab(&["merge", d.to_str().expect("utf-8"), "--out", "x"]);
    assert!(!ok);
    assert!(err.contains("shard.json"), "{err}");
}
