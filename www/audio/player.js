// The audio trace's player: an audio plan (audio/map.js) as Web Audio nodes, a sine
// tone a series whose pitch and pan follow the plan's points and a short click at
// each zero crossing. The AudioContext is made on the first play, inside the
// listener's own action (a click or a key), never before.

/** The tone's loudness (0 to 1) and the click's. */
const TONE_GAIN = 0.18;
const CLICK_GAIN = 0.5;
/** The click's pitch, Hz, and length, s: short and above the tones. */
const CLICK_HZ = 2400;
const CLICK_SECONDS = 0.012;
/** Fade in and out of each tone, s (no crack at its ends). */
const FADE = 0.02;

/** A player: {prepare(), play(plan, onEnd), stop(), playing}. */
export function createPlayer() {
  let context = null;
  let nodes = [];
  let timer = null;
  let ending = null;

  function audio() {
    if (!context) {
      const Context = window.AudioContext || window.webkitAudioContext;
      context = new Context();
    }
    if (context.state === 'suspended') context.resume();
    return context;
  }

  function tone(ctx, s, t0) {
    const osc = ctx.createOscillator();
    const gain = ctx.createGain();
    const pan = ctx.createStereoPanner();
    osc.type = 'sine';
    osc.connect(gain).connect(pan).connect(ctx.destination);
    const first = s.tones[0];
    osc.frequency.setValueAtTime(first.hz, t0 + s.start);
    pan.pan.setValueAtTime(first.pan, t0 + s.start);
    for (const p of s.tones) {
      osc.frequency.linearRampToValueAtTime(p.hz, t0 + p.at);
      pan.pan.linearRampToValueAtTime(p.pan, t0 + p.at);
    }
    gain.gain.setValueAtTime(0, t0 + s.start);
    gain.gain.linearRampToValueAtTime(TONE_GAIN, t0 + s.start + FADE);
    gain.gain.setValueAtTime(TONE_GAIN, t0 + s.end - FADE);
    gain.gain.linearRampToValueAtTime(0, t0 + s.end);
    osc.start(t0 + s.start);
    osc.stop(t0 + s.end + FADE);
    nodes.push(osc);
  }

  function click(ctx, c, t0) {
    const osc = ctx.createOscillator();
    const gain = ctx.createGain();
    const pan = ctx.createStereoPanner();
    osc.type = 'square';
    osc.frequency.value = CLICK_HZ;
    pan.pan.value = c.pan;
    gain.gain.setValueAtTime(CLICK_GAIN, t0 + c.at);
    gain.gain.exponentialRampToValueAtTime(0.001, t0 + c.at + CLICK_SECONDS);
    osc.connect(gain).connect(pan).connect(ctx.destination);
    osc.start(t0 + c.at);
    osc.stop(t0 + c.at + CLICK_SECONDS);
    nodes.push(osc);
  }

  function stop() {
    for (const n of nodes) {
      try {
        n.stop();
      } catch {
        // Already stopped.
      }
      n.disconnect();
    }
    nodes = [];
    clearTimeout(timer);
    timer = null;
    const end = ending;
    ending = null;
    if (end) end();
  }

  return {
    /** Makes the audio ready: called within the listener's action (a click, a key). */
    prepare() {
      audio();
    },
    /** Plays `plan`; `onEnd()` runs once it ends or is stopped. A plan already playing is stopped first. */
    play(plan, onEnd) {
      stop();
      const ctx = audio();
      const t0 = ctx.currentTime + 0.05;
      for (const s of plan.series) {
        if (s.tones.length > 0) tone(ctx, s, t0);
        for (const c of s.clicks) click(ctx, c, t0);
      }
      ending = onEnd;
      timer = setTimeout(stop, (plan.seconds + 0.1) * 1000);
    },
    stop,
    get playing() {
      return ending !== null;
    },
  };
}
