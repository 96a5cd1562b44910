//! What `cargo xtask dist` makes of the documents in `docs/` ([`PAGES`]): each
//! `docs/NAME.md` rendered into `dist/docs/NAME.html` at build time (markdown.rs: every
//! formula MathML, written by temml, with its TeX as the annotation), checked, and the
//! stylesheets beside the page's other files in `dist/www/` (which the flexarm server and
//! `_headers` already cover): `www/model.css`, temml's own stylesheet and font
//! (`node_modules/temml/dist/Temml-Local.css` as `temml.css`, `Temml.woff2`) and a math
//! font (`noto-sans-math.woff2`, from the npm package `@fontsource/noto-sans-math`). The pages
//! run no script. Every heading gets an id from its text, `## 10.4 Validity checks`
//! giving `10-4-validity-checks`, so that `model.html#10-4-validity-checks` links to it.

use std::path::Path;

use crate::html::escape;
use crate::markdown::{self, Ids};

/// The pages' Content-Security-Policy, in their meta tag (the flexarm server and
/// `dist/_headers` read each HTML file's policy from there): no script at all, styles,
/// fonts and images only from the site itself.
pub const CSP: &str =
    "default-src 'none'; style-src 'self'; font-src 'self'; img-src 'self'; base-uri 'none'; form-action 'none'";

/// The numbered sections of `docs/model.md` every rendering must hold as headings,
/// because code, tests and the page cite them as `docs/model.md §N` (`§N.M`).
pub const SECTIONS: [&str; 19] = [
    "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "10.1", "10.2", "10.3", "10.4", "10.5", "10.6", "10.7", "11",
    "12",
];

/// A document of `docs/` that `dist/docs/` holds as a page.
#[derive(Debug, Clone, Copy)]
pub struct DocPage {
    /// Its markdown, relative to the repository root (`docs/NAME.md`, rendered into
    /// `dist/docs/NAME.html`).
    pub source: &'static str,
    /// The page's meta description.
    pub description: &'static str,
    /// The numbered sections it must hold as headings (cited as `§N`).
    pub sections: &'static [&'static str],
}

/// Every document rendered into `dist/docs/`.
pub const PAGES: [DocPage; 3] = [
    DocPage {
        source: "docs/model.md",
        description: "What flexarm computes: the rigid-flexible two-link arm on a rotating surface after Ata and \
Johar, every equation with its symbols and units, every choice and fix made to the paper, the defaults and limits, \
and how each part is checked.",
        sections: &SECTIONS,
    },
    DocPage {
        source: "docs/teaching.md",
        description: "Teaching with flexarm: eight experiments with their learning goals, worked answers, \
misconceptions, marking guidance and the warnings each raises; a 50-minute lab and a 15-minute demonstration; pre- \
and post-questions; the projector, embedding and accessibility; lessons in one link; the paper's figures as presets.",
        sections: &[],
    },
    DocPage {
        source: "docs/students.md",
        description: "How to read the flexarm page, for students: what the arm is, what the page computes, what \
each chart shows, and a glossary of the words the page uses.",
        sections: &[],
    },
];

/// The stylesheets and fonts the pages use, copied into `dist/`: (from, relative to the
/// repository root; to, relative to `dist/`). Noto Sans Math (OFL) is a font with an
/// OpenType MATH table, without which a browser draws scripts at full size and cannot
/// stretch brackets; `www/model.css` names it.
const ASSETS: [(&str, &str); 4] = [
    ("www/model.css", "www/model.css"),
    ("node_modules/temml/dist/Temml-Local.css", "www/temml.css"),
    ("node_modules/temml/dist/Temml.woff2", "www/Temml.woff2"),
    ("node_modules/@fontsource/noto-sans-math/files/noto-sans-math-latin-400-normal.woff2", "www/noto-sans-math.woff2"),
];

impl DocPage {
    /// The page's file name in `dist/docs/`: `model.html` for `docs/model.md`.
    pub fn html_name(&self) -> String {
        let stem = Path::new(self.source).file_stem().and_then(|s| s.to_str()).unwrap_or("page");
        format!("{stem}.html")
    }
}

