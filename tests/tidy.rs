//! The architecture's rules as tests (rust-analyzer's tidy): each walks the sources and
//! refuses what ARCHITECTURE.md forbids.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every file under `dir` (recursively) whose name ends with one of `exts`.
fn files(dir: &Path, exts: &[&str]) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else { continue };
        for entry in entries.flatten() {
            let path = entry.path();
            let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if path.is_dir() {
                // Built or copied from packages: not the project's own source.
                if !matches!(name, "target" | "node_modules" | "pkg" | "vendor" | ".git") {
                    stack.push(path);
                }
            } else if exts.iter().any(|e| name.ends_with(e)) {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// The code of a Rust file without its comments (line comments outside string
/// literals; doc comments are comments too).
fn code_of(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let mut in_string = false;
        let mut prev = ' ';
        let mut cut = line.len();
        for (i, ch) in line.char_indices() {
            if ch == '"' && prev != '\\' {
                in_string = !in_string;
            }
            if !in_string && ch == '/' && prev == '/' {
                cut = i - 1;
                break;
            }
            prev = ch;
        }
        out.push_str(&line[..cut]);
        out.push('\n');
    }
    out
}

/// (file, line number, line) of every code line in the Rust files under `dirs` that
/// contains one of `needles`.
fn find(dirs: &[&str], needles: &[&str]) -> Vec<String> {
    let mut hits = Vec::new();
    for dir in dirs {
        let path = root().join(dir);
        let list = if path.is_file() { vec![path] } else { files(&path, &[".rs"]) };
        for file in list {
            let text = std::fs::read_to_string(&file).unwrap();
            for (n, line) in code_of(&text).lines().enumerate() {
                if let Some(needle) = needles.iter().find(|nd| line.contains(*nd)) {
                    hits.push(format!("{}:{}: {needle}: {}", file.display(), n + 1, line.trim()));
                }
            }
        }
    }
    hits
}

#[test]
fn the_core_knows_nothing_of_the_web_the_command_line_files_or_plotting() {
    let hits =
        find(&["src/model"], &["plotters", "wasm_bindgen", "web_sys", "js_sys", "clap", "std::fs", "crate::plot"]);
    assert!(hits.is_empty(), "the physics core names what it must not know:\n{}", hits.join("\n"));
}

#[test]
fn the_lessons_know_nothing_of_the_web_the_command_line_files_or_drawing() {
    let hits = find(&["src/lesson"], &["plotters", "wasm_bindgen", "web_sys", "js_sys", "clap", "std::fs", "File::"]);
    assert!(hits.is_empty(), "src/lesson names what it must not know:\n{}", hits.join("\n"));
}

#[test]
fn only_the_command_line_knows_clap_and_the_file_system() {
    let hits =
        find(&["src/model", "src/plot", "src/bindings", "src/input.rs", "src/lib.rs"], &["clap", "std::fs", "File::"]);
    assert!(hits.is_empty(), "{}", hits.join("\n"));
}

#[test]
fn only_the_bindings_know_wasm_bindgen_and_web_sys() {
    let hits = find(&["src/model", "src/plot", "src/input.rs", "src/main.rs"], &["wasm_bindgen", "web_sys", "js_sys"]);
    assert!(hits.is_empty(), "{}", hits.join("\n"));
}

#[test]
fn the_plots_never_call_the_solver_or_the_planner() {
    let hits = find(&["src/plot"], &["simulate(", "model::simulate", "model::planning", "planning::", "sweep("]);
    assert!(hits.is_empty(), "src/plot draws Results; it must not compute them:\n{}", hits.join("\n"));
}

#[test]
fn the_charts_words_read_each_series_fields_and_the_sweeps_take_the_figures_labels() {
    // A series' name, unit and role are its fields: nothing reads them back out of a label.
    let methods = ["find", "rfind", "split", "strip_", "starts_with", "ends_with", "trim", "char", "contains", "get("];
    let mut cuts: Vec<String> = methods.iter().map(|m| format!("label.{m}")).collect();
    let words = ["label[", "y_label", "x_label", "fn unit_of", "parenthesised", "without_unit", "fn before("];
    cuts.extend(words.map(String::from));
    let hits = find(&["src/plot/describe"], &cuts.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(hits.is_empty(), "src/plot/describe parses a label:\n{}", hits.join("\n"));
    let sweep = std::fs::read_to_string(root().join("src/plot/sweep.rs")).unwrap();
    let figures = flexarm::model::sweep::SWEEP_FIGURES;
    // (A label that is its key, as "foreshortening", is there as the key that finds it.)
    let typed = |l: &&str| sweep.contains(&format!("\"{l}"));
    let retyped: Vec<&str> = figures.iter().filter(|f| f.label != f.key).map(|f| f.label).filter(typed).collect();
    assert!(figures.len() > 5 && retyped.is_empty(), "src/plot/sweep.rs retypes {retyped:?}");
}

#[test]
fn the_plots_take_their_options_from_the_table_and_never_index_past_an_end() {
    // Option lists live in the parameter table (`Choice`), not in the plots; a chart of
    // empty (deserialised) results is an error, never an index of len() - 1.
    let hits = find(&["src/plot"], &["SURFACE_PROFILES", "len() - 1"]);
    assert!(hits.is_empty(), "{}", hits.join("\n"));
}

/// The float methods whose result depends on the platform's math library (or on
/// LLVM's lowering): the core and the plots call libm instead, so that the page's
/// WebAssembly and the native command line compute the same bits.
const PLATFORM_MATH: [&str; 22] = [
    ".sin()",
    ".cos()",
    ".tan()",
    ".sin_cos()",
    ".exp()",
    ".exp2()",
    ".exp_m1()",
    ".ln()",
    ".ln_1p()",
    ".log10()",
    ".log2()",
    ".log(",
    ".powf(",
    ".powi(",
    ".atan2(",
    ".asin()",
    ".acos()",
    ".atan()",
    ".sinh()",
    ".cosh()",
    ".tanh()",
    ".hypot(",
];

#[test]
fn every_transcendental_function_in_the_core_and_the_plots_is_libms() {
    let mut needles = PLATFORM_MATH.to_vec();
    needles.push(".cbrt()");
    let hits = find(&["src/model", "src/plot", "src/lesson", "src/input.rs"], &needles);
    assert!(hits.is_empty(), "use libm:: instead:\n{}", hits.join("\n"));
}

#[test]
fn the_rules_above_would_see_a_violation() {
    // The comment stripper keeps code and drops comments, so the scans are not blind.
    let code = code_of("let x = y.sin(); // z.cos()\nlet s = \"a // b\"; // c.exp()\n/// docs .ln()\n");
    assert!(code.contains("y.sin()") && !code.contains("z.cos()") && code.contains("\"a // b\""));
    assert!(!code.contains(".exp()") && !code.contains(".ln()"));
}

/// The section numbers that docs/model.md has as headings (`## 10.` , `### 10.4 `).
fn model_sections() -> Vec<String> {
    let text = std::fs::read_to_string(root().join("docs/model.md")).expect("docs/model.md exists");
    text.lines()
        .filter_map(|line| {
            let heading = line.strip_prefix("##")?.trim_start_matches('#').trim_start();
            let number: String = heading.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
            let number = number.trim_end_matches('.');
            (!number.is_empty()).then(|| number.to_string())
        })
        .collect()
}

/// Every citation `docs/model.md §N` or `§N.M` in a text, with its line number.
fn citations(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let mut rest = line;
        while let Some(at) = rest.find("docs/model.md") {
            rest = &rest[at + "docs/model.md".len()..];
            // "docs/model.md §10.4", also "docs/model.md §6 and §8" / "§4 to §10.1".
            let mut tail = rest;
            while let Some(s) = tail.trim_start().strip_prefix('§') {
                let number: String = s.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
                let number = number.trim_end_matches('.').to_string();
                if number.is_empty() {
                    break; // a placeholder such as `§N`, not a citation
                }
                tail = &s[number.len()..];
                out.push((n + 1, number));
                let next = tail.trim_start();
                match ["and", "to", ",", "-"].iter().find_map(|w| next.strip_prefix(w)) {
                    Some(after) => tail = after,
                    None => break,
                }
            }
        }
    }
    out
}

/// The team's own spec, outside the repository.
const TEAM_SPEC: &str = concat!("MODEL", ".md");

#[test]
fn every_citation_of_docs_model_md_names_a_section_it_has() {
    let sections = model_sections();
    for want in ["1", "2", "6", "10", "10.1", "10.6", "11", "12"] {
        assert!(sections.iter().any(|s| s == want), "docs/model.md lacks section {want}: {sections:?}");
    }
    let mut checked = 0;
    let mut bad = Vec::new();
    let mut stale = Vec::new();
    let sources: Vec<PathBuf> = ["src", "tests", "benches", "examples", "www", "xtask", "server"]
        .iter()
        .flat_map(|d| files(&root().join(d), &[".rs", ".js", ".html", ".css", ".md", ".json"]))
        .chain(
            ["index.html", "README.md", "ARCHITECTURE.md", "docs/model.md", "Cargo.toml"]
                .iter()
                .map(|f| root().join(f)),
        )
        .collect();
    for file in sources {
        let Ok(text) = std::fs::read_to_string(&file) else { continue };
        for (line, number) in citations(&text) {
            checked += 1;
            if !sections.contains(&number) {
                bad.push(format!("{}:{line}: §{number}", file.display()));
            }
        }
        for (n, line) in text.lines().enumerate() {
            // The team's spec is not part of the project: nothing may cite it (its name is
            // spelled in two parts so that this file does not cite it either).
            if line.contains(TEAM_SPEC) {
                stale.push(format!("{}:{}: {}", file.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(checked > 50, "only {checked} citations found: the scan is blind");
    assert!(bad.is_empty(), "citations of sections docs/model.md does not have:\n{}", bad.join("\n"));
    assert!(stale.is_empty(), "citations of {TEAM_SPEC}, which is not in the repository:\n{}", stale.join("\n"));
}

#[test]
fn the_citation_scan_reads_ranges_and_lists() {
    let found = citations("see docs/model.md §6 and §8, docs/model.md §4 to §10.1; docs/model.md §12.");
    let numbers: Vec<&str> = found.iter().map(|(_, n)| n.as_str()).collect();
    assert_eq!(numbers, ["6", "8", "4", "10.1", "12"]);
}

#[test]
fn every_test_docs_model_md_cites_exists_where_it_says() {
    // §12's table names its tests as `file.rs`: `function` (files under tests/).
    let text = std::fs::read_to_string(root().join("docs/model.md")).unwrap();
    let mut cited = 0;
    let mut missing = Vec::new();
    for line in text.lines().filter(|l| l.starts_with('|')) {
        let Some(cell) = line.split('|').nth(2) else { continue };
        let mut file: Option<String> = None;
        for (i, part) in cell.split('`').enumerate() {
            if i % 2 == 0 {
                continue;
            }
            if part.ends_with(".rs") {
                file = Some(part.to_string());
                if !root().join("tests").join(part).is_file() {
                    missing.push(format!("tests/{part}"));
                }
            } else if let Some(f) = &file {
                if part.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_') && part.contains('_')
                {
                    cited += 1;
                    let body = std::fs::read_to_string(root().join("tests").join(f)).unwrap_or_default();
                    if !body.contains(&format!("fn {part}(")) {
                        missing.push(format!("tests/{f}: fn {part}"));
                    }
                }
            }
        }
    }
    assert!(cited > 30, "only {cited} tests cited: the scan no longer reads the table");
    assert!(missing.is_empty(), "docs/model.md §12 cites what does not exist:\n{}", missing.join("\n"));
}

#[test]
fn architecture_md_is_short_with_one_sentence_a_line() {
    let text = std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    assert!(text.len() <= 15 * 1024, "ARCHITECTURE.md is {} bytes, over 15 KB", text.len());
    let mut in_code = false;
    let mut long = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.starts_with("```") {
            in_code = !in_code;
        }
        // A sentence ends with ". " (or "; " does not count) and another starts with a capital.
        let prose = !in_code && !line.starts_with('#');
        let breaks = line.as_bytes().windows(3).filter(|w| w[0] == b'.' && w[1] == b' ' && w[2].is_ascii_uppercase());
        if prose && breaks.count() > 0 {
            long.push(format!("{}: {line}", n + 1));
        }
    }
    assert!(long.is_empty(), "lines of ARCHITECTURE.md with two sentences:\n{}", long.join("\n"));
}
#[test]
fn no_source_file_is_over_500_lines_and_no_page_module_over_300() {
    let mut over = Vec::new();
    for (dir, exts, limit) in [
        ("src", &[".rs"][..], 500),
        ("tests", &[".rs"][..], 500),
        ("xtask/src", &[".rs"][..], 500),
        ("server", &[".rs"][..], 500),
        ("www", &[".js"][..], 300),
    ] {
        for file in files(&root().join(dir), exts) {
            let lines = std::fs::read_to_string(&file).unwrap().lines().count();
            if lines > limit {
                over.push(format!("{} ({lines} lines, limit {limit})", file.display()));
            }
        }
    }
    assert!(over.is_empty(), "files asking to be split:\n{}", over.join("\n"));
}

#[test]
fn no_source_names_an_issue_number() {
    // Comments and test names say what the code does and why, never its history.
    let mut hits = Vec::new();
    for dir in ["src", "www", "tests", "server", "xtask", "benches", "examples"] {
        for file in files(&root().join(dir), &[".rs", ".js", ".mjs"]) {
            for (n, line) in std::fs::read_to_string(&file).unwrap().lines().enumerate() {
                let lower = line.to_lowercase();
                let numbered = ["issue ", "issue_", "stop "].iter().any(|word| {
                    lower
                        .match_indices(word)
                        .any(|(i, w)| lower[i + w.len()..].starts_with(|c: char| c.is_ascii_digit()))
                });
                if numbered {
                    hits.push(format!("{}:{}: {}", file.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(hits.is_empty(), "history in the sources:\n{}", hits.join("\n"));
}

#[test]
fn the_core_computes_no_page_id() {
    // A control's id on the page is made at the page's edge (`plot::views::control_id`).
    let hits = find(&["src/model"], &["ctl-", "control_id"]);
    assert!(hits.is_empty(), "the physics core makes the page's ids:\n{}", hits.join("\n"));
}

/// The sibling modules a module of a crate uses: every `crate::NAME` and (outside its
/// `mod tests`, where `super` is the module itself) `super::NAME`, also inside a
/// `use` list (`use super::{a, b::c}`), whose NAME is one of `modules`.
fn imports(text: &str, modules: &[String]) -> Vec<String> {
    let code = code_of(text);
    let tests_at = code.find("mod tests {").unwrap_or(code.len());
    let mut out = Vec::new();
    for prefix in ["crate::", "super::"] {
        for (at, _) in code.match_indices(prefix) {
            if prefix == "super::" && at > tests_at {
                continue;
            }
            let rest = &code[at + prefix.len()..];
            let names: Vec<&str> = match rest.strip_prefix('{') {
                // The top-level items of the list: `a`, `b::{c, d}` -> `a`, `b`.
                Some(list) => {
                    let (mut depth, mut end) = (0, list.len());
                    for (i, ch) in list.char_indices() {
                        match ch {
                            '{' => depth += 1,
                            '}' if depth == 0 => {
                                end = i;
                                break;
                            }
                            '}' => depth -= 1,
                            _ => {}
                        }
                    }
                    let mut items = Vec::new();
                    let (mut depth, mut start) = (0, 0);
                    for (i, ch) in list[..end].char_indices() {
                        match ch {
                            '{' => depth += 1,
                            '}' => depth -= 1,
                            ',' if depth == 0 => {
                                items.push(&list[start..i]);
                                start = i + 1;
                            }
                            _ => {}
                        }
                    }
                    items.push(&list[start..end]);
                    items
                }
                None => vec![rest],
            };
            for name in names {
                let name: String = name.trim().chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
                if modules.contains(&name) && !out.contains(&name) {
                    out.push(name);
                }
            }
        }
    }
    out.sort();
    out
}

/// A circle of the graph (each node with the nodes it uses), as the path that closes
/// it (`a -> b -> a`), if there is one.
fn circle(graph: &[(String, Vec<String>)]) -> Option<String> {
    fn visit(
        node: &str,
        graph: &[(String, Vec<String>)],
        path: &mut Vec<String>,
        done: &mut Vec<String>,
    ) -> Option<String> {
        if let Some(at) = path.iter().position(|n| n == node) {
            return Some([&path[at..], &[node.to_string()]].concat().join(" -> "));
        }
        if done.iter().any(|n| n == node) {
            return None;
        }
        path.push(node.to_string());
        let uses = graph.iter().find(|(n, _)| n == node).map_or(&[][..], |(_, u)| u.as_slice());
        for next in uses {
            if let Some(found) = visit(next, graph, path, done) {
                return Some(found);
            }
        }
        path.pop();
        done.push(node.to_string());
        None
    }
    let mut done = Vec::new();
    graph.iter().find_map(|(node, _)| visit(node, graph, &mut Vec::new(), &mut done))
}

#[test]
fn xtask_modules_import_one_another_in_no_circle() {
    // The crate root (main.rs) declares the modules and dispatches the tasks to them; the
    // helpers it keeps (running a program, the repository's root) are every module's
    // base. The rule is about the modules among themselves.
    let sources: Vec<(String, String)> = files(&root().join("xtask/src"), &[".rs"])
        .into_iter()
        .filter_map(|path| {
            let name = path.file_stem()?.to_str()?.to_string();
            (name != "main").then(|| (name, std::fs::read_to_string(&path).unwrap()))
        })
        .collect();
    let modules: Vec<String> = sources.iter().map(|(name, _)| name.clone()).collect();
    assert!(modules.len() > 10 && modules.contains(&"markdown".to_string()), "xtask's modules: {modules:?}");
    let graph: Vec<(String, Vec<String>)> =
        sources.iter().map(|(name, text)| (name.clone(), imports(text, &modules))).collect();
    let edges: usize = graph.iter().map(|(_, uses)| uses.len()).sum();
    assert!(edges > 5, "only {edges} imports found: the scan is blind");
    if let Some(found) = circle(&graph) {
        panic!("xtask's modules import one another in a circle: {found}");
    }
}

#[test]
fn the_import_scan_reads_lists_and_paths_and_finds_a_circle() {
    let modules: Vec<String> = ["a", "b", "c"].iter().map(|m| m.to_string()).collect();
    let text = "use super::{a, b::{x, y}, root};\nfn f() { crate::c::g(); } // crate::d\n#[cfg(test)]\nmod tests {\n    use super::c;\n}\n";
    assert_eq!(imports(text, &modules), ["a", "b", "c"]);
    assert_eq!(imports("mod tests {\n    use super::a;\n}\n", &modules), Vec::<String>::new());
    let graph = |edges: &[(&str, &[&str])]| -> Vec<(String, Vec<String>)> {
        edges.iter().map(|(n, u)| (n.to_string(), u.iter().map(|s| s.to_string()).collect())).collect()
    };
    assert_eq!(circle(&graph(&[("a", &["b"]), ("b", &["c"]), ("c", &[])])), None);
    assert_eq!(circle(&graph(&[("a", &["b"]), ("b", &["c"]), ("c", &["b"])])).as_deref(), Some("b -> c -> b"));
}
