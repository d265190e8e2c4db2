//! Architecture invariants, enforced by reading the sources (see
//! ARCHITECTURE.md):
//!
//! 1. `check` never imports `plan`, `mech`, `certify`, `claims` or `report`;
//!    `exact` imports nothing else of the crate.
//! 2. No decision in `check` or `exact` reads an `f64`: a line that touches an
//!    f64 (the type, a float literal, or an f64 conversion) and also compares
//!    or branches is a violation, unless it is in `exact/interval.rs` (the
//!    outward-rounded enclosure arithmetic itself, whose every result provably
//!    contains the exact value) or carries the marker `arch: f64-ok (reason)`.
//!    Items under `#[cfg(test)]` (and `tests.rs` or `#[path]` files declared so) are not
//!    scanned; the code after such an item is.

use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(rust_files(&p));
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
    out.sort();
    out
}

/// Strip string and char literals so braces inside them are not counted.
fn strip_literals(code: &str) -> String {
    let mut out = String::new();
    let mut chars = code.chars().peekable();
    let mut in_str = false;
    while let Some(c) = chars.next() {
        if in_str {
            match c {
                '\\' => {
                    chars.next();
                }
                '"' => in_str = false,
                _ => {}
            }
        } else if c == '"' {
            in_str = true;
        } else if c == '\'' && chars.clone().nth(1) == Some('\'') {
            // a char literal such as '{'
            chars.next();
            chars.next();
        } else {
            out.push(c);
        }
    }
    out
}

/// Whether a sibling file declares `path` as a test-only module through
/// `#[cfg(test)]`, `#[path = "<file name>"]`, `mod <name>;` on consecutive
/// lines (test files split off a module file, e.g. `rational_tests.rs`).
fn declared_test_only_by_path(path: &Path) -> bool {
    let (Some(dir), Some(name)) = (path.parent(), path.file_name().and_then(|n| n.to_str())) else {
        return false;
    };
    let attr = format!("#[path = \"{name}\"]");
    let Ok(entries) = fs::read_dir(dir) else {
        return false;
    };
    entries.flatten().any(|e| {
        let text = fs::read_to_string(e.path()).unwrap_or_default();
        let lines: Vec<&str> = text.lines().map(str::trim).collect();
        lines.windows(3).any(|w| {
            w[0] == "#[cfg(test)]"
                && w[1] == attr
                && w[2].starts_with("mod ")
                && w[2].ends_with(';')
        })
    })
}

/// Source lines outside `#[cfg(test)]` items, comments stripped (markers kept).
///
/// Only the item that follows a `#[cfg(test)]` attribute is skipped (up to
/// its closing brace or semicolon); code after it is scanned again. A file
/// named `tests.rs` is skipped whole, but only if its parent `mod.rs`
/// declares it as `#[cfg(test)] mod tests;` (asserted); so is a file that
/// a sibling declares as `#[cfg(test)] #[path = "…"] mod …;`.
fn code_lines(path: &Path) -> Vec<(usize, String, String)> {
    if path.file_name().is_some_and(|n| n == "tests.rs") {
        let parent = path.with_file_name("mod.rs");
        let decl = fs::read_to_string(&parent).unwrap_or_default();
        let lines: Vec<&str> = decl.lines().map(str::trim).collect();
        let declared_test_only = lines
            .windows(2)
            .any(|w| w[0] == "#[cfg(test)]" && w[1] == "mod tests;");
        assert!(
            declared_test_only,
            "{} is skipped as test code, so {} must declare it as `#[cfg(test)]` + `mod tests;`",
            path.display(),
            parent.display()
        );
        return Vec::new();
    }
    if declared_test_only_by_path(path) {
        return Vec::new();
    }
    let text = fs::read_to_string(path).unwrap();
    let mut out = Vec::new();
    let mut pending = false;
    let mut depth: i64 = 0;
    for (i, line) in text.lines().enumerate() {
        let (code, comment) = match line.find("//") {
            Some(j) => (&line[..j], &line[j..]),
            None => (line, ""),
        };
        let trimmed = code.trim();
        if depth > 0 || pending {
            if depth == 0 && trimmed.starts_with("#[") {
                continue; // further attributes of the skipped item
            }
            let bare = strip_literals(code);
            let opens = bare.matches('{').count() as i64;
            let closes = bare.matches('}').count() as i64;
            let had_open = depth > 0 || opens > 0;
            depth += opens - closes;
            if depth <= 0 && (had_open || trimmed.ends_with(';')) {
                depth = 0;
                pending = false;
            }
            continue;
        }
        if trimmed.starts_with("#[cfg(test)]") {
            pending = true;
            continue;
        }
        out.push((i + 1, code.to_string(), comment.to_string()));
    }
    out
}

fn touches_f64(code: &str) -> bool {
    let has_float_literal = code
        .as_bytes()
        .windows(3)
        .any(|w| w[0].is_ascii_digit() && w[1] == b'.' && w[2].is_ascii_digit());
    code.contains("f64") || has_float_literal
}

