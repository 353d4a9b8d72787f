// Loading, checking and decoding a rampart mission log (docs/mission-log.md, format version 1).

export const FORMAT = 'rampart-mission';
export const VERSION = 1;

/** A problem with the log that the page shows to the user instead of a view. */
export class LogError extends Error {
  constructor(title, detail) {
    super(`${title}: ${detail}`);
    this.title = title;
    this.detail = detail;
  }
}

/**
 * Finds the log: ?log=URL (served pages only), else window.RAMPART_MISSION set by mission.js, else
 * mission.json beside the page (served pages only; file:// pages cannot fetch).
 * Returns {log, source}. Throws LogError with a message for the page.
 */
export async function findLog(win = window) {
  const params = new URLSearchParams(win.location.search);
  const fromFile = win.location.protocol === 'file:';
  const url = params.get('log');
  if (url) {
    if (fromFile) {
      throw new LogError('Cannot load the mission log',
        `?log=${url} needs the page to be served (rampart view DIR); a page opened from the file system reads mission.js.`);
    }
    return { log: parseText(await fetchText(url), url), source: url };
  }
  if (win.RAMPART_MISSION !== undefined) return { log: win.RAMPART_MISSION, source: 'mission.js' };
  if (win.RAMPART_MISSION_SCRIPT_ERROR || (win.RAMPART_MISSION_LOADED && !win.RAMPART_MISSION_LOAD_FAILED)) {
    // the script was there but did not define the log: it is cut short or damaged
    const why = win.RAMPART_MISSION_SCRIPT_ERROR ? ` (${win.RAMPART_MISSION_SCRIPT_ERROR})` : '';
    throw new LogError('The mission log is truncated or corrupt',
      `mission.js did not define the mission${why}. Write the directory again with \`rampart view DIR --log mission.json\` or re-run the mission.`);
  }
  if (!fromFile) {
    let text;
    try {
      text = await fetchText('mission.json');
    } catch (e) {
      throw new LogError('No mission log found',
        'neither mission.js nor mission.json is in this directory. Write it with `rampart run … --out DIR` or `rampart view DIR --log FILE`, or open a log with “Open log…”.');
    }
    return { log: parseText(text, 'mission.json'), source: 'mission.json' };
  }
  throw new LogError('No mission log found',
    'mission.js is missing beside index.html. Write the directory with `rampart run … --out DIR` or `rampart view DIR --log FILE`, or open a log with “Open log…”.');
}

async function fetchText(url) {
  const response = await fetch(url, { cache: 'no-store' });
  if (!response.ok) throw new LogError('No mission log found', `${url}: HTTP ${response.status}`);
  return response.text();
}

/** Parses JSON text with a message that says what is wrong. */
export function parseText(text, name) {
  if (!text || !text.trim()) throw new LogError('The mission log is empty', `${name} has no content.`);
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new LogError('The mission log is truncated or not valid JSON', `${name}: ${e.message}`);
  }
}

function need(cond, where, what) {
  if (!cond) throw new LogError('The mission log is malformed', `${where}: ${what}`);
}

/** Checks the format, the version and the parts the viewer needs; returns the log. */
export function checkLog(log) {
  need(log && typeof log === 'object' && !Array.isArray(log), 'log', 'expected a JSON object');
  if (log.format !== FORMAT) {
    throw new LogError('Not a rampart mission log',
      `the "format" field is ${JSON.stringify(log.format)}, expected "${FORMAT}".`);
  }
  if (log.version !== VERSION) {
    throw new LogError('Unsupported mission log version',
      `this log is version ${JSON.stringify(log.version)}; this viewer reads version ${VERSION}. Use the viewer written with the log (rampart view DIR).`);
  }
  for (const key of ['maps', 'characterizations', 'controllers', 'structures', 'timeline', 'events', 'pieces']) {
    need(Array.isArray(log[key]), key, 'expected an array');
  }
  need(log.world && Array.isArray(log.world.objects), 'world.objects', 'expected an array');
  need(log.robot && Array.isArray(log.robot.modules), 'robot.modules', 'expected an array');
  let last = -Infinity;
  log.timeline.forEach((s, i) => {
    need(typeof s.t_s === 'number' && s.t_s >= last, `timeline[${i}].t_s`, 'times must be numbers that never decrease');
    need(isPose3(s.pose), `timeline[${i}].pose`, 'expected [x, y, z, roll, pitch, yaw]');
    need(Array.isArray(s.modules) && Array.isArray(s.pieces), `timeline[${i}]`, 'expected modules and pieces arrays');
    last = s.t_s;
  });
  log.events.forEach((e, i) => {
    need(typeof e.t_s === 'number' && typeof e.kind === 'string', `events[${i}]`, 'expected t_s and kind');
  });
  return log;
}

function isPose3(p) {
  return Array.isArray(p) && p.length === 6 && p.every((v) => typeof v === 'number');
}

