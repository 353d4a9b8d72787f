// End-to-end test of the mission viewer in Debian's Chromium, headless, driven by playwright-core.
//
//   node tests/web/e2e.mjs --rampart BIN --viewer DIR --work WORKDIR
//
// DIR is a viewer directory (index.html, assets/, mission.json, mission.js) of an Experiment II mission.
// Served with `rampart view DIR --port 0` and opened from file://, the page must load without console
// errors, list the bridge's assembly, placing and crossing in that order, jump to an entry when it is
// clicked, show the robot in the goal zone at the end, highlight the controller's current state, draw a
// 3D view that is not blank, and play. Broken copies of DIR (no log, a truncated log, another version) must
// show a clear message. Prints "N passed, M failed".
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import zlib from 'node:zlib';

const here = path.dirname(fileURLToPath(import.meta.url));
const source = path.resolve(here, '..', '..');
const require = createRequire(path.join(source, 'web', 'package.json'));
const { chromium } = require('playwright-core');

const CHROMIUM = '/usr/bin/chromium';
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

function args() {
  const out = {};
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) out[argv[i].replace(/^--/, '')] = argv[i + 1];
  for (const k of ['rampart', 'viewer', 'work']) {
    if (!out[k]) throw new Error(`usage: e2e.mjs --rampart BIN --viewer DIR --work WORKDIR (missing --${k})`);
  }
  return out;
}

// --- a tiny PNG decoder (8-bit RGB/RGBA, not interlaced: what Chromium writes) -------------------
export function decodePng(buffer) {
  let pos = 8;
  let width = 0;
  let height = 0;
  let colourType = 0;
  const idat = [];
  while (pos < buffer.length) {
    const len = buffer.readUInt32BE(pos);
    const type = buffer.toString('ascii', pos + 4, pos + 8);
    const data = buffer.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error('unsupported PNG (bit depth or interlace)');
      colourType = data[9];
    } else if (type === 'IDAT') {
      idat.push(data);
    }
    pos += 12 + len;
  }
  const channels = colourType === 6 ? 4 : colourType === 2 ? 3 : 0;
  if (!channels) throw new Error(`unsupported PNG colour type ${colourType}`);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    for (let x = 0; x < stride; ++x) {
      const v = raw[y * (stride + 1) + 1 + x];
      const a = x >= channels ? pixels[y * stride + x - channels] : 0;
      const b = y > 0 ? pixels[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? pixels[(y - 1) * stride + x - channels] : 0;
      let p;
      if (filter === 0) p = v;
      else if (filter === 1) p = v + a;
      else if (filter === 2) p = v + b;
      else if (filter === 3) p = v + ((a + b) >> 1);
      else {
        const e = a + b - c;
        const pa = Math.abs(e - a);
        const pb = Math.abs(e - b);
        const pc = Math.abs(e - c);
        p = v + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
      }
      pixels[y * stride + x] = p & 0xff;
    }
  }
  return { width, height, channels, pixels };
}

function colourStats(png) {
  const counts = new Map();
  for (let i = 0; i < png.pixels.length; i += png.channels) {
    const key = (png.pixels[i] << 16) | (png.pixels[i + 1] << 8) | png.pixels[i + 2];
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const total = png.width * png.height;
  const top = Math.max(...counts.values());
  return { distinct: counts.size, dominantShare: top / total };
}

// --- rampart view ---------------------------------------------------------------------------------
function serve(rampart, dir) {
  return new Promise((resolve, reject) => {
    const child = spawn(rampart, ['view', dir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    const timer = setTimeout(() => reject(new Error(`rampart view printed no address in 15 s: ${out}${err}`)), 15000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) {
        clearTimeout(timer);
        resolve({
          url: m[0],
          stop: () => new Promise((done) => {
            child.on('exit', (code, signal) => done({ code, signal, out }));
            child.kill('SIGINT');
          }),
        });
      }
    });
    child.stderr.on('data', (d) => { err += d; });
    child.on('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`rampart view exited (${code}) before serving: ${out}${err}`));
    });
  });
}

