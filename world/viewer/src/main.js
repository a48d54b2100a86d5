// The replay page of `pushbench view`: the runs' robots in 3D (three.js,
// urdf-loader), pushes, contact forces, CoM and support polygon, and linked
// time-series plots (uPlot). The data block (#pb-data) is inlined by the CLI.
//
// URL parameters: t=SECONDS (start time), play=1, speed=X, mode=side|overlay,
// follow=0, test=1 (render once at t, no animation: what the headless tests
// load). After the first render the page writes its state as JSON into
// #pb-status (read by the tests through the DOM).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';
import uPlot from 'uplot';

import { base64ToBytes, decodeTrajectory, endTime } from './trajectory.js';
import { frameIndex, sampleAt, lerpAt, Playback, commonSpan } from './timemap.js';
import { convexHull, peakOf, minMaxPoints } from './geometry.js';

const RUN_COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b'];
const AXIS_COLORS = { x: '#d62728', y: '#2ca02c', z: '#1f77b4' };
// Flat, unlit colours, so that a screenshot can tell the scene's parts apart.
const SKY = '#f2f4f7', GROUND = '#d5d9de', PUSH = '#ff00ff', CONTACT = '#00a050';
const COM = '#ffb000', COM_REF = '#0050ff', SUPPORT = '#208040';
const ROBOT_DEFAULT = 0x8a96a8;

const params = new URLSearchParams(location.search);
const testMode = params.get('test') === '1';
const status = { ready: false, error: null };

function publishStatus() {
  const el = document.getElementById('pb-status');
  el.textContent = JSON.stringify(status);
  window.pbStatus = status;
}

function fail(msg) {
  status.error = String(msg);
  publishStatus();
  const div = document.createElement('div');
  div.style.cssText = 'padding:1em;color:#a00;font-weight:600';
  div.textContent = 'pushbench view: ' + msg;
  document.body.prepend(div);
}

// ------------------------------------------------------------------ runs
function loadRuns() {
  const data = JSON.parse(document.getElementById('pb-data').textContent);
  if (!data || !Array.isArray(data.runs) || data.runs.length === 0)
    throw new Error('no run data in this page (make it with `pushbench view RUN_DIR`)');
  return data.runs.map((d, i) => {
    const traj = decodeTrajectory(base64ToBytes(d.trajectory));
    const meshes = {};
    for (const [name, b64] of Object.entries(d.meshes ?? {})) meshes[name] = 'data:application/octet-stream;base64,' + b64;
    return {
      index: i,
      label: d.label,
      traj,
      info: traj.run,
      urdf: new TextDecoder().decode(base64ToBytes(d.urdf)),
      meshes,
      // The host's palette (one colour per controller label, as in the compare and campaign plots).
      color: d.color ?? RUN_COLORS[i % RUN_COLORS.length],
      t0: traj.time[0],
      t1: endTime(traj),
    };
  });
}

// ------------------------------------------------------------------ 3D helpers
function makeArrow(color, radius) {
  const mat = new THREE.MeshBasicMaterial({ color });
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 1, 12), mat);
  const head = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.6, 1, 16), mat);
  const g = new THREE.Group();
  g.add(shaft, head);
  g.visible = false;
  const up = new THREE.Vector3(0, 1, 0);
  return {
    group: g,
    // From `from` along unit `dir`, `length` metres long.
    set(from, dir, length) {
      const headLen = Math.min(0.35 * length, radius * 7);
      shaft.scale.set(1, length - headLen, 1);
      shaft.position.set(0, (length - headLen) / 2, 0);
      head.scale.set(1, headLen, 1);
      head.position.set(0, length - headLen / 2, 0);
      g.position.copy(from);
      g.quaternion.setFromUnitVectors(up, dir);
      g.visible = true;
    },
    tip: () => new THREE.Vector3(0, 1, 0).applyMatrix4(head.matrixWorld),
  };
}

