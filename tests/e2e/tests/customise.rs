//! Customise for class, driven as a teacher drives it (real clicks, keys and choices,
//! in headless Chromium): the button opens and closes the panel; every control of it
//! changes the link it previews (each view's box and the first view, each parameter's
//! shown / locked / hidden and its slider's range, the mystery parameter and its value,
//! play, the projector theme, the embedded mode and its `<iframe>` snippet); the copy
//! buttons say what they did; "Open it in a new tab" opens the class's page.

use flexarm::model::spec::{Domain, PARAMS};
use flexarm::plot::views::{control_id, VIEWS};
use flexarm_e2e::Page;

/// The link the panel previews.
async fn link(page: &Page) -> String {
    page.js("return document.getElementById('cust-link').value").await.as_str().unwrap().to_string()
}

/// The hash entries of the previewed link.
async fn entries(page: &Page) -> Vec<String> {
    let link = link(page).await;
    // The browser keeps brackets percent-encoded in the fragment.
    let link = link.replace("%5B", "[").replace("%5D", "]");
    link.split_once('#').map(|(_, h)| h.split('&').map(str::to_string).collect()).unwrap_or_default()
}

/// Whether the link holds an entry `key=...` whose list includes `item`.
async fn lists(page: &Page, key: &str, item: &str) -> bool {
    entries(page)
        .await
        .iter()
        .any(|e| e.strip_prefix(&format!("{key}=")).is_some_and(|v| v.split(',').any(|x| x == item)))
}

