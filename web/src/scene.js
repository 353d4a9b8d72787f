// The 3D view: terrain from an elevation map, regions, features, world objects, the robot's path, its modules
// and the blocks and wedges, all in the world frame (metres, z up) as the mission log states them.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { LogError } from './log.js';

const MODULE_COLOURS = [0xf28e2b, 0x4e79a7, 0x59a14f, 0xe15759, 0xb07aa1, 0x76b7b2, 0xedc948, 0xff9da7];
export const REGION_COLOURS = [0x4e79a7, 0x59a14f, 0xedc948, 0xb07aa1, 0x76b7b2, 0xf28e2b, 0x9c755f, 0xff9da7];
export const NO_REGION_COLOUR = 0x8c8c91;
export const FEATURE_COLOURS = { gap: 0xe15759, ledge: 0x17becf };

/** Index of the last sample whose time is <= t (0 if t is before the first). */
export function sampleIndex(timeline, t) {
  if (timeline.length === 0) return -1;
  let lo = 0;
  let hi = timeline.length - 1;
  if (t <= timeline[0].t_s) return 0;
  if (t >= timeline[hi].t_s) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (timeline[mid].t_s <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

function lerpAngle(a, b, f) {
  let d = b - a;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return a + d * f;
}

/** Pose [x, y, z, roll, pitch, yaw] between two poses. */
export function lerpPose(p, q, f) {
  return [
    p[0] + (q[0] - p[0]) * f, p[1] + (q[1] - p[1]) * f, p[2] + (q[2] - p[2]) * f,
    lerpAngle(p[3], q[3], f), lerpAngle(p[4], q[4], f), lerpAngle(p[5], q[5], f),
  ];
}

function applyPose(object, pose) {
  object.position.set(pose[0], pose[1], pose[2]);
  // R = Rz(yaw) Ry(pitch) Rx(roll): three's 'ZYX' order applies x first, then y, then z
  object.rotation.set(pose[3], pose[4], pose[5], 'ZYX');
}

function heightColour(h, lo, hi, out) {
  const stops = [[0.0, [0.23, 0.30, 0.55]], [0.35, [0.29, 0.58, 0.60]], [0.7, [0.72, 0.78, 0.42]], [1.0, [0.93, 0.85, 0.65]]];
  const f = hi > lo ? Math.min(1, Math.max(0, (h - lo) / (hi - lo))) : 0.5;
  for (let i = 1; i < stops.length; ++i) {
    if (f <= stops[i][0]) {
      const [f0, c0] = stops[i - 1];
      const [f1, c1] = stops[i];
      const u = (f - f0) / (f1 - f0);
      out.setRGB(c0[0] + (c1[0] - c0[0]) * u, c0[1] + (c1[1] - c0[1]) * u, c0[2] + (c1[2] - c0[2]) * u);
      return out;
    }
  }
  return out;
}

function wedgeGeometry(size) {
  const [sx, sy, sz] = size;
  const shape = new THREE.Shape();
  shape.moveTo(-sx / 2, 0);
  shape.lineTo(sx / 2, 0);
  shape.lineTo(sx / 2, sz);
  shape.closePath();
  const g = new THREE.ExtrudeGeometry(shape, { depth: sy, bevelEnabled: false });
  g.rotateX(Math.PI / 2); // shape y (height) -> world z; extrusion -> -y
  g.translate(0, sy / 2, 0);
  return g;
}

export class MissionScene {
  constructor(host, log, decoded) {
    this.log = log;
    this.decoded = decoded;
    this.host = host;
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (e) {
      throw new LogError('The 3D view cannot start', `WebGL is not available in this browser (${e.message}).`);
    }
    this.renderer = renderer;
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    host.appendChild(renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe6ee);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, renderer.domElement);
    this.controls.enableDamping = false;
    // draw only when something changed: a software-rendered page (no GPU) stays idle between changes
    this.dirty = true;
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(-1, -2, 4);
    this.scene.add(sun);

    this.terrainGroup = new THREE.Group();
    this.featureGroup = new THREE.Group();
    this.objectGroup = new THREE.Group();
    this.pathGroup = new THREE.Group();
    this.robotGroup = new THREE.Group();
    this.pieceGroup = new THREE.Group();
    for (const g of [this.terrainGroup, this.featureGroup, this.objectGroup, this.pathGroup, this.robotGroup, this.pieceGroup]) {
      this.scene.add(g);
    }
    this.buildObjects();
    this.buildPath();
    this.buildRobot();
    this.buildBody();
    this.buildBelief();
    this.buildPieces();
    this.frame();
    this.resize();
    new ResizeObserver(() => this.resize()).observe(host);
    this.terrainKey = null;
    this.featureKey = null;
  }

  resize() {
    const w = Math.max(1, this.host.clientWidth);
    const h = Math.max(1, this.host.clientHeight);
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  /** Marks the view for drawing at the next animation frame. */
  render() {
    this.dirty = true;
  }

  /** Draws if anything changed since the last draw. */
  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
  }

  /**
   * Points the camera at where the mission happens: the robot's path, the pieces, the goal zone and the
   * tables (not walls or the floor, which can be much larger), else the world map's extent.
   */
  frame() {
    const box = new THREE.Box3();
    for (const s of this.log.timeline) box.expandByPoint(new THREE.Vector3(s.pose[0], s.pose[1], s.pose[2]));
    if (this.log.timeline.length) {
      for (const p of this.log.timeline[0].pieces) box.expandByPoint(new THREE.Vector3(p.pose[0], p.pose[1], p.pose[2]));
    }
    for (const o of this.log.world.objects) {
      if (o.kind !== 'goal_zone' && o.kind !== 'table' && o.kind !== 'desk' && o.kind !== 'label') continue;
      box.expandByPoint(new THREE.Vector3(o.pose[0] - o.size_m[0] / 2, o.pose[1] - o.size_m[1] / 2, o.pose[2]));
      box.expandByPoint(new THREE.Vector3(o.pose[0] + o.size_m[0] / 2, o.pose[1] + o.size_m[1] / 2, o.pose[2] + o.size_m[2]));
    }
    if (box.isEmpty()) {
      const first = this.decoded.maps.get(this.log.world.map) || this.decoded.maps.values().next().value;
      if (first) {
        box.expandByPoint(new THREE.Vector3(first.ox, first.oy, 0));
        box.expandByPoint(new THREE.Vector3(first.ox + first.nx * first.res, first.oy + first.ny * first.res, 0));
      } else {
        box.expandByPoint(new THREE.Vector3(0, 0, 0));
      }
    }
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3());
    const span = Math.max(size.x, size.y, 0.5);
    // look at the surface the robot drives on, not half-way down the tables' legs
    if (this.log.timeline.length) {
      centre.z = this.log.timeline.reduce((sum, x) => sum + x.pose[2], 0) / this.log.timeline.length;
    }
    this.controls.target.copy(centre);
    this.camera.position.set(centre.x - 0.1 * span, centre.y - 0.7 * span, centre.z + 0.55 * span);
    this.camera.near = span / 500;
    this.camera.far = span * 50;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  /** Shows @p map coloured by height or by the regions of @p char (null for height). */
  setTerrain(map, char, colourMode) {
    const key = `${map && map.id}|${char && char.id}|${colourMode}`;
    if (key === this.terrainKey) return;
    this.terrainKey = key;
    this.terrainGroup.clear();
    this.heightRange = null;
    if (!map) return;
    const { nx, ny, res, ox, oy, heights } = map;
    const positions = new Float32Array(nx * ny * 3);
    const colours = new Float32Array(nx * ny * 3);
    let lo = Infinity;
    let hi = -Infinity;
    for (const h of heights) {
      if (Number.isFinite(h)) {
        lo = Math.min(lo, h);
        hi = Math.max(hi, h);
      }
    }
    this.heightRange = [lo, hi];
    const c = new THREE.Color();
    const regionsByCell = char && colourMode === 'regions' ? char : null;
    const traversable = new Map();
    if (regionsByCell) for (const r of char.regions.regions) traversable.set(r.id, r.traversable);
    for (let iy = 0; iy < ny; ++iy) {
      for (let ix = 0; ix < nx; ++ix) {
        const i = iy * nx + ix;
        const x = ox + (ix + 0.5) * res;
        const y = oy + (iy + 0.5) * res;
        const h = heights[i];
        positions[3 * i] = x;
        positions[3 * i + 1] = y;
        positions[3 * i + 2] = Number.isFinite(h) ? h : 0;
        if (regionsByCell) {
          const cell = char.mapData.cellAt(x, y);
          const rid = cell >= 0 ? char.regionIds[cell] : -1;
          if (rid >= 0 && traversable.get(rid) !== false) c.setHex(REGION_COLOURS[rid % REGION_COLOURS.length]);
          else c.setHex(NO_REGION_COLOUR);
        } else {
          heightColour(h, lo, hi, c);
        }
        colours[3 * i] = c.r;
        colours[3 * i + 1] = c.g;
        colours[3 * i + 2] = c.b;
      }
    }
    const index = new Uint32Array(6 * Math.max(0, nx - 1) * Math.max(0, ny - 1));
    let n = 0;
    const known = (i) => Number.isFinite(heights[i]);
    for (let iy = 0; iy + 1 < ny; ++iy) {
      for (let ix = 0; ix + 1 < nx; ++ix) {
        const a = iy * nx + ix;
        const b = a + 1;
        const d = a + nx;
        const e = d + 1;
        if (known(a) && known(b) && known(d) && known(e)) {
          index[n++] = a;
          index[n++] = b;
          index[n++] = e;
          index[n++] = a;
          index[n++] = e;
          index[n++] = d;
        }
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    g.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    g.setIndex(new THREE.BufferAttribute(index.subarray(0, n), 1));
    g.computeVertexNormals();
    const mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide }));
    mesh.name = `terrain:${map.id}`;
    this.terrainGroup.add(mesh);
  }

  /** Shows the features of @p char (null: none). */
  setFeatures(char, visible, selectedId) {
    const key = `${char && char.id}|${visible}|${selectedId}`;
    if (key === this.featureKey) return;
    this.featureKey = key;
    this.featureGroup.clear();
    if (!char || !visible) return;
    for (const f of char.features) {
      const colour = FEATURE_COLOURS[f.template] || 0x9467bd;
      const [x, y, yaw] = f.pose;
      const z = (f.z_m ?? 0) + 0.012;
      const [len, wid] = f.size_m || [0.2, 0.1];
      const dir = new THREE.Vector3(Math.cos(yaw), Math.sin(yaw), 0);
      const start = new THREE.Vector3(x, y, z).addScaledVector(dir, -len / 2);
      const selected = f.id === selectedId;
      this.featureGroup.add(new THREE.ArrowHelper(dir, start, len, selected ? 0x000000 : colour, 0.05, 0.035));
      const c = Math.cos(yaw);
      const s = Math.sin(yaw);
      const corners = [[-len / 2, -wid / 2], [len / 2, -wid / 2], [len / 2, wid / 2], [-len / 2, wid / 2]]
        .map(([u, v]) => new THREE.Vector3(x + c * u - s * v, y + s * u + c * v, z));
      const outline = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(corners),
        new THREE.LineBasicMaterial({ color: selected ? 0x000000 : colour }));
      this.featureGroup.add(outline);
      const map = char.mapData;
      const pts = new Float32Array(f.cells.length * 3);
      f.cells.forEach((cell, k) => {
        const ix = cell % map.nx;
        const iy = Math.floor(cell / map.nx);
        const h = map.heights[cell];
        pts.set([map.ox + (ix + 0.5) * map.res, map.oy + (iy + 0.5) * map.res, (Number.isFinite(h) ? h : z) + 0.006], 3 * k);
      });
      const pg = new THREE.BufferGeometry();
      pg.setAttribute('position', new THREE.BufferAttribute(pts, 3));
      this.featureGroup.add(new THREE.Points(pg, new THREE.PointsMaterial({ color: colour, size: 0.012, transparent: true, opacity: selected ? 0.9 : 0.45 })));
    }
  }

  buildObjects() {
    for (const o of this.log.world.objects) {
      const colour = o.color ? new THREE.Color(o.color) : new THREE.Color(0x777777);
      const [sx, sy, sz] = o.size_m;
      const holder = new THREE.Group();
      applyPose(holder, o.pose);
      if (o.kind === 'goal_zone' || o.kind === 'label' || sz === 0) {
        if (o.kind === 'floor') continue;
        const plane = new THREE.Mesh(new THREE.PlaneGeometry(sx, sy),
          new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.75, side: THREE.DoubleSide }));
        plane.position.z = 0.004;
        holder.add(plane);
      } else {
        const box = new THREE.BoxGeometry(sx, sy, sz);
        box.translate(0, 0, sz / 2);
        holder.add(new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color: colour })));
      }
      holder.name = `object:${o.id}`;
      this.objectGroup.add(holder);
    }
  }

  buildPath() {
    const pts = this.log.timeline.map((s) => new THREE.Vector3(s.pose[0], s.pose[1], s.pose[2] + 0.006));
    const all = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
      new THREE.LineBasicMaterial({ color: 0x888888, transparent: true, opacity: 0.6 }));
    this.travelled = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
      new THREE.LineBasicMaterial({ color: 0xd62728 }));
    this.pathGroup.add(all, this.travelled);
  }

  buildRobot() {
    this.moduleMeshes = new Map();
    this.log.robot.modules.forEach((m, k) => {
      const [sx, sy, sz] = m.size_m;
      const colour = m.kind === 'sensor' ? 0x333333 : MODULE_COLOURS[k % MODULE_COLOURS.length];
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(sx * 0.95, sy * 0.95, sz * 0.95),
        new THREE.MeshLambertMaterial({ color: colour }));
      mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry), new THREE.LineBasicMaterial({ color: 0x111111 })));
      mesh.name = `module:${m.id}`;
      this.moduleMeshes.set(m.id, mesh);
      this.robotGroup.add(mesh);
    });
  }

  /** What stands for the robot when a sample has no module poses: a body with an arrow for its heading. */
  buildBody() {
    this.body = new THREE.Group();
    const box = new THREE.Mesh(new THREE.BoxGeometry(0.16, 0.16, 0.08).translate(0, 0, 0.04),
      new THREE.MeshLambertMaterial({ color: 0xf28e2b }));
    box.add(new THREE.LineSegments(new THREE.EdgesGeometry(box.geometry), new THREE.LineBasicMaterial({ color: 0x111111 })));
    const nose = new THREE.Mesh(new THREE.ConeGeometry(0.03, 0.06, 12).rotateZ(-Math.PI / 2).translate(0.11, 0, 0.04),
      new THREE.MeshLambertMaterial({ color: 0x333333 }));
    this.body.add(box, nose);
    this.body.name = 'robot-body';
    this.body.visible = false;
    this.robotGroup.add(this.body);
  }

  buildBelief() {
    this.believed = new THREE.Group();
    const ring = new THREE.Mesh(new THREE.RingGeometry(0.07, 0.085, 40),
      new THREE.MeshBasicMaterial({ color: 0x1565c0, transparent: true, opacity: 0.8, side: THREE.DoubleSide }));
    const heading = new THREE.Mesh(new THREE.PlaneGeometry(0.06, 0.012),
      new THREE.MeshBasicMaterial({ color: 0x1565c0, side: THREE.DoubleSide }));
    heading.position.x = 0.1;
    this.believed.add(ring, heading);
    this.believed.name = 'believed-pose';
    this.robotGroup.add(this.believed);
  }

  buildPieces() {
    this.pieceMeshes = new Map();
    for (const p of this.log.pieces) {
      const geometry = p.kind === 'wedge' ? wedgeGeometry(p.size_m) : new THREE.BoxGeometry(...p.size_m).translate(0, 0, p.size_m[2] / 2);
      const material = new THREE.MeshLambertMaterial({ color: p.kind === 'wedge' ? 0xd9a441 : 0xc8b08a });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry), new THREE.LineBasicMaterial({ color: 0x5a4632 })));
      mesh.name = `piece:${p.id}`;
      this.pieceMeshes.set(p.id, mesh);
      this.pieceGroup.add(mesh);
    }
  }

  /** Moves everything to mission time @p t; returns the interpolated robot pose. */
  setTime(t) {
    const tl = this.log.timeline;
    if (tl.length === 0) {
      // a mission that ended before the robot moved (e.g. a setup failure): nothing to place
      for (const mesh of [...this.moduleMeshes.values(), ...this.pieceMeshes.values()]) mesh.visible = false;
      this.believed.visible = false;
      this.body.visible = false;
      this.robotPose = null;
      return null;
    }
    const i = sampleIndex(tl, t);
    const a = tl[i];
    const b = tl[Math.min(i + 1, tl.length - 1)];
    const f = b.t_s > a.t_s ? Math.min(1, Math.max(0, (t - a.t_s) / (b.t_s - a.t_s))) : 0;
    const bModules = new Map(b.modules.map((m) => [m.id, m.pose]));
    for (const mesh of this.moduleMeshes.values()) mesh.visible = false;
    for (const m of a.modules) {
      const mesh = this.moduleMeshes.get(m.id);
      if (!mesh) continue;
      mesh.visible = true;
      applyPose(mesh, lerpPose(m.pose, bModules.get(m.id) || m.pose, f));
    }
    const bPieces = new Map(b.pieces.map((p) => [p.id, p]));
    for (const mesh of this.pieceMeshes.values()) mesh.visible = false;
    for (const p of a.pieces) {
      const mesh = this.pieceMeshes.get(p.id);
      if (!mesh) continue;
      mesh.visible = true;
      const q = bPieces.get(p.id);
      applyPose(mesh, lerpPose(p.pose, q ? q.pose : p.pose, f));
      mesh.material.emissive.setHex(p.state === 'carried' ? 0x553300 : 0x000000);
    }
    this.travelled.geometry.setDrawRange(0, i + 1);
    this.robotPose = lerpPose(a.pose, b.pose, f);
    this.body.visible = a.modules.length === 0;
    if (this.body.visible) applyPose(this.body, this.robotPose);
    // where the robot believed it was: a ring whose distance from the modules is its localization error
    if (a.believed_pose) {
      this.believed.visible = true;
      applyPose(this.believed, lerpPose(a.believed_pose, (b.believed_pose || a.believed_pose), f));
      this.believed.position.z += 0.003;
    } else {
      this.believed.visible = false;
    }
    return this.robotPose;
  }

  setVisible(part, visible) {
    const group = { path: this.pathGroup, objects: this.objectGroup }[part];
    if (group) group.visible = visible;
  }
}
