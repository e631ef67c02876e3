/**
 * The rotation math module of the deck: pure TypeScript, no DOM, no three.js.
 * Every live scene and every exercise reads its numbers from here.
 *
 * Conventions (stated once, here):
 * - radians; `Vec2 = readonly [number, number]`, `Vec3 = readonly [number, number, number]`;
 * - `Quat = { readonly w: number; readonly x: number; readonly y: number; readonly z: number }` (the slides' (w, v) order); `Complex = { readonly re: number; readonly im: number }`;
 * - matrices are flat, row-major, readonly number arrays (Mat2: 4, Mat3: 9, Mat4: 16) acting on column vectors (v' = M v), so `m[r * n + c]` reads like the slides' M_rc;
 * - `quat.mul(a, b)` is the Hamilton product a⊗b: the rotation that applies b first, then a (the slides' right-to-left rule);
 * - Euler `kind: 'euler'` = intrinsic (moving axes): R = R_o0(a0)·R_o1(a1)·R_o2(a2); `kind: 'fixed'` = extrinsic (fixed axes): R = R_o2(a2)·R_o1(a1)·R_o0(a0), where `angles[i]` turns about axis `order[i]`. All 12 orders: XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ.
 * - stereographic projection (stereo.ts) is from −1 onto the space through 0 orthogonal to the real axis: q ↦ (x, y, z)/(1 + w), −1 ↦ null (infinity);
 * - rotation vector = θ·r̂ (radians); the converter's forms (forms.ts) read and write lists of numbers, listing what is wrong instead of fixing it silently.
 *
 * Functions are small and pure (gl-matrix style, but returning new values); degenerate input has a
 * defined, documented result and finite input never gives NaN.
 */
export * from './types';
export * from './epsilon';
export * as vec from './vec';
export * as angle2d from './angle2d';
export * as mat2 from './mat2';
export * as mat3 from './mat3';
export * as mat4 from './mat4';
export * as euler from './euler';
export * as axisAngle from './axis-angle';
export * as complex from './complex';
export * as quat from './quat';
export * as spline from './spline';
export * as rotationVector from './rotation-vector';
export * as forms from './forms';
export * as stereo from './stereo';
