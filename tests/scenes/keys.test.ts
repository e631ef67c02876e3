// The scenes' keyboard steps (src/scenes/kit/keys.ts): which way an arrow points, how far one press
// turns or moves, and where a 3D handle lands on its sphere or plane.
import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import {
  arrowAmount,
  arrowOf,
  FINE_TURN_DEG,
  stepOnPlane,
  stepOnSphere,
  TURN_DEG,
  turnDeg,
  turnPoint,
  zoomOf,
} from '../../src/scenes/kit/keys';
import { angleValue, dragAngleDeg, stepKey } from '../../src/scenes/kit/2d/drag';

const RAD = Math.PI / 180;

describe('arrow keys', () => {
  it('point the way they show, y up; other keys are no arrow', () => {
    expect(arrowOf('ArrowLeft')).toEqual([-1, 0]);
    expect(arrowOf('ArrowRight')).toEqual([1, 0]);
    expect(arrowOf('ArrowUp')).toEqual([0, 1]);
    expect(arrowOf('ArrowDown')).toEqual([0, -1]);
    expect(arrowOf('a')).toBeNull();
    expect(arrowOf('PageDown')).toBeNull();
  });

  it('read as a slider: → and ↑ increase, ← and ↓ decrease', () => {
    expect(arrowAmount(1, 0)).toBe(1);
    expect(arrowAmount(0, 1)).toBe(1);
    expect(arrowAmount(-1, 0)).toBe(-1);
    expect(arrowAmount(0, -1)).toBe(-1);
  });

  it('+ (or =) zooms in, − zooms out', () => {
    expect(zoomOf('+')).toBe(1);
    expect(zoomOf('=')).toBe(1);
    expect(zoomOf('-')).toBe(-1);
    expect(zoomOf('x')).toBe(0);
  });
});

describe('turning a 2D angle handle', () => {
  it('one press is 5°, with Shift 1°, counterclockwise for → and ↑', () => {
    expect(TURN_DEG).toBe(5);
    expect(FINE_TURN_DEG).toBe(1);
    expect(turnDeg(1, 0, false)).toBe(5);
    expect(turnDeg(0, 1, false)).toBe(5);
    expect(turnDeg(-1, 0, false)).toBe(-5);
    expect(turnDeg(0, -1, true)).toBe(-1);
  });

  it('turns the point about the origin or a centre', () => {
    const out = [0, 0];
    turnPoint(1, 0, 90, out);
    expect(out[0]).toBeCloseTo(0, 12);
    expect(out[1]).toBeCloseTo(1, 12);
    turnPoint(2, 1, 180, out, 1, 1);
    expect(out[0]).toBeCloseTo(0, 12);
    expect(out[1]).toBeCloseTo(1, 12);
  });

  it('dragged to its turned spot, an angle handle at 30° reads 35° (and 29° with Shift and ←)', () => {
    const out = [0, 0];
    turnPoint(Math.cos(30 * RAD), Math.sin(30 * RAD), turnDeg(1, 0, false), out);
    expect(Math.round(dragAngleDeg(30, out[0], out[1]))).toBe(35);
    turnPoint(Math.cos(30 * RAD), Math.sin(30 * RAD), turnDeg(-1, 0, true), out);
    expect(Math.round(dragAngleDeg(30, out[0], out[1]))).toBe(29);
    // Past a whole turn the angle keeps counting, as a drag round does.
    turnPoint(Math.cos(358 * RAD), Math.sin(358 * RAD), turnDeg(0, 1, false), out);
    expect(Math.round(dragAngleDeg(358, out[0], out[1]))).toBe(363);
  });
});