// --- test bookkeeping -------------------------------------------------------------------------------
let passed = 0;
let failed = 0;
function check(cond, what, detail = '') {
  if (cond) {
    passed += 1;
    console.log(`ok   ${what}`);
  } else {
    failed += 1;
    console.log(`FAIL ${what}${detail ? `: ${detail}` : ''}`);
  }
}

async function openPage(context, url) {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.__rampart && window.__rampart.status !== 'loading', null, { timeout: 30000 });
  return { page, errors };
}

function goalZone(log) {
  return log.world.objects.find((o) => o.kind === 'goal_zone');
}

function insideGoal(pos, goal) {
  const [gx, gy, gz, , , yaw] = goal.pose;
  const dx = pos[0] - gx;
  const dy = pos[1] - gy;
  const u = Math.cos(yaw) * dx + Math.sin(yaw) * dy;
  const v = -Math.sin(yaw) * dx + Math.cos(yaw) * dy;
  return Math.abs(u) <= goal.size_m[0] / 2 && Math.abs(v) <= goal.size_m[1] / 2 && Math.abs(pos[2] - gz) < 0.03;
}

async function checkGoodPage(context, url, log, work, label) {
  const { page, errors } = await openPage(context, url);
  const status = await page.evaluate(() => [window.__rampart.status, window.__rampart.message]);
  check(status[0] === 'ready', `${label}: the viewer is ready`, String(status[1]));
  if (status[0] !== 'ready') {
    await page.close();
    return;
  }
  await page.waitForTimeout(300);
  check(errors.length === 0, `${label}: no console error`, errors.join(' | '));
  const entries = await page.$$eval('#events li', (lis) => lis.map((li) => ({
    kind: li.dataset.kind, phase: li.dataset.phase, t: Number(li.dataset.t), hidden: li.hidden, text: li.textContent,
  })));
  const find = (kind, phase) => entries.findIndex((e) => e.kind === kind && e.phase === phase && !e.hidden);
  const decided = entries.findIndex((e) => e.kind === 'structure_decision' && !e.hidden);
  const assembled = find('structure', 'assembled');
  const placed = find('structure', 'placed');
  const crossed = find('structure', 'crossed');
  check(entries.length === log.events.length, `${label}: the timeline lists every event`, `${entries.length} of ${log.events.length}`);
  check(decided >= 0 && assembled > decided && placed > assembled && crossed > placed,
    `${label}: the timeline lists the decision, the bridge's assembly, its placing and the crossing in order`,
    `indices ${decided}, ${assembled}, ${placed}, ${crossed}`);
  if (log.verdict && log.verdict.world_check) {
    const shownVerdict = await page.locator('#verdict').innerText();
    const expected = log.verdict.world_check.confirmed ? /world: confirmed/ : /world: contradicts/;
    check(expected.test(shownVerdict), `${label}: the header shows the world's check of the verdict`, shownVerdict);
  }
  if (log.verdict && log.verdict.code) {
    const tags = await page.$$eval('#verdict .end-code', (els) => els.map((el) => el.textContent));
    check(tags.length === 1 && tags[0] === log.verdict.code, `${label}: the header shows the verdict's code`, JSON.stringify(tags));
  }
  if (log.verdict && log.verdict.expectation) {
    const shownVerdict = await page.locator('#verdict').innerText();
    check(/against the world: /.test(shownVerdict), `${label}: the header shows the verdict against the world's stated answer`, shownVerdict);
  }
  check(entries.some((e) => e.kind === 'controller_state') && entries.some((e) => e.kind === 'action'),
    `${label}: the timeline lists controller states and actions`);

  if (placed >= 0) {
    await page.locator('#events li').nth(placed).click();
    const t = await page.evaluate(() => window.__rampart.time);
    check(Math.abs(t - entries[placed].t) < 1e-6, `${label}: clicking the placing entry jumps to its time`, `${t} vs ${entries[placed].t}`);
    const current = await page.$eval('#events li.current', (li) => Number(li.dataset.t));
    check(Math.abs(current - entries[placed].t) < 1e-6, `${label}: the entry at that time is highlighted`);
  }

  // the right arrow key steps to the next listed event
  await page.locator('#events li').nth(0).click();
  await page.keyboard.press('ArrowRight');
  const stepped = await page.evaluate(() => window.__rampart.time);
  const nextT = entries.map((e) => e.t).find((t) => t > entries[0].t + 1e-6);
  check(nextT !== undefined && Math.abs(stepped - nextT) < 1e-6, `${label}: the right arrow steps to the next event`, `${stepped} vs ${nextT}`);

  const max = await page.$eval('#scrubber', (s) => s.max);
  await page.locator('#scrubber').fill(String(max));
  const end = await page.evaluate(() => [window.__rampart.time, window.__rampart.robotPosition(), window.__rampart.t1]);
  check(end[0] === end[2], `${label}: scrubbed to the end, the time is the mission's end`, `${end[0]} vs ${end[2]}`);
  const goal = goalZone(log);
  check(goal && insideGoal(end[1], goal), `${label}: scrubbed to the end, the robot is in the goal zone on the goal table`,
    `robot at ${end[1].map((v) => v.toFixed(3)).join(', ')}; goal ${goal ? goal.pose.slice(0, 3).join(', ') : 'none'}`);
  const last = log.timeline[log.timeline.length - 1];
  const shown = await page.$eval('#controller-select', (s) => s.value);
  const running = last.controllers.find((c) => c.controller === shown);
  const highlighted = await page.$$eval('#graph .state.current', (g) => g.map((x) => Number(x.dataset.state)));
  check(running ? highlighted.length === 1 && highlighted[0] === running.state : highlighted.length === 0,
    `${label}: the controller graph highlights the current state`, `highlighted ${highlighted}, expected ${running && running.state}`);

  // the 3D view: a screenshot with many colours, none covering nearly all of it
  const shotPath = path.join(work, `${label.replace(/\W+/g, '-')}-3d.png`);
  await page.locator('#canvas-host').screenshot({ path: shotPath });
  const stats = colourStats(decodePng(fs.readFileSync(shotPath)));
  check(stats.distinct >= 200 && stats.dominantShare < 0.9, `${label}: the 3D view is not blank`,
    `${stats.distinct} colours, the commonest covers ${(100 * stats.dominantShare).toFixed(1)} %`);
  await page.screenshot({ path: path.join(work, `${label.replace(/\W+/g, '-')}-page.png`) });

  // play from the start
  await page.locator('#scrubber').fill(String(log.timeline[0].t_s));
  await page.locator('#play').click();
  await page.waitForTimeout(800);
  await page.locator('#play').click();
  const played = await page.evaluate(() => window.__rampart.time);
  check(played > log.timeline[0].t_s, `${label}: play advances mission time`, `time ${played}`);
  check(errors.length === 0, `${label}: still no console error after using it`, errors.join(' | '));
  await page.close();
}

