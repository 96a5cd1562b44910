// A 2D context that writes SVG: the setters and methods the bindings' drawing backend
// calls (src/bindings/context2d.rs), each recorded as an SVG element, with text
// measured by a real 2D context as the canvas measures it. So the SVG download and
// the worksheet's plots are the pictures the canvases show, drawn by the same plot
// code, at no cost to the wasm.

/** `<`, `>`, `&` and `"` as entities, for SVG text and attribute values. */
export const escapeXml = (text) => String(text).replace(/[<>&"]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;' })[c]);

/** SVG markup as an element of this document (parsed as SVG, never as HTML). */
export function svgElement(markup) {
  const doc = new DOMParser().parseFromString(markup, 'image/svg+xml');
  return document.importNode(doc.documentElement, true);
}

/** A CSS colour as SVG paint attributes: `rgba(r,g,b,a)` -> rgb and an opacity. */
function paint(color, what) {
  const m = /^rgba?\(([^)]*)\)$/.exec(color);
  if (!m) return `${what}="${escapeXml(color)}"`;
  const [r, g, b, a = '1'] = m[1].split(',').map((x) => x.trim());
  return Number(a) < 1 ? `${what}="rgb(${r},${g},${b})" ${what}-opacity="${a}"` : `${what}="rgb(${r},${g},${b})"`;
}

const num = (x) => String(Math.round(x * 100) / 100);

/** A font shorthand ("normal 15px sans-serif") as SVG attributes. */
function fontAttributes(font) {
  const m = /^(\S+)\s+([\d.]+)px\s+(.+)$/.exec(font);
  if (!m) return `font-family="sans-serif" font-size="10"`;
  const style = m[1] === 'normal' ? '' : ` font-style="${escapeXml(m[1])}"`;
  return `font-family="${escapeXml(m[3])}" font-size="${m[2]}"${style}`;
}

const ANCHOR = { left: 'start', start: 'start', center: 'middle', right: 'end', end: 'end' };
const BASELINE = { top: 'text-before-edge', middle: 'central', bottom: 'text-after-edge', alphabetic: 'alphabetic' };

/**
 * A context of `width` x `height` px whose drawing `toSvg()` returns as an SVG
 * document; `measure` is any 2D context (it measures text).
 */
export function createSvgContext(width, height, measure) {
  const parts = [];
  let path = '';
  let current = { fillStyle: '#000', strokeStyle: '#000', lineWidth: 1, font: '10px sans-serif', textAlign: 'start', textBaseline: 'alphabetic', transform: '' };
  const saved = [];
  const ctx = {
    canvas: { width, height },
    beginPath() { path = ''; },
    closePath() { path += 'Z'; },
    moveTo(x, y) { path += `M${num(x)} ${num(y)}`; },
    lineTo(x, y) { path += `L${num(x)} ${num(y)}`; },
    arc(x, y, r) { path += `M${num(x - r)} ${num(y)}a${num(r)} ${num(r)} 0 1 0 ${num(2 * r)} 0a${num(r)} ${num(r)} 0 1 0 ${num(-2 * r)} 0`; },
    stroke() {
      parts.push(`<path d="${path}" fill="none" ${paint(current.strokeStyle, 'stroke')} stroke-width="${num(current.lineWidth)}"/>`);
    },
    fill() { parts.push(`<path d="${path}" ${paint(current.fillStyle, 'fill')}/>`); },
    fillRect(x, y, w, h) { parts.push(`<rect x="${num(x)}" y="${num(y)}" width="${num(w)}" height="${num(h)}" ${paint(current.fillStyle, 'fill')}/>`); },
    strokeRect(x, y, w, h) {
      parts.push(`<rect x="${num(x)}" y="${num(y)}" width="${num(w)}" height="${num(h)}" fill="none" ${paint(current.strokeStyle, 'stroke')} stroke-width="${num(current.lineWidth)}"/>`);
    },
    fillText(text, x, y) {
      const transform = current.transform ? ` transform="${current.transform}"` : '';
      parts.push(`<text x="${num(x)}" y="${num(y)}"${transform} ${fontAttributes(current.font)} text-anchor="${ANCHOR[current.textAlign] ?? 'start'}" dominant-baseline="${BASELINE[current.textBaseline] ?? 'alphabetic'}" ${paint(current.fillStyle, 'fill')}>${escapeXml(text)}</text>`);
    },
    measureText(text) {
      measure.font = current.font;
      return measure.measureText(text);
    },
    save() { saved.push({ ...current }); },
    restore() { if (saved.length) current = saved.pop(); },
    translate(x, y) { current.transform += `translate(${num(x)} ${num(y)})`; },
    rotate(angle) { current.transform += `rotate(${num((angle * 180) / Math.PI)})`; },
    /** The drawing as an SVG document, titled `title`. */
    toSvg(title = '') {
      const label = title ? ` role="img" aria-label="${escapeXml(title)}"` : '';
      const named = title ? `<title>${escapeXml(title)}</title>` : '';
      return `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}"${label}>${named}${parts.join('')}</svg>`;
    },
  };
  for (const key of ['fillStyle', 'strokeStyle', 'lineWidth', 'font', 'textAlign', 'textBaseline']) {
    Object.defineProperty(ctx, key, { get: () => current[key], set: (v) => { current[key] = v; } });
  }
  return ctx;
}
