// The worked solution: a toggle button and a panel rendered (with KaTeX) the first time it opens.
import type { Problem } from '../problems';
import type { CardContext } from './context';
import { button, h } from './dom';
import { loadKatex, renderRich, typeset } from './math';
import { tr } from '../../i18n/text';

/** Scrolls the nearest scrolling ancestor (the slide's text column, or the page) so `el`'s top shows. */
function revealBelow(el: HTMLElement): void {
  for (let p = el.parentElement; p; p = p.parentElement) {
    const oy = getComputedStyle(p).overflowY;
    if ((oy === 'auto' || oy === 'scroll') && p.scrollHeight > p.clientHeight) {
      const top = el.getBoundingClientRect().top - p.getBoundingClientRect().top;
      if (top > p.clientHeight - 60) p.scrollTop += top - 16;
      return;
    }
  }
  const top = el.getBoundingClientRect().top;
  if (top > window.innerHeight - 60) window.scrollBy({ top: top - 80 });
}

export class SolutionPanel {
  readonly button = button('ex-btn', tr('풀이 보기', 'Show solution'));
  readonly panel = h('div', 'ex-solution');
  private rendered = false;
  private resizeTimer = 0;

  constructor(
    private readonly ctx: CardContext,
    private readonly problem: () => Problem,
  ) {
    this.panel.id = ctx.id('solution');
    this.panel.hidden = true;
    this.button.setAttribute('aria-expanded', 'false');
    this.button.setAttribute('aria-controls', this.panel.id);
    this.button.addEventListener('click', () => this.set(this.panel.hidden), { signal: ctx.signal });
    window.addEventListener('resize', () => this.onResize(), { signal: ctx.signal });
  }

  set(open: boolean): void {
    this.panel.hidden = !open;
    this.button.setAttribute('aria-expanded', String(open));
    this.button.textContent = open ? tr('풀이 숨기기', 'Hide solution') : tr('풀이 보기', 'Show solution');
    if (open) {
      if (this.rendered) this.markScrollable();
      void this.render();
    }
  }

  /** A new problem: the old solution goes, closed. */
  reset(): void {
    this.rendered = false;
    this.panel.replaceChildren();
    this.set(false);
  }

  private async render(): Promise<void> {
    if (this.rendered) return;
    this.rendered = true;
    const forProblem = this.problem();
    this.panel.replaceChildren(h('p', 'ex-loading', tr('풀이를 불러오는 중…', 'Loading the solution…')));
    await loadKatex();
    if (this.ctx.isDisposed || forProblem !== this.problem()) return;
    const list = h('ol', 'ex-steps');
    let number = 0;
    for (const step of forProblem.steps) {
      if (step.heading) {
        // A heading names the steps after it; it takes no number (the next step's value keeps the count).
        const head = h('li', 'ex-step-head');
        renderRich(head, step.text);
        list.append(head);
        continue;
      }
      const li = h('li', 'ex-step');
      li.value = ++number;
      const text = h('p', 'ex-step-text');
      renderRich(text, step.text);
      li.append(text);
      if (step.tex) {
        const m = h('div', 'ex-step-math', step.tex);
        // Inline mode with \displaystyle: display-sized, but KaTeX may break the line after
        // "=" or "≈" on a narrow screen instead of overflowing.
        m.dataset.tex = `\\displaystyle ${step.tex}`;
        void typeset([m]); // at once if KaTeX loaded above; else when a later load succeeds
        li.append(m);
      }
      list.append(li);
    }
    this.panel.replaceChildren(h('p', 'ex-solution-title', tr('풀이', 'Solution')), list);
    this.markScrollable();
    revealBelow(this.panel);
  }

  private onResize(): void {
    this.ctx.cancel(this.resizeTimer);
    this.resizeTimer = this.ctx.later(() => this.markScrollable(), 150);
  }

  /** A formula wider than the card scrolls sideways; such a region must be reachable by keyboard. */
  private markScrollable(): void {
    if (this.ctx.isDisposed || this.panel.hidden) return;
    this.panel.querySelectorAll<HTMLElement>('.ex-step-math').forEach((m) => {
      if (m.scrollWidth > m.clientWidth + 1) {
        m.tabIndex = 0;
        m.setAttribute('role', 'group');
        m.setAttribute('aria-label', tr('풀이 식 (좌우로 스크롤)', 'Solution formula (scrolls sideways)'));
      } else {
        m.removeAttribute('tabindex');
        m.removeAttribute('role');
        m.removeAttribute('aria-label');
      }
    });
  }
}
