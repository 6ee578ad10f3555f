//! The import graph between the files of the library, read from their source. About 650
//! lines: the path resolver and the rules it checks are read together.
//!
//! Every `use` declaration and every path in code (`crate::…`, `super::…`, `self::…`, or from
//! a submodule's name) is resolved to
//! the file that defines the item (through `pub use` re-exports), which gives a graph of
//! files. The solver core must stay layered and acyclic so that each floor can be read,
//! tested and reused without the ones above it:
//!
//! - `numerics` imports nothing of the crate;
//! - `model` imports only `numerics` and `model`;
//! - `analysis` imports only `numerics`, `model` and `analysis`;
//! - no two files of these three folders import each other, directly or through others;
//! - nor do two files of the app (`src/app`);
//! - only the app (`src/app`, `src/main.rs`) names the user-interface crates, and the web
//!   app's compute worker (`src/bin/fracride-worker.rs`) the browser's.
//!
//! A module's `pub use` of items from its own submodules declares its public face and is not
//! counted as a dependency (the submodule may use its parent's items); paths through such a
//! re-export are followed to the submodule that defines the item.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The layers of the core and which layers each may import.
const LAYERS: [(&str, &[&str]); 3] = [
    ("numerics", &["numerics"]),
    ("model", &["numerics", "model"]),
    ("analysis", &["numerics", "model", "analysis"]),
];

/// Crates that only the app may name.
const UI_CRATES: [&str; 4] = ["egui", "eframe", "web_sys", "wasm_bindgen"];

/// Of those, the browser's, which the web app's compute worker names too.
const WEB_CRATES: [&str; 2] = ["web_sys", "wasm_bindgen"];

/// Module path (`["model", "params"]`) of a library file, relative to `src/`.
type ModulePath = Vec<String>;

/// One parsed source file of the library.
struct SourceFile {
    /// Path relative to the crate root, e.g. `src/model/params/mod.rs`.
    display: String,
    uses: Vec<PathUse>,
}

/// One path found in a file: where it is written and what it names.
struct PathUse {
    /// The module (file module plus inline `mod` blocks) the path is written in.
    scope: ModulePath,
    segments: Vec<String>,
    /// Written in a `use` declaration (where a leading plain name may be a submodule).
    in_use: bool,
    /// A `pub use` (re-export).
    public: bool,
    /// The name a `use … as name` gives the item.
    alias: Option<String>,
}

fn rust_files(dir: &Path, files: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("readable source folder") {
        let path = entry.expect("readable entry").path();
        if path.is_dir() {
            rust_files(&path, files);
        } else if path.extension().is_some_and(|ext| ext == "rs") {
            files.push(path);
        }
    }
}

