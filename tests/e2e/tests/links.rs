//! Links and presets: the page's state in its URL hash, in headless Chromium.
//! - A share link holds only what differs from the defaults, and opened in a fresh
//!   origin restores the same plots, figures, controls, toggles and time.
//! - A link with bad entries opens with the good ones used and each bad one listed in
//!   the notice; the cleaned state replaces the link; the "More" group's parameters
//!   are set and kept by a link (the pivot's two-number form read as its elements).
//! - A broken percent escape, on load and on a hash change, is a notice (no banner); a
//!   link over the output budget is refused at once, with the limit named beside its
//!   control, and Reset recovers.
//! - Generated links of good, bad and mixed entries (and one 100 KB key) show "ready"
//!   or a named refusal, list exactly their bad entries, and raise no page error.
//! - Sweep ranges over the whole range of doubles and time indices past 2^53 leave the
//!   page working with no Infinity or NaN shown; a refused sweep shows its reason.
//! - The presets menu holds the paper's fifteen cases, sets their parameters and the
//!   link, and a link of a case shows that case; a preset equal to the defaults stays
//!   chosen; playing writes the history once in 30 frames, and the time after a pause.

use flexarm_e2e::{key, Page};
use serde_json::Value;

#[tokio::test(flavor = "multi_thread")]
async fn a_share_link_restores_exactly_that_state_and_stays_short() {
    let page = Page::load(1280, 1000).await;
    assert!(!page.href().await.contains('#'), "the defaults need no hash");
    page.keys("#ctl-ks", key::END).await;
    page.wait_state("ready").await;
    assert!(page.href().await.ends_with("#ks=100"), "{}", page.href().await);
    page.choose("#ctl-surface-profile", "gaussian").await;
    page.keys("#ctl-surface-alpha_end", key::HOME).await;
    page.click("#view-motor").await;
    page.keys("#time", key::END).await;
    page.wait_state("ready").await;
    let link = page.href().await;
    let hash = link.split_once('#').unwrap().1.to_string();
    for part in ["ks=100", "surface.profile=gaussian", "surface.alpha_end=0", "motor=1", "t=2000"] {
        assert!(hash.split('&').any(|p| p == part), "{part} missing from {hash}");
    }
    assert_eq!(hash.split('&').count(), 5, "only what differs from the defaults: {hash}");
    page.click("#copy-link").await;
    assert!(page.text("#link-output").await.contains(&link));
    let prints = page.canvas_prints().await;
    let figures = page.text("#figures").await;
    page.close().await;

    // Another origin (a server of its own): nothing is shared but the link.
    let other = Page::open(1280, 1000).await;
    other.goto(&format!("{}#{hash}", other.url)).await;
    assert_eq!(other.canvas_prints().await, prints, "the link did not restore the same plots");
    assert_eq!(other.text("#figures").await, figures);
    assert_eq!(other.text("#ctl-ks-value").await, "100.0 N/m");
    assert_eq!(other.js("return document.getElementById('view-motor').checked").await, true);
    assert_eq!(other.text("#time-value").await, "5.00 s");
    assert_eq!(other.js("return document.getElementById('notice').hidden").await, true);
    assert_eq!(other.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn a_link_with_bad_entries_still_opens_and_lists_them() {
    let page = Page::open(1280, 1000).await;
    let url = format!(
        "{}#bogus=1&ks=2e6&surface.profile=wobbly&modes=abc&m3_start=0.3&l1=0.55&surface.pivot=0.9,0.25&steps=x",
        page.url
    );
    page.goto(&url).await;
    let notice = page.text("#notice").await;
    for part in [
        "bogus: not a setting of this page",
        "ks: 2e6 is outside 0 to 1000000 N/m, set to 1000000",
        "`wobbly` is not one of",
        "modes: `abc` is not a number",
        "steps: `x` is not a number",
    ] {
        assert!(notice.contains(part), "{part} missing from the notice: {notice}");
    }
    assert_eq!(page.text("#ctl-ks-value").await, "1000000.0 N/m");
    assert_eq!(page.text("#ctl-m3_start-value").await, "0.30 kg", "the good entries are used");
    // The cleaned state replaces the link.
    let href = page.href().await;
    assert!(!href.contains("bogus") && href.contains("ks=1000000") && href.contains("m3_start=0.3"), "{href}");
    // Parameters of the "More" group are set by a link too, and kept in it (the
    // pivot's two-number form is read and written as its one changed element).
    assert!(href.contains("l1=0.55") && href.contains("surface.pivot[1]=0.25"), "{href}");
    let json: Value =
        serde_json::from_str(page.js("return window.flexarm.export('json')").await.as_str().unwrap()).unwrap();
    assert_eq!(json["params"]["l1"], 0.55);
    assert_eq!(json["params"]["surface"]["pivot"], serde_json::json!([0.9, 0.25]));
    assert_eq!(page.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn a_broken_escape_is_a_notice_and_a_link_over_the_budget_a_named_refusal() {
    let page = Page::open(1280, 1000).await;
    assert_eq!(page.open_hash("%=1").await, "ready", "a broken escape on load is a notice");
    assert!(page.text("#notice").await.contains("broken percent escape"));
    // The notice's Dismiss hides it.
    page.click("#notice-close").await;
    assert_eq!(page.js("return document.getElementById('notice').hidden").await, true, "Dismiss hides the notice");
    assert_eq!(page.edit_hash("%=2").await, "ready", "a broken escape on a hash change is a notice");
    assert!(page.text("#notice-list").await.contains("%=2"), "{}", page.text("#notice-list").await);
    assert_eq!(page.js("return document.getElementById('banner').hidden").await, true);
    // A link over the output budget: refused, its limit named beside its control, and
    // the page stays ready for the next input (its time is the benchmark's).
    assert_eq!(page.open_hash("steps=200000&modes=10&beam_points=1001&compare=1").await, "error");
    let message = page.text("#ctl-beam_points-error").await;
    assert!(message.contains("limit of 50000000") && message.contains("lower"), "{message}");
    assert_eq!(page.errors().await, Vec::<String>::new(), "no trap, no uncaught error");
    // The error goes when the input is good again.
    page.click("#reset").await;
    page.wait_state("ready").await;
    assert_eq!(page.text("#ctl-beam_points-error").await, "");
    assert!(!page.href().await.contains("beam_points"), "Reset back to the defaults: {}", page.href().await);
}

/// A seeded generator of test inputs.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn pick<'a>(&mut self, list: &[&'a str]) -> &'a str {
        list[self.next() as usize % list.len()]
    }
}

/// An entry as the browser keeps it in the URL's fragment (it percent-encodes the
/// fragment set: space, ", <, >, `).
fn in_fragment(entry: &str) -> String {
    entry.replace(' ', "%20").replace('"', "%22").replace('<', "%3C").replace('>', "%3E").replace('`', "%60")
}

/// The notice's quote of an entry (the page cuts at 80 characters).
fn cut(text: &str) -> String {
    if text.chars().count() > 80 {
        format!("{}...", text.chars().take(80).collect::<String>())
    } else {
        text.to_string()
    }
}

/// Entries the page uses as they are.
const GOOD: [&str; 19] = [
    "ks=20",
    "modes=5",
    "view=flexible",
    "joint_profile=gaussian",
    "t=100",
    "dwell=1",
    "motor=1",
    "wrist=true",
    "surface.profile=stationary",
    "compare=contact",
    "ei2=5",
    "duration=2",
    "steps=400",
    "beam_points=2",
    "modes=20",
    "m3_start=0",
    "gaussian_sigma=0.02",
    "surface.alpha_end=150",
    "contact=unilateral",
];

/// Entries the notice must list: broken escapes, unknown keys, markup, numbers outside
/// JSON's grammar or the table's range, options that do not exist, prototype keys.
const BAD: [&str; 34] = [
    "%=1",
    "ks=%zz",
    "%E0%A4%A=1",
    "xyz=1",
    "<img src=x onerror=alert(1)>=1",
    "ks=<script>alert(1)</script>",
    "ks=0x10",
    "ks=%205",
    "ks=1e-400",
    "ks=1e400",
    "modes=999",
    "modes=2.5",
    "motor=2",
    "compare=yes",
    "view=nowhere",
    "joint_profile=wobbly",
    "t=-1",
    "__proto__=1",
    "constructor=x",
    "ks=",
    "ks",
    "n=1000",
    "sweep=joint_profile",
    "steps=1e9",
    "duration=0",
    "l1=-5",
    "surface.pivot=1,2,3",
    "%F0%9F%98%80=1",
    "javascript:alert(1)=1",
    "ks=NaN",
    "ks=Infinity",
    "ks=+5",
    "ks=.5",
    "ks=1_0",
];

/// How many generated links of each kind (good entries, bad ones, both) the page opens.
const LINKS_PER_KIND: usize = 24;

/// Edits the page's address to `hash` (the `hashchange` path, which a load takes too,
/// without a new engine) and returns the state it settles in. Where the URL already
/// reads `hash` (the page's cleaned link can), no `hashchange` comes: the page loads it
/// afresh instead.
async fn follow(page: &Page, hash: &str) -> String {
    let href = page.href().await;
    let now = href.split_once('#').map(|(_, h)| h.to_string()).unwrap_or_default();
    let quoted = serde_json::to_string(hash).unwrap();
    // The fragment as the browser will keep it.
    let kept = page.js(&format!("const u = new URL(location.href); u.hash = {quoted}; return u.hash.slice(1)")).await;
    if kept.as_str() == Some(now.as_str()) {
        page.open_hash(hash).await
    } else {
        page.edit_hash(hash).await
    }
}

/// node's property test of the codec (`www/tests/hash.test.js`) decodes 2000 random
/// hashes and checks that every entry is used or listed, and that the state survives
/// the round trip. What node cannot check is the page around the codec: that the
/// solver then shows "ready" or a refusal with its message, that the notice quotes
/// exactly the bad entries as the browser keeps them in the URL (percent-encoded, cut
/// at 80 characters), and that no error escapes; a few dozen links of each kind show
/// it. They are followed as edits of the address (hash changes): a fresh load takes
/// the same path after the engine starts, which the other tests of this file load.
#[tokio::test(flavor = "multi_thread")]
async fn generated_links_show_ready_or_a_named_refusal_and_list_each_bad_entry() {
    let page = Page::open(1280, 1000).await;
    let mut rng = Lcg(20261214);
    let mut links: Vec<(Vec<String>, Vec<String>)> = Vec::new();
    for kind in [&GOOD[..], &BAD[..], &[&GOOD[..], &BAD[..]].concat()[..]] {
        for _ in 0..LINKS_PER_KIND {
            let (mut entries, mut listed, mut keys) = (Vec::new(), Vec::new(), std::collections::HashSet::new());
            for _ in 0..1 + rng.next() % 6 {
                let entry = rng.pick(kind);
                if !keys.insert(entry.split('=').next().unwrap().to_string()) {
                    continue;
                }
                if BAD.contains(&entry) {
                    listed.push(entry.to_string());
                }
                entries.push(entry.to_string());
            }
            links.push((entries, listed));
        }
    }
    let garbage: String = (0..100 * 1024).map(|k| (b'a' + (k % 26) as u8) as char).collect();
    links.push((vec!["ks=20".to_string(), format!("{garbage}=1")], vec![format!("{garbage}=1")]));
    assert_eq!(page.open_hash("").await, "ready");
    for (entries, listed) in links {
        let hash = entries.join("&");
        let state = follow(&page, &hash).await;
        assert!(state == "ready" || state == "error", "#{}: {state}", cut(&hash));
        if state == "error" {
            let named = page
                .js("return Array.from(document.querySelectorAll('.error')).map(e => e.textContent).join(' ')")
                .await;
            assert!(!named.as_str().unwrap().trim().is_empty(), "#{}: a refusal with no message", cut(&hash));
        }
        let quoted =
            page.js("return Array.from(document.querySelectorAll('#notice-list code')).map(c => c.textContent)").await;
        let quoted: Vec<String> = quoted.as_array().unwrap().iter().map(|q| q.as_str().unwrap().to_string()).collect();
        for entry in &listed {
            let entry = cut(&in_fragment(entry));
            assert!(quoted.contains(&entry), "#{}: {entry} not listed in {quoted:?}", cut(&hash));
        }
        assert_eq!(quoted.len(), listed.len(), "#{}: only the bad entries are listed: {quoted:?}", cut(&hash));
        let errors = page.errors().await;
        assert!(errors.is_empty(), "#{}: {errors:?}", cut(&hash));
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn extreme_sweep_ranges_and_time_indices_leave_the_page_working() {
    let page = Page::open(1280, 900).await;
    // Sweeps over the whole range of doubles, either way, and log-spaced: every value
    // runs or is refused, and the page shows numbers.
    for hash in [
        "view=sweep&from=-1e308&to=1e308",
        "view=sweep&from=1e308&to=-1e308&n=2",
        "view=sweep&from=1e-300&to=1e300&log=1",
    ] {
        assert_eq!(page.open_hash(hash).await, "ready", "{hash}");
        let text = page.js("return document.body.innerText").await.as_str().unwrap().to_string();
        assert!(!text.contains("Infinity") && !text.contains("NaN"), "{hash}: {text}");
        page.click("#tab-paper").await;
        assert_eq!(page.settle(20).await, "ready", "{hash}: the Paper view after it");
        assert_eq!(page.js("return document.body.dataset.view").await, "paper");
    }
    // A log-spaced sweep from 0 is refused with its reason (and frees its table once:
    // a second free would be a page error, checked below).
    assert_eq!(page.open_hash("view=sweep&from=0&to=10&log=1").await, "error");
    let refusal = page.text("#solver-error").await;
    assert!(refusal.contains("logarithmic spacing needs both ends above 0"), "{refusal:?}");
    page.click("#tab-paper").await;
    assert_eq!(page.settle(20).await, "ready");
    // Time indices past any sample, and past 2^53 and 2^64: a notice, and the engine runs.
    for t in ["1e20", "9007199254740993", "18446744073709551616"] {
        assert_eq!(page.open_hash(&format!("t={t}")).await, "ready", "t={t}");
        assert!(page.text("#notice-list").await.contains("is not a sample number"), "t={t}");
    }
    let errors = page.errors().await;
    assert!(errors.is_empty(), "{errors:?}");
}

#[tokio::test(flavor = "multi_thread")]
async fn presets_set_the_papers_cases_and_the_url() {
    let page = Page::load(1280, 1000).await;
    let options =
        page.js("return Array.from(document.querySelectorAll('#preset option')).map(o => o.textContent)").await;
    let options: Vec<&str> = options.as_array().unwrap().iter().map(|o| o.as_str().unwrap()).collect();
    for name in [
        "defaults",
        "Fig. 4 Sinusoidal profile joint motion on stationary surface",
        "Fig. 7a Sine-Polynomial",
        "Fig. 9b Gauss.-Gauss.",
    ] {
        assert!(options.contains(&name), "{name} missing from {options:?}");
    }
    assert_eq!(options.len(), 17, "custom, defaults and 15 cases");
    page.choose("#preset", "fig7a").await;
    page.wait_state("ready").await;
    assert_eq!(page.js("return document.getElementById('ctl-joint_profile').value").await, "polynomial");
    assert_eq!(page.js("return document.getElementById('ctl-surface-profile').value").await, "sine");
    assert!(page.href().await.ends_with("#joint_profile=polynomial"), "{}", page.href().await);
    page.choose("#preset", "fig8").await;
    page.wait_state("ready").await;
    let href = page.href().await;
    assert!(href.contains("joint_profile=gaussian") && href.contains("surface.profile=stationary"), "{href}");
    // Opening that link shows the case in the menu.
    page.goto(&format!("{}#joint_profile=gaussian&surface.profile=gaussian", page.url)).await;
    assert_eq!(page.js("return document.getElementById('preset').value").await, "fig9b");
    page.choose("#preset", "defaults").await;
    page.wait_state("ready").await;
    assert!(!page.href().await.contains('#'));
}

#[tokio::test(flavor = "multi_thread")]
async fn a_preset_equal_to_the_defaults_stays_chosen_and_playing_spares_the_history() {
    let page = Page::open(1280, 900).await;
    assert_eq!(page.open_hash("").await, "ready");
    page.choose("#preset", "fig5a").await;
    assert_eq!(page.settle(20).await, "ready");
    assert_eq!(page.js("return document.getElementById('preset').value").await, "fig5a");
    // Playing writes the URL once in PLAY_FRAMES_PER_URL_WRITE frames, not once a frame.
    page.js("window.probe = { writes: 0, frames: 0 }; const r = history.replaceState.bind(history); history.replaceState = (...a) => { window.probe.writes += 1; r(...a); }; return 0").await;
    page.click("#play").await;
    assert_eq!(page.js("return document.getElementById('play').getAttribute('aria-pressed')").await, "true");
    // Each frame of playing moves the time: one state sent.
    let from = page.js("return window.flexarm.lastSent").await.as_u64().unwrap();
    let per = flexarm::plot::views::PLAY_FRAMES_PER_URL_WRITE as u64;
    page.until(60, &format!("return window.flexarm.lastSent - {from} >= {}", 3 * per)).await;
    let during = page.js("return window.probe.writes").await.as_u64().unwrap();
    let frames = page.js(&format!("return window.flexarm.lastSent - {from}")).await.as_u64().unwrap();
    page.click("#play").await;
    assert!(during >= 1, "playing writes the link now and then");
    assert!(during <= frames / per + 1, "{during} history writes in {frames} frames of playing");
    let t = page.js("return window.flexarm.state().t").await;
    page.until(20, &format!("return location.hash.includes('t={t}')")).await;
    assert_eq!(page.text("#play").await, "Play", "paused");
}
