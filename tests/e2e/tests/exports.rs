//! Exports and the offline file, in headless Chromium.
//! - The JSON download is the native core's `Results` for the exported params, byte for
//!   byte (the same code in wasm, the same libm), and so is the CSV; each chart
//!   downloads as a PNG and as an SVG with its caption (real clicks, real downloads).
//! - The sweep's CSV download equals the core's `sweep_csv` and `flexarm sweep` with the same
//!   arguments, linear and log-spaced (refused values are gaps, each listed on the page).
//! - `dist/` works under a sub-path (`/flexarm/`): every request stays under it, the
//!   worker runs, every chart is drawn.
//! - The offline file opens from disk: one inline script and style under a CSP with no
//!   `unsafe-inline`, its worker from a blob URL, every chart drawn, and a control redraws.

use flexarm::model::sweep::{sweep, sweep_csv, SweepRequest};
use flexarm::model::Params;
use flexarm_e2e::{dist_dir, key, offline_url, repo_root, Page};
use serde_json::Value;

#[tokio::test(flavor = "multi_thread")]
async fn the_download_buttons_give_the_command_lines_numbers_and_each_plot_as_png_and_svg() {
    let page = Page::open(1280, 1000).await;
    page.goto(&format!("{}#ks=25&surface.profile=parabolic&planning=task&modes=5", page.url)).await;
    // Each button downloads its file (real clicks; the files land in the browser's
    // download folder).
    let json = page.download_text("#export-json", "flexarm.json").await;
    let exported: Value = serde_json::from_str(&json).unwrap();
    let params = Params::from_value(exported["params"].clone()).unwrap();
    assert_eq!((params.ks, params.modes), (25.0, 5));
    let native = flexarm::simulate(&params).unwrap();
    // The page's solver is the same code compiled to wasm, with the same libm: the same bits.
    assert_eq!(json, serde_json::to_string(&native).unwrap());
    let csv = page.download_text("#export-csv", "flexarm.csv").await;
    assert_eq!(csv, native.to_csv());
    assert!(csv.contains("# peak_penetration = "));
    let plots = ["torque", "force", "beam", "scene"];
    let names: Vec<String> = plots.iter().map(|p| format!("flexarm-paper-{p}.png")).collect();
    let pngs = page.download("#export-png", &names.iter().map(String::as_str).collect::<Vec<_>>()).await;
    for (plot, png) in plots.iter().zip(&pngs) {
        assert_eq!(&png[1..4], b"PNG", "{plot}");
        assert!(png.len() > 5000, "{plot}: {} bytes", png.len());
    }
    let names: Vec<String> = plots.iter().map(|p| format!("flexarm-paper-{p}.svg")).collect();
    let svgs = page.download("#export-svg", &names.iter().map(String::as_str).collect::<Vec<_>>()).await;
    for (plot, svg) in plots.iter().zip(&svgs) {
        let svg = std::str::from_utf8(svg).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("Link:"), "{plot}: an SVG with its caption");
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn the_sweep_csv_equals_the_cores() {
    let page = Page::open(1280, 1000).await;
    for (hash, req) in [
        (
            "view=sweep&sweep=ks&from=5&to=50&n=7",
            SweepRequest { key: "ks".into(), from: 5.0, to: 50.0, n: 7, log: false },
        ),
        // Log spacing, with values out of the arm's reach: refused rows are gaps with their reasons.
        (
            "view=sweep&sweep=path.u_end&from=0.1&to=3&n=6&log=1",
            SweepRequest { key: "path.u_end".into(), from: 0.1, to: 3.0, n: 6, log: true },
        ),
    ] {
        assert_eq!(page.open_hash(hash).await, "ready", "{hash}");
        let csv = page.download_text("#export-sweep", "flexarm-sweep.csv").await;
        let native = sweep_csv(&sweep(&Params::default(), &req).unwrap());
        assert_eq!(csv, native, "{hash}");
        // And the command line with the same arguments, byte for byte.
        let (from, to, n) = (req.from.to_string(), req.to.to_string(), req.n.to_string());
        let mut args = vec!["run", "-q", "--bin", "flexarm", "--", "sweep", "--param", &req.key, "--from", &from];
        args.extend(["--to", &to, "--n", &n, "--format", "csv"]);
        if req.log {
            args.push("--log");
        }
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
        let out = std::process::Command::new(cargo).args(&args).current_dir(repo_root()).output().unwrap();
        assert!(out.status.success(), "flexarm sweep: {}", String::from_utf8_lossy(&out.stderr));
        assert_eq!(csv, String::from_utf8(out.stdout).unwrap(), "{hash}: the page and `flexarm sweep`");
        let refused = native.lines().skip(1).filter(|l| l.split(',').nth(1).is_some_and(|e| !e.is_empty())).count();
        let listed = page.js("return document.querySelectorAll('#sweep-refused li').length").await;
        assert_eq!(listed.as_u64().unwrap() as usize, refused, "{hash}: every refused value is listed");
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn the_dist_site_works_under_a_sub_path() {
    let page = Page::open_serving(&dist_dir(), "/flexarm/", 1280, 1000).await;
    assert!(page.url.ends_with("/flexarm/"));
    page.goto(&page.url.clone()).await;
    let resources = page.js("return window.flexarm.resources().then(r => r.map(e => new URL(e).pathname))").await;
    let paths: Vec<&str> = resources.as_array().unwrap().iter().map(|r| r.as_str().unwrap()).collect();
    assert!(paths.contains(&"/flexarm/www/pkg/flexarm_bg.wasm"), "{paths:?}");
    assert!(paths.iter().all(|p| p.starts_with("/flexarm/")), "{paths:?}");
    assert!(page.every_canvas_drawn().await, "{:?}", page.canvas_ink().await);
    assert_eq!(page.js("return window.flexarm.mode").await, "worker");
    assert_eq!(page.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn the_offline_file_draws_its_plots_from_disk() {
    let url = offline_url();
    let html = std::fs::read_to_string(url.trim_start_matches("file://")).unwrap();
    assert!(!html.contains("type=\"module\"") && !html.contains(" src=\"") && !html.contains("href=\"www/"));
    assert!(html.contains("'wasm-unsafe-eval'") && !html.contains("unsafe-inline"));
    let page = Page::open(1280, 1000).await;
    page.goto(&url).await;
    assert!(page.every_canvas_drawn().await, "{:?}", page.canvas_ink().await);
    assert_eq!(page.js("return window.flexarm.mode").await, "worker", "the offline file runs its worker from a blob");
    let before = page.canvas_prints().await;
    page.keys("#ctl-ks", key::END).await;
    page.wait_state("ready").await;
    assert_ne!(page.canvas_prints().await, before, "a control redraws the plots");
    assert!(page.text("#figures").await.contains("Peak normal force"));
    assert_eq!(page.errors().await, Vec::<String>::new());
}
