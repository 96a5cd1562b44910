// The exports of a lesson (lesson/mask.js, lesson/caption.js) and the pasted links of
// the offline file (views/classroom.js hashOfPasted is a pure function of the text).
import assert from 'node:assert/strict';
import test from 'node:test';

import { decodeHash } from '../state/hash.js';
import { captionOf } from '../lesson/caption.js';
import { encodeMystery } from '../lesson/grammar.js';
import { maskCsv, maskJson, maskNote } from '../lesson/mask.js';
import { ctx, flexarm } from './context.js';

test('the JSON export leaves the mystery parameter out and says so; the rest is as written', () => {
  const sim = flexarm.simulate({ ...ctx.defaults, ks: 37.3 });
  const json = sim.toJson();
  sim.free();
  assert.equal(maskJson(json, undefined), json);
  const masked = maskJson(json, 'ks');
  const back = JSON.parse(masked);
  assert.equal('ks' in back.params, false);
  assert.equal(back.mystery, maskNote('ks'));
  assert.equal(back.params.ei2, ctx.defaults.ei2);
  assert.ok(!masked.includes('37.3'), 'the value is nowhere in the text');
  // Everything before the params is the solver's text, byte for byte.
  const at = json.lastIndexOf('"params":');
  assert.equal(masked.slice(0, at), json.slice(0, at));
  const pivot = JSON.parse(maskJson(json, 'surface.pivot[1]'));
  assert.deepEqual(pivot.params.surface.pivot, [ctx.defaults.surface.pivot[0], null]);
  assert.equal(JSON.parse(maskJson(json, 'surface.alpha_end')).params.surface.alpha_end, undefined);
  assert.throws(() => maskJson('{"t":[1]}', 'ks'), /no params/);
});

test("with EI the mystery, the JSON export leaves out the natural frequencies, which give EI in one formula", () => {
  const sim = flexarm.simulate({ ...ctx.defaults, ei2: 3.7 });
  const json = sim.toJson();
  const omega = JSON.parse(json).omega;
  sim.free();
  const hides = ctx.mysteries.find((m) => m.key === 'ei2');
  assert.deepEqual(hides.json, ['omega']);
  const masked = maskJson(json, 'ei2', hides.json);
  const back = JSON.parse(masked);
  assert.equal('omega' in back, false);
  assert.equal('ei2' in back.params, false);
  // omega_1 = (pi / l2)^2 sqrt(EI / rho2): that number is nowhere in the text.
  const { l2, rho2 } = ctx.defaults;
  const omega1 = (Math.PI / l2) ** 2 * Math.sqrt(3.7 / rho2);
  assert.ok(Math.abs(omega[0] - omega1) < 1e-9 * omega1, `${omega[0]} and ${omega1}`);
  assert.ok(!masked.includes(String(omega[0]).slice(0, 8)), 'omega_1 is nowhere in the text');
  assert.deepEqual(Object.keys(back).filter((k) => k !== 'mystery'), Object.keys(JSON.parse(json)).filter((k) => k !== 'omega'));
});

test('the CSV export, which holds no params, says the mystery parameter is left out', () => {
  assert.equal(maskCsv('a,b\n1,2\n', undefined), 'a,b\n1,2\n');
  assert.equal(maskCsv('a,b\n', 'ks'), `# ${maskNote('ks')}\na,b\n`);
});

test('a chart caption names the changed parameters with units and the link, never the mystery', () => {
  const { state } = decodeHash(`#ks=20&surface.alpha_end=140&joint_profile=gaussian&mystery=${encodeMystery('ei2', '1.3')}`, ctx);
  const caption = captionOf(ctx, state, 'Contact force against time', 'https://x.org/#a');
  assert.match(caption, /^Contact force against time\. flexarm, parameters that differ from the defaults: /);
  assert.match(caption, /Contact stiffness ks 20 N\/m/);
  assert.match(caption, /Surface angle at end 140 °/);
  assert.match(caption, /Joint motion profile gaussian/);
  assert.match(caption, /Link: https:\/\/x\.org\/#a$/);
  assert.ok(!caption.includes('EI') && !caption.includes('1.3'), caption);
  const plain = captionOf(ctx, decodeHash('', ctx).state, 'Beam shape', 'u');
  assert.equal(plain, 'Beam shape. flexarm, the default parameters. Link: u');
});

test('Open a link takes a whole link, a hash with or without #, and nothing else', async () => {
  const { hashOfPasted } = await import('../views/classroom.js');
  assert.equal(hashOfPasted('  https://x.org/flexarm/index.html#ks=20&lock=ks \n'), 'ks=20&lock=ks');
  assert.equal(hashOfPasted('file:///home/a/flexarm-offline.html#view=sweep'), 'view=sweep');
  assert.equal(hashOfPasted('#ks=5'), 'ks=5');
  assert.equal(hashOfPasted('ks=5&exp=modes'), 'ks=5&exp=modes');
  assert.equal(hashOfPasted('https://x.org/flexarm/'), '', 'a link without a hash opens the defaults');
});
