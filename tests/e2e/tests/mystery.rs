//! What a mystery hides, for every parameter that may be one (src/lesson/mystery.rs),
//! in headless Chromium: with `mystery=` in the link, its value is in no DOM text or
//! attribute (the figures, the charts' words and tables, the live region's sounds, the
//! worksheet), no download (CSV, JSON, each chart's SVG with its caption), and neither
//! is what gives it by one formula: with EI or rho2 the mystery, the natural
//! frequencies omega_k = (k pi / l2)^2 sqrt(EI / rho2), in rad/s, in Hz or as periods.

use flexarm::lesson::{mystery_code, MYSTERIES};
use flexarm::Params;
use flexarm_e2e::Page;

/// Where `needle` stands as a number of its own in `hay` (no digit or point right
/// before it, no digit right after: "0.317" is not in "-0.3172").
fn find_number(hay: &str, needle: &str) -> Option<usize> {
    let starts_number = needle.starts_with(|c: char| c.is_ascii_digit());
    hay.match_indices(needle).map(|(at, _)| at).find(|&at| {
        let before = hay[..at].chars().next_back();
        let after = hay[at + needle.len()..].chars().next();
        let clear_before = !starts_number || !before.is_some_and(|c| c.is_ascii_digit() || c == '.');
        clear_before && !after.is_some_and(|c| c.is_ascii_digit())
    })
}

/// A value for each parameter that no other figure of the page is likely to show.
fn odd_value(key: &str) -> &'static str {
    match key {
        "ks" => "37.3",
        "ei2" => "3.71",
        "rho2" => "0.317",
        "m3_start" => "0.373",
        "m3_growth" => "1.37",
        "gyration_radius" => "0.0737",
        "i1" => "0.0937",
        "hub1_factor" => "13.7",
        "hub2_factor" => "7.37",
        "gaussian_sigma" => "0.137",
        other => panic!("no value chosen for the mystery {other}"),
    }
}

/// Every text the DOM shows or holds: text, attributes but SVG geometry, form values.
const DOM_TEXTS: &str = "const geometry = new Set(['d', 'x', 'y', 'width', 'height', 'viewBox', 'transform', 'points', 'r', 'cx', 'cy', 'stroke-width', 'font-size']);
    const out = [document.title, document.body.innerText, document.body.textContent];
    for (const el of document.querySelectorAll('*')) {
        for (const a of el.attributes) if (!geometry.has(a.name)) out.push(`${el.tagName}@${a.name}=${a.value}`);
        if (typeof el.value === 'string') out.push(`${el.tagName}#${el.id}.value=${el.value}`);
    }
    return out.join('\\n');";

/// The texts that give away `key` = `value` besides the value itself: each natural
/// frequency in rad/s and in Hz, and its period in s, as the page would write them.
fn giveaways(key: &str, value: f64) -> Vec<String> {
    let mut p = Params::default();
    let mut out = Vec::new();
    let (ei, rho) = match key {
        "ei2" => (value, p.rho2),
        "rho2" => (p.ei2, value),
        _ => return out,
    };
    p.ei2 = ei;
    p.rho2 = rho;
    for k in 1..=p.modes {
        let omega = (k as f64 * std::f64::consts::PI / p.l2).powi(2) * (ei / rho).sqrt();
        let sig3 = flexarm::plot::describe::text::sig3;
        out.push(format!("{} rad/s", sig3(omega)));
        out.push(format!("{} Hz", sig3(omega / (2.0 * std::f64::consts::PI))));
        out.push(format!("{} s", sig3(2.0 * std::f64::consts::PI / omega)));
    }
    out
}

