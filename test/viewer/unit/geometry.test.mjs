// Support polygon hull, push peak, and the min/max plot points.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { convexHull, minMaxPoints, peakOf } from '../../../world/viewer/src/geometry.js';

const area = (p) => p.reduce((s, a, i) => { const b = p[(i + 1) % p.length]; return s + a[0] * b[1] - b[0] * a[1]; }, 0) / 2;

test('convexHull: counter-clockwise hull of two line feet, interior and collinear points dropped', () => {
  const feet = [[0.1, 0.1], [-0.1, 0.1], [0.1, -0.1], [-0.1, -0.1], [0, 0], [0.0, 0.1]];
  const h = convexHull(feet);
  assert.equal(h.length, 4);
  assert.ok(Math.abs(area(h) - 0.04) < 1e-12);
  assert.ok(area(h) > 0, 'counter-clockwise');
  assert.deepEqual(convexHull([[1, 2]]), [[1, 2]]);
  assert.equal(convexHull([]).length, 0);
  // Every input point is inside or on the hull.
  const pts = Array.from({ length: 200 }, () => [Math.random(), Math.random()]);
  const hull = convexHull(pts);
  for (const q of pts)
    for (let i = 0; i < hull.length; ++i) {
      const a = hull[i], b = hull[(i + 1) % hull.length];
      assert.ok((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) >= -1e-12);
    }
});

test('peakOf picks the extreme of larger magnitude', () => {
  assert.equal(peakOf(-700, 0), -700);
  assert.equal(peakOf(0, 12), 12);
  assert.equal(peakOf(-3, 5), 5);
  assert.equal(peakOf(0, 0), 0);
});

test('minMaxPoints keeps each interval extreme and continues the line', () => {
  const time = [0, 1, 2];
  const { x, y } = minMaxPoints(time, [0, -1496, 3], [1, 2, 3]);
  assert.deepEqual([...x], [0, 0, 1, 1, 2, 2]);
  assert.equal(Math.min(...y), -1496, 'the one-tick impact survives');
  assert.equal(Math.max(...y), 3);
  // Frame 1 starts from the extreme nearer to the previous point (1 -> 2 first).
  assert.deepEqual([...y], [0, 1, 2, -1496, 3, 3]);
});
