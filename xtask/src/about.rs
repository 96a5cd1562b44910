//! The page's About panel, from `docs/about.md`: its text with `$TeX$` formulas
//! rendered (markdown.rs, every formula MathML) into `index.html` between two marker
//! comments, so that the page shows equations and runs no script for them. The
//! repository's `index.html` is the page the tests serve and `dist/` copies, so the
//! rendered block lives in it (rust-analyzer's sourcegen pattern): `cargo xtask about`
//! rewrites it, `cargo xtask dist` refuses a stale one, and a test rewrites it and fails
//! until it is committed.

use std::path::Path;

use crate::markdown::{self, Ids};

/// The About panel's source, relative to the repository root.
pub const SOURCE: &str = "docs/about.md";

/// The comment before the generated block in `index.html`.
pub const BEGIN: &str = "<!-- From docs/about.md by `cargo xtask about`: edit that file, not this block. -->";

/// The comment after the generated block.
pub const END: &str = "<!-- End of the block from docs/about.md. -->";

/// The About block's HTML: `docs/about.md` rendered, headings with only the ids it
/// gives, checked (see [`check_block`]).
pub fn render(markdown: &str) -> Result<String, String> {
    let body = markdown::render(markdown, Ids::Given).map_err(|e| format!("{SOURCE}: {e}"))?;
    check_block(markdown, &body.html).map_err(|e| format!("{SOURCE} renders wrongly: {e}"))?;
    Ok(body.html)
}

/// Checks the About block: no script, every formula a `<math>` element with its TeX as
/// the annotation and no TeX in the visible text, and no heading above `##` (the panel's
/// headings are `<h2>`, under the page's `<h1>`).
pub fn check_block(markdown: &str, html: &str) -> Result<(), String> {
    if html.to_ascii_lowercase().contains("<script") {
        return Err("the block holds a script".to_string());
    }
    if markdown::headings(markdown, Ids::Given).iter().any(|h| h.level < 2) {
        return Err("a `#` heading: the panel's headings start at `##`".to_string());
    }
    markdown::check_math(&markdown::formulas(markdown, Ids::Given), html)
}

/// `index` with the text between [`BEGIN`] and [`END`] replaced by `block` (the
/// markers keep their lines and indentation).
pub fn splice(index: &str, block: &str) -> Result<String, String> {
    let begin = index.find(BEGIN).ok_or("index.html lacks the About block's first marker")?;
    let inner = begin + BEGIN.len();
    let end = inner + index[inner..].find(END).ok_or("index.html lacks the About block's last marker")?;
    if index[end + END.len()..].contains(BEGIN) || index[end + END.len()..].contains(END) {
        return Err("index.html has its About markers twice".to_string());
    }
    let indent: String = index[..end].rsplit('\n').next().unwrap_or("").chars().take_while(|c| *c == ' ').collect();
    Ok(format!("{}\n{}{indent}{}", &index[..inner], block, &index[end..]))
}

/// The block `index.html` holds now (between the markers).
#[cfg(test)]
pub fn current_block(index: &str) -> Option<&str> {
    let inner = index.find(BEGIN)? + BEGIN.len();
    let end = inner + index[inner..].find(END)?;
    Some(&index[inner..end])
}

/// `index.html` of `root` as it should be: its About block rendered afresh from
/// [`SOURCE`]; with the file as it is.
fn fresh(root: &Path) -> Result<(String, String), String> {
    let read = |rel: &str| std::fs::read_to_string(root.join(rel)).map_err(|e| format!("{rel}: {e}"));
    let index = read("index.html")?;
    let wanted = splice(&index, &render(&read(SOURCE)?)?)?;
    Ok((index, wanted))
}

/// Rewrites `index.html`'s About block from [`SOURCE`]; true when it changed.
pub fn update(root: &Path) -> Result<bool, String> {
    let (index, wanted) = fresh(root)?;
    if index == wanted {
        return Ok(false);
    }
    let path = root.join("index.html");
    std::fs::write(&path, wanted).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(true)
}

