// Scene `rotation-converter` (issue 10): type a rotation in any form — quaternion (w, x, y, z) or
// (x, y, z, w), 3×3 or 4×4 matrix (row- or column-major), axis-angle, rotation vector, Euler angles
// in 12 orders × intrinsic/extrinsic, degrees or radians — and every other form, the Mover box and
// a line of code for four libraries follow. Input that is not a rotation is said so, never fixed
// silently. On a slide it shows the forms that slide is about (the catalog's `focus`), and "모든 표현
// 보기" opens the deck's focus view with every form; the same scene is the standalone page
// converter.html (src/converter/main.ts), with the paste box and the code lines too.
import { CylinderGeometry, Mesh, MeshBasicMaterial, Quaternion, Vector3 } from 'three';
import type { MountScene } from '../types';
import { defineScene } from '../kit/scene';
import { createStage3D } from '../kit/3d/stage';
import { Mover } from '../kit/3d/mover';
import { PURPLE } from '../kit/constants';
import { forms, quat } from '../../math';
import type { RotationForm } from '../../math/forms';
import { BOX_POSITION, converterModel, dependsOn, exactText, readField, settingsOf, type ConverterModel } from './logic';
import { ConverterPanel, rowOrder } from './panel';
import { FORM_NAMES } from './messages';
import { parseList, pastedOrder } from './parse';
import { converterHref, sceneHref } from './link';
import { describeConverter } from './describe';
import { tr } from '../../i18n/text';

const UP = new Vector3(0, 1, 0);

export const mount: MountScene = defineScene('rotation-converter', (kit) => {
  const { host, state } = kit;
  // Which forms a slide shows (converter.css lays out each set; focused and on converter.html: every
  // form): classes, so the copy of the panel in print and in the presenter's preview keeps them.
  const shown = `cv-focus-${state.focus}`;
  host.element.classList.add('converter-host', shown);
  kit.gui.domElement.style.setProperty('--width', '150px'); // only Reset: a narrow panel over the view's corner
  kit.own(() => {
    host.element.classList.remove('converter-host', shown);
  });
  const stage = kit.own(
    createStage3D(host, { eye: [6, 5.4, 8.2], target: [0, 2.6, 0], grid: 10, axes: 1.5, minDistance: 5, maxDistance: 40 }),
  );
  const mover = new Mover('#e5534b').addTo(stage.root);
  const axisLine = new Mesh(new CylinderGeometry(0.03, 0.03, 9, 8), new MeshBasicMaterial({ color: PURPLE }));
  axisLine.position.set(...BOX_POSITION);
  stage.root.add(axisLine);
  const dir = new Vector3();
  const q3 = new Quaternion();
  let model: ConverterModel = converterModel(state);

  /** A field's text: accepted into the state when it reads as a rotation, else its messages shown (not while typing). */
  function commit(form: RotationForm, text: string, live: boolean): void {
    const r = readField(form, text, settingsOf(state));
    if (!r.reading?.q) {
      if (!live) panel.showMessages(form, r.messages);
      return;
    }
    if (form === state.form && text === state.value) return;
    state.form = form;
    state.value = text;
    kit.changed();
  }

  /** Order, kind and unit re-state the same rotation (the typed text is replaced by its exact quaternion); the layout toggle re-reads the matrix typed. */
  function setting(key: 'order' | 'kind' | 'unit' | 'layout', value: string): void {
    if (key !== 'layout' && dependsOn(state.form, key) && model.ok) {
      state.form = 'quat-wxyz';
      state.value = exactText(model.q);
    }
    (state as Record<string, string>)[key] = value;
    kit.changed();
  }

  /** The paste box: the form its count of numbers suggests (or a constructor names), said so, with the other readings offered. */
  function paste(text: string, as?: RotationForm): void {
    const parsed = parseList(text);
    if (!parsed.ok) return panel.showPaste([{ level: 'error', text: parsed.message }], []);
    const n = parsed.items.length;
    const detected = forms.detect(n);
    const named = pastedOrder(text);
    const form = as ?? (detected?.form === 'quat-wxyz' && named ? named : detected?.form);
    if (!form || !detected) {
      return panel.showPaste(
        [
          {
            level: 'error',
            text: tr(
              `숫자 ${n}개: 3 (Euler 또는 회전 벡터), 4 (사원수 또는 axis-angle), 9 (3×3), 16 (4×4) 개여야 합니다.`,
              `${n} ${n === 1 ? 'number' : 'numbers'}: it takes 3 (Euler angles or a rotation vector), 4 (a quaternion or axis–angle), 9 (3×3) or 16 (4×4).`,
            ),
          },
        ],
        [],
      );
    }
    const unit = state.unit === 'deg' ? tr('도', 'degrees') : tr('라디안', 'radians');
    const how = form === 'euler' ? ` (${state.order} ${state.kind}, ${unit})` : '';
    const why = !as && named === form ? tr(' (코드의 순서)', " (the code's order)") : '';
    commit(form, parsed.text, false);
    const others = [detected.form, ...detected.alternatives].filter((f) => f !== form);
    const read = `${FORM_NAMES[form]}${how}${why}`;
    panel.showPaste(
      [{ level: 'note', text: tr(`숫자 ${n}개: ${read} 로 읽었습니다.`, `${n} ${n === 1 ? 'number' : 'numbers'}: read as ${read}.`) }],
      others,
    );
  }

  /** "모든 표现 보기" on a slide: the deck's focus view, where the panel shows every form (false where the deck has none: a phone's reading layout, the page). */
  function showAll(): boolean {
    const button = host.element.closest('.slide-scene')?.querySelector<HTMLButtonElement>(':scope > .scene-focus');
    if (!button?.checkVisibility()) return false;
    button.click();
    return true;
  }

  const panel = kit.own(new ConverterPanel(host.readout, { commit, setting, paste, showAll }, rowOrder(state.focus)));

  return {
    update() {
      model = converterModel(state);
      mover.setMatrix(model.matrix);
      const { axis, angle } = quat.toAxisAngle(model.q);
      axisLine.visible = angle > 1e-9 && angle < 2 * Math.PI - 1e-9;
      axisLine.quaternion.copy(q3.setFromUnitVectors(UP, dir.set(axis[0], axis[1], axis[2])));
      panel.render(model, state, { page: converterHref(state), scene: sceneHref('quaternion-box', model.boxQuery) });
    },
    describe: () => describeConverter(state, model),
    render: (renderer, w, h) => stage.render(renderer, w, h),
  };
});
