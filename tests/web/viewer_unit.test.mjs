// Unit tests of the viewer's log handling (web/src/log.js) and graph layout (web/src/graph.js), with
// node's own test runner: node --test tests/web/viewer_unit.test.mjs
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';
import { LogError, checkLog, decodeAll, decodeLayer, decodeRegions, parseText } from '../../web/src/log.js';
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
