//! The house rules, read from `src/` itself: no import circles (between the crate's
//! top-level modules, and between the submodules of any module folder), no import pointing
//! up the layer table below, and no function longer than [`MAX_FN_LINES`] lines.
//!
//! How the source is read (a small lexer, not a parser; enough for this crate's style):
//! - Comments (doc comments included), string and character literals are blanked first, so a
//!   path named in prose or a message is not an import. Line numbers are kept.
//! - Items under `#[cfg(test)]` (test modules, test-only helpers and `use` lines) are blanked
//!   next: tests may reach anywhere.
//! - A mention is every path that starts with `crate::`, `super::` or `self::`: `use` lines
//!   (with `{..}` groups expanded, `use super::{x, y}` naming both), `pub use` re-exports,
//!   and inline paths such as `crate::crowd::grid_placements(..)`. Each is resolved against
//!   the file's own module path (`src/a/b.rs` is `a::b`; `src/a/mod.rs` is `a`).
//! - Top-level graph: an edge A → B when a file of `src/A.rs` or `src/A/` mentions
//!   `crate::B..` (or reaches B through `super::`).
//! - Submodule graph of a folder `src/../F/`: an edge X → Y between two of its children
//!   (files or folders) when a file of X mentions `F::Y..` however it is spelled
//!   (`super::Y`, `crate::..::F::Y`). `F/mod.rs` is the parent, not a child: what it defines
//!   or re-exports belongs to F, so `super::Item` reaching it adds no edge.
//! - Function length: from the line of `fn` to the line of the body's closing brace. The
//!   tables of `src/mc/tables.rs` are `const` arrays, not functions, so they are not counted;
//!   test code is not counted.
//!
//! The binary's `src/main.rs` is checked for function length only (it imports through
//! `sinew::`, from above everything); `src/lib.rs` only declares modules.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

/// Longest function allowed, in lines (the house style aims for 60).
const MAX_FN_LINES: usize = 120;

/// The layers of the crate's top-level modules, bottom to top. A module may import from its
/// own layer and those below it, never from above (circles inside a layer are caught as
/// circles). Read from the code (`print_the_import_graph`) and placed where it is true once
/// the known circles are gone, with the renderer below what it draws, as the guide has it
/// ("the renderer draws items and knows nothing of crowds, instances or models"):
///
/// 0. Plain data and math: the scene types and their import, sampling and posing, skinning
///    math and the skin stage, marching cubes, the camera, what the view shows, the key table,
///    keyboard focus, the file watcher, environments (`env`: equirect radiance, the studio).
/// 1. What only needs those: the renderer (draw items in, pictures out), the project's own
///    generated assets, the IK solvers, the spring bones and the node constraints (jobs over a pose's
///    locals and globals).
/// 2. A model and what reads it: model and instance (a loaded file, a posed copy of it),
///    playback state, the rig check (it builds its test rigs from the assets), the loader
///    (file → checked model).
/// 3. What is drawn from models and instances: crowds, skeleton lines, highlights, the item
///    producers (a posed instance as the renderer's node draws), motion trails and ghosts.
/// 4. The viewer's panels, the file dialog they open, the saved settings.
/// 5. Whole pictures, files and figures, made headless: `render` (it draws the panels' view
///    labels), exports, the benchmarks (`bench skin` runs the panels); the viewer's frame
///    steps (`viewer`: state, pose, panels, items), free of the window.
/// 6. The window (`app`: winit and surface glue) and the command line (`cli`, a module of the
///    binary, which reaches the library through `sinew::` paths).
const LAYERS: &[&[&str]] = &[
    &["scene", "anim", "skin", "mc", "camera", "view", "controls", "focus", "watch", "env", "word_hash"],
    &["render", "assets", "ik", "spring", "constraint", "plot"],
    &["model", "instance", "playback", "check", "loader"],
    &["crowd", "skeleton", "highlight", "items", "motion"],
    &["ui", "file_dialog", "settings"],
    &["headless", "export", "frame_bench", "load_bench", "viewer"],
    &["app", "cli"],
];

