//! Markdown to HTML for the docs pages (docs.rs) and the About panel (about.rs):
//! pulldown-cmark with tables and math (it reads `$...$` and `$$...$$` as GitHub does,
//! so markdown's emphasis never touches a formula), every formula MathML (math.rs), the
//! source's raw HTML as text (a page never carries markup the renderer did not write),
//! and a paragraph holding only displayed formulas replaced by the formulas' blocks.

use std::collections::HashSet;

use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd};

use crate::html::escape;
use crate::math::{self, Formula};

/// How headings get their ids.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Ids {
    /// Every heading an id from its text ([`slug`]), `-2`, `-3`... when one repeats.
    FromText,
    /// Only the ids the source gives (`## Title {#id}`), for a fragment set into a page
    /// that has ids of its own.
    Given,
}

/// A heading of the document: its level, id and text.
#[derive(Debug, Clone, PartialEq)]
pub struct Heading {
    /// 1 for `#`, 2 for `##`, ...
    pub level: usize,
    /// The id given to it (empty when it has none).
    pub id: String,
    /// Its text, without markup.
    pub text: String,
}

/// A document's body as HTML and its headings.
#[derive(Debug, Clone)]
pub struct Body {
    /// The HTML of the whole document.
    pub html: String,
    /// Every heading, in order.
    pub headings: Vec<Heading>,
}

/// The markdown options: tables and math, as a code host renders them, and heading
/// attributes where the source gives the ids.
fn options(ids: Ids) -> Options {
    let base = Options::ENABLE_TABLES | Options::ENABLE_MATH;
    match ids {
        Ids::FromText => base,
        Ids::Given => base | Options::ENABLE_HEADING_ATTRIBUTES,
    }
}

/// Every formula of a markdown text, in order.
pub fn formulas(markdown: &str, ids: Ids) -> Vec<Formula> {
    Parser::new_ext(markdown, options(ids))
        .filter_map(|e| match e {
            Event::InlineMath(tex) => Some(Formula { tex: tex.to_string(), display: false }),
            Event::DisplayMath(tex) => Some(Formula { tex: tex.to_string(), display: true }),
            _ => None,
        })
        .collect()
}

/// The images a markdown text shows, by their link (`![alt](diagram.svg)` gives
/// `diagram.svg`), in order; an error for a link that leaves the document's folder or
/// names another site (a page carries only its own files).
pub fn images(markdown: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    for event in Parser::new_ext(markdown, options(Ids::FromText)) {
        if let Event::Start(Tag::Image { dest_url, .. }) = event {
            let url = dest_url.to_string();
            if url.contains(':') || url.starts_with('/') || url.split('/').any(|part| part == "..") {
                return Err(format!("the image `{url}` is not a file beside the document"));
            }
            out.push(url);
        }
    }
    Ok(out)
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

/// Renders a markdown text: its formulas as MathML (an error names each that does not
/// convert), its headings with ids as `ids` says.
pub fn render(markdown: &str, ids: Ids) -> Result<Body, String> {
    let formulas = formulas(markdown, ids);
    let mathml = math::to_mathml(&formulas)?;
    let (events, headings) = transform(markdown, ids, Some(mathml))?;
    let mut html = String::with_capacity(markdown.len() * 4);
    pulldown_cmark::html::push_html(&mut html, events.into_iter());
    Ok(Body { html, headings })
}

/// The headings of a markdown text, with the ids [`render`] gives them.
pub fn headings(markdown: &str, ids: Ids) -> Vec<Heading> {
    transform(markdown, ids, None).map(|(_, headings)| headings).unwrap_or_default()
}

/// The events of the body: each formula the next of `mathml` (nothing without it), raw
/// HTML as text, paragraphs of displayed formulas unwrapped, headings given their ids.
fn transform(markdown: &str, ids: Ids, mathml: Option<Vec<String>>) -> Result<(Vec<Event<'_>>, Vec<Heading>), String> {
    let rendered = mathml.is_some();
    let mut mathml = mathml.unwrap_or_default().into_iter();
    let mut next_math = || match mathml.next() {
        Some(m) => Ok(m),
        None if !rendered => Ok(String::new()),
        None => Err("more formulas than rendered".to_string()),
    };
    let events: Vec<Event> = Parser::new_ext(markdown, options(ids)).collect();
    let mut out: Vec<Event> = Vec::with_capacity(events.len());
    let mut headings = Vec::new();
    let mut used = HashSet::new();
    let mut i = 0;
    while i < events.len() {
        match &events[i] {
            Event::Start(Tag::Paragraph) => {
                // A paragraph of displayed formulas (and line breaks) is blocks of its own.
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
                        if let Event::DisplayMath(_) = e {
                            out.push(Event::Html(format!("{}\n", next_math()?).into()));
                        }
                    }
                    i = end + 1;
                    continue;
                }
                out.push(events[i].clone());
            }
            Event::Start(Tag::Heading { level, id, classes, attrs }) => {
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
                let id = match ids {
                    Ids::Given => id.as_ref().map(|id| id.to_string()),
                    Ids::FromText => {
                        let base = slug(&text);
                        let base = if base.is_empty() { "section".to_string() } else { base };
                        let mut id = base.clone();
                        let mut k = 2;
                        while !used.insert(id.clone()) {
                            id = format!("{base}-{k}");
                            k += 1;
                        }
                        Some(id)
                    }
                };
                headings.push(Heading { level: level_number(*level), id: id.clone().unwrap_or_default(), text });
                out.push(Event::Start(Tag::Heading {
                    level: *level,
                    id: id.map(CowStr::from),
                    classes: classes.clone(),
                    attrs: attrs.clone(),
                }));
            }
            // A displayed formula inside other text stays in it: <math> is phrasing content.
            Event::InlineMath(_) | Event::DisplayMath(_) => out.push(Event::InlineHtml(next_math()?.into())),
            Event::Html(raw) | Event::InlineHtml(raw) => out.push(Event::Text(raw.clone())),
            other => out.push(other.clone()),
        }
        i += 1;
    }
    Ok((out, headings))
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

