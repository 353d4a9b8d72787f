// Unit tests of the viewer's log handling (web/src/log.js) and graph layout (web/src/graph.js), with
// node's own test runner: node --test tests/web/viewer_unit.test.mjs
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';
import { LogError, checkLog, controllerStateAt, decodeAll, decodeLayer, decodeRegions, parseText, scrubberTime, verdictSummary } from '../../web/src/log.js';
import { layerStates } from '../../web/src/graph.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const fixture = path.join(here, '..', '..', 'web', 'fixtures', 'experiment2-handmade.json');
const load = () => JSON.parse(fs.readFileSync(fixture, 'utf8'));

const b64 = (bytes) => Buffer.from(bytes).toString('base64');

test('float32 layers decode exactly, NaN stays unknown', () => {
  const values = new Float32Array([0.75, NaN, -0.125]);
  const out = decodeLayer({ encoding: 'float32le', data: b64(new Uint8Array(values.buffer)) }, 3, 'x');
  assert.equal(out[0], 0.75);
  assert.ok(Number.isNaN(out[1]));
  assert.equal(out[2], -0.125);
});

test('uint16 layers: q = 0 is unknown, else offset + (q - 1) * scale', () => {
  const q = new Uint16Array([0, 1, 3]);
  const out = decodeLayer({ encoding: 'uint16le', offset: 0.5, scale: 0.25, data: b64(new Uint8Array(q.buffer)) }, 3, 'x');
  assert.ok(Number.isNaN(out[0]));
  assert.equal(out[1], 0.5);
  assert.equal(out[2], 1.0);
});

test('a layer of the wrong length names where and what', () => {
  assert.throws(() => decodeLayer({ encoding: 'float32le', data: b64([1, 2, 3]) }, 2, 'maps[0].grid.heights'),
    (e) => e instanceof LogError && /maps\[0\]\.grid\.heights: expected 8 bytes of float32, got 3/.test(e.detail));
  assert.throws(() => decodeLayer({ encoding: 'png', data: '' }, 0, 'm'), /unknown encoding "png"/);
});

test('region layers are int32 with -1 for no region', () => {
  const ids = new Int32Array([-1, 0, 7]);
  assert.deepEqual([...decodeRegions({ encoding: 'int32le', data: b64(new Uint8Array(ids.buffer)) }, 3, 'r')], [-1, 0, 7]);
});

test('the hand-made log checks and decodes', () => {
  const log = checkLog(load());
  const { maps, chars } = decodeAll(log);
  const world = maps.get('world');
  assert.equal(world.nx * world.ny, world.heights.length);
  // a cell on the left table (x = 0.45, y = 0.40) is at the table's height, one in the gap at the floor's
  assert.ok(Math.abs(world.heights[world.cellAt(0.45, 0.40)] - 0.75) < 1e-4);
  assert.ok(Math.abs(world.heights[world.cellAt(0.98, 0.40)]) < 1e-4);
  assert.equal(world.cellAt(-5, 0), -1);
  assert.equal(chars.length, 1);
  assert.equal(chars[0].regionIds[chars[0].mapData.cellAt(0.45, 0.40)], 0);
  assert.equal(chars[0].regionIds[chars[0].mapData.cellAt(1.5, 0.40)], 1);
});

test('wrong format, wrong version, truncated text and bad timelines are refused with a message', () => {
  assert.throws(() => checkLog({ ...load(), version: 2 }),
    (e) => e.title === 'Unsupported mission log version' && /version 2; this viewer reads version 1/.test(e.detail));
  assert.throws(() => checkLog({ format: 'geojson' }), (e) => e.title === 'Not a rampart mission log');
  assert.throws(() => checkLog([]), (e) => /expected a JSON object/.test(e.detail));
  const text = fs.readFileSync(fixture, 'utf8');
  assert.throws(() => parseText(text.slice(0, 1000), 'mission.json'),
    (e) => e.title === 'The mission log is truncated or not valid JSON' && /^mission\.json: /.test(e.detail));
  assert.throws(() => parseText('  ', 'mission.json'), (e) => e.title === 'The mission log is empty');
  const log = load();
  log.timeline[5].t_s = -1;
  assert.throws(() => checkLog(log), (e) => /timeline\[5\]\.t_s: times must be numbers that never decrease/.test(e.detail));
  // a mission that ended before the robot moved has no timeline: still a log to show
  assert.doesNotThrow(() => checkLog({ ...load(), timeline: [] }));
});

test('controller states are layered by breadth-first depth; unreachable ones come last', () => {
  const depth = layerStates({
    initial: [0],
    states: [{ id: 0, successors: [1, 2] }, { id: 1, successors: [3] }, { id: 2, successors: [3] },
      { id: 3, successors: [3, 0] }, { id: 9, successors: [] }],
  });
  assert.deepEqual([0, 1, 2, 3, 9].map((id) => depth.get(id)), [0, 1, 1, 2, 3]);
});

