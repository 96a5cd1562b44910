//! Every chart readable without sight, on the page: each canvas described in
//! Chromium's accessibility tree with the result's own figures, its table equal to
//! the CSV export, the cursor's values read out, the words asked for only once a
//! drag ends and announced once, no AudioContext before the listener acts, and the
//! audio trace (which ends by itself; its length is the benchmark's), the keyboard help, reduced motion and the About panel's diagram; the
//! offline file describes its charts within its policy. (axe-core and the Nu checker
//! over the live DOM are in `layout.rs`.)

use flexarm_e2e::{key, Page};
use serde_json::{json, Value};

/// Opens `hash` afresh and waits for its charts' words.
async fn open(page: &Page, hash: &str) {
    assert_eq!(page.open_hash(hash).await, "ready", "#{hash}");
    page.described().await;
}

/// Each chart the view shows: [label, description] as the page holds them.
async fn charts(page: &Page) -> Vec<(String, String)> {
    let v = page
        .js("return [...document.querySelectorAll('#plots figure.plot')].filter(f => !f.hidden).map(f => { const c = f.querySelector('canvas'); return [c.getAttribute('aria-label'), document.getElementById(c.getAttribute('aria-describedby')).textContent]; })")
        .await;
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_str().unwrap().to_string(), p[1].as_str().unwrap().to_string()))
        .collect()
}

/// The numbers in `text` after the first `key`, as a reader would take them.
fn numbers_after(text: &str, key: &str) -> Vec<f64> {
    let at = text.find(key).unwrap_or_else(|| panic!("`{key}` not in: {text}"));
    text[at + key.len()..]
        .split(|c: char| c.is_whitespace() || "(),;:=°|".contains(c))
        .filter_map(|w| w.trim_end_matches('.').parse::<f64>().ok())
        .collect()
}

/// `shown` is `exact` to three significant digits.
fn close(shown: f64, exact: f64) -> bool {
    (shown - exact).abs() <= 5.01e-3 * exact.abs() + 1e-300
}

