// The audio trace's mapping, pure (as Desmos' Audio Trace plays a graph): a time
// chart's main series (the engine's `sound`: times, values as drawn, the chart's
// range) become tones. Pitch follows the value over the chart's range, from LOW_HZ
// at its bottom to HIGH_HZ at its top, in equal ratios (equal steps of pitch for
// equal steps of value); the stereo pan follows time, left at 0 and right at the
// axis's end; a click marks each zero crossing. The series play one after another,
// each in the chosen time, with a short silence between.
import { sig3 } from '../views/text.js';

/** The pitch of the bottom of the chart's range, Hz. */
export const LOW_HZ = 200;
/** The pitch of the top of the chart's range, Hz. */
export const HIGH_HZ = 1000;
/** The times a series can be played in, s (the listener's choice of speed). */
export const LISTEN_SECONDS = Object.freeze([2, 3, 4, 5]);
/** The time a series plays in unless chosen, s. */
export const DEFAULT_SECONDS = 3;
/** The silence between two series, s. */
export const GAP_SECONDS = 0.5;
/**
 * Values within this fraction of a series' largest magnitude count as zero for its
 * sign, so the rounding noise of a quantity that is zero does not click.
 */
export const ZERO_NOISE = 1e-9;

/** The pitch of `value` on a chart spanning `range` ([low, high]), Hz; the middle pitch for a flat chart. */
export function pitchOf(value, [low, high]) {
  const span = high - low;
  const x = span > 0 ? Math.min(1, Math.max(0, (value - low) / span)) : 0.5;
  return LOW_HZ * (HIGH_HZ / LOW_HZ) ** x;
}

/** The pan of time `t` on an axis from 0 to `tEnd`, -1 (left) to 1 (right). */
export function panOf(t, tEnd) {
  if (!(tEnd > 0)) return 0;
  return Math.min(1, Math.max(-1, (2 * t) / tEnd - 1));
}

/**
 * The times where a series (`t`, `y`) crosses zero, by linear interpolation between
 * the two samples of opposite sign around each crossing; values within ZERO_NOISE of
 * its largest magnitude are skipped.
 */
export function zeroCrossings(t, y) {
  const peak = y.reduce((m, v) => (Number.isFinite(v) ? Math.max(m, Math.abs(v)) : m), 0);
  const floor = ZERO_NOISE * peak;
  const out = [];
  let last = null; // the last sample of clear sign: [t, y]
  for (let i = 0; i < y.length; i += 1) {
    if (!Number.isFinite(y[i]) || Math.abs(y[i]) <= floor) continue;
    if (last && Math.sign(y[i]) !== Math.sign(last[1])) {
      out.push(last[0] + ((t[i] - last[0]) * last[1]) / (last[1] - y[i]));
    }
    last = [t[i], y[i]];
  }
  return out;
}

/**
 * The plan of a chart's sound played in `seconds` a series: {seconds (the whole),
 * series: [{name, start, end, tones: [{at, hz, pan}], clicks: [{at, pan}]}]}, all
 * times in s from the start of playing.
 */
export function audioPlan(sound, seconds = DEFAULT_SECONDS) {
  const tEnd = sound.t_end;
  const series = sound.series.map((s, k) => {
    const start = k * (seconds + GAP_SECONDS);
    const at = (t) => start + (tEnd > 0 ? (t / tEnd) * seconds : 0);
    return {
      name: s.name,
      start,
      end: start + seconds,
      tones: s.t.map((t, i) => ({ at: at(t), hz: pitchOf(s.y[i], sound.range), pan: panOf(t, tEnd) })),
      clicks: zeroCrossings(s.t, s.y).map((t) => ({ at: at(t), pan: panOf(t, tEnd) })),
    };
  });
  const last = series[series.length - 1];
  return { seconds: last ? last.end : 0, series };
}

/** What the live region says as a series starts: "tau1, N m, from -0.374 to 0.0678, 2 zero crossings". */
export function seriesWords(sound, s, plan) {
  const values = s.y.filter(Number.isFinite).map((v) => v / (s.scale || 1));
  const low = Math.min(...values);
  const high = Math.max(...values);
  const unit = sound.unit ? `, ${sound.unit}` : '';
  const n = plan.clicks.length;
  const crossings = n === 0 ? 'no zero crossing' : `${n} zero crossing${n === 1 ? '' : 's'}`;
  return `${s.name}${unit}, from ${sig3(low)} to ${sig3(high)}, ${crossings}`;
}
