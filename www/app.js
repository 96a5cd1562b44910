// flexarm page: the entry module, which only composes. It starts the engine (a Web
// Worker that computes and draws: engine/), builds the views from the tables Rust
// exports (views/), the controller whose `dispatch` is the one way the model changes
// (controller.js, state/update.js), and binds the inputs to messages (wire.js).

import { createController } from './controller.js';
import { startEngine } from './engine/client.js';
import { createPlayback } from './playback.js';
import { watchSizes } from './sizes.js';
import { attach, installHooks, mark, noteEvent } from './testing/hooks.js';
import { collectErrors, showBanner } from './views/errors.js';
import { makeContext } from './state/state.js';
import { buildLater, buildViews } from './views/build.js';
import { showFailed } from './views/status.js';
import { wire } from './wire.js';

/**
 * After the next frame (its rendering included), so that each step of building the page
 * is a frame of its own and none runs long; at most 100 ms later where no frame comes
 * (a page opened in a background tab draws none).
 */
const nextFrame = () => new Promise((resolve) => {
  requestAnimationFrame(() => setTimeout(resolve, 0));
  setTimeout(resolve, 100);
});

async function main(hooks) {
  mark(hooks, 'script');
  const canvases = [...document.querySelectorAll('#plots canvas')];
  const root = globalThis.FLEXARM_OFFLINE ? null : new URL('./', import.meta.url);
  const client = await startEngine({ root, canvases, useWorker: new URLSearchParams(location.search).get('worker') !== '0' });
  mark(hooks, 'engine');
  const ctx = makeContext(client.tables);
  const controller = createController({ ctx, client, hooks });
  const views = await buildViews({ controller, client, nextFrame });
  const playback = createPlayback(controller.model, controller.dispatch);
  controller.follow(playback.follow);
  wire({ controller, playback, canvases: () => client.canvases });
  attach(hooks, { ...views.hooks, model: controller.model, client });
  const sizes = watchSizes(controller.model, () => client.canvases, controller.dispatch);
  client.listen((msg) => { noteEvent(hooks, msg); controller.events[msg.type](msg); }, () => { views.relabel(); sizes.watch(); });
  await nextFrame();
  controller.dispatch({ type: 'start', hash: location.hash });
  sizes.watch(); // the first sizes send the state
  buildLater(ctx, hooks);
}

const hooks = installHooks();
collectErrors(hooks.errors);
main(hooks).catch((e) => {
  hooks.errors.push(String(e));
  showFailed();
  showBanner(`flexarm could not start: ${e && e.message ? e.message : e}`);
});
