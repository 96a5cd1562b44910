//! TeX formulas as MathML at build time, so that the pages show equations and run no
//! script: temml (pinned in package-lock.json, run by node through `xtask/temml.mjs`, one
//! process for all the formulas of a page) writes
//! `<math display="inline|block"><semantics>...<annotation encoding="application/x-tex">TEX</annotation></semantics></math>`.
//! A formula temml cannot convert fails the build with its text. temml writes a few
//! inline `style` attributes, which the pages' policies (`style-src 'self'`) would drop;
//! each is turned into a class of [`STYLE_CLASSES`], defined in `www/model.css` (and in
//! `www/style.css` for the About panel), and any other style fails the build.
//!
//! temml rather than the Rust crate pulldown-latex (0.8.0): on the formulas of
//! `docs/model.md` pulldown-latex wrote `<mo><</mo>` (an unescaped `<`, which ends the
//! element in HTML), `&amp;nbsp;` for `\ ` (shown as the text "&nbsp;"), attributes
//! with no space between them (`stretchy="true"minsize=`), and `\_` as a backslash and
//! an underscore; temml rendered all 643 correctly.

use std::io::Write;
use std::process::{Command, Stdio};
use std::sync::Mutex;

use crate::html::escape;

/// One formula of a document: its TeX and whether it is displayed (`$$...$$`) or inline.
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    /// The TeX source, as it stands between the dollars.
    pub tex: String,
    /// True for a displayed formula (a block), false for an inline one.
    pub display: bool,
}

/// temml's inline style declarations and the class each becomes (`None`: dropped, as
/// the `display="block"` attribute already makes a displayed formula a block).
pub const STYLE_CLASSES: [(&str, Option<&str>); 6] = [
    ("display:block math", None),
    // An accent keeps the size of its base (a script would shrink it).
    ("math-depth:0", Some("tml-depth-0")),
    // The column padding of `aligned`: flush at the alignment point, a gap between pairs.
    ("padding-left:0em", Some("tml-pl-0")),
    ("padding-right:0em", Some("tml-pr-0")),
    ("padding-left:5.9776pt", Some("tml-pl-gap")),
    ("padding-right:5.9776pt", Some("tml-pr-gap")),
];

/// The CSS rule a class of [`STYLE_CLASSES`] stands for, as the stylesheets write it.
#[cfg(test)]
pub fn style_rule(class: &str) -> Option<String> {
    STYLE_CLASSES.iter().find(|(_, c)| *c == Some(class)).map(|(declaration, _)| {
        let (property, value) = declaration.split_once(':').expect("a declaration has a colon");
        format!(".{class} {{ {property}: {value}; }}")
    })
}

/// Renders every formula as MathML (see the module's documentation), in order; an
/// error lists each formula that does not convert, with temml's reason.
pub fn to_mathml(formulas: &[Formula]) -> Result<Vec<String>, String> {
    if formulas.is_empty() {
        return Ok(Vec::new());
    }
    let raw = run_temml(formulas)?;
    let mut out = Vec::with_capacity(formulas.len());
    let mut failures = Vec::new();
    for (formula, result) in formulas.iter().zip(raw) {
        match result.and_then(|mathml| finish(formula, &mathml)) {
            Ok(mathml) => out.push(mathml),
            Err(reason) => failures.push(format!("the formula `{}` does not convert: {reason}", formula.tex.trim())),
        }
    }
    if failures.is_empty() {
        Ok(out)
    } else {
        Err(failures.join("\n"))
    }
}

/// Tests and builds may render at the same time: one `npm ci` at a time.
static NPM: Mutex<()> = Mutex::new(());

