// The math module stays small and documented: one file per representation, and every exported
// function carries a doc comment (naming the slide it mirrors, or saying what it is). That it
// imports nothing outside itself and touches no DOM is an ESLint rule (eslint.config.js).
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as math from '../../src/math';

const dir = join(__dirname, '../../src/math');
const files = readdirSync(dir).filter((f) => f.endsWith('.ts'));

describe('src/math purity', () => {
  it('has one file per representation plus types, epsilon, index', () => {
    expect(files.sort()).toEqual([
      'angle2d.ts',
      'axis-angle.ts',
      'complex.ts',
      'epsilon.ts',
      'euler.ts',
      'forms.ts',
      'index.ts',
      'mat2.ts',
      'mat3.ts',
      'mat4.ts',
      'quat.ts',
      'rotation-vector.ts',
      'spline.ts',
      'stereo.ts',
      'types.ts',
      'vec.ts',
    ]);
  });

  it('every exported function has a doc comment right above it', () => {
    let count = 0;
    for (const f of files) {
      const lines = readFileSync(join(dir, f), 'utf8').split('\n');
      lines.forEach((line, i) => {
        if (!/^export (function|const)/.test(line)) return;
        count++;
        expect(lines[i - 1]?.trim().endsWith('*/'), `${f}:${i + 1} ${line.slice(0, 60)} lacks a doc comment`).toBe(true);
      });
    }
    expect(count).toBeGreaterThan(150);
  });

  it('index re-exports the namespaces of the contract', () => {
    expect(
      Object.keys(math)
        .filter((k) => typeof (math as Record<string, unknown>)[k] === 'object')
        .sort(),
    ).toEqual([
      'angle2d',
      'axisAngle',
      'complex',
      'euler',
      'forms',
      'mat2',
      'mat3',
      'mat4',
      'quat',
      'rotationVector',
      'spline',
      'stereo',
      'vec',
    ]);
    expect(math.EPSILON).toBe(1e-9);
  });
});
