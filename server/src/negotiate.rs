//! Content negotiation for precompressed files: which of the siblings `FILE.br` and
//! `FILE.gz` an `Accept-Encoding` header allows (RFC 9110, section 12.5.3).

/// A precompressed encoding the server can send.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    /// Brotli, in `FILE.br`.
    Brotli,
    /// gzip, in `FILE.gz`.
    Gzip,
}

impl Encoding {
    /// Every encoding, the preferred first (brotli files are smaller).
    pub const ALL: [Encoding; 2] = [Encoding::Brotli, Encoding::Gzip];

    /// Its name in `Content-Encoding` and `Accept-Encoding`.
    pub fn token(self) -> &'static str {
        match self {
            Encoding::Brotli => "br",
            Encoding::Gzip => "gzip",
        }
    }

    /// The suffix of its sibling file.
    pub fn suffix(self) -> &'static str {
        match self {
            Encoding::Brotli => ".br",
            Encoding::Gzip => ".gz",
        }
    }
}

/// The quality in thousandths (0 to 1000) that an `Accept-Encoding` value gives an
/// encoding: its own entry if listed (`x-gzip` counts as `gzip`), else the `*` entry,
/// else 0. An entry with a malformed quality is ignored.
pub fn quality(accept_encoding: &str, encoding: Encoding) -> u16 {
    let mut wildcard = None;
    for entry in accept_encoding.split(',') {
        let mut parts = entry.split(';');
        let coding = parts.next().unwrap_or("").trim();
        if coding.is_empty() {
            continue;
        }
        let mut q = Some(1000);
        for param in parts {
            let (name, value) = param.split_once('=').unwrap_or((param, ""));
            if name.trim().eq_ignore_ascii_case("q") {
                q = parse_qvalue(value.trim());
            }
        }
        let Some(q) = q else { continue };
        let named = coding.eq_ignore_ascii_case(encoding.token())
            || (encoding == Encoding::Gzip && coding.eq_ignore_ascii_case("x-gzip"));
        if named {
            return q;
        }
        if coding == "*" {
            wildcard = Some(q);
        }
    }
    wildcard.unwrap_or(0)
}

/// A qvalue in thousandths: `0`, `0.5`, `0.125`, `1`, `1.000`; `None` if malformed.
fn parse_qvalue(text: &str) -> Option<u16> {
    let (whole, fraction) = text.split_once('.').unwrap_or((text, ""));
    if fraction.len() > 3 || !fraction.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let thousandths = format!("{fraction:0<3}").parse::<u16>().ok()?;
    match whole {
        "0" => Some(thousandths),
        "1" if thousandths == 0 => Some(1000),
        _ => None,
    }
}

/// The encoding to send among those `available`: the one of highest quality above 0,
/// brotli on a tie; `None` for the file as it is.
pub fn choose(accept_encoding: Option<&str>, available: &[Encoding]) -> Option<Encoding> {
    let header = accept_encoding?;
    let mut best: Option<(Encoding, u16)> = None;
    for encoding in Encoding::ALL.into_iter().filter(|e| available.contains(e)) {
        let q = quality(header, encoding);
        if q > 0 && best.is_none_or(|(_, top)| q > top) {
            best = Some((encoding, q));
        }
    }
    best.map(|(encoding, _)| encoding)
}

#[cfg(test)]
mod tests {
    use super::Encoding::{Brotli, Gzip};
    use super::*;

    #[test]
    fn qvalues_follow_the_grammar() {
        assert_eq!(parse_qvalue("1"), Some(1000));
        assert_eq!(parse_qvalue("1.000"), Some(1000));
        assert_eq!(parse_qvalue("0"), Some(0));
        assert_eq!(parse_qvalue("0.5"), Some(500));
        assert_eq!(parse_qvalue("0.125"), Some(125));
        assert_eq!(parse_qvalue("0."), Some(0));
        for bad in ["", "1.5", "2", "0.1234", "-0", ".5", "0.5x", "1.001", " 1", "0,5"] {
            assert_eq!(parse_qvalue(bad), None, "{bad:?}");
        }
    }

    #[test]
    fn picks_the_best_allowed_sibling() {
        let both = [Brotli, Gzip];
        let pick = |h: &str| choose(Some(h), &both);
        assert_eq!(pick("gzip, deflate, br, zstd"), Some(Brotli));
        assert_eq!(pick("gzip"), Some(Gzip));
        assert_eq!(pick("x-gzip"), Some(Gzip));
        assert_eq!(pick("BR"), Some(Brotli));
        assert_eq!(pick("br;q=0, gzip"), Some(Gzip));
        assert_eq!(pick("br;q=0.5, gzip;q=0.8"), Some(Gzip));
        assert_eq!(pick("br ; Q=0.9 , gzip;q=0.8"), Some(Brotli));
        assert_eq!(pick("gzip;q=1.0, br;q=1"), Some(Brotli));
        assert_eq!(pick("*"), Some(Brotli));
        assert_eq!(pick("*;q=0.3, br;q=0.1"), Some(Gzip));
        assert_eq!(pick("*;q=0"), None);
        assert_eq!(pick("identity"), None);
        assert_eq!(pick(""), None);
        assert_eq!(pick("br;q=abc, gzip;q=0"), None);
        assert_eq!(pick("deflate"), None);
        assert_eq!(choose(None, &both), None);
        assert_eq!(choose(Some("br, gzip"), &[Gzip]), Some(Gzip));
        assert_eq!(choose(Some("br"), &[Gzip]), None);
        assert_eq!(choose(Some("br, gzip"), &[]), None);
    }
}
