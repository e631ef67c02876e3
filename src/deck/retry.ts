// When a panel's code fails to load (offline, a network blip, an old tab after a deploy removed
// its files), the panel says so in Korean with a "다시 시도" button instead of staying blank. The
// controllers never remember a failed import: they try again on the next visit, on the button,
// and when the browser reports the network back (`online`).
import './status.css';
import { tr } from '../i18n/text';

/** Replaces what `el` shows with a load-error message for `what` (with its particle: "장면을"; in English "The scene") and a retry button. */
export function showLoadError(el: HTMLElement, what: string, retry: () => void): void {
  clearLoadError(el);
  const box = document.createElement('div');
  box.className = 'load-error';
  box.setAttribute('role', 'status');
  const text = navigator.onLine
    ? tr(
        `${what} 불러오지 못했습니다. 네트워크 연결을 확인한 뒤 다시 시도해 주세요.`,
        `${what} could not be loaded. Check your network connection and try again.`,
      )
    : tr(
        `오프라인이라 ${what} 불러오지 못했습니다. 연결되면 자동으로 다시 불러옵니다.`,
        `You are offline: ${what.toLowerCase()} could not be loaded. It loads by itself once you are back online.`,
      );
  const button = Object.assign(document.createElement('button'), {
    type: 'button',
    className: 'btn',
    textContent: tr('다시 시도', 'Try again'),
  });
  button.addEventListener('click', () => {
    button.disabled = true;
    retry();
  });
  box.append(Object.assign(document.createElement('p'), { textContent: text }), button);
  el.replaceChildren(box);
  el.dataset.loadError = 'true';
}

/** Removes the message `showLoadError` put in `el`, if any. */
export function clearLoadError(el: HTMLElement): void {
  if (el.dataset.loadError !== 'true') return;
  el.querySelector(':scope > .load-error')?.remove();
  delete el.dataset.loadError;
}
