// Entry point: builds the deck over the slides the build step put in the page and wires the
// controllers around it. `?presenter` opens the presenter view; `?print` the print layout.
import '@fontsource/noto-sans-kr/400.css';
import '@fontsource/noto-sans-kr/700.css';
import '@fontsource/jetbrains-mono/latin-400.css';
import './styles/deck.css';
import { Deck } from './deck/deck';
import { chunkContent } from './deck/chunks';
import { KeyboardController } from './deck/keyboard';
import { HashController } from './deck/hash';
import { TouchController } from './deck/touch';
import { ProgressController } from './deck/progress';
import { ThemeController } from './deck/theme';
import { ScaleController } from './deck/scale';
import { BlackoutController } from './deck/blackout';
import { HelpController } from './deck/help';
import { OverviewController } from './deck/overview';
import { SyncController, openPresenter } from './deck/sync';
import { PresenterView } from './deck/presenter-view';
import { SceneController } from './deck/scenes';
import { ExerciseController } from './deck/exercises';
import { PrintController } from './deck/print';
import { LayoutController } from './deck/layout';
import { Toolbar } from './deck/toolbar';
import { FitController } from './deck/fit';
import { BackgroundContent } from './deck/background';
import { FirstInteraction } from './deck/interaction';
import { exposeForTests } from './deck/test-hook';
import { NoticeController } from './deck/notice';
import { registerOffline } from './deck/offline';
import type { ActionName } from './deck/shortcuts';
import { HallTools } from './deck/hall';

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

/** What the shortcut actions reach; controllers that only some windows have are optional. */
interface Actions {
  readonly deck: Deck;
  readonly theme: ThemeController;
  readonly help: HelpController;
  overview?: OverviewController;
  blackout?: BlackoutController;
  hall?: HallTools;
}

/** The one dispatcher of the shortcut table's actions (keyboard and toolbar alike). */
function runner(a: Actions): (action: ActionName) => void {
  return (action) => {
    if (a.blackout?.active && action !== 'blackout') a.blackout.toggle(false);
    switch (action) {
      case 'next':
        return a.deck.next('key');
      case 'prev':
        return a.deck.prev('key');
      case 'first':
        return a.deck.first('key');
      case 'last':
        return a.deck.last('key');
      case 'overview':
        return a.overview?.toggle();
      case 'escape':
        return a.help.open ? a.help.toggle() : a.overview?.toggle();
      case 'presenter':
        return void openPresenter();
      case 'fullscreen':
        if (document.fullscreenElement) void document.exitFullscreen();
        else void document.documentElement.requestFullscreen?.().catch(() => undefined);
        return;
      case 'blackout':
        return a.blackout?.toggle();
      case 'theme':
        return a.theme.toggle();
      case 'help':
        return a.help.toggle();
      default: // the hall tools: draw, undo, laser, spotlight, qr, focus
        return a.hall?.run(action);
    }
  };
}

/** What every window's controllers are wired from. */
interface Wiring {
  readonly root: HTMLElement;
  readonly announcer: HTMLElement;
  readonly params: URLSearchParams;
  readonly actions: Actions;
  readonly keyboard: KeyboardController;
  readonly run: (action: ActionName) => void;
  /** Registers a controller for the handle's `destroy()`; returns it. */
  readonly own: <T extends Destroyable>(c: T) => T;
}

/** Starts the deck on the page's `#deck`: the audience view, or the presenter view with `?presenter`. */
export function startDeck(): DeckHandle {
  const root = document.getElementById('deck');
  const announcer = document.getElementById('announcer');
  if (!root || !announcer) throw new Error('index.html lacks #deck or #announcer');
  const owned: Destroyable[] = [];
  const own = <T extends Destroyable>(c: T): T => {
    owned.push(c);
    return c;
  };
  const deck = own(new Deck(root, chunkContent()));
  const actions: Actions = { deck, theme: own(new ThemeController()), help: own(new HelpController()) };
  const run = runner(actions);
  const keyboard = own(new KeyboardController(deck, run));
  const w: Wiring = { root, announcer, params: new URLSearchParams(location.search), actions, keyboard, run, own };
  if (w.params.has('presenter')) startPresenter(w);
  else startAudience(w);
  return {
    deck,
    destroy() {
      for (const c of owned.splice(0).reverse()) c.destroy();
    },
  };
}

function startPresenter({ actions, keyboard, run, own }: Wiring): void {
  const { deck } = actions;
  deck.show({ index: 0, step: 0 }, 'init');
  const view = own(new PresenterView(deck));
  const sync = own(new SyncController(deck, 'presenter'));
  sync.onSnapshot = (index, src) => view.setSnapshot(index, src);
  const toolbar = own(new Toolbar(run, ['presenter', 'overview', 'fullscreen']));
  actions.hall = own(new HallTools({ role: 'presenter', deck, keyboard, sync, toolbar, preview: view }));
}

function startAudience({ root, announcer, params, actions, keyboard, run, own }: Wiring): void {
  const { deck } = actions;
  own(new NoticeController());
  const interaction = own(new FirstInteraction());
  const hash = own(new HashController(deck));
  const layout = own(new LayoutController(deck, interaction));
  own(new ScaleController(root));
  own(new ProgressController(deck, announcer));
  own(new TouchController(deck, root));
  actions.overview = own(new OverviewController(deck, keyboard));
  actions.blackout = own(new BlackoutController());
  const sync = own(new SyncController(deck, 'audience'));
  const scenes = own(
    new SceneController(deck, hash, () => layout.reading, actions.theme.onChange, {
      feed: { wanted: () => sync.presenterConnected, publish: (index, src) => sync.postSnapshot(index, src) },
      waitFor: () => (layout.reading && !params.has('print') ? interaction : null),
    }),
  );
  sync.onPresenter = () => {
    scenes.feedSoon();
    actions.hall?.presenterConnected();
  };
  const exercises = own(new ExerciseController(deck));
  const fit = own(new FitController(deck, () => !layout.reading || params.has('print')));
  own(new PrintController(deck, scenes, exercises, fit, params.has('print')));
  const toolbar = own(new Toolbar(run));
  own(new BackgroundContent(deck, interaction));
  const slideBox = () => !layout.reading;
  actions.hall = own(new HallTools({ role: 'audience', deck, keyboard, sync, toolbar, preview: null, slideBox }));
  own(readyMark());
  own(registerOffline(params));
}

/** `deck-ready` on <body> while the deck runs (the stylesheet shows slide 1 until then). */
function readyMark(): Destroyable {
  document.body.classList.add('deck-ready');
  return { destroy: () => document.body.classList.remove('deck-ready') };
}

const handle = startDeck();
exposeForTests({ destroy: () => handle.destroy(), ensureAll: () => handle.deck.ensureAll() });
