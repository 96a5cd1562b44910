//! What `cargo xtask dist` makes of `docs/model.md`: `dist/docs/model.html`, a rendered
//! copy for the page's About panel (pulldown-cmark, at build time), and its stylesheet
//! `dist/www/model.css` (in `www/`, which the flexarm server and `_headers` already
//! cover). The page runs no script: each formula stays as its TeX source, inline in
//! `<code class="math">` and displayed in `<div class="math">`, so markdown's emphasis
//! never touches it (pulldown-cmark's math extension reads `$...$` and `$$...$$` as
//! GitHub does). Every heading gets an id from its text, `## 10.4 Validity checks`
//! giving `10-4-validity-checks`, so that `model.html#10-4-validity-checks` links to it.

use std::collections::HashSet;
use std::path::Path;

use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd};

/// The page's Content-Security-Policy, in its meta tag (the flexarm server and
/// `dist/_headers` read each HTML file's policy from there): no script at all, styles
/// and images only from the site itself.
pub const CSP: &str = "default-src 'none'; style-src 'self'; img-src 'self'; base-uri 'none'; form-action 'none'";

/// The numbered sections every rendering must hold as headings, because code, tests
/// and the page cite them as `docs/model.md §N` (`§N.M`).
pub const SECTIONS: [&str; 19] = [
    "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "10.1", "10.2", "10.3", "10.4", "10.5", "10.6", "10.7", "11",
    "12",
];

const DESCRIPTION: &str = "What flexarm computes: the rigid-flexible two-link arm on a rotating surface after \
Ata and Johar, every equation with its symbols and units, every choice and fix made to the paper, the defaults \
and limits, and how each part is checked.";

/// Renders `docs/model.md` of the repository `root` into `dist/docs/model.html`, checks
/// it (see [`check`]), and copies `www/model.css` beside the page's other files.
pub fn write(root: &Path, dist: &Path) -> Result<(), String> {
    let source_path = root.join("docs/model.md");
    let markdown = std::fs::read_to_string(&source_path).map_err(|e| format!("{}: {e}", source_path.display()))?;
    let html = render(&markdown);
    check(&markdown, &html).map_err(|e| format!("docs/model.md renders wrongly: {e}"))?;
    let page = dist.join("docs/model.html");
    std::fs::create_dir_all(dist.join("docs")).map_err(|e| e.to_string())?;
    std::fs::write(&page, &html).map_err(|e| format!("{}: {e}", page.display()))?;
    let css = dist.join("www/model.css");
    std::fs::create_dir_all(dist.join("www")).map_err(|e| e.to_string())?;
    std::fs::copy(root.join("www/model.css"), &css).map_err(|e| format!("www/model.css: {e}"))?;
    println!("docs: {} ({:.0} KB)", page.display(), html.len() as f64 / 1024.0);
    Ok(())
}

/// A heading of the document: its level, id and text.
#[derive(Debug, Clone, PartialEq)]
pub struct Heading {
    /// 1 for `#`, 2 for `##`, ...
    pub level: usize,
    /// The id given to it.
    pub id: String,
    /// Its text, without markup.
    pub text: String,
}

/// The markdown options: tables and math, as a code host renders them.
fn options() -> Options {
    Options::ENABLE_TABLES | Options::ENABLE_MATH
}

/// The heading id of a text: ASCII letters and digits kept (lowercased), every run of
/// spaces, dots, hyphens and underscores one hyphen, everything else dropped.
pub fn slug(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut gap = false;
    for ch in text.chars() {
        if ch.is_ascii_alphanumeric() {
            if gap && !out.is_empty() {
                out.push('-');
            }
            gap = false;
            out.push(ch.to_ascii_lowercase());
        } else if ch.is_whitespace() || matches!(ch, '.' | '-' | '_') {
            gap = true;
        }
    }
    out
}

/// `&`, `<`, `>` and `"` as entities.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(ch),
        }
    }
    out
}

/// The TeX of an inline formula as HTML.
fn inline_math(tex: &str) -> String {
    format!("<code class=\"math\">{}</code>", escape(tex))
}

/// The TeX of a displayed formula as HTML (its lines kept).
fn display_math(tex: &str) -> String {
    format!("<div class=\"math\">{}</div>\n", escape(tex.trim_matches('\n')))
}

