//! Every control is driven: this binary lists, from the live DOM, every interactive
//! element the page shows (buttons, menus, fields, check boxes, sliders, `summary`,
//! links) in each view and with each panel open, and fails naming any that no page
//! test of this run drove with real WebDriver input (a click, keys, a pointer drag),
//! by the names the harness records (`flexarm_e2e::NAME_OF`). `cargo xtask e2e` (and
//! `cargo xtask test`) runs it after every other page test binary; run alone it says
//! so and fails. The panels are opened here by script: this test prepares states and
//! lists what they show; it drives nothing and records nothing.

use std::collections::BTreeSet;

use flexarm::lesson::EXPERIMENTS;
use flexarm_e2e::{driven, offline_url, Page};

/// Opens the panels a state can show, by script (preparation, not an action under test).
const OPEN_PANELS: &str = "for (const id of ['more', 'about']) document.getElementById(id).open = true;
    const c = document.getElementById('customise-open');
    if (!c.hidden && document.getElementById('customise').hidden) c.click();
    const embed = document.getElementById('cust-embed');
    if (embed && !embed.checked) embed.click();
    for (const f of document.querySelectorAll('#plots figure.plot')) {
      const s = f.querySelector('.chart-table-switch');
      if (!f.hidden && s && s.getAttribute('aria-checked') !== 'true') s.click();
    }
    return 0";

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
    let page = Page::open(1280, 1000).await;
    let mut shown = BTreeSet::new();
    for hash in hashes() {
        assert_eq!(page.open_hash(&hash).await, "ready", "#{hash}");
        shown.extend(page.shown_controls().await);
        page.js(OPEN_PANELS).await;
        page.until(20, "return document.querySelector('#about-diagram-art svg') !== null").await;
        shown.extend(page.shown_controls().await);
        // The keys dialog, modal over the rest.
        page.js("document.getElementById('keys-open').click(); return 0").await;
        shown.extend(page.shown_controls().await);
        page.js("document.getElementById('keys').close(); return 0").await;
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

    let driven = driven().expect("no records of driven controls: run the page tests with `cargo xtask e2e` (or `cargo xtask test`), which runs this test last");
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
