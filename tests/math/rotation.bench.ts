// `npm run bench`: src/math against three.js and gl-matrix in the same run.
// Each task processes the same 1024 pre-generated inputs per call (ops/s below = calls of 1024
// operations), and folds every component of every result into a sink so nothing is optimized away. Ours returns a new
// value per operation (the API); three.js and gl-matrix write into a reused target (their idiom).
import { bench, describe } from 'vitest';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { mat3 as gmat3, quat as gquat, vec3 as gvec3 } from 'gl-matrix';
import { euler, quat, type Quat, type Vec3 } from '../../src/math';
import { randomQuat, randomVec, rng } from './helpers';

const N = 1024;
const r = rng(12345);
const qa: Quat[] = [],
  qb: Quat[] = [],
  vs: Vec3[] = [],
  ts: number[] = [],
  angles: Vec3[] = [];
for (let i = 0; i < N; i++) {
  qa.push(randomQuat(r));
  qb.push(randomQuat(r));
  vs.push(randomVec(r, 5));
  ts.push(r());
  angles.push([(2 * r() - 1) * Math.PI, (2 * r() - 1) * Math.PI, (2 * r() - 1) * Math.PI]);
}
// three.js and gl-matrix copies of the same data
const ta = qa.map((q) => new Quaternion(q.x, q.y, q.z, q.w)),
  tb = qb.map((q) => new Quaternion(q.x, q.y, q.z, q.w));
const tv = vs.map((v) => new Vector3(...v));
const te = angles.map((a) => new Euler(a[0], a[1], a[2], 'XYZ'));
const ga = qa.map((q) => new Float64Array([q.x, q.y, q.z, q.w])),
  gb = qb.map((q) => new Float64Array([q.x, q.y, q.z, q.w]));
const gv = vs.map((v) => new Float64Array(v));
const gdeg = angles.map((a) => a.map((x) => (x * 180) / Math.PI));
const tq = new Quaternion(),
  tvo = new Vector3(),
  tm = new Matrix4();
const gq = new Float64Array(4),
  gvo = new Float64Array(3),
  gm = new Float64Array(9);

// Functions are read once here, so no task pays for namespace/interop property lookups in its loop.
const qmul = quat.mul,
  qrotate = quat.rotate,
  qslerp = quat.slerp,
  eToMat3 = euler.toMat3;
const gmultiply = gquat.multiply,
  gtransformQuat = gvec3.transformQuat,
  gslerp = gquat.slerp,
  gfromEuler = gquat.fromEuler,
  gfromQuat = gmat3.fromQuat;

let sink = 0;
const opts = { time: 1000, warmupTime: 200 };

describe('quat.mul (×1024)', () => {
  bench(
    'orientation quat.mul',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const q = qmul(qa[i], qb[i]);
        s += q.w + q.x + q.y + q.z;
      }
      sink += s;
    },
    opts,
  );
  bench(
    'three.js Quaternion.multiplyQuaternions',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const q = tq.multiplyQuaternions(ta[i], tb[i]);
        s += q.w + q.x + q.y + q.z;
      }
      sink += s;
    },
    opts,
  );
  bench(
    'gl-matrix quat.multiply',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const q = gmultiply(gq, ga[i], gb[i]);
        s += q[3] + q[0] + q[1] + q[2];
      }
      sink += s;
    },
    opts,
  );
});

describe('quat.rotate (×1024)', () => {
  bench(
    'orientation quat.rotate',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const v = qrotate(qa[i], vs[i]);
        s += v[0] + v[1] + v[2];
      }
      sink += s;
    },
    opts,
  );
  bench(
    'three.js Vector3.applyQuaternion',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const v = tvo.copy(tv[i]).applyQuaternion(ta[i]);
        s += v.x + v.y + v.z;
      }
      sink += s;
    },
    opts,
  );
  bench(
    'gl-matrix vec3.transformQuat',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const v = gtransformQuat(gvo, gv[i], ga[i]);
        s += v[0] + v[1] + v[2];
      }
      sink += s;
    },
    opts,
  );
});

describe('quat.slerp (×1024)', () => {
  bench(
    'orientation quat.slerp',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const q = qslerp(qa[i], qb[i], ts[i]);
        s += q.w + q.x + q.y + q.z;
      }
      sink += s;
    },
    opts,
  );
  bench(
    'three.js Quaternion.slerpQuaternions',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const q = tq.slerpQuaternions(ta[i], tb[i], ts[i]);
        s += q.w + q.x + q.y + q.z;
      }
      sink += s;
    },
    opts,
  );
  bench(
    'gl-matrix quat.slerp',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const q = gslerp(gq, ga[i], gb[i], ts[i]);
        s += q[3] + q[0] + q[1] + q[2];
      }
      sink += s;
    },
    opts,
  );
});

describe('euler.toMat3 (×1024)', () => {
  bench(
    'orientation euler.toMat3 (XYZ euler)',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const m = eToMat3(angles[i], 'XYZ', 'euler');
        s += m[0] + m[4] + m[8] + m[1];
      }
      sink += s;
    },
    opts,
  );
  bench(
    'three.js Matrix4.makeRotationFromEuler',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const m = tm.makeRotationFromEuler(te[i]).elements;
        s += m[0] + m[5] + m[10] + m[4];
      }
      sink += s;
    },
    opts,
  );
  bench(
    'gl-matrix quat.fromEuler + mat3.fromQuat',
    () => {
      let s = 0;
      for (let i = 0; i < N; i++) {
        const d = gdeg[i];
        const m = gfromQuat(gm, gfromEuler(gq, d[0], d[1], d[2], 'xyz'));
        s += m[0] + m[4] + m[8] + m[3];
      }
      sink += s;
    },
    opts,
  );
});

// keep the sink observable
export const benchSink = () => sink;
