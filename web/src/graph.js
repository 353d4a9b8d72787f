// The synthesized controller drawn as a graph: states in layers by breadth-first depth from the initial
// states, edges to successors, the current state highlighted.
const SVG = 'http://www.w3.org/2000/svg';

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

/** Layer (depth) of every state: BFS from the initial states; unreachable states go last. */
export function layerStates(controller) {
  const byId = new Map(controller.states.map((s) => [s.id, s]));
  const depth = new Map();
  const queue = [];
  for (const id of controller.initial) {
    if (byId.has(id) && !depth.has(id)) {
      depth.set(id, 0);
      queue.push(id);
    }
  }
  while (queue.length) {
    const id = queue.shift();
    for (const next of byId.get(id).successors) {
      if (byId.has(next) && !depth.has(next)) {
        depth.set(next, depth.get(id) + 1);
        queue.push(next);
      }
    }
  }
  let last = Math.max(-1, ...depth.values());
  for (const s of controller.states) if (!depth.has(s.id)) depth.set(s.id, ++last);
  return depth;
}

/** Short label of a state: the output propositions true in it (the actions it carries out). */
function stateLabel(controller, state) {
  if (state.label) return state.label;
  const outputs = new Set(controller.propositions.filter((p) => p.kind === 'output').map((p) => p.name));
  const acts = state.true.filter((p) => outputs.has(p));
  return acts.length ? acts.join(', ') : state.true.length ? state.true.join(', ') : '(none)';
}

export class ControllerGraph {
  constructor(host, detailHost) {
    this.host = host;
    this.detailHost = detailHost;
    this.nodes = new Map();
    this.current = null;
  }

  show(controller) {
    this.controller = controller;
    this.host.textContent = '';
    this.nodes.clear();
    this.current = null;
    if (!controller) return;
    const depth = layerStates(controller);
    const layers = [];
    for (const s of controller.states) (layers[depth.get(s.id)] ||= []).push(s);
    const W = 360;
    const rowH = 46;
    const nodeW = 150;
    const nodeH = 28;
    const pos = new Map();
    layers.forEach((row, d) => {
      row.forEach((s, k) => {
        const w = Math.min(nodeW, W / row.length - 8);
        const x = (W / row.length) * (k + 0.5);
        pos.set(s.id, [x, 22 + d * rowH, w]);
      });
    });
    const H = 22 + layers.length * rowH;
    const svg = el('svg', { viewBox: `0 0 ${W} ${H}`, width: '100%', class: 'controller-graph' }, this.host);
    const defs = el('defs', {}, svg);
    const marker = el('marker', { id: 'arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto-start-reverse' }, defs);
    el('path', { d: 'M 0 0 L 10 5 L 0 10 z', fill: '#555' }, marker);
    for (const s of controller.states) {
      const [x0, y0, w0] = pos.get(s.id);
      for (const next of s.successors) {
        if (!pos.has(next)) continue;
        const [x1, y1, w1] = pos.get(next);
        if (next === s.id) {
          el('path', { d: `M ${x0 + w0 / 2 - 8} ${y0 - 6} c 22 -16 22 28 0 12`, fill: 'none', stroke: '#999', 'marker-end': 'url(#arrow)' }, svg);
          continue;
        }
        const down = y1 > y0;
        const sy = y0 + (down ? nodeH / 2 : -nodeH / 2);
        const ey = y1 + (down ? -nodeH / 2 : nodeH / 2);
        const bend = down ? 0 : 60 + 10 * Math.abs(y1 - y0) / rowH;
        const d = bend === 0 ? `M ${x0} ${sy} L ${x1} ${ey}`
          : `M ${x0 - w0 / 2} ${y0} C ${x0 - w0 / 2 - bend} ${y0}, ${x1 - w1 / 2 - bend} ${y1}, ${x1 - w1 / 2} ${y1}`;
        el('path', { d, fill: 'none', stroke: '#555', 'marker-end': 'url(#arrow)' }, svg);
      }
    }
    for (const s of controller.states) {
      const [x, y, w] = pos.get(s.id);
      const g = el('g', { class: 'state', 'data-state': s.id, transform: `translate(${x - w / 2}, ${y - nodeH / 2})` }, svg);
      el('rect', { width: w, height: nodeH, rx: 6, ry: 6 }, g);
      const text = el('text', { x: w / 2, y: nodeH / 2 + 4, 'text-anchor': 'middle' }, g);
      const label = `${s.id}: ${stateLabel(controller, s)}`;
      const fit = Math.max(3, Math.floor(w / 6.2));
      text.textContent = label.length > fit ? `${label.slice(0, fit - 1)}…` : label;
      el('title', {}, g).textContent = `state ${s.id}${s.rank !== undefined ? ` (rank ${s.rank})` : ''}\ntrue: ${s.true.join(', ') || '—'}\nsuccessors: ${s.successors.join(', ')}`;
      if (controller.initial.includes(s.id)) g.classList.add('initial');
      this.nodes.set(s.id, g);
    }
  }

  /** Highlights state @p id (null: none) and shows its propositions. */
  highlight(id) {
    if (id === this.current) return;
    if (this.current !== null && this.nodes.has(this.current)) this.nodes.get(this.current).classList.remove('current');
    this.current = id;
    if (id !== null && this.nodes.has(id)) this.nodes.get(id).classList.add('current');
    const s = this.controller && this.controller.states.find((x) => x.id === id);
    if (!s) {
      this.detailHost.textContent = this.controller ? 'not running at this time' : '';
      return;
    }
    const inputs = new Set(this.controller.propositions.filter((p) => p.kind === 'input').map((p) => p.name));
    const sensed = s.true.filter((p) => inputs.has(p));
    const acts = s.true.filter((p) => !inputs.has(p));
    this.detailHost.textContent = `state ${s.id}: sensing ${sensed.join(', ') || 'nothing'}; doing ${acts.join(', ') || 'nothing'}; next ${s.successors.join(', ')}`;
  }
}