/// Renders every page of [`PAGES`] into `dist/docs/` with the images it shows, checks
/// each (see [`check`]), and copies the stylesheets and fonts (`ASSETS`) into `dist/www/`.
pub fn write(root: &Path, dist: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dist.join("docs")).map_err(|e| e.to_string())?;
    for page in PAGES {
        let source_path = root.join(page.source);
        let markdown = std::fs::read_to_string(&source_path).map_err(|e| format!("{}: {e}", source_path.display()))?;
        let html = render(&markdown, page.description).map_err(|e| format!("{}: {e}", page.source))?;
        check(&markdown, &html, page.sections).map_err(|e| format!("{} renders wrongly: {e}", page.source))?;
        let path = dist.join("docs").join(page.html_name());
        std::fs::write(&path, &html).map_err(|e| format!("{}: {e}", path.display()))?;
        // The images it shows, beside it as in the repository.
        let folder = Path::new(page.source).parent().expect("a page is in docs/");
        for image in markdown::images(&markdown).map_err(|e| format!("{}: {e}", page.source))? {
            let (from, to) = (root.join(folder).join(&image), dist.join("docs").join(&image));
            std::fs::create_dir_all(to.parent().expect("a file has a folder")).map_err(|e| e.to_string())?;
            std::fs::copy(&from, &to).map_err(|e| format!("{}: {e} (shown by {})", from.display(), page.source))?;
        }
        println!("docs: {} ({:.0} KB)", path.display(), html.len() as f64 / 1024.0);
    }
    crate::page::ensure_npm()?;
    for (from, to) in ASSETS {
        let to = dist.join(to);
        std::fs::create_dir_all(to.parent().expect("a file has a folder")).map_err(|e| e.to_string())?;
        std::fs::copy(root.join(from), &to).map_err(|e| format!("{from}: {e}"))?;
    }
    Ok(())
}

/// The whole page of a markdown document: head (policy, title, description,
/// stylesheets), a link back to the simulator, the contents, and the body; an error
/// names each formula that does not convert.
pub fn render(markdown: &str, description: &str) -> Result<String, String> {
    let markdown::Body { html: mut body, headings, .. } = markdown::render(markdown, Ids::FromText)?;
    let title = headings.iter().find(|h| h.level == 1).map_or("flexarm", |h| h.text.as_str());
    let mut contents = String::from("<nav class=\"contents\" aria-label=\"Contents\">\n<h2>Contents</h2>\n<ul>\n");
    for h in headings.iter().filter(|h| h.level == 2 || h.level == 3) {
        let class = if h.level == 3 { " class=\"sub\"" } else { "" };
        contents.push_str(&format!("<li{class}><a href=\"#{}\">{}</a></li>\n", h.id, escape(&h.text)));
    }
    contents.push_str("</ul>\n</nav>\n");
    // The contents follow the title.
    let at = body.find("</h1>\n").map_or(0, |i| i + 6);
    body.insert_str(at, &contents);
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
<meta http-equiv=\"Content-Security-Policy\" content=\"{CSP}\">\n\
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
<meta name=\"description\" content=\"{}\">\n\
<title>{} · flexarm</title>\n\
<link rel=\"stylesheet\" href=\"../www/temml.css\">\n\
<link rel=\"stylesheet\" href=\"../www/model.css\">\n\
</head>\n<body>\n\
<header class=\"back\"><a href=\"../index.html\">← Back to the flexarm simulator</a></header>\n\
<main>\n{body}</main>\n\
<footer class=\"back\"><a href=\"../index.html\">← Back to the flexarm simulator</a></footer>\n\
</body>\n</html>\n",
        escape(description),
        escape(title),
    ))
}

