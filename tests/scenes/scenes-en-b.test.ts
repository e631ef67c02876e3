// The English of nine scenes (issue 28: quaternion-box, quaternion-compose, rotate-about-point,
// rotation-2d, rotation-converter, slerp-movers, sphere-paths, spline-paths, two-vectors): with the
// window's language mocked to 'en', their descriptions, readout lines, notes and messages are English
// and say the same numbers as the Korean. The shared phrases of kit/words.ts (a rotation as its axis
// and angle) are that file's to translate: they are cut out of a text before it is checked.
import { describe, expect, it, vi } from 'vitest';

vi.mock('../../src/i18n/lang', async (importOriginal) => ({
  ...(await importOriginal<typeof import('../../src/i18n/lang')>()),
  lang: () => 'en',
}));

import { quat, type Vec3 } from '../../src/math';
import { resolveSceneParams } from '../../src/scenes/catalog';
import { rotationWords, turnWords } from '../../src/scenes/kit/words';
import { quaternionBoxModel } from '../../src/scenes/quaternion-box/logic';
import { describeBox } from '../../src/scenes/quaternion-box/describe';
import { boxLabels, boxLines } from '../../src/scenes/quaternion-box/text';
import { composeModel } from '../../src/scenes/quaternion-compose/logic';
import { describeCompose } from '../../src/scenes/quaternion-compose/describe';
import { rotateAboutPointModel } from '../../src/scenes/rotate-about-point/logic';
import { describeRotateAboutPoint } from '../../src/scenes/rotate-about-point/describe';
import { rotation2dModel } from '../../src/scenes/rotation-2d/logic';
import { describeRotation2D } from '../../src/scenes/rotation-2d/describe';
import { rotation2dNote } from '../../src/scenes/rotation-2d/text';
import { converterModel, type ConverterState } from '../../src/scenes/rotation-converter/logic';
import { describeConverter } from '../../src/scenes/rotation-converter/describe';
import { FORM_NAMES } from '../../src/scenes/rotation-converter/messages';
import { parseList } from '../../src/scenes/rotation-converter/parse';
import { slerpMoversModel, MODES } from '../../src/scenes/slerp-movers/logic';
import { describeSlerpMovers } from '../../src/scenes/slerp-movers/describe';
import { formula, note } from '../../src/scenes/slerp-movers/text';
import { keyQuats, quatAt } from '../../src/scenes/sphere-paths/logic';
import { describeSpherePaths } from '../../src/scenes/sphere-paths/describe';
import { ROTATION_HEADING, summaryText } from '../../src/scenes/sphere-paths/text';
import { pose, KEY_QUATS } from '../../src/scenes/spline-paths/logic';
import { describeSpline } from '../../src/scenes/spline-paths/describe';
import { CAPTIONS, seamNote } from '../../src/scenes/spline-paths/text';
import { twoVectorsModel, FORMULAS } from '../../src/scenes/two-vectors/logic';
import { describeTwoVectors } from '../../src/scenes/two-vectors/describe';
import { twoVectorsText } from '../../src/scenes/two-vectors/text';

const HANGUL = /[\uAC00-\uD7A3]/;