async function checkBadPage(context, url, pattern, label) {
  const { page } = await openPage(context, url);
  const status = await page.evaluate(() => window.__rampart.status);
  const visible = await page.locator('#message').isVisible();
  const text = visible ? await page.locator('#message').innerText() : '';
  check(status === 'error' && visible && pattern.test(text), `${label}: the page shows a clear message`,
    `status ${status}, message "${text.replace(/\s+/g, ' ')}"`);
  await page.close();
}

function makeBadCopies(viewer, work) {
  const copy = (name) => {
    const dir = path.join(work, name);
    fs.rmSync(dir, { recursive: true, force: true });
    fs.cpSync(viewer, dir, { recursive: true });
    return dir;
  };
  const missing = copy('bad-missing');
  fs.rmSync(path.join(missing, 'mission.js'));
  fs.rmSync(path.join(missing, 'mission.json'));
  const truncated = copy('bad-truncated');
  for (const f of ['mission.js', 'mission.json']) {
    const p = path.join(truncated, f);
    const text = fs.readFileSync(p, 'utf8');
    fs.writeFileSync(p, text.slice(0, Math.floor(text.length / 2)));
  }
  const version = copy('bad-version');
  const log = JSON.parse(fs.readFileSync(path.join(viewer, 'mission.json'), 'utf8'));
  log.version = 99;
  fs.writeFileSync(path.join(version, 'mission.json'), JSON.stringify(log));
  fs.writeFileSync(path.join(version, 'mission.js'), `window.RAMPART_MISSION = ${JSON.stringify(log)};\n`);
  const empty = copy('no-timeline');
  const short = { ...log, version: 1, timeline: [], verdict: { outcome: 'failed', reason: 'setup: the robot did not start', t_s: 0, category: 'setup' } };
  fs.writeFileSync(path.join(empty, 'mission.json'), JSON.stringify(short));
  fs.writeFileSync(path.join(empty, 'mission.js'), `window.RAMPART_MISSION = ${JSON.stringify(short)};\n`);
  return [
    [missing, /No mission log found/, 'missing log'],
    [truncated, /truncated/i, 'truncated log'],
    [version, /Unsupported mission log version[\s\S]*version 99/, 'wrong version'],
  ];
}

