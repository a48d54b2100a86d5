// `pushbench view` in headless Chromium: a short shipped run (draco2_push_stand
// shortened: released at 0.5 s, so the robot moves and the camera follows it,
// the push moved to [1, 2) s) and an A/B compare of it are opened
// as --static pages; the page's status (#pb-status / window.pbStatus) and
// screenshots must show the robot, the push arrow only inside the push
// window, the run's frame count and duration, and two runs side by side.
// The screenshots are kept in PB_OUT_DIR.
//
// Environment: PB_PUSHBENCH (the executable), PB_SOURCE_DIR, PB_OUT_DIR,
// PB_CHROMIUM (optional; else `chromium` on PATH). Exit 77 (skipped) when
// Chromium is missing, unless PUSHBENCH_REQUIRE_CHROMIUM=1 (CI), then a failure.
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';

import { Browser, countPixels, decodePng } from './cdp.mjs';

function findChromium() {
  if (process.env.PB_CHROMIUM) return existsSync(process.env.PB_CHROMIUM) ? process.env.PB_CHROMIUM : null;
  for (const n of ['chromium', 'chromium-browser', 'google-chrome']) {
    const r = spawnSync('sh', ['-c', `command -v ${n}`], { encoding: 'utf8' });
    if (r.status === 0 && r.stdout.trim()) return r.stdout.trim();
  }
  return null;
}
const chromium = findChromium();
if (!chromium) {
  const msg = 'view_chromium: no Chromium found (apt-get install chromium, or set PB_CHROMIUM)';
  if (process.env.PUSHBENCH_REQUIRE_CHROMIUM === '1') {
    console.error(msg + '; PUSHBENCH_REQUIRE_CHROMIUM=1, so this is a failure');
    process.exit(1);
  }
  console.log(msg + ': skipped');
  process.exit(77);
}

const pushbench = process.env.PB_PUSHBENCH;
const src = process.env.PB_SOURCE_DIR;
const out = process.env.PB_OUT_DIR;
assert.ok(pushbench && src && out, 'PB_PUSHBENCH, PB_SOURCE_DIR and PB_OUT_DIR must be set');
mkdirSync(out, { recursive: true });

const PUSH = [1.0, 2.0];  // the push window of the test runs [s]
const RATE = 100;         // the --rate of the pages [Hz]
const cmp = join(out, 'cmp');
const single = join(out, 'single.html'), both = join(out, 'both.html');

function sh(args) {
  const r = spawnSync(pushbench, args, { cwd: src, encoding: 'utf8' });
  assert.equal(r.status, 0, `pushbench ${args.join(' ')} failed:\n${r.stdout}\n${r.stderr}`);
  return r.stdout;
}

let browser;
before(async () => {
  sh(['compare', 'scenarios/draco2_push_stand.yaml', '--controller', 'wblc_fixed', '--controller', 'wblc_adaptive',
    '--set', 'duration=3', '--set', 'harness.release_time=0.5', '--set', `disturbances.0.start=${PUSH[0]}`, '--set', `disturbances.0.duration=${PUSH[1] - PUSH[0]}`,
    '--out', cmp, '-j', '2']);
  sh(['view', join(cmp, 'wblc_fixed'), '--out', single, '--rate', String(RATE)]);
  sh(['view', cmp, '--out', both, '--rate', String(RATE)]);
  // The profile inside the build tree: test runs of different builds never share one.
  browser = await Browser.launch(chromium, { width: 1280, height: 900, profiles: out });
});
after(async () => { if (browser) await browser.close(); });

async function show(file, query, shot) {
  const url = pathToFileURL(file).href + '?test=1&' + query;
  const st = await browser.open(url, 'window.pbStatus && (window.pbStatus.ready || window.pbStatus.error) && window.pbStatus');
  assert.equal(st.error, null, `page error: ${st.error}`);
  const png = await browser.screenshot();
  writeFileSync(join(out, shot), png);
  return { st, img: decodePng(png) };
}