/// Checks that the HTML of a body shows every formula as MathML: as many `<math>`
/// elements as formulas, each with its `display` and, in order, the formula's TeX as
/// its annotation; no inline style (the pages' policies drop them); and no TeX command
/// in the visible text.
pub fn check_math(formulas: &[Formula], html: &str) -> Result<(), String> {
    let elements = html.matches("<math").count();
    if elements != formulas.len() {
        return Err(format!("{} formulas in the source, {elements} math elements in the page", formulas.len()));
    }
    let mut rest = html;
    for formula in formulas {
        let display = if formula.display { "block" } else { "inline" };
        let open = format!("<math display=\"{display}\"");
        let at = rest.find("<math").expect("counted above");
        if !rest[at..].starts_with(&open) {
            return Err(format!("the formula `{}` is not a <math display=\"{display}\"> element", formula.tex.trim()));
        }
        let annotation = format!("<annotation encoding=\"application/x-tex\">{}</annotation>", escape(&formula.tex));
        let close = rest[at..].find("</math>").map(|i| at + i + 7).ok_or("a math element that does not end")?;
        if !rest[at..close].contains(&annotation) {
            return Err(format!("the formula `{}` lacks its TeX annotation", formula.tex.trim()));
        }
        rest = &rest[close..];
    }
    if html.contains(" style=\"") {
        return Err("an inline style, which the page's policy drops".to_string());
    }
    if let Some(tex) = math::tex_in_visible_text(html) {
        return Err(format!("TeX in the visible text: `{tex}`"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn math_is_mathml_with_its_tex_and_never_emphasis() {
        let src = "Let $x_1 * y_2 = a_b$ and $\\lvert F\\rvert < 1$ hold; *emph*.\n";
        let body = render(src, Ids::FromText).unwrap();
        let html = &body.html;
        assert_eq!(html.matches("<math display=\"inline\">").count(), 2, "{html}");
        assert!(html.contains(">x_1 * y_2 = a_b</annotation>"), "{html}");
        assert!(html.contains(">\\lvert F\\rvert &lt; 1</annotation>"), "{html}");
        assert_eq!(html.matches("<em>").count(), 1, "{html}");
        check_math(&formulas(src, Ids::FromText), html).unwrap();
    }

    #[test]
    fn a_displayed_formula_is_a_block_outside_any_paragraph() {
        let src = "Before.\n\n$$\na < b \\\\\nc_1 = d_2\n$$\n\nAfter.\n";
        let body = render(src, Ids::FromText).unwrap();
        let html = &body.html;
        assert!(html.contains("<p>Before.</p>\n<math display=\"block\""), "{html}");
        assert!(html.contains(">\na &lt; b \\\\\nc_1 = d_2\n</annotation>"), "{html}");
        assert!(!html.contains("<p><math") && !html.contains("<p>$$"), "{html}");
        check_math(&formulas(src, Ids::FromText), html).unwrap();
        // In a list item too.
        let html = render("- item:\n\n  $$\n  x^2\n  $$\n\n  more\n", Ids::FromText).unwrap().html;
        assert!(html.contains("<li>") && html.contains("<math display=\"block\""), "{html}");
        // Inside a sentence: a block-displayed <math>, which may sit in a paragraph.
        let html = render("See $$x^2$$ here.\n", Ids::FromText).unwrap().html;
        assert!(html.contains("<p>See <math display=\"block\""), "{html}");
    }

    #[test]
    fn code_keeps_its_dollars_and_raw_html_is_text() {
        let html = render(
            "Run `echo $HOME $PATH` and <script>alert(1)</script> <b>bold</b>.\n\n<div onload=x>\n",
            Ids::FromText,
        )
        .unwrap()
        .html;
        assert!(html.contains("<code>echo $HOME $PATH</code>"), "{html}");
        assert!(!html.contains("<math"), "{html}");
        assert!(!html.to_ascii_lowercase().contains("<script") && !html.contains("<b>") && !html.contains("<div"));
        assert!(html.contains("&lt;script&gt;"), "{html}");
    }

    #[test]
    fn images_are_files_beside_the_document() {
        assert_eq!(images("![a](diagram.svg) and ![b](img/x.png)\n").unwrap(), ["diagram.svg", "img/x.png"]);
        for bad in ["![a](https://x.org/a.svg)", "![a](/a.svg)", "![a](../a.svg)"] {
            assert!(images(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn headings_get_ids_from_their_numbers_and_words_or_as_given() {
        assert_eq!(slug("10.4 Validity checks"), "10-4-validity-checks");
        assert_eq!(slug("2. Defaults and limits"), "2-defaults-and-limits");
        assert_eq!(
            slug("11. Replay: do the torques do what they claim?"),
            "11-replay-do-the-torques-do-what-they-claim"
        );
        assert_eq!(slug("The contact point's tie rule"), "the-contact-points-tie-rule");
        let html = render("## 3. Surface\n\n### Limits\n\n### Limits\n", Ids::FromText).unwrap().html;
        assert!(html.contains("<h2 id=\"3-surface\">3. Surface</h2>"), "{html}");
        assert!(html.contains("<h3 id=\"limits\">") && html.contains("<h3 id=\"limits-2\">"), "{html}");
        let html = render("## One\n\n## Two {#about-two}\n", Ids::Given).unwrap().html;
        assert!(html.contains("<h2>One</h2>") && html.contains("<h2 id=\"about-two\">Two</h2>"), "{html}");
    }

    #[test]
    fn the_math_check_refuses_a_lost_formula_a_style_and_tex_in_the_text() {
        let src = "A $\\theta_1$ and\n\n$$\n\\frac{a}{b}\n$$\n";
        let body = render(src, Ids::FromText).unwrap();
        check_math(&formulas(src, Ids::FromText), &body.html).unwrap();
        let lost = body.html.replacen("<math display=\"inline\">", "<span>", 1);
        assert!(check_math(&formulas(src, Ids::FromText), &lost).is_err());
        let styled = body.html.replacen("<mi>", "<mi style=\"color:red\">", 1);
        assert!(check_math(&formulas(src, Ids::FromText), &styled).unwrap_err().contains("style"));
        let raw = format!("{}<p>\\frac{{a}}{{b}}</p>", body.html);
        assert!(check_math(&formulas(src, Ids::FromText), &raw).unwrap_err().contains("\\frac"));
        let swapped = body.html.replace("display=\"block\"", "display=\"inline\"");
        assert!(check_math(&formulas(src, Ids::FromText), &swapped).is_err());
    }
}
