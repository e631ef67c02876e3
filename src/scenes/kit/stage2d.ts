// Transition barrel: the 2D kit now lives in kit/2d/ (stage, shapes, drag, labels) and kit/plot.ts.
// Scenes not yet moved to their folder import from here; delete this file when none does.
export { createStage2D, Stage2D, type Extent, type Stage2DOptions } from './2d/stage';
export { Stroke, Sector, Dot, Knob, aim, type Zoom, type StrokeOptions } from './2d/shapes';
export { createDragger, dragAngleDeg, type DragHandle } from './2d/drag';
export type { LabelSpot } from './2d/label-layout';
export { Plot, splitForPlot, type PlotSeries, type Rect } from './plot';
export { fmtAngle, texAngle } from './format';
export { playFor } from './play';
export { throttle as throttled } from './throttle';
