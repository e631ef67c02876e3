// A static copy of a drawn scene panel, for print and the presenter's preview: its layout as on screen, the canvas replaced by
// a picture of its frame, the labels, charts and readout cloned as they are, the controls' area
// left blank at its size. Nothing in it is live (no canvas, no listeners), so the scene can be
// unmounted and its GPU memory freed while the copy stays on the page.
import { TEXT_COLOR_PROPERTIES } from './constants';

/** Attributes naming other elements by id: they follow the ids the copy renames. */
const ID_REFS = ['for', 'aria-describedby', 'aria-labelledby', 'aria-controls'] as const;

/** What makes the live figure a focusable, keyboard-operable region (kit/figure-keys.ts). */
const FIGURE_ATTRIBUTES = ['tabindex', 'role', 'aria-roledescription', 'aria-label', 'aria-describedby'] as const;

/** The scene colours the picture was drawn in: frozen on the copy's drawing area so its labels and charts match it in any theme. */
const SCENE_COLOURS = ['--scene-bg', '--scene-fg', '--scene-grid', '--scene-muted', ...TEXT_COLOR_PROPERTIES] as const;

/**
 * A copy of `host`'s panel (its children), `picture` (a data URL of the canvas's frame) standing in
 * for the canvas of `viewport`. It carries `classes` (the host's classes the scene added, which
 * go when it is unmounted), so the panel's own styles still lay it out.
 */
export function copyPanel(host: HTMLElement, viewport: HTMLElement, picture: string, classes: readonly string[]): HTMLElement {
  const copy = document.createElement('div');
  copy.classList.add('print-copy', ...classes);
  for (const child of Array.from(host.children)) {
    if (child.classList.contains('print-copy')) continue;
    const clone = child.cloneNode(true) as HTMLElement;
    copyFieldValues(child, clone);
    if (child === viewport) clone.prepend(pictureOf(host, picture));
    copy.append(clone);
  }
  for (const canvas of Array.from(copy.querySelectorAll('canvas'))) canvas.remove();
  // A picture takes no keys: the figure's Tab stop and its handles' elements stay with the live scene.
  for (const handles of Array.from(copy.querySelectorAll('.scene-handles'))) handles.remove();
  for (const area of Array.from(copy.querySelectorAll<HTMLElement>('.scene-viewport'))) {
    for (const name of FIGURE_ATTRIBUTES) area.removeAttribute(name);
    freezeColours(host, area);
  }
  blankControls(host, copy);
  renameIds(copy);
  for (const el of Array.from(copy.querySelectorAll('[aria-live]'))) el.removeAttribute('aria-live'); // nothing updates here
  return copy;
}

/** The canvas's frame as an image filling the drawing area, as the canvas did. */
function pictureOf(host: HTMLElement, src: string): HTMLImageElement {
  return Object.assign(document.createElement('img'), { src, alt: host.getAttribute('aria-label') ?? '', className: 'print-snapshot' });
}

/** Form fields' current values written into the clone's attributes too (so its markup says what it shows), read-only. */
function copyFieldValues(from: Element, to: Element): void {
  const a = from.querySelectorAll<HTMLInputElement | HTMLSelectElement | HTMLTextAreaElement>('input, select, textarea');
  const b = to.querySelectorAll<HTMLInputElement | HTMLSelectElement | HTMLTextAreaElement>('input, select, textarea');
  a.forEach((field, i) => {
    const clone = b[i];
    if (field instanceof HTMLSelectElement && clone instanceof HTMLSelectElement) {
      Array.from(clone.options).forEach((o, k) => o.toggleAttribute('selected', k === field.selectedIndex));
    } else if (field instanceof HTMLInputElement && clone instanceof HTMLInputElement) {
      if (field.type === 'checkbox' || field.type === 'radio') clone.toggleAttribute('checked', field.checked);
      else clone.setAttribute('value', field.value);
      clone.readOnly = true;
    } else if (clone instanceof HTMLTextAreaElement) {
      clone.value = field.value;
      clone.readOnly = true;
    }
  });
}

/** The copy's controls: emptied, keeping the size they took on screen, so the readout beside them stays where it was. */
function blankControls(host: HTMLElement, copy: HTMLElement): void {
  const live = host.querySelectorAll<HTMLElement>(':scope > :not(.print-copy) .scene-controls');
  const blank = copy.querySelectorAll<HTMLElement>('.scene-controls');
  blank.forEach((el, i) => {
    const r = live[i]?.getBoundingClientRect();
    el.replaceChildren();
    el.setAttribute('aria-hidden', 'true');
    if (r) Object.assign(el.style, { width: `${r.width}px`, height: `${r.height}px`, flex: 'none' });
  });
}

/** The scene colours of `host` as it was drawn, set on `el`. */
function freezeColours(host: HTMLElement, el: HTMLElement): void {
  const cs = getComputedStyle(host);
  for (const name of SCENE_COLOURS) el.style.setProperty(name, cs.getPropertyValue(name).trim());
}

/** Renames the copy's ids (and the references to them), so they stay unique while the live panel is still in the page. */
function renameIds(copy: HTMLElement): void {
  for (const el of Array.from(copy.querySelectorAll('[id]'))) el.id = `${el.id}-print`;
  for (const name of ID_REFS)
    for (const el of Array.from(copy.querySelectorAll(`[${name}]`)))
      el.setAttribute(
        name,
        el
          .getAttribute(name)!
          .split(/\s+/)
          .filter(Boolean)
          .map((id) => `${id}-print`)
          .join(' '),
      );
}
