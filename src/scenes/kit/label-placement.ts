// Where a scene's labels go so that none covers another, a drag handle, a drawn line or the panel's
// edge. Pure (no DOM): boxes in, centres out. Each label has a preferred centre (at its anchor, or
// nudged from it) and a fixed grid of candidates around it, tried nearest first. Labels are placed
// in priority order (index order); a search with conflict-directed backjumping finds a placement
// where no label overlaps anything when the candidates hold one (within a budget), else each label
// takes its least-covered candidate. A label keeps the
// previous frame's candidate while it is still free and not much farther (hysteresis), so labels
// do not jump between frames while the user drags.

/** One label: inputs (anchor, preferred centre, size, active) and outputs (choice, x, y). */
export interface PlacedLabel {
  /** The point the label names, px: a displaced label's leader line starts here. */
  ax: number;
  ay: number;
  /** Where the label's centre goes if nothing is in the way, px. */
  px: number;
  py: number;
  /** The label's box size, px. */
  w: number;
  h: number;
  /** The rectangle the label must stay inside, px (its panel, or its half of one). */
  bx0: number;
  by0: number;
  bx1: number;
  by1: number;
  /** Hidden labels take no place. */
  active: boolean;
  /** The candidate chosen (0: the preferred centre); read as the previous frame's choice. */
  choice: number;
  /** The centre chosen, px. */
  x: number;
  y: number;
}

/** What labels must avoid: flat lists of boxes [x0, y0, x1, y1, …] and segments from (x0, y0) to their tip (x1, y1), […]. */
export interface Obstacles {
  readonly rects: number[];
  rectCount: number;
  readonly segments: number[];
  segmentCount: number;
}

/** Candidates on a grid around the preferred centre: ±GX steps of a quarter width across, ±GY half heights up and down. */
const GX = 6;
const GY = 6;
const COLS = 2 * GX + 1;
/** The grid cell of the centre (candidate 0 is always the centre). */
const CENTRE_CELL = GY * COLS + GX;
/** Candidates per label. */
export const CANDIDATES = COLS * (2 * GY + 1);
/** Clear space between a label and what it avoids, px. */
export const GAP = 3;
/** A segment (an arrow) ending this close to a label's anchor is the thing it names: not an obstacle to it. */
const OWN_SEGMENT_PX = 4;
/** How much nearer (px) another candidate must be to win over the previous frame's. */
const HYSTERESIS_PX = 18;
/** The search's limit on tried placements per frame before it settles for the least overlap. */
const BUDGET = 6000;
/** What crossing a segment costs, in the same units as an overlap's area (px²). */
const SEGMENT_COST = 400;
/** What each px² of a label outside its bounds costs. */
const OUTSIDE_COST = 1000;

/** Candidate `k`'s offset from the preferred centre for a w × h label, into out[0], out[1] (k = 0: none). */
export function candidateOffset(k: number, w: number, h: number, out: number[]): void {
  const cell = k === 0 ? CENTRE_CELL : k - 1 < CENTRE_CELL ? k - 1 : k;
  out[0] = ((cell % COLS) - GX) * (w / 4 + GAP / 2);
  out[1] = (Math.floor(cell / COLS) - GY) * (h / 2 + GAP);
}

/** Reused buffers, grown to the largest label count seen. */
class Scratch {
  /** Per label × candidate: centre x, y, cost (distance), static penalty. */
  cx = new Float64Array(0);
  cy = new Float64Array(0);
  cost = new Float64Array(0);
  fixed = new Float64Array(0);
  /** Per label: candidate indices sorted by cost, and the search's current pick. */
  order = new Int32Array(0);
  pick = new Int32Array(0);
  /** Per search depth: which earlier depths blocked one of its candidates (n × n flags). */
  conflicts = new Uint8Array(0);
  /** Active labels the search places, those no candidate frees (placed last), and those placed so far. */
  active: number[] = [];
  blocked: number[] = [];
  done: number[] = [];
  /** The segments (their offsets in Obstacles.segments) near the label being prepared. */
  near: number[] = [];
  nearCount = 0;
  readonly off = [0, 0];

  ensure(n: number): void {
    if (this.cx.length >= n * CANDIDATES) return;
    const m = n * CANDIDATES;
    this.cx = new Float64Array(m);
    this.cy = new Float64Array(m);
    this.cost = new Float64Array(m);
    this.fixed = new Float64Array(m);
    this.order = new Int32Array(m);
    this.pick = new Int32Array(n);
  }

  /** Room for the conflict flags of n searched labels. */
  ensureConflicts(n: number): void {
    if (this.conflicts.length < n * n) this.conflicts = new Uint8Array(n * n);
  }
}

const S = new Scratch();

