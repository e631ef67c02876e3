// The rotation converter's logic: reading a field's text (the exercise parser's expressions), the
// model every field shows, its Korean messages for each hostile input, and the lines of code
// (checked against three.js itself).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Euler, Quaternion } from 'three';
import { euler, forms, quat, type EulerKind, type EulerOrder, type Quat } from '../../src/math';
import type { RotationForm } from '../../src/math/forms';
import { MAX_FIELD_LENGTH, parseList, pastedOrder, splitList } from '../../src/scenes/rotation-converter/parse';
import { SCENES, resolveSceneParams } from '../../src/scenes/catalog';
import { paramsFromQuery, queryFromParams } from '../../src/scenes/url-state';
import { MAX_VALUE_LENGTH, formatHash, parseHash } from '../../src/url/hash';
import {
  converterModel,
  dependsOn,
  exactText,
  formatValues,
  readField,
  settingsOf,
  type ConverterState,
} from '../../src/scenes/rotation-converter/logic';
import { snippets } from '../../src/scenes/rotation-converter/code';
import { expectClose, expectSameRotation, randomQuat, rng } from '../math/helpers';

const BASE: ConverterState = { form: 'quat-wxyz', value: '1, 0, 0, 0', order: 'XYZ', kind: 'euler', unit: 'deg', layout: 'row' };
const model = (over: Partial<ConverterState>) => converterModel({ ...BASE, ...over });
const texts = (m: ReturnType<typeof converterModel>, f: RotationForm) => m.messages[f].map((x) => x.text).join(' | ');
const values = (text: string) => {
  const p = parseList(text);
  if (!p.ok) throw new Error(p.message);
  return p.items.map((i) => i.value);
};

describe('a field’s text → numbers', () => {
  it('reads the exercise parser’s expressions, separated by commas, semicolons, newlines or spaces', () => {
    const h = Math.SQRT1_2;
    expectClose(values('√2/2, 0, 0, √2/2'), [h, 0, 0, h], 1e-16);
    expectClose(values('sqrt(3)/2 0 0 0.5'), [Math.sqrt(3) / 2, 0, 0, 0.5], 1e-16);
    expectClose(values('cos(30), 0; sin(30)\n0'), [Math.sqrt(3) / 2, 0, 0.5, 0], 1e-15);
    expectClose(values('pi/4'), [Math.PI / 4], 1e-16);
    expect(values('1 -2 3')).toEqual([1, -2, 3]); // a signed number after a space starts a new one
    expect(values('1 - 2')).toEqual([-1]); // an operator between spaces joins
    expectClose(values('cos 60, 2 * 3, sqrt (4)'), [0.5, 6, 2], 1e-15);
    expect(values('30°, 45 °, 60deg')).toEqual([30, 45, 60]);
    expect(values('1, 0, 0, 0,')).toEqual([1, 0, 0, 0]); // a trailing comma
    expect(values('１，０，０，０')).toEqual([1, 0, 0, 0]); // full-width digits and commas
  });

  it('drops the brackets of a pasted list or a constructor call around it', () => {
    expect(values('[[1, 0, 0], [0, 1, 0], [0, 0, 1]]')).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(values('[[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]')).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]); // NumPy's print
    expect(values('(0.5, 0.5, 0.5, 0.5)')).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(values('new THREE.Quaternion(0, 0, 0.6, 0.8)')).toEqual([0, 0, 0.6, 0.8]);
    expect(values('Quaternion q(1, 0, 0, 0);')).toEqual([1, 0, 0, 0]);
    expect(values('Rotation.from_quat([0, 0, 0, 1])')).toEqual([0, 0, 0, 1]);
    expectClose(values('cos(30), 0, 0, sin(30)'), [Math.sqrt(3) / 2, 0, 0, 0.5], 1e-15); // not a wrapper
    expect(pastedOrder('new THREE.Quaternion(0, 0, 0.6, 0.8)')).toBe('quat-xyzw');
    expect(pastedOrder('Rotation.from_quat([0, 0, 0, 1])')).toBe('quat-xyzw');
    expect(pastedOrder('glm::quat(1, 0, 0, 0)')).toBe('quat-wxyz');
    expect(pastedOrder('Quaternion q(1, 0, 0, 0);')).toBe('quat-wxyz');
    expect(pastedOrder('1, 0, 0, 0')).toBeNull();
    expect(splitList('  ')).toEqual([]);
  });

  it('gives the parser’s own message with the place of the bad value', () => {
    expect(parseList('1, 2/0')).toEqual({ ok: false, message: '2번째 값 "2/0": 0으로 나눌 수 없습니다' });
    expect(parseList('1, abc')).toMatchObject({ ok: false, message: expect.stringContaining('2번째 값 "abc": 알 수 없는 이름') });
    expect(parseList('')).toEqual({ ok: false, message: '값을 입력하세요' });
    expect(parseList('<script>alert(1)</script>')).toMatchObject({ ok: false });
    expect(parseList('1, '.repeat(400))).toEqual({ ok: false, message: '입력이 너무 깁니다 (최대 600자)' });
    expect(parseList('sqrt(-1)')).toMatchObject({ ok: false, message: expect.stringContaining('음수의 제곱근') });
  });

  it('an angle typed in the other unit is converted: pi/4 in a degree field is 45°, 30° in a radian field is π/6', () => {
    const deg = settingsOf(BASE);
    const rad = settingsOf({ ...BASE, unit: 'rad' });
    expectSameRotation(readField('euler', 'pi/4, 0, 0', deg).reading!.q!, quat.fromAxisAngle([1, 0, 0], Math.PI / 4), 1e-15);
    expectSameRotation(readField('euler', '30°, 0, 0', rad).reading!.q!, quat.fromAxisAngle([1, 0, 0], Math.PI / 6), 1e-15);
    expectSameRotation(readField('axis-angle', '0, 0, 1, pi/2', deg).reading!.q!, quat.fromAxisAngle([0, 0, 1], Math.PI / 2), 1e-15);
    // not in quaternion fields: cos(30) is √3/2 there (the parser's degrees)
    expectClose(Object.values(readField('quat-wxyz', 'cos(30), sin(30), 0, 0', rad).reading!.q!), [Math.sqrt(3) / 2, 0.5, 0, 0], 1e-15);
  });
});

