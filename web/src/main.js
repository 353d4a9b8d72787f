// rampart mission viewer: loads a mission log (docs/mission-log.md) and shows what the robot saw, decided
// and built. window.__rampart exposes the state for tests (tests/web/e2e.mjs).
import './style.css';
import { LogError, checkLog, controllerStateAt, decodeAll, findLog, parseText, scrubberTime, verdictSummary } from './log.js';
import { FEATURE_COLOURS, MissionScene, NO_REGION_COLOUR, REGION_COLOURS, sampleIndex } from './scene.js';
import { ControllerGraph } from './graph.js';

const $ = (id) => document.getElementById(id);

const KIND_LABELS = {
  controller_state: 'controller', action: 'action', behaviour: 'behaviour', reconfiguration: 'reconfiguration',
  perception: 'perception', structure_decision: 'decision', structure: 'structure', piece: 'piece', fault: 'fault',
  recovery: 'recovery', verdict: 'verdict', note: 'note',
};
// kinds whose entries start hidden (the filter boxes above the list turn any kind on or off)
const KINDS_OFF = new Set([]);

const hook = { status: 'loading', message: null };
window.__rampart = hook;

function showMessage(title, detail) {
  $('message-title').textContent = title;
  $('message-detail').textContent = detail;
  $('message').hidden = false;
  $('message').classList.add('error');
  document.body.dataset.status = 'error';
  hook.status = 'error';
  hook.message = `${title}: ${detail}`;
}

function fmtTime(t) {
  return `${t.toFixed(1)} s`;
}

class Viewer {
  constructor(log) {
    this.log = log;
    this.decoded = decodeAll(log);
    // the mission's span: the timeline, the events and the verdict (a log may have no timeline at all)
    this.t0 = Infinity;
    this.t1 = -Infinity;
    const span = (t) => {
      this.t0 = Math.min(this.t0, t);
      this.t1 = Math.max(this.t1, t);
    };
    for (const x of log.timeline) span(x.t_s);
    for (const e of log.events) span(e.t_s);
    if (log.verdict) span(log.verdict.t_s);
    if (!Number.isFinite(this.t0)) this.t0 = this.t1 = 0;
    this.time = this.t0;
    this.playing = false;
    this.selectedFeature = null;
    this.scene = new MissionScene($('canvas-host'), log, this.decoded);
    this.graph = new ControllerGraph($('graph'), $('state-detail'));
    this.setupHeader();
    this.setupViewControls();
    this.setupTimeline();
    this.setupControllers();
    this.setupPictures();
    this.setTime(this.t0);
    this.loop();
  }

  setupHeader() {
    $('mission-name').textContent = this.log.mission.name + (this.log.mission.seed !== undefined ? ` · seed ${this.log.mission.seed}` : '');
    const v = this.log.verdict;
    const verdict = $('verdict');
    if (v) {
      const summary = verdictSummary(v);
      verdict.textContent = summary.text;
      verdict.classList.add(v.outcome);
      // why it ended, as a small monospace tag (the planner's typed reason; absent from some logs)
      if (summary.code) {
        const tag = document.createElement('code');
        tag.className = 'end-code';
        tag.textContent = summary.code;
        tag.title = 'why the mission ended: the verdict\'s code (docs/mission-log.md, Verdict)';
        verdict.appendChild(tag);
      }
      // the world's check of the planner's claim: hover for each check and its measurement
      const wc = v.world_check;
      if (wc) {
        const mark = document.createElement('span');
        mark.className = `world-check ${wc.confirmed ? 'confirmed' : 'contradicted'}`;
        mark.textContent = wc.confirmed ? ' · world: confirmed' : ` · world: contradicts "${wc.claimed}"`;
        mark.title = wc.checks.map((c) => `${c.holds ? '✓' : '✗'} ${c.goal}: ${c.what}${c.detail ? ` — ${c.detail}` : ''}`)
          .concat(wc.unchecked.map((g) => `· ${g}: not checked`)).join('\n');
        verdict.appendChild(mark);
      }
      // the verdict against the world's stated answer (a generated world's expect:)
      const x = v.expectation;
      const falseVerdict = v.judgement === 'false_cannot' || v.judgement === 'false_completed';
      if (x || falseVerdict) {
        const mark = document.createElement('span');
        const label = { completed: 'completed, confirmed', confirmed_cannot: 'cannot, confirmed', false_cannot: 'false "cannot"',
          false_completed: 'false "completed"', expectation_wrong: 'the stated answer was wrong', cannot_unchecked: 'cannot, unchecked',
          failed: 'no verdict' }[v.judgement] || v.judgement;
        mark.className = `judgement ${falseVerdict ? 'false' : 'agrees'}`;
        mark.textContent = ` · against the world: ${label}`;
        if (x) mark.title = `the world: ${x.expect}${x.reason ? ` — ${x.reason}` : ''}`;
        verdict.appendChild(mark);
      }
    } else {
      verdict.textContent = 'no verdict';
    }
  }