/// Remove generic argument lists (`Option<f64>`, `Vec<(f64, f64)>`) so their
/// angle brackets are not read as comparisons.
fn strip_generics(code: &str) -> String {
    let mut s = code.to_string();
    loop {
        let bytes = s.as_bytes();
        let mut found = None;
        for i in 0..bytes.len() {
            if bytes[i] == b'<'
                && i > 0
                && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_')
                && let Some(len) = s[i + 1..].find('>')
            {
                let inner = &s[i + 1..i + 1 + len];
                if inner
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || " _,()&'[];".contains(c))
                {
                    found = Some((i, i + 2 + len));
                    break;
                }
            }
        }
        match found {
            Some((a, b)) => s.replace_range(a..b, ""),
            None => return s,
        }
    }
}

fn decides(code: &str) -> bool {
    let c = strip_generics(&code.replace("->", "").replace("=>", ""));
    [
        "<",
        ">",
        "==",
        "!=",
        "if ",
        "match ",
        ".min(",
        ".max(",
        "total_cmp",
        "partial_cmp",
        "is_nan",
        "is_finite",
    ]
    .iter()
    .any(|t| c.contains(t))
}

#[test]
fn check_never_imports_plan_mech_or_certify() {
    let mut bad = Vec::new();
    for f in rust_files(Path::new("src/check")) {
        for (n, code, _) in code_lines(&f) {
            for m in [
                "crate::plan",
                "crate::mech",
                "crate::certify",
                "crate::claims",
                "crate::report",
                "crate::locus",
                "crate::locus3d",
                "crate::geom3",
                "crate::tolerance",
                "crate::cli",
                "super::super::locus",
                "pushproof::plan",
                "pushproof::mech",
            ] {
                if code.contains(m) {
                    bad.push(format!("{}:{n}: imports {m}", f.display()));
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "check must stay independent:\n{}",
        bad.join("\n")
    );
}

#[test]
fn exact_imports_nothing_else_of_the_crate() {
    let mut bad = Vec::new();
    for f in rust_files(Path::new("src/exact")) {
        for (n, code, _) in code_lines(&f) {
            if code.contains("crate::") && !code.contains("crate::exact") {
                bad.push(format!("{}:{n}: {}", f.display(), code.trim()));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "exact is the bottom layer:\n{}",
        bad.join("\n")
    );
}

#[test]
fn no_decision_in_check_or_exact_reads_an_f64() {
    let mut bad = Vec::new();
    let mut files = rust_files(Path::new("src/check"));
    files.extend(rust_files(Path::new("src/exact")));
    for f in files {
        if f.ends_with("exact/interval.rs") {
            continue;
        }
        let lines = code_lines(&f);
        let has_marker =
            |c: &str| c.contains("arch: f64-ok (") && c.len() > "// arch: f64-ok ()".len() + 3;
        for (i, (n, code, comment)) in lines.iter().enumerate() {
            if touches_f64(code) && decides(code) {
                // The marker stands on the line, or alone on the line after it
                // (where rustfmt moves a trailing comment after `{`).
                let next_is_marker = lines
                    .get(i + 1)
                    .is_some_and(|l| l.1.trim().is_empty() && has_marker(&l.2));
                let marked = has_marker(comment) || next_is_marker;
                if !marked {
                    bad.push(format!("{}:{n}: {}", f.display(), code.trim()));
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "f64 decisions found in trusted code:\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_scanner_would_catch_a_planted_violation() {
    // The rules above must fire on code a careless edit could add.
    assert!(touches_f64("let x = a.to_f64();") && decides("if a.to_f64() < 0.5 {"));
    assert!(touches_f64("let y = 0.5;"));
    assert!(!decides("let v: f64 = x.to_f64();"));
    assert!(!decides("pub fn to_f64_exact(&self) -> Option<f64> {"));
    assert!(decides("if x.hi > 0.4 {"));
}

#[test]
fn scanner_skips_only_the_cfg_test_item() {
    let dir = std::env::temp_dir().join(format!("pushproof-arch-{}", std::process::id()));
    fs::create_dir_all(&dir).unwrap();
    let f = dir.join("sample.rs");
    fs::write(
        &f,
        "fn a() {}\n#[cfg(test)]\n#[allow(dead_code)]\nfn helper() {\n    let s = \"}\";\n    if x { }\n}\nfn b() -> bool { 1.0 < 2.0 }\n#[cfg(test)]\nuse foo::bar;\nfn c() {}\n#[cfg(test)]\nmod tests {\n    fn t() {}\n}\nfn d() {}\n",
    )
    .unwrap();
    let kept: Vec<usize> = code_lines(&f).into_iter().map(|(n, _, _)| n).collect();
    fs::remove_dir_all(&dir).unwrap();
    assert_eq!(kept, vec![1, 8, 11, 16], "lines scanned");
}

#[test]
fn only_files_declared_test_only_by_path_are_skipped() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/exact");
    assert!(declared_test_only_by_path(&root.join("rational_tests.rs")));
    assert!(!declared_test_only_by_path(&root.join("rational.rs")));
    assert!(!declared_test_only_by_path(&root.join("interval.rs")));
}
