//! The page smoke test of the edit loop (`cargo xtask test --fast`): the page loads in
//! worker mode with no error, every chart of the first view is drawn, and a keyboard
//! change of a slider redraws them and the figures.

use flexarm_e2e::{key, Page};

#[tokio::test(flavor = "multi_thread")]
async fn the_page_loads_draws_and_redraws_after_a_keyboard_change() {
    let page = Page::load(1280, 900).await;
    assert_eq!(page.errors().await, Vec::<String>::new());
    assert_eq!(page.js("return window.flexarm.mode").await, "worker");
    let before = page.canvas_prints().await;
    assert!(page.every_canvas_drawn().await, "a chart is nearly blank: {before:?}");
    let figures = page.text("#figures").await;
    let ks = format!("#{}", flexarm::plot::views::control_id("ks"));
    page.keys(&ks, key::END).await;
    page.wait_state("ready").await;
    let after = page.canvas_prints().await;
    assert!(before.iter().zip(&after).filter(|(a, b)| a != b).count() >= 3, "the charts stayed: {after:?}");
    assert_ne!(page.text("#figures").await, figures, "the figures stayed");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
