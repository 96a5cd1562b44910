// A QR code of a text: byte mode (UTF-8), error correction level M (about 15 % of the
// symbol may be lost), the smallest version that holds the text, encoded by the npm
// package @paulmillr/qr (its module copied into www/vendor/ by cargo xtask web). The
// worksheet prints it as SVG; tests/lesson.rs reads it back with an independent decoder
// (rqrr) through node.
import encodeQR from '../vendor/qr.js';
import { escapeXml } from '../engine/svgcontext.js';

/** Modules of white margin the standard asks for around the symbol. */
export const QUIET_ZONE = 4;

/** The dark modules of the QR code of `text`, rows of booleans, or null when too long. */
export function qrModules(text) {
  try {
    return encodeQR(text, 'raw', { ecc: 'medium', encoding: 'byte', border: 0 });
  } catch (e) {
    // Level M holds at most 2331 bytes (version 40).
    if (/capacity/i.test(e.message)) return null;
    throw e;
  }
}

/** The QR code of `text` as SVG markup of `sizePx` pixels square, labelled `label`. */
export function qrSvg(text, sizePx, label) {
  const rows = qrModules(text);
  if (!rows) return null;
  const side = rows.length + 2 * QUIET_ZONE;
  let d = '';
  rows.forEach((row, y) => {
    for (let x = 0; x < row.length; x += 1) {
      if (!row[x]) continue;
      const start = x;
      while (x < row.length && row[x]) x += 1;
      d += `M${start + QUIET_ZONE} ${y + QUIET_ZONE}h${x - start}v1h-${x - start}z`;
    }
  });
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${sizePx}" height="${sizePx}" viewBox="0 0 ${side} ${side}" shape-rendering="crispEdges" role="img" aria-label="${escapeXml(label)}"><rect width="${side}" height="${side}" fill="#fff"/><path d="${d}" fill="#000"/></svg>`;
}
