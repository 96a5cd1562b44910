// The time controls: the cursor's slider (a sample index) with the time it stands
// for and, for a screen reader, the charts' values there; and the Play button.

import { writeText } from './text.js';

const byId = (id) => document.getElementById(id);

export const timeControls = {
  /** The cursor at sample `t` of `samples`. */
  show(t, samples) {
    const time = byId('time');
    const max = String(Math.max(0, samples - 1));
    if (time.max !== max) time.max = max;
    if (time.value !== String(t)) time.value = String(t);
  },
  /** The time of the cursor's sample, s. */
  showTime(seconds) {
    writeText(byId('time-value'), `${seconds.toFixed(2)} s`);
  },
  /**
   * What the slider says to a screen reader: the values of the charts at the cursor
   * (`readout`, once the time settles), else its time.
   */
  showReadout(readout) {
    const text = readout || `t = ${byId('time-value').textContent}`;
    const time = byId('time');
    if (time.getAttribute('aria-valuetext') !== text) time.setAttribute('aria-valuetext', text);
  },
  /** The Play button as playing or paused. */
  showPlaying(on) {
    const play = byId('play');
    play.textContent = on ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', String(on));
  },
  /** The slider's sample index. */
  value: () => Number(byId('time').value),
};
