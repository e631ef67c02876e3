// Entry point: builds the deck over the slides the build step put in the page and wires the
// controllers around it. `?presenter` opens the presenter view; `?print` the print layout.
// Controllers are created in the order their actions appear in the toolbar and the help overlay.
import '@fontsource/jetbrains-mono/latin-400.css';
import './styles/deck.css';
import { Deck } from './deck/deck';
import { Actions } from './deck/actions';
import { addMoves } from './deck/moves';
import { chunkContent } from './deck/chunks';
import { KeyboardController } from './deck/keyboard';
import { HashController } from './deck/hash';
import { TouchController } from './deck/touch';
import { ProgressController } from './deck/progress';
import { ThemeController } from './deck/theme';
import { ScaleController } from './deck/scale';
import { BlackoutController } from './deck/blackout';
import { FullscreenController } from './deck/fullscreen';
import { HelpController } from './deck/help';
import { OverviewController } from './deck/overview';
import { SyncController, presenterAction } from './deck/sync';
import { PresenterView } from './deck/presenter-view';
import { SceneController } from './deck/scenes';
import { ExerciseController } from './deck/exercises';
import { PrintController } from './deck/print';
import { LayoutController } from './deck/layout';
import { Toolbar } from './deck/toolbar';
import { FitController } from './deck/fit';
import { BoxesController } from './deck/boxes';
import { BackgroundContent } from './deck/background';
import { FirstInteraction } from './deck/interaction';
import { exposeForTests } from './deck/test-hook';
import { NoticeController } from './deck/notice';
import { DocumentController } from './deck/document';
import { registerOffline } from './deck/offline';
import { HallTools } from './deck/hall';
import { setMode } from './deck/shell';
import { ClassController } from './class/controller';
import { syncScope } from './class/config';
import { lang } from './i18n/lang';
import { englishContent } from './i18n/english-deck';
import { LanguageSwitch } from './i18n/switch';
import type { ContentSource } from './deck/deck';
import { tr } from './i18n/text';

/** Anything that adds listeners or DOM and takes them away again. */
interface Destroyable {
  destroy(): void;
}

/** The running deck. */
export interface DeckHandle {
  readonly deck: Deck;
  /**
   * Destroys every controller, the last created first (as reveal.js's `destroy` does): their
   * listeners, timers and observers are removed and their DOM changes undone, so the page is the
   * build's static slides again.
   */
  destroy(): void;
}

/** What every window's controllers are wired from. */
interface Wiring {
  readonly root: HTMLElement;
  readonly announcer: HTMLElement;
  readonly params: URLSearchParams;
  readonly deck: Deck;
  readonly actions: Actions;
  readonly keyboard: KeyboardController;
  /** Registers a controller for the handle's `destroy()`; returns it. */
  readonly own: <T extends Destroyable>(c: T) => T;
}

/** Starts the deck on the page's `#deck`: the audience view, or the presenter view with `?presenter`. */
export function startDeck(content: ContentSource = chunkContent()): DeckHandle {
  const root = document.getElementById('deck');
  const announcer = document.getElementById('announcer');
  if (!root || !announcer) throw new Error('index.html lacks #deck or #announcer');
  const owned: Destroyable[] = [];
  const own = <T extends Destroyable>(c: T): T => {
    owned.push(c);
    return c;
  };
  const deck = own(new Deck(root, content));
  const actions = new Actions();
  own({ destroy: addMoves(actions, deck) });
  const keyboard = own(new KeyboardController(deck, actions));
  const w: Wiring = { root, announcer, params: new URLSearchParams(location.search), deck, actions, keyboard, own };
  if (w.params.has('presenter')) startPresenter(w);
  else startAudience(w);
  own(new HelpController(actions, keyboard));
  return {
    deck,
    destroy() {
      for (const c of owned.splice(0).reverse()) c.destroy();
    },
  };
}

