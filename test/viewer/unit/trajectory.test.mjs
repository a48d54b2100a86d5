// The trajectory decoder against files built here byte by byte from the
// format description (docs/viewer.md), and its rejection of broken files.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { base64ToBytes, decodeTrajectory, endTime } from '../../../world/viewer/src/trajectory.js';

// A version-1 file: header JSON padded to 8 bytes, arrays 8-byte aligned.
function encode({ frames, arrays, run = {}, version = 1, ticks = frames, stride = 1, dt = 0.001, pad = ' ' }) {
  let offset = 0;
  const meta = [], chunks = [];
  for (const a of arrays) {
    const T = a.type === 'f64' ? Float64Array : Float32Array;
    const bytes = new Uint8Array(new T(a.values).buffer);
    meta.push({ channel: a.channel, reduce: a.reduce ?? 'sample', type: a.type ?? 'f32', offset, length: a.length ?? a.values.length });
    const padded = new Uint8Array(Math.ceil(bytes.length / 8) * 8);
    padded.set(bytes);
    chunks.push(padded);
    offset += padded.length;
  }
  let header = JSON.stringify({ format: 'pushbench-trajectory', version, frames, ticks, stride, control_period: dt, rate: 100, run, arrays: meta });
  while (header.length % 8) header += pad;
  const h = new TextEncoder().encode(header);
  const out = new Uint8Array(16 + h.length + offset);
  out.set([0x50, 0x42, 0x54, 0x52]);  // "PBTR"
  const dv = new DataView(out.buffer);
  dv.setUint32(4, version, true);
  dv.setUint32(8, h.length, true);
  out.set(h, 16);
  let at = 16 + h.length;
  for (const c of chunks) { out.set(c, at); at += c.length; }
  return out;
}

const sample = () => encode({
  frames: 3, ticks: 21, stride: 10, dt: 0.001, run: { label: 'a', disturbances: [] },
  arrays: [
    { channel: 'time', type: 'f64', values: [0, 0.01, 0.02] },
    { channel: 'com.y', values: [0.5, 0.25, -1] },
    { channel: 'com.y', reduce: 'min', values: [0.4, -1496, -1] },
    { channel: 'com.y', reduce: 'max', values: [0.6, 0.3, -1] },
    { channel: 'q.knee', values: [1, 2, 3] },
  ],
});

test('decodes frames, channels and their reductions', () => {
  const t = decodeTrajectory(sample());
  assert.equal(t.frames, 3);
  assert.equal(t.ticks, 21);
  assert.equal(t.stride, 10);
  assert.equal(t.controlPeriod, 0.001);
  assert.deepEqual([...t.time], [0, 0.01, 0.02]);
  assert.ok(t.time instanceof Float64Array);
  assert.deepEqual([...t.get('com.y')], [0.5, 0.25, -1]);
  assert.deepEqual([...t.get('com.y', 'min')], [Math.fround(0.4), -1496, -1]);
  assert.deepEqual([...t.get('com.y', 'max')], [Math.fround(0.6), Math.fround(0.3), -1]);
  assert.equal(t.get('q.knee', 'min'), undefined);
  assert.equal(t.get('nope'), undefined);
  assert.deepEqual(t.names('q.'), ['q.knee']);
  assert.equal(t.run.label, 'a');
  assert.ok(Math.abs(endTime(t) - 0.021) < 1e-15);
});

test('decodes from a Uint8Array at any byte offset (copies to aligned storage)', () => {
  const bytes = sample();
  const shifted = new Uint8Array(bytes.length + 3);
  shifted.set(bytes, 3);
  const t = decodeTrajectory(shifted.subarray(3));
  assert.deepEqual([...t.get('q.knee')], [1, 2, 3]);
  assert.deepEqual([...t.time], [0, 0.01, 0.02]);
});

test('base64 round trip', () => {
  const bytes = sample();
  const b64 = Buffer.from(bytes).toString('base64');
  assert.deepEqual(base64ToBytes(b64), bytes);
  assert.deepEqual([...decodeTrajectory(base64ToBytes(b64)).get('com.y')], [0.5, 0.25, -1]);
});

test('rejects broken files with a message', () => {
  const good = sample();
  const bad = (mutate, re) => {
    const b = good.slice();
    mutate(b);
    assert.throws(() => decodeTrajectory(b), re);
  };
  bad((b) => { b[0] = 0x58; }, /bad magic/);
  bad((b) => new DataView(b.buffer).setUint32(4, 2, true), /version 2/);
  bad((b) => new DataView(b.buffer).setUint32(8, 1e6, true), /past the end/);
  assert.throws(() => decodeTrajectory(good.subarray(0, 10)), /too short/);
  assert.throws(() => decodeTrajectory(good.subarray(0, good.length - 8)), /outside the payload/);
  assert.throws(() => decodeTrajectory(encode({ frames: 2, arrays: [{ channel: 'time', type: 'f64', values: [0, 0] }] })), /not increasing/);
  assert.throws(() => decodeTrajectory(encode({ frames: 2, arrays: [{ channel: 'x', values: [0, 1] }] })), /no time/);
  assert.throws(() => decodeTrajectory(encode({ frames: 2, arrays: [{ channel: 'time', type: 'f64', values: [0, 1] }, { channel: 'x', values: [1], length: 1 }] })), /1 values for 2 frames/);
  assert.throws(() => decodeTrajectory(encode({ frames: 1, arrays: [{ channel: 'time', type: 'i8', values: [0] }] })), /unknown type/);
});