/// Fails when `index.html`'s About block differs from a fresh rendering of [`SOURCE`].
pub fn check_fresh(root: &Path) -> Result<(), String> {
    let (index, wanted) = fresh(root)?;
    if index == wanted {
        Ok(())
    } else {
        Err(format!(
            "index.html's About block is not the rendering of {SOURCE}: run `cargo xtask about` and commit index.html"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_html_holds_the_rendering_of_docs_about_md() {
        let root = crate::root();
        if update(&root).unwrap() {
            panic!(
                "index.html's About block was not the rendering of {SOURCE}; it is rewritten now: commit index.html"
            );
        }
    }

    #[test]
    fn the_about_block_shows_math_keeps_its_content_and_links_to_model_sections() {
        let root = crate::root();
        let index = std::fs::read_to_string(root.join("index.html")).unwrap();
        let block = current_block(&index).unwrap();
        // Inside the panel, before the defaults table that the page fills from Rust.
        let about = index.find("<details id=\"about\">").unwrap();
        let table = index.find("<table id=\"about-defaults\">").unwrap();
        let at = index.find(BEGIN).unwrap();
        assert!(about < at && at < table, "the block is not in the About panel before the defaults table");
        assert!(block.matches("<math display=\"inline\">").count() > 30, "{block}");
        let text = crate::math::visible_text(block);
        for tex in ["\\frac", "\\ddot", "^{", "\\theta", "\\rho"] {
            assert!(!text.contains(tex), "`{tex}` is in the About panel's visible text");
        }
        for part in ["The equations in short", "Choice:", "Fix:", "Duhamel", "sign slip", "one pass", "Replay"] {
            assert!(text.to_lowercase().contains(&part.to_lowercase()), "{part} missing");
        }
        assert!(block.contains("<h2 id=\"about-replay\">"), "{block}");
        // Every link into docs/model.html names a heading the model's page has.
        let model = std::fs::read_to_string(root.join("docs/model.md")).unwrap();
        let ids: Vec<String> = markdown::headings(&model, Ids::FromText).into_iter().map(|h| h.id).collect();
        let mut links = 0;
        for piece in block.split("href=\"docs/model.html").skip(1) {
            links += 1;
            let target = &piece[..piece.find('"').unwrap()];
            if let Some(id) = target.strip_prefix('#') {
                assert!(ids.iter().any(|i| i == id), "the About panel links #{id}, which docs/model.md lacks");
            } else {
                assert!(target.is_empty(), "{target}");
            }
        }
        assert!(links >= 3, "{links} links to docs/model.html");
        // Every class temml's styles became has its rule in the page's stylesheet.
        let css = std::fs::read_to_string(root.join("www/style.css")).unwrap();
        for class in crate::math::STYLE_CLASSES.iter().filter_map(|(_, c)| *c).filter(|c| block.contains(c)) {
            let rule = crate::math::style_rule(class).unwrap();
            assert!(css.contains(&rule), "www/style.css lacks `{rule}`");
        }
    }

    #[test]
    fn splicing_replaces_only_the_block_and_needs_both_markers() {
        let page = format!("<p>a</p>\n    {BEGIN}\nold\n    {END}\n<p>b</p>\n");
        let new = splice(&page, "<p>new</p>\n").unwrap();
        assert_eq!(new, format!("<p>a</p>\n    {BEGIN}\n<p>new</p>\n    {END}\n<p>b</p>\n"));
        assert_eq!(splice(&new, "<p>new</p>\n").unwrap(), new);
        assert!(splice("<p>a</p>", "x").is_err());
        assert!(splice(&format!("{BEGIN} x"), "x").is_err());
        assert!(splice(&format!("{page}{page}"), "x").is_err());
    }

    #[test]
    fn a_top_level_heading_or_a_bad_formula_is_refused() {
        assert!(render("# Title\n\ntext\n").unwrap_err().contains("`#` heading"));
        assert!(render("## T\n\n$\\nocommand$\n").unwrap_err().contains("does not convert"));
    }
}