#[test]
fn the_source_keeps_the_house_rules() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = read_sources(&root.join("src"));
    assert!(files.len() > 20, "read only {} files under src/", files.len());
    let report = check(&files, LAYERS);
    assert!(report.is_empty(), "the house rules are broken:\n{}", report.describe());
}

/// Prints the top-level import graph as the checks see it (`cargo test --release --test
/// architecture -- --ignored --nocapture`): for placing a new module in [`LAYERS`].
#[test]
#[ignore]
fn print_the_import_graph() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = read_sources(&root.join("src"));
    for (folder, edges) in import_graphs(&files) {
        println!("{}:", if folder.is_empty() { "crate".to_string() } else { folder.join("::") });
        for ((from, to), places) in edges {
            println!("  {from} -> {to}");
            places.0.iter().for_each(|p| println!("      {p}"));
        }
    }
}

/// What [`check`] found.
#[derive(Debug, Default)]
struct Report {
    /// One line per circle: its modules, then each edge with where it is mentioned.
    circles: Vec<String>,
    upward: Vec<String>,
    /// Top-level modules missing from the layer table.
    unlayered: Vec<String>,
    /// (file, line, function name, length).
    long_fns: Vec<(String, usize, String, usize)>,
}

impl Report {
    fn is_empty(&self) -> bool {
        self.circles.is_empty() && self.upward.is_empty() && self.unlayered.is_empty() && self.long_fns.is_empty()
    }

    fn describe(&self) -> String {
        let mut s = String::new();
        if !self.circles.is_empty() {
            writeln!(s, "import circles ({}):", self.circles.len()).unwrap();
            self.circles.iter().for_each(|c| writeln!(s, "  {c}").unwrap());
        }
        if !self.upward.is_empty() {
            writeln!(s, "upward imports against the layer table ({}):", self.upward.len()).unwrap();
            self.upward.iter().for_each(|c| writeln!(s, "  {c}").unwrap());
        }
        if !self.unlayered.is_empty() {
            writeln!(s, "top-level modules missing from the layer table: {}", self.unlayered.join(", ")).unwrap();
        }
        if !self.long_fns.is_empty() {
            writeln!(s, "functions longer than {MAX_FN_LINES} lines ({}):", self.long_fns.len()).unwrap();
            for (file, line, name, len) in &self.long_fns {
                writeln!(s, "  {file}:{line} fn {name}: {len} lines").unwrap();
            }
        }
        s
    }
}

/// Every `.rs` file under `dir`, as (path relative to the crate, e.g. `src/a/b.rs`; text).
fn read_sources(dir: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    let base = dir.parent().expect("src has a parent");
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("cannot read {}: {e}", d.display())) {
            let path = entry.expect("directory entry").path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let rel = path.strip_prefix(base).expect("under the crate").to_string_lossy().replace('\\', "/");
                let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {rel}: {e}"));
                out.push((rel, text));
            }
        }
    }
    out.sort();
    out
}

/// Checks `files` (paths like `src/a/b.rs`) against every rule, with `layers` bottom to top.
fn check(files: &[(String, String)], layers: &[&[&str]]) -> Report {
    let mut report = Report::default();
    for (path, text) in files {
        let code = blank_test_items(&blank_literals(text));
        for (name, line, len) in long_functions(&code) {
            report.long_fns.push((path.clone(), line, name, len));
        }
    }
    let graphs = import_graphs(files);
    for (folder, edges) in &graphs {
        report.circles.extend(circles(folder, edges));
    }
    let layer_of = |m: &str| layers.iter().position(|l| l.contains(&m));
    for m in ModuleTree::of(files).children(&[]) {
        if layer_of(&m).is_none() {
            report.unlayered.push(m);
        }
    }
    if let Some(top) = graphs.get(&Vec::new()) {
        for ((from, to), place) in top {
            if let (Some(a), Some(b)) = (layer_of(from), layer_of(to))
                && b > a
            {
                report.upward.push(format!("{from} (layer {a}) → {to} (layer {b}): {place}"));
            }
        }
    }
    report
}

/// Per folder (its module path; empty for the crate's top level): each import edge between
/// two of its children, with the places it is mentioned.
type Graphs = BTreeMap<Vec<String>, BTreeMap<(String, String), Places>>;