/** Overlap area of two boxes given by centres and half sizes (0 if apart). */
function overlap(ax: number, ay: number, ahw: number, ahh: number, bx0: number, by0: number, bx1: number, by1: number): number {
  const w = Math.min(ax + ahw, bx1) - Math.max(ax - ahw, bx0);
  const h = Math.min(ay + ahh, by1) - Math.max(ay - ahh, by0);
  return w > 0 && h > 0 ? w * h : 0;
}

/** Liang–Barsky clipping state: the segment's parameter interval still inside the box. */
const clip = { t0: 0, t1: 1 };

/** Clips the interval by one box edge (p · t ≤ q); false when nothing is left. */
function clipEdge(p: number, q: number): boolean {
  if (p === 0) return q >= 0;
  const r = q / p;
  if (p < 0) clip.t0 = Math.max(clip.t0, r);
  else clip.t1 = Math.min(clip.t1, r);
  return clip.t0 <= clip.t1;
}

/** Whether segment (x0, y0)–(x1, y1) crosses the box [bx0, bx1] × [by0, by1] (Liang–Barsky). */
export function segmentHitsBox(
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  bx0: number,
  by0: number,
  bx1: number,
  by1: number,
): boolean {
  const dx = x1 - x0;
  const dy = y1 - y0;
  clip.t0 = 0;
  clip.t1 = 1;
  return clipEdge(-dx, x0 - bx0) && clipEdge(dx, bx1 - x0) && clipEdge(-dy, y0 - by0) && clipEdge(dy, by1 - y0);
}

/** Keeps in S.near the segments that can reach label l's candidates and do not end at its anchor (the arrow it names). */
function nearSegments(l: PlacedLabel, o: Obstacles): void {
  const rx = GX * (l.w / 4 + GAP / 2) + l.w / 2 + GAP;
  const ry = GY * (l.h / 2 + GAP) + l.h / 2 + GAP;
  const s = o.segments;
  S.nearCount = 0;
  for (let i = 0; i < o.segmentCount * 4; i += 4) {
    const dx = l.ax - s[i + 2];
    const dy = l.ay - s[i + 3];
    if (dx * dx + dy * dy < OWN_SEGMENT_PX * OWN_SEGMENT_PX) continue;
    if (Math.max(s[i], s[i + 2]) < l.px - rx || Math.min(s[i], s[i + 2]) > l.px + rx) continue;
    if (Math.max(s[i + 1], s[i + 3]) < l.py - ry || Math.min(s[i + 1], s[i + 3]) > l.py + ry) continue;
    if (S.near.length <= S.nearCount) S.near.push(0);
    S.near[S.nearCount++] = i;
  }
}

/** What candidate centre (x, y) of label `l` costs against its bounds, the boxes and the near segments (0: free). */
function staticPenalty(l: PlacedLabel, x: number, y: number, o: Obstacles): number {
  const hw = l.w / 2;
  const hh = l.h / 2;
  const area = l.w * l.h;
  // Outside its bounds is worse than any overlap: a label cut by the edge cannot be read at all.
  let penalty = OUTSIDE_COST * (area - overlap(x, y, hw, hh, l.bx0, l.by0, l.bx1, l.by1));
  const r = o.rects;
  for (let i = 0; i < o.rectCount * 4; i += 4) penalty += overlap(x, y, hw + GAP, hh + GAP, r[i], r[i + 1], r[i + 2], r[i + 3]);
  const s = o.segments;
  const x0 = x - hw - GAP;
  const y0 = y - hh - GAP;
  const x1 = x + hw + GAP;
  const y1 = y + hh + GAP;
  for (let n = 0; n < S.nearCount; n++) {
    const i = S.near[n];
    if (
      Math.max(s[i], s[i + 2]) < x0 ||
      Math.min(s[i], s[i + 2]) > x1 ||
      Math.max(s[i + 1], s[i + 3]) < y0 ||
      Math.min(s[i + 1], s[i + 3]) > y1
    )
      continue;
    if (segmentHitsBox(s[i], s[i + 1], s[i + 2], s[i + 3], x0, y0, x1, y1)) penalty += SEGMENT_COST;
  }
  return penalty;
}

/** Fills label `i`'s candidates (centre, cost, static penalty) and sorts them by cost, the previous choice favoured. */
function prepare(labels: readonly PlacedLabel[], i: number, o: Obstacles): void {
  const l = labels[i];
  const base = i * CANDIDATES;
  nearSegments(l, o);
  for (let k = 0; k < CANDIDATES; k++) {
    candidateOffset(k, l.w, l.h, S.off);
    const x = l.px + S.off[0];
    const y = l.py + S.off[1];
    S.cx[base + k] = x;
    S.cy[base + k] = y;
    S.cost[base + k] = Math.sqrt(S.off[0] * S.off[0] + S.off[1] * S.off[1]) - (k === l.choice ? HYSTERESIS_PX : 0);
    S.fixed[base + k] = staticPenalty(l, x, y, o);
    // Insertion sort by cost; equal costs keep the candidates' order (deterministic).
    let j = k;
    while (j > 0 && S.cost[base + S.order[base + j - 1]] > S.cost[base + k]) {
      S.order[base + j] = S.order[base + j - 1];
      j--;
    }
    S.order[base + j] = k;
  }
}