const near = (r, g, b, hex, tol) => {
  const v = parseInt(hex.slice(1), 16);
  return Math.abs(r - (v >> 16)) <= tol && Math.abs(g - ((v >> 8) & 255)) <= tol && Math.abs(b - (v & 255)) <= tol;
};
// Neither sky, nor ground, nor the ground grid: something drawn on the scene.
const drawn = (st) => (r, g, b) => !near(r, g, b, st.colors.sky, 24) && !near(r, g, b, st.colors.ground, 24) &&
  !near(r, g, b, '#c4c9cf', 14) && !near(r, g, b, '#c9cdd2', 14);
const magenta = (r, g, b) => r > 190 && g < 90 && b > 190;
const grow = (b, m) => ({ x0: b.x0 - m, y0: b.y0 - m, x1: b.x1 + m, y1: b.y1 + m });

// The robot occupies its projected box, and an equal box beside it (inside the
// same viewport) is nearly empty: pixels there come from the robot, not the ground.
function assertRobotDrawn(st, img, view, r) {
  const box = r.robot;
  assert.ok(box.x0 >= view.rect.x - 1 && box.x1 <= view.rect.x + view.rect.w + 1, `robot box ${JSON.stringify(box)} outside its view`);
  const inside = countPixels(img, box, drawn(st));
  const w = box.x1 - box.x0;
  const left = box.x0 - view.rect.x > w + 10;
  const ctrl = left ? { ...box, x0: box.x0 - w - 10, x1: box.x0 - 10 } : { ...box, x0: box.x1 + 10, x1: box.x1 + w + 10 };
  const outside = countPixels(img, ctrl, drawn(st));
  assert.ok(inside.total > 2000, `robot box too small: ${inside.total} px`);
  assert.ok(inside.fraction > 0.12, `robot not drawn: ${(100 * inside.fraction).toFixed(1)} % of its box differs from the background`);
  assert.ok(outside.fraction < 0.03, `background beside the robot is not empty: ${(100 * outside.fraction).toFixed(1)} %`);
  return { inside: inside.fraction, outside: outside.fraction };
}

function expectedFrames(ticks, stride) {
  // Ticks 0, S, 2S, ... and the last tick (docs/viewer.md).
  return Math.floor((ticks - 1) / stride) + 1 + ((ticks - 1) % stride ? 1 : 0);
}

test('single run: robot drawn, frames and duration match the run, push arrow inside the window', async () => {
  const summary = JSON.parse(readFileSync(join(cmp, 'wblc_fixed', 'summary.json'), 'utf8'));
  sh(['export', join(cmp, 'wblc_fixed'), '--csv', '--out', join(cmp, 'wblc_fixed.csv')]);
  const log = readFileSync(join(cmp, 'wblc_fixed.csv'), 'utf8').trimEnd().split('\n');
  const lastTime = Number(log[log.length - 1].split(',')[0]);
  const { st, img } = await show(single, 't=1.5', 'single_push.png');
  assert.equal(st.runs.length, 1);
  const run = st.runs[0];
  const dt = summary.scenario.control_period;
  assert.equal(run.ticks, summary.ticks);
  assert.equal(run.ticks, log.length - 1, 'ticks = log rows');
  assert.equal(run.stride, Math.round(1 / (RATE * dt)));
  assert.equal(run.frames, expectedFrames(summary.ticks, run.stride));
  assert.ok(Math.abs(run.t1 - summary.end_time) < 1e-9, `page ends at ${run.t1}, run at ${summary.end_time}`);
  assert.ok(Math.abs(run.t1 - dt - lastTime) < 1e-9, 'last frame is the last log row');
  assert.equal(run.t0, 0);
  assert.equal(st.views.length, 1);
  const v = st.views[0], r = v.runs[0];
  const fr = assertRobotDrawn(st, img, v, r);
  const push = r.pushes[0];
  assert.ok(push.visible, 'push arrow hidden inside the push window');
  assert.ok(Math.abs(push.force - 12) < 1e-3, `arrow force ${push.force} N, expected 12 N`);
  const m = countPixels(img, grow(push.box, 8), magenta);
  assert.ok(m.n >= 40, `push arrow not on screen: ${m.n} magenta pixels in its box`);
  assert.ok(r.support_vertices >= 3, 'support polygon of the two feet');
  assert.ok(st.plots.length >= 4, 'CoM x/y/z and force plots');
  console.log(`single: robot box ${(100 * fr.inside).toFixed(1)} % drawn, beside ${(100 * fr.outside).toFixed(1)} %; arrow ${m.n} px`);
});