/// Where one edge is mentioned, in file order.
#[derive(Debug, Default)]
struct Places(Vec<String>);

impl std::fmt::Display for Places {
    /// The first place, and how many more there are.
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{}", self.0.first().map_or("", String::as_str))?;
        if self.0.len() > 1 {
            write!(f, " (+{} more)", self.0.len() - 1)?;
        }
        Ok(())
    }
}

/// The import graphs of `files`: the top level's and each module folder's.
fn import_graphs(files: &[(String, String)]) -> Graphs {
    let tree = ModuleTree::of(files);
    let mut graphs = Graphs::new();
    for (path, text) in files {
        let Some(here) = module_path(path) else { continue };
        let code = blank_test_items(&blank_literals(text));
        for (line, target) in mentions(&code, &here) {
            let place = format!("{path}:{line} mentions {}", target.join("::"));
            // The top level, then every folder above this file.
            for depth in 0..here.len() {
                let folder = &here[..depth];
                let (from, Some(to)) = (&here[depth], target.get(depth)) else { continue };
                if target[..depth] != *folder || from == to || !tree.has_child(folder, to) {
                    continue;
                }
                let graph = graphs.entry(folder.to_vec()).or_default();
                graph.entry((from.clone(), to.clone())).or_default().0.push(place.clone());
            }
        }
    }
    graphs
}

/// The module folders and their children, from the file paths.
struct ModuleTree {
    /// Folder module path → child module names (`mod.rs` excluded).
    children: BTreeMap<Vec<String>, BTreeSet<String>>,
}

impl ModuleTree {
    fn of(files: &[(String, String)]) -> Self {
        let mut children: BTreeMap<Vec<String>, BTreeSet<String>> = BTreeMap::new();
        for (path, _) in files {
            let Some(m) = module_path(path) else { continue };
            for k in 0..m.len() {
                children.entry(m[..k].to_vec()).or_default().insert(m[k].clone());
            }
        }
        Self { children }
    }

    fn has_child(&self, folder: &[String], name: &str) -> bool {
        self.children.get(folder).is_some_and(|c| c.contains(name))
    }

    fn children(&self, folder: &[String]) -> Vec<String> {
        self.children.get(folder).map(|c| c.iter().cloned().collect()).unwrap_or_default()
    }
}

/// The module path of a library file (`src/a/b.rs` → `a::b`, `src/a/mod.rs` → `a`,
/// `src/lib.rs` → the root); `None` for the binary's `src/main.rs`.
fn module_path(path: &str) -> Option<Vec<String>> {
    let rel = path.strip_prefix("src/")?.strip_suffix(".rs")?;
    if rel == "main" {
        return None;
    }
    let mut parts: Vec<String> = rel.split('/').map(str::to_string).collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib")) {
        parts.pop();
    }
    Some(parts)
}

/// The circles of one graph (its strongly connected components with more than one module),
/// each with the edges inside it and where they are mentioned.
fn circles(folder: &[String], edges: &BTreeMap<(String, String), Places>) -> Vec<String> {
    let nodes: BTreeSet<&String> = edges.keys().flat_map(|(a, b)| [a, b]).collect();
    let reaches = |from: &String| -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.clone()];
        while let Some(n) = stack.pop() {
            for (a, b) in edges.keys() {
                if *a == n && seen.insert(b.clone()) {
                    stack.push(b.clone());
                }
            }
        }
        seen
    };
    let reach: BTreeMap<&String, BTreeSet<String>> = nodes.iter().map(|&n| (n, reaches(n))).collect();
    let mut done = BTreeSet::new();
    let mut out = Vec::new();
    let prefix = |m: &str| if folder.is_empty() { m.to_string() } else { format!("{}::{m}", folder.join("::")) };
    for &n in &nodes {
        if done.contains(n) || !reach[n].contains(n) {
            continue;
        }
        let component: BTreeSet<String> = reach[n].iter().filter(|m| reach[*m].contains(n)).cloned().collect();
        done.extend(component.iter().cloned());
        let names: Vec<String> = component.iter().map(|m| prefix(m)).collect();
        let mut line = format!("{}:", names.join(" ↔ "));
        for ((a, b), place) in edges {
            if component.contains(a) && component.contains(b) {
                write!(line, " [{} → {}: {place}]", prefix(a), prefix(b)).unwrap();
            }
        }
        out.push(line);
    }
    out
}

