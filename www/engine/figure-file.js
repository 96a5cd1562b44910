// A chart as a figure for a lab report, drawn by the engine: PNG (on an offscreen
// canvas) or SVG (svgcontext.js), each with a caption under it wrapped to the width.

import { createSvgContext } from './svgcontext.js';

/** The caption's font: a little smaller than the charts' text. */
const captionFont = (fontPx) => `normal ${Math.max(9, fontPx - 2)}px sans-serif`;

/** The lines of `text` that fit `maxWidth` px as `measure` measures them (a word wider
 * than a line, such as a link, is broken between characters). */
export function wrap(text, maxWidth, measure) {
  const lines = [];
  let line = '';
  const fits = (t) => measure.measureText(t).width <= maxWidth;
  for (const word of text.split(/\s+/).filter(Boolean)) {
    const joined = line ? `${line} ${word}` : word;
    if (fits(joined)) {
      line = joined;
      continue;
    }
    if (line) lines.push(line);
    line = '';
    for (const ch of word) {
      if (line && !fits(line + ch)) {
        lines.push(line);
        line = '';
      }
      line += ch;
    }
  }
  if (line) lines.push(line);
  return lines;
}

/** A 2D context to measure text with, where there is none to draw on. */
const measuring = () => new OffscreenCanvas(1, 1).getContext('2d');

/**
 * Draws `panel` of `source` (a run, comparison or sweep of the bindings) with the drawing
 * `options` (engine.js `drawOptionsOf`) as a figure
 * of `width` px, the chart `height` px high with the caption's lines below it:
 * {kind: 'svg', text} or {kind: 'png', blob}.
 */
export async function drawFigure(kind, source, panel, options, { width, height, caption, title, fontPx }) {
  const measure = measuring();
  measure.font = captionFont(fontPx);
  const pad = Math.round(fontPx / 2);
  const lines = caption ? wrap(caption, width - 2 * pad, measure) : [];
  const row = Math.round(fontPx * 1.3);
  const extra = lines.length ? lines.length * row + 2 * pad : 0;
  const total = height + extra;
  const writeCaption = (ctx) => {
    ctx.fillStyle = 'rgba(255,255,255,1)';
    ctx.fillRect(0, height, width, extra);
    ctx.font = captionFont(fontPx);
    ctx.fillStyle = 'rgba(34,34,34,1)';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    lines.forEach((line, k) => ctx.fillText(line, pad, height + pad + k * row));
  };
  if (kind === 'svg') {
    const chart = createSvgContext(width, height, measure);
    source.draw(panel, chart, options);
    const whole = createSvgContext(width, total, measure);
    // The chart's elements, then the caption's, in one document of the whole height.
    const inner = chart.toSvg().replace(/^<svg[^>]*>/, '').replace(/<\/svg>$/, '');
    writeCaption(whole);
    const svg = whole.toSvg(title).replace(/(<svg[^>]*>(?:<title>.*?<\/title>)?)/, `$1${inner}`);
    return { kind, text: svg };
  }
  const chart = new OffscreenCanvas(width, height);
  source.draw(panel, chart.getContext('2d'), options);
  const whole = new OffscreenCanvas(width, total);
  const ctx = whole.getContext('2d');
  ctx.drawImage(chart, 0, 0);
  writeCaption(ctx);
  return { kind, blob: await whole.convertToBlob({ type: 'image/png' }) };
}