test('single run: no push arrow outside the window', async () => {
  for (const [t, shot] of [[0.5, 'single_before_push.png'], [2.5, 'single_after_push.png']]) {
    const { st, img } = await show(single, `t=${t}`, shot);
    const v = st.views[0], r = v.runs[0];
    assert.equal(r.pushes[0].visible, false, `push arrow drawn at t=${t}`);
    const m = countPixels(img, { x0: v.rect.x, y0: v.rect.y, x1: v.rect.x + v.rect.w - 1, y1: v.rect.y + v.rect.h - 1 }, magenta);
    assert.ok(m.n < 5, `${m.n} magenta pixels at t=${t}`);
    assertRobotDrawn(st, img, v, r);
  }
});

test('two runs side by side, synchronised', async () => {
  const { st, img } = await show(both, 't=1.5&mode=side', 'side_by_side.png');
  assert.deepEqual(st.runs.map((r) => r.label).sort(), ['wblc_adaptive', 'wblc_fixed']);
  // The host's palette: each controller in the colour of the compare and campaign plots, whatever its place.
  assert.deepEqual(Object.fromEntries(st.runs.map((r) => [r.label, r.color])), { wblc_fixed: '#1f77b4', wblc_adaptive: '#d62728' });
  assert.equal(st.views.length, 2);
  for (const v of st.views) {
    assert.equal(v.runs.length, 1);
    assertRobotDrawn(st, img, v, v.runs[0]);
    assert.ok(v.runs[0].pushes[0].visible);
    assert.ok(countPixels(img, grow(v.runs[0].pushes[0].box, 8), magenta).n >= 40);
  }
  assert.ok(st.views[0].rect.x + st.views[0].rect.w <= st.views[1].rect.x + 1, 'views side by side');
  for (const r of st.runs) assert.equal(r.frames, expectedFrames(r.ticks, r.stride));
  assert.equal(st.t, 1.5);
});

test('two runs overlaid: one view, both robots', async () => {
  const { st } = await show(both, 't=2.5&mode=overlay', 'overlay.png');
  assert.equal(st.views.length, 1);
  assert.equal(st.views[0].runs.length, 2);
  assert.ok(st.views[0].runs.every((r) => r.pushes[0].visible === false));
});

test('replay: the clock runs at wall time x speed while playing and stops at the end', async () => {
  await browser.open(pathToFileURL(single).href + '?play=1&speed=0.5&t=0.2', 'window.pbStatus && window.pbStatus.ready');
  // The clock advances once per animation frame, by that frame's timestamp: read
  // it with the timestamp of the frame it was advanced to (a callback registered
  // now runs after the viewer's own in the next frame), not with the time of the
  // read, which would count the frame's age as replay time.
  const frame = 'new Promise((r) => requestAnimationFrame((ts) => r([window.pbClock.t, ts, window.pbClock.playing])))';
  const a = await browser.evaluate(frame);
  await new Promise((r) => setTimeout(r, 1500));
  const b = await browser.evaluate(frame);
  const rate = (b[0] - a[0]) / ((b[1] - a[1]) / 1000);
  assert.ok(b[2], 'still playing');
  // Frames on a loaded machine may come late (a step is capped at 0.1 s), never early: at most the speed.
  assert.ok(rate > 0.05 && rate <= 0.5 + 0.02, `replay rate ${rate} s/s at speed 0.5`);
  await browser.evaluate('window.pbClock.seek(window.pbClock.t1 - 0.05), window.pbClock.speed = 1, 0');
  await new Promise((r) => setTimeout(r, 1000));
  const c = await browser.evaluate('[window.pbClock.t, window.pbClock.t1, window.pbClock.playing]');
  assert.equal(c[0], c[1], 'stops at the end');
  assert.equal(c[2], false);
});

