//! The page with a hold after the motion (docs/model.md §6.1, §10.4): at T = 0.5 s with a
//! 1 s hold the stop's tau2 sample is a spike of about 403 N m, which the figures, the
//! torque chart's range, its words and its table's caption leave out of every peak and
//! name as the impulse it is, with its area; the hold's torques have a line of their
//! own, with the caveat on their ringing; and the Compare table of the joint-profile
//! experiment shows no peak of the spike's size. The figures are checked against runs
//! of the library here.

use flexarm::{simulate, Params};
use flexarm_e2e::Page;
use serde_json::Value;

/// Waits until the page is ready and its charts hold the words of the state shown.
async fn described(page: &Page) {
    page.until(
        20,
        "return document.body.dataset.state === 'ready' && window.flexarm.words.described === JSON.stringify(window.flexarm.state())",
    )
    .await;
}

/// The figures shown, as (term, description) pairs.
async fn figures(page: &Page) -> Vec<(String, String)> {
    let v = page.js("return [...document.querySelectorAll('#figures dt')].map((dt) => [dt.textContent, dt.nextElementSibling.textContent])").await;
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_str().unwrap().to_string(), p[1].as_str().unwrap().to_string()))
        .collect()
}

/// The description of figure `term`.
fn figure<'a>(rows: &'a [(String, String)], term: &str) -> &'a str {
    rows.iter().find(|(t, _)| t == term).map(|(_, d)| d.as_str()).unwrap_or_else(|| panic!("no {term} in {rows:?}"))
}

/// The first number of `text` after `key`.
fn number_after(text: &str, key: &str) -> f64 {
    let at = text.find(key).unwrap_or_else(|| panic!("`{key}` not in: {text}"));
    text[at + key.len()..].split_whitespace().next().unwrap().trim_end_matches([',', ';', ':']).parse().unwrap()
}

/// The largest |a_i - b_i| over i = 0..end-1.
fn peak(a: &[f64], b: Option<&[f64]>, end: usize) -> f64 {
    (0..end).map(|i| (a[i] - b.map_or(0.0, |b| b[i])).abs()).fold(0.0, f64::max)
}

const STOP: &str = "At the stop the profile's jerk steps: the model needs an impulsive torque there, about";
const NO_PEAK: &str = "its height grows as the time step shrinks and is no peak of the motion";