describe('every form from one typed field', () => {
  it('z 90° typed as √2/2, 0, 0, √2/2: the slides’ matrix, axis-angle, rotation vector and Euler angles', () => {
    const m = model({ value: '√2/2, 0, 0, √2/2' });
    expect(m.ok).toBe(true);
    expect(m.texts['quat-wxyz']).toBe('√2/2, 0, 0, √2/2'); // the source keeps what was typed
    expect(m.texts['quat-xyzw']).toBe('0, 0, 0.707107, 0.707107');
    expect(m.texts.mat3).toBe('0, -1, 0\n1,  0, 0\n0,  0, 1');
    expect(m.texts.mat4.split('\n')).toHaveLength(4);
    expect(m.texts['axis-angle']).toBe('0, 0, 1, 90');
    expect(m.texts.rotvec).toBe('0, 0, 90');
    expect(m.texts.euler).toBe('0, 0, 90');
    expect(texts(m, 'quat-wxyz')).toContain('$-q = (−0.707107, 0, 0, −0.707107)$ 도 같은 회전');
    expect(texts(m, 'euler')).toContain('같은 회전: ZYX Fixed (90°, 0°, 0°)');
  });

  it('every field’s text reads back as the same rotation (what one field shows, another accepts), 12 orders × 2 kinds × units × layouts', () => {
    const r = rng(77);
    for (const order of euler.ORDERS)
      for (const kind of euler.KINDS)
        for (const unit of ['deg', 'rad'] as const)
          for (const layout of ['row', 'column'] as const) {
            const q = randomQuat(r);
            const st: ConverterState = { ...BASE, value: exactText(q), order, kind, unit, layout };
            const m = converterModel(st);
            for (const f of forms.FORMS) {
              const back = readField(f, m.texts[f], settingsOf(st)).reading!;
              expect(back.q, `${f}`).not.toBeNull();
              expectSameRotation(back.q!, q, 1e-5); // fields show 6 decimals
            }
          }
  });

  it('the exact quaternion text reads back to the last bits (what order, kind and unit changes keep)', () => {
    const r = rng(78);
    for (let n = 0; n < 1000; n++) {
      const q = randomQuat(r);
      const back = readField('quat-wxyz', exactText(q), settingsOf(BASE)).reading!;
      expect(back.issues).toEqual([]);
      expectClose(Object.values(back.q!), Object.values(q), 4.5e-16); // normalized once more: an ulp or two
    }
    expect(dependsOn('euler', 'order')).toBe(true);
    expect(dependsOn('quat-wxyz', 'unit')).toBe(false);
    expect(dependsOn('axis-angle', 'unit')).toBe(true);
    expect(dependsOn('mat4', 'layout')).toBe(true);
    expect(dependsOn('euler', 'layout')).toBe(false);
  });

  it('matrices are shown one row per line, columns aligned; column-major shows one column per line', () => {
    expect(formatValues([1, 0, 0, 0, -0.5, 0.866025, 0, -0.866025, -0.5], 'mat3')).toBe(
      '1,         0,        0\n0,      -0.5, 0.866025\n0, -0.866025,     -0.5',
    );
    const m = model({ value: '0, 0, 0, 1', layout: 'column' }); // z 180°
    expect(m.texts.mat3).toBe('-1,  0, 0\n 0, -1, 0\n 0,  0, 1');
    const t = model({ form: 'mat4', value: '1,0,0,0, 0,1,0,0, 0,0,1,0, 1,2,3,1', layout: 'column' });
    expect(texts(t, 'mat4')).toContain('이동 부분 $\\mathbf d = (1, 2, 3)$ 는');
  });
});

