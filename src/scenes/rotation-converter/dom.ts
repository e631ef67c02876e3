// Element creation for the converter's panel: properties and children, never HTML strings.

/** A new `<tag>` with `props` assigned (className, textContent, type …) and `children` appended. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> = {},
  children: readonly (Node | string)[] = [],
): HTMLElementTagNameMap[K] {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
}

/** An `<option value>` with its text. */
export const option = (value: string, text: string): HTMLOptionElement => el('option', { value, textContent: text });
