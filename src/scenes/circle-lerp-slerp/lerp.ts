// The "행렬 lerp" view of `circle-lerp-slerp` (@slide matrix-lerp-problem): the
// element-wise (1 − t)M₀ + tM₁ shrinks the basis (live lengths, still at right angles in 2D);
// the plot shows |x_t| dipping against t. Drag the orange point along the chord (t).
import { texMatrix, fmt, texAngle } from '../kit/format';
import { View2D } from '../kit/2d/view';
import type { Figure } from './figure';
import type { CircleModel } from './logic';
import { setRichText } from '../kit/rich-text';

/** Readout line 2: the lengths of x_t, y_t and the angle between them — which M_t = 0 does not have: said so. */
export function lengthsLine(m: CircleModel): { caption: string; tex: string } {
  if (m.angleXY === null)
    return { caption: 'Mₜ = 0: xₜ, yₜ 가 영벡터라 두 축 사이의 각 ∠(xₜ, yₜ) 는 정의되지 않습니다.', tex: '|x_t| = |y_t| = 0' };
  return { caption: '', tex: `|x_t| = |y_t| = ${fmt(m.lenX, 3)},\\quad \\angle(x_t, y_t) = ${texAngle(m.angleXY)}` };
}

export class LerpView extends View2D<Figure> {
  update(): void {
    const { f } = this;
    const m = f.model;
    f.frames.draw(m, false, true);
    f.chords.draw(m, false, true);
    f.basis.frame(m.mt, true, m.collapsed ? null : `|x_t| = ${fmt(m.lenX, 3)}`);
    f.basis.drawShortfall(m);
    f.basis.drawLengths(m);
    f.knobAt(m.xt[0], m.xt[1], !m.collapsed);
    f.plot.lengths(m);
  }

  readout(): void {
    const m = this.f.model;
    const { line, note } = this.lines;
    line(0, '', `M_t = (1-t)M_0 + tM_1 = ${texMatrix(m.mt, 2, 3)}`);
    const lengths = lengthsLine(m);
    line(1, lengths.caption, lengths.tex);
    line(2, '', null);
    setRichText(
      note,
      m.collapsed
        ? 'M_t = 0: 정반대 프레임의 중간에서 축이 사라집니다 (회전 행렬이 아님).'
        : m.lenX < 1 - 1e-9
          ? `basis 가 ${fmt(m.lenX, 2)} 로 짧아져 회전 행렬이 아닙니다. 2D 에서는 두 축이 계속 직각(회전 × 크기)이고 길이만 줄어듭니다.`
          : Math.abs(m.theta) < 1e-9
            ? '두 프레임이 같습니다.'
            : 't = 0 또는 1: 원래 프레임. t 를 끌거나 재생해 보세요.',
    );
  }
}