/// The largest magnitude of a "lowest A ... highest B" sentence of `name`.
fn peak_said(text: &str, name: &str) -> f64 {
    let n = numbers_after(text, &format!("{name}: lowest"));
    n[0].abs().max(n[2].abs())
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The accessibility tree's node for an image named `label`: (description).
fn ax_description(tree: &Value, label: &str) -> Option<String> {
    tree["nodes"].as_array()?.iter().find_map(|n| {
        let image = ["image", "img"].contains(&n["role"]["value"].as_str().unwrap_or(""));
        (image && n["name"]["value"].as_str() == Some(label))
            .then(|| n["description"]["value"].as_str().unwrap_or("").to_string())
    })
}

#[tokio::test(flavor = "multi_thread")]
async fn every_chart_is_described_in_the_accessibility_tree_with_the_results_figures() {
    let page = Page::load(1280, 900).await;
    page.described().await;
    page.cdp("Accessibility.enable", json!({})).await;
    let mut quoted = Vec::new();
    for hash in ["view=paper", "view=paper&replay=flexible", "view=flexible", "view=compare", "view=sweep&n=5"] {
        open(&page, hash).await;
        let shown = charts(&page).await;
        let tree = page.cdp("Accessibility.getFullAXTree", json!({})).await;
        for (label, description) in &shown {
            let words = description.split_whitespace().count();
            assert!((20..=80).contains(&words), "{hash}: {words} words: {description}");
            let ax =
                ax_description(&tree, label).unwrap_or_else(|| panic!("{hash}: no image named {label:?} in the tree"));
            assert_eq!(&ax, description, "{hash}: {label}");
        }
        let result = page.js("return window.flexarm.result()").await;
        let text = |i: usize| shown[i].1.as_str();
        match hash {
            "view=paper" => {
                assert_eq!(shown.len(), 4);
                let row = &result["summary"]["row"];
                assert!(close(peak_said(text(0), "tau1"), f(&row["peak_abs_tau1"])), "{}", text(0));
                assert!(close(peak_said(text(0), "tau2"), f(&row["peak_abs_tau2"])), "{}", text(0));
                assert!(close(numbers_after(text(1), "fn: lowest")[2], f(&row["peak_fn"])), "{}", text(1));
                let w = f(&result["summary"]["diagnostics"]["max_abs_w"]) * 1e3;
                assert!(close(numbers_after(text(2), "bends most:")[0], w), "{}", text(2));
                quoted = shown.clone();
            }
            "view=paper&replay=flexible" => {
                assert_eq!(shown.len(), 5, "the replay's chart is described too");
                let tip = f(&result["summary"]["row"]["replay_tip_error"]) * 1e3;
                assert!(close(numbers_after(text(4), "flexible torques: lowest")[2], tip), "{}", text(4));
            }
            "view=flexible" => {
                let row = &result["summary"]["row"];
                assert!(close(peak_said(text(0), "tau1 - tau1 rigid"), f(&row["peak_abs_flex_tau1"])), "{}", text(0));
                assert!(close(peak_said(text(0), "tau2 - tau2 rigid"), f(&row["peak_abs_flex_tau2"])), "{}", text(0));
            }
            "view=compare" => {
                let variants = result["variants"].as_array().unwrap();
                let top =
                    variants.iter().max_by(|a, b| f(&a["peak_abs_tau1"]).total_cmp(&f(&b["peak_abs_tau1"]))).unwrap();
                let said = format!("Peak |tau1|: largest {}, ", top["option"].as_str().unwrap());
                assert!(close(numbers_after(text(0), &said)[0], f(&top["peak_abs_tau1"])), "{}", text(0));
            }
            _ => {
                let rows = result["sweep"]["rows"].as_array().unwrap();
                let n = numbers_after(text(0), "peak |tau1|");
                assert!(
                    close(n[0], f(&rows[0]["peak_abs_tau1"])) && close(n[2], f(&rows[4]["peak_abs_tau1"])),
                    "{}",
                    text(0)
                );
            }
        }
    }
    println!("The four default charts (Paper view, defaults), as a screen reader gets them:");
    for (label, description) in &quoted {
        println!("- {label}: {description}");
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

/// The CSV export as its header and its rows of text (its `#` lines, the figures, left out).
fn csv_of(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let head = lines.next().unwrap().split(',').map(str::to_string).collect();
    (head, lines.map(|l| l.split(',').map(str::to_string).collect()).collect())
}

/// The table under chart `i`: its header texts and its cells' exact values (data elements).
async fn table_of(page: &Page, i: usize) -> (Vec<String>, Vec<Vec<Option<f64>>>) {
    let css = format!("#plots figure.plot:nth-of-type({}) .chart-table", i + 1);
    page.until(
        20,
        &format!("const b = document.querySelector('{css}'); return !b.hidden && !!b.querySelector('tbody tr')"),
    )
    .await;
    let v = page
        .js(&format!("const b = document.querySelector('{css}'); return [[...b.querySelectorAll('thead th')].map(t => t.textContent), [...b.querySelectorAll('tbody tr')].map(r => [...r.children].map(c => {{ const d = c.querySelector('data'); if (d && d.textContent !== String(Number(Number(d.value).toPrecision(4)))) throw new Error('shown ' + d.textContent + ' for ' + d.value); return d ? Number(d.value) : null; }}))]"))
        .await;
    let head = v[0].as_array().unwrap().iter().map(|h| h.as_str().unwrap().to_string()).collect();
    let rows =
        v[1].as_array().unwrap().iter().map(|r| r.as_array().unwrap().iter().map(Value::as_f64).collect()).collect();
    (head, rows)
}

#[tokio::test(flavor = "multi_thread")]
async fn the_tables_hold_the_csvs_numbers_and_the_slider_reads_out_the_values_at_the_cursor() {
    let page = Page::load(1280, 900).await;
    page.described().await;
    let (head, rows) = csv_of(&page.download_text("#export-csv", "flexarm.csv").await);
    let column = |name: &str| head.iter().position(|h| h == name).unwrap_or_else(|| panic!("no CSV column {name}"));
    let n = rows.len();
    // At most 50 evenly spaced samples, first and last included: round(k (n - 1) / 49).
    let samples: Vec<usize> = (0..50).map(|k| ((k * (n - 1)) as f64 / 49.0).round() as usize).collect();
    page.click("#plot-0-table-switch").await;
    let (shown_head, table) = table_of(&page, 0).await;
    assert_eq!(shown_head, ["t (s)", "tau1 (N m)", "tau2 (N m)", "tau1_rigid (N m)", "tau2_rigid (N m)"]);
    assert_eq!(table.len(), 50);
    for (row, &i) in table.iter().zip(&samples) {
        for (value, name) in row.iter().zip(["t", "tau1", "tau2", "tau1_rigid", "tau2_rigid"]) {
            let csv: f64 = rows[i][column(name)].parse().unwrap();
            assert_eq!(*value, Some(csv), "{name} at sample {i}");
        }
    }
    let caption = page.text("#plots figure.plot:nth-of-type(1) caption").await;
    assert!(caption.contains("50 of the 2001 samples"), "{caption}");
    // The switch by keyboard: off, and on again.
    let switch = "#plot-0-table-switch";
    page.keys(switch, " ").await;
    let off = page.js(&format!("return [document.querySelector('{switch}').getAttribute('aria-checked'), document.querySelector('#plot-0-table').hidden]")).await;
    assert_eq!(off, json!(["false", true]));

    // The cursor at the end, by keyboard: the slider reads out the values there, and
    // the open scene table follows it.
    page.click("#plot-3-table-switch").await;
    table_of(&page, 3).await;
    page.keys("#time", key::END).await;
    page.described().await;
    let said = page.js("return document.getElementById('time').getAttribute('aria-valuetext')").await;
    let said = said.as_str().unwrap();
    assert!(said.starts_with("t = 5.00 s: tau1 ") && said.contains(" N m, tau2 ") && said.ends_with(" N."), "{said}");
    let last = &rows[n - 1];
    for (name, key) in [("tau1", "tau1"), ("tau2", "tau2"), ("fn", "fn")] {
        let csv: f64 = last[column(key)].parse().unwrap();
        assert!(close(numbers_after(said, &format!("{name} "))[0], csv), "{name} in {said}");
    }
    let end: f64 = rows[n - 1][column("t")].parse().unwrap();
    page.until(
        20,
        &format!(
            "const d = document.querySelector('#plot-3-table tbody tr data'); return d && Number(d.value) === {end}"
        ),
    )
    .await;
    let (_, scene) = table_of(&page, 3).await;
    let gap: f64 = rows[n - 1][column("gap")].parse().unwrap();
    assert_eq!(scene[0][8], Some(gap), "the scene's gap at the cursor");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

/// Counts every text the live region is given, from now.
async fn watch_announcer(page: &Page) {
    page.js("window.__said = []; new MutationObserver(() => { const t = document.getElementById('announcer').textContent; if (t) window.__said.push(t); }).observe(document.getElementById('announcer'), { childList: true, characterData: true, subtree: true }); return 0").await;
}

/// What the live region was given once it spoke, read once the page has answered one
/// more request (the engine's prints: a second message would have come before).
async fn spoken(page: &Page) -> Vec<String> {
    page.until(20, "return window.__said.length > 0").await;
    page.canvas_prints().await;
    said(page).await
}

async fn said(page: &Page) -> Vec<String> {
    let v = page.js("return window.__said").await;
    v.as_array().unwrap().iter().map(|s| s.as_str().unwrap().to_string()).collect()
}

#[tokio::test(flavor = "multi_thread")]
async fn a_drag_asks_for_the_words_once_it_ends_and_announces_the_chart_once() {
    let page = Page::load(1280, 900).await;
    page.described().await;
    for view in ["paper", "flexible"] {
        open(&page, &format!("view={view}")).await;
        watch_announcer(&page).await;
        let before = f(&page.js("return window.flexarm.words.results").await);
        page.js("window.flexarm.inputTimes.length = 0; return 0").await;
        page.drag("#ctl-ks", 40, 16).await;
        page.described().await;
        let spoken = spoken(&page).await;
        let inputs = page.input_times().await;
        assert!(inputs.len() >= 20, "{} inputs", inputs.len());
        let after = f(&page.js("return window.flexarm.words.results").await);
        assert_eq!(after - before, 1.0, "{view}: the words of one state, the last of the drag");
        let (label, description) = charts(&page).await.swap_remove(0);
        assert_eq!(spoken, [format!("{label}. {description}")], "{view}: one announcement");
    }
    // The animation: no words while it plays; at the pause, the values at the cursor.
    open(&page, "view=paper").await;
    watch_announcer(&page).await;
    let before = f(&page.js("return window.flexarm.words.results").await);
    page.click("#play").await;
    page.until(20, "return window.flexarm.state().t > 20").await;
    page.click("#play").await;
    page.described().await;
    let spoken = spoken(&page).await;
    assert_eq!(f(&page.js("return window.flexarm.words.results").await) - before, 1.0);
    let readout = page.js("return document.getElementById('time').getAttribute('aria-valuetext')").await;
    assert!(readout.as_str().unwrap().contains(": tau1 "), "{readout}");
    assert_eq!(spoken, [readout.as_str().unwrap().to_string()]);
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

/// Counts the AudioContexts and oscillators the page makes, from before its scripts run.
const AUDIO_SPY: &str = "window.__audio = { contexts: 0, oscillators: 0 }; const A = window.AudioContext; window.AudioContext = class extends A { constructor(...a) { super(...a); window.__audio.contexts += 1; } createOscillator() { window.__audio.oscillators += 1; return super.createOscillator(); } };";

async fn listening(page: &Page, i: usize) -> String {
    let v = page.js(&format!("return document.querySelector('#plots figure.plot:nth-of-type({}) .chart-listen').getAttribute('aria-pressed')", i + 1)).await;
    v.as_str().unwrap().to_string()
}

#[tokio::test(flavor = "multi_thread")]
async fn no_audio_starts_before_the_listener_acts_and_listen_plays_the_chart() {
    let page = Page::open(1280, 900).await;
    page.cdp("Page.addScriptToEvaluateOnNewDocument", json!({ "source": AUDIO_SPY })).await;
    page.goto(&page.url.clone()).await;
    page.described().await;
    page.keys("#ctl-ks", key::END).await;
    page.described().await;
    assert_eq!(
        page.js("return window.__audio").await,
        json!({ "contexts": 0, "oscillators": 0 }),
        "no audio before Listen"
    );
    watch_announcer(&page).await;
    page.click("#plot-0-listen").await;
    page.until(20, "return window.__said.length > 0").await;
    let words = said(&page).await.remove(0);
    assert!(
        words.starts_with("Listening to Joint torques, 3 s a series")
            && words.contains("tau1, N m, from ")
            && words.contains("; then tau2, N m, from ")
            && words.ends_with("Escape stops."),
        "{words}"
    );
    let tau1_clicks: f64 = words
        .split("tau1, N m, from ")
        .nth(1)
        .unwrap()
        .split(", ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap_or(0.0);
    let audio = page.js("return window.__audio").await;
    assert_eq!(audio["contexts"], 1, "one AudioContext, made by the click");
    assert!(f(&audio["oscillators"]) >= 2.0 + tau1_clicks, "a tone a series and a click a crossing: {audio}");
    assert_eq!(listening(&page, 0).await, "true");
    page.keys("#plot-0-listen", key::ESCAPE).await;
    assert_eq!(listening(&page, 0).await, "false", "Escape stops it");
    // The key `l` on the force chart, at the fastest speed: it plays and ends by itself
    // (how long it plays is the benchmark's figure).
    page.choose("#listen-seconds", "2").await;
    page.keys("#plot-1-table-switch", "l").await;
    assert_eq!(listening(&page, 1).await, "true");
    page.until(20, "return window.__said.some(s => s.startsWith('Listening to Contact force, 2 s a series'))").await;
    page.until(30, "return document.getElementById('plot-1-listen').getAttribute('aria-pressed') === 'false'").await;
    assert_eq!(page.js("return window.__audio.contexts").await, 1, "the same AudioContext again");
    // The sweep's charts are not against time: no Listen there.
    page.goto(&format!("{}#view=sweep&n=3", page.url)).await;
    let shown = page.js("return [...document.querySelectorAll('.chart-listen')].filter(b => !b.hidden && !b.closest('figure').hidden).length").await;
    assert_eq!(shown, 0);
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_keys_dialog_reduced_motion_and_the_about_diagram() {
    let page = Page::load(1280, 900).await;
    page.described().await;
    // `?` on a slider opens the list of keys with the focus in it; Escape closes it and
    // the focus returns.
    page.keys("#ctl-ks", "?").await;
    let open = page.js("const d = document.getElementById('keys'); return [d.open, d.contains(document.activeElement), d.matches(':modal')]").await;
    assert_eq!(open, json!([true, true, true]));
    let text = page.text("#keys").await;
    for what in [
        "view tabs",
        "a slider",
        "the time slider",
        "Play",
        "Table switch",
        "Listen button",
        "Escape",
        "Home",
        "Page Up",
    ] {
        assert!(text.contains(what), "the keys list names {what}: {text}");
    }
    page.keys("#keys-close", key::ESCAPE).await;
    let closed = page.js("return [document.getElementById('keys').open, document.activeElement.id]").await;
    assert_eq!(closed, json!([false, "ctl-ks"]));
    // The Keys button opens it too; its single-key shortcuts can be turned off.
    page.click("#keys-open").await;
    page.click("#keys-single").await;
    page.click("#keys-close").await;
    page.keys("#ctl-ks", "?").await;
    assert_eq!(
        page.js("return document.getElementById('keys').open").await,
        false,
        "shortcuts off: ? is the screen reader's"
    );

    // Reduced motion: no transition runs and the animation does not start by itself.
    // The plots grey as a person makes them: a value out of reach (the path's end at
    // its slider's lowest); then the greying's transition is read off the plots.
    let greyed = "const p = document.getElementById('plots'); return [p.classList.contains('stale'), getComputedStyle(p).transitionDuration]";
    page.keys("#ctl-path-u_end", key::HOME).await;
    page.wait_state("error").await;
    assert_eq!(
        page.js(greyed).await,
        json!([true, "0.2s, 0.2s"]),
        "without the preference the greying is a transition"
    );
    page.cdp(
        "Emulation.setEmulatedMedia",
        json!({ "features": [{ "name": "prefers-reduced-motion", "value": "reduce" }] }),
    )
    .await;
    page.client.goto("about:blank").await.unwrap();
    page.goto(&page.url.clone()).await;
    page.described().await;
    assert_eq!(page.js("return matchMedia('(prefers-reduced-motion: reduce)').matches").await, true);
    // Had it started by itself, its first frames would have moved the time by now: the
    // page has drawn and described the state, and answers one more request.
    page.canvas_prints().await;
    assert_eq!(
        page.js("return [window.flexarm.state().t, document.getElementById('play').getAttribute('aria-pressed')]")
            .await,
        json!([0, "false"])
    );
    page.keys("#ctl-path-u_end", key::HOME).await;
    page.wait_state("error").await;
    assert_eq!(page.js(greyed).await, json!([true, "0s"]), "reduced motion: the plots grey at once");
    page.cdp("Emulation.setEmulatedMedia", json!({ "features": [] })).await;

    // The About panel, opened by its summary: the model's diagram as SVG elements,
    // named by its caption.
    page.click("#about summary").await;
    assert_eq!(page.js("return document.getElementById('about').open").await, true);
    page.until(20, "return document.querySelector('#about-diagram-art svg') !== null").await;
    let svg = page.js("const s = document.querySelector('#about-diagram-art svg'); return [s.getAttribute('role'), s.getAttribute('aria-labelledby'), s.querySelectorAll('text').length, s.querySelectorAll('polyline').length, s.getBoundingClientRect().width > 300]").await;
    let file = std::fs::read_to_string(flexarm_e2e::repo_root().join("docs/diagram.svg")).unwrap();
    assert_eq!(
        svg,
        json!(["img", "about-diagram-caption", file.matches("<text").count(), file.matches("<polyline").count(), true])
    );
    assert_eq!(page.errors().await, Vec::<String>::new(), "no CSP violation");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_offline_file_describes_its_charts_and_shows_the_diagram_within_its_policy() {
    let file = flexarm_e2e::repo_root().join("dist/flexarm-offline.html");
    assert!(file.exists(), "run `cargo xtask dist` (cargo xtask test does)");
    let page = Page::open(1280, 900).await;
    page.goto(&format!("file://{}", file.display())).await;
    page.described().await;
    for (label, description) in charts(&page).await {
        assert!(label.contains(" at ") || label.contains(" to "), "{label}");
        assert!(description.split_whitespace().count() >= 20, "{label}: {description}");
    }
    page.click("#about summary").await;
    page.until(20, "return document.querySelector('#about-diagram-art svg') !== null").await;
    page.click("#plot-1-table-switch").await;
    table_of(&page, 1).await;
    assert_eq!(page.errors().await, Vec::<String>::new(), "no CSP violation offline");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn every_time_charts_listen_button_plays_its_chart_and_escape_stops_it() {
    let page = Page::open(1280, 900).await;
    for hash in ["view=paper&replay=flexible", "view=flexible&dwell=1&replay=flexible"] {
        open(&page, hash).await;
        watch_announcer(&page).await;
        let shown = page
            .js("return [...document.querySelectorAll('.chart-listen')].filter(b => b.getClientRects().length > 0).map(b => [b.id, b.getAttribute('aria-label')])")
            .await;
        let shown = shown.as_array().unwrap().clone();
        assert!(shown.len() >= 2, "{hash}: {shown:?}");
        for button in shown {
            let (id, label) = (button[0].as_str().unwrap(), button[1].as_str().unwrap());
            page.js("window.__said.length = 0; return 0").await;
            page.click(&format!("#{id}")).await;
            let pressed = format!("return document.getElementById('{id}').getAttribute('aria-pressed')");
            assert_eq!(page.js(&pressed).await, "true", "{hash}: {id}");
            let said = page.until(20, "return window.__said.find(s => s.startsWith('Listening to'))").await;
            let said = said.as_str().unwrap();
            assert!(
                said.starts_with("Listening to ") && said.ends_with("Escape stops."),
                "{hash}: {id} ({label}): {said}"
            );
            page.keys(&format!("#{id}"), key::ESCAPE).await;
            assert_eq!(page.js(&pressed).await, "false", "{hash}: {id}: Escape stops it");
        }
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
