// The page's one polite live region for what the charts say: a chart's description
// when a drag ends, the cursor's values when the animation pauses, what is being
// listened to. Batched: of several messages in quick succession only the last is
// spoken, once, after a short pause, never one per chart or per input.

/** How long a message waits for a newer one before it is written, ms. */
export const ANNOUNCE_DELAY_MS = 350;

/** The announcer over the live region `region` (role status): {say(text)}. */
export function createAnnouncer(region) {
  let timer = null;
  return {
    /** Says `text` politely once the page has been quiet for ANNOUNCE_DELAY_MS. */
    say(text) {
      clearTimeout(timer);
      timer = setTimeout(() => {
        // The same text again is spoken again: clear the region, then write it.
        if (region.textContent === text) region.textContent = '';
        requestAnimationFrame(() => { region.textContent = text; });
      }, ANNOUNCE_DELAY_MS);
    },
  };
}
