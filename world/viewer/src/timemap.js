// Replay time -> frames, and the playback clock. Pure functions (unit-tested).

// Index of the last frame whose time is <= t (0 before the first frame, the
// last frame after the end). `time` is increasing.
export function frameIndex(time, t) {
  const n = time.length;
  if (!(t >= time[0])) return 0;
  if (t >= time[n - 1]) return n - 1;
  let lo = 0, hi = n - 1;  // time[lo] <= t < time[hi]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (time[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

// The two frames around t and the blend between them: value = (1-a) v[i0] + a v[i1].
// Outside the recorded span the nearest end frame is held (a = 0).
export function sampleAt(time, t) {
  const i0 = frameIndex(time, t);
  const i1 = Math.min(i0 + 1, time.length - 1);
  if (i1 === i0 || !(t > time[i0])) return { i0, i1: i0, a: 0 };
  return { i0, i1, a: Math.min(1, (t - time[i0]) / (time[i1] - time[i0])) };
}

export function lerpAt(values, s) {
  return s.a === 0 ? values[s.i0] : values[s.i0] + s.a * (values[s.i1] - values[s.i0]);
}

// A clock on [t0, t1] that advances by wall time x speed while playing and
// stops (pauses) at t1.
export class Playback {
  constructor(t0, t1, { speed = 1, t = t0 } = {}) {
    this.t0 = t0;
    this.t1 = t1;
    this.speed = speed;
    this.playing = false;
    this.t = Math.min(t1, Math.max(t0, t));
  }
  seek(t) {
    this.t = Math.min(this.t1, Math.max(this.t0, t));
    return this.t;
  }
  play() {
    if (this.t >= this.t1) this.t = this.t0;  // play at the end restarts
    this.playing = true;
  }
  pause() {
    this.playing = false;
  }
  // Advance by `dtWall` seconds of wall time; returns the new replay time.
  advance(dtWall) {
    if (!this.playing || !(dtWall > 0)) return this.t;
    this.t = Math.min(this.t1, this.t + dtWall * this.speed);
    if (this.t >= this.t1) this.playing = false;
    return this.t;
  }
}

// The span several runs are replayed over together: from the earliest start
// to the latest end (a run that ended earlier holds its last frame).
export function commonSpan(runs) {
  let t0 = Infinity, t1 = -Infinity;
  for (const r of runs) {
    t0 = Math.min(t0, r.t0);
    t1 = Math.max(t1, r.t1);
  }
  return [t0, t1];
}