#[tokio::test(flavor = "multi_thread")]
async fn every_mystery_is_in_no_text_no_download_and_gives_nothing_away() {
    let page = Page::open(1280, 1000).await;
    for m in MYSTERIES {
        let text = odd_value(m.key);
        let value: f64 = text.parse().unwrap();
        let code = mystery_code(m.key, text);
        let mut leaks = Vec::new();
        for view in ["paper", "flexible", "compare", "sweep"] {
            let hash = format!("view={view}&dwell=1&n=3&mystery={code}");
            assert_eq!(page.open_hash(&hash).await, "ready", "{}: #{hash}", m.key);
            page.described().await;
            // Every chart's table, and its sound's words where it has one.
            let shown = page.js("return [...document.querySelectorAll('#plots figure.plot')].map((f, i) => f.hidden ? null : i).filter(i => i !== null)").await;
            for i in shown.as_array().unwrap().iter().map(|v| v.as_u64().unwrap()) {
                page.click(&format!("#plot-{i}-table-switch")).await;
            }
            page.until(20, "return [...document.querySelectorAll('#plots figure.plot')].every(f => f.hidden || !!f.querySelector('.chart-table tbody tr'))").await;
            page.js("window.__said = []; new MutationObserver(() => { const t = document.getElementById('announcer').textContent; if (t) window.__said.push(t); }).observe(document.getElementById('announcer'), { childList: true, characterData: true, subtree: true }); return 0").await;
            let listen = page.js("const b = [...document.querySelectorAll('.chart-listen')].find(b => b.getClientRects().length > 0); return b ? b.id : null").await;
            if let Some(id) = listen.as_str() {
                page.click(&format!("#{id}")).await;
                page.until(20, "return window.__said.length > 0").await;
                page.click(&format!("#{id}")).await;
            }
            let dom = page.js(DOM_TEXTS).await.as_str().unwrap().to_string();
            let said = page.js("return window.__said.join('\\n')").await.as_str().unwrap().to_string();
            for (what, body) in [("the page", &dom), ("the live region", &said)] {
                for leak in std::iter::once(text.to_string()).chain(giveaways(m.key, value)) {
                    if let Some(at) = find_number(body, &leak) {
                        let around: String = body[at.saturating_sub(60)..].chars().take(120 + leak.len()).collect();
                        leaks.push(format!("{view}: {what} shows {leak} in: {around}"));
                    }
                }
            }
            if m.frequencies && dom.contains("Natural frequency") {
                leaks.push(format!("{view}: the natural frequencies are shown"));
            }
        }
        // The downloads, from the Paper view.
        assert_eq!(page.open_hash(&format!("dwell=1&mystery={code}")).await, "ready");
        let csv = page.download_text("#export-csv", "flexarm.csv").await;
        let json = page.download_text("#export-json", "flexarm.json").await;
        let names: Vec<String> =
            ["torque", "force", "beam", "scene"].iter().map(|p| format!("flexarm-paper-{p}.svg")).collect();
        let svgs = page.download("#export-svg", &names.iter().map(String::as_str).collect::<Vec<_>>()).await;
        let parsed: serde_json::Value = serde_json::from_str(&json).unwrap();
        let params = &parsed["params"];
        let leaf = m.key.split('.').next_back().unwrap();
        if params.get(leaf).is_some() {
            leaks.push("the JSON's params hold it".to_string());
        }
        for field in m.json {
            if parsed.get(field).is_some() {
                leaks.push(format!("the JSON holds {field}"));
            }
        }
        let captions: Vec<String> = svgs
            .iter()
            .flat_map(|svg| {
                let svg = String::from_utf8_lossy(svg).to_string();
                svg.split('>')
                    .filter_map(|p| p.split('<').next().map(str::to_string))
                    .filter(|t| !t.is_empty())
                    .collect::<Vec<_>>()
            })
            .collect();
        for leak in std::iter::once(text.to_string()).chain(giveaways(m.key, value)) {
            if csv.lines().filter(|l| l.starts_with('#')).any(|l| find_number(l, &leak).is_some()) {
                leaks.push(format!("the CSV's head shows {leak}"));
            }
            if captions.iter().any(|t| find_number(t, &leak).is_some()) {
                leaks.push(format!("an SVG's text shows {leak}"));
            }
        }
        assert!(leaks.is_empty(), "the mystery {} = {text} leaks: {leaks:#?}", m.key);
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