/// `text` with comments, string and character literals replaced by spaces (newlines kept).
fn blank_literals(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out: Vec<char> = Vec::with_capacity(c.len());
    let blank = |out: &mut Vec<char>, s: &[char]| out.extend(s.iter().map(|&ch| if ch == '\n' { '\n' } else { ' ' }));
    let ident = |ch: char| ch.is_alphanumeric() || ch == '_';
    let mut i = 0;
    while i < c.len() {
        let prev_ident = i > 0 && ident(c[i - 1]);
        let end = if c[i] == '/' && c.get(i + 1) == Some(&'/') {
            c[i..].iter().position(|&ch| ch == '\n').map_or(c.len(), |k| i + k)
        } else if c[i] == '/' && c.get(i + 1) == Some(&'*') {
            let (mut depth, mut j) = (0usize, i);
            while j < c.len() {
                if c[j] == '/' && c.get(j + 1) == Some(&'*') {
                    depth += 1;
                    j += 2;
                } else if c[j] == '*' && c.get(j + 1) == Some(&'/') {
                    depth -= 1;
                    j += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    j += 1;
                }
            }
            j
        } else if !prev_ident && let Some(j) = raw_string_end(&c, i) {
            j
        } else if c[i] == '"' {
            let mut j = i + 1;
            while j < c.len() && c[j] != '"' {
                j += if c[j] == '\\' { 2 } else { 1 };
            }
            j + 1
        } else if c[i] == '\'' && c.get(i + 1) == Some(&'\\') {
            // Past the backslash and the escaped character (`'\''`, `'\u{..}'`).
            let mut j = i + 3;
            while j < c.len() && c[j] != '\'' {
                j += 1;
            }
            j + 1
        } else if c[i] == '\'' && c.get(i + 2) == Some(&'\'') {
            i + 3
        } else {
            out.push(c[i]);
            i += 1;
            continue;
        };
        let end = end.min(c.len());
        blank(&mut out, &c[i..end]);
        i = end;
    }
    out.into_iter().collect()
}

/// Where a raw string (`r"..."`, `r#"..."#`, `br".."`) starting at `i` ends, if one does.
fn raw_string_end(c: &[char], i: usize) -> Option<usize> {
    let mut j = i;
    if c.get(j) == Some(&'b') {
        j += 1;
    }
    if c.get(j) != Some(&'r') {
        return None;
    }
    j += 1;
    let hashes = c[j..].iter().take_while(|&&ch| ch == '#').count();
    j += hashes;
    if c.get(j) != Some(&'"') {
        return None;
    }
    j += 1;
    while j < c.len() {
        if c[j] == '"' && c[j + 1..].iter().take(hashes).filter(|&&ch| ch == '#').count() == hashes {
            return Some(j + 1 + hashes);
        }
        j += 1;
    }
    Some(c.len())
}

/// `code` (literals already blanked) with every item under `#[cfg(test)]` blanked: from the
/// attribute to the item's closing brace or semicolon.
fn blank_test_items(code: &str) -> String {
    const ATTR: &str = "#[cfg(test)]";
    let mut out: Vec<char> = code.chars().collect();
    let text: Vec<char> = out.clone();
    let attr: Vec<char> = ATTR.chars().collect();
    let mut i = 0;
    while i + attr.len() <= text.len() {
        if text[i..i + attr.len()] != attr[..] {
            i += 1;
            continue;
        }
        // The item's end: the first `;` or balanced `{..}` outside brackets.
        let mut j = i + attr.len();
        let mut depth = 0i32;
        // Further attributes (`#[..]`) sit in brackets and are skipped with them.
        while j < text.len() {
            match text[j] {
                '(' | '[' => depth += 1,
                ')' | ']' => depth -= 1,
                ';' if depth == 0 => break,
                '{' if depth == 0 => {
                    j = matching_brace(&text, j);
                    break;
                }
                _ => {}
            }
            j += 1;
        }
        let end = (j + 1).min(text.len());
        for ch in &mut out[i..end] {
            if *ch != '\n' {
                *ch = ' ';
            }
        }
        i = end;
    }
    out.into_iter().collect()
}

