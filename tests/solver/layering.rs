//! The import graph between the files of the library and of the CLI (`import_graph` reads
//! it from their source). The solver core must stay layered and acyclic so that each floor can
//! be read, tested and reused without the ones above it, and the front ends sit on top:
//!
//! - `numerics` imports nothing of the crate;
//! - `model` imports only `numerics` and `model`;
//! - `analysis` imports only `numerics`, `model` and `analysis`;
//! - no two files of these three folders import each other, directly or through others;
//! - nor do two files of the app (`src/app`), nor two files of the CLI (`cli/src`);
//! - only the app (`src/app`, `src/main.rs`) names the user-interface crates, and the web
//!   app's compute worker (`src/bin/fracride-worker.rs`) the browser's;
//! - the CLI and the compute worker use the library without its app (`fracride::app`), which
//!   the CLI's package does not even build.

use crate::import_graph::{
    code_only, cycles, describe, repository, rust_files, tokens, Library, ModulePath,
};
use std::collections::BTreeSet;
use std::fs;
use std::path::Path;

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

fn layer(module: &ModulePath) -> &str {
    module.first().map_or("the crate root", String::as_str)
}

fn in_layers(module: &ModulePath, layers: &[&str]) -> bool {
    module
        .first()
        .is_some_and(|first| layers.contains(&first.as_str()))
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
fn the_cli_has_no_cycle_between_files() {
    let cli = Library::read_cli();
    let graph = cli.graph();
    let files: BTreeSet<ModulePath> = cli.files.keys().cloned().collect();
    assert!(files.len() > 15, "found only {} CLI files", files.len());
    // The handlers read their command's flags from the command line's definitions.
    let module = |path: &str| -> ModulePath { path.split("::").map(str::to_owned).collect() };
    assert!(graph[&module("frequency")].contains(&module("commands")));
    let found = cycles(&graph, &files);
    assert!(
        found.is_empty(),
        "files of cli/src that import each other:\n{}",
        describe(&cli, &found)
    );
}

/// The files of the CLI's package and of the library's binaries other than the app.
fn front_ends_without_the_app() -> Vec<(String, String)> {
    let mut paths = Vec::new();
    rust_files(&repository().join("cli/src"), &mut paths);
    rust_files(&repository().join("src/bin"), &mut paths);
    paths
        .into_iter()
        .map(|path| {
            let shown = path
                .strip_prefix(repository())
                .expect("in the repository")
                .display()
                .to_string();
            (shown, fs::read_to_string(&path).expect("readable source"))
        })
        .collect()
}

/// Neither names the app's module, and the CLI no user-interface crate.
#[test]
fn the_cli_and_the_worker_use_the_library_without_its_app() {
    let files = front_ends_without_the_app();
    assert!(files.len() > 15, "found only {} files", files.len());
    let mut offenders = Vec::new();
    for (shown, source) in files {
        let words = tokens(&code_only(&source));
        let names_the_app = words
            .windows(3)
            .any(|w| w[0] == "fracride" && w[1] == "::" && w[2] == "app");
        if names_the_app {
            offenders.push(format!("  {shown} names fracride::app"));
        }
        // The worker's crates are checked with the library's files, below.
        let in_cli = shown.starts_with("cli/");
        for ui_crate in UI_CRATES.iter().filter(|_| in_cli) {
            if words.iter().any(|w| w == ui_crate) {
                offenders.push(format!("  {shown} names {ui_crate}"));
            }
        }
    }
    assert!(offenders.is_empty(), "{}", offenders.join("\n"));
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
