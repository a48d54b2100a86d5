// Replay time -> frame mapping and the playback clock.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { commonSpan, frameIndex, lerpAt, Playback, sampleAt } from '../../../world/viewer/src/timemap.js';

// Frames every 10 ms and a short last interval, as the exporter writes them.
const time = Float64Array.from([0, 0.01, 0.02, 0.03, 0.035]);

test('frameIndex: last frame at or before t, clamped at both ends', () => {
  assert.equal(frameIndex(time, -1), 0);
  assert.equal(frameIndex(time, NaN), 0);
  assert.equal(frameIndex(time, 0), 0);
  assert.equal(frameIndex(time, 0.0099), 0);
  assert.equal(frameIndex(time, 0.01), 1);
  assert.equal(frameIndex(time, 0.034), 3);
  assert.equal(frameIndex(time, 0.035), 4);
  assert.equal(frameIndex(time, 9), 4);
  // Against a linear scan on many random times.
  for (let k = 0; k < 1000; ++k) {
    const t = -0.01 + Math.random() * 0.06;
    let want = 0;
    for (let f = 0; f < time.length; ++f) if (time[f] <= t) want = f;
    assert.equal(frameIndex(time, t), want, `t=${t}`);
  }
});

test('sampleAt / lerpAt interpolate between the frames around t', () => {
  const v = Float32Array.from([0, 10, 20, 30, 40]);
  const s = sampleAt(time, 0.015);
  assert.equal(s.i0, 1);
  assert.equal(s.i1, 2);
  assert.ok(Math.abs(s.a - 0.5) < 1e-12);
  assert.ok(Math.abs(lerpAt(v, sampleAt(time, 0.015)) - 15) < 1e-9);
  assert.ok(Math.abs(lerpAt(v, sampleAt(time, 0.0325)) - 35) < 1e-9);  // short last interval
  assert.equal(lerpAt(v, sampleAt(time, 0.02)), 20);                   // exactly on a frame
  assert.equal(lerpAt(v, sampleAt(time, -5)), 0);                      // held before the start
  assert.equal(lerpAt(v, sampleAt(time, 5)), 40);                      // and after the end
  assert.deepEqual(sampleAt(Float64Array.from([0]), 3), { i0: 0, i1: 0, a: 0 });
});

test('Playback: wall time x speed, stops at the end, play restarts', () => {
  const p = new Playback(0, 2, { speed: 0.25 });
  assert.equal(p.advance(1), 0, 'paused clock does not move');
  p.play();
  assert.equal(p.advance(1), 0.25);
  p.speed = 2;
  assert.equal(p.advance(0.5), 1.25);
  assert.equal(p.advance(-1), 1.25, 'no running backwards');
  assert.equal(p.advance(10), 2);
  assert.equal(p.playing, false, 'stops at the end');
  p.play();
  assert.equal(p.t, 0, 'play at the end restarts');
  assert.equal(p.seek(-3), 0);
  assert.equal(p.seek(7), 2);
  assert.equal(new Playback(1, 2, { t: 5 }).t, 2);
});

test('commonSpan covers every run (one that ended early holds its last frame)', () => {
  assert.deepEqual(commonSpan([{ t0: 0, t1: 3 }, { t0: 0, t1: 2.13 }]), [0, 3]);
  assert.deepEqual(commonSpan([{ t0: 0.5, t1: 1 }]), [0.5, 1]);
});
