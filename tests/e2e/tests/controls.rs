//! Every control is driven: this binary lists, from the live DOM, every interactive
//! element the page shows (buttons, menus, fields, check boxes, sliders, `summary`,
//! links) in each view and with each panel open, and fails naming any that no page
//! test of this run drove with real WebDriver input (a click, keys, a pointer drag),
//! by the names the harness records (`flexarm_e2e::NAME_OF`). `cargo xtask e2e` (and
//! `cargo xtask test`) runs it after every other page test binary; run alone it says
//! so and fails. It reads the records before its own input: the clicks that open the
//! panels here (real ones too) count for nothing.

use std::collections::BTreeSet;

use flexarm::lesson::EXPERIMENTS;
use flexarm_e2e::{driven, key, offline_url, Page};

/// The next closed panel a state shows, as the CSS selector of what opens it (a
/// summary, a button, a check box, a chart's table switch), or null when all are open.
const NEXT_CLOSED: &str = "const visible = (e) => !!e && e.getClientRects().length > 0;
    for (const id of ['more', 'about']) {
      if (visible(document.querySelector(`#${id} > summary`)) && !document.getElementById(id).open) return `#${id} > summary`;
    }
    if (visible(document.getElementById('customise-open')) && document.getElementById('customise').hidden) return '#customise-open';
    const embed = document.getElementById('cust-embed');
    if (visible(embed) && !embed.checked) return '#cust-embed';
    for (const f of document.querySelectorAll('#plots figure.plot')) {
      const s = f.querySelector('.chart-table-switch');
      if (visible(s) && s.getAttribute('aria-checked') !== 'true') return `#${s.id}`;
    }
    return null";

/// The states whose controls are listed: each view, the replay, a lesson with its
/// experiment panel, a restricting lesson, a bad link's notice, and each theme.
fn hashes() -> Vec<String> {
    let mut out: Vec<String> =
        ["", "view=flexible&dwell=1", "view=compare", "view=sweep&n=5", "replay=flexible", "bogus=1"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    for e in EXPERIMENTS {
        out.push(e.link());
    }
    out.push("theme=projector&embed=1".to_string());
    out
}

#[tokio::test(flavor = "multi_thread")]
async fn every_control_the_page_shows_is_driven_by_a_test_with_real_input() {
    let driven = driven().expect("no records of driven controls: run the page tests with `cargo xtask e2e` (or `cargo xtask test`), which runs this test last");
    let page = Page::open(1280, 1000).await;
    let mut shown = BTreeSet::new();
    for hash in hashes() {
        assert_eq!(page.open_hash(&hash).await, "ready", "#{hash}");
        shown.extend(page.shown_controls().await);
        // Opened as a person opens them, one after another (a bound against a loop).
        for _ in 0..40 {
            let Some(next) = page.js(NEXT_CLOSED).await.as_str().map(str::to_string) else { break };
            page.click(&next).await;
        }
        assert_eq!(page.js(NEXT_CLOSED).await, serde_json::Value::Null, "#{hash}: a panel stays closed");
        page.until(20, "return document.querySelector('#about-diagram-art svg') !== null").await;
        shown.extend(page.shown_controls().await);
        // The keys dialog, modal over the rest.
        page.click("#keys-open").await;
        shown.extend(page.shown_controls().await);
        page.keys("#keys-close", key::ESCAPE).await;
    }
    // A long sweep on its way shows Cancel.
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}#view=sweep&n=201&steps=20000", page.url)).await.unwrap();
    page.until(60, "return !document.getElementById('progress').hidden").await;
    shown.extend(page.shown_controls().await);
    // The offline file has the Open a link field.
    page.client.goto("about:blank").await.unwrap();
    page.goto(&offline_url()).await;
    shown.extend(page.shown_controls().await);
    page.close().await;

    let undriven: Vec<&String> = shown.iter().filter(|name| !driven.contains_key(*name)).collect();
    println!(
        "controls: {} shown in {} states, {} driven by the page tests",
        shown.len(),
        hashes().len() + 2,
        shown.len() - undriven.len()
    );
    assert!(
        undriven.is_empty(),
        "{} of the {} controls the page shows are driven by no test with real input: {undriven:#?}",
        undriven.len(),
        shown.len()
    );
}
