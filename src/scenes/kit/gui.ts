// lil-gui inside the scene's panel, with the deck's conventions: degrees in the UI, a Reset button.
import GUI from 'lil-gui';
import type { SceneHost } from '../types';
import { tr } from '../../i18n/text';

/** A lil-gui placed in `host.controls` (never over the slide text). Dispose with `gui.destroy()`. */
export function createGui(host: SceneHost, title = tr('조작', 'Controls')): GUI {
  const gui = new GUI({ container: host.controls, title, width: 260 });
  gui.domElement.classList.add('scene-gui');
  // The 4:3 frame floats the controls over the picture (scene.css): closed, they cover little of it.
  if (document.documentElement.dataset.frame === 'tall') gui.close();
  return gui;
}

/** Shows the state's current values in every control of `gui` (after the state changed elsewhere). */
export function refreshGui(gui: GUI): void {
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
}

/** Adds the "초기화" ("Reset") button every scene has; the controls show the reset values afterwards. */
export function addReset(gui: GUI, reset: () => void): void {
  gui
    .add(
      {
        reset: () => {
          reset();
          refreshGui(gui);
        },
      },
      'reset',
    )
    .name(tr('초기화 (Reset)', 'Reset'));
}
