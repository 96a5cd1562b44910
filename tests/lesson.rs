//! The lessons (src/lesson/): every figure the experiments, the plans and the paper's
//! table quote, recomputed with the solver, and the laws they state fitted
//! (`figures.rs`); the warnings each experiment's settings raise; the teacher's notes
//! and plans complete, the students' guide free of answers (`notes.rs`); the links'
//! form; docs/teaching.md and the table of docs/model.md §9 equal to a fresh rendering;
//! the worksheet's QR code read back by an independent decoder.

#[path = "lesson/figures.rs"]
mod figures;
#[path = "lesson/notes.rs"]
mod notes;

use std::path::Path;

use flexarm::lesson::{self, EXPERIMENTS};
use flexarm::model::spec;

const TEACHING: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/teaching.md");
const PAGE_TABLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/www/lesson/table.js");
const MODEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/model.md");

#[test]
fn each_link_names_parameters_the_table_knows_within_their_limits() {
    use flexarm::model::spec::Domain;
    for e in &EXPERIMENTS {
        let link = e.link();
        assert!(
            link.chars().all(|c| c.is_ascii_alphanumeric() || "=&._,-[]".contains(c)),
            "{}: {link} needs no percent escape",
            e.id
        );
        let p = e.params().unwrap();
        flexarm::model::validate::validate(&p).unwrap_or_else(|err| panic!("{}: {err}", e.id));
        for key in e.lock.iter().chain(e.hide) {
            assert!(spec::find(key).is_some(), "{}: {key}", e.id);
        }
        for (key, from, to) in e.ranges {
            let s = spec::find(key).unwrap_or_else(|| panic!("{}: {key}", e.id));
            let scale = s.control().map_or(1.0, |c| c.scale);
            let (a, b) = (from.parse::<f64>().unwrap() * scale, to.parse::<f64>().unwrap() * scale);
            let (min, max) = match s.domain {
                Domain::Real { min, max, .. } => (min, max),
                Domain::Count { min, max, .. } => (min as f64, max as f64),
                Domain::Choice { .. } => panic!("{}: a range on the choice {key}", e.id),
            };
            assert!(min <= a && a < b && b <= max, "{}: range of {key}", e.id);
            let v = s.number(&p).unwrap();
            assert!(a <= v && v <= b, "{}: {key} = {v} outside its range", e.id);
        }
        if let Some((key, _)) = e.mystery {
            assert!(matches!(spec::find(key).unwrap().domain, Domain::Real { .. }), "{}: a mystery must be real", e.id);
            assert!(!link.contains(&format!("{key}=")), "{}: the mystery key shows in {link}", e.id);
        }
        assert!(flexarm::plot::views::VIEWS.iter().any(|v| v.id == e.view), "{}: view {}", e.id, e.view);
        // The controls it has the class move are parameters it leaves free.
        for key in e.controls {
            assert!(spec::find(key).is_some(), "{}: control {key}", e.id);
            assert!(!e.lock.contains(key) && !e.hide.contains(key), "{}: it names {key}, which it fixes", e.id);
            assert!(e.mystery.is_none_or(|(m, _)| m != *key), "{}: it names its mystery {key}", e.id);
        }
        assert!(
            !e.asks.is_empty() && !e.readings.is_empty(),
            "{}: what it asks for, and the rows to write it in",
            e.id
        );
    }
}

/// The table of the paper's figures in a markdown text: from its header line to the
/// first line that is not a table row.
fn table_in(text: &str) -> Option<String> {
    let header = lesson::paper_table().lines().next().unwrap().to_string();
    let start = text.find(&header)?;
    let rows: Vec<&str> = text[start..].lines().take_while(|l| l.starts_with('|')).collect();
    Some(rows.iter().map(|l| format!("{l}\n")).collect())
}

#[test]
fn the_teaching_notes_the_page_table_and_the_models_table_are_fresh() {
    let checked_in = std::fs::read_to_string(TEACHING).unwrap_or_default();
    assert!(
        checked_in == lesson::teaching_markdown(),
        "docs/teaching.md differs from a fresh rendering: write it again with \
         `cargo test --test lesson -- --ignored write_teaching`"
    );
    let model = std::fs::read_to_string(MODEL).unwrap();
    let section = &model[model.find("## 9. ").unwrap()..model.find("## 10. ").unwrap()];
    assert_eq!(
        table_in(section).as_deref(),
        Some(lesson::paper_table().as_str()),
        "docs/model.md §9 lacks the fresh table of the paper's figures (write_teaching writes it)"
    );
    let words = |t: &str| t.split_whitespace().collect::<Vec<_>>().join(" ");
    for note in [lesson::PAPER_IMAGES_NOTE, lesson::NUMBERING_NOTE] {
        assert!(words(section).contains(&words(note)), "docs/model.md §9 lacks: {note}");
    }
    assert!(
        std::fs::read_to_string(PAGE_TABLE).unwrap_or_default() == lesson::page_module(),
        "www/lesson/table.js differs from a fresh rendering: write it again with \
         `cargo test --test lesson -- --ignored write_teaching`"
    );
}