/// temml's output for each formula, or its error message.
fn run_temml(formulas: &[Formula]) -> Result<Vec<Result<String, String>>, String> {
    {
        let _one = NPM.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        crate::page::ensure_npm()?;
    }
    let input: Vec<serde_json::Value> =
        formulas.iter().map(|f| serde_json::json!({ "tex": f.tex, "display": f.display })).collect();
    let root = crate::root();
    let mut child = Command::new("node")
        .arg(root.join("xtask/temml.mjs"))
        .current_dir(&root)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run node: {e}"))?;
    let text = serde_json::to_vec(&input).map_err(|e| e.to_string())?;
    child.stdin.take().expect("piped stdin").write_all(&text).map_err(|e| format!("node's input: {e}"))?;
    let output = child.wait_with_output().map_err(|e| format!("node: {e}"))?;
    if !output.status.success() {
        return Err(format!("xtask/temml.mjs failed: {}", String::from_utf8_lossy(&output.stderr)));
    }
    let results: Vec<serde_json::Value> =
        serde_json::from_slice(&output.stdout).map_err(|e| format!("xtask/temml.mjs printed no JSON array: {e}"))?;
    if results.len() != formulas.len() {
        return Err(format!("xtask/temml.mjs gave {} results for {} formulas", results.len(), formulas.len()));
    }
    Ok(results
        .into_iter()
        .map(|r| match (r["mathml"].as_str(), r["error"].as_str()) {
            (Some(mathml), _) => Ok(mathml.to_string()),
            (None, Some(error)) => Err(error.to_string()),
            (None, None) => Err(format!("xtask/temml.mjs gave neither MathML nor an error: {r}")),
        })
        .collect())
}

/// temml's MathML of one formula made ready for a page: the `display` attribute set,
/// styles as classes; checked to be one `<math>` element with the formula's TeX as its
/// annotation and no error or TeX command in its visible text.
fn finish(formula: &Formula, raw: &str) -> Result<String, String> {
    if !raw.starts_with("<math") || !raw.ends_with("</math>") || raw.matches("<math").count() != 1 {
        return Err(format!("temml wrote something other than one math element: {raw}"));
    }
    if raw.contains("<merror") {
        return Err(format!("temml marked an error: {raw}"));
    }
    let mut annotated = false;
    let mut out = String::with_capacity(raw.len() + 32);
    let mut rest = raw;
    let mut first = true;
    while let Some(start) = rest.find('<') {
        out.push_str(&rest[..start]);
        let end = start + rest[start..].find('>').ok_or("a tag that does not end")? + 1;
        let tag = &rest[start..end];
        // The annotation's text must be the TeX; it is written as the pages escape text.
        if tag == "<annotation encoding=\"application/x-tex\">" {
            let close = rest[end..].find("</annotation>").ok_or("an annotation that does not end")?;
            if decode(&rest[end..end + close]) != formula.tex || annotated {
                return Err(format!("its annotation is not its TeX: {raw}"));
            }
            annotated = true;
            out.push_str(tag);
            out.push_str(&escape(&formula.tex));
            rest = &rest[end + close..];
            continue;
        }
        out.push_str(&rewrite_tag(tag, first.then_some(formula.display))?);
        first = false;
        rest = &rest[end..];
    }
    out.push_str(rest);
    if !annotated {
        return Err(format!("temml wrote no TeX annotation: {raw}"));
    }
    if let Some(tex) = tex_in_visible_text(&out) {
        return Err(format!("TeX `{tex}` is left in its text"));
    }
    Ok(out)
}

