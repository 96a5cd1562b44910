// The state in the URL: the hash written from the store (hash.js), at most once per
// 100 ms while a control moves and at the latest when the result is shown; once in
// `playFramesPerUrlWrite` frames while the animation plays, and when it pauses (the
// browser throttles history updates, and then drops hash changes, past about 200 in
// 10 s); while a pointer drags a slider, once the drag ends (a history write costs the
// main thread 4 ms, 17 ms on a 4x slower machine: more than the rest of an input's work).

import { encodeHash } from './hash.js';

/** The URL of the store's state: this page with the state's hash. */
export function urlOf(store) {
  const hash = encodeHash(store.state, store.ctx);
  return `${location.pathname}${location.search}${hash ? `#${hash}` : ''}`;
}

/** Keeps the store's state in the URL: {schedule(), flush(), settled(), flushAfterFrame()}. */
export function createUrlSync(store) {
  let timer = null;
  let afterFrame = false; // a write waits for the next frame (a drag's release)
  let played = 0; // frames played since the last write
  function flush() {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    const url = urlOf(store);
    if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
  }
  return {
    /** Writes the hash soon: in 100 ms, or after the frame that completes a round of
     * frames while playing; not while a drag goes on. */
    schedule() {
      if (store.playing) {
        played += 1;
        if (played < store.ctx.facts.playFramesPerUrlWrite) return;
        played = 0;
        if (timer !== null) clearTimeout(timer);
        timer = setTimeout(flush, 0);
        return;
      }
      if (timer === null && !store.dragging) timer = setTimeout(flush, 100);
    },
    /** Writes the hash now (before something reads the link). */
    flush,
    /**
     * The state settled: writes the hash now, unless a write already waits for the next
     * frame (the `change` and the result that follow a release would undo the wait).
     */
    settled() {
      if (!afterFrame) flush();
    },
    /** Writes the hash once the next frame is out (a drag's release: its frame first). */
    flushAfterFrame() {
      if (timer !== null) clearTimeout(timer);
      timer = null;
      if (afterFrame) return;
      afterFrame = true;
      requestAnimationFrame(() => {
        timer = setTimeout(() => { afterFrame = false; flush(); }, 0);
      });
    },
  };
}
