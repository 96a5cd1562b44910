//! Text written into the docs pages' HTML, escaped by pulldown-cmark's own escape
//! (the crate `pulldown-cmark-escape`, which the markdown renderer writes its text with).

use pulldown_cmark_escape::escape_html_body_text;

/// `&`, `<`, `>` and `"` as entities: fit for an element's text and for a
/// double-quoted attribute value. The apostrophe stays as it is, as in the text
/// pulldown-cmark writes (its attribute escape, `escape_html`, would write `&#39;`).
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for (i, part) in text.split('"').enumerate() {
        if i > 0 {
            out.push_str("&quot;");
        }
        escape_html_body_text(&mut out, part).expect("writing to a String cannot fail");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::escape;

    #[test]
    fn markup_characters_and_double_quotes_become_entities_and_apostrophes_stay() {
        assert_eq!(escape("a < b && c > \"d\""), "a &lt; b &amp;&amp; c &gt; &quot;d&quot;");
        assert_eq!(escape("the paper's figures"), "the paper's figures");
        assert_eq!(escape(""), "");
        assert_eq!(escape("\"\""), "&quot;&quot;");
    }
}