// Experiment II, seed 1, as rampart wrote it before samples followed every change: the task controller
// moved to state 2 at 314.65 s; the samples around it said state 1 (314.4 s) and state 2 only one
// second later. The viewer highlighted state 1 at the end of the scrubber.
const realRunTail = () => ({
  timeline: [
    { t_s: 313.9, controllers: [{ controller: 'task', state: 1 }] },
    { t_s: 314.4, controllers: [{ controller: 'task', state: 1 }] },
    { t_s: 315.65, controllers: [{ controller: 'task', state: 2 }] },
  ],
  events: [
    { t_s: 11.2, kind: 'controller_state', controller: 'task', state: 1 },
    { t_s: 314.65, kind: 'behaviour', behaviour: 'drive' },
    { t_s: 314.65, kind: 'controller_state', controller: 'task', state: 2 },
    { t_s: 314.65, kind: 'verdict' },
  ],
});

test('the controller state at a time is the latest of the last sample and the last state event', () => {
  const log = realRunTail();
  assert.equal(controllerStateAt(log, 'task', 314.5), 1); // the sample at 314.4 s; no change since
  assert.equal(controllerStateAt(log, 'task', 314.65), 2); // the event: the change itself
  assert.equal(controllerStateAt(log, 'task', 315.0), 2); // after the event, before the next sample
  assert.equal(controllerStateAt(log, 'task', 315.65), 2); // the last sample
  assert.equal(controllerStateAt(log, 'task', 1e9), 2);
  assert.equal(controllerStateAt(log, 'task', 0), null); // before anything says it runs
  assert.equal(controllerStateAt(log, 'assembly-0', 315.0), null); // never running
});

test('a sample later than the last state event decides, also that a controller stopped', () => {
  const log = {
    timeline: [
      { t_s: 10, controllers: [{ controller: 'task', state: 1 }, { controller: 'plan', state: 4 }] },
      { t_s: 20, controllers: [{ controller: 'task', state: 1 }] },
    ],
    events: [{ t_s: 12, kind: 'controller_state', controller: 'plan', state: 5 }],
  };
  assert.equal(controllerStateAt(log, 'plan', 11), 4);
  assert.equal(controllerStateAt(log, 'plan', 15), 5);
  assert.equal(controllerStateAt(log, 'plan', 20), null); // the assembly plan ended
  assert.equal(controllerStateAt({ timeline: [], events: log.events }, 'plan', 13), 5); // no timeline
});

test('in the hand-made log the highlighted state follows every controller_state event', () => {
  const log = load();
  for (const e of log.events.filter((x) => x.kind === 'controller_state')) {
    assert.equal(controllerStateAt(log, e.controller, e.t_s), e.state, `event at ${e.t_s} s`);
  }
});

test('the scrubber at its end is the mission end, though the input keeps fewer digits', () => {
  const t1 = 269.65000000002703; // Experiment II seed 1: the last controller_state and the verdict
  assert.equal(scrubberTime('269.650000000027', 0, t1), t1); // what Chromium's range input gives back
  assert.equal(scrubberTime(String(t1), 0, t1), t1);
  assert.equal(scrubberTime('1e-12', 0, t1), 0);
  assert.equal(scrubberTime('134.5', 0, t1), 134.5);
  assert.equal(scrubberTime('269.6', 0, t1), 269.6); // 50 ms before the end is not the end
  assert.equal(scrubberTime('nonsense', 0, t1), 0);
  const log = realRunTail();
  log.events[2].t_s = t1;
  assert.equal(controllerStateAt(log, 'task', scrubberTime('269.650000000027', 0, t1)), 2);
});

test('the header shows the verdict\'s text and its code; a verdict without a code has none', () => {
  const failed = { outcome: 'failed', reason: 'climbing the ledge failed', t_s: 212.5, category: 'perception', code: 'climb_failed' };
  assert.deepEqual(verdictSummary(failed), { text: 'failed (perception) — climbing the ledge failed', code: 'climb_failed' });
  assert.deepEqual(verdictSummary({ outcome: 'cannot_complete', reason: 'no site fits', t_s: 3, code: 'no_site' }),
    { text: 'cannot complete — no site fits', code: 'no_site' });
  // a log without `code` (the hand-made fixture's verdict has none), or with an empty or non-string one
  const old = load().verdict;
  assert.equal(old.code, undefined);
  assert.deepEqual(verdictSummary(old), { text: 'completed (success) — reached the pink goal zone on the right table', code: null });
  assert.equal(verdictSummary({ ...failed, code: '' }).code, null);
  assert.equal(verdictSummary({ ...failed, code: 7 }).code, null);
  assert.equal(verdictSummary({ ...failed, code: null }).code, null);
});
