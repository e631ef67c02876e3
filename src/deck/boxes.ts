// Boxes controller: on the projected slide a 정정 (erratum) or 추가 (added) box shows its tag only,
// a chip that opens the box over the text below it (a click, or I for every box of the slide);
// its full text stays in the phone's reading layout, in print and in the presenter's notes. A
// slide left closes its boxes again. The box's text is in `.box-body` (src/build/markdown.ts).
import type { Deck } from './deck';
import type { Actions } from './actions';
import { tr } from '../i18n/text';

const BOXES = '.erratum, .added';

export class BoxesController {
  private readonly offs: (() => void)[];
  private readonly onClick = (e: MouseEvent) => {
    const chip = (e.target as Element).closest<HTMLButtonElement>('.box-toggle');
    const box = chip?.closest<HTMLElement>(BOXES);
    if (box) this.set(box, !box.hasAttribute('data-open'));
  };

  constructor(
    private readonly deck: Deck,
    actions: Actions,
    /** False while the slides are not 16:9 frames (the phone's reading layout shows every box whole). */
    private readonly framed: () => boolean,
  ) {
    this.offs = [
      actions.add({
        name: 'boxes',
        keys: ['i', 'I'],
        keyLabel: 'I',
        label: tr('정정·추가 상자', 'Corrections and additions'),
        help: tr('정정·추가 상자 펼치기/접기 (현재 슬라이드)', 'Open or close the corrections and additions (this slide)'),
        run: () => this.toggleAll(),
      }),
      deck.onContent((i) => this.addChips(deck.sections[i])),
      deck.onSlide((c) => {
        const left = c.previous ? deck.sections[c.previous.index] : undefined;
        if (left && left !== deck.section) left.querySelectorAll<HTMLElement>(BOXES).forEach((b) => this.set(b, false));
      }),
    ];
    deck.sections.forEach((s) => this.addChips(s));
    deck.root.addEventListener('click', this.onClick);
  }

  /** Opens every box of the current slide, or closes them when one is open. */
  private toggleAll(): void {
    const boxes = Array.from(this.deck.section.querySelectorAll<HTMLElement>(BOXES));
    const open = !boxes.some((b) => b.hasAttribute('data-open'));
    for (const b of boxes) this.set(b, open);
  }

  private set(box: HTMLElement, open: boolean): void {
    box.toggleAttribute('data-open', open);
    box.querySelector('.box-toggle')?.setAttribute('aria-expanded', String(open || !this.framed()));
    const section = box.closest('section');
    if (this.framed() && section) this.place(section);
  }

  /**
   * Where the open boxes' text goes, in the slide's logical frame (the slide is scaled): under the
   * last chip of its run of boxes (so every chip stays in reach), one after another, as wide as
   * the text column — over what follows rather than pushing it off the slide.
   */
  private place(section: HTMLElement): void {
    const s = section.getBoundingClientRect();
    const scale = s.width / section.offsetWidth || 1;
    let below = 0;
    for (const box of Array.from(section.querySelectorAll<HTMLElement>('.erratum[data-open], .added[data-open]'))) {
      let last: Element = box;
      while (last.nextElementSibling?.matches('.erratum, .added')) last = last.nextElementSibling;
      const column = box.closest<HTMLElement>('.slide-text') ?? box.parentElement!;
      const c = column.getBoundingClientRect();
      const y = Math.max((last.getBoundingClientRect().bottom - s.top) / scale + 6, below + 8);
      box.style.setProperty('--box-x', `${(c.left - s.left) / scale}px`);
      box.style.setProperty('--box-y', `${y}px`);
      box.style.setProperty('--box-w', `${c.width / scale}px`);
      below = y + (box.querySelector<HTMLElement>('.box-body')?.offsetHeight ?? 0);
    }
  }

  /** Makes each box's tag a button that opens it (once per box). */
  private addChips(section: HTMLElement | undefined): void {
    section?.querySelectorAll<HTMLElement>(BOXES).forEach((box) => {
      const tag = box.querySelector<HTMLElement>('.erratum-tag, .added-tag');
      const body = box.querySelector<HTMLElement>('.box-body');
      if (!tag || !body || tag.querySelector('.box-toggle')) return;
      body.id ||= `box-${Math.random().toString(36).slice(2, 10)}`;
      const chip = Object.assign(document.createElement('button'), {
        type: 'button',
        className: 'box-toggle',
        textContent: tag.textContent,
      });
      chip.setAttribute('aria-controls', body.id);
      chip.setAttribute('aria-expanded', String(!this.framed()));
      tag.replaceChildren(chip);
    });
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.deck.root.removeEventListener('click', this.onClick);
    this.deck.root.querySelectorAll<HTMLElement>(BOXES).forEach((box) => {
      box.removeAttribute('data-open');
      for (const v of ['--box-x', '--box-y', '--box-w']) box.style.removeProperty(v);
      const chip = box.querySelector('.box-toggle');
      chip?.parentElement?.replaceChildren(chip.textContent ?? '');
    });
  }
}
