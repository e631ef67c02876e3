// Which forms the rotation converter shows on a slide (the catalog's `focus`), and the link from a
// slide to converter.html with the same rotation (issue 23, item 1).
import { describe, expect, it } from 'vitest';
import { forms } from '../../src/math';
import { resolveSceneParams, validateSceneParams } from '../../src/scenes/catalog';
import { rowOrder } from '../../src/scenes/rotation-converter/panel';
import { converterHref } from '../../src/scenes/rotation-converter/link';
import { paramsFromQuery } from '../../src/scenes/url-state';

describe('rotation converter on a slide', () => {
  it('euler shows the Euler angles and the quaternion; matrix the quaternion and both matrices; all every form', () => {
    expect([...rowOrder('euler').onSlide]).toEqual(['euler', 'quat-wxyz']);
    expect([...rowOrder('matrix').onSlide]).toEqual(['quat-wxyz', 'mat3', 'mat4']);
    expect([...rowOrder('all').onSlide]).toEqual([...forms.FORMS]);
  });

  it('every form has one row, the slide’s forms first', () => {
    for (const focus of ['euler', 'matrix', 'all'] as const) {
      const { first, rest, onSlide } = rowOrder(focus);
      expect([...first, ...rest].sort(), focus).toEqual([...forms.FORMS].sort());
      expect(
        first.every((f) => onSlide.has(f)),
        focus,
      ).toBe(true);
    }
  });

  it('the old focus values still read from a slide and a link', () => {
    for (const focus of ['all', 'matrix', 'euler']) expect(validateSceneParams('rotation-converter', { focus }), focus).toEqual([]);
    expect(paramsFromQuery('rotation-converter', { focus: 'euler' }, { focus: 'matrix' }).focus).toBe('matrix');
  });

  it('"모든 표현 보기" opens converter.html with the slide’s rotation and settings, not its focus', () => {
    const slide35 = resolveSceneParams('rotation-converter', {
      form: 'euler',
      value: '30, 45, 60',
      order: 'ZYX',
      kind: 'fixed',
      focus: 'euler',
    });
    expect(converterHref(slide35)).toBe('converter.html#form=euler&value=30%2C%2045%2C%2060&order=ZYX&kind=fixed');
    const slide83 = resolveSceneParams('rotation-converter', { value: '√2/2, 0, 0, √2/2', focus: 'matrix' });
    expect(converterHref(slide83)).toBe(`converter.html#value=${encodeURIComponent('√2/2, 0, 0, √2/2')}`);
    expect(converterHref(resolveSceneParams('rotation-converter', {}))).toBe('converter.html');
  });
});