  setupViewControls() {
    const select = $('map-select');
    const add = (value, text) => {
      const o = document.createElement('option');
      o.value = value;
      o.textContent = text;
      select.appendChild(o);
    };
    const robotMaps = this.log.maps.filter((m) => m.source === 'robot');
    if (this.log.world.map && this.decoded.maps.has(this.log.world.map)) add('world', 'world (ground truth)');
    if (robotMaps.length) add('robot-latest', "robot's fused map (at this time)");
    for (const m of this.log.maps) add(`map:${m.id}`, `${m.label || m.id} (t = ${m.t_s.toFixed(1)} s)`);
    select.addEventListener('change', () => this.refresh());
    $('colour-select').addEventListener('change', () => this.refresh());
    $('show-features').addEventListener('change', () => this.refresh());
    $('show-path').addEventListener('change', () => this.scene.setVisible('path', $('show-path').checked));
    $('show-objects').addEventListener('change', () => this.scene.setVisible('objects', $('show-objects').checked));
  }

  setupTimeline() {
    const scrub = $('scrubber');
    scrub.min = this.t0;
    scrub.max = this.t1;
    // any value: a fixed step (span / 2000) left the scrubber's end a rounding short of t1, one
    // sample before the last (the controller's final state was never shown)
    scrub.step = 'any';
    scrub.addEventListener('input', () => {
      this.playing = false;
      this.updatePlay();
      this.setTime(scrubberTime(scrub.value, this.t0, this.t1));
    });
    $('play').addEventListener('click', () => {
      if (!this.playing && this.time >= this.t1) this.setTime(this.t0);
      this.playing = !this.playing;
      this.updatePlay();
    });
    // marks under the scrubber for the moments that matter most; click one to jump there
    const span = this.t1 - this.t0 || 1;
    for (const e of this.log.events) {
      if (!['structure_decision', 'structure', 'fault', 'reconfiguration', 'verdict'].includes(e.kind)) continue;
      const tick = document.createElement('span');
      tick.className = `tick kind-${e.kind}`;
      tick.style.left = `${(100 * (e.t_s - this.t0)) / span}%`;
      tick.title = `${fmtTime(e.t_s)} ${e.summary}`;
      tick.addEventListener('click', () => {
        this.playing = false;
        this.updatePlay();
        this.setTime(e.t_s);
      });
      $('ticks').appendChild(tick);
    }
    // keys: space plays or pauses, left and right arrows step to the previous or next listed event
    document.addEventListener('keydown', (ev) => {
      const tag = ev.target && ev.target.tagName;
      if (tag === 'SELECT' || (tag === 'INPUT' && ev.target.type !== 'range')) return;
      if (ev.key === ' ') {
        ev.preventDefault();
        $('play').click();
      } else if (ev.key === 'ArrowRight' || ev.key === 'ArrowLeft') {
        ev.preventDefault();
        const forward = ev.key === 'ArrowRight';
        const shown = this.log.events.filter((e) => this.kindOn.get(e.kind));
        const next = forward ? shown.find((e) => e.t_s > this.time + 1e-6)
          : [...shown].reverse().find((e) => e.t_s < this.time - 1e-6);
        if (next) {
          this.playing = false;
          this.updatePlay();
          this.setTime(next.t_s);
        }
      }
    });
    const kinds = [...new Set(this.log.events.map((e) => e.kind))];
    this.kindOn = new Map(kinds.map((k) => [k, !KINDS_OFF.has(k)]));
    for (const k of kinds) {
      const label = document.createElement('label');
      label.className = `filter kind-${k}`;
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = this.kindOn.get(k);
      box.dataset.kind = k;
      box.addEventListener('change', () => {
        this.kindOn.set(k, box.checked);
        this.applyFilters();
        this.currentEvent = undefined;
        this.updateEvents();
      });
      label.append(box, ` ${KIND_LABELS[k] || k}`);
      $('filters').appendChild(label);
    }
    const list = $('events');
    this.items = this.log.events.map((e, i) => {
      const li = document.createElement('li');
      li.className = `event kind-${e.kind}`;
      li.dataset.kind = e.kind;
      li.dataset.t = e.t_s;
      li.dataset.index = i;
      if (e.phase) li.dataset.phase = e.phase;
      if (e.status) li.dataset.status = e.status;
      const time = document.createElement('span');
      time.className = 'time';
      time.textContent = fmtTime(e.t_s);
      const kind = document.createElement('span');
      kind.className = 'kind';
      kind.textContent = KIND_LABELS[e.kind] || e.kind;
      const text = document.createElement('span');
      text.className = 'summary';
      text.textContent = e.summary;
      li.append(time, kind, text);
      if (e.reason) li.title = e.reason;
      li.addEventListener('click', () => {
        this.playing = false;
        this.updatePlay();
        this.setTime(e.t_s);
        if (e.feature) this.selectedFeature = e.feature;
        this.refresh();
      });
      list.appendChild(li);
      return li;
    });
    this.applyFilters();
  }