function startPresenter({ params, deck, actions, keyboard, own }: Wiring): void {
  deck.show({ index: 0, step: 0 }, 'init');
  own(new NoticeController()); // the instructor sees storage and version notices here too
  const view = own(new PresenterView(deck, actions));
  // The skip link lands on the notes (the previews are pictures, hidden from screen readers).
  own(
    new DocumentController(deck, tr('발표자 보기 — ', 'Presenter view — '), () => document.querySelector<HTMLElement>('.presenter-notes')),
  );
  const sync = own(new SyncController(deck, 'presenter'));
  own({ destroy: sync.onSnapshot((index, src, panel) => view.setSnapshot(index, src, panel)) });
  own(new BlackoutController(actions, sync, false));
  own(new ThemeController(actions));
  own(new LanguageSwitch(deck, actions, null));
  own(new FullscreenController(actions));
  const cls = own(new ClassController({ deck, actions, sync, hash: null, params, presenterWindow: true }));
  own(new HallTools({ role: 'presenter', deck, actions, keyboard, sync, preview: view, classLink: () => cls.studentLink() }));
  own(new Toolbar(actions, ['fullscreen']));
}

function startAudience({ root, announcer, params, deck, actions, keyboard, own }: Wiring): void {
  own(new NoticeController());
  const interaction = own(new FirstInteraction());
  const hash = own(new HashController(deck));
  const sync = own(new SyncController(deck, 'audience', hash, syncScope(params)));
  const layout = own(new LayoutController(deck, interaction));
  own(new ProgressController(deck, announcer));
  own(new DocumentController(deck));
  own(new TouchController(actions, root));
  own(new OverviewController(deck, actions, keyboard));
  own({ destroy: actions.add(presenterAction()) });
  const theme = own(new ThemeController(actions));
  own(new LanguageSwitch(deck, actions, () => hash.query));
  own(new FullscreenController(actions));
  own(new BlackoutController(actions, sync, true));
  const scenes = own(
    new SceneController(deck, hash, () => layout.reading, theme.onChange, {
      feed: { wanted: () => sync.presenterConnected, publish: (index, src, panel) => sync.postSnapshot(index, src, panel) },
      waitFor: () => (layout.reading && !params.has('print') ? interaction : null),
    }),
  );
  own({ destroy: sync.onPresenter(() => scenes.feedSoon()) });
  exposeForTests({
    refusals: () => ({ refused: sync.session?.provider.refused ?? 0, slowest: sync.session?.provider.slowestRefusal ?? 0 }),
  });
  const cls = own(new ClassController({ deck, actions, sync, hash, params, presenterWindow: false }));
  const exercises = own(new ExerciseController(deck, () => cls.answers));
  const fit = own(new FitController(deck, () => !layout.reading || params.has('print')));
  own(new ScaleController(root, () => fit.refit()));
  own(new BoxesController(deck, actions, () => !layout.reading));
  own(new BackgroundContent(deck, interaction));
  const slideBox = () => !layout.reading;
  own(new HallTools({ role: 'audience', deck, actions, keyboard, sync, preview: null, slideBox, classLink: () => cls.studentLink() }));
  own(new PrintController(actions, deck, scenes, exercises, fit, params.has('print')));
  own(new Toolbar(actions));
  own(readyMark());
  own(registerOffline(params));
}

/** The `ready` mode while the deck runs (the stylesheet shows slide 1 until then). */
function readyMark(): Destroyable {
  setMode('ready', true);
  return { destroy: () => setMode('ready', false) };
}

function start(content?: ContentSource): void {
  const handle = startDeck(content);
  exposeForTests({ destroy: () => handle.destroy(), ensureAll: () => handle.deck.ensureAll() });
}

// In English the sections get their English first (src/i18n/english-deck.ts); Korean starts at once.
// Should the English index not load (offline before the worker has it), the deck runs on the
// Korean the page carries rather than stay hidden.
if (lang() === 'en')
  englishContent(document.getElementById('deck')!).then(start, () => {
    document.documentElement.dataset.langIn = '';
    start();
  });
else start();
