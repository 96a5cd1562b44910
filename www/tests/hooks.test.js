// window.flexarm's lists keep only their newest entries (www/testing/hooks.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { KEEP, cappedList } from '../testing/hooks.js';

test('a capped list keeps its newest entries and no more', () => {
  const list = cappedList(5);
  for (let i = 0; i < 12; i += 1) assert.equal(list.push(i), Math.min(i + 1, 5));
  assert.deepEqual([...list], [7, 8, 9, 10, 11]);
  list.push(12, 13);
  assert.deepEqual([...list], [9, 10, 11, 12, 13]);
  list.length = 0;
  list.push('a');
  assert.deepEqual([...list], ['a'], 'emptied by length = 0, as the page tests do, and still capped');
  for (let i = 0; i < 10; i += 1) list.push(i);
  assert.equal(list.length, 5);
});

test("the page's lists hold a lesson's worth of inputs", () => {
  const list = cappedList();
  for (let i = 0; i < 3 * KEEP; i += 1) list.push(i);
  assert.equal(list.length, KEEP);
  assert.equal(list[0], 2 * KEEP);
  assert.ok(KEEP >= 1000, 'the benchmark reads a drag of 60 inputs, a page test a few hundred');
});