describe('hostile input: a Korean message, never a silent fix, never NaN', () => {
  it('non-unit quaternion: its norm, q/|q| used, the corrected numbers offered', () => {
    const m = model({ value: '1, 1, 1, 1' });
    expect(texts(m, 'quat-wxyz')).toContain('$|q| = 2 \\neq 1$: 단위 사원수가 아닙니다. 회전은 $q/|q|$ 로 계산했습니다.');
    expect(m.messages['quat-wxyz'][0].fix).toEqual({ label: 'q/|q| 로 바꾸기', text: '0.5, 0.5, 0.5, 0.5' });
    expect(m.texts['quat-xyzw']).toBe('0.5, 0.5, 0.5, 0.5');
    // six typed decimals are off unit by 3e-7: said, with enough digits to see it
    expect(texts(model({ value: '0.707107, 0, 0, 0.707107' }), 'quat-wxyz')).toContain('$|q| = 1.0000003094 \\neq 1$');
  });

  it('zero quaternion and zero axis are refused; the other fields show the identity and say why', () => {
    const z = model({ value: '0, 0, 0, 0' });
    expect(z.ok).toBe(false);
    expect(texts(z, 'quat-wxyz')).toContain('영 사원수 (0, 0, 0, 0) 는 회전이 아닙니다');
    expect(texts(z, 'mat3')).toContain('칸을 읽지 못해 항등 회전을 보여 줍니다');
    expect(z.messages['quat-wxyz'][0].level).toBe('error');
    const a = readField('axis-angle', '0, 0, 0, 90', settingsOf(BASE));
    expect(a.reading!.q).toBeNull();
    expect(a.messages[0]).toEqual({ level: 'error', text: '회전축이 0 벡터라 축 방향을 정할 수 없습니다: 0 이 아닌 축을 입력하세요.' });
  });

  it('non-orthonormal matrix: ‖RᵀR − I‖ and det, the nearest rotation used and offered; reflections and singular matrices refused', () => {
    const m = model({ form: 'mat3', value: '2, 0, 0; 0, 2, 0; 0, 0, 2' });
    expect(texts(m, 'mat3')).toContain('회전 행렬이 아닙니다: $\\lVert R^TR - I \\rVert = 5.19615$, $\\det = 8$.');
    expect(m.messages.mat3[0].fix?.text).toBe('1, 0, 0\n0, 1, 0\n0, 0, 1');
    expect(m.texts['quat-wxyz']).toBe('1, 0, 0, 0');
    const refl = readField('mat3', '1, 0, 0, 0, 1, 0, 0, 0, -1', settingsOf(BASE));
    expect(refl.reading!.q).toBeNull();
    expect(refl.messages[0].text).toContain('$\\det = −1 < 0$: 반사(reflection)가 섞인 행렬은 회전으로 바꾸지 않습니다');
    const sing = readField('mat3', '1, 2, 3, 4, 5, 6, 7, 8, 9', settingsOf(BASE));
    expect(sing.reading!.q).toBeNull();
    expect(sing.messages[0].text).toContain('역행렬이 없는 (특이) 행렬');
  });

  it('a wrong count says how many were read and how many are needed; parser errors pass through', () => {
    expect(readField('mat3', '1, 0, 0', settingsOf(BASE)).messages).toEqual([
      { level: 'error', text: '숫자 3개를 읽었습니다: 이 칸에는 9개가 필요합니다.' },
    ]);
    expect(readField('euler', '30, 45, 1/0', settingsOf(BASE)).messages[0].text).toBe('3번째 값 "1/0": 0으로 나눌 수 없습니다');
  });

  it('fast-check: any text in any field gives a model without NaN, Infinity or undefined on screen', () => {
    const bad = /NaN|Infinity|undefined|null/;
    const piece = fc.oneof(
      fc.constantFrom(
        '0',
        '1',
        '-1',
        '√2/2',
        'pi',
        '1e12',
        '1e-300',
        '1/0',
        'sqrt(-1)',
        ',',
        ' ',
        '(',
        ')',
        '°',
        'cos(90)',
        'abc',
        '1e400',
      ),
      fc.double({ noNaN: true, noDefaultInfinity: true, min: -1e6, max: 1e6 }).map(String),
    );
    fc.assert(
      fc.property(
        fc.constantFrom(...forms.FORMS),
        fc.array(piece, { maxLength: 20 }),
        fc.constantFrom(...euler.ORDERS),
        (form, parts, order) => {
          const m = converterModel({ ...BASE, form, value: parts.join(', '), order });
          const shown = [
            ...Object.values(m.texts),
            ...forms.FORMS.flatMap((f) => m.messages[f].map((x) => x.text)),
            ...m.code.map((c) => c.code),
          ];
          return shown.every((s) => !bad.test(s)) && [m.q.w, m.q.x, m.q.y, m.q.z].every(Number.isFinite);
        },
      ),
      { numRuns: 1500, seed: 5 },
    );
  });
});