/** Overlap area of label a's candidate ka with label b's current pick (boxes padded by GAP). */
function labelOverlap(labels: readonly PlacedLabel[], a: number, ka: number, b: number, kb: number): number {
  const la = labels[a];
  const lb = labels[b];
  const ia = a * CANDIDATES + ka;
  const ib = b * CANDIDATES + kb;
  const hw = lb.w / 2 + GAP;
  const hh = lb.h / 2 + GAP;
  return overlap(S.cx[ia], S.cy[ia], la.w / 2, la.h / 2, S.cx[ib] - hw, S.cy[ib] - hh, S.cx[ib] + hw, S.cy[ib] + hh);
}

/** Candidate k of active label `depth` against the labels picked before it: -1 if free, else the first depth it overlaps. */
function conflict(labels: readonly PlacedLabel[], depth: number, k: number): number {
  const a = S.active;
  const i = a[depth];
  for (let d = 0; d < depth; d++) if (labelOverlap(labels, i, k, a[d], S.pick[a[d]]) > 0) return d;
  return -1;
}

let tries = 0;
const FOUND = -1;
const FAILED = -2;

/**
 * Conflict-directed backjumping search for a free candidate for every active label from `depth` on:
 * FOUND (picks in S.pick), FAILED, or the depth to go back to (the latest one that caused the dead end).
 */
function search(labels: readonly PlacedLabel[], depth: number): number {
  const n = S.active.length;
  if (depth === n) return FOUND;
  const i = S.active[depth];
  const base = i * CANDIDATES;
  const conf = S.conflicts;
  conf.fill(0, depth * n, depth * n + n);
  for (let m = 0; m < CANDIDATES; m++) {
    if (++tries > BUDGET) return FAILED;
    const k = S.order[base + m];
    if (S.fixed[base + k] > 0) continue;
    const c = conflict(labels, depth, k);
    if (c >= 0) {
      conf[depth * n + c] = 1;
      continue;
    }
    S.pick[i] = k;
    const r = search(labels, depth + 1);
    if (r !== depth) return r;
  }
  // Dead end: go back to the latest label in the way, handing it the others in the way.
  let back = depth - 1;
  while (back >= 0 && !conf[depth * n + back]) back--;
  if (back < 0) return FAILED;
  for (let d = 0; d < back; d++) if (conf[depth * n + d]) conf[back * n + d] = 1;
  return back;
}

/** Label i's least-covered candidate (then the nearest) against the obstacles and the labels in S.done. */
function leastCovered(labels: readonly PlacedLabel[], i: number): number {
  const base = i * CANDIDATES;
  let best = 0;
  let bestScore = Infinity;
  for (let n = 0; n < CANDIDATES; n++) {
    const k = S.order[base + n];
    let score = S.fixed[base + k];
    for (const j of S.done) score += labelOverlap(labels, i, k, j, S.pick[j]);
    if (score < bestScore) {
      bestScore = score;
      best = k;
    }
  }
  return best;
}

/** Greedy: each label of `list` in turn takes its least-covered candidate, after those already done. */
function settle(labels: readonly PlacedLabel[], list: readonly number[]): void {
  for (const i of list) {
    S.pick[i] = leastCovered(labels, i);
    S.done.push(i);
  }
}

/** Whether some candidate of label i is free of the bounds and obstacles. */
function placeable(i: number): boolean {
  for (let k = 0; k < CANDIDATES; k++) if (S.fixed[i * CANDIDATES + k] === 0) return true;
  return false;
}

/**
 * Places the first `count` labels (priority = index order) avoiding each other and `o`: writes each
 * active label's choice and centre (x, y). Deterministic: the same input gives the same output.
 */
export function placeLabels(labels: readonly PlacedLabel[], count: number, o: Obstacles): void {
  S.ensure(count);
  S.active.length = 0;
  S.blocked.length = 0;
  S.done.length = 0;
  for (let i = 0; i < count; i++) {
    if (!labels[i].active) continue;
    prepare(labels, i, o);
    (placeable(i) ? S.active : S.blocked).push(i);
  }
  S.ensureConflicts(S.active.length);
  tries = 0;
  if (search(labels, 0) === FOUND) for (const i of S.active) S.done.push(i);
  else settle(labels, S.active);
  // Labels that cannot be free of the obstacles anywhere take the least-covered place last.
  settle(labels, S.blocked);
  for (const i of S.done) {
    const l = labels[i];
    const k = S.pick[i];
    l.choice = k;
    l.x = S.cx[i * CANDIDATES + k];
    l.y = S.cy[i * CANDIDATES + k];
  }
}

/** An empty obstacle set. */
export function createObstacles(): Obstacles {
  return { rects: [], rectCount: 0, segments: [], segmentCount: 0 };
}
