//! The layering rule of docs/architecture.md: no two modules of `src/`
//! import each other, directly or round a loop. The test reads the sources,
//! takes every `crate::a::b` path and every `super::x` path to a sibling
//! or `super::x::y` to a sibling's child (comments left out) as an edge from the module to the module it names,
//! and looks for a cycle in that graph (depth-first search). A module's
//! own `mod.rs` (its parent) and its children are not edges: they are the
//! tree, not imports.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module path ("app::state") → source text, comments stripped.
fn modules() -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut stack = vec![root.clone()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).expect("src is readable") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p.strip_prefix(&root).expect("under src");
                let mut parts: Vec<String> = rel
                    .iter()
                    .map(|s| s.to_string_lossy().trim_end_matches(".rs").to_string())
                    .collect();
                if parts.last().is_some_and(|l| l == "mod") {
                    parts.pop();
                }
                let name = parts.join("::");
                if name == "lib" || name == "main" {
                    continue;
                }
                let text = std::fs::read_to_string(&p).expect("source is readable");
                let code: String = text
                    .lines()
                    .map(|l| match l.find("//") {
                        Some(i) => &l[..i],
                        None => l,
                    })
                    .collect::<Vec<_>>()
                    .join("\n");
                out.insert(name, code);
            }
        }
    }
    out
}

/// Whether `code` names the module `target` at a path boundary.
fn names(code: &str, prefix: &str) -> bool {
    let mut from = 0;
    while let Some(i) = code[from..].find(prefix) {
        let at = from + i;
        let before_ok = at == 0
            || !code[..at]
                .chars()
                .next_back()
                .is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':');
        let after = code[at + prefix.len()..].chars().next();
        let after_ok = !after.is_some_and(|c| c.is_alphanumeric() || c == '_');
        if before_ok && after_ok {
            return true;
        }
        from = at + prefix.len();
    }
    false
}

fn edges(mods: &BTreeMap<String, String>) -> BTreeMap<String, BTreeSet<String>> {
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (m, code) in mods {
        let parent = m.rsplit_once("::").map_or("", |(p, _)| p);
        let e = g.entry(m.clone()).or_default();
        for other in mods.keys() {
            if other == m
                || other.starts_with(&format!("{m}::"))
                || m.starts_with(&format!("{other}::"))
            {
                continue;
            }
            let mut hit = names(code, &format!("crate::{other}"));
            // `super::x` (a sibling) or `super::x::y` (a sibling's child):
            // the path of `other` below this module's parent.
            let below_parent = if parent.is_empty() {
                Some(other.as_str())
            } else {
                other.strip_prefix(&format!("{parent}::"))
            };
            if let Some(rel) = below_parent {
                hit |= names(code, &format!("super::{rel}"));
                // `use super::{a, b::C}`
                let mut from = 0;
                while let Some(i) = code[from..].find("super::{") {
                    let start = from + i + "super::{".len();
                    let end = code[start..].find('}').map_or(code.len(), |j| start + j);
                    hit |= code[start..end].split(',').any(|item| {
                        let item = item.trim();
                        item == rel || item.starts_with(&format!("{rel}::"))
                    });
                    from = end;
                }
            }
            if hit {
                e.insert(other.clone());
            }
        }
    }
    g
}

/// A cycle of the graph, if it has one.
fn find_cycle(g: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    let mut mark: BTreeMap<&str, Mark> = g.keys().map(|k| (k.as_str(), Mark::New)).collect();
    fn visit<'a>(
        v: &'a str,
        g: &'a BTreeMap<String, BTreeSet<String>>,
        mark: &mut BTreeMap<&'a str, Mark>,
        path: &mut Vec<&'a str>,
    ) -> Option<Vec<String>> {
        mark.insert(v, Mark::Open);
        path.push(v);
        for w in g.get(v).into_iter().flatten() {
            match mark.get(w.as_str()).copied().unwrap_or(Mark::Done) {
                Mark::Open => {
                    let i = path.iter().position(|p| *p == w).unwrap_or(0);
                    let mut c: Vec<String> = path[i..].iter().map(|s| s.to_string()).collect();
                    c.push(w.clone());
                    return Some(c);
                }
                Mark::New => {
                    if let Some(c) = visit(w, g, mark, path) {
                        return Some(c);
                    }
                }
                Mark::Done => {}
            }
        }
        path.pop();
        mark.insert(v, Mark::Done);
        None
    }
    let keys: Vec<&str> = g.keys().map(String::as_str).collect();
    for k in keys {
        if mark[k] == Mark::New {
            if let Some(c) = visit(k, g, &mut mark, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn no_module_imports_itself_round_a_loop() {
    let mods = modules();
    assert!(mods.len() > 50, "read {} modules", mods.len());
    let g = edges(&mods);
    // The reader finds real imports (so that an empty graph cannot pass).
    assert!(g["app::state"].contains("app::views::export"));
    assert!(g["app::run::runner"].contains("app::run::job"));
    assert!(g["preset::validate"].contains("preset::checker"));
    if let Some(c) = find_cycle(&g) {
        panic!("import cycle: {}", c.join(" → "));
    }
}

#[test]
fn the_cycle_finder_finds_a_planted_loop() {
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    g.entry("a".into()).or_default().insert("b".into());
    g.entry("b".into()).or_default().insert("c".into());
    g.entry("c".into()).or_default().insert("a".into());
    g.entry("d".into()).or_default();
    assert_eq!(find_cycle(&g).map(|c| c.len()), Some(4));
    if let Some(s) = g.get_mut("c") {
        s.clear();
    }
    assert_eq!(find_cycle(&g), None);
}
