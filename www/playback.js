// The animation: Play moves the time cursor through the motion and the hold in real
// time (a full pass takes duration + dwell seconds), one `time` message per animation
// frame while the model is playing; it starts when the user presses Play, or with a
// lesson's play=1 once its first plots are shown (state/update.js), never otherwise;
// a pause settles the state (the charts' words and the cursor's values are asked for).

/** The animation over `model()` and `dispatch`: {toggle(), follow(model, prev)}. */
export function createPlayback(model, dispatch) {
  let lastFrame = null; // the previous frame's time, ms

  function frame(now) {
    const { playing, state, samples } = model();
    if (!playing) return;
    if (lastFrame !== null) {
      const { duration, dwell } = state.params;
      const advance = Math.max(1, Math.round(((now - lastFrame) / 1000 / (duration + dwell)) * (samples - 1)));
      dispatch({ type: 'time', t: (state.t + advance) % samples });
    }
    lastFrame = now;
    requestAnimationFrame(frame);
  }

  return {
    /** Play or Pause. */
    toggle: () => dispatch({ type: 'play', on: !model().playing }),
    /** A new model: the frames start when it starts playing. */
    follow(next, prev) {
      if (next.playing && !prev.playing) {
        lastFrame = null;
        requestAnimationFrame(frame);
      }
    },
  };
}