function makeEnvironment(scene, info) {
  scene.background = new THREE.Color(SKY);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667080, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(3, 2, 6);
  scene.add(sun);
  if (info.ground_plane !== false) {
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(60, 60), new THREE.MeshBasicMaterial({ color: GROUND }));
    ground.position.z = -0.001;
    scene.add(ground);
    const grid = new THREE.GridHelper(20, 40, 0xc4c9cf, 0xc9cdd2);
    grid.rotation.x = Math.PI / 2;
    scene.add(grid);
  }
  for (const b of info.terrain ?? []) {
    const box = new THREE.Mesh(new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]),
      new THREE.MeshLambertMaterial({ color: 0xa89f91 }));
    box.position.set(b.center[0], b.center[1], b.center[2]);
    box.quaternion.set(b.quat[1], b.quat[2], b.quat[3], b.quat[0]);
    scene.add(box);
  }
}

// The robot, its markers and their per-frame update.
class RunScene {
  constructor(run, manager) {
    this.run = run;
    const traj = run.traj;
    this.group = new THREE.Group();
    const loader = new URDFLoader(manager);
    loader.packages = (pkg) => 'package://' + pkg;  // keep names as written: the mesh table's keys
    const defaultMesh = loader.defaultMeshLoader.bind(loader);
    this.meshes = { loaded: 0, failed: [] };
    loader.loadMeshCb = (path, mgr, material, done) => defaultMesh(path, mgr, material, (obj, err) => {
      if (obj) {
        ++this.meshes.loaded;
        obj.traverse((o) => {
          if (!o.isMesh) return;
          // STL files often carry zero normals: shade from the geometry instead.
          const n = o.geometry?.attributes?.normal;
          if (o.geometry && (!n || n.array.every((x) => x === 0))) o.geometry.computeVertexNormals();
          this.adopt(o);
        });
      } else {
        this.meshes.failed.push(`${path}: ${err?.message ?? err ?? 'no loader for this file type'}`);
      }
      done(obj, err);
    });
    this.materials = [];
    this.robot = loader.parse(run.urdf, '');
    this.robot.traverse((o) => { if (o.isMesh) this.adopt(o); });
    this.group.add(this.robot);
    this.joints = Object.keys(this.robot.joints).filter((j) => traj.get('q.' + j));

    // Disturbances: one arrow each, tip at the application point.
    this.pushes = (run.info.disturbances ?? []).map((d) => ({ d, arrow: makeArrow(PUSH, 0.012) }));
    for (const p of this.pushes) this.group.add(p.arrow.group);
    this.maxPush = 1e-9;
    for (const p of this.pushes) {
      const n = Math.hypot(p.d.force[0], p.d.force[1], p.d.force[2]);
      this.maxPush = Math.max(this.maxPush, n);
    }

    // Contact bodies (from the log), the contact frames each carries.
    this.contacts = traj.names('contact.').filter((n) => n.endsWith('.force.x')).map((n) => n.slice(8, -8));
    this.framesOf = {};
    for (const b of this.contacts) this.framesOf[b] = [];
    for (const f of run.info.contact_frames ?? []) {
      for (let o = this.robot.links[f]; o; o = o.parent) {
        if (o.isURDFLink && this.framesOf[o.urdfName]) {
          this.framesOf[o.urdfName].push(this.robot.links[f]);
          break;
        }
      }
    }
    this.contactArrows = {};
    let typical = 1;
    for (const b of this.contacts) {
      this.contactArrows[b] = makeArrow(CONTACT, 0.008);
      this.group.add(this.contactArrows[b].group);
      const fz = traj.get(`contact.${b}.force.z`);
      for (let i = 0; i < fz.length; ++i) typical = Math.max(typical, Math.abs(fz[i]));
    }
    this.forceScale = 0.6 / typical;  // the largest foot force drawn 0.6 m long

    const ball = (r, color, wire) => new THREE.Mesh(new THREE.SphereGeometry(r, 20, 14),
      new THREE.MeshBasicMaterial({ color, wireframe: wire, depthTest: false, transparent: true }));
    this.com = ball(0.025, COM, false);
    this.comRef = traj.get('tm.com.des.x') ? ball(0.035, COM_REF, true) : null;
    const disc = (color) => new THREE.Mesh(new THREE.CircleGeometry(0.02, 24), new THREE.MeshBasicMaterial({ color }));
    this.comShadow = disc(COM);
    this.group.add(this.com, this.comShadow);
    if (this.comRef) {
      this.comRefShadow = new THREE.Mesh(new THREE.RingGeometry(0.022, 0.03, 24), new THREE.MeshBasicMaterial({ color: COM_REF }));
      this.group.add(this.comRef, this.comRefShadow);
    }
    this.com.renderOrder = this.comRef ? 2 : 0;
    const maxPts = 64;
    const lg = new THREE.BufferGeometry();
    lg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * maxPts), 3));
    this.support = new THREE.LineLoop(lg, new THREE.LineBasicMaterial({ color: SUPPORT }));
    this.supportFill = new THREE.Mesh(new THREE.BufferGeometry(),
      new THREE.MeshBasicMaterial({ color: SUPPORT, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false }));
    this.group.add(this.support, this.supportFill);
  }

  // A visual mesh of the robot gets a solid and a ghost material (overlay mode).
  adopt(mesh) {
    if (this.materials.some((m) => m.mesh === mesh)) return;
    const src = Array.isArray(mesh.material) ? mesh.material[0] : mesh.material;
    const solid = src ? src.clone() : new THREE.MeshPhongMaterial();
    if (solid.color && solid.color.r === 1 && solid.color.g === 1 && solid.color.b === 1) solid.color.setHex(ROBOT_DEFAULT);
    const ghost = new THREE.MeshLambertMaterial({
      color: this.run.color, transparent: true, opacity: 0.35, depthWrite: false, polygonOffset: true, polygonOffsetFactor: -2,
    });
    this.materials.push({ mesh, solid, ghost });
    mesh.material = this.ghosted ? ghost : solid;
  }

  setGhost(ghost) {
    this.ghosted = ghost;
    for (const m of this.materials) m.mesh.material = ghost ? m.ghost : m.solid;
  }

  value(name, s) {
    const a = this.run.traj.get(name);
    return a ? lerpAt(a, s) : NaN;
  }

  // The state at replay time t. Returns what is drawn (for the status).
  update(t) {
    const traj = this.run.traj;
    const s = sampleAt(traj.time, t);
    const v = (n) => this.value(n, s);
    this.robot.position.set(v('base.pos.x'), v('base.pos.y'), v('base.pos.z'));
    // Quaternion blend (the log's quaternions are continuous tick to tick).
    const q = ['w', 'x', 'y', 'z'].map((c) => v('base.quat.' + c));
    const n = Math.hypot(...q) || 1;
    this.robot.quaternion.set(q[1] / n, q[2] / n, q[3] / n, q[0] / n);
    for (const j of this.joints) this.robot.setJointValue(j, v('q.' + j));
    this.group.updateMatrixWorld(true);

    // Pushes: the peak of the frame interval containing t (a one-tick impact
    // is not lost between frames).
    const pushes = [];
    for (const p of this.pushes) {
      const k = p.d.index;
      const F = new THREE.Vector3(...['x', 'y', 'z'].map((c) => {
        const mn = traj.get(`dist.${k}.force.${c}`, 'min'), mx = traj.get(`dist.${k}.force.${c}`, 'max');
        return mn && mx ? peakOf(mn[s.i0], mx[s.i0]) : 0;
      }));
      const link = this.robot.links[p.d.link];
      const mag = F.length();
      if (mag < 1e-9 || !link) {
        p.arrow.group.visible = false;
        pushes.push({ index: k, visible: false, force: mag });
        continue;
      }
      const at = link.localToWorld(new THREE.Vector3(...p.d.point));
      const dir = F.clone().divideScalar(mag);
      const len = 0.15 + 0.45 * Math.min(1, mag / this.maxPush);
      p.arrow.set(at.clone().addScaledVector(dir, -len), dir, len);
      pushes.push({ index: k, visible: true, force: mag, at: at.toArray(), from: at.clone().addScaledVector(dir, -len).toArray() });
    }

    // Contact forces at the soles, and the support polygon of the feet in contact.
    const hull = [];
    for (const b of this.contacts) {
      const F = new THREE.Vector3(v(`contact.${b}.force.x`), v(`contact.${b}.force.y`), v(`contact.${b}.force.z`));
      const active = traj.get(`contact.${b}.active`)?.[s.i0] >= 0.5;
      const frames = this.framesOf[b];
      const at = new THREE.Vector3();
      if (frames.length) {
        for (const f of frames) {
          const w = f.getWorldPosition(new THREE.Vector3());
          at.add(w);
          if (active) hull.push([w.x, w.y]);
        }
        at.divideScalar(frames.length);
      } else {
        at.set(v(`contact.${b}.pos.x`), v(`contact.${b}.pos.y`), v(`contact.${b}.pos.z`));
        if (active) hull.push([at.x, at.y]);
      }
      const mag = F.length();
      if (active && mag > 1e-3) this.contactArrows[b].set(at, F.clone().divideScalar(mag), Math.max(0.02, mag * this.forceScale));
      else this.contactArrows[b].group.visible = false;
    }
    const poly = convexHull(hull);
    const pos = this.support.geometry.attributes.position;
    const m = Math.min(poly.length, pos.count);
    for (let i = 0; i < m; ++i) pos.setXYZ(i, poly[i][0], poly[i][1], 0.002);
    pos.needsUpdate = true;
    this.support.geometry.setDrawRange(0, m);
    this.support.visible = m >= 2;
    if (m >= 3) {
      const shape = new THREE.Shape(poly.map((p) => new THREE.Vector2(p[0], p[1])));
      this.supportFill.geometry.dispose();
      this.supportFill.geometry = new THREE.ShapeGeometry(shape);
      this.supportFill.position.z = 0.0015;
      this.supportFill.visible = true;
    } else {
      this.supportFill.visible = false;
    }

    this.com.position.set(v('com.x'), v('com.y'), v('com.z'));
    this.comShadow.position.set(v('com.x'), v('com.y'), 0.003);
    if (this.comRef) {
      this.comRef.position.set(v('tm.com.des.x'), v('tm.com.des.y'), v('tm.com.des.z'));
      this.comRefShadow.position.set(v('tm.com.des.x'), v('tm.com.des.y'), 0.004);
    }
    return { pushes, support: poly.length };
  }
}

