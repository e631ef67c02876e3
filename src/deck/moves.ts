// The deck's moves as actions: next and previous (a step, then a slide), first and last. Clickers
// send PageDown/PageUp; `n`/`p` are reveal.js's keys.
import type { Deck } from './deck';
import type { Actions } from './actions';
import { tr } from '../i18n/text';

/** Registers the moves in `actions`; returns the function that removes them. */
export function addMoves(actions: Actions, deck: Deck): () => void {
  const offs = [
    actions.add({
      name: 'prev',
      keys: ['ArrowLeft', 'ArrowUp', 'PageUp', 'p'],
      keyLabel: '← ↑ PageUp',
      label: tr('이전', 'Previous'),
      icon: '<path d="M13 4 7 10l6 6"/>',
      run: () => deck.prev('user'),
    }),
    actions.add({
      name: 'next',
      keys: ['ArrowRight', 'ArrowDown', ' ', 'PageDown', 'n'],
      keyLabel: '→ ↓ Space PageDown',
      label: tr('다음', 'Next'),
      help: tr('다음 (단계 → 슬라이드)', 'Next (step, then slide)'),
      icon: '<path d="m7 4 6 6-6 6"/>',
      run: () => deck.next('user'),
    }),
    actions.add({
      name: 'first',
      keys: ['Home'],
      keyLabel: 'Home',
      label: tr('처음 슬라이드', 'First slide'),
      run: () => deck.first('user'),
    }),
    actions.add({ name: 'last', keys: ['End'], keyLabel: 'End', label: tr('마지막 슬라이드', 'Last slide'), run: () => deck.last('user') }),
  ];
  return () => offs.forEach((off) => off());
}