function bytesOf(b64, where) {
  let bin;
  try {
    bin = atob(b64);
  } catch (e) {
    throw new LogError('The mission log is malformed', `${where}: data is not base64`);
  }
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

/** Decodes an encoded layer to a Float32Array of n values (NaN unknown). */
export function decodeLayer(layer, n, where) {
  need(layer && typeof layer.data === 'string', where, 'expected {encoding, data}');
  const bytes = bytesOf(layer.data, where);
  const view = new DataView(bytes.buffer);
  const out = new Float32Array(n);
  if (layer.encoding === 'float32le') {
    need(bytes.length === 4 * n, where, `expected ${4 * n} bytes of float32, got ${bytes.length}`);
    for (let i = 0; i < n; ++i) out[i] = view.getFloat32(4 * i, true);
  } else if (layer.encoding === 'uint16le') {
    need(bytes.length === 2 * n, where, `expected ${2 * n} bytes of uint16, got ${bytes.length}`);
    for (let i = 0; i < n; ++i) {
      const q = view.getUint16(2 * i, true);
      out[i] = q === 0 ? NaN : layer.offset + (q - 1) * layer.scale;
    }
  } else {
    need(false, where, `unknown encoding ${JSON.stringify(layer.encoding)}`);
  }
  return out;
}

/** Decodes an int32le region-id array of n cells. */
export function decodeRegions(regions, n, where) {
  need(regions && regions.encoding === 'int32le', where, 'expected encoding int32le');
  const bytes = bytesOf(regions.data, where);
  need(bytes.length === 4 * n, where, `expected ${4 * n} bytes of int32, got ${bytes.length}`);
  const view = new DataView(bytes.buffer);
  const out = new Int32Array(n);
  for (let i = 0; i < n; ++i) out[i] = view.getInt32(4 * i, true);
  return out;
}

/** A decoded map: {id, source, t_s, label, nx, ny, res, ox, oy, heights, heightAt(x, y)}. */
export function decodeMap(m, index) {
  const where = `maps[${index}] (${m && m.id})`;
  need(m && m.grid && Array.isArray(m.grid.size), where, 'expected a grid with a size');
  const [nx, ny] = m.grid.size;
  const res = m.grid.resolution_m;
  const [ox, oy] = m.grid.origin_m;
  need(nx >= 0 && ny >= 0 && res > 0, where, 'bad size or resolution');
  const heights = decodeLayer(m.grid.heights, nx * ny, `${where}.grid.heights`);
  return {
    id: m.id, source: m.source, t_s: m.t_s, label: m.label || m.id, nx, ny, res, ox, oy, heights,
    cellAt(x, y) {
      const ix = Math.floor((x - ox) / res);
      const iy = Math.floor((y - oy) / res);
      return ix >= 0 && iy >= 0 && ix < nx && iy < ny ? iy * nx + ix : -1;
    },
  };
}

/** Decodes every map and characterization once; returns {maps: Map(id → map), chars: [...]}. */
export function decodeAll(log) {
  const maps = new Map();
  log.maps.forEach((m, i) => maps.set(m.id, decodeMap(m, i)));
  const chars = log.characterizations.map((c, i) => {
    const map = maps.get(c.map);
    need(map, `characterizations[${i}].map`, `no map with id ${JSON.stringify(c.map)}`);
    const ids = decodeRegions(c.regions, map.nx * map.ny, `characterizations[${i}].regions`);
    return { ...c, mapData: map, regionIds: ids };
  });
  return { maps, chars };
}

/**
 * The state of controller @p id at mission time @p t, or null when it is not running then. Two parts
 * of the log say it: the last timeline sample at or before t (its controllers[] lists what runs; a
 * controller it does not list is not running) and the last controller_state event of that controller
 * at or before t. The later of the two wins, the event on a tie: an event is the moment of the change,
 * while samples come at a steady rate and may lag it (or, taken at the same instant, precede it).
 */
export function controllerStateAt(log, id, t) {
  const tl = log.timeline || [];
  // the last sample with t_s <= t (samples are in time order)
  let lo = 0;
  let hi = tl.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (tl[mid].t_s <= t) lo = mid + 1;
    else hi = mid;
  }
  let state = null;
  let at = -Infinity;
  if (lo > 0) {
    const running = (tl[lo - 1].controllers || []).find((c) => c.controller === id);
    state = running ? running.state : null;
    at = tl[lo - 1].t_s;
  }
  const events = log.events || [];
  for (let i = events.length - 1; i >= 0; --i) {
    const e = events[i];
    if (e.kind !== 'controller_state' || e.controller !== id || e.t_s > t) continue;
    if (e.t_s >= at) state = e.state;
    break;
  }
  return state;
}

/**
 * The mission time a scrubber position @p value (the range input's value, a string or number) stands
 * for. A range input keeps its value to about 15 significant digits, so its end can fall a hair short
 * of the last event's time t1 (269.650000000027 for 269.65000000002703) and miss what happened then:
 * values within a microsecond of either end are that end.
 */
export function scrubberTime(value, t0, t1) {
  const t = Number(value);
  const eps = 1e-6 * Math.max(1, Math.abs(t0), Math.abs(t1));
  if (!(t > t0 + eps)) return t0;
  if (t >= t1 - eps) return t1;
  return t;
}

/**
 * What the header shows of a verdict: its text (outcome, category, reason) and its code — why the mission
 * ended, the planner's EndReason name (docs/mission-log.md, Verdict) — or null when the verdict has no
 * `code` (the field is optional) or it is not a non-empty string.
 */
export function verdictSummary(v) {
  const outcome = typeof v.outcome === 'string' ? v.outcome.replace('_', ' ') : String(v.outcome);
  const text = `${outcome}${v.category ? ` (${v.category})` : ''} — ${v.reason}`;
  const code = typeof v.code === 'string' && v.code !== '' ? v.code : null;
  return { text, code };
}