// ------------------------------------------------------------------ plots
// Aligned uPlot data: x is the reference run's frame times, each doubled (an
// interval's min and max are two points at its frame time).
function plotData(runs) {
  const ref = runs.reduce((a, b) => (b.traj.frames > a.traj.frames ? b : a));
  const x = minMaxPoints(ref.traj.time, ref.traj.time, ref.traj.time).x;
  const series = (run, name) => {
    const traj = run.traj;
    const mn = traj.get(name, 'min') ?? traj.get(name), mx = traj.get(name, 'max') ?? traj.get(name);
    if (!mn) return null;
    const y = minMaxPoints(traj.time, mn, mx).y;
    const out = new Array(x.length).fill(null);
    const sameTicks = traj.stride === ref.traj.stride && Math.abs(traj.time[0] - ref.traj.time[0]) < 1e-9;
    for (let f = 0; f < ref.traj.frames; ++f) {
      let g = f;
      if (!sameTicks) {
        const t = ref.traj.time[f];
        if (t < traj.time[0] || t > run.t1) continue;
        g = frameIndex(traj.time, t);
      } else if (g >= traj.frames) continue;
      out[2 * f] = y[2 * g];
      out[2 * f + 1] = y[2 * g + 1];
    }
    return out;
  };
  return { x, series };
}

