// Small geometric helpers of the viewer (unit-tested).

// Convex hull of 2-D points [[x, y], ...], counter-clockwise, without
// collinear points (Andrew's monotone chain).
export function convexHull(points) {
  const p = points.map((q) => [q[0], q[1]]).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [], upper = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  for (let i = p.length - 1; i >= 0; --i) {
    const q = p[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  upper.pop();
  lower.pop();
  return lower.concat(upper);
}

// The value of larger magnitude of an interval's [min, max]: the peak a
// constant-direction push reached in it.
export function peakOf(min, max) {
  return Math.abs(max) >= Math.abs(min) ? max : min;
}

// Plot data of a reduced channel: two points per frame at the frame time,
// the interval's min and max, ordered so that the line continues from the
// previous point (the vertical segment covers the whole interval).
export function minMaxPoints(time, min, max) {
  const n = time.length;
  const x = new Float64Array(2 * n), y = new Float64Array(2 * n);
  let prev = NaN;
  for (let f = 0; f < n; ++f) {
    const lo = min[f], hi = max[f];
    const hiFirst = Number.isFinite(prev) && Math.abs(prev - hi) < Math.abs(prev - lo);
    x[2 * f] = x[2 * f + 1] = time[f];
    y[2 * f] = hiFirst ? hi : lo;
    y[2 * f + 1] = hiFirst ? lo : hi;
    prev = y[2 * f + 1];
  }
  return { x, y };
}