/** `text` with words.ts's phrases `shared` cut out: what this file's scenes wrote must be English. */
function english(text: string, shared: readonly string[] = []): void {
  const own = shared.reduce((t, s) => t.split(s).join(''), text);
  expect(own, text).not.toMatch(HANGUL);
  expect(text).not.toMatch(/NaN|undefined|Infinity|\[object/);
}

const d = <T>(id: Parameters<typeof resolveSceneParams>[0], over: Record<string, unknown> = {}) =>
  ({ ...resolveSceneParams(id, {}), ...over }) as unknown as T;

describe('quaternion-box in English', () => {
  it('says the box’s rotation, q and p′ with the Korean’s numbers', () => {
    const s = { angle: 90, axis: [0, 1, 0] as Vec3, negate: false };
    const m = quaternionBoxModel(s);
    const turn = turnWords(m.rHat, 90, 3);
    const text = describeBox(m, s);
    expect(text).toBe(`Box: ${turn}, q = (0.707, 0, 0.707, 0). p′ = q p q⁻¹ = (0, 2.5, −2.5).`);
    english(text, [turn]);
  });

  it('−q: the same rotation about −r̂, by 270°', () => {
    const s = { angle: 90, axis: [0, 1, 0] as Vec3, negate: true };
    const m = quaternionBoxModel(s);
    const text = describeBox(m, s);
    expect(text).toContain('−q = (−0.707, 0, −0.707, 0) (the same rotation as q: 270° about −r̂)');
    english(text, [turnWords(m.rHat, 90, 3)]);
    for (const l of boxLines(m, s)) english(l.caption);
    expect(boxLines(m, s)[1].caption).toContain('largest difference 0');
  });

  it('a zero axis: no rotation, the identity said so', () => {
    const s = { angle: 45, axis: [0, 0, 0] as Vec3, negate: false };
    const m = quaternionBoxModel(s);
    expect(describeBox(m, s)).toMatch(/^The axis has length 0, so the box does not turn; q = \(1, 0, 0, 0\)/);
    expect(m.note).toContain('identity quaternion (1, 0, 0, 0)');
    expect(boxLines(m, s)[0].caption).toBe('No rotation (the axis is undefined): the identity quaternion $q = 1$');
    english(boxLabels(m, s).turned);
  });
});

describe('quaternion-compose in English', () => {
  it('each step: the turns so far and how far apart the boxes are', () => {
    expect(describeCompose(composeModel(0))).toBe('Step 0: neither box is rotated, q = (1, 0, 0, 0).');
    const one = describeCompose(composeModel(1));
    expect(one).toMatch(/^Step 1: the left box is turned Y 45°, q = \(0\.924, 0, 0\.383, 0\); the right box is turned X 90°/);
    const two = describeCompose(composeModel(2));
    expect(two).toContain('the left box is turned Y 45°, then X 90°');
    expect(two).toContain('the right box is turned X 90°, then Y 45°');
    expect(two).toMatch(/The boxes are [\d.]+° apart\.$/);
    for (const t of [one, two]) english(t);
  });
});

describe('rotate-about-point in English', () => {
  it('both ways, with the centres where the model puts them', () => {
    const m = rotateAboutPointModel(-45);
    const text = describeRotateAboutPoint(m, 'both');
    expect(text).toMatch(
      /^Rotation about y, θ = −45°: R·T turns the box about an axis through the origin, its center \(1\.5, 0, 1\.5\) → /,
    );
    expect(text).toContain('T·R turns it about its own center, which stays at d = (1.5, 0, 1.5)');
    expect(text).toMatch(/only the positions differ\.$/);
    english(text);
    expect(describeRotateAboutPoint(rotateAboutPointModel(0), 'both')).toMatch(/With no rotation the two results are the same\.$/);
  });
});

describe('rotation-2d in English', () => {
  it('p → Rp and the rotated basis', () => {
    const s = { theta: 90, x: 1, y: 0.5 };
    const m = rotation2dModel(s);
    expect(describeRotation2D(s, m)).toBe(
      'θ = 90°: p = (1, 0.5) → Rp = (−0.5, 1). Rotated basis x′ = (0, 1), y′ = (−1, 0) (the columns of R).',
    );
    expect(rotation2dNote(s, m)).toContain("column 1 $x'$ (red), column 2 $y'$ (green). $Rp = 1.00\\,x' + 0.50\\,y'$ (dashed)");
    const origin = { theta: 30, x: 0, y: 0 };
    expect(describeRotation2D(origin, rotation2dModel(origin))).toContain('p is the origin and stays there.');
  });
});

describe('rotation-converter in English', () => {
  const state = (over: Partial<ConverterState> & { focus?: string }) => d<ConverterState & { focus: string }>('rotation-converter', over);

  it('names the form typed and the rotation it reads as', () => {
    const s = state({ form: 'quat-wxyz', value: '√2/2, 0, 0, √2/2', focus: 'euler' });
    const m = converterModel(s);
    const turn = rotationWords(m.q, 3);
    const text = describeConverter(s, m);
    expect(text).toMatch(/^Typed as Quaternion \(w, x, y, z\)\. Box: /);
    expect(text).toContain('q = (0.707, 0, 0, 0.707).');
    expect(text).toMatch(/ angles \(.*°\)\.$/);
    english(text, [turn]);
    for (const f of Object.keys(m.messages) as (keyof typeof m.messages)[]) for (const msg of m.messages[f]) english(msg.text);
    english(m.boxLabel);
    for (const c of m.code) english(c.note);
  });

  it('says what it could not read, and why', () => {
    const s = state({ form: 'mat3', value: '1, 2, 3' });
    const m = converterModel(s);
    expect(describeConverter(s, m)).toBe('The 3×3 rotation matrix field could not be read, so the identity is shown.');
    expect(m.messages.mat3[0].text).toBe('Read 3 numbers: this field needs 9.');
    for (const f of Object.keys(m.messages) as (keyof typeof m.messages)[]) for (const msg of m.messages[f]) english(msg.text);
    expect(parseList('')).toEqual({ ok: false, message: 'Enter a value' });
    expect(Object.values(FORM_NAMES).join(' ')).not.toMatch(HANGUL);
  });

  it('warns at gimbal lock and fixes a non-unit quaternion with an English button', () => {
    const lock = converterModel(state({ form: 'euler', value: '10, 90, 20' }));
    expect(lock.messages.euler.map((x) => x.text).join(' ')).toMatch(/^Gimbal lock \(\$a_1 = 90\^\\circ\$\): infinitely many/);
    const big = converterModel(state({ form: 'quat-wxyz', value: '2, 0, 0, 0' }));
    const warn = big.messages['quat-wxyz'][0];
    expect(warn.text).toBe('$|q| = 2 \\neq 1$: not a unit quaternion. The rotation was computed from $q/|q|$.');
    expect(warn.fix?.label).toBe('Replace with q/|q|');
  });
});

describe('slerp-movers in English', () => {
  for (const mode of MODES)
    it(`${mode}: description, caption and note`, () => {
      const s = { t: 0.5, mode, flip: true, negate: false };
      const m = slerpMoversModel(s);
      const text = describeSlerpMovers(s, m);
      expect(text).toMatch(/v = 0\.5: B at \(/);
      english(text);
      english(formula(s, m).caption);
      english(note(s, m));
    });

  it('the long way says so, with the angles travelled', () => {
    const s = { t: 0.5, mode: 'slerp' as const, flip: false, negate: true };
    const m = slerpMoversModel(s);
    expect(describeSlerpMovers(s, m)).toMatch(/turned 138\.6° from A \(of 277\.2°, the long way\)\.$/);
    expect(note(s, m)).toContain('but not flipped → the long way: turned 138.6° of 277.2°');
  });
});

describe('sphere-paths in English', () => {
  it('the body at t and the other methods against slerp', () => {
    const s = d<Parameters<typeof describeSpherePaths>[0]>('sphere-paths', { t: 0.5, euler: true, matrix: true, nlerp: true });
    const keys = keyQuats(s);
    const body = rotationWords(quatAt('slerp', keys, s.order, s.long, 0.5)!, 1);
    const text = describeSpherePaths(s, keys);
    expect(text).toMatch(new RegExp(`^${keys.length} keys, t = 0\\.50\\. Body: `));
    expect(text).toContain(' Off slerp by: ');
    expect(text).toMatch(/matrix lerp not a rotation \(det 0\.\d+\)/);
    english(text, [body]);
    expect(ROTATION_HEADING).toBe('At $t$ (angle, axis)');
    expect(summaryText(0.25, 120, true, 300)).toBe('$t = 0.25$ · slerp turns 120.0° (the long way) · plot: $|\\omega|$, at most 300°/$t$');
  });
});

describe('spline-paths in English', () => {
  it('the curve, the orientation method and the box’s pose', () => {
    const s = d<{ points: Vec3[]; tangents: Vec3[] }>('spline-paths');
    for (const curve of ['linear', 'hermite', 'bezier', 'bspline', 'catmull-rom'] as const) {
      const p = pose(curve, 'slerp', s.points, s.tangents, 0.3, KEY_QUATS);
      const text = describeSpline(curve, 'slerp', p);
      expect(text).toMatch(/ curve, piecewise slerp, t = 0\.30: the box is at \(/);
      english(text, [rotationWords(p.orientation, 2)]);
      english(CAPTIONS[curve]);
      english(seamNote(curve, 'slerp', s.points, s.tangents));
      english(seamNote(curve, 'squad', s.points, s.tangents));
    }
    expect(seamNote('bezier', 'squad', s.points, s.tangents)).toBe(
      'Bézier is a single piece: no joints. squad: the angular speed is continuous too.',
    );
  });
});

describe('two-vectors in English', () => {
  it('the special cases named, every formula’s readout', () => {
    const cases: [Vec3, Vec3][] = [
      [
        [1, 0, 0],
        [0, 1, 0],
      ],
      [
        [1, 0, 0],
        [1, 0.0001, 0],
      ],
      [
        [1, 0, 0],
        [-1, 0, 0],
      ],
      [
        [1, 0, 0],
        [-1, 0.0001, 0],
      ],
      [
        [0, 0, 0],
        [0, 1, 0],
      ],
    ];
    for (const [v1, v2] of cases)
      for (const f of FORMULAS) {
        const m = twoVectorsModel({ v1, v2, formula: f });
        const text = describeTwoVectors(m, f);
        english(text, [rotationWords(quat.normalize(m.q), 3)]);
        const r = twoVectorsText(m, f);
        for (const l of r.lines) english(l.caption);
        english(r.note);
      }
    const m = twoVectorsModel({ v1: [1, 0, 0], v2: [-1, 0.0001, 0], formula: 'robust' });
    expect(describeTwoVectors(m, 'robust')).toMatch(/, 179\.99\d*° apart \(nearly opposite\)\. The robust formula's q = /);
    const zero = twoVectorsModel({ v1: [0, 0, 0], v2: [0, 1, 0], formula: 'basic' });
    expect(describeTwoVectors(zero, 'basic')).toBe('A vector of length 0 has no direction, so no rotation; q = (1, 0, 0, 0).');
  });
});