/// One tag of temml's output with its `style` turned into classes; the opening `<math>`
/// tag (`display` given) gets `display="inline"` or `display="block"`.
fn rewrite_tag(tag: &str, display: Option<bool>) -> Result<String, String> {
    let inner = tag.trim_start_matches('<').trim_end_matches('>');
    if inner.starts_with('/') || (!inner.contains(' ') && display.is_none()) {
        return Ok(tag.to_string());
    }
    let (name, mut attrs) = match inner.split_once(' ') {
        Some((name, rest)) => (name, attributes(rest)?),
        None => (inner, Vec::new()),
    };
    if let Some(display) = display {
        if name != "math" {
            return Err(format!("the first element is <{name}>"));
        }
        attrs.retain(|(k, _)| *k != "display");
        attrs.insert(0, ("display", if display { "block" } else { "inline" }.to_string()));
    }
    let mut classes: Vec<String> = Vec::new();
    if let Some(style) = attrs.iter().find(|(k, _)| *k == "style").map(|(_, v)| v.clone()) {
        for declaration in style.split(';').map(str::trim).filter(|d| !d.is_empty()) {
            let declaration: String = declaration.split(':').map(str::trim).collect::<Vec<_>>().join(":");
            match STYLE_CLASSES.iter().find(|(d, _)| *d == declaration) {
                Some((_, Some(class))) => classes.push(class.to_string()),
                Some((_, None)) => {}
                None => {
                    return Err(format!(
                        "temml wrote the style `{declaration}`, which the page's policy refuses: map it to a class in STYLE_CLASSES (xtask/src/math.rs) and define the class in www/model.css"
                    ))
                }
            }
        }
        attrs.retain(|(k, _)| *k != "style");
    }
    if !classes.is_empty() {
        match attrs.iter_mut().find(|(k, _)| *k == "class") {
            Some((_, value)) => {
                value.push(' ');
                value.push_str(&classes.join(" "));
            }
            None => attrs.push(("class", classes.join(" "))),
        }
    }
    let mut out = format!("<{name}");
    for (key, value) in attrs {
        out.push_str(&format!(" {key}=\"{value}\""));
    }
    out.push('>');
    Ok(out)
}

/// The attributes of a tag as temml writes them: `key="value"` separated by spaces.
fn attributes(text: &str) -> Result<Vec<(&str, String)>, String> {
    let mut out = Vec::new();
    let mut rest = text.trim();
    while !rest.is_empty() {
        let (key, after) =
            rest.split_once("=\"").ok_or_else(|| format!("an attribute without a quoted value: {text}"))?;
        let close = after.find('"').ok_or_else(|| format!("an attribute value that does not end: {text}"))?;
        out.push((key.trim(), after[..close].to_string()));
        rest = after[close + 1..].trim_start();
    }
    Ok(out)
}

/// The entities temml and [`escape`] write, decoded.
fn decode(text: &str) -> String {
    text.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&#x27;", "'").replace("&amp;", "&")
}

/// The text a reader sees in HTML: every MathML annotation (the TeX kept for copying
/// and for assistive tools, not shown), `<style>` and `<script>` left out, tags removed,
/// the usual entities decoded.
pub fn visible_text(html: &str) -> String {
    let mut text = String::with_capacity(html.len());
    let mut rest = html;
    while let Some(start) = rest.find('<') {
        text.push_str(&rest[..start]);
        let after = &rest[start..];
        let hidden = ["annotation", "style", "script"].into_iter().find(|name| {
            after.strip_prefix('<').and_then(|a| a.strip_prefix(name)).is_some_and(|a| a.starts_with([' ', '>']))
        });
        let skip = match hidden {
            Some(name) => after.find(&format!("</{name}>")).map(|i| i + name.len() + 3),
            None => after.find('>').map(|i| i + 1),
        };
        let Some(skip) = skip else { break };
        // A tag separates words, as the browser's rendering does.
        text.push(' ');
        rest = &after[skip..];
    }
    text.push_str(rest);
    decode(&text)
}

