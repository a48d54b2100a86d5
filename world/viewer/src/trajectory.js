// Decoder of the binary trajectory `pushbench view` exports (format version 1,
// docs/viewer.md; written by world/host/src/trajectory.cpp).

export const TRAJECTORY_MAGIC = 'PBTR';
export const TRAJECTORY_VERSION = 1;

const TYPES = { f32: [Float32Array, 4], f64: [Float64Array, 8] };

// Bytes of a base64 string (atob is in browsers and in node >= 16).
export function base64ToBytes(s) {
  const bin = atob(s);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out;
}

// Decodes one trajectory. `bytes` is an ArrayBuffer or a Uint8Array.
// Returns { header, run, frames, ticks, controlPeriod, time, channels, get(name, reduce) };
// throws an Error naming the problem for anything that is not a valid version-1 file.
export function decodeTrajectory(bytes) {
  const u8 = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  if (u8.byteLength < 16) throw new Error('trajectory: too short for a header');
  const magic = String.fromCharCode(u8[0], u8[1], u8[2], u8[3]);
  if (magic !== TRAJECTORY_MAGIC) throw new Error(`trajectory: bad magic '${magic}'`);
  const dv = new DataView(u8.buffer, u8.byteOffset, u8.byteLength);
  const version = dv.getUint32(4, true);
  if (version !== TRAJECTORY_VERSION) throw new Error(`trajectory: version ${version}, this viewer reads ${TRAJECTORY_VERSION}`);
  const hlen = dv.getUint32(8, true);
  if (16 + hlen > u8.byteLength) throw new Error('trajectory: header runs past the end');
  const header = JSON.parse(new TextDecoder().decode(u8.subarray(16, 16 + hlen)));
  if (header.format !== 'pushbench-trajectory') throw new Error('trajectory: not a pushbench trajectory');
  const F = header.frames;
  if (!Number.isInteger(F) || F < 1) throw new Error('trajectory: no frames');
  // The arrays are 8-byte aligned in the file; copy the payload once so that
  // typed-array views are aligned whatever the buffer's own offset.
  const payloadStart = 16 + hlen;
  const payload = u8.slice(payloadStart).buffer;
  const channels = new Map();
  for (const a of header.arrays) {
    const t = TYPES[a.type];
    if (!t) throw new Error(`trajectory: array '${a.channel}': unknown type '${a.type}'`);
    if (a.length !== F) throw new Error(`trajectory: array '${a.channel}': ${a.length} values for ${F} frames`);
    if (a.offset % t[1] !== 0 || a.offset + a.length * t[1] > payload.byteLength)
      throw new Error(`trajectory: array '${a.channel}' (${a.reduce}) lies outside the payload`);
    const view = new t[0](payload, a.offset, a.length);
    if (!channels.has(a.channel)) channels.set(a.channel, {});
    channels.get(a.channel)[a.reduce] = view;
  }
  const time = channels.get('time')?.sample;
  if (!time) throw new Error('trajectory: no time array');
  for (let f = 1; f < F; ++f)
    if (!(time[f] > time[f - 1])) throw new Error(`trajectory: time not increasing at frame ${f}`);
  return {
    header,
    run: header.run ?? {},
    frames: F,
    ticks: header.ticks,
    stride: header.stride,
    controlPeriod: header.control_period,
    time,
    channels,
    // The array of a channel (reduce: 'sample' | 'min' | 'max'), or undefined.
    get(name, reduce = 'sample') {
      return channels.get(name)?.[reduce];
    },
    // Channel names starting with `prefix`, in file order.
    names(prefix = '') {
      return [...channels.keys()].filter((n) => n.startsWith(prefix));
    },
  };
}

// The end of the replayed span: the last frame's tick plus one control period
// (the time at which the run stopped).
export function endTime(traj) {
  return traj.time[traj.frames - 1] + traj.controlPeriod;
}
