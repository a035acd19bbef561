//! Finds the line of a `section.key` in TOML source text, so that range
//! errors found after parsing can still point at the line.

/// 1-based line of `key` inside `[section]` (or a top-level key when
/// `section` is empty), if present.
pub fn line_of(src: &str, section: &str, key: &str) -> Option<usize> {
    let mut current = String::new();
    for (i, raw) in src.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.starts_with('[') {
            current = line
                .trim_matches(|c| c == '[' || c == ']')
                .trim()
                .to_string();
            continue;
        }
        if let Some((k, _)) = line.split_once('=') {
            let k = k.trim().trim_matches('"');
            if current == section && k == key {
                return Some(i + 1);
            }
            // dotted key at top level: section.key = ...
            if current.is_empty() && k == format!("{section}.{key}") {
                return Some(i + 1);
            }
        }
    }
    None
}

/// 1-based (line, column) of a byte offset.
pub fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = &src[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rfind('\n').map_or(offset, |p| offset - p - 1) + 1;
    (line, col)
}