  applyFilters() {
    this.log.events.forEach((e, i) => {
      this.items[i].hidden = !this.kindOn.get(e.kind);
    });
  }

  setupControllers() {
    const select = $('controller-select');
    for (const c of this.log.controllers) {
      const o = document.createElement('option');
      o.value = c.id;
      o.textContent = c.label ? `${c.id} — ${c.label}` : c.id;
      select.appendChild(o);
    }
    select.addEventListener('change', () => {
      this.graph.show(this.log.controllers.find((c) => c.id === select.value));
      this.refresh();
    });
    this.graph.show(this.log.controllers[0]);
  }

  setupPictures() {
    const pictures = this.log.pictures || [];
    $('pictures-panel').hidden = pictures.length === 0;
    for (const p of pictures) {
      const a = document.createElement('a');
      a.href = p.path;
      a.target = '_blank';
      a.className = 'picture';
      const img = document.createElement('img');
      img.src = p.path;
      img.alt = p.caption || p.path;
      img.loading = 'lazy';
      const cap = document.createElement('span');
      cap.textContent = `${p.t_s !== undefined ? `${fmtTime(p.t_s)} · ` : ''}${p.caption || p.path}`;
      a.append(img, cap);
      if (p.t_s !== undefined) {
        a.addEventListener('click', (ev) => {
          if (ev.ctrlKey || ev.metaKey) return;
          ev.preventDefault();
          this.setTime(p.t_s);
        });
      }
      $('pictures').appendChild(a);
    }
  }

  updatePlay() {
    $('play').textContent = this.playing ? '❚❚ pause' : '▶ play';
  }

  /** The characterization in force at time t (latest at or before t), else null. */
  characterizationAt(t) {
    let best = null;
    for (const c of this.decoded.chars) if (c.t_s <= t && (!best || c.t_s >= best.t_s)) best = c;
    return best;
  }

  mapFor(t) {
    const choice = $('map-select').value;
    const maps = this.decoded.maps;
    if (choice === 'world') return maps.get(this.log.world.map);
    if (choice.startsWith('map:')) return maps.get(choice.slice(4));
    // the robot's latest map at time t; before its first map, that first map
    const robot = [...maps.values()].filter((m) => m.source === 'robot').sort((a, b) => a.t_s - b.t_s);
    let best = robot[0] || null;
    for (const m of robot) if (m.t_s <= t) best = m;
    return best;
  }

  setTime(t) {
    this.time = Math.min(this.t1, Math.max(this.t0, t));
    $('scrubber').value = this.time;
    $('clock').textContent = `${fmtTime(this.time)} / ${fmtTime(this.t1)}`;
    const pose = this.scene.setTime(this.time);
    hook.time = this.time;
    hook.robot = pose ? { x: pose[0], y: pose[1], z: pose[2], yaw: pose[5] } : null;
    this.refresh();
  }

  refresh() {
    const t = this.time;
    const char = this.characterizationAt(t) || (this.decoded.chars.length && $('colour-select').value === 'regions' ? this.decoded.chars[0] : null);
    const map = this.mapFor(t);
    this.scene.setTerrain(map, char, $('colour-select').value);
    this.updateLegend(map, char, $('colour-select').value);
    this.scene.setFeatures(this.characterizationAt(t), $('show-features').checked, this.selectedFeature);
    this.updateFeatureList(this.characterizationAt(t));
    this.updateStatus();
    this.updateEvents();
    this.scene.render();
  }

