// A text-only copy of a slide for the overview and the presenter view: scenes become a labelled
// placeholder (or their last snapshot, or the copy of their whole panel the audience sent),
// exercises and ids are stripped so nothing is duplicated.
import { panelFromHtml } from './panel-html';
import { tr } from '../i18n/text';

/** What the audience window last sent of a slide's scene: its picture, and the copy of its panel (HTML). */
export interface SceneSnapshot {
  readonly src: string;
  readonly panel: string | null;
}

/** A static clone of `section`'s content with every step shown; mounts nothing. `snapshot`: what the room sees of its scene. */
export function slideThumbnail(section: HTMLElement, snapshot?: SceneSnapshot): HTMLElement {
  const box = document.createElement('div');
  box.className = `thumb ${section.className.replace(/\bis-(current|near)\b/g, '')}`;
  const content = section.querySelector(':scope > .slide-body');
  if (!content) {
    // Content not in yet (the caller asks the deck for it and draws again): the slide's title meanwhile.
    box.append(Object.assign(document.createElement('p'), { className: 'thumb-title', textContent: section.dataset.title ?? '' }));
    return box;
  }
  const body = content.cloneNode(true) as HTMLElement;
  body.querySelectorAll('[id]').forEach((el) => el.removeAttribute('id'));
  body.querySelectorAll('.step').forEach((el) => el.classList.add('is-shown'));
  body.querySelectorAll<HTMLElement>('[data-scene]').forEach((host) => {
    // The whole panel as the room sees it (picture, labels, charts, readout), laid out by the scene's styles.
    const copy = snapshot?.panel ? panelFromHtml(snapshot.panel) : null;
    if (copy) {
      const shown = host.cloneNode(false) as HTMLElement;
      shown.append(copy);
      host.replaceWith(shown);
      return;
    }
    const ph = document.createElement('div');
    ph.className = 'scene-placeholder';
    const src = snapshot?.src ?? host.querySelector<HTMLImageElement>('img.scene-snapshot')?.src;
    if (src) ph.append(Object.assign(document.createElement('img'), { src, alt: '' }));
    else ph.textContent = host.getAttribute('aria-label') ?? tr('라이브 장면', 'Live scene');
    host.replaceWith(ph);
  });
  body.querySelectorAll('[data-exercise]').forEach((el) => {
    const ph = document.createElement('div');
    ph.className = 'exercise-placeholder';
    ph.textContent = tr('연습 문제', 'Exercise');
    el.replaceWith(ph);
  });
  body.setAttribute('aria-hidden', 'true');
  body.inert = true;
  box.append(body);
  return box;
}
