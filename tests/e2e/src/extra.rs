//! What some page tests need beyond the shared queries: Chrome DevTools Protocol
//! commands (Chromium only), the viewport changed within a test, the charts' words,
//! and the page served with the page tests' wasm (the only one that can panic on
//! purpose).

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::session::Cdp;
use crate::{repo_root, Page};

/// The page tests' wasm (`cargo xtask web-testing`), with `panicForTesting`.
fn testing_pkg() -> PathBuf {
    repo_root().join("target/testing-pkg")
}

/// Copies the files of folder `from` into `to`, recursively, leaving out `skip`.
fn copy_tree(from: &Path, to: &Path, skip: &Path) {
    std::fs::create_dir_all(to).expect("a folder of the testing site");
    for entry in std::fs::read_dir(from).expect("a folder to copy").flatten() {
        let path = entry.path();
        if path == skip {
            continue;
        }
        let target = to.join(entry.file_name());
        if path.is_dir() {
            copy_tree(&path, &target, skip);
        } else {
            std::fs::copy(&path, &target).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        }
    }
}

impl Page {
    /// Runs a Chrome DevTools Protocol command (Chromium only) and returns its result.
    pub async fn cdp(&self, cmd: &'static str, params: Value) -> Value {
        self.client.issue_cmd(Cdp::new(cmd, params)).await.unwrap_or_else(|e| panic!("{cmd}: {e}"))
    }

    /// Makes the viewport `width` x `height` CSS pixels (in Chromium, below its
    /// narrowest window too); the next test starts at the size it asks for.
    pub async fn resize(&self, width: u32, height: u32) {
        crate::session::set_viewport(&self.client, self.engine, width, height)
            .await
            .unwrap_or_else(|e| panic!("resize to {width} x {height}: {e}"));
    }

    /// Makes the viewport `width` x `height` and waits until the page has drawn its
    /// charts at their new sizes (each shown chart's drawing as wide and high, in device
    /// pixels, as its canvas's box) and settled.
    pub async fn resize_and_draw(&self, width: u32, height: u32) {
        self.resize(width, height).await;
        self.until(
            120,
            "const r = window.flexarm.result(); const s = document.body.dataset.state;
             if (!r || !r.layouts || !['ready', 'error', 'stopped'].includes(s)) return false;
             const ratio = window.devicePixelRatio || 1;
             const shown = [...document.querySelectorAll('#plots canvas')].filter(c => c.getClientRects().length > 0);
             return shown.length === r.layouts.length && shown.every((c, i) => {
               const b = c.getBoundingClientRect();
               return r.layouts[i].width === Math.max(200, Math.round(b.width * ratio)) && r.layouts[i].height === Math.max(150, Math.round(b.height * ratio));
             });",
        )
        .await;
    }

    /// Waits until the page is ready and its charts hold the words of the state shown.
    pub async fn described(&self) {
        self.wait_state("ready").await;
        self.until(20, "return window.flexarm.words.described === JSON.stringify(window.flexarm.state())").await;
    }

    /// As `load`, with the page tests' wasm in place of `www/pkg/`: the repository's
    /// page copied into a folder under `target/e2e/`, served from there.
    pub async fn load_testing(width: u32, height: u32) -> Page {
        let pkg = testing_pkg();
        assert!(
            pkg.join("flexarm_bg.wasm").exists(),
            "{} is not built: run `cargo xtask web-testing` (cargo xtask test does)",
            pkg.display()
        );
        let root = repo_root();
        // One folder per test binary (two binaries may run at once), rewritten each time.
        let binary = std::env::current_exe().ok().and_then(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()));
        let site = root.join(format!("target/e2e/testing-site-{}", binary.unwrap_or_default()));
        let _ = std::fs::remove_dir_all(&site);
        std::fs::create_dir_all(&site).expect("the testing site's folder");
        std::fs::copy(root.join("index.html"), site.join("index.html")).expect("index.html");
        copy_tree(&root.join("www"), &site.join("www"), &root.join("www/pkg"));
        copy_tree(&pkg, &site.join("www/pkg"), Path::new(""));
        let page = Page::open_serving(&site, "/", width, height).await;
        page.goto(&page.url.clone()).await;
        page
    }
}