function pushWindows(runs) {
  const w = [];
  for (const r of runs)
    for (const d of r.info.disturbances ?? [])
      if (!w.some((v) => v[0] === d.start && v[1] === d.start + d.duration)) w.push([d.start, d.start + d.duration]);
  return w;
}

function plotSpecs(runs) {
  const specs = [];
  const has = (n) => runs.some((r) => r.traj.get(n));
  for (const a of ['x', 'y', 'z']) {
    const s = [];
    for (const r of runs) {
      s.push({ run: r, channel: 'com.' + a, label: `${r.label} CoM ${a}`, stroke: r.color });
      if (r.traj.get('tm.com.des.' + a)) s.push({ run: r, channel: 'tm.com.des.' + a, label: `${r.label} ref ${a}`, stroke: r.color, dash: [6, 4] });
    }
    specs.push({ title: `CoM ${a} [m] (dashed: reference)`, series: s });
  }
  // F-hat against the true applied force, on the axes that carry a push.
  let axes = ['x', 'y', 'z'].filter((a) => runs.some((r) => {
    const mx = r.traj.get('dist.total.force.' + a, 'max'), mn = r.traj.get('dist.total.force.' + a, 'min');
    return mx && mn && (mx.some((v) => v !== 0) || mn.some((v) => v !== 0));
  }));
  if (axes.length === 0) axes = ['x', 'y', 'z'].filter((a) => has('tm.est.force.' + a));
  for (const a of axes) {
    const s = [];
    const truth = runs.find((r) => r.traj.get('dist.total.force.' + a));
    if (truth) s.push({ run: truth, channel: 'dist.total.force.' + a, label: `true ${a}`, stroke: '#222', dash: [6, 4] });
    for (const r of runs)
      if (r.traj.get('tm.est.force.' + a)) s.push({ run: r, channel: 'tm.est.force.' + a, label: `${r.label} F̂ ${a}`, stroke: r.color });
    if (s.length) specs.push({ title: `external force ${a} [N]: F̂ vs true (dashed)`, series: s });
  }
  // Vertical contact force per foot.
  {
    const s = [];
    for (const r of runs) {
      const bodies = r.traj.names('contact.').filter((n) => n.endsWith('.force.z'));
      bodies.forEach((n, k) => s.push({ run: r, channel: n, label: `${r.label} ${n.slice(8, -8)}`, stroke: r.color, dash: k ? [3, 3] : undefined }));
    }
    if (s.length) specs.push({ title: 'true contact force z [N]', series: s });
  }
  // Gains: every tm.gain.* channel of each run, one plot per run.
  for (const r of runs) {
    const names = r.traj.names('tm.gain.');
    if (!names.length) continue;
    const palette = (k) => `hsl(${Math.round((360 * k) / names.length)} 65% 42%)`;
    specs.push({
      title: `gains - ${r.label} (${names.length} channels)`,
      series: names.map((n, k) => ({ run: r, channel: n, label: n.slice(8), stroke: palette(k) })),
      manySeries: names.length > 8,
    });
  }
  return specs;
}