/// Checks a rendering of `markdown`: the policy, language, title, description, the
/// stylesheets and the link back; every section of `sections` as a heading with its id;
/// no script; and every formula a `<math>` element with its TeX as the annotation, no
/// TeX left in the visible text (`markdown::check_math`).
pub fn check(markdown: &str, html: &str, sections: &[&str]) -> Result<(), String> {
    let head = [
        format!("<meta http-equiv=\"Content-Security-Policy\" content=\"{CSP}\">"),
        "<html lang=\"en\">".to_string(),
        "<meta name=\"description\" content=\"".to_string(),
        "<title>".to_string(),
        "<a href=\"../index.html\">".to_string(),
        "<link rel=\"stylesheet\" href=\"../www/temml.css\">".to_string(),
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
    let headings = markdown::headings(markdown, Ids::FromText);
    for number in sections {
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
    markdown::check_math(&markdown::formulas(markdown, Ids::FromText), html)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> String {
        std::fs::read_to_string(crate::root().join("docs/model.md")).unwrap()
    }

    #[test]
    fn the_model_renders_with_every_numbered_section_no_script_and_every_formula_as_mathml() {
        let markdown = model();
        let html = render(&markdown, PAGES[0].description).unwrap();
        check(&markdown, &html, &SECTIONS).unwrap();
        // The anchors the page's About panel and the citations use.
        for id in ["1-system", "2-defaults-and-limits", "10-4-validity-checks", "12-how-we-know-it-is-right"] {
            assert!(html.contains(&format!("id=\"{id}\"")), "no anchor #{id}");
            assert!(html.contains(&format!("href=\"#{id}\"")), "the contents do not link #{id}");
        }
        assert!(html.matches("<math display=\"inline\">").count() > 300);
        assert!(html.matches("<math display=\"block\"").count() > 30);
        assert!(!html.contains("<p><math display=\"block\""), "a displayed formula inside a paragraph");
        // The visible text holds no TeX: none of the commands the source uses most.
        let text = crate::math::visible_text(&html);
        for tex in ["\\frac", "\\ddot", "^{", "\\theta", "\\rho"] {
            assert!(!text.contains(tex), "`{tex}` is in the visible text");
            assert!(markdown.contains(tex), "docs/model.md has no `{tex}`: the check above tests nothing");
        }
        for (from, _) in ASSETS {
            assert!(crate::root().join(from).is_file(), "{from}");
        }
        for image in markdown::images(&markdown).unwrap() {
            assert!(
                crate::root().join("docs").join(&image).is_file(),
                "docs/model.md shows {image}, which docs/ lacks"
            );
            assert!(html.contains(&format!("src=\"{image}\"")), "{image}");
        }
    }

    #[test]
    fn the_check_refuses_a_missing_section_a_script_and_a_lost_formula() {
        let markdown = model();
        let html = render(&markdown, "d").unwrap();
        let without = markdown.replace("### 10.5 ", "### Ten point five ");
        assert!(check(&without, &render(&without, "d").unwrap(), &SECTIONS).unwrap_err().contains("10.5"));
        let scripted = html.replace("</main>", "<script src=x></script></main>");
        assert!(check(&markdown, &scripted, &SECTIONS).unwrap_err().contains("script"));
        let lost = html.replacen("<math display=\"inline\">", "<math>", 1);
        assert!(check(&markdown, &lost, &SECTIONS).unwrap_err().contains("is not a <math display=\"inline\">"));
        let raw = html.replacen("<math display=\"inline\">", "<p>\\rho_2</p><math display=\"inline\">", 1);
        assert!(check(&markdown, &raw, &SECTIONS).unwrap_err().contains("\\rho_2"));
    }

    #[test]
    fn a_formula_that_does_not_convert_fails_the_page_with_its_text() {
        let err = render("# T\n\nGood $x$, bad $\\notacommand_2$.\n", "d").unwrap_err();
        assert!(err.contains("`\\notacommand_2` does not convert"), "{err}");
    }

    #[test]
    fn every_page_renders_and_passes_its_check() {
        for page in PAGES {
            let markdown = std::fs::read_to_string(crate::root().join(page.source)).unwrap();
            let html = render(&markdown, page.description).unwrap();
            check(&markdown, &html, page.sections).unwrap_or_else(|e| panic!("{}: {e}", page.source));
        }
    }

    #[test]
    fn each_page_has_its_own_name() {
        assert_eq!(PAGES[0].html_name(), "model.html");
        let names: std::collections::HashSet<String> = PAGES.iter().map(DocPage::html_name).collect();
        assert_eq!(names.len(), PAGES.len());
    }
}
