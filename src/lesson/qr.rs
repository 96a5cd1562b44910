//! The worksheet's QR code of a link, as SVG: one dark path of unit squares on a white
//! square with the quiet zone of four modules the standard asks for (ISO/IEC 18004
//! §9.1), error correction level M (about 15 % of the symbol may be lost).

use qrcode::{Color, EcLevel, QrCode};

/// Modules of white margin around the symbol.
pub const QUIET_ZONE: usize = 4;

/// A text too long for a QR code, with its length.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the link is {0} bytes long, too long for a QR code")]
pub struct TooLong(pub usize);

/// The dark modules of a text's QR code, row after row: (width in modules, modules).
pub fn modules(text: &str) -> Result<(usize, Vec<bool>), TooLong> {
    let code = QrCode::with_error_correction_level(text.as_bytes(), EcLevel::M).map_err(|_| TooLong(text.len()))?;
    let dark = code.to_colors().into_iter().map(|c| c == Color::Dark).collect();
    Ok((code.width(), dark))
}

/// The QR code of `text` as an SVG document of `size_px` pixels square, labelled for
/// screen readers by `label`.
pub fn qr_svg(text: &str, size_px: u32, label: &str) -> Result<String, TooLong> {
    let (width, dark) = modules(text)?;
    let side = width + 2 * QUIET_ZONE;
    let mut path = String::with_capacity(dark.len() * 4);
    for (y, row) in dark.chunks(width).enumerate() {
        // One rectangle per run of dark modules in a row.
        let mut x = 0;
        while x < width {
            if !row[x] {
                x += 1;
                continue;
            }
            let start = x;
            while x < width && row[x] {
                x += 1;
            }
            path.push_str(&format!("M{} {}h{}v1h-{}z", start + QUIET_ZONE, y + QUIET_ZONE, x - start, x - start));
        }
    }
    let label = label.replace('&', "&amp;").replace('<', "&lt;").replace('"', "&quot;");
    Ok(format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{size_px}\" height=\"{size_px}\" viewBox=\"0 0 {side} {side}\" \
shape-rendering=\"crispEdges\" role=\"img\" aria-label=\"{label}\"><rect width=\"{side}\" height=\"{side}\" fill=\"#fff\"/>\
<path d=\"{path}\" fill=\"#000\"/></svg>"
    ))
}
