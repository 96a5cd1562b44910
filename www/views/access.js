// The charts for readers who cannot see them, on the page's side: each result's
// descriptions on the canvases and the cursor's readout on the time slider, the
// tables of the charts whose switch is on (fetched again when the state settles),
// the audio trace of a time chart (its series fetched from the engine only when
// Listen is pressed), and what the one live region says when a drag ends or the
// animation pauses.

import { DEFAULT_SECONDS, LISTEN_SECONDS, audioPlan, seriesWords } from '../audio/map.js';
import { createPlayer } from '../audio/player.js';
import { createAnnouncer } from './announce.js';
import { createCharts } from './charts.js';
import { timeControls } from './time.js';
import { sig3 } from './text.js';

const byId = (id) => document.getElementById(id);

/** The page's side of the charts in words, tables and sound, over the page's `model()`
 * and the engine `client`. */
export function createAccess({ ctx, model, client }) {
  const announcer = createAnnouncer(byId('announcer'));
  const player = createPlayer();
  const speed = byId('listen-seconds');
  for (const s of LISTEN_SECONDS) speed.add(new Option(`${s} s`, String(s), s === DEFAULT_SECONDS, s === DEFAULT_SECONDS));
  let listening = null; // the chart being played
  let readout = null; // the cursor's values at the last described state

  async function fetchTable(index) {
    const table = await client.call('table', { state: model().state, index });
    // Null: a newer state replaced it; its described result fetches the table again.
    if (table && charts.openTables().includes(index)) charts.showTable(index, table);
  }

  function toggleTable(index, on) {
    charts.setCurrent(index);
    if (!on) {
      charts.hideTable(index);
      return;
    }
    charts.markTable(index);
    fetchTable(index).catch(() => {});
  }

  function stopListening() {
    const was = listening;
    listening = null;
    charts.listening(null);
    player.stop();
    return was !== null;
  }

  async function listen(index) {
    if (listening === index) {
      stopListening();
      return;
    }
    stopListening();
    charts.setCurrent(index);
    listening = index;
    charts.listening(index);
    // The sound starts within the listener's action: the audio is made ready now.
    player.prepare();
    const sound = await client.call('sound', { state: model().state, index });
    if (listening !== index) return;
    if (!sound || sound.series.length === 0) {
      stopListening();
      announcer.say('Nothing to listen to yet: this chart is still being computed.');
      return;
    }
    const seconds = Number(speed.value);
    const plan = audioPlan(sound, seconds);
    const [low, high] = sound.range;
    const each = plan.series.map((s, k) => seriesWords(sound, sound.series[k], s)).join('; then ');
    announcer.say(`Listening to ${sound.title}, ${seconds} s a series, pitch from low at ${sig3(low)} to high at ${sig3(high)}${sound.unit ? ` ${sound.unit}` : ''}, left to right in time: ${each}. Escape stops.`);
    player.play(plan, () => {
      if (listening === index) stopListening();
    });
  }

  const charts = createCharts(ctx, { onTable: toggleTable, onListen: (i) => { listen(i).catch(() => stopListening()); } });

  return {
    /** The view's charts (each switch and button named after its chart). */
    show: (state) => charts.show(state),
    /** A result of the newest state: its words where it has them, the open tables fetched again. */
    result(msg) {
      if (msg.error) {
        charts.refused(msg.error.message);
        return;
      }
      if (msg.descriptions) {
        charts.describe(msg.descriptions);
        readout = msg.readout;
        timeControls.showReadout(readout || null);
        for (const i of charts.openTables()) fetchTable(i).catch(() => {});
      } else if (msg.time !== undefined) {
        // Between settled states the slider says its time; the values come when it settles.
        timeControls.showReadout(null);
      }
    },
    /**
     * Says, through the live region, what a settled change did: 'chart' (a drag ended:
     * the chart the user works with in words) or 'time' (the cursor stopped: its values,
     * and the chart in words if it is not a time chart, as the beam and the scene follow it).
     */
    announce(what) {
      const i = charts.current();
      const { label, description } = charts.words(i);
      const chart = `${label}. ${description}`;
      if (what === 'time' && readout) {
        announcer.say(charts.isTime(model().state, i) ? readout : `${readout} ${chart}`);
      } else {
        announcer.say(chart);
      }
    },
    /** The `l` key: listens to the chart the user works with, or the view's first time chart. */
    listenKey() {
      const { state } = model();
      let i = charts.current();
      if (!charts.isTime(state, i)) i = charts.firstTime(state);
      if (i < 0) {
        announcer.say('No chart of this view is against time, so none can be listened to.');
        return;
      }
      listen(i).catch(() => stopListening());
    },
    /** Escape: stops the sound; whether one was playing. */
    stopListening() {
      const was = stopListening();
      if (was) announcer.say('Stopped listening.');
      return was;
    },
    /** Whether a chart is being played. */
    get listening() {
      return listening !== null;
    },
  };
}