#[test]
#[ignore = "writes docs/teaching.md, www/lesson/table.js and the table of docs/model.md §9"]
fn write_teaching() {
    std::fs::write(TEACHING, lesson::teaching_markdown()).unwrap();
    std::fs::create_dir_all(Path::new(PAGE_TABLE).parent().unwrap()).unwrap();
    std::fs::write(PAGE_TABLE, lesson::page_module()).unwrap();
    let model = std::fs::read_to_string(MODEL).unwrap();
    if let Some(old) = table_in(&model) {
        std::fs::write(MODEL, model.replacen(&old, &lesson::paper_table(), 1)).unwrap();
    }
    assert!(Path::new(TEACHING).is_file());
}

/// The dark modules of each text's QR code as www/lesson/qr.js draws them (through
/// node), rows of '#' and '.'; None where the text is too long.
fn js_qr_modules(texts: &[String]) -> Vec<Option<Vec<String>>> {
    use std::io::Write;
    let module = Path::new(env!("CARGO_MANIFEST_DIR")).join("www/lesson/qr.js");
    let vendored = Path::new(env!("CARGO_MANIFEST_DIR")).join("www/vendor/qr.js");
    assert!(vendored.is_file(), "{} is missing: `cargo xtask web` copies it from node_modules", vendored.display());
    let script = format!(
        "import {{ readFileSync }} from 'node:fs'; import {{ qrModules }} from '{}';\n\
         const texts = JSON.parse(readFileSync(0, 'utf8'));\n\
         console.log(JSON.stringify(texts.map((t) => {{ const m = qrModules(t); \
         return m && m.map((row) => row.map((d) => (d ? '#' : '.')).join('')); }})));",
        module.display()
    );
    let mut child = std::process::Command::new("node")
        .args(["--input-type=module", "-e", &script])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("node runs (cargo xtask test installs it)");
    child.stdin.take().unwrap().write_all(serde_json::to_string(texts).unwrap().as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn the_worksheets_qr_code_reads_back_with_an_independent_decoder() {
    let mut texts: Vec<String> =
        EXPERIMENTS.iter().map(|e| format!("https://example.org/flexarm/index.html#{}", e.link())).collect();
    // Byte lengths at the edges of versions 1, 2, 10 and 40 of level M (14, 26, 213 and
    // 2331 bytes), and between, some with characters of several bytes.
    for n in [1, 14, 15, 26, 27, 100, 213, 214, 412, 700, 1200, 2331] {
        texts.push((0..n).map(|i| char::from(b'!' + (i * 7 % 90) as u8)).collect());
    }
    texts.push("θ₂ = 2π/3 · ks = 10 N/m · ä".repeat(9));
    let codes = js_qr_modules(&texts);
    for (text, rows) in texts.iter().zip(&codes) {
        let rows = rows.as_ref().unwrap_or_else(|| panic!("no code for {} bytes", text.len()));
        let width = rows.len();
        assert!(rows.iter().all(|r| r.len() == width) && (width - 17) % 4 == 0, "{width} modules");
        let quiet = 4;
        let side = (width + 2 * quiet) * 3;
        let mut img = rqrr::PreparedImage::prepare_from_greyscale(side, side, |x, y| {
            let (mx, my) = ((x / 3).wrapping_sub(quiet), (y / 3).wrapping_sub(quiet));
            if mx < width && my < width && rows[my].as_bytes()[mx] == b'#' {
                0
            } else {
                255
            }
        });
        let grids = img.detect_grids();
        assert_eq!(grids.len(), 1, "{} bytes: {} grids", text.len(), grids.len());
        let (meta, content) = grids[0].decode().unwrap_or_else(|e| panic!("{} bytes: {e:?}", text.len()));
        assert_eq!(&content, text);
        assert_eq!(meta.ecc_level, 0, "level M");
    }
    assert_eq!(js_qr_modules(&["x".repeat(2332)]), vec![None], "2332 bytes are too many for level M");
}