#[tokio::test(flavor = "multi_thread")]
async fn the_stops_impulse_is_named_with_its_area_and_no_peak_is_its_height() {
    let r = simulate(&Params { duration: 0.5, dwell: 1.0, ..Params::default() }).unwrap();
    let n = r.params.steps;
    let dt = 0.5 / n as f64;
    let area = dt * (r.tau2[n] - 0.5 * (r.tau2[n - 1] + r.tau2[n + 1]));
    assert!(r.tau2[n].abs() > 400.0, "the spike the page must not show as a peak: {}", r.tau2[n]);

    let page = Page::open(1280, 1000).await;
    assert_eq!(page.open_hash("duration=0.5&dwell=1").await, "ready");
    described(&page).await;
    let rows = figures(&page).await;
    let tau2 = number_after(figure(&rows, "Peak |tau2|"), "");
    assert!((tau2 - 5.04).abs() < 0.01, "Peak |tau2| {tau2} N m, the motion's 5.04 (not 403)");
    // The figure has three significant digits of the motion's peak.
    let motion = peak(&r.tau2, None, n);
    assert_eq!(tau2, flexarm::plot::describe::text::sig3(motion).parse::<f64>().unwrap(), "{tau2} against {motion}");
    let stop = figure(&rows, "Stop's impulse");
    assert!(stop.starts_with(STOP) && stop.contains(NO_PEAK), "{stop}");
    assert!((number_after(stop, STOP) - area).abs() <= 5e-4, "{stop} against {area} N m s");
    let hold = figure(&rows, "Hold's |tau2|");
    assert!(
        hold.starts_with("in the hold, up to ") && hold.ends_with(" N m: not converged, docs/model.md §10.4"),
        "{hold}"
    );
    let held = r.tau2[n + 2..].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!((number_after(hold, "up to") - held).abs() <= 5e-3 * held, "{hold} against {held}");
    let note = page.js("const n = document.querySelector('.hold-note'); return getComputedStyle(n).display !== 'none' && n.textContent").await;
    assert!(note.as_str().is_some_and(|t| t.contains("ringing grows")), "the caveat on the hold's torques: {note:?}");

    // The torque chart's range is the motion's: its tick labels stay within +-20 N m.
    let layouts = page.js("return window.flexarm.layout()").await;
    let ticks: Vec<f64> =
        layouts[0]["texts"].as_array().unwrap().iter().filter_map(|t| t["text"].as_str()?.parse().ok()).collect();
    assert!(ticks.len() > 4 && ticks.iter().all(|v| v.abs() <= 20.0), "the torque chart's labels: {ticks:?}");
    let words = page
        .js("const c = document.getElementById('plot-0'); return document.getElementById(c.getAttribute('aria-describedby')).textContent")
        .await;
    let words = words.as_str().unwrap();
    assert!(words.contains("Before the stop, tau1 from") && words.contains(STOP) && words.contains(NO_PEAK), "{words}");
    let tau2_range = &words[words.find("and tau2 from").unwrap()..];
    assert!((number_after(tau2_range, " to ") - 5.04).abs() < 0.01, "{words}");

    // The torque chart's table, switched on by a click: its caption names the impulse.
    page.click("button[aria-controls='plot-0-table']").await;
    page.until(20, "const c = document.getElementById('plot-0-table-caption'); return !!c && c.textContent.includes('At the stop')").await;
    let caption = page.text("#plot-0-table-caption").await;
    assert!(caption.contains(STOP) && caption.contains(NO_PEAK), "{caption}");

    // The flexible view, by a click on its tab: the flexible part's peak is the motion's too.
    page.click("#tab-flexible").await;
    described(&page).await;
    let rows = figures(&page).await;
    let flex = number_after(figure(&rows, "Peak |tau2 - tau2 rigid|"), "");
    let motion = peak(&r.tau2, Some(&r.tau2_rigid), n);
    let sig3 = |x: f64| flexarm::plot::describe::text::sig3(x).parse::<f64>().unwrap();
    assert!(flex == sig3(motion) && flex < 10.0, "{flex} (not 404): the motion's {motion} to three digits");
    assert!(figure(&rows, "Stop's impulse").starts_with(STOP));
    assert!(figure(&rows, "Hold's |tau2|").contains("not converged"));
    assert_eq!(page.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn the_joint_profile_experiments_compare_table_shows_no_peak_of_the_stop() {
    let e = flexarm::lesson::EXPERIMENTS.iter().find(|e| e.id == "joint-profile").unwrap();
    let page = Page::open(1280, 1000).await;
    assert_eq!(page.open_hash(&e.link()).await, "ready");
    page.until(20, "return document.querySelectorAll('#compare-table tbody tr').length === 4").await;
    let table: Value = page
        .js("const t = document.getElementById('compare-table'); return [...t.rows].map((r) => [...r.cells].map((c) => c.textContent))")
        .await;
    let table = table.as_array().unwrap();
    let head: Vec<&str> = table[0].as_array().unwrap().iter().map(|c| c.as_str().unwrap()).collect();
    let peaks: Vec<usize> = (0..head.len()).filter(|&k| head[k].starts_with("peak |tau")).collect();
    assert_eq!(peaks.len(), 2, "{head:?}");
    let mut options = Vec::new();
    for row in &table[1..] {
        let cells: Vec<&str> = row.as_array().unwrap().iter().map(|c| c.as_str().unwrap()).collect();
        options.push(cells[0].trim_end_matches(" (current)").to_string());
        for &k in &peaks {
            let v: f64 = cells[k].parse().unwrap_or_else(|_| panic!("{} of {}: {}", head[k], cells[0], cells[k]));
            assert!(v > 0.5 && v <= 30.0, "{} of {}: {v} N m", head[k], cells[0]);
        }
    }
    assert_eq!(options, ["sine", "polynomial", "gaussian", "septic"]);
    assert_eq!(page.errors().await, Vec::<String>::new());
}
