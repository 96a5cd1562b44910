//! The response headers every file gets, its content type, and the page's
//! Content-Security-Policy read from its own `<meta http-equiv>` tag (so each HTML
//! file stays the one source of truth for its policy). `cargo xtask dist` writes the
//! same headers into `dist/_headers` for static hosts.

use std::path::Path;

/// Headers sent with every response, and written for every path of `dist/_headers`.
pub const SECURITY_HEADERS: [(&str, &str); 2] =
    [("X-Content-Type-Options", "nosniff"), ("Referrer-Policy", "no-referrer")];

/// The Content-Type of a file, by its extension (`mime_guess`), with `charset=utf-8`
/// for text: `text/javascript; charset=utf-8` for `.js`, `application/wasm` for `.wasm`.
pub fn content_type(path: &Path) -> String {
    let mime = mime_guess::from_path(path).first_or_octet_stream();
    if mime.type_() == mime_guess::mime::TEXT {
        format!("{}; charset=utf-8", mime.essence_str())
    } else {
        mime.essence_str().to_string()
    }
}

/// Whether a file of this Content-Type is worth compressing: text, JSON, SVG and
/// WebAssembly.
pub fn is_compressible(content_type: &str) -> bool {
    let essence = content_type.split(';').next().unwrap_or("").trim();
    essence.starts_with("text/")
        || matches!(essence, "application/wasm" | "application/json" | "application/javascript" | "image/svg+xml")
}

/// The Content-Security-Policy of an HTML page: the `content` of its
/// `<meta http-equiv="Content-Security-Policy">` tags outside comments, whitespace
/// runs collapsed to one space; several tags are joined by ", " (a browser enforces
/// each, and so it does each policy of a comma-separated header). `None` if it has none.
pub fn meta_csp(html: &str) -> Option<String> {
    let html = without_comments(html);
    let lower = html.to_ascii_lowercase();
    let mut policies = Vec::new();
    let mut from = 0;
    while let Some(at) = lower[from..].find("<meta") {
        let start = from + at + "<meta".len();
        let (attributes, end) = tag_attributes(&html[start..]);
        from = start + end;
        let equiv = attributes.iter().find(|(name, _)| name.eq_ignore_ascii_case("http-equiv"));
        if !equiv.is_some_and(|(_, value)| value.eq_ignore_ascii_case("content-security-policy")) {
            continue;
        }
        if let Some((_, content)) = attributes.iter().find(|(name, _)| name.eq_ignore_ascii_case("content")) {
            let policy = content.split_whitespace().collect::<Vec<_>>().join(" ");
            if !policy.is_empty() {
                policies.push(policy);
            }
        }
    }
    (!policies.is_empty()).then(|| policies.join(", "))
}

/// The text with every `<!-- ... -->` removed (an unterminated comment runs to the end).
fn without_comments(html: &str) -> String {
    let mut out = String::with_capacity(html.len());
    let mut rest = html;
    while let Some(open) = rest.find("<!--") {
        out.push_str(&rest[..open]);
        rest = match rest[open + 4..].find("-->") {
            Some(close) => &rest[open + 4 + close + 3..],
            None => "",
        };
    }
    out.push_str(rest);
    out
}

/// The attributes of a tag whose name has been read, up to its `>`, and the offset
/// just past it. Values may be double-quoted, single-quoted or bare; the few character
/// references a policy may hold are decoded.
fn tag_attributes(tag: &str) -> (Vec<(String, String)>, usize) {
    let bytes = tag.as_bytes();
    let mut attributes = Vec::new();
    let mut i = 0;
    loop {
        while i < bytes.len() && (bytes[i].is_ascii_whitespace() || bytes[i] == b'/') {
            i += 1;
        }
        if i >= bytes.len() || bytes[i] == b'>' {
            return (attributes, (i + 1).min(bytes.len()));
        }
        let name_start = i;
        while i < bytes.len() && !bytes[i].is_ascii_whitespace() && !matches!(bytes[i], b'=' | b'>' | b'/') {
            i += 1;
        }
        let name = tag[name_start..i].to_string();
        while i < bytes.len() && bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        let mut value = String::new();
        if i < bytes.len() && bytes[i] == b'=' {
            i += 1;
            while i < bytes.len() && bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            let value_start;
            if i < bytes.len() && matches!(bytes[i], b'"' | b'\'') {
                let quote = bytes[i];
                value_start = i + 1;
                i = value_start;
                while i < bytes.len() && bytes[i] != quote {
                    i += 1;
                }
                value = decode_references(&tag[value_start..i]);
                i = (i + 1).min(bytes.len());
            } else {
                value_start = i;
                while i < bytes.len() && !bytes[i].is_ascii_whitespace() && bytes[i] != b'>' {
                    i += 1;
                }
                value = decode_references(&tag[value_start..i]);
            }
        }
        attributes.push((name, value));
    }
}

/// `&amp;`, `&quot;`, `&apos;`, `&#39;`, `&lt;` and `&gt;` decoded; anything else kept.
fn decode_references(text: &str) -> String {
    text.replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&#39;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn content_types_come_from_mime_guess() {
        let ct = |name: &str| content_type(Path::new(name));
        assert_eq!(ct("www/pkg/flexarm_bg.wasm"), "application/wasm");
        assert_eq!(ct("www/app.js"), "text/javascript; charset=utf-8");
        assert_eq!(ct("index.html"), "text/html; charset=utf-8");
        assert_eq!(ct("www/style.css"), "text/css; charset=utf-8");
        assert_eq!(ct("www/favicon.svg"), "image/svg+xml");
        assert_eq!(ct("docs/screenshot.png"), "image/png");
        assert_eq!(ct("no-extension"), "application/octet-stream");
        assert!(is_compressible(&ct("a.wasm")) && is_compressible(&ct("a.svg")) && is_compressible(&ct("a.js")));
        assert!(!is_compressible(&ct("a.png")) && !is_compressible(&ct("_headers")));
    }

    #[test]
    fn reads_the_policy_of_a_meta_tag_over_several_lines() {
        let html = "<!doctype html><head><meta charset=\"utf-8\">\n<META HTTP-EQUIV=\"Content-Security-Policy\"\n    content=\"default-src 'self';\n   img-src 'self'\">\n<title>x</title>";
        assert_eq!(meta_csp(html).as_deref(), Some("default-src 'self'; img-src 'self'"));
    }

    #[test]
    fn quotes_references_comments_and_several_tags() {
        let single = "<meta content='script-src &#39;self&#39;' http-equiv=content-security-policy>";
        assert_eq!(meta_csp(single).as_deref(), Some("script-src 'self'"));
        let commented = "<!-- <meta http-equiv=\"Content-Security-Policy\" content=\"default-src *\"> -->";
        assert_eq!(meta_csp(commented), None);
        let two = "<meta http-equiv=\"Content-Security-Policy\" content=\"a 'b'\"><meta http-equiv=\"Content-Security-Policy\" content=\"c\">";
        assert_eq!(meta_csp(two).as_deref(), Some("a 'b', c"));
        assert_eq!(meta_csp("<meta name=\"viewport\" content=\"width=device-width\">"), None);
        assert_eq!(meta_csp("<meta http-equiv=\"Content-Security-Policy\" content=\"x"), Some("x".to_string()));
    }

    #[test]
    fn reads_the_policy_of_the_repository_page() {
        let html = include_str!("../../index.html");
        let policy = meta_csp(html).expect("index.html has a CSP meta tag");
        assert!(policy.starts_with("default-src 'self'") && policy.contains("'wasm-unsafe-eval'"), "{policy}");
    }
}
