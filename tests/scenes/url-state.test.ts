import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { paramsFromQuery, queryFromParams } from '../../src/scenes/url-state';
import { parseHash } from '../../src/url/hash';
import { SCENES, onStep, resolveSceneParams, validateSceneParams, type SceneId } from '../../src/scenes/catalog';

const IDS = Object.keys(SCENES) as SceneId[];

describe('scene state in the URL', () => {
  it('reads typed values over the slide directive', () => {
    const p = paramsFromQuery('slerp-movers', { t: 0.25 }, { t: '0.75', mode: 'nlerp', flip: 'false' });
    expect(p).toMatchObject({ t: 0.75, mode: 'nlerp', flip: false });
    const q = paramsFromQuery('quaternion-box', {}, { axis: '1,0,-1', angle: '60', negate: '1' });
    expect(q).toMatchObject({ axis: [1, 0, -1], angle: 60, negate: true });
  });

  it('ignores garbage quietly: the directive (or the default) stands', () => {
    const base = { t: 0.25 };
    const garbage = { t: 'abc', mode: '<script>', flip: 'yes', negate: '2', unknown: '1', constructor: 'x' };
    const p = paramsFromQuery('slerp-movers', base, garbage);
    expect(p).toEqual(resolveSceneParams('slerp-movers', base));
    expect(paramsFromQuery('slerp-movers', base, { t: 'NaN' }).t).toBe(0.25);
    expect(paramsFromQuery('slerp-movers', base, { t: '1e400' }).t).toBe(0.25); // Infinity
    expect(paramsFromQuery('quaternion-box', {}, { axis: '1,2' }).axis).toEqual(SCENES['quaternion-box'].params.axis.default);
    expect(paramsFromQuery('quaternion-box', {}, { axis: '1,x,3' }).axis).toEqual(SCENES['quaternion-box'].params.axis.default);
  });

  it('clamps a value outside its range to the end its slider shows; integers are rounded (issue 11)', () => {
    const base = { t: 0.25 };
    expect(paramsFromQuery('slerp-movers', base, { t: '5' }).t).toBe(1);
    expect(paramsFromQuery('slerp-movers', base, { t: '-0.5' }).t).toBe(0);
    const axis = SCENES['quaternion-box'].params.axis;
    expect(paramsFromQuery('quaternion-box', {}, { axis: '9,-9,0.5' }).axis).toEqual([axis.max[0], axis.min[1], 0.5]);
    expect(paramsFromQuery('quaternion-box', {}, { axis: '1e400,0,0' }).axis).toEqual(axis.default); // Infinity is not a number
    for (const id of IDS) {
      for (const [k, spec] of Object.entries(SCENES[id].params)) {
        if (spec.type !== 'number' && spec.type !== 'integer') continue;
        expect(paramsFromQuery(id, {}, { [k]: String(spec.max + 1000) })[k], `${id}.${k}`).toBe(spec.max);
        expect(paramsFromQuery(id, {}, { [k]: String(spec.min - 1000) })[k], `${id}.${k}`).toBe(spec.min);
        if (spec.type === 'integer') expect(paramsFromQuery(id, {}, { [k]: String(spec.min + 0.6) })[k]).toBe(spec.min + 1);
      }
    }
    const keys = SCENES['spline-paths'].params;
    const far = '-50,2,1;-3.5,1.5,-2.5;0,0.1,2;2.5,1.5,-1.5;6,1.5,1';
    expect(paramsFromQuery('spline-paths', {}, { points: far }).points).toEqual([
      [keys.points.min[0], 2, 1],
      [-3.5, 1.5, -2.5],
      [0, keys.points.min[1], 2],
      [2.5, 1.5, -1.5],
      [6, 1.5, 1],
    ]);
  });

  it('puts an angle in degrees on its slider’s step: θ = 45.5 is 46°, as the slider and the readout show it (issue 24)', () => {
    expect(paramsFromQuery('quaternion-box', {}, { angle: '45.5' }).angle).toBe(46);
    expect(paramsFromQuery('quaternion-box', {}, { angle: '45.4' }).angle).toBe(45);
    expect(paramsFromQuery('quaternion-box', {}, { angle: '-45.5' }).angle).toBe(-46);
    // the near-lock a₁ = 89.9999 is the lock pose its slider shows (90), not "Ry(90°)" computed at 89.9999°
    expect(paramsFromQuery('euler-gimbal', {}, { a1: '89.9999' }).a1).toBe(90);
    let degrees = 0;
    for (const id of IDS) {
      for (const [k, spec] of Object.entries(SCENES[id].params)) {
        if (spec.type !== 'number' || spec.unit !== 'deg') continue;
        degrees++;
        expect(spec.step, `${id}.${k}`).toBe(1);
        const x = paramsFromQuery(id, {}, { [k]: String(spec.min + 10.6) })[k];
        expect(x, `${id}.${k}`).toBe(spec.min + 11);
        expect(onStep(spec, x as number)).toBe(x);
      }
    }
    expect(degrees).toBe(15); // every deg() parameter of the catalog
    // Numbers that are not angles keep their digits (a reload puts t where it was).
    expect(paramsFromQuery('slerp-movers', {}, { t: '0.1234' }).t).toBe(0.1234);
  });

  it('of a repeated key, keeps the last valid value (a trailing bad one does not wipe a good one)', () => {
    const base = { t: 0.25 };
    expect(paramsFromQuery('slerp-movers', base, { t: ['0.75', 'abc'] }).t).toBe(0.75);
    expect(paramsFromQuery('slerp-movers', base, { t: ['abc', '0.75'] }).t).toBe(0.75);
    expect(paramsFromQuery('slerp-movers', base, { t: ['0.5', '0.75', 'nine'] }).t).toBe(0.75);
    expect(paramsFromQuery('slerp-movers', base, { t: ['x', 'y'] }).t).toBe(0.25);
    expect(paramsFromQuery('quaternion-box', {}, parseHash('#/3?axis=1,0,0&axis=1,2', 99).query).axis).toEqual([1, 0, 0]);
  });

  it('writes only what differs from the slide, and reads back exactly what it wrote (full precision)', () => {
    const base = resolveSceneParams('slerp-movers', { t: 0.5 });
    expect(queryFromParams('slerp-movers', base, base)).toEqual({});
    const state = { ...base, t: 0.123456789, mode: 'euler-lerp' };
    const query = queryFromParams('slerp-movers', state, base);
    expect(query).toEqual({ t: '0.123456789', mode: 'euler-lerp' });
    expect(paramsFromQuery('slerp-movers', base, query)).toEqual(state);
    // two-vectors keeps normalised vectors: a reload must not move them (4 decimals did).
    const tv = resolveSceneParams('two-vectors', {});
    const u: [number, number, number] = [Math.SQRT1_2, 0, -Math.SQRT1_2];
    expect(paramsFromQuery('two-vectors', tv, queryFromParams('two-vectors', { ...tv, v1: u }, tv)).v1).toEqual(u);
  });

  it('reads back every in-range state exactly (property)', () => {
    const spec = SCENES['slerp-movers'].params.t;
    fc.assert(
      fc.property(fc.double({ min: spec.min, max: spec.max, noNaN: true }), (t) => {
        const base = resolveSceneParams('slerp-movers', {});
        const state = { ...base, t };
        return Object.is(paramsFromQuery('slerp-movers', base, queryFromParams('slerp-movers', state, base)).t, t === 0 ? 0 : t);
      }),
    );
  });

  it('always yields valid params for every scene, whatever the query (property)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...IDS),
        fc.dictionary(fc.string({ maxLength: 8 }), fc.string({ maxLength: 12 }), { maxKeys: 6 }),
        (id, query) => {
          const p = paramsFromQuery(id, {}, query);
          return validateSceneParams(id, p).length === 0 && Object.keys(p).length === Object.keys(SCENES[id].params).length;
        },
      ),
    );
  });

  describe('a list of points (spline-paths: edited control points and Hermite tangents, issue 11)', () => {
    const base = resolveSceneParams('spline-paths', {});
    type P = [number, number, number][];
    const edited = {
      ...base,
      points: [
        [-5, 2, 1],
        [-3.5, 1.5, -2.5],
        [0.123456, 1.5, 2],
        [2.5, 1.5, -1.5],
        [6, 4.5, -5],
      ] as P,
      tangents: [
        [5, 0, 0],
        [-2, 0, 3.3],
        [5, 0, 0],
        [5, 0, 0],
        [12, 0, -12],
      ] as P,
      others: true,
    };

    it('writes "x,y,z;x,y,z;…" only for what differs, and reads back what it wrote', () => {
      expect(queryFromParams('spline-paths', base, base)).toEqual({});
      const q = queryFromParams('spline-paths', edited, base);
      expect(q.points).toBe('-5,2,1;-3.5,1.5,-2.5;0.123456,1.5,2;2.5,1.5,-1.5;6,4.5,-5');
      expect(q.tangents).toBe('5,0,0;-2,0,3.3;5,0,0;5,0,0;12,0,-12');
      expect(q.others).toBe('true');
      const back = paramsFromQuery('spline-paths', {}, q);
      expect(back.points).toEqual(edited.points);
      expect(back.tangents).toEqual(edited.tangents);
      expect(back.others).toBe(true);
    });

    it('validates count and shape: a bad list leaves the slide’s points in place', () => {
      const bad = [
        '1,1,1;2,2,2', // too few
        '-5,2,1;-3.5,1.5,-2.5;0,1.5,2;2.5,1.5,-1.5;6,1.5,1;0,1,0', // too many
        '-5,2,1;-3.5,1.5;0,1.5,2;2.5,1.5,-1.5;6,1.5,1', // a pair
        '-5,2,1;-3.5,1.5,x;0,1.5,2;2.5,1.5,-1.5;6,1.5,1',
        '-5,2,1;;0,1.5,2;2.5,1.5,-1.5;6,1.5,1',
        '<script>',
        '',
      ];
      for (const raw of bad) expect(paramsFromQuery('spline-paths', {}, { points: raw }).points).toEqual(base.points);
      expect(validateSceneParams('spline-paths', { points: [[0, 1, 0]] })).toEqual(['"points" must be a list of 5 points']);
      expect(
        validateSceneParams('spline-paths', {
          tangents: [
            [0, 0, 0],
            [0, 0, 0],
            [0, 0, 0],
            [0, 0, 0],
            [13, 0, 0],
          ],
        })[0],
      ).toMatch(/"tangents" points must be/);
      expect(validateSceneParams('spline-paths', { points: 'nope' }).length).toBe(1);
      expect(validateSceneParams('spline-paths', { points: edited.points, tangents: edited.tangents, others: true })).toEqual([]);
    });
  });
});
