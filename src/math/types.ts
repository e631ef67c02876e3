// Shared types of the math module; the conventions are stated once, in index.ts.

/** A 2D vector (x, y). */
export type Vec2 = readonly [number, number];
/** A 3D vector (x, y, z). */
export type Vec3 = readonly [number, number, number];
/** A quaternion in the slides' (w, v) order: w + xi + yj + zk. */
export type Quat = { readonly w: number; readonly x: number; readonly y: number; readonly z: number };
/** A complex number re + im·i. */
export type Complex = { readonly re: number; readonly im: number };
/** 2×2 matrix, row-major: m[r * 2 + c]. */
export type Mat2 = readonly number[];
/** 3×3 matrix, row-major: m[r * 3 + c]. */
export type Mat3 = readonly number[];
/** 4×4 matrix, row-major: m[r * 4 + c]. */
export type Mat4 = readonly number[];
/** Axis order of an Euler/fixed-angle triple: Tait-Bryan or proper Euler. */
export type EulerOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX' | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';
/** 'euler' = intrinsic (moving axes), 'fixed' = extrinsic (fixed axes). */
export type EulerKind = 'euler' | 'fixed';