  updateLegend(map, char, mode) {
    const key = `${map && map.id}|${char && char.id}|${mode}`;
    const host = $('legend');
    if (host.dataset.key === key) return;
    host.dataset.key = key;
    host.textContent = '';
    const hex = (c) => `#${c.toString(16).padStart(6, '0')}`;
    const row = (colour, text) => {
      const div = document.createElement('div');
      const sw = document.createElement('span');
      sw.className = 'swatch';
      sw.style.background = colour;
      div.append(sw, text);
      host.appendChild(div);
    };
    const title = document.createElement('div');
    title.textContent = map ? `terrain: ${map.label}` : 'no map';
    host.appendChild(title);
    if (mode === 'regions' && char) {
      for (const r of char.regions.regions) {
        row(r.traversable ? hex(REGION_COLOURS[r.id % REGION_COLOURS.length]) : hex(NO_REGION_COLOUR),
          `region ${r.id}${r.label ? ` (${r.label})` : ''}${r.traversable ? '' : ', not traversable'}`);
      }
      row(hex(NO_REGION_COLOUR), `no region (${char.id})`);
    } else if (this.scene.heightRange) {
      const div = document.createElement('div');
      const ramp = document.createElement('span');
      ramp.className = 'ramp';
      const [lo, hi] = this.scene.heightRange;
      div.append(`${lo.toFixed(2)} m`, ramp, `${hi.toFixed(2)} m`);
      host.appendChild(div);
    }
    const templates = new Set(this.decoded.chars.flatMap((c) => c.features.map((f) => f.template)));
    for (const t of templates) row(hex(FEATURE_COLOURS[t] || 0x9467bd), `${t} feature (arrow: its orientation)`);
    row('#d62728', 'path travelled (grey: still to come)');
    if (this.log.timeline.some((x) => x.believed_pose)) row('#1565c0', 'where the robot believed it was');
  }

  updateFeatureList(char) {
    const host = $('feature-list');
    const key = char ? char.id : '';
    if (host.dataset.key === key && host.dataset.sel === String(this.selectedFeature)) return;
    host.dataset.key = key;
    host.dataset.sel = String(this.selectedFeature);
    host.textContent = '';
    if (!char) {
      host.textContent = 'no characterization yet';
      return;
    }
    const head = document.createElement('div');
    head.textContent = `${char.id}: ${char.regions.regions.length} regions, ${char.features.length} features`;
    host.appendChild(head);
    for (const f of char.features) {
      const row = document.createElement('div');
      row.className = `feature${f.id === this.selectedFeature ? ' selected' : ''}`;
      const deg = (f.pose[2] * 180 / Math.PI).toFixed(0);
      row.textContent = `${f.id} ${f.template} at (${f.pose[0].toFixed(2)}, ${f.pose[1].toFixed(2)}) ${deg}° · regions ${f.regions[0]}→${f.regions[1]} · log P ${f.score.log_likelihood.toFixed(1)} > ${f.score.log_threshold.toFixed(1)}`;
      row.addEventListener('click', () => {
        this.selectedFeature = f.id === this.selectedFeature ? null : f.id;
        this.refresh();
      });
      host.appendChild(row);
    }
  }

  updateStatus() {
    const index = sampleIndex(this.log.timeline, this.time);
    const r = hook.robot;
    const s = index >= 0 ? this.log.timeline[index]
      : { configuration: '—', controllers: [], action: null, behaviour: null, carried: [], pieces: [] };
    this.sample = s;
    const rows = [
      ['time', fmtTime(this.time)],
      ['position', r ? `(${r.x.toFixed(2)}, ${r.y.toFixed(2)}, ${r.z.toFixed(2)}) m, ${(r.yaw * 180 / Math.PI).toFixed(0)}°` : 'no timeline in this log'],
      ['configuration', s.configuration],
      ['controllers', s.controllers.map((c) => `${c.controller}: ${c.state}`).join(' · ') || '—'],
      ['action', s.action || '—'],
      ['behaviour', s.behaviour || '—'],
      ['carrying', s.carried.join(', ') || 'nothing'],
      ['placed', s.pieces.filter((p) => p.state === 'placed').map((p) => p.id).join(', ') || 'nothing'],
      ['structures', this.structuresAt(this.time)],
    ];
    const dl = $('status');
    dl.textContent = '';
    for (const [k, v] of rows) {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = v;
      dd.dataset.field = k;
      dl.append(dt, dd);
    }
    const shown = this.graph.controller;
    const state = shown ? controllerStateAt(this.log, shown.id, this.time) : null;
    this.graph.highlight(state);
    hook.controllerState = state;
  }