async function main() {
  const a = args();
  if (!fs.existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: scripts/install-deps.sh installs Debian's chromium`);
  const log = JSON.parse(fs.readFileSync(path.join(a.viewer, 'mission.json'), 'utf8'));
  const bad = makeBadCopies(a.viewer, a.work);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'rampart-e2e-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM, headless: true, args: FLAGS, viewport: { width: 1400, height: 900 },
  });
  try {
    const server = await serve(a.rampart, a.viewer);
    await checkGoodPage(context, server.url, log, a.work, 'served');
    const stopped = await server.stop();
    check(stopped.code === 0 && /stopped/.test(stopped.out), 'rampart view stops cleanly on Ctrl-C', JSON.stringify(stopped));
    await checkGoodPage(context, pathToFileURL(path.join(a.viewer, 'index.html')).href, log, a.work, 'file');
    // a mission that ended before the robot moved: no timeline, but its events and verdict are shown
    {
      const { page, errors } = await openPage(context, pathToFileURL(path.join(a.work, 'no-timeline', 'index.html')).href);
      const state = await page.evaluate(() => [window.__rampart.status, window.__rampart.robotPosition()]);
      const listed = await page.$$eval('#events li', (lis) => lis.length);
      const verdict = await page.locator('#verdict').innerText();
      check(state[0] === 'ready' && state[1] === null && listed === log.events.length && /setup/.test(verdict) && errors.length === 0,
        'file, no timeline: the events and the verdict are shown without errors', `${state} ${listed} "${verdict}" ${errors.join(' | ')}`);
      // its verdict has no code: no tag
      const tags = await page.$$eval('#verdict .end-code', (els) => els.length);
      check(tags === 0, 'file, a verdict without a code: no code tag', `${tags} tags`);
      await page.close();
    }
    for (const [dir, pattern, label] of bad) {
      const s = await serve(a.rampart, dir);
      await checkBadPage(context, s.url, pattern, `served, ${label}`);
      await s.stop();
      await checkBadPage(context, pathToFileURL(path.join(dir, 'index.html')).href, pattern, `file, ${label}`);
    }
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => {
  console.log(`FAIL e2e: ${e.stack || e}`);
  console.log(`${passed} passed, ${failed + 1} failed`);
  process.exit(1);
});
