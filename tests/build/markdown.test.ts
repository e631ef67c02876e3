import { describe, expect, it } from 'vitest';
import { plainTitle, renderRich } from '../../src/build/markdown';

describe('plainTitle: slide titles as the overview and the presenter show them', () => {
  it('writes inline math as Unicode text', () => {
    expect(plainTitle('## 회전 행렬 간 결합: $R_\\phi R_\\theta$ 를 곱해 보자')).toBe('회전 행렬 간 결합: Rφ Rθ 를 곱해 보자');
    expect(plainTitle('## 복소수 $\\cos\\theta + i\\sin\\theta$')).toBe('복소수 cos θ + i sin θ');
    expect(plainTitle('## 회전: $q\\,p\\,q^{-1}$')).toBe('회전: q p q⁻¹');
    expect(plainTitle("## 직각 축 $q'_1$ 로 $q_t$ 만들기")).toBe('직각 축 q′₁ 로 qₜ 만들기');
    expect(plainTitle('## $q$ 와 $-q$ 는 같은 회전')).toBe('q 와 −q 는 같은 회전');
    expect(plainTitle('## 축 $(1, 0, -1)$ 로 60° 회전')).toBe('축 (1, 0, −1) 로 60° 회전');
  });

  it('drops Markdown marks and folds white space', () => {
    expect(plainTitle('#  **Euler**   angle `x`')).toBe('Euler angle x');
  });

  it('keeps what it cannot write as text readable, never as TeX commands', () => {
    expect(plainTitle('## $\\mathbf{v}^{ab}$')).not.toMatch(/\\/);
  });
});

describe('math among Markdown', () => {
  it('a list item or paragraph that starts with math still has its bold and code parsed', () => {
    const li = renderRich('- $x, y, z$ 는 normalize된 **회전축(rotation axis)** $\\hat{r}$ 을 뜻한다', 'test.md', 1);
    expect(li).toContain('<strong>회전축(rotation axis)</strong>');
    expect(li).not.toContain('**');
    const p = renderRich('$q_t$ 는 `theta` 로 쓴다', 'test.md', 1);
    expect(p).toMatch(/^<p><span class="katex">/);
    expect(p).toContain('<code>theta</code>');
    // Display math stays a block of its own, not wrapped in a paragraph.
    expect(renderRich('$$x^2$$', 'test.md', 1)).toMatch(/^<span class="katex-display">/);
  });
});

describe('정정/추가 boxes and steps', () => {
  it('a box after steps comes in with the last of them; a box before any step, or with no steps, is always shown', () => {
    const env = { file: 'test.md', line0: 1, steps: 0 };
    const html = renderRich('::: added\n먼저\n:::\n\n::: steps\n- 하나\n- 둘\n:::\n\n::: erratum\n고침\n:::\n', 'test.md', 1, env);
    expect(env.steps).toBe(2);
    expect(html).toMatch(/<aside class="added" role="note"/);
    expect(html).toMatch(/<aside class="erratum step" data-step="2" role="note"/);
    const plain = renderRich('- 하나\n\n::: erratum\n고침\n:::\n', 'test.md', 1, { file: 'test.md', line0: 1, steps: 0 });
    expect(plain).toMatch(/<aside class="erratum" role="note"/);
  });
});

describe('tuples of numbers', () => {
  it('stay on one line in text, titles and boxes; math and code are left alone', () => {
    const html = renderRich('## Gimbal Lock: (90, 90, 90) = (0, 90, 0)\n\n- y = (−0.5, 0.5°) 와 `(1, 2)` 그리고 $(3, 4)$', 'test.md', 1);
    expect(html).toContain('<span class="nobr">(90, 90, 90)</span> = <span class="nobr">(0, 90, 0)</span>');
    expect(html).toContain('<span class="nobr">(−0.5, 0.5°)</span>');
    expect(html).toContain('<code>(1, 2)</code>');
    expect(html.match(/nobr/g)).toHaveLength(3);
  });
});