#[tokio::test(flavor = "multi_thread")]
async fn every_control_of_customise_for_class_changes_the_link_it_previews() {
    let page = Page::load(1280, 1000).await;
    page.click("#customise-open").await;
    assert_eq!(page.js("return [document.getElementById('customise').hidden, document.getElementById('customise-open').getAttribute('aria-expanded')]").await, serde_json::json!([false, "true"]));
    assert!(entries(&page).await.iter().all(|e| e.is_empty()), "the page as it is: {}", link(&page).await);

    // The views: a box each, and the one opened first.
    for view in VIEWS {
        page.click(&format!("#cust-view-{}", view.id)).await;
        let others: Vec<&str> = VIEWS.iter().filter(|v| v.id != view.id).map(|v| v.id).collect();
        assert!(
            entries(&page).await.contains(&format!("views={}", others.join(","))),
            "{}: {}",
            view.id,
            link(&page).await
        );
        page.click(&format!("#cust-view-{}", view.id)).await;
        assert!(!link(&page).await.contains("views="), "{}", link(&page).await);
    }
    for view in VIEWS.iter().rev() {
        page.choose("#cust-first", view.id).await;
        let want = format!("view={}", view.id);
        assert!(view.id == "paper" || entries(&page).await.contains(&want), "{want}: {}", link(&page).await);
    }

    // Each parameter: locked, hidden, shown again; a narrower slider.
    for spec in PARAMS.iter() {
        let id = control_id(spec.key);
        page.choose(&format!("#cust-mode-{id}"), "locked").await;
        assert!(lists(&page, "lock", spec.key).await, "{}: {}", spec.key, link(&page).await);
        page.choose(&format!("#cust-mode-{id}"), "hidden").await;
        assert!(
            lists(&page, "hide", spec.key).await && !lists(&page, "lock", spec.key).await,
            "{}: {}",
            spec.key,
            link(&page).await
        );
        page.choose(&format!("#cust-mode-{id}"), "shown").await;
        assert!(!lists(&page, "hide", spec.key).await, "{}: {}", spec.key, link(&page).await);
        let Some(c) = spec.control() else { continue };
        let whole = matches!(spec.domain, Domain::Count { .. });
        let at = |f: f64| {
            let v = c.min + f * (c.max - c.min);
            if whole {
                v.round()
            } else {
                (v * 1e3).round() / 1e3
            }
        };
        let (a, b) = (at(0.25), at(0.75));
        page.fill(&format!("#cust-from-{id}"), &a.to_string()).await;
        page.fill(&format!("#cust-to-{id}"), &b.to_string()).await;
        let range = format!("range.{}=", spec.key);
        assert!(entries(&page).await.iter().any(|e| e.starts_with(&range)), "{range}{a},{b}: {}", link(&page).await);
        page.fill(&format!("#cust-from-{id}"), "").await;
        page.fill(&format!("#cust-to-{id}"), "").await;
        assert!(!entries(&page).await.iter().any(|e| e.starts_with(&range)), "{range} cleared: {}", link(&page).await);
    }

    // The mystery: a parameter, then its value (the menu shows the value of the page).
    page.choose("#cust-mystery", "ks").await;
    assert_eq!(
        page.js("return document.getElementById('cust-mystery-value').value").await,
        "10",
        "the value the page has"
    );
    page.fill("#cust-mystery-value", "37").await;
    let code = flexarm::lesson::mystery_code("ks", "37");
    assert!(entries(&page).await.contains(&format!("mystery={code}")), "{}", link(&page).await);
    page.choose("#cust-mystery", "").await;
    assert!(!link(&page).await.contains("mystery="), "{}", link(&page).await);

    // Start and look.
    for (box_id, entry) in [("#cust-play", "play=1"), ("#cust-theme", "theme=projector"), ("#cust-embed", "embed=1")] {
        page.click(box_id).await;
        assert!(entries(&page).await.contains(&entry.to_string()), "{entry}: {}", link(&page).await);
    }
    let iframe = page.js("return document.getElementById('cust-iframe').value").await;
    assert!(
        iframe.as_str().unwrap().starts_with("<iframe src=\"") && iframe.as_str().unwrap().contains("embed=1"),
        "{iframe}"
    );
    page.click("#cust-embed").await;

    // The copy buttons say what they did (copied, or how to copy by hand).
    for button in ["#cust-copy", "#cust-copy-iframe"] {
        page.js("document.getElementById('cust-copied').textContent = ''; return 0").await;
        page.click(button).await;
        let said = page.until(20, "return document.getElementById('cust-copied').textContent").await;
        assert!(["copied", "select the text above and copy it"].contains(&said.as_str().unwrap()), "{button}: {said}");
    }

    // The class's page, in a new tab.
    let want = link(&page).await;
    let before = page.client.windows().await.unwrap();
    page.click("#cust-open").await;
    let tab = page.new_window(&before).await;
    page.client.switch_to_window(tab).await.unwrap();
    // It starts playing with its first plots (and so stays busy, drawing each frame).
    page.until(60, "return document.getElementById('play') && document.getElementById('play').getAttribute('aria-pressed') === 'true'").await;
    // (Playing, it writes its time into the link as it goes.)
    let untimed = |l: &str| l.split(['#', '&']).filter(|e| !e.starts_with("t=")).collect::<Vec<_>>().join("&");
    assert_eq!(untimed(&page.href().await), untimed(&want), "the new tab opens the class's link");
    // As the link says: the projector theme, and playing.
    let look = page.js("return [document.documentElement.dataset.theme, document.getElementById('play').getAttribute('aria-pressed')]").await;
    assert_eq!(look, serde_json::json!(["projector", "true"]), "the class's page as its link says");
    page.client.close_window().await.unwrap();
    page.client.switch_to_window(before[0].clone()).await.unwrap();

    // The teacher's notes, in a new tab (the served repository has no rendered notes:
    // dist/ does, see docs.rs; the tab asks for them).
    let before = page.client.windows().await.unwrap();
    page.click("#cust-notes").await;
    let tab = page.new_window(&before).await;
    page.client.switch_to_window(tab).await.unwrap();
    page.until(20, "return location.pathname.endsWith('/docs/teaching.html')").await;
    page.client.close_window().await.unwrap();
    page.client.switch_to_window(before[0].clone()).await.unwrap();

    // The button closes the panel again.
    page.click("#customise-open").await;
    assert_eq!(page.js("return [document.getElementById('customise').hidden, document.getElementById('customise-open').getAttribute('aria-expanded')]").await, serde_json::json!([true, "false"]));
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
