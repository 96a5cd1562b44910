// The animation: Play moves the time cursor through the motion and the hold in real
// time (a full pass takes duration + dwell seconds), one state per animation frame;
// it starts only when the user presses Play (never by itself), and a pause settles
// the state (the charts' words and the cursor's values are asked for then).

import { timeControls } from './views/time.js';

/** Playback of the store's run through `controller`: {toggle()}. */
export function createPlayback(store, controller) {
  let lastFrame = null; // the previous frame's time, ms

  function frame(now) {
    if (!store.playing) return;
    if (lastFrame !== null) {
      const { duration, dwell } = store.state.params;
      const advance = Math.max(1, Math.round(((now - lastFrame) / 1000 / (duration + dwell)) * (store.samples - 1)));
      const t = (store.state.t + advance) % store.samples;
      timeControls.show(t, store.samples);
      controller.moveTime(t);
    }
    lastFrame = now;
    requestAnimationFrame(frame);
  }

  function setPlaying(on) {
    store.setPlaying(on);
    timeControls.showPlaying(on);
    lastFrame = null;
    if (on) {
      requestAnimationFrame(frame);
    } else {
      controller.flushUrl();
      controller.settle('time');
    }
  }

  return {
    toggle: () => setPlaying(!store.playing),
  };
}