// A binary STL box of size [sx, sy, sz] centred on the origin.
function stlBox([sx, sy, sz]) {
  const v = (i) => [(i & 1 ? 0.5 : -0.5) * sx, (i & 2 ? 0.5 : -0.5) * sy, (i & 4 ? 0.5 : -0.5) * sz];
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const tris = quads.flatMap(([a, b, c, d]) => [[a, b, c], [a, c, d]]);
  const buf = Buffer.alloc(84 + 50 * tris.length);
  buf.writeUInt32LE(tris.length, 80);
  tris.forEach((t, k) => {
    let o = 84 + 50 * k + 12;  // normal left 0: computed by the loader's consumer
    for (const i of t) for (const c of v(i)) { buf.writeFloatLE(c, o); o += 4; }
  });
  return buf;
}

test('a URDF with an STL mesh (package:// path): the mesh is inlined, loaded and drawn', async () => {
  const pkg = join(out, 'meshrobot');
  mkdirSync(join(pkg, 'meshes'), { recursive: true });
  writeFileSync(join(pkg, 'meshes', 'torso.stl'), stlBox([0.15, 0.25, 0.6]));
  const urdf = readFileSync(join(src, 'robots', 'draco2', 'draco2.urdf'), 'utf8');
  const visual = '<geometry><box size="0.15 0.25 0.3"/></geometry>';
  assert.ok(urdf.includes(visual), 'the Torso visual of draco2.urdf');
  // Only the first occurrence (the visual; the collision box follows it).
  writeFileSync(join(pkg, 'draco2_mesh.urdf'), urdf.replace(visual, '<geometry><mesh filename="package://meshrobot/meshes/torso.stl"/></geometry>'));
  const page = join(out, 'mesh.html');
  sh(['view', join(cmp, 'wblc_fixed'), '--robot', join(pkg, 'draco2_mesh.urdf'), '--out', page]);
  const prim = (await show(single, 't=0.2', 'primitive_torso.png')).st.views[0].runs[0];
  const { st, img } = await show(page, 't=0.2', 'mesh_torso.png');
  const r = st.views[0].runs[0];
  assert.deepEqual(r.meshes, { loaded: 1, failed: [] });
  // The mesh torso is 0.3 m taller than the box it replaces, centred at the same place: the
  // robot's top rises by 0.15 m (upright at this time).
  const rise = r.world.max[2] - prim.world.max[2];
  assert.ok(Math.abs(rise - 0.15) < 0.01, `top rose by ${rise} m, expected 0.15 m`);
  assertRobotDrawn(st, img, st.views[0], r);
});

test('served on 127.0.0.1: the same page over HTTP', async () => {
  const server = spawn(pushbench, ['view', cmp, '--port', '0', '--rate', String(RATE)], { cwd: src, stdio: ['ignore', 'pipe', 'pipe'] });
  try {
    const url = await new Promise((resolve, reject) => {
      let text = '';
      const timer = setTimeout(() => reject(new Error(`no URL printed: ${text}`)), 60000);
      server.stdout.on('data', (d) => {
        text += d;
        const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(text);
        if (m) { clearTimeout(timer); resolve(m[0]); }
      });
      server.on('exit', (code) => reject(new Error(`server exited (${code}): ${text}`)));
    });
    const st = await browser.open(url + '?test=1&t=1.5', 'window.pbStatus && (window.pbStatus.ready || window.pbStatus.error) && window.pbStatus');
    assert.equal(st.error, null);
    assert.equal(st.runs.length, 2);
    assert.equal(st.views.length, 2);
  } finally {
    server.kill();
  }
});