describe('gimbal lock', () => {
  it('says there are infinitely many triples and which sum or difference is fixed', () => {
    const m = model({ form: 'euler', value: '30, 90, 20' });
    expect(texts(m, 'euler')).toContain(
      'gimbal lock ($a_1 = 90^\\circ$): 이 회전을 주는 $(a_0, a_1, a_2)$ 는 무수히 많습니다. 정해지는 것은 $a_0 + a_2 = 50^\\circ$ 뿐입니다.',
    );
    // the slide's z-y-x Euler (90, 90, 90) = (0, 90, 0): the difference, 0°
    expect(texts(model({ form: 'euler', value: '90, 90, 90', order: 'ZYX' }), 'euler')).toContain('$a_0 - a_2 = 0^\\circ$');
    // reached from another form: y 90° as a quaternion, read in XYZ
    expect(texts(model({ value: '√2/2, 0, √2/2, 0' }), 'euler')).toContain('무수히 많습니다');
    // near the lock: unique, but said to be sensitive
    expect(texts(model({ form: 'euler', value: '30, 89.99, 20' }), 'euler')).toContain('gimbal lock 에 가깝습니다');
    expect(texts(model({ form: 'euler', value: '30, 45, 20' }), 'euler')).not.toContain('gimbal');
    // proper orders lock at 0° and 180°
    expect(texts(model({ form: 'euler', value: '10, 180, 20', order: 'ZXZ' }), 'euler')).toContain('$a_0 - a_2 = −10^\\circ$');
  });
});

