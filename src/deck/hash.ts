// URL controller: `#/N` follows every slide change (a history entry per slide, so back/forward
// walk the deck; a burst of fast moves makes one entry, see ./history) and the deck follows the
// URL on load, back, forward and hand edits.
// A scene may keep its state in the query part (`#/N?t=0.5`), replaced in place; a query edited by
// hand (or reached by back/forward) on the current slide is handed to the scene again.
import type { Deck } from './deck';
import { HistoryWriter } from './history';
import { formatHash, parseHash, parseQuery, type SceneQuery } from '../url/hash';

export class HashController {
  /** The scene query the page was opened with, for the slide it was opened on. */
  private pending: { index: number; query: SceneQuery; edited: boolean } | null = null;
  /** The query last written or followed: a hashchange to anything else on this slide is an edit. */
  private shown = '';
  private readonly queryEdits = new Set<() => void>();
  private readonly querySets = new Set<(query: string) => void>();
  private readonly onPop = () => this.follow();
  private readonly onPageHide = () => this.writer.flushNow();
  private readonly writer = new HistoryWriter();
  private readonly off: () => void;

  constructor(private readonly deck: Deck) {
    const parsed = parseHash(location.hash, deck.count);
    this.pending = { index: parsed.index, query: { ...parsed.query }, edited: false };
    this.shown = formatHash(parsed.index, parsed.query);
    deck.show({ index: parsed.index, step: 0 }, 'init');
    if (!parsed.valid || location.hash === '') this.writer.replace(formatHash(parsed.index, parsed.query));
    // Before the new slide is rendered: the History API forces a style pass, cheap on an unchanged page.
    this.off = deck.onSlide(
      (c) => {
        if (c.source === 'hash' || c.source === 'init') return;
        this.shown = formatHash(c.state.index);
        this.writer.navigate(this.shown);
      },
      { beforeRender: true },
    );
    window.addEventListener('popstate', this.onPop);
    window.addEventListener('hashchange', this.onPop);
    window.addEventListener('pagehide', this.onPageHide);
  }

  /** Calls `fn` when the current slide's query was changed from outside (a hand edit, back/forward); returns the unsubscribe. */
  onQueryEdit(fn: () => void): () => void {
    this.queryEdits.add(fn);
    return () => this.queryEdits.delete(fn);
  }

  /** Calls `fn` with the current slide's scene query (`a=1&b=2`, '' for none) whenever this window's scene writes it; returns the unsubscribe. */
  onQuerySet(fn: (query: string) => void): () => void {
    this.querySets.add(fn);
    return () => this.querySets.delete(fn);
  }

  /** The current slide's scene query as the URL shows it (`a=1&b=2`, '' for none). */
  get query(): string {
    const at = this.shown.indexOf('?');
    return at < 0 ? '' : this.shown.slice(at + 1);
  }

  /** Another window's scene state for slide `index`, the current one: its scene takes it, as it does a hand edit. */
  applyQuery(index: number, query: string): void {
    if (index !== this.deck.state.index || query === this.query) return;
    const parsed = parseQuery(query);
    this.pending = { index, query: parsed, edited: true };
    this.shown = formatHash(index, parsed);
    this.writer.replace(this.shown);
    for (const fn of this.queryEdits) fn();
  }

  /** Takes the scene query meant for slide `index` (once), if the URL carried one. */
  takeQuery(index: number): SceneQuery | null {
    if (!this.pending || this.pending.index !== index) return null;
    const { query, edited } = this.pending;
    this.pending = null;
    // An edit that removed the query still means "the slide's own values".
    return Object.keys(query).length || edited ? query : null;
  }

  /** Writes a scene's state into the current slide's URL without a new history entry. */
  setQuery(query: Record<string, string>): void {
    this.shown = formatHash(this.deck.state.index, query);
    this.writer.replace(this.shown);
    const q = this.query;
    for (const fn of this.querySets) fn(q);
  }

  private follow(): void {
    this.writer.cancel();
    const parsed = parseHash(location.hash, this.deck.count);
    if (!parsed.valid) this.writer.replace(formatHash(parsed.index, parsed.query));
    const hash = formatHash(parsed.index, parsed.query);
    if (parsed.index !== this.deck.state.index) {
      this.pending = { index: parsed.index, query: { ...parsed.query }, edited: false };
      this.deck.goTo(parsed.index, 'hash');
    } else if (hash !== this.shown) {
      this.pending = { index: parsed.index, query: { ...parsed.query }, edited: true };
      this.shown = hash;
      for (const fn of this.queryEdits) fn();
      const q = this.query;
      for (const fn of this.querySets) fn(q);
    }
    this.shown = hash;
  }

  destroy(): void {
    this.off();
    this.queryEdits.clear();
    this.querySets.clear();
    window.removeEventListener('popstate', this.onPop);
    window.removeEventListener('hashchange', this.onPop);
    window.removeEventListener('pagehide', this.onPageHide);
    this.writer.destroy();
  }
}