/// The source with comments, string literals and character literals blanked out (newlines
/// kept), so that only code remains.
fn code_only(source: &str) -> String {
    let chars: Vec<char> = source.chars().collect();
    let mut out = String::with_capacity(source.len());
    let blank = |c: char| if c == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && !is_ident_char(prev(&chars, i))
        {
            // Raw string r"…" or r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while chars.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if chars.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            while j < chars.len() {
                if chars[j] == '"' && (0..hashes).all(|h| chars.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            out.extend(chars[i..j.min(chars.len())].iter().map(|&c| blank(c)));
            i = j;
        } else if c == '"' {
            let mut j = i + 1;
            while j < chars.len() && chars[j] != '"' {
                j += if chars[j] == '\\' { 2 } else { 1 };
            }
            let end = (j + 1).min(chars.len());
            out.extend(chars[i..end].iter().map(|&c| blank(c)));
            i = end;
        } else if c == '\'' {
            // A character literal ('x', '\n', '\u{..}'); otherwise a lifetime.
            let end = if next == Some('\\') {
                chars[i + 2..]
                    .iter()
                    .position(|&c| c == '\'')
                    .map(|p| i + 2 + p + 1)
            } else if chars.get(i + 2) == Some(&'\'') {
                Some(i + 3)
            } else {
                None
            };
            match end {
                Some(end) => {
                    out.extend(chars[i..end].iter().map(|&c| blank(c)));
                    i = end;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn prev(chars: &[char], i: usize) -> char {
    if i == 0 {
        ' '
    } else {
        chars[i - 1]
    }
}

fn is_ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Identifiers, `::` and single punctuation characters.
fn tokens(code: &str) -> Vec<String> {
    let chars: Vec<char> = code.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if is_ident_char(c) {
            let start = i;
            while i < chars.len() && is_ident_char(chars[i]) {
                i += 1;
            }
            tokens.push(chars[start..i].iter().collect());
        } else if c == ':' && chars.get(i + 1) == Some(&':') {
            tokens.push("::".to_owned());
            i += 2;
        } else {
            tokens.push(c.to_string());
            i += 1;
        }
    }
    tokens
}

/// Expands a use tree starting at `tokens[*i]` into full paths, prefixed by `prefix`.
/// Each path comes with the name an `as` gives it.
fn use_tree(
    tokens: &[String],
    i: &mut usize,
    prefix: &[String],
    paths: &mut Vec<(Vec<String>, Option<String>)>,
) {
    let mut path = prefix.to_vec();
    loop {
        match tokens.get(*i).map(String::as_str) {
            Some("{") => {
                *i += 1;
                while tokens.get(*i).is_some_and(|t| t != "}") {
                    use_tree(tokens, i, &path, paths);
                    if tokens.get(*i).is_some_and(|t| t == ",") {
                        *i += 1;
                    }
                }
                *i += 1;
                return;
            }
            Some("*") => {
                *i += 1;
                paths.push((path, None));
                return;
            }
            Some("self") if !path.is_empty() => {
                *i += 1;
            }
            Some(segment) if segment.chars().all(is_ident_char) => {
                path.push(segment.to_owned());
                *i += 1;
                if tokens.get(*i).is_some_and(|t| t == "::") {
                    *i += 1;
                    continue;
                }
                if tokens.get(*i).is_some_and(|t| t == "as") {
                    let alias = tokens.get(*i + 1).cloned();
                    *i += 2;
                    paths.push((path, alias));
                    return;
                }
            }
            _ => {}
        }
        paths.push((path, None));
        return;
    }
}

/// The segments of the path in code that starts at `tokens[start]`, and the index after it.
fn code_path(tokens: &[String], start: usize) -> (Vec<String>, usize) {
    let mut segments = vec![tokens[start].clone()];
    let mut j = start + 1;
    while tokens.get(j).is_some_and(|t| t == "::")
        && tokens
            .get(j + 1)
            .is_some_and(|t| t.chars().all(is_ident_char))
    {
        segments.push(tokens[j + 1].clone());
        j += 2;
    }
    (segments, j)
}

fn parse(display: String, module: ModulePath, source: &str) -> SourceFile {
    let tokens = tokens(&code_only(source));
    let mut uses = Vec::new();
    // Inline `mod name {` blocks: the name and the brace depth outside them.
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0;
    let mut i = 0;
    while i < tokens.len() {
        let token = tokens[i].as_str();
        let scope = || {
            let mut scope = module.clone();
            scope.extend(inline.iter().map(|(name, _)| name.clone()));
            scope
        };
        match token {
            "{" => depth += 1,
            "}" => {
                depth -= 1;
                if inline.last().is_some_and(|&(_, d)| d == depth) {
                    inline.pop();
                }
            }
            "mod" if tokens.get(i + 2).is_some_and(|t| t == "{") => {
                inline.push((tokens[i + 1].clone(), depth));
                depth += 1;
                i += 3;
                continue;
            }
            "use" => {
                let public = i > 0 && (tokens[i - 1] == "pub" || tokens[i - 1] == ")");
                let mut j = i + 1;
                if tokens.get(j).is_some_and(|t| t == "::") {
                    j += 1;
                }
                let mut paths = Vec::new();
                use_tree(&tokens, &mut j, &[], &mut paths);
                let scope = scope();
                for (segments, alias) in paths {
                    uses.push(PathUse {
                        scope: scope.clone(),
                        segments,
                        in_use: true,
                        public,
                        alias,
                    });
                }
                while tokens.get(j).is_some_and(|t| t != ";") {
                    j += 1;
                }
                i = j + 1;
                continue;
            }
            // A path in code: from `crate`, `super`, `self`, or a plain name (`teach::Teaching`,
            // which names a file when the name is a submodule of the scope).
            _ if is_ident_char(token.chars().next().unwrap_or(' '))
                && tokens.get(i + 1).is_some_and(|t| t == "::")
                && (i == 0 || (tokens[i - 1] != "::" && tokens[i - 1] != "$")) =>
            {
                let (segments, next) = code_path(&tokens, i);
                uses.push(PathUse {
                    scope: scope(),
                    segments,
                    in_use: false,
                    public: false,
                    alias: None,
                });
                i = next;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    SourceFile { display, uses }
}

/// The library's files by module path, and the re-exports of each: item name → the full path
/// it re-exports.
struct Library {
    files: BTreeMap<ModulePath, SourceFile>,
}

impl Library {
    fn read() -> Self {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut paths = Vec::new();
        rust_files(&root, &mut paths);
        let mut files = BTreeMap::new();
        for path in paths {
            let relative = path.strip_prefix(&root).expect("under src");
            let parts: Vec<String> = relative
                .with_extension("")
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            // The binaries are crates of their own.
            if parts[0] == "bin" || parts == ["main"] {
                continue;
            }
            let module: ModulePath = match parts.as_slice() {
                [only] if only == "lib" => Vec::new(),
                [parent @ .., last] if last == "mod" => parent.to_vec(),
                _ => parts,
            };
            let source = fs::read_to_string(&path).expect("readable source");
            let display = format!("src/{}", relative.display());
            files.insert(module.clone(), parse(display, module, &source));
        }
        Self { files }
    }

    /// The absolute path a written path names, or `None` for another crate's.
    fn absolute(&self, written: &PathUse) -> Option<Vec<String>> {
        let segments = &written.segments;
        let mut base = written.scope.clone();
        let mut rest = &segments[..];
        match segments.first().map(String::as_str) {
            Some("crate") => {
                base.clear();
                rest = &segments[1..];
            }
            Some("self") => rest = &segments[1..],
            Some("super") => {
                while rest.first().is_some_and(|s| s == "super") {
                    base.pop();
                    rest = &rest[1..];
                }
            }
            Some(first) => {
                // A plain name is a submodule of the current module, or (in a `use`) a crate,
                // or (in code) an imported or local name, whose `use` is counted where it is.
                let mut child = base.clone();
                child.push(first.to_owned());
                if !self.is_module(&child) {
                    return None;
                }
            }
            None => return None,
        }
        base.extend(rest.iter().cloned());
        Some(base)
    }

    fn is_module(&self, path: &[String]) -> bool {
        self.files.keys().any(|module| module.starts_with(path))
    }

    /// The file defining what `path` names: the deepest module file on the path, followed
    /// through that file's imports of the item (a re-export, or a private `use`, which the
    /// module's children see as well), under the name an `as` gives it.
    fn defining_file(&self, path: &[String], hops: usize) -> ModulePath {
        let module = (0..=path.len())
            .rev()
            .map(|k| path[..k].to_vec())
            .find(|prefix| self.files.contains_key(prefix))
            .expect("the crate root is a file");
        let Some(item) = path.get(module.len()) else {
            return module;
        };
        if hops < 8 {
            let imports = self.files[&module]
                .uses
                .iter()
                .filter(|u| u.in_use && u.scope == module);
            for written in imports {
                let Some(target) = self.absolute(written) else {
                    continue;
                };
                if written.alias.as_ref().or(target.last()) == Some(item) {
                    let mut through = target.clone();
                    through.extend(path[module.len() + 1..].iter().cloned());
                    return self.defining_file(&through, hops + 1);
                }
            }
        }
        module
    }

    /// File → the files it depends on.
    fn graph(&self) -> BTreeMap<ModulePath, BTreeSet<ModulePath>> {
        let mut graph = BTreeMap::new();
        for (module, file) in &self.files {
            let edges: &mut BTreeSet<ModulePath> = graph.entry(module.clone()).or_default();
            for written in &file.uses {
                let Some(path) = self.absolute(written) else {
                    continue;
                };
                let target = self.defining_file(&path, 0);
                let declares_submodule = written.public && target.starts_with(module);
                if target != *module && !declares_submodule {
                    edges.insert(target);
                }
            }
        }
        graph
    }

    fn name(&self, module: &ModulePath) -> &str {
        &self.files[module].display
    }
}

/// The strongly connected components with more than one file among `nodes` (Tarjan).
fn cycles(
    graph: &BTreeMap<ModulePath, BTreeSet<ModulePath>>,
    nodes: &BTreeSet<ModulePath>,
) -> Vec<Vec<ModulePath>> {
    struct Search<'a> {
        graph: &'a BTreeMap<ModulePath, BTreeSet<ModulePath>>,
        nodes: &'a BTreeSet<ModulePath>,
        index: BTreeMap<ModulePath, usize>,
        low: BTreeMap<ModulePath, usize>,
        stack: Vec<ModulePath>,
        components: Vec<Vec<ModulePath>>,
    }
    impl Search<'_> {
        fn visit(&mut self, node: &ModulePath) {
            let index = self.index.len();
            self.index.insert(node.clone(), index);
            self.low.insert(node.clone(), index);
            self.stack.push(node.clone());
            for next in self.graph[node].iter().filter(|n| self.nodes.contains(*n)) {
                if !self.index.contains_key(next) {
                    self.visit(next);
                    let low = self.low[node].min(self.low[next]);
                    self.low.insert(node.clone(), low);
                } else if self.stack.contains(next) {
                    let low = self.low[node].min(self.index[next]);
                    self.low.insert(node.clone(), low);
                }
            }
            if self.low[node] == index {
                let at = self.stack.iter().position(|n| n == node).expect("on stack");
                let component = self.stack.split_off(at);
                if component.len() > 1 {
                    self.components.push(component);
                }
            }
        }
    }
    let mut search = Search {
        graph,
        nodes,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        components: Vec::new(),
    };
    for node in nodes {
        if !search.index.contains_key(node) {
            search.visit(node);
        }
    }
    search.components
}

fn layer(module: &ModulePath) -> &str {
    module.first().map_or("the crate root", String::as_str)
}

fn in_layers(module: &ModulePath, layers: &[&str]) -> bool {
    module
        .first()
        .is_some_and(|first| layers.contains(&first.as_str()))
}

fn describe(library: &Library, components: &[Vec<ModulePath>]) -> String {
    components
        .iter()
        .map(|component| {
            let names: Vec<&str> = component.iter().map(|m| library.name(m)).collect();
            format!("  {{{}}}", names.join(", "))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_core_has_no_cycle_between_files() {
    let library = Library::read();
    let graph = library.graph();
    let core: BTreeSet<ModulePath> = library
        .files
        .keys()
        .filter(|m| in_layers(m, &["numerics", "model", "analysis"]))
        .cloned()
        .collect();
    assert!(core.len() > 20, "found only {} core files", core.len());
    let found = cycles(&graph, &core);
    assert!(
        found.is_empty(),
        "files of the core that import each other:\n{}",
        describe(&library, &found)
    );
}

#[test]
fn the_app_has_no_cycle_between_files() {
    let library = Library::read();
    let graph = library.graph();
    let app: BTreeSet<ModulePath> = library
        .files
        .keys()
        .filter(|m| in_layers(m, &["app"]))
        .cloned()
        .collect();
    assert!(app.len() > 20, "found only {} app files", app.len());
    let found = cycles(&graph, &app);
    assert!(
        found.is_empty(),
        "files of src/app that import each other:\n{}",
        describe(&library, &found)
    );
}

#[test]
fn each_layer_imports_only_the_layers_below_it() {
    let library = Library::read();
    let graph = library.graph();
    let mut violations = Vec::new();
    for (name, allowed) in LAYERS {
        for (module, targets) in graph.iter().filter(|(m, _)| in_layers(m, &[name])) {
            for target in targets.iter().filter(|t| !in_layers(t, allowed)) {
                violations.push(format!(
                    "  {} ({name}) imports {} ({})",
                    library.name(module),
                    library.name(target),
                    layer(target)
                ));
            }
        }
    }
    assert!(
        violations.is_empty(),
        "imports against the layering:\n{}",
        violations.join("\n")
    );
}

#[test]
fn only_the_app_names_the_user_interface_crates() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = Vec::new();
    rust_files(&root, &mut paths);
    let mut offenders = Vec::new();
    for path in paths {
        let relative = path.strip_prefix(&root).expect("under src");
        if relative.starts_with("app") || relative == Path::new("main.rs") {
            continue;
        }
        // The compute worker is a browser entry point without a user interface.
        let worker = relative == Path::new("bin/fracride-worker.rs");
        let source = fs::read_to_string(&path).expect("readable source");
        let words = tokens(&source);
        let named = UI_CRATES
            .iter()
            .filter(|c| !(worker && WEB_CRATES.contains(c)))
            .filter(|c| words.iter().any(|w| w == *c));
        for ui_crate in named {
            offenders.push(format!("  src/{} names {ui_crate}", relative.display()));
        }
    }
    assert!(offenders.is_empty(), "{}", offenders.join("\n"));
}

#[test]
fn paths_resolve_to_the_defining_file() {
    let library = Library::read();
    let graph = library.graph();
    let module = |path: &str| -> ModulePath { path.split("::").map(str::to_owned).collect() };
    let comfort = &graph[&module("analysis::comfort")];
    assert!(comfort.contains(&module("analysis::response")));
    assert!(comfort.contains(&module("numerics::signal")));
    // `crate::model::params::Params` names a folder module's `mod.rs`.
    assert!(comfort.contains(&module("model::params")));
    assert!(library.files.contains_key(&module("model::params")));
    // A path in code from a submodule's name (`panels::drawer::narrow(…)` in the app's
    // `mod.rs`).
    assert!(graph[&module("app")].contains(&module("app::panels::drawer")));
}