/// The index of the `}` that closes the `{` at `open` (the last index when unbalanced).
fn matching_brace(c: &[char], open: usize) -> usize {
    let mut depth = 0usize;
    for (k, &ch) in c.iter().enumerate().skip(open) {
        match ch {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    c.len().saturating_sub(1)
}

/// A token of blanked code: an identifier, `::`, or one other character.
#[derive(Debug, PartialEq)]
enum Tok {
    Ident(String),
    Path,
    Punct(char),
}

/// The tokens of `code` with their line numbers (from 1).
fn tokens(code: &str) -> Vec<(Tok, usize)> {
    let c: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch.is_alphanumeric() || ch == '_' {
            let start = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push((Tok::Ident(c[start..i].iter().collect()), line));
        } else if ch == ':' && c.get(i + 1) == Some(&':') {
            out.push((Tok::Path, line));
            i += 2;
        } else {
            out.push((Tok::Punct(ch), line));
            i += 1;
        }
    }
    out
}

/// Every path in `code` that starts at `crate`, `super` or `self`, resolved against the
/// file's module path `here`, with its line; `{..}` groups of `use` lines expanded.
fn mentions(code: &str, here: &[String]) -> Vec<(usize, Vec<String>)> {
    let toks = tokens(code);
    let mut out = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        let starts = matches!(&toks[i].0, Tok::Ident(s) if s == "crate" || s == "super" || s == "self")
            && toks.get(i + 1).is_some_and(|t| t.0 == Tok::Path)
            && (i == 0 || toks[i - 1].0 != Tok::Path);
        if !starts {
            i += 1;
            continue;
        }
        let line = toks[i].1;
        let mut paths = Vec::new();
        i = use_tree(&toks, i, Vec::new(), &mut paths);
        for p in paths {
            if let Some(abs) = resolve(&p, here) {
                out.push((line, abs));
            }
        }
    }
    out
}

/// Reads one path or use tree from `toks[i]` on, appending each full path (after `prefix`)
/// to `out`; returns the index after it.
fn use_tree(toks: &[(Tok, usize)], mut i: usize, mut prefix: Vec<String>, out: &mut Vec<Vec<String>>) -> usize {
    loop {
        match toks.get(i).map(|t| &t.0) {
            Some(Tok::Ident(s)) => {
                prefix.push(s.clone());
                i += 1;
            }
            Some(Tok::Punct('{')) => {
                i += 1;
                loop {
                    match toks.get(i).map(|t| &t.0) {
                        Some(Tok::Punct('}')) | None => return i + 1,
                        Some(Tok::Punct(',')) => i += 1,
                        _ => i = use_tree(toks, i, prefix.clone(), out),
                    }
                }
            }
            Some(Tok::Punct('*')) => {
                out.push(prefix);
                return i + 1;
            }
            _ => {
                out.push(prefix);
                return i;
            }
        }
        if toks.get(i).map(|t| &t.0) == Some(&Tok::Path) {
            i += 1;
        } else {
            // `X as Y`: the name is X's.
            if matches!(toks.get(i).map(|t| &t.0), Some(Tok::Ident(s)) if s == "as") {
                i += 2;
            }
            out.push(prefix);
            return i;
        }
    }
}

/// `path` (from `crate`, `super` or `self`; `self` inside a group names the group's prefix)
/// as a path from the crate root, seen from module `here`.
fn resolve(path: &[String], here: &[String]) -> Option<Vec<String>> {
    let mut abs: Vec<String> = here.to_vec();
    let mut rest = path;
    match rest.first().map(String::as_str) {
        Some("crate") => {
            abs.clear();
            rest = &rest[1..];
        }
        Some("self") => rest = &rest[1..],
        Some("super") => {
            while rest.first().map(String::as_str) == Some("super") {
                abs.pop()?;
                rest = &rest[1..];
            }
        }
        _ => return None,
    }
    abs.extend(rest.iter().filter(|s| *s != "self").cloned());
    Some(abs)
}