// Tick labels with as many decimals as the tick step needs (a CoM moving by
// a tenth of a millimetre still gets distinct labels).
function tickLabels(u, splits) {
  const step = splits.length > 1 ? Math.abs(splits[1] - splits[0]) : 1;
  let d = 0;
  while (d < 8 && step > 0 && Math.abs(step * 10 ** d - Math.round(step * 10 ** d)) > 1e-6 * step * 10 ** d) ++d;
  return splits.map((v) => (Math.abs(v) >= 1e5 ? v.toExponential(2) : v.toFixed(Math.abs(v) >= 100 ? Math.min(d, 1) : d)));
}

class Plots {
  constructor(el, runs, onSeek) {
    this.el = el;
    this.plots = [];
    const { x, series } = plotData(runs);
    const windows = pushWindows(runs);
    for (const spec of plotSpecs(runs)) {
      const ys = spec.series.map((s) => series(s.run, s.channel));
      const box = document.createElement('div');
      box.className = 'plot';
      const h = document.createElement('h3');
      h.textContent = spec.title;
      box.append(h);
      el.append(box);
      const opts = {
        width: Math.max(300, box.clientWidth - 4),
        height: 170,
        legend: { show: !spec.manySeries, live: false },
        cursor: { sync: { key: 'pushbench' }, drag: { x: true, y: false } },
        scales: { x: { time: false } },
        axes: [{ size: 30 }, { size: 64, values: tickLabels }],
        series: [{ label: 't [s]' }, ...spec.series.map((s) => ({ label: s.label, stroke: s.stroke, width: 1.2, dash: s.dash, spanGaps: false, points: { show: false } }))],
        hooks: {
          drawClear: [(u) => {
            const ctx = u.ctx;
            ctx.save();
            ctx.fillStyle = 'rgba(255, 0, 255, 0.10)';
            for (const [a, b] of windows) {
              const x0 = u.valToPos(a, 'x', true), x1 = u.valToPos(b, 'x', true);
              ctx.fillRect(x0, u.bbox.top, Math.max(1, x1 - x0), u.bbox.height);
            }
            ctx.restore();
          }],
        },
      };
      const u = new uPlot(opts, [x, ...ys], box);
      const cursor = document.createElement('div');
      cursor.style.cssText = 'position:absolute;top:0;bottom:0;width:1px;background:#000;pointer-events:none';
      u.over.append(cursor);
      u.over.addEventListener('click', (e) => onSeek(u.posToVal(e.offsetX, 'x')));
      this.plots.push({ u, box, cursor, title: spec.title, series: spec.series.length });
    }
  }
  setTime(t) {
    for (const p of this.plots) {
      const x = p.u.valToPos(t, 'x');
      p.cursor.style.display = x >= 0 && x <= p.u.over.clientWidth ? '' : 'none';  // outside a zoomed range
      p.cursor.style.left = `${x}px`;
    }
  }
  resize() {
    for (const p of this.plots) p.u.setSize({ width: Math.max(300, p.box.clientWidth - 4), height: 170 });
  }
}

