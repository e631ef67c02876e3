// Entry point: builds the deck over the slides the build step put in the page and wires the
// controllers around it. `?presenter` opens the presenter view; `?print` the print layout.
import 'katex/dist/katex.min.css';
import '@fontsource/noto-sans-kr/400.css';
import '@fontsource/noto-sans-kr/700.css';
import '@fontsource/jetbrains-mono/latin-400.css';
import './styles/deck.css';
import './styles/code.css';
import './styles/scene.css';
import { Deck } from './deck/deck';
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
import { NoticeController } from './deck/notice';
import { registerOffline } from './deck/offline';
import type { ActionName } from './deck/shortcuts';

function start(): void {
  const root = document.getElementById('deck');
  const announcer = document.getElementById('announcer');
  if (!root || !announcer) throw new Error('index.html lacks #deck or #announcer');
  const params = new URLSearchParams(location.search);
  const deck = new Deck(root);
  const theme = new ThemeController();
  const help = new HelpController();
  let overview: OverviewController | null = null;
  let blackout: BlackoutController | null = null;

  const run = (action: ActionName): void => {
    if (blackout?.active && action !== 'blackout') blackout.toggle(false);
    switch (action) {
      case 'next':
        return deck.next('key');
      case 'prev':
        return deck.prev('key');
      case 'first':
        return deck.first('key');
      case 'last':
        return deck.last('key');
      case 'overview':
        return overview?.toggle();
      case 'escape':
        return help.open ? undefined : overview?.toggle();
      case 'presenter':
        return void openPresenter();
      case 'fullscreen':
        if (document.fullscreenElement) void document.exitFullscreen();
        else void document.documentElement.requestFullscreen?.().catch(() => undefined);
        return;
      case 'blackout':
        return blackout?.toggle();
      case 'theme':
        return theme.toggle();
      case 'help':
        return help.toggle();
    }
  };

  const keyboard = new KeyboardController(deck, run);
  if (params.has('presenter')) {
    deck.show({ index: 0, step: 0 }, 'init');
    const view = new PresenterView(deck);
    const sync = new SyncController(deck, 'presenter');
    sync.onSnapshot = (index, src) => view.setSnapshot(index, src);
    new Toolbar(run, ['presenter', 'overview', 'fullscreen']);
    return;
  }
  new NoticeController();
  const hash = new HashController(deck);
  const layout = new LayoutController(deck);
  new ScaleController(root);
  new ProgressController(deck, announcer);
  new TouchController(deck, root);
  overview = new OverviewController(deck, keyboard);
  blackout = new BlackoutController();
  const sync = new SyncController(deck, 'audience');
  const scenes = new SceneController(deck, hash, () => layout.reading, {
    wanted: () => sync.presenterConnected,
    publish: (index, src) => sync.postSnapshot(index, src),
  });
  sync.onPresenter = () => scenes.feedSoon();
  const exercises = new ExerciseController(deck);
  const fit = new FitController(deck, () => !layout.reading || params.has('print'));
  new PrintController(scenes, exercises, fit, params.has('print'));
  new Toolbar(run);
  document.body.classList.add('deck-ready');
  registerOffline(params);
}

start();