/// The functions in `code` (test items already blanked) longer than [`MAX_FN_LINES`]:
/// (name, line of `fn`, lines from `fn` to the closing brace).
fn long_functions(code: &str) -> Vec<(String, usize, usize)> {
    let c: Vec<char> = code.chars().collect();
    let line_at: Vec<usize> = c
        .iter()
        .scan(1usize, |line, &ch| {
            let here = *line;
            if ch == '\n' {
                *line += 1;
            }
            Some(here)
        })
        .collect();
    let ident = |ch: char| ch.is_alphanumeric() || ch == '_';
    let mut out = Vec::new();
    let mut i = 0;
    while i + 2 < c.len() {
        let is_fn = c[i] == 'f' && c[i + 1] == 'n' && c[i + 2].is_whitespace() && (i == 0 || !ident(c[i - 1]));
        if !is_fn {
            i += 1;
            continue;
        }
        let mut j = i + 2;
        while j < c.len() && c[j].is_whitespace() {
            j += 1;
        }
        let name: String = c[j..].iter().take_while(|&&ch| ident(ch)).collect();
        if name.is_empty() {
            // A function pointer type (`fn(u32)`).
            i += 2;
            continue;
        }
        // The body: the first `{` outside brackets, unless a `;` (no body) comes first.
        let mut depth = 0i32;
        let mut body = None;
        while j < c.len() {
            match c[j] {
                '(' | '[' => depth += 1,
                ')' | ']' => depth -= 1,
                ';' if depth == 0 => break,
                '{' if depth == 0 => {
                    body = Some(j);
                    break;
                }
                _ => {}
            }
            j += 1;
        }
        if let Some(open) = body {
            let close = matching_brace(&c, open);
            let len = line_at[close] - line_at[i] + 1;
            if len > MAX_FN_LINES {
                out.push((name, line_at[i], len));
            }
        }
        // Nested functions are measured on their own too.
        i = j.max(i + 2);
    }
    out
}

/// The checks themselves, on small files written here.
mod fixture {
    use super::*;

    fn files(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter().map(|(p, t)| (p.to_string(), t.to_string())).collect()
    }

    /// A function `name` of `lines` lines.
    fn function(name: &str, lines: usize) -> String {
        let mut f = format!("pub fn {name}() -> u32 {{\n    let mut x = 0;\n");
        for _ in 0..lines - 4 {
            f.push_str("    x += 1;\n");
        }
        f.push_str("    x\n}\n");
        f
    }

    const LAYERS: &[&[&str]] = &[&["low", "other"], &["mid"], &["high", "top"]];

    /// A clean crate: imports point down, no circles, short functions; test code, comments and
    /// strings that name anything at all do not count.
    fn clean() -> Vec<(String, String)> {
        let low = format!(
            "//! See [`crate::high`].\n\
             pub fn f() -> &'static str {{ \"crate::high::g\" }}\n\
             pub fn c() -> [char; 4] {{ ['{{', '\\'', '\"', '\\u{{7d}}'] }}\n\
             pub fn s() -> &'static [u8] {{ br#\"crate::high \"{{\"#.as_slice() }}\n\
             pub fn t() -> &'static str {{ \"\\\" }} crate::high \\\"\" }}\n\
             /* crate::high /* nested */ crate::high */\n\
             #[cfg(test)]\nmod tests {{\n    use crate::high::*;\n{}}}\n\
             #[cfg(test)]\nfn helper() -> u32 {{ crate::mid::h() }}\n",
            function("long_but_a_test", 200)
        );
        files(&[
            ("src/lib.rs", "pub mod low;\npub mod other;\npub mod mid;\npub mod high;\n"),
            ("src/low.rs", &low),
            ("src/other.rs", "use crate::low::f;\npub fn o() { f(); }\n"),
            ("src/mid/mod.rs", "mod a;\nmod b;\npub use a::h;\nuse crate::{low, other::o};\n"),
            ("src/mid/a.rs", "use super::b::B;\npub fn h() -> u32 { crate::low::f(); 1 }\n"),
            ("src/mid/b.rs", "pub struct B;\nuse super::h as _;\n"),
            ("src/high.rs", &format!("use crate::mid::{{self, h}};\n{}", function("just_fits", MAX_FN_LINES))),
            ("src/main.rs", &function("main", 30)),
            ("src/top.rs", "pub struct T;\n"),
        ])
    }