/// The body's events: math as HTML, raw HTML of the source as text (the page never
/// carries markup the renderer did not write), a paragraph holding only a displayed
/// formula replaced by the formula's block, and every heading given its id.
fn body_events(markdown: &str) -> (Vec<Event<'_>>, Vec<Heading>) {
    let events: Vec<Event> = Parser::new_ext(markdown, options()).collect();
    let mut out: Vec<Event> = Vec::with_capacity(events.len());
    let mut headings = Vec::new();
    let mut used = HashSet::new();
    let mut i = 0;
    while i < events.len() {
        match &events[i] {
            Event::Start(Tag::Paragraph) => {
                // A paragraph of one displayed formula (and line breaks) is a block of its own.
                let end = events[i..].iter().position(|e| matches!(e, Event::End(TagEnd::Paragraph))).map(|p| i + p);
                let inner = end.map(|end| &events[i + 1..end]);
                let only_math = inner.is_some_and(|inner| {
                    inner.iter().any(|e| matches!(e, Event::DisplayMath(_)))
                        && inner.iter().all(|e| {
                            matches!(e, Event::DisplayMath(_) | Event::SoftBreak)
                                || matches!(e, Event::Text(t) if t.trim().is_empty())
                        })
                });
                if let (true, Some(end), Some(inner)) = (only_math, end, inner) {
                    for e in inner {
                        if let Event::DisplayMath(tex) = e {
                            out.push(Event::Html(display_math(tex).into()));
                        }
                    }
                    i = end + 1;
                    continue;
                }
                out.push(events[i].clone());
            }
            Event::Start(Tag::Heading { level, classes, attrs, .. }) => {
                let end = events[i..]
                    .iter()
                    .position(|e| matches!(e, Event::End(TagEnd::Heading(_))))
                    .map_or(events.len(), |p| i + p);
                let text: String = events[i + 1..end]
                    .iter()
                    .filter_map(|e| match e {
                        Event::Text(t) | Event::Code(t) | Event::InlineMath(t) => Some(t.as_ref()),
                        _ => None,
                    })
                    .collect();
                let base = slug(&text);
                let base = if base.is_empty() { "section".to_string() } else { base };
                let mut id = base.clone();
                let mut k = 2;
                while !used.insert(id.clone()) {
                    id = format!("{base}-{k}");
                    k += 1;
                }
                headings.push(Heading { level: level_number(*level), id: id.clone(), text });
                out.push(Event::Start(Tag::Heading {
                    level: *level,
                    id: Some(CowStr::from(id)),
                    classes: classes.clone(),
                    attrs: attrs.clone(),
                }));
            }
            Event::InlineMath(tex) => out.push(Event::InlineHtml(inline_math(tex).into())),
            // A displayed formula inside other text: a block-looking span (a div may not sit in a p).
            Event::DisplayMath(tex) => out.push(Event::InlineHtml(
                format!("<span class=\"math display\">{}</span>", escape(tex.trim_matches('\n'))).into(),
            )),
            Event::Html(raw) | Event::InlineHtml(raw) => out.push(Event::Text(raw.clone())),
            other => out.push(other.clone()),
        }
        i += 1;
    }
    (out, headings)
}

fn level_number(level: HeadingLevel) -> usize {
    match level {
        HeadingLevel::H1 => 1,
        HeadingLevel::H2 => 2,
        HeadingLevel::H3 => 3,
        HeadingLevel::H4 => 4,
        HeadingLevel::H5 => 5,
        HeadingLevel::H6 => 6,
    }
}

