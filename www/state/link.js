// The state in the URL: the hash written from the model (hash.js), at most once per
// 100 ms while a control moves and at the latest when the result is shown; once in
// `playFramesPerUrlWrite` frames while the animation plays, and when it pauses (the
// browser throttles history updates, and then drops hash changes, past about 200 in
// 10 s); while a pointer drags a slider, once the drag ends (a history write costs the
// main thread 4 ms, 17 ms on a 4x slower machine: more than the rest of an input's work).

import { encodeHash } from './hash.js';

/** This page's URL with `hash` (the part after `#`, none when empty). */
const withHash = (hash) => `${location.pathname}${location.search}${hash ? `#${hash}` : ''}`;

/**
 * Keeps the state of `model()` (state/update.js) in the URL, as its `url` asks:
 * {soon(), now(), settled(), 'after-frame'(), push(hash)}.
 */
export function createLink(model) {
  let timer = null;
  let afterFrame = false; // a write waits for the next frame (a drag's release)
  let played = 0; // frames played since the last write
  function flush() {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    const { state, ctx } = model();
    const url = withHash(encodeHash(state, ctx));
    if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
  }
  return {
    /** Writes the hash soon: in 100 ms, or after the frame that completes a round of
     * frames while playing; not while a drag goes on. */
    soon() {
      const { playing, drag, ctx } = model();
      if (playing) {
        played += 1;
        if (played < ctx.facts.playFramesPerUrlWrite) return;
        played = 0;
        if (timer !== null) clearTimeout(timer);
        timer = setTimeout(flush, 0);
        return;
      }
      if (timer === null && drag === null) timer = setTimeout(flush, 100);
    },
    /** Writes the hash now (before something reads the link). */
    now: flush,
    /**
     * The state settled: writes the hash now, unless a write already waits for the next
     * frame (the `change` and the result that follow a release would undo the wait).
     */
    settled() {
      if (!afterFrame) flush();
    },
    /** Writes the hash once the next frame is out (a drag's release: its frame first). */
    'after-frame'() {
      if (timer !== null) clearTimeout(timer);
      timer = null;
      if (afterFrame) return;
      afterFrame = true;
      requestAnimationFrame(() => {
        timer = setTimeout(() => { afterFrame = false; flush(); }, 0);
      });
    },
    /**
     * A link opened within the page (a menu's choice, a pasted link): a new entry of
     * the history (Back returns), before its state is loaded. Not through a
     * `hashchange`, which comes a task later: the `change` event of the menu chosen
     * settles the state before it, and writing the URL then would put the old state
     * back in place of the link.
     */
    push(hash) {
      if (location.hash.slice(1) !== hash) history.pushState(null, '', withHash(hash));
    },
  };
}
