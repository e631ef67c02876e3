// The ink tools' settings, shared by the controller (a stroke takes them when it starts) and the
// palette (which changes them). Widths are logical px of the 1280×720 frame, chosen to read on a
// projector from the back row.
import type { InkColor, InkTool } from './model';

/** Pressure stored for a pointer without a pressure sensor (mouse, most fingers). */
export const NO_PRESSURE = 0.5;

/** A point rounded for storage: 0.1 logical px, pressure to 0.01. */
export function roundPoint(x: number, y: number, pressure: number): [number, number, number] {
  return [Math.round(x * 10) / 10, Math.round(y * 10) / 10, Math.round(Math.max(0, Math.min(1, pressure)) * 100) / 100];
}

export type ToolName = InkTool | 'eraser';

/** Small, medium, large for each tool (the eraser's is its diameter). */
export const SIZES: Readonly<Record<ToolName, readonly [number, number, number]>> = {
  pen: [3, 6, 11],
  highlighter: [16, 26, 40],
  eraser: [12, 24, 44],
};

export class InkTools {
  tool: ToolName = 'pen';
  readonly color: Record<InkTool, InkColor> = { pen: 'bad', highlighter: 'highlight' };
  readonly size: Record<ToolName, 0 | 1 | 2> = { pen: 1, highlighter: 1, eraser: 1 };

  /** The width of `tool` now. */
  width(tool: ToolName = this.tool): number {
    return SIZES[tool][this.size[tool]];
  }
}