/// The whole page of a markdown document: head (policy, title, description,
/// stylesheet), a link back to the simulator, the contents, and the body.
pub fn render(markdown: &str) -> String {
    let (events, headings) = body_events(markdown);
    let mut body = String::with_capacity(markdown.len() * 2);
    pulldown_cmark::html::push_html(&mut body, events.into_iter());
    let title = headings.iter().find(|h| h.level == 1).map_or("The model", |h| h.text.as_str());
    let mut contents = String::from("<nav class=\"contents\" aria-label=\"Contents\">\n<h2>Contents</h2>\n<ul>\n");
    for h in headings.iter().filter(|h| h.level == 2 || h.level == 3) {
        let class = if h.level == 3 { " class=\"sub\"" } else { "" };
        contents.push_str(&format!("<li{class}><a href=\"#{}\">{}</a></li>\n", h.id, escape(&h.text)));
    }
    contents.push_str("</ul>\n</nav>\n");
    // The note and the contents follow the title.
    let note = "<p class=\"note\">The formulas are shown as their TeX source, as this page runs no script; \
<code>docs/model.md</code> in the repository is the same text, which the code host renders with its formulas.</p>\n";
    let at = body.find("</h1>\n").map_or(0, |i| i + 6);
    body.insert_str(at, &format!("{note}{contents}"));
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
<meta http-equiv=\"Content-Security-Policy\" content=\"{CSP}\">\n\
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
<meta name=\"description\" content=\"{}\">\n\
<title>{} · flexarm</title>\n\
<link rel=\"stylesheet\" href=\"../www/model.css\">\n\
</head>\n<body>\n\
<header class=\"back\"><a href=\"../index.html\">← Back to the flexarm simulator</a></header>\n\
<main>\n{body}</main>\n\
<footer class=\"back\"><a href=\"../index.html\">← Back to the flexarm simulator</a></footer>\n\
</body>\n</html>\n",
        escape(DESCRIPTION),
        escape(title),
    )
}