  /** Each structure decided by time t, with its feature and whether it is placed yet. */
  structuresAt(t) {
    const parts = [];
    for (const st of this.log.structures) {
      if (st.t_decided_s !== undefined && st.t_decided_s > t) continue;
      const placed = st.t_placed_s !== undefined && st.t_placed_s <= t;
      parts.push(`${st.id} (${st.kind}${st.feature ? ` over ${st.feature}` : ''}, ${st.pieces.length} pieces, ${placed ? 'placed' : 'not placed'})`);
    }
    return parts.join('; ') || 'none yet';
  }

  updateEvents() {
    const events = this.log.events;
    const t = this.time + 1e-9;
    // events are in time order (docs/mission-log.md): the past ones are a prefix, found by bisection
    let lo = 0;
    let hi = events.length;
    if (this.eventsSorted === undefined) this.eventsSorted = events.every((e, i) => i === 0 || events[i - 1].t_s <= e.t_s);
    if (this.eventsSorted) {
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (events[mid].t_s <= t) lo = mid + 1;
        else hi = mid;
      }
    }
    const boundary = lo; // first event in the future
    let current = -1;
    if (this.eventsSorted) {
      for (let i = boundary - 1; i >= 0; --i) {
        if (this.kindOn.get(events[i].kind)) {
          current = i;
          break;
        }
      }
    } else {
      events.forEach((e, i) => {
        if (e.t_s <= t && this.kindOn.get(e.kind)) current = i;
      });
    }
    if (current === this.currentEvent && boundary === this.pastBoundary) return;
    if (this.currentEvent >= 0) this.items[this.currentEvent].classList.remove('current');
    this.currentEvent = current;
    if (this.eventsSorted) {
      // only the entries between the old and the new boundary change
      const from = Math.min(this.pastBoundary ?? 0, boundary);
      const to = Math.max(this.pastBoundary ?? events.length, boundary);
      for (let i = from; i < to; ++i) this.items[i].classList.toggle('past', i < boundary);
      this.pastBoundary = boundary;
    } else {
      events.forEach((e, i) => this.items[i].classList.toggle('past', e.t_s <= t));
    }
    if (current >= 0) {
      this.items[current].classList.add('current');
      this.items[current].scrollIntoView({ block: 'nearest' });
    }
  }

  loop() {
    let last = performance.now();
    const step = (now) => {
      const dt = (now - last) / 1000;
      last = now;
      if (this.playing) {
        const next = this.time + dt * Number($('speed').value);
        this.setTime(next);
        if (next >= this.t1) {
          this.playing = false;
          this.updatePlay();
        }
      }
      this.scene.draw();
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }
}

function start(log) {
  checkLog(log);
  const viewer = new Viewer(log);
  hook.viewer = viewer;
  hook.duration = viewer.t1 - viewer.t0;
  hook.t0 = viewer.t0;
  hook.t1 = viewer.t1;
  hook.setTime = (t) => viewer.setTime(t);
  hook.robotPosition = () => (hook.robot ? [hook.robot.x, hook.robot.y, hook.robot.z] : null);
  hook.status = 'ready';
  document.body.dataset.status = 'ready';
}

function fail(e) {
  if (e instanceof LogError) showMessage(e.title, e.detail);
  else showMessage('The viewer failed', e && e.message ? e.message : String(e));
  if (!(e instanceof LogError)) console.error(e); // a bug in the viewer, not a bad log
}

$('file-input').addEventListener('change', async (ev) => {
  const file = ev.target.files[0];
  if (!file) return;
  // a fresh page state is simplest: keep the text and reload with it in sessionStorage
  try {
    const text = await file.text();
    if (hook.status !== 'ready') {
      $('message').hidden = true;
      start(parseText(text, file.name));
      return;
    }
    sessionStorage.setItem('rampart-mission-text', text);
    sessionStorage.setItem('rampart-mission-name', file.name);
    location.reload();
  } catch (e) {
    fail(e);
  }
});

(async () => {
  try {
    const text = sessionStorage.getItem('rampart-mission-text');
    if (text !== null) {
      const name = sessionStorage.getItem('rampart-mission-name') || 'the chosen file';
      sessionStorage.removeItem('rampart-mission-text');
      sessionStorage.removeItem('rampart-mission-name');
      start(parseText(text, name));
      return;
    }
    const { log } = await findLog();
    start(log);
  } catch (e) {
    fail(e);
  }
})();