// ------------------------------------------------------------------ app
function main() {
  const runs = loadRuns();
  const canvas = document.getElementById('gl');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: testMode });
  } catch (e) {
    throw new Error('WebGL is not available in this browser: ' + e.message);
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const manager = new THREE.LoadingManager();
  manager.setURLModifier((url) => {
    for (const r of runs) if (r.meshes[url]) return r.meshes[url];
    return url;
  });
  const runScenes = runs.map((r) => new RunScene(r, manager));
  const scenes = runs.map((r) => {
    const s = new THREE.Scene();
    makeEnvironment(s, r.info);
    return s;
  });
  // Side by side by default, overlaid past four runs (a sweep) or when asked.
  let mode = params.get('mode') === 'overlay' || (runs.length > 4 && params.get('mode') !== 'side') ? 'overlay' : 'side';
  if (runs.length === 1) mode = 'side';

  const [t0, t1] = commonSpan(runs);
  const clock = new Playback(t0, t1, { speed: Number(params.get('speed')) || 1, t: Number(params.get('t')) || t0 });
  let follow = params.get('follow') !== '0';

  // Camera: one orbit-controlled camera; each viewport looks at its own run
  // from the same offset (synchronised views).
  runScenes.forEach((rs) => rs.update(t0));
  const box0 = new THREE.Box3().setFromObject(runScenes[0].robot);
  const height = Math.max(0.3, box0.max.z - box0.min.z);
  const base0 = runScenes[0].robot.position.clone();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 200);
  camera.up.set(0, 0, 1);
  const target = new THREE.Vector3(base0.x, base0.y, box0.min.z + 0.55 * height);
  camera.position.copy(target).add(new THREE.Vector3(1, 0.55, 0.35).normalize().multiplyScalar(1.9 * height + 0.3));
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(target);
  controls.update();
  const viewCams = runs.map(() => {
    const c = new THREE.PerspectiveCamera(40, 1, 0.02, 200);
    c.up.set(0, 0, 1);
    return c;
  });

  function layout() {
    // Which runs each viewport shows.
    for (const rs of runScenes) rs.group.removeFromParent();
    if (mode === 'overlay') {
      runScenes.forEach((rs, i) => { scenes[0].add(rs.group); rs.setGhost(i > 0); });
      return [{ scene: scenes[0], runs: runScenes.map((_, i) => i) }];
    }
    runScenes.forEach((rs, i) => { scenes[i].add(rs.group); rs.setGhost(false); });
    return runScenes.map((_, i) => ({ scene: scenes[i], runs: [i] }));
  }
  let views = layout();

  const labels = document.getElementById('labels');
  function drawLabels() {
    labels.innerHTML = '';
    const w = canvas.clientWidth / views.length;
    views.forEach((v, k) => {
      const d = document.createElement('div');
      d.style.left = `${k * w + 6}px`;
      d.innerHTML = v.runs.map((i) => `<span style="color:${runs[i].color}">&#9632;</span> ${runs[i].label}` +
        (runs[i].info.outcome && runs[i].info.outcome !== 'completed' ? ` (${runs[i].info.outcome})` : '')).join(' &nbsp; ');
      labels.append(d);
    });
  }

  const legend = document.getElementById('legend');
  legend.innerHTML = runs.map((r) => `<span class="run"><span class="swatch" style="background:${r.color}"></span>` +
    `${r.label}: ${r.info.controller ?? ''} ${r.info.outcome ?? ''}${r.info.reason ? ' - ' + r.info.reason : ''}</span>`).join('');

  const slider = document.getElementById('slider');
  slider.min = t0;
  slider.max = t1;
  slider.step = 'any';
  const clockEl = document.getElementById('clock');
  const playBtn = document.getElementById('play');
  const speedSel = document.getElementById('speed');
  const followBox = document.getElementById('follow');
  const modeSel = document.getElementById('mode');
  followBox.checked = follow;
  if ([...speedSel.options].some((o) => Number(o.value) === clock.speed)) speedSel.value = String(clock.speed);
  if (runs.length < 2) document.getElementById('mode-label').hidden = true;
  modeSel.value = mode;

  let frameState = [];
  let lastFollow = target.clone();
  let rendering = false;  // controls.update() below emits 'change', which renders: not again from inside
  function render() {
    if (rendering) return;
    rendering = true;
    try {
      draw();
    } finally {
      rendering = false;
    }
  }
  function draw() {
    const t = clock.t;
    frameState = runScenes.map((rs) => rs.update(t));
    if (follow) {
      const p = runScenes[0].robot.position;
      const now = new THREE.Vector3(p.x, p.y, controls.target.z);
      const d = now.clone().sub(lastFollow);
      controls.target.add(d);
      camera.position.add(d);
      lastFollow = now;
      controls.update();
    }
    const W = canvas.clientWidth, H = canvas.clientHeight;
    if (canvas.width !== Math.floor(W * renderer.getPixelRatio()) || canvas.height !== Math.floor(H * renderer.getPixelRatio()))
      renderer.setSize(W, H, false);
    const offset = camera.position.clone().sub(controls.target);
    renderer.setScissorTest(true);
    const vw = W / views.length;
    views.forEach((v, k) => {
      const cam = viewCams[k];
      const look = controls.target.clone();
      if (follow && v.runs[0] !== 0) {
        const p = runScenes[v.runs[0]].robot.position, p0 = runScenes[0].robot.position;
        look.x += p.x - p0.x;
        look.y += p.y - p0.y;
      }
      cam.position.copy(look).add(offset);
      cam.aspect = vw / H;
      cam.updateProjectionMatrix();
      cam.lookAt(look);
      cam.updateMatrixWorld();
      v.rect = { x: Math.round(k * vw), y: 0, w: Math.round(vw), h: H };
      renderer.setViewport(v.rect.x, 0, v.rect.w, H);
      renderer.setScissor(v.rect.x, 0, v.rect.w, H);
      renderer.render(v.scene, cam);
    });
    clockEl.textContent = `${t.toFixed(3)} s`;
    slider.value = t;
    playBtn.innerHTML = clock.playing ? '&#10074;&#10074;' : '&#9654;';
    plots.setTime(t);
  }

  // Screen-space boxes of what is drawn, for the tests.
  function project(v, cam, rect) {
    const p = v.clone().project(cam);
    const c = canvas.getBoundingClientRect();
    return [c.left + rect.x + (p.x + 1) / 2 * rect.w, c.top + (1 - p.y) / 2 * rect.h];
  }
  function boxOf(points) {
    const xs = points.map((p) => p[0]), ys = points.map((p) => p[1]);
    return { x0: Math.min(...xs), y0: Math.min(...ys), x1: Math.max(...xs), y1: Math.max(...ys) };
  }
  function updateStatus() {
    const c = canvas.getBoundingClientRect();
    status.t = clock.t;
    status.mode = mode;
    status.span = [t0, t1];
    status.devicePixelRatio = window.devicePixelRatio || 1;
    status.canvas = { x: c.left, y: c.top, w: c.width, h: c.height };
    status.colors = { sky: SKY, ground: GROUND, push: PUSH, contact: CONTACT };
    status.runs = runs.map((r) => ({
      label: r.label, color: r.color, controller: r.info.controller, outcome: r.info.outcome, frames: r.traj.frames,
      ticks: r.traj.ticks, stride: r.traj.stride, t0: r.t0, t1: r.t1, control_period: r.traj.controlPeriod,
    }));
    status.views = views.map((v, k) => {
      const cam = viewCams[k];
      return {
        rect: { x: c.left + v.rect.x, y: c.top, w: v.rect.w, h: v.rect.h },
        runs: v.runs.map((i) => {
          const rs = runScenes[i];
          const b = new THREE.Box3().setFromObject(rs.robot);
          const corners = [];
          for (const x of [b.min.x, b.max.x]) for (const y of [b.min.y, b.max.y]) for (const z of [b.min.z, b.max.z])
            corners.push(project(new THREE.Vector3(x, y, z), cam, v.rect));
          return {
            run: i,
            robot: boxOf(corners),
            world: { min: b.min.toArray(), max: b.max.toArray() },
            meshes: rs.meshes,
            pushes: frameState[i].pushes.map((p) => p.visible
              ? { index: p.index, visible: true, force: p.force, box: boxOf([project(new THREE.Vector3(...p.at), cam, v.rect), project(new THREE.Vector3(...p.from), cam, v.rect)]) }
              : { index: p.index, visible: false, force: p.force }),
            support_vertices: frameState[i].support,
          };
        }),
      };
    });
    status.plots = plots.plots.map((p) => ({ title: p.title, series: p.series }));
    status.ready = true;
    publishStatus();
  }

  const plots = new Plots(document.getElementById('plots'), runs, (t) => { clock.seek(t); render(); });

  slider.addEventListener('input', () => { clock.seek(Number(slider.value)); render(); });
  playBtn.addEventListener('click', () => { clock.playing ? clock.pause() : clock.play(); render(); });
  speedSel.addEventListener('change', () => { clock.speed = Number(speedSel.value); });
  followBox.addEventListener('change', () => { follow = followBox.checked; lastFollow = controls.target.clone(); render(); });
  modeSel.addEventListener('change', () => { mode = modeSel.value; views = layout(); drawLabels(); render(); });
  controls.addEventListener('change', () => { if (!clock.playing) render(); });
  window.addEventListener('resize', () => { plots.resize(); drawLabels(); render(); });
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
    const dt = runs[0].traj.stride * runs[0].traj.controlPeriod;
    if (e.code === 'Space') { clock.playing ? clock.pause() : clock.play(); e.preventDefault(); }
    else if (e.code === 'ArrowRight') clock.seek(clock.t + dt);
    else if (e.code === 'ArrowLeft') clock.seek(clock.t - dt);
    else return;
    render();
  });

  drawLabels();
  render();
  window.pbClock = clock;  // the replay clock, for the tests
  // Meshes load asynchronously (from the page's data URLs): the status waits for them.
  if (runs.some((r) => Object.keys(r.meshes).length)) {
    manager.onLoad = () => { render(); updateStatus(); };
    manager.onError = (url) => fail(`cannot load mesh ${url}`);
  } else {
    updateStatus();
  }
  if (testMode) return;
  if (params.get('play') === '1') clock.play();
  let last = performance.now();
  const tick = (now) => {
    const dt = (now - last) / 1000;
    last = now;
    if (clock.playing) {
      clock.advance(Math.min(dt, 0.1));
      render();
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

window.addEventListener('error', (e) => fail(e.message));
try {
  main();
} catch (e) {
  fail(e && e.message ? e.message : e);
  console.error(e);
}