describe('a 2D handle that sets one number', () => {
  it('steps it by its step (Shift: a fifth), → and ↑ up, ← and ↓ down, kept in its range', () => {
    let t = 0.5;
    const key = stepKey(
      () => t,
      (v) => (t = Math.round(v * 100) / 100),
      0.05,
    );
    if (typeof key !== 'function') throw new Error('stepKey gives a key function');
    key(1, 0, false);
    expect(t).toBe(0.55);
    key(-1, 0, true);
    expect(t).toBe(0.54);
    key(0, -1, false);
    expect(t).toBe(0.49);
    t = 0.98;
    key(0, 1, false);
    expect(t).toBe(1);
    t = 0.02;
    key(-1, 0, false);
    expect(t).toBe(0);
  });

  it('an angle handle tells a screen reader its angle, with a true minus sign', () => {
    expect(angleValue('θ', 30)).toEqual({ now: 30, text: 'θ = 30°' });
    expect(angleValue('φ', -45)).toEqual({ now: -45, text: 'φ = −45°' });
  });
});

describe('a 3D handle on a sphere', () => {
  const out = new Vector3();
  const scratch = new Vector3();
  const O = new Vector3();
  const AWAY = new Vector3(0, 0, -1);

  it('goes one step along the great circle towards the screen direction', () => {
    stepOnSphere(new Vector3(1, 0, 0), O, 1, new Vector3(0, 1, 0), AWAY, 5 * RAD, out, scratch);
    expect(out.x).toBeCloseTo(Math.cos(5 * RAD), 12);
    expect(out.y).toBeCloseTo(Math.sin(5 * RAD), 12);
    expect(out.z).toBeCloseTo(0, 12);
    // A direction partly out of the sphere counts only along it: the same step.
    const slanted = new Vector3(1, 1, 0).normalize();
    const again = stepOnSphere(new Vector3(1, 0, 0), O, 1, slanted, AWAY, 5 * RAD, new Vector3(), scratch);
    expect(again.distanceTo(out)).toBeLessThan(1e-12);
  });

  it('moves exactly the step angle from anywhere, staying on the sphere', () => {
    const p = new Vector3(0.3, 0.8, -0.52).normalize();
    stepOnSphere(p, O, 1, new Vector3(1, 0, 0), AWAY, 1 * RAD, out, scratch);
    expect(out.length()).toBeCloseTo(1, 12);
    expect(out.angleTo(p) / RAD).toBeCloseTo(1, 9);
    expect(out.x).toBeGreaterThan(p.x); // towards the right
  });

  it('pushed straight outwards on the rim, goes over it, away from the viewer', () => {
    stepOnSphere(new Vector3(1, 0, 0), O, 1, new Vector3(1, 0, 0), AWAY, 5 * RAD, out, scratch);
    expect(out.x).toBeCloseTo(Math.cos(5 * RAD), 12);
    expect(out.y).toBeCloseTo(0, 12);
    expect(out.z).toBeCloseTo(-Math.sin(5 * RAD), 12);
  });

  it('lands on the surface sphere (centre and radius), even from a point off it', () => {
    stepOnSphere(new Vector3(3, 0, 0), new Vector3(1, 0, 0), 2, new Vector3(0, 1, 0), AWAY, 90 * RAD, out, scratch);
    expect(out.x).toBeCloseTo(1, 12);
    expect(out.y).toBeCloseTo(2, 12);
    stepOnSphere(new Vector3(1.5, 0, 0), O, 2, new Vector3(0, 1, 0), AWAY, 0, out, scratch);
    expect(out.x).toBeCloseTo(2, 12);
  });
});

describe('a 3D handle on a plane', () => {
  const out = new Vector3();
  const UP = new Vector3(0, 1, 0);

  it('moves one step along the screen direction laid into the plane', () => {
    stepOnPlane(new Vector3(1, 0, 1), UP, new Vector3(0.6, 0.8, 0), new Vector3(0, 0, -1), 0.1, out);
    expect(out.x).toBeCloseTo(1.1, 12);
    expect(out.y).toBeCloseTo(0, 12);
    expect(out.z).toBeCloseTo(1, 12);
  });

  it('seen edge-on along the screen direction, moves along `away` instead', () => {
    stepOnPlane(new Vector3(1, 0, 1), UP, new Vector3(0, 1, 0), new Vector3(0, 0, -1), 0.1, out);
    expect(out.x).toBeCloseTo(1, 12);
    expect(out.z).toBeCloseTo(0.9, 12);
  });
});