    #[test]
    fn literals_and_comments_hide_only_themselves() {
        let code = blank_literals(concat!(
            "let c = ['{', '\\'', '\"', '\\u{7d}'];\n",
            "let s = br#\"crate::a \"{\"#;\n",
            "let t = \"\\\" } crate::a \\\"\";\n",
            "/* crate::a /* nested */ crate::a */ let l: &'static str = x;\n",
            "crate::b::f(); // crate::a\n",
        ));
        assert_eq!(mentions(&code, &["m".to_string()]), vec![(5, vec!["b".to_string(), "f".to_string()])]);
        // Every brace here is inside a literal: none may be left to unbalance a body.
        assert_eq!(code.matches(['{', '}']).count(), 0, "{code}");
        assert_eq!(code.lines().count(), 5);
        assert!(code.contains("&'static str"), "{code}");
    }

    #[test]
    fn a_clean_crate_passes() {
        let report = check(&clean(), LAYERS);
        assert!(report.is_empty(), "{}", report.describe());
    }

    #[test]
    fn a_top_level_circle_through_an_inline_path_is_found() {
        let mut f = clean();
        // low → other by an inline call; other → low already.
        f[1].1.push_str("pub fn g() { crate::other::o() }\n");
        let report = check(&f, LAYERS);
        assert_eq!(report.circles.len(), 1, "{}", report.describe());
        let c = &report.circles[0];
        assert!(c.starts_with("low ↔ other:"), "{c}");
        assert!(c.contains("src/low.rs:") && c.contains("mentions other::o"), "{c}");
        assert!(c.contains("src/other.rs:1 mentions low::f"), "{c}");
        assert!(report.upward.is_empty() && report.long_fns.is_empty(), "{}", report.describe());
    }

    #[test]
    fn a_circle_of_submodules_is_found() {
        let mut f = clean();
        // mid::b → mid::a through a `super::{..}` group; mid::a → mid::b already.
        f[5].1.push_str("use super::{a::h, B as _};\n");
        let report = check(&f, LAYERS);
        assert_eq!(
            report.circles,
            vec![
                "mid::a ↔ mid::b: [mid::a → mid::b: src/mid/a.rs:1 mentions mid::b::B] \
             [mid::b → mid::a: src/mid/b.rs:3 mentions mid::a::h]"
                    .to_string()
            ]
        );
    }

    #[test]
    fn an_upward_import_is_found_re_exports_included() {
        let mut f = clean();
        // Nothing imports `top`, so this is upward without being a circle.
        f[2].1.push_str("pub use crate::top::T;\n");
        let report = check(&f, LAYERS);
        assert_eq!(report.upward, vec!["other (layer 0) → top (layer 2): src/other.rs:3 mentions top::T".to_string()]);
        assert!(report.circles.is_empty(), "{}", report.describe());
    }

    #[test]
    fn a_module_missing_from_the_table_is_named() {
        let mut f = clean();
        f.push(("src/stray.rs".into(), "pub fn s() {}\n".into()));
        assert_eq!(check(&f, LAYERS).unlayered, vec!["stray".to_string()]);
    }

    #[test]
    fn a_long_function_is_listed_with_its_file_line_and_length() {
        let mut f = clean();
        f[2].1.push_str(&function("too_long", MAX_FN_LINES + 1));
        f[7].1.push_str(&format!("impl X {{\n    {}}}\n", function("also_long", 150).replace('\n', "\n    ")));
        let report = check(&f, LAYERS);
        assert_eq!(
            report.long_fns,
            vec![
                ("src/other.rs".to_string(), 3, "too_long".to_string(), MAX_FN_LINES + 1),
                ("src/main.rs".to_string(), 32, "also_long".to_string(), 150),
            ]
        );
        let text = report.describe();
        assert!(text.contains("src/other.rs:3 fn too_long: 121 lines"), "{text}");
    }
}