/// Checks a rendering of `markdown`: the policy, language, title, description and the
/// link back; every section of [`SECTIONS`] as a heading with its id; no script; and
/// every formula of the source, escaped, inside a math element.
pub fn check(markdown: &str, html: &str) -> Result<(), String> {
    let head = [
        format!("<meta http-equiv=\"Content-Security-Policy\" content=\"{CSP}\">"),
        "<html lang=\"en\">".to_string(),
        "<meta name=\"description\" content=\"".to_string(),
        "<title>".to_string(),
        "<a href=\"../index.html\">".to_string(),
        "<link rel=\"stylesheet\" href=\"../www/model.css\">".to_string(),
    ];
    for part in &head {
        if !html.contains(part.as_str()) {
            return Err(format!("the page lacks {part}"));
        }
    }
    if html.to_ascii_lowercase().contains("<script") {
        return Err("the page holds a script".to_string());
    }
    let (_, headings) = body_events(markdown);
    for number in SECTIONS {
        let level = if number.contains('.') { 3 } else { 2 };
        let prefix = if level == 2 { format!("{number}. ") } else { format!("{number} ") };
        let heading = headings
            .iter()
            .find(|h| h.level == level && h.text.starts_with(&prefix))
            .ok_or_else(|| format!("no heading `{} {prefix}...`", "#".repeat(level)))?;
        let id = format!("{}-", number.replace('.', "-"));
        if !heading.id.starts_with(&id) {
            return Err(format!("the heading `{}` has the id `{}`", heading.text, heading.id));
        }
        let tag = format!("<h{level} id=\"{}\">", heading.id);
        if !html.contains(&tag) {
            return Err(format!("the page lacks {tag}"));
        }
    }
    let mut formulas = 0;
    for event in Parser::new_ext(markdown, options()) {
        let (tex, shown) = match &event {
            Event::InlineMath(tex) => (tex, inline_math(tex)),
            Event::DisplayMath(tex) => (tex, display_math(tex)),
            _ => continue,
        };
        let in_span = format!("<span class=\"math display\">{}</span>", escape(tex.trim_matches('\n')));
        if !html.contains(&shown) && !html.contains(&in_span) {
            return Err(format!("the formula `{tex}` is not in a math element"));
        }
        formulas += 1;
    }
    let elements = html.matches("class=\"math").count();
    if elements != formulas {
        return Err(format!("{formulas} formulas in the source, {elements} math elements in the page"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The body of a rendering, between `<main>` and `</main>`, without the contents.
    fn body(markdown: &str) -> String {
        let html = render(markdown);
        let start = html.find("</nav>\n").map_or_else(|| html.find("<main>\n").unwrap() + 7, |i| i + 7);
        let end = html.find("</main>").unwrap();
        html[start..end].to_string()
    }

    #[test]
    fn the_model_renders_with_every_numbered_section_no_script_and_every_formula() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let markdown = std::fs::read_to_string(root.join("docs/model.md")).unwrap();
        let html = render(&markdown);
        check(&markdown, &html).unwrap();
        // The anchors the page's About panel and the citations use.
        for id in ["1-system", "2-defaults-and-limits", "10-4-validity-checks", "12-how-we-know-it-is-right"] {
            assert!(html.contains(&format!("id=\"{id}\"")), "no anchor #{id}");
            assert!(html.contains(&format!("href=\"#{id}\"")), "the contents do not link #{id}");
        }
        assert!(html.matches("<code class=\"math\">").count() > 300);
        assert!(html.matches("<div class=\"math\">").count() > 30);
        assert!(!html.contains("<p><div"), "a block inside a paragraph");
        assert!(!html.contains("span class=\"math display\""), "a displayed formula inside a paragraph");
        assert!(root.join("www/model.css").is_file());
    }

    #[test]
    fn math_is_kept_verbatim_and_never_emphasis() {
        let html = body("Let $x_1 * y_2 = a_b$ and $\\lvert F\\rvert < 1$ hold; *emph*.\n");
        assert!(html.contains("<code class=\"math\">x_1 * y_2 = a_b</code>"), "{html}");
        assert!(html.contains("<code class=\"math\">\\lvert F\\rvert &lt; 1</code>"), "{html}");
        assert_eq!(html.matches("<em>").count(), 1, "{html}");
    }

    #[test]
    fn a_displayed_formula_is_a_block_with_its_lines() {
        let html = body("Before.\n\n$$\na < b \\\\\nc_1 = d_2\n$$\n\nAfter.\n");
        assert!(html.contains("<div class=\"math\">a &lt; b \\\\\nc_1 = d_2</div>"), "{html}");
        assert!(!html.contains("<p><div") && !html.contains("<p>$$"), "{html}");
        // In a list item too.
        let html = body("- item:\n\n  $$\n  x^2\n  $$\n\n  more\n");
        assert!(html.contains("<li>") && html.contains("<div class=\"math\">x^2</div>"), "{html}");
    }

    #[test]
    fn code_keeps_its_dollars_and_raw_html_is_text() {
        let html = body("Run `echo $HOME $PATH` and <script>alert(1)</script> <b>bold</b>.\n\n<div onload=x>\n");
        assert!(html.contains("<code>echo $HOME $PATH</code>"), "{html}");
        assert!(!html.contains("class=\"math\""), "{html}");
        assert!(!html.to_ascii_lowercase().contains("<script") && !html.contains("<b>") && !html.contains("<div"));
        assert!(html.contains("&lt;script&gt;"), "{html}");
    }

    #[test]
    fn headings_get_ids_from_their_numbers_and_words() {
        assert_eq!(slug("10.4 Validity checks"), "10-4-validity-checks");
        assert_eq!(slug("2. Defaults and limits"), "2-defaults-and-limits");
        assert_eq!(
            slug("11. Replay: do the torques do what they claim?"),
            "11-replay-do-the-torques-do-what-they-claim"
        );
        assert_eq!(slug("The contact point's tie rule"), "the-contact-points-tie-rule");
        let html = body("## 3. Surface\n\n### Limits\n\n### Limits\n");
        assert!(html.contains("<h2 id=\"3-surface\">3. Surface</h2>"), "{html}");
        assert!(html.contains("<h3 id=\"limits\">") && html.contains("<h3 id=\"limits-2\">"), "{html}");
    }

    #[test]
    fn the_check_refuses_a_missing_section_a_script_and_a_lost_formula() {
        let markdown =
            std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join("docs/model.md"))
                .unwrap();
        let html = render(&markdown);
        let without = markdown.replace("### 10.5 ", "### Ten point five ");
        assert!(check(&without, &render(&without)).unwrap_err().contains("10.5"));
        let scripted = html.replace("</main>", "<script src=x></script></main>");
        assert!(check(&markdown, &scripted).is_err());
        let lost = html.replacen("<code class=\"math\">", "<code>", 1);
        assert!(check(&markdown, &lost).is_err());
    }
}