/// The first piece of TeX left in the visible text of `html` (a command such as
/// `\frac` or `\theta`, or a braced script `^{` or `_{`), with a little context.
pub fn tex_in_visible_text(html: &str) -> Option<String> {
    let text = visible_text(html);
    let bytes = text.as_bytes();
    let at = (0..bytes.len()).find(|&i| {
        (bytes[i] == b'\\' && bytes.get(i + 1).is_some_and(u8::is_ascii_alphabetic))
            || (matches!(bytes[i], b'^' | b'_') && bytes.get(i + 1) == Some(&b'{'))
    })?;
    let from = text.floor_char_boundary(at.saturating_sub(30));
    let to = text.ceil_char_boundary((at + 30).min(text.len()));
    Some(text[from..to].split_whitespace().collect::<Vec<_>>().join(" "))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(tex: &str, display: bool) -> Result<String, String> {
        to_mathml(&[Formula { tex: tex.to_string(), display }]).map(|mut v| v.remove(0))
    }

    #[test]
    fn an_inline_formula_is_inline_mathml_with_its_tex() {
        let m = one("\\rho_2 \\ddot w + \\frac{a}{b}", false).unwrap();
        assert!(m.starts_with("<math display=\"inline\"><semantics>"), "{m}");
        assert!(m.ends_with("<annotation encoding=\"application/x-tex\">\\rho_2 \\ddot w + \\frac{a}{b}</annotation></semantics></math>"), "{m}");
        assert!(m.contains("<msub><mi>ρ</mi><mn>2</mn></msub>") && m.contains("<mfrac>"), "{m}");
        assert_eq!(tex_in_visible_text(&m), None);
    }

    #[test]
    fn a_displayed_formula_is_a_block_and_its_styles_become_classes() {
        let m = one("\\begin{aligned} a &= b \\\\ \\dot\\theta &= c \\end{aligned}", true).unwrap();
        assert!(m.starts_with("<math display=\"block\" class=\"tml-display\">"), "{m}");
        assert!(!m.contains(" style="), "{m}");
        assert!(m.contains("tml-depth-0") && m.contains("tml-pl-0") && m.contains("tml-pr-0"), "{m}");
    }

    #[test]
    fn markup_characters_are_escaped_in_the_math_and_its_annotation() {
        let m = one("a < b \\text{ if } c > d", false).unwrap();
        assert!(m.contains("<mo>&lt;</mo>") && m.contains("<mo>&gt;</mo>"), "{m}");
        assert!(m.contains(">a &lt; b \\text{ if } c &gt; d</annotation>"), "{m}");
    }

    #[test]
    fn a_formula_that_does_not_convert_is_an_error_naming_it() {
        let err = to_mathml(&[
            Formula { tex: "x".into(), display: false },
            Formula { tex: "\\nosuchcommand{x}".into(), display: false },
            Formula { tex: "\\frac{1}{".into(), display: true },
        ])
        .unwrap_err();
        assert!(err.contains("`\\nosuchcommand{x}` does not convert"), "{err}");
        assert!(err.contains("`\\frac{1}{` does not convert"), "{err}");
        assert!(!err.contains("`x`"), "{err}");
    }

    #[test]
    fn a_style_without_a_class_is_refused() {
        let err = rewrite_tag("<mo style=\"color:red;\">", None).unwrap_err();
        assert!(err.contains("color:red") && err.contains("STYLE_CLASSES"), "{err}");
        assert_eq!(
            rewrite_tag("<mo class=\"a\" style=\"math-depth: 0;\">", None).unwrap(),
            "<mo class=\"a tml-depth-0\">"
        );
    }

    #[test]
    fn tex_is_found_in_visible_text_and_not_in_annotations() {
        let hidden = "<p>ok <math><semantics><mi>x</mi><annotation encoding=\"application/x-tex\">\\frac{a}{b}</annotation></semantics></math></p>";
        assert_eq!(tex_in_visible_text(hidden), None);
        for shown in ["<p>\\theta_2</p>", "<p>x^{2}</p>", "<code>\\rho</code>", "a_{k}"] {
            assert!(tex_in_visible_text(shown).is_some(), "{shown}");
        }
        assert_eq!(visible_text("a<b>b</b>&lt;c<style>x{}</style>d"), "a b &lt;c d".replace("&lt;", "<"));
    }

    #[test]
    fn every_style_class_has_its_rule_in_the_model_stylesheet() {
        let css = std::fs::read_to_string(crate::root().join("www/model.css")).unwrap();
        for class in STYLE_CLASSES.iter().filter_map(|(_, c)| *c) {
            let rule = style_rule(class).unwrap();
            assert!(css.contains(&rule), "www/model.css lacks `{rule}`");
        }
    }
}