describe('lines of code', () => {
  const r = rng(91);
  const numbersIn = (code: string) => (code.match(/-?\d+(\.\d+)?(e-?\d+)?/g) ?? []).map(Number);

  it('cyclone and glm take (w, x, y, z), three.js and SciPy (x, y, z, w)', () => {
    const q: Quat = { w: 0.5, x: -0.5, y: 0.5, z: 0.5 };
    const s = Object.fromEntries(snippets(q, 'XYZ', 'euler').map((x) => [x.id, x.code]));
    expect(s.cyclone).toBe('Quaternion q(0.5, -0.5, 0.5, 0.5);');
    expect(s.glm).toBe('glm::quat(0.5, -0.5, 0.5, 0.5)');
    expect(s['three-quaternion']).toBe('new THREE.Quaternion(-0.5, 0.5, 0.5, 0.5)');
    expect(s.scipy).toBe('Rotation.from_quat([-0.5, 0.5, 0.5, 0.5])');
  });

  it('new THREE.Euler(…) is the same rotation in three.js itself, for all 12 orders × 2 kinds, and says which of our orders it is', () => {
    for (const order of euler.ORDERS as readonly EulerOrder[])
      for (const kind of euler.KINDS as readonly EulerKind[])
        for (let n = 0; n < 20; n++) {
          const q = randomQuat(r);
          const e = snippets(q, order, kind).find((x) => x.id === 'three-euler')!;
          const [x, y, z] = numbersIn(e.code);
          const threeOrder = /'([XYZ]{3})'/.exec(e.code)![1] as 'XYZ';
          const t = new Quaternion().setFromEuler(new Euler(x, y, z, threeOrder));
          expectSameRotation({ w: t.w, x: t.x, y: t.y, z: t.z }, q, 1e-11); // 12 digits printed
          expect(e.note).toContain(`'${threeOrder}'`);
          expect(e.note).toContain(`이 변환기의 ${threeOrder} euler`);
          if (!euler.isProper(order)) expect(threeOrder).toBe(kind === 'euler' ? order : euler.reverseOrder(order));
        }
  });

  it('the quaternion-box link carries the rotation as its axis and angle', () => {
    const m = model({ form: 'axis-angle', value: '1, 0, -1, 60' });
    expect(m.boxQuery).toEqual({ angle: '60', axis: '0.7071,0,-0.7071', negate: 'false' });
    expect(m.boxLabel).toBe('이 회전을 장면에서 보기 (quaternion-box)');
  });

  it('the link’s angle is on the box’s whole-degree step, and its text says so when that rounds the rotation', () => {
    const m = model({ form: 'axis-angle', value: '0, 0, 1, 37.25' });
    expect(m.boxQuery.angle).toBe('37');
    expect(paramsFromQuery('quaternion-box', {}, m.boxQuery).angle).toBe(37); // what the box will show
    expect(m.boxLabel).toBe('이 회전을 장면에서 보기 (quaternion-box, 각도는 1° 단위: 37.25° → 37°)');
  });
});

describe('what was typed is what a link keeps', () => {
  // A full-precision 4×4 (the z 30° rotation, shortest round-trip digits), one row per line: ~200+ characters.
  const q = quat.fromAxisAngle([0.2, -0.5, 0.84], 1.234);
  const m4 = formatValues(forms.write(q, 'mat4', settingsOf(BASE)), 'mat4').replace(/\d\.\d+/g, (x) => String(Number(x) + 1e-12));

  it('a field takes as much as the URL keeps: the catalog’s value length is the field’s, and the hash keeps it', () => {
    expect(MAX_FIELD_LENGTH).toBe(SCENES['rotation-converter'].params.value.maxLength);
    expect(MAX_VALUE_LENGTH).toBeGreaterThanOrEqual(MAX_FIELD_LENGTH);
  });

  it('a typed full-precision 4×4 (longer than the old 200-character limit) comes back from the link as typed', () => {
    expect(m4.length).toBeGreaterThan(200);
    expect(m4.length).toBeLessThanOrEqual(MAX_FIELD_LENGTH);
    expect(readField('mat4', m4, settingsOf(BASE)).reading?.q).toBeTruthy();
    const base = resolveSceneParams('rotation-converter', {});
    const state = { ...base, form: 'mat4', value: m4 };
    const hash = formatHash(3, queryFromParams('rotation-converter', state, base));
    const back = paramsFromQuery('rotation-converter', base, parseHash(hash, 10).query);
    expect(back.value).toBe(m4);
    expect(back.form).toBe('mat4');
    // …and the longest text a field accepts, too.
    const longest = '1, 0, 0, 0' + ' '.repeat(MAX_FIELD_LENGTH - 10);
    expect(paramsFromQuery('rotation-converter', base, parseHash(formatHash(0, { value: longest }), 10).query).value).toBe(longest);
  });
});
