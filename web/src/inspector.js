// Backward-pass inspector (per-knot heatmap of the `backward` summaries; a click fetches the
// knot's Q-function blocks and gains) and forward-pass inspector (line-search trials: expected vs
// actual reduction against the model ΔJ(α) = α d1 + ½ α² d2).
import { fmt, num } from './plots.js';

const ROWS = [
  { key: 'kNorm', label: '‖k‖' },
  { key: 'KNorm', label: '‖K‖' },
  { key: 'QuNorm', label: '‖Qu‖' },
  { key: 'QuuMinEig', label: 'λmin Quu' },
  { key: 'VxNorm', label: '‖Vx‖' },
  { key: 'gap', label: 'gap' },
];

// A perceptual ramp (dark blue → teal → yellow), evaluated by piecewise-linear interpolation.
const RAMP = [
  [0.0, [31, 40, 91]],
  [0.25, [42, 86, 152]],
  [0.5, [33, 145, 140]],
  [0.75, [122, 209, 81]],
  [1.0, [253, 231, 37]],
];
// Rows that exist only where the knot has a control (empty k, K, Qu, Quu at an impulse knot).
const CONTROL_ROWS = new Set(['kNorm', 'KNorm', 'QuNorm', 'QuuMinEig']);

// 1.2e-3 style, short enough for the colour bar and the row ranges.
function sciShort(v) {
  if (!Number.isFinite(v)) return '–';
  return v.toExponential(1).replace('e+', 'e');
}

// Grey diagonal hatching: a knot without control (an impulse knot), not a value.
function hatchPattern(ctx) {
  const c = document.createElement('canvas');
  c.width = 6;
  c.height = 6;
  const g = c.getContext('2d');
  g.fillStyle = '#f3f4f6';
  g.fillRect(0, 0, 6, 6);
  g.strokeStyle = '#6b7280';
  g.lineWidth = 1;
  g.beginPath();
  g.moveTo(0, 6);
  g.lineTo(6, 0);
  g.stroke();
  return ctx.createPattern(c, 'repeat');
}

function rampColour(s) {
  s = Math.min(Math.max(s, 0), 1);
  for (let i = 1; i < RAMP.length; i++) {
    if (s <= RAMP[i][0]) {
      const [s0, c0] = RAMP[i - 1];
      const [s1, c1] = RAMP[i];
      const w = (s - s0) / (s1 - s0);
      return `rgb(${c0.map((c, j) => Math.round(c + (c1[j] - c) * w)).join(',')})`;
    }
  }
  return 'rgb(253,231,37)';
}
// The ramp as 256 ready colour strings (a long horizon draws thousands of cells).
const RAMP_LUT = Array.from({ length: 256 }, (_, i) => rampColour(i / 255));
const ramp = (s) => RAMP_LUT[Math.round(Math.min(Math.max(Number.isFinite(s) ? s : 0, 0), 1) * 255)];

/// A DOM element with attributes (`class`, `text`, `data-*`, properties) and children.
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  e.append(...children.filter((c) => c != null));
  return e;
}

function fitCanvas(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.floor(canvas.clientWidth));
  const h = Math.max(1, Math.floor(canvas.clientHeight));
  if (canvas.width !== w * ratio || canvas.height !== h * ratio) {
    canvas.width = w * ratio;
    canvas.height = h * ratio;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  return { ctx, w, h };
}

// Iterations as a short list: "0, 3, 93–100".
export function iterationRanges(list) {
  const xs = [...new Set(list)].filter(Number.isFinite).sort((a, b) => a - b);
  const out = [];
  for (let i = 0; i < xs.length; ) {
    let j = i;
    while (j + 1 < xs.length && xs[j + 1] === xs[j] + 1) j++;
    out.push(j > i + 1 ? `${xs[i]}–${xs[j]}` : j === i + 1 ? `${xs[i]}, ${xs[j]}` : `${xs[i]}`);
    i = j + 1;
  }
  return out.join(', ');
}

// Matrices up to this many rows and columns are numeric tables; larger ones are heatmaps.
const TABLE_MAX = 8;

// The diverging colour of a matrix entry: blue positive, red negative, the strength its log10 |v|
// between lo and hi (s in [0, 1]); below lo (round-off, or exactly 0) a pale grey.
function divergingColour(v, lo, hi) {
  if (!Number.isFinite(v)) return '#111827';
  const a = Math.abs(v);
  if (a === 0 || !(Math.log10(a) >= lo)) return '#f3f4f6';
  const s = hi > lo ? (Math.log10(a) - lo) / (hi - lo) : 1;
  const k = 0.12 + 0.88 * Math.min(Math.max(s, 0), 1);
  const base = v > 0 ? [29, 78, 216] : [220, 38, 38];
  const c = base.map((x) => Math.round(255 + (x - 255) * k));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

// The state names split into the position (q:) and velocity (v:) halves, for the block lines.
function halfOf(names) {
  const n = names?.length ?? 0;
  if (n >= 2 && n % 2 === 0 && String(names[0]).startsWith('q:') && String(names[n / 2]).startsWith('v:')) return n / 2;
  return 0;
}

// `text` cut with an ellipsis to at most maxW pixels in ctx's font.
function fitText(ctx, text, maxW) {
  const s = String(text ?? '');
  if (ctx.measureText(s).width <= maxW) return s;
  let lo = 0;
  let hi = s.length;
  while (lo < hi) {
    const mid = Math.ceil((lo + hi) / 2);
    if (ctx.measureText(`${s.slice(0, mid)}…`).width <= maxW) lo = mid;
    else hi = mid - 1;
  }
  return `${s.slice(0, lo)}…`;
}

// Cells at least this tall carry their row and column names drawn beside the grid (opts.labels).
const LABEL_MIN_CELL = 8;

// A large matrix (or vector) as a heatmap: log10 |value| with the sign as the hue, a colour bar
// with its range, the q/v blocks of a state axis marked, and the entry under the pointer named.
// opts (all optional; the per-knot matrices pass none): labels — the row and column names drawn
// beside the grid (when the cells are tall enough to read them); blocks — {rows, cols}: indices
// where a block starts, drawn as lines with a frame round the grid; bar — false: no colour bar;
// cell, top — the cell size and the grid's top edge (heatmaps side by side with aligned rows);
// left — the least room left of the grid;
// maxCell — the largest cell (16 px); right — a text per row drawn right of the grid (a vector's
// names and values); column — a one-column matrix named by its rows only in the tooltip; where —
// (r, c) → a note for the tooltip (the block of the entry).
function matrixHeatmap(name, rows, rowNames, colNames, width, opts = {}) {
  const R = rows.length;
  const C = rows[0]?.length ?? 0;
  let amax = 0;
  let amin = Infinity;
  for (const r of rows) {
    for (const x of r) {
      if (!Number.isFinite(x)) continue;
      const a = Math.abs(x);
      if (a > amax) amax = a;
    }
  }
  // round-off (below 1e-12 of the largest) is not coloured; the range is at most 12 decades
  const floor = amax * 1e-12;
  for (const r of rows) for (const x of r) if (Number.isFinite(x) && Math.abs(x) > floor && Math.abs(x) < amin) amin = Math.abs(x);
  const hi = amax > 0 ? Math.log10(amax) : 0;
  const lo = Number.isFinite(amin) ? Math.log10(amin) : hi;
  const canvas = el('canvas', { class: 'matrix-heatmap', 'data-testid': 'matrix-heatmap' });
  // the room the names take (measured in the labels' font), dropped when the cells come out too small
  const measure = canvas.getContext('2d');
  measure.font = '9px system-ui, sans-serif';
  const widest = (names, cap) => Math.min(cap, Math.ceil(Math.max(0, ...(names ?? []).map((s) => measure.measureText(String(s ?? '')).width))) + 6);
  const rightW = opts.right ? widest(opts.right, 220) + 4 : 0;
  const maxCell = opts.maxCell ?? 16;
  const cellFor = (left) => Math.max(2, Math.min(maxCell, Math.floor((width - left - rightW - 4) / Math.max(C, 1))));
  let labels = !!opts.labels && (rowNames?.length || colNames?.length);
  let left = Math.max(opts.left ?? 0, (halfOf(rowNames) ? 14 : 2) + (labels ? widest(rowNames, 110) : 0));
  let cell = opts.cell ?? cellFor(left);
  if (labels && cell < LABEL_MIN_CELL) {
    labels = false;
    left = Math.max(opts.left ?? 0, halfOf(rowNames) ? 14 : 2);
    cell = opts.cell ?? cellFor(left);
  }
  const colLabelH = labels ? widest(colNames, 90) : 0;
  const top = Math.max(opts.top ?? 0, (halfOf(colNames) ? 12 : 2) + colLabelH);
  const cellH = R === 1 ? Math.max(cell, 14) : cell;
  const barH = opts.bar === false ? 0 : 30;
  const minW = opts.bar === false ? 0 : 180;
  const w = left + C * cell + 2 + rightW;
  const gridH = top + R * cellH + 2;
  const h = gridH + barH;
  canvas.style.width = `${Math.max(w, minW)}px`;
  canvas.style.height = `${h}px`;
  const ratio = window.devicePixelRatio || 1;
  canvas.width = Math.max(w, minW) * ratio;
  canvas.height = h * ratio;
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  for (let r = 0; r < R; r++) {
    for (let c = 0; c < C; c++) {
      ctx.fillStyle = divergingColour(rows[r][c], lo, hi);
      ctx.fillRect(left + c * cell, top + r * cellH, cell, cellH);
    }
  }
  // the q | v blocks of a state axis
  ctx.strokeStyle = '#111827';
  ctx.lineWidth = 1;
  ctx.font = '9px system-ui, sans-serif';
  ctx.fillStyle = '#374151';
  ctx.textBaseline = 'middle';
  const hc = halfOf(colNames);
  if (hc) {
    const x = left + hc * cell;
    ctx.beginPath();
    ctx.moveTo(x + 0.5, top);
    ctx.lineTo(x + 0.5, top + R * cellH);
    ctx.stroke();
    ctx.fillText('q', left + (hc * cell) / 2 - 3, 6);
    ctx.fillText('v', x + (hc * cell) / 2 - 3, 6);
  }
  const hr = halfOf(rowNames);
  if (hr) {
    const y = top + hr * cellH;
    ctx.beginPath();
    ctx.moveTo(left, y + 0.5);
    ctx.lineTo(left + C * cell, y + 0.5);
    ctx.stroke();
    ctx.fillText('q', 3, top + (hr * cellH) / 2);
    ctx.fillText('v', 3, y + (hr * cellH) / 2);
  }
  // blocks: a frame round the grid and a line where each block starts
  if (opts.blocks) {
    ctx.lineWidth = 2;
    ctx.strokeRect(left, top, C * cell, R * cellH);
    ctx.beginPath();
    for (const c of opts.blocks.cols ?? []) {
      if (c <= 0 || c >= C) continue;
      ctx.moveTo(left + c * cell, top);
      ctx.lineTo(left + c * cell, top + R * cellH);
    }
    for (const r of opts.blocks.rows ?? []) {
      if (r <= 0 || r >= R) continue;
      ctx.moveTo(left, top + r * cellH);
      ctx.lineTo(left + C * cell, top + r * cellH);
    }
    ctx.stroke();
    ctx.lineWidth = 1;
  }
  // the names beside the grid (those past the first block line in violet: the contact rows)
  const split = (list) => (list ?? []).find((i) => i > 0) ?? Infinity;
  if (labels) {
    ctx.font = '9px system-ui, sans-serif';
    ctx.textAlign = 'right';
    const rowSplit = split(opts.blocks?.rows);
    for (let r = 0; r < R && rowNames?.length; r++) {
      ctx.fillStyle = r >= rowSplit ? '#6d28d9' : '#374151';
      ctx.fillText(fitText(ctx, rowNames[r] ?? `row ${r}`, left - (hr ? 16 : 4)), left - 3, top + (r + 0.5) * cellH);
    }
    ctx.textAlign = 'left';
    const colSplit = split(opts.blocks?.cols);
    for (let c = 0; c < C && colNames?.length; c++) {
      ctx.save();
      ctx.translate(left + (c + 0.5) * cell, top - 3);
      ctx.rotate(-Math.PI / 2);
      ctx.fillStyle = c >= colSplit ? '#6d28d9' : '#374151';
      ctx.fillText(fitText(ctx, colNames[c] ?? `col ${c}`, colLabelH - 4), 0, 0);
      ctx.restore();
    }
  }
  if (opts.right && cellH >= LABEL_MIN_CELL) {
    ctx.font = '9px system-ui, sans-serif';
    ctx.fillStyle = '#374151';
    ctx.textAlign = 'left';
    const rowSplit = split(opts.blocks?.rows);
    for (let r = 0; r < R; r++) {
      ctx.fillStyle = r >= rowSplit ? '#6d28d9' : '#374151';
      ctx.fillText(fitText(ctx, opts.right[r] ?? '', rightW - 6), left + C * cell + 5, top + (r + 0.5) * cellH);
    }
  }
  const minText = Number.isFinite(amin) ? sciShort(amin) : '0';
  const maxText = amax > 0 ? sciShort(amax) : '0';
  if (barH) {
    // colour bar: −max … (|v| = min) … +max, on a log scale of |v|
    const barW = Math.min(220, Math.max(w, 180) - 8);
    const by = gridH + 4;
    const half = barW / 2;
    for (let i = 0; i < barW; i++) {
      const s = i < half ? 1 - i / half : (i - half) / half; // strength
      const sign = i < half ? -1 : 1;
      ctx.fillStyle = divergingColour(sign * 10 ** (lo + s * (hi - lo)), lo, hi);
      ctx.fillRect(4 + i, by, 1.5, 8);
    }
    ctx.fillStyle = '#4b5563';
    ctx.textBaseline = 'top';
    ctx.fillText(`−${maxText}`, 4, by + 10);
    const mid = `±${minText}`;
    ctx.fillText(mid, 4 + half - ctx.measureText(mid).width / 2, by + 10);
    const plus = `+${maxText}`;
    ctx.fillText(plus, 4 + barW - ctx.measureText(plus).width, by + 10);
  }
  const tip = el('div', { class: 'matrix-tip', hidden: true });
  const at = (e) => {
    const rect = canvas.getBoundingClientRect();
    const c = Math.floor((e.clientX - rect.left - left) / cell);
    const r = Math.floor((e.clientY - rect.top - top) / cellH);
    return r >= 0 && r < R && c >= 0 && c < C ? { r, c, x: e.clientX - rect.left, y: e.clientY - rect.top } : null;
  };
  canvas.addEventListener('mousemove', (e) => {
    const p = at(e);
    if (!p) {
      tip.hidden = true;
      return;
    }
    const v = rows[p.r][p.c];
    const rn = R === 1 ? '' : rowNames?.[p.r] ?? `row ${p.r}`;
    const cn = opts.column ? '' : colNames?.[p.c] ?? `col ${p.c}`;
    const where = opts.where?.(p.r, p.c);
    const index = [rn, cn].filter(Boolean).join(', ');
    tip.textContent = `${name}[${index}] = ${v === null ? 'NaN (not finite)' : Number.isFinite(v) ? v.toPrecision(6) : String(v)}${where ? ` — ${where}` : ''}`;
    tip.dataset.row = rn;
    tip.dataset.col = cn;
    tip.hidden = false;
    // beside the pointer, inside the box (its wrap clips)
    const room = canvas.parentElement?.clientWidth || Math.max(w, 180);
    tip.style.left = `${Math.max(0, Math.min(p.x + 10, room - tip.offsetWidth - 2))}px`;
    tip.style.top = `${p.y + 14}px`;
  });
  canvas.addEventListener('mouseleave', () => (tip.hidden = true));
  canvas.dataset.range = `${minText}…${maxText}`;
  canvas.dataset.cell = String(cell);
  canvas.dataset.left = String(left);
  canvas.dataset.top = String(top);
  canvas.dataset.labels = String(!!labels);
  return { canvas, tip, layout: { left, top, cell, cellH, R, C, labels: !!labels } };
}

// A matrix (array of rows) or a vector: rows and columns labelled with the state (tangent) and
// control names; up to TABLE_MAX × TABLE_MAX a table of numbers shaded by magnitude, larger a
// heatmap (matrixHeatmap). `width`: the room the box may take (no horizontal overflow).
function matrixView(name, value, { rows: rowNames, cols: colNames, note, width }) {
  const isVector = !Array.isArray(value?.[0]);
  const rows = isVector ? (value ? [value] : []) : value;
  const R = rows.length;
  const C = rows[0]?.length ?? 0;
  // a vector is one row; its entries are named by the row names (Qx: the state, Qu: the controls)
  const cNames = isVector ? rowNames : colNames;
  const rNames = isVector ? null : rowNames;
  const dims = isVector ? `${C}` : `${R}×${C}`;
  const large = isVector ? C > TABLE_MAX : R > TABLE_MAX || C > TABLE_MAX;
  const caption = el('figcaption', {}, el('b', { text: name }), ` ${dims}${note ? ` — ${note}` : ''}`);
  const box = el('figure', { class: `matrix-box ${large ? 'heat' : 'small'}`, 'data-name': name, 'data-kind': large ? 'heatmap' : 'table', 'data-rows': String(R), 'data-cols': String(C) }, caption);
  if (!R || !C) {
    box.append(el('p', { class: 'hint', text: 'empty (no control at this knot)' }));
    return box;
  }
  if (large) {
    const { canvas, tip } = matrixHeatmap(name, rows, rNames, cNames, width);
    box.append(el('div', { class: 'matrix-heat-wrap' }, canvas, tip));
    return box;
  }
  let amax = 0;
  for (const r of rows) for (const x of r) if (Number.isFinite(x)) amax = Math.max(amax, Math.abs(x));
  const cellOf = (x) => {
    const td = el('td', { text: num(x), title: x === null ? 'not finite (null from the server)' : String(x) });
    if (amax > 0 && Number.isFinite(x)) {
      const s = Math.abs(x) / amax;
      td.style.background = x >= 0 ? `rgba(37,99,235,${0.35 * s})` : `rgba(220,38,38,${0.35 * s})`;
    }
    return td;
  };
  const th = (text, cls) => el('th', { text: text ?? '', title: text ?? '', class: cls });
  const table = el('table', { class: 'matrix' });
  if (isVector) {
    // a column: name | value
    for (let c = 0; c < C; c++) table.append(el('tr', {}, th(cNames?.[c] ?? String(c), 'row-name'), cellOf(rows[0][c])));
  } else {
    table.append(el('thead', {}, el('tr', {}, el('th', { class: 'corner' }), ...Array.from({ length: C }, (_, c) => th(cNames?.[c] ?? String(c), 'col-name')))));
    const body = el('tbody');
    rows.forEach((r, i) => body.append(el('tr', {}, th(rNames?.[i] ?? String(i), 'row-name'), ...r.map(cellOf))));
    table.append(body);
  }
  box.append(table);
  return box;
}

export class BackwardInspector {
  constructor(root, { fetchIteration, onKnot }) {
    this.root = root;
    this.canvas = root.querySelector('#bw-heatmap');
    this.tooltip = root.querySelector('#bw-tooltip');
    this.summary = root.querySelector('#bw-summary');
    this.matrices = root.querySelector('#bw-matrices');
    this.fetchIteration = fetchIteration;
    this.onKnot = onKnot;
    this.data = null;
    this.selectedKnot = null;
    this.highlightKnot = null;
    this.cache = new Map(); // iteration → Promise of the matrices
    this.token = 0;
    this.layout = null;
    this.canvas.addEventListener('mousemove', (e) => this._hover(e));
    this.canvas.addEventListener('mouseleave', () => (this.tooltip.hidden = true));
    this.canvas.addEventListener('click', (e) => {
      const k = this._knotAt(e);
      if (k != null) this.selectKnot(k);
    });
    new ResizeObserver(() => this.draw()).observe(this.canvas);
    this.absolute = false;
    this.root.dataset.scale = 'row';
    this.names = { state: null, control: null };
    this.kept = null; // the iterations whose matrices the server keeps (latest known)
    this.running = false; // a run streams in: the matrices wait for its end (setRunning)
    this.deferred = false; // a knot's matrices wait for the run to pause or end
    this._empty();
  }

  // While a run streams in, the server may be iterations ahead of the page: the latest
  // `matricesKept` known can still list an iteration the server has dropped by the time it is
  // asked for (a 404). The selected knot's matrices are asked for when the run pauses or ends.
  setRunning(on) {
    const was = this.running;
    this.running = !!on;
    if (was && !this.running && this.deferred) {
      this.deferred = false;
      if (this.selectedKnot != null && this.data) this.selectKnot(Math.min(this.selectedKnot, this.data.knots.length - 1));
    }
  }

  // The model's stateNames (2 nv) and controlNames (nu): the rows and columns of the matrices.
  setNames(state, control) {
    this.names = { state: Array.isArray(state) ? state : null, control: Array.isArray(control) ? control : null };
  }

  // The server's list of iterations whose matrices it keeps (`matricesKept` of backward and
  // iteration events, `kept` of an answer): the latest one known wins.
  setKept(list) {
    if (!Array.isArray(list)) return;
    this.kept = [...list];
    this.root.dataset.kept = iterationRanges(this.kept);
  }

  _empty() {
    this.matrices.replaceChildren(
      el('p', { class: 'hint', text: 'Press Backward (B) to see the Riccati sweep; click a knot for its Q-function blocks.' }),
    );
  }

  reset() {
    this.data = null;
    this.selectedKnot = null;
    this.deferred = false;
    this.cache.clear();
    this.kept = null;
    this.root.dataset.kept = '';
    this.shown = null;
    this.root.dataset.knots = '0';
    this.root.dataset.iteration = '';
    this.summary.textContent = '';
    this._empty();
    this.draw();
  }

  // backward: a `backward` event (or an `iteration` event, which carries the same half)
  show(backward) {
    if (backward === this.shown && backward) return; // the same event: nothing new to draw
    this.shown = backward ?? null;
    const same = this.data && backward && this.data.iteration === backward.iteration;
    this.data = backward?.knots?.length ? backward : null;
    this.root.dataset.knots = String(this.data?.knots.length ?? 0);
    this.root.dataset.iteration = this.data ? String(this.data.iteration) : '';
    if (this.data) {
      const d = this.data;
      this.summary.textContent =
        `iteration ${d.iteration} · cost ${num(d.cost)} · stop ${num(d.stop)} · d1 ${num(d.d1)} · d2 ${num(d.d2)}` +
        ` · reg ${num(d.reg)}${d.backwardFailures ? ` · ${d.backwardFailures} rejected pass(es)` : ''}`;
    } else {
      this.summary.textContent = '';
    }
    if (!same) {
      if (this.selectedKnot != null && this.data) this.selectKnot(Math.min(this.selectedKnot, this.data.knots.length - 1));
      else if (!this.data) this._empty();
      else this.matrices.replaceChildren(el('p', { class: 'hint', text: 'Click a knot for its Q-function blocks and gains (fetched from the server).' }));
    }
    this.draw();
  }

  setHighlight(k) {
    if (k === this.highlightKnot) return;
    this.highlightKnot = k;
    this.draw();
  }

  invalidate() {
    this.cache.clear();
  }

  _knotAt(e) {
    if (!this.layout || !this.data) return null;
    const rect = this.canvas.getBoundingClientRect();
    const x = e.clientX - rect.left;
    const { left, cellW, n } = this.layout;
    const k = Math.floor((x - left) / cellW);
    return k >= 0 && k < n ? k : null;
  }

  _hover(e) {
    const k = this._knotAt(e);
    if (k == null) {
      this.tooltip.hidden = true;
      return;
    }
    const knot = this.data.knots[k];
    const none = this.noControl?.has(k);
    this.tooltip.replaceChildren(
      el('b', { text: `knot ${knot.k ?? k}${this.impulse?.has(k) ? ' (impulse)' : ''}` }),
      ...(none ? [el('div', { class: 'no-control', text: 'no control at this knot (impulse): k, K, Qu, Quu are empty' })] : []),
      ...ROWS.filter((r) => knot[r.key] !== undefined && !(none && CONTROL_ROWS.has(r.key))).map((r) => el('div', { text: `${r.label} = ${num(knot[r.key])}` })),
    );
    this.tooltip.dataset.knot = String(k);
    this.tooltip.hidden = false;
    const rect = this.canvas.getBoundingClientRect();
    const x = e.clientX - rect.left;
    this.tooltip.style.left = `${Math.max(0, Math.min(x + 12, rect.width - 240))}px`;
    this.tooltip.style.top = `${e.clientY - rect.top + 12}px`;
  }

  // model: the `model` event (its phases those of the latest `initial` event, which a parameter
  // can change), traj: the shown trajectory (t, u): which knots have no control (impulse knots:
  // the same time as the next knot, or an empty u) and where phases start.
  setContext(model, traj) {
    const t = traj?.t ?? [];
    const uLen = traj?.uLen ?? [];
    const n = Math.max(0, (traj?.n ?? 0) - 1);
    if (traj && traj === this.contextTraj && model === this.contextModel && model?.phases === this.contextPhases) return;
    this.contextTraj = traj;
    this.contextModel = model;
    this.contextPhases = model?.phases;
    const impulse = new Set();
    for (let i = 0; i < n; i++) {
      if ((uLen[i] === 0 && (model?.nu ?? 1) > 0 && (traj?.nu ?? 0) > 0) || Math.abs(t[i + 1] - t[i]) < 1e-12) impulse.add(i);
    }
    const noControl = new Set(impulse);
    if (model && model.nu === 0) for (let i = 0; i < n; i++) noControl.add(i);
    const boundaries = [];
    let idx = 0;
    (model?.phases ?? []).forEach((ph, p) => {
      if (p > 0) {
        if (impulse.has(idx)) idx++;
        boundaries.push(idx);
      }
      idx += ph.knots ?? 0;
    });
    const key = `${[...noControl].join(',')}|${boundaries.join(',')}`;
    this.impulse = impulse;
    this.noControl = noControl;
    this.boundaries = boundaries.filter((b) => b > 0 && b < n + 1);
    this.root.dataset.controlless = String(noControl.size);
    this.root.dataset.impulses = String(impulse.size);
    this.root.dataset.phaseBoundaries = String(this.boundaries.length);
    if (key !== this.contextKey) {
      this.contextKey = key;
      this.draw();
    }
  }

  setAbsolute(on) {
    this.absolute = !!on;
    this.root.dataset.scale = this.absolute ? 'absolute' : 'row';
    this.draw();
  }

  // The heatmap's cells, labels and marks are drawn once per backward pass, context, scale and
  // size into an offscreen canvas; the highlighted (playback) and selected knots over a copy of it.
  draw() {
    const { ctx, w, h } = fitCanvas(this.canvas);
    const ratio = window.devicePixelRatio || 1;
    const key = `${this.contextKey}|${this.absolute}|${w}x${h}@${ratio}`;
    if (!this.base || this.baseData !== this.data || this.baseKey !== key) {
      this.base ??= document.createElement('canvas');
      this.base.width = w * ratio;
      this.base.height = h * ratio;
      const bctx = this.base.getContext('2d');
      bctx.setTransform(ratio, 0, 0, ratio, 0, 0);
      this._drawBase(bctx, w, h);
      this.baseData = this.data;
      this.baseKey = key;
      this.root.dataset.draws = String((Number(this.root.dataset.draws) || 0) + 1);
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.drawImage(this.base, 0, 0);
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    if (!this.layout) return;
    const { left, cellW, n, bottom } = this.layout;
    const mark = (k, colour, width) => {
      if (k == null || k >= n) return;
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.strokeRect(left + k * cellW, 0.5, Math.max(cellW, 2), h - bottom - 1);
    };
    mark(this.highlightKnot, 'rgba(255,255,255,0.9)', 1);
    mark(this.selectedKnot, '#f97316', 2);
  }

  _drawBase(ctx, w, h) {
    ctx.clearRect(0, 0, w, h);
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    if (!this.data) {
      ctx.fillStyle = '#6b7280';
      ctx.fillText('no backward pass yet', 8, h / 2);
      this.layout = null;
      return;
    }
    const knots = this.data.knots;
    const rows = ROWS.filter((r) => knots.some((k) => k[r.key] !== undefined));
    const n = knots.length;
    const noControl = this.noControl ?? new Set();
    const left = 62;
    const right = 112; // the row's min … max, and the colour bar below
    const bottom = 26; // knot numbers, phase / impulse marks, the colour bar
    const rowH = (h - bottom - 2) / rows.length;
    const cellW = (w - left - right - 4) / n;
    this.layout = { left, cellW, n, bottom };
    // Round-off: |v| below 1e-12 × the row's largest |v|, or below 1e-14 absolute: grey, not data.
    const stats = rows.map((row) => {
      const vals = knots.map((k, i) => (CONTROL_ROWS.has(row.key) && noControl.has(i) ? undefined : k[row.key]));
      let amax = 0;
      for (const v of vals) if (Number.isFinite(v)) amax = Math.max(amax, Math.abs(v));
      const small = (v) => Number.isFinite(v) && (Math.abs(v) < 1e-14 || Math.abs(v) < 1e-12 * amax);
      const logs = vals.map((v) => (Number.isFinite(v) && !small(v) && Math.abs(v) > 0 ? Math.log10(Math.abs(v)) : null));
      const present = logs.filter((v) => v != null);
      return { vals, small, logs, lo: present.length ? Math.min(...present) : null, hi: present.length ? Math.max(...present) : null };
    });
    const all = stats.filter((s) => s.lo != null);
    const glo = all.length ? Math.min(...all.map((s) => s.lo)) : 0;
    const ghi = all.length ? Math.max(...all.map((s) => s.hi)) : 0;
    let roundoff = 0;
    const hatch = hatchPattern(ctx);
    rows.forEach((row, r) => {
      const { vals, small, logs } = stats[r];
      const lo = this.absolute ? glo : stats[r].lo;
      const hi = this.absolute ? ghi : stats[r].hi;
      const y = 1 + r * rowH;
      ctx.fillStyle = '#111827';
      ctx.fillText(row.label, 4, y + rowH / 2);
      // Narrower than a pixel (a long horizon): one column per pixel, showing its most telling
      // knot (Quu not positive definite, then no control, then the largest value, then round-off).
      const perPixel = cellW < 1.5;
      let col = -1;
      let colFill = null;
      let colRank = -1;
      const emit = () => {
        if (col < 0) return;
        ctx.fillStyle = colFill;
        ctx.fillRect(left + col, y, 1, rowH - 1);
      };
      for (let i = 0; i < n; i++) {
        const v = vals[i];
        let fill = '#e5e7eb';
        let rank = 0;
        if (CONTROL_ROWS.has(row.key) && noControl.has(i)) {
          fill = hatch;
          rank = 4;
        } else if (row.key === 'QuuMinEig' && Number.isFinite(v) && v <= 0) {
          fill = '#dc2626';
          rank = 5;
        } else if (small(v) || v === 0) {
          fill = '#9ca3af';
          rank = 1;
          roundoff++;
        } else if (logs[i] != null) {
          const x = hi > lo ? (logs[i] - lo) / (hi - lo) : 0.5;
          fill = ramp(x);
          rank = 2 + Math.min(Math.max(x, 0), 1);
        }
        if (!perPixel) {
          ctx.fillStyle = fill;
          ctx.fillRect(left + i * cellW, y, Math.max(cellW - (cellW > 4 ? 0.5 : 0), 0.5), rowH - 1);
          continue;
        }
        const c = Math.floor(i * cellW);
        if (c !== col) {
          emit();
          col = c;
          colRank = -1;
        }
        if (rank > colRank) {
          colRank = rank;
          colFill = fill;
        }
      }
      emit();
      // the row's range (of the values above round-off)
      ctx.fillStyle = '#374151';
      ctx.font = '10px system-ui, sans-serif';
      const range = stats[r].lo == null ? 'all ≈ 0' : `${sciShort(10 ** stats[r].lo)} … ${sciShort(10 ** stats[r].hi)}`;
      ctx.fillText(range, w - right + 4, y + rowH / 2);
      ctx.font = '11px system-ui, sans-serif';
    });
    this.root.dataset.roundoff = String(roundoff);
    this.root.dataset.colorbar = this.absolute ? `${sciShort(10 ** glo)}…${sciShort(10 ** ghi)}` : 'per row';
    // the colour bar: log10 |value|, low → high (per row, or one scale for all rows)
    const barX = w - right + 4;
    const barW = right - 8;
    const barY = h - bottom + 3;
    for (let i = 0; i < barW; i++) {
      ctx.fillStyle = ramp(i / (barW - 1));
      ctx.fillRect(barX + i, barY, 1.5, 8);
    }
    ctx.fillStyle = '#4b5563';
    ctx.font = '9px system-ui, sans-serif';
    ctx.textBaseline = 'top';
    if (this.absolute) {
      ctx.fillText(sciShort(10 ** glo), barX, barY + 10);
      const hiText = sciShort(10 ** ghi);
      ctx.fillText(hiText, barX + barW - ctx.measureText(hiText).width, barY + 10);
    } else {
      ctx.fillText('row min', barX, barY + 10);
      ctx.fillText('max', barX + barW - ctx.measureText('max').width, barY + 10);
    }
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#4b5563';
    const step = Math.max(1, Math.ceil(n / Math.max(1, (w - left - right) / 36)));
    for (let i = 0; i < n; i += step) ctx.fillText(String(knots[i].k ?? i), left + i * cellW, h - bottom + 7);
    // phase boundaries (dashed, "phase p") and impulse knots (▲) on the knot axis
    const axisY = h - bottom + 19;
    ctx.font = '9px system-ui, sans-serif';
    let lastLabel = -Infinity;
    (this.boundaries ?? []).forEach((b, p) => {
      const x = left + b * cellW;
      ctx.strokeStyle = '#111827';
      ctx.lineWidth = 1;
      ctx.setLineDash([3, 2]);
      ctx.beginPath();
      ctx.moveTo(x, 0);
      ctx.lineTo(x, h - bottom + 12);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = '#111827';
      // phases numbered from 1: boundary p starts phase p + 2; labels too close together are skipped
      if (x - lastLabel > 44) {
        ctx.fillText(`phase ${p + 2}`, x + 2, axisY);
        lastLabel = x;
      }
    });
    for (const i of this.impulse ?? []) {
      if (i >= n) continue;
      const x = left + (i + 0.5) * cellW;
      ctx.fillStyle = '#9333ea';
      ctx.beginPath();
      ctx.moveTo(x, h - bottom + 11);
      ctx.lineTo(x - 4, h - bottom + 17);
      ctx.lineTo(x + 4, h - bottom + 17);
      ctx.fill();
    }
    ctx.font = '11px system-ui, sans-serif';
  }

  // Whether the server still keeps iteration n's matrices, by the latest list it sent: null when
  // no list is known yet (ask), else true or false. An iteration newer than the list is asked for.
  keeps(n) {
    if (!Array.isArray(this.kept)) return null;
    if (this.kept.includes(n)) return true;
    return this.kept.length ? n > Math.max(...this.kept) : false;
  }

  async selectKnot(k) {
    if (!this.data) return;
    this.selectedKnot = k;
    this.draw();
    this.onKnot?.(k);
    const n = this.data.iteration;
    const token = ++this.token;
    const key = `${n}:${k}`;
    // The server keeps the matrices of some iterations only (the latest ones and those the lesson
    // names): one it no longer keeps is not asked for (its 404 would only say so).
    if (!this.cache.has(key) && this.keeps(n) === false) {
      this.matrices.replaceChildren(
        el('p', {
          class: 'error expired',
          'data-iteration': String(n),
          text: `The server no longer keeps the matrices of iteration ${n}: it keeps those of iterations ${iterationRanges(this.kept)} only ` +
            '(the latest ones and those the lesson step names). Pick one of these to see its matrices; the summaries above are of every iteration.',
        }),
      );
      this.matrices.dataset.knot = String(k);
      this.matrices.dataset.iteration = String(n);
      this.matrices.dataset.expired = 'true';
      return;
    }
    this.matrices.dataset.expired = 'false';
    if (this.running && !this.cache.has(key)) {
      this.deferred = true;
      this.matrices.replaceChildren(el('p', { class: 'hint', text: `iteration ${n}, knot ${k}: the matrices load when the run pauses or ends` }));
      return;
    }
    this.deferred = false;
    this.matrices.replaceChildren(el('p', { class: 'hint', text: `loading iteration ${n}, knot ${k} …` }));
    // One knot at a time (?knot=k): a whole iteration of a humanoid is megabytes.
    if (!this.cache.has(key)) {
      const p = this.fetchIteration(n, k);
      p.then((r) => this.setKept(r?.kept), () => {});
      p.catch(() => this.cache.delete(key));
      this.cache.set(key, p);
    }
    let result;
    try {
      result = await this.cache.get(key);
    } catch (err) {
      if (token === this.token) this.matrices.replaceChildren(el('p', { class: 'error', text: err.message }));
      return;
    }
    if (token !== this.token) return;
    const knot = result.knots?.find((x) => x.k === k) ?? result.knots?.[k];
    if (!knot) {
      this.matrices.replaceChildren(el('p', { class: 'error', text: `knot ${k} is not in iteration ${n}` }));
      return;
    }
    const nx = (knot.Qx ?? knot.Vx ?? []).length;
    const nu = (knot.Qu ?? []).length;
    const state = this.names.state?.length === nx ? this.names.state : Array.from({ length: nx }, (_, i) => `x${i}`);
    const control = this.names.control?.length === nu ? this.names.control : Array.from({ length: nu }, (_, i) => `u${i}`);
    const width = Math.max(180, this.matrices.clientWidth - 16);
    const xx = { rows: state, cols: state, width };
    const ux = { rows: control, cols: state, width };
    const uu = { rows: control, cols: control, width };
    const boxes = [
      matrixView('Qx', knot.Qx, { rows: state, width }),
      matrixView('Qu', knot.Qu, { rows: control, width }),
      matrixView('Qxx', knot.Qxx, xx),
      matrixView('Qux', knot.Qux, ux),
      matrixView('Quu', knot.Quu, { ...uu, note: knot.QuuEigenvalues?.length && knot.QuuEigenvalues.length <= 8 ? `eig ${knot.QuuEigenvalues.map((v) => num(v)).join(', ')}` : knot.QuuEigenvalues?.length ? `λmin ${num(Math.min(...knot.QuuEigenvalues))}` : '' }),
      matrixView('k', knot.kff, { rows: control, width, note: 'k = −Quu⁻¹Qu' }),
      matrixView('K', knot.K, { ...ux, note: 'K = −Quu⁻¹Qux' }),
      matrixView('Vx', knot.Vx, { rows: state, width }),
      matrixView('Vxx', knot.Vxx, xx),
    ];
    const head = el('p', { class: 'matrices-head', text: `iteration ${n} · knot ${k} · reg ${num(result.reg)} · rows and columns: ${nx} state (tangent) and ${nu} control names${nx > 8 || nu > 8 ? ' · large blocks as heatmaps (log |value|, blue +, red −; hover a cell)' : ''}` });
    if (k === this.data.knots.length - 1 && result.terminal) {
      boxes.push(matrixView('Vx (T)', result.terminal.Vx, { rows: state, width, note: 'terminal' }), matrixView('Vxx (T)', result.terminal.Vxx, { ...xx, note: 'terminal' }));
    }
    this.matrices.replaceChildren(head, el('div', { class: 'matrix-grid' }, ...boxes));
    this.matrices.dataset.knot = String(k);
    this.matrices.dataset.iteration = String(n);
  }
}

export class ForwardInspector {
  constructor(root) {
    this.root = root;
    this.canvas = root.querySelector('#fw-chart');
    this.table = root.querySelector('#fw-table');
    this.summary = root.querySelector('#fw-summary');
    this.backward = null;
    this.trials = [];
    new ResizeObserver(() => this.draw()).observe(this.canvas);
    this.show(null, []);
  }

  // backward: the iteration's backward half (d1, d2), trials: its `trial` events so far
  // note: why there is no line search (e.g. the backward pass found convergence)
  show(backward, trials, iteration, note = '') {
    this.backward = backward ?? null;
    this.trials = [...(trials ?? [])].sort((a, b) => a.index - b.index);
    const n = iteration ?? backward?.iteration;
    this.root.dataset.trials = String(this.trials.length);
    this.root.dataset.iteration = n == null ? '' : String(n);
    const accepted = this.trials.find((t) => t.accepted);
    let verdict = '';
    if (accepted) verdict = ` · accepted α = ${fmt(accepted.alpha)}`;
    else if (note) verdict = ` · ${note}`;
    else if (this.trials.length) verdict = ' · none accepted yet';
    else verdict = ' · line search pending';
    this.summary.textContent = n == null ? '' : `iteration ${n}${this.trials.length ? ` · ${this.trials.length} trial(s)` : ''}${verdict}`;
    if (!this.trials.length) {
      this.table.replaceChildren(
        el('p', {
          class: 'hint',
          text:
            n == null
              ? 'No line search yet.'
              : note
                ? `${note[0].toUpperCase()}${note.slice(1)}.`
                : 'No trial yet: press Forward (F) to run the line search.',
        }),
      );
    } else {
      const head = el(
        'tr',
        {},
        ...['#', 'α', 'cost', 'expected', 'actual', 'ratio', ''].map((t) => el('th', { text: t })),
      );
      const rows = this.trials.map((t) =>
        el(
          'tr',
          { class: t.accepted ? 'accepted' : 'rejected' },
          el('td', { text: String(t.index) }),
          el('td', { text: fmt(t.alpha) }),
          el('td', { text: num(t.cost) }),
          el('td', { text: num(t.expected) }),
          el('td', { text: num(t.actual) }),
          el('td', { text: Number.isFinite(t.actual) && Number.isFinite(t.expected) && t.expected !== 0 ? fmt(t.actual / t.expected) : '–', title: 'actual / expected reduction' }),
          el('td', { text: t.accepted ? '✓' : '✗', title: t.accepted ? 'accepted' : 'rejected', class: 'verdict' }),
        ),
      );
      this.table.replaceChildren(el('table', { class: 'trials' }, el('thead', {}, head), el('tbody', {}, ...rows)));
    }
    this.draw();
  }

  draw() {
    const { ctx, w, h } = fitCanvas(this.canvas);
    ctx.clearRect(0, 0, w, h);
    ctx.font = '10px system-ui, sans-serif';
    const d1 = this.backward?.d1;
    const d2 = this.backward?.d2;
    const hasModel = Number.isFinite(d1) && Number.isFinite(d2);
    if (!hasModel && !this.trials.length) return;
    // expected reduction of the quadratic model: −(α d1 + ½ α² d2)
    const model = (a) => -(a * d1 + 0.5 * a * a * d2);
    // α halves from trial to trial: a log2 axis spaces the trials evenly.
    const alphas = this.trials.map((t) => t.alpha).filter((a) => a > 0);
    const lmin = Math.min(-3, Math.floor(Math.log2(Math.min(1, ...alphas))));
    // The y range follows the model and the expected reductions; an actual far outside (a blown-up
    // rollout) is drawn at the edge rather than squashing the rest.
    const values = this.trials.map((t) => t.expected).filter(Number.isFinite);
    if (hasModel) for (let i = 0; i <= 20; i++) values.push(model(2 ** (lmin * (1 - i / 20))));
    let lo = Math.min(0, ...values);
    let hi = Math.max(0, ...values);
    if (hi - lo < 1e-300) hi = lo + 1;
    const span = hi - lo;
    const actuals = this.trials.map((t) => t.actual).filter(Number.isFinite);
    lo = Math.max(Math.min(lo, ...actuals), lo - span);
    hi = Math.min(Math.max(hi, ...actuals), hi + span);
    const L = 40, R = 6, T = 6, B = 16;
    const X = (a) => L + ((Math.log2(Math.max(a, 2 ** lmin)) - lmin) / -lmin) * (w - L - R);
    const Y = (v) => T + (1 - (v - lo) / (hi - lo)) * (h - T - B);
    ctx.strokeStyle = '#9ca3af';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(L, Y(0));
    ctx.lineTo(w - R, Y(0));
    ctx.moveTo(L, T);
    ctx.lineTo(L, h - B);
    ctx.stroke();
    ctx.fillStyle = '#4b5563';
    ctx.textBaseline = 'middle';
    ctx.fillText(fmt(hi), 2, Y(hi));
    ctx.fillText(fmt(lo), 2, Y(lo));
    ctx.textBaseline = 'alphabetic';
    ctx.fillText(`α = 2^${lmin}`, L, h - 3);
    ctx.fillText('1', w - R - 6, h - 3);
    ctx.textAlign = 'center';
    ctx.fillText('log₂ α', (L + w - R) / 2, h - 3);
    ctx.textAlign = 'left';
    if (hasModel) {
      ctx.strokeStyle = '#2563eb';
      ctx.beginPath();
      for (let i = 0; i <= 50; i++) {
        const a = 2 ** (lmin * (1 - i / 50));
        if (i === 0) ctx.moveTo(X(a), Y(model(a)));
        else ctx.lineTo(X(a), Y(model(a)));
      }
      ctx.stroke();
    }
    for (const t of this.trials) {
      const a = Math.min(Math.max(t.alpha, 2 ** lmin), 1);
      if (Number.isFinite(t.expected)) {
        ctx.strokeStyle = '#2563eb';
        ctx.beginPath();
        ctx.arc(X(a), Y(t.expected), 3.5, 0, 2 * Math.PI);
        ctx.stroke();
      }
      if (Number.isFinite(t.actual)) {
        ctx.fillStyle = t.accepted ? '#16a34a' : '#dc2626';
        ctx.beginPath();
        ctx.arc(X(a), Y(Math.min(Math.max(t.actual, lo), hi)), 3.5, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  }
}

// ---- the KKT system of one knot -------------------------------------------------------------
// GET /api/sessions/{id}/kkt?knot=K at the session's current iterate: K = [M Jᵀ; J 0] drawn with
// its blocks, the unknown and the right-hand side beside it, so that the picture reads
// K · [v̇; −λ] = [τ − h; −γ] (an impulse knot: K · [v⁺; −Λ] = [M v⁻; −e J v⁻]; a free knot has no
// contact rows, K = M); below, the rank of J, the Delassus matrix S = J M⁻¹ Jᵀ and its
// eigenvalues, the damping, the residual of the solve and the contact forces by name.
const KKT_KINDS = {
  contact: { x: ['v̇', '−λ'], b: ['τ − h', '−γ'], force: 'λ', unit: 'N, N·m', what: 'contact knot' },
  impulse: { x: ['v⁺', '−Λ'], b: ['M v⁻', '−e J v⁻'], force: 'Λ', unit: 'N·s', what: 'impulse knot (a touch-down)' },
  free: { x: ['v̇'], b: ['τ − h'], force: 'λ', unit: '', what: 'free knot' },
  // the single formulation (lesson 08): λ is a decision variable of the solver, v̇ follows from it
  // (M v̇ = τ − h + Jᵀλ); nothing holds J v̇ = −γ, and `residual` is how far the knot is from it
  forces: {
    x: ['v̇', '−λ'], b: ['τ − h', '−γ'], force: 'λ', unit: 'N, N·m', decided: true,
    what: 'forces as decision variables — residual shows the KKT violation',
  },
};
// While a run streams in, the system is asked for at most this often (the latest iterate wins).
const KKT_RUNNING_INTERVAL_MS = 500;

const vectorText = (parts) => (parts.length > 1 ? `[${parts.join('; ')}]` : parts[0]);

export class KktInspector {
  // fetchKkt(k): a Promise of the answer for knot k; onKnot(k): the learner picked knot k here
  constructor(root, { fetchKkt, onKnot }) {
    this.root = root;
    this.body = root.querySelector('#kkt-body');
    this.summary = root.querySelector('#kkt-summary');
    this.input = root.querySelector('#kkt-knot');
    this.fetchKkt = fetchKkt;
    this.onKnot = onKnot;
    this.visible = false;
    this.session = null;
    this.ready = false; // the session has an iterate (its `initial` event arrived)
    this.version = 0; // bumped with every new iterate
    this.knot = null;
    this.knots = 0; // running knots: 0 … knots − 1
    this.running = false;
    this.inFlight = false;
    this.wanted = null; // the key of the last request (session, knot, iterate)
    this.lastStart = -Infinity;
    this.timer = null;
    this.data = null;
    this.fetches = 0;
    this.unsupported = false;
    this.renderedWidth = 0;
    this.input.addEventListener('change', () => {
      const k = Math.round(Number(this.input.value));
      if (Number.isFinite(k)) this.pick(k);
      else this.input.value = this.knot == null ? '' : String(this.knot);
    });
    root.querySelector('#kkt-prev').addEventListener('click', () => this.pick((this.knot ?? 0) - 1));
    root.querySelector('#kkt-next').addEventListener('click', () => this.pick((this.knot ?? -1) + 1));
    new ResizeObserver(() => {
      const w = this.body.clientWidth;
      if (this.data && this.visible && Math.abs(w - this.renderedWidth) > 24) {
        cancelAnimationFrame(this.resizeFrame);
        this.resizeFrame = requestAnimationFrame(() => this._render());
      }
    }).observe(this.body);
    this.reset();
  }

  // A new session (or none): nothing asked yet, nothing shown.
  setSession(id) {
    this.session = id ?? null;
    // the horizon is the new session's, told by its model event: a knot picked before that (a
    // lesson step's view) is not clamped to the previous session's horizon
    this.knots = 0;
    this.input.removeAttribute('max');
    this.ready = false;
    this.unsupported = false;
    this.data = null;
    this.wanted = null;
    clearTimeout(this.timer);
    this.timer = null;
    this._hint(id ? 'waiting for the first iterate…' : 'no session');
    this._state('idle');
  }

  reset() {
    this.setSession(null);
  }

  // The number of running knots (the model's or the `initial` event's T).
  setKnots(T) {
    this.knots = Number.isFinite(T) && T > 0 ? T : 0;
    this.input.max = String(Math.max(this.knots - 1, 0));
    if (this.knot != null && this.knots && this.knot > this.knots - 1) this.setKnot(this.knots - 1);
  }

  // The session's iterate changed (initial guess, an iteration): the shown system is stale.
  invalidate() {
    this.ready = !!this.session;
    this.version++;
    this.pump();
  }

  setRunning(on) {
    const was = this.running;
    this.running = !!on;
    if (was && !this.running) this.pump(); // paused, converged, stopped: the final iterate now
  }

  setVisible(on) {
    this.visible = !!on;
    this.root.dataset.visible = String(this.visible);
    if (this.visible) {
      if (this.data && Math.abs(this.body.clientWidth - this.renderedWidth) > 24) this._render();
      this.pump();
    }
  }

  // The knot shown (from the backward heatmap, a lesson step): no echo to onKnot.
  setKnot(k) {
    const max = this.knots ? this.knots - 1 : Infinity;
    const knot = Math.min(Math.max(Math.round(k), 0), max);
    if (!Number.isFinite(knot)) return;
    this.input.value = String(knot);
    if (knot === this.knot) return;
    this.knot = knot;
    this.root.dataset.knot = String(knot);
    this.pump();
  }

  // The learner picked knot k in this panel: shown here, and told (the heatmap and playback follow).
  pick(k) {
    if (this.root.dataset.state === 'error') this.wanted = null; // asked again
    this.setKnot(k);
    this.pump();
    if (this.knot != null) this.onKnot?.(this.knot);
  }

  _key() {
    return `${this.session}|${this.knot}|${this.version}`;
  }

  // Ask for the system when it is shown, its knot or iterate changed, and no request is under way;
  // during a run at most every KKT_RUNNING_INTERVAL_MS (the last change is always fetched).
  pump() {
    if (!this.visible || !this.session || !this.ready || this.knot == null || this.unsupported) return;
    if (this.inFlight || this.timer) return;
    const key = this._key();
    if (key === this.wanted) return;
    // a new knot is asked for at once; a new iterate of the same knot waits its turn
    const wait = this.running && this.knot === this.lastKnot ? this.lastStart + KKT_RUNNING_INTERVAL_MS - performance.now() : 0;
    if (wait > 0) {
      this.timer = setTimeout(() => {
        this.timer = null;
        this.pump();
      }, wait);
      return;
    }
    this._fetch(key);
  }

  async _fetch(key) {
    const session = this.session;
    const knot = this.knot;
    this.wanted = key;
    this.lastKnot = knot;
    this.inFlight = true;
    this.lastStart = performance.now();
    this.fetches++;
    this.root.dataset.fetches = String(this.fetches);
    if (!this.data) this._hint(`loading knot ${knot} …`);
    this._state(this.data ? 'updating' : 'loading');
    let answer = null;
    let error = null;
    try {
      answer = await this.fetchKkt(knot);
    } catch (err) {
      error = err;
    }
    this.inFlight = false;
    if (session !== this.session) return this.pump();
    if (knot === this.knot) {
      if (error) this._error(error, knot);
      else {
        this.data = answer;
        this._render();
      }
    }
    this.pump();
  }

  _state(s) {
    this.root.dataset.state = s;
  }

  _hint(text) {
    this.summary.textContent = '';
    this.body.replaceChildren(el('p', { class: 'hint', text }));
    for (const k of ['shownKnot', 'errorKnot', 'kind', 'nv', 'nc', 'rank', 'singular']) delete this.root.dataset[k];
  }

  _error(err, knot) {
    // a server older than the KKT endpoint answers its generic 404 "not found: /api/…"
    if (err.status === 404 && /^not found/i.test(err.message)) {
      this.unsupported = true;
      this.data = null;
      this.summary.textContent = '';
      this.body.replaceChildren(el('p', { class: 'error', 'data-testid': 'kkt-error', text: 'This server has no KKT endpoint (GET /api/sessions/{id}/kkt).' }));
    } else {
      this.data = null;
      this.summary.textContent = `knot ${knot}`;
      this.body.replaceChildren(el('p', { class: 'error', 'data-testid': 'kkt-error', text: `knot ${knot}: ${err.message}` }));
    }
    for (const k of ['shownKnot', 'kind', 'nv', 'nc', 'rank', 'singular']) delete this.root.dataset[k];
    this.root.dataset.errorKnot = String(knot);
    this._state('error');
  }

  _render() {
    const d = this.data;
    if (!d) return;
    const kind = KKT_KINDS[d.kind] ? d.kind : 'contact';
    const text = KKT_KINDS[kind];
    const nv = d.nv ?? d.velocityNames?.length ?? 0;
    const nc = d.nc ?? d.rowNames?.length ?? 0;
    const free = nc === 0;
    const vNames = d.velocityNames?.length === nv ? d.velocityNames : Array.from({ length: nv }, (_, i) => `v${i}`);
    const cNames = d.rowNames?.length === nc ? d.rowNames : Array.from({ length: nc }, (_, i) => `c${i}`);
    const names = [...vNames, ...cNames];
    const xParts = free ? text.x.slice(0, 1) : text.x;
    const bParts = free ? text.b.slice(0, 1) : text.b;
    const xNames = d.unknownNames?.length === nv + nc ? d.unknownNames : names.map((n, i) => `${i < nv ? xParts[0] : xParts[1]}:${n}`);
    const bNames = d.rhsNames?.length === nv + nc ? d.rhsNames : names.map((n, i) => `${i < nv ? bParts[0] : bParts[1]}:${n}`);
    const rank = Number.isFinite(d.rank) ? d.rank : null;
    const singular = !free && rank != null && rank < nc;
    const ds = this.root.dataset;
    ds.shownKnot = String(d.knot ?? this.knot);
    delete ds.errorKnot;
    ds.kind = d.kind ?? '';
    ds.nv = String(nv);
    ds.nc = String(nc);
    ds.rank = rank == null ? '' : String(rank);
    ds.singular = String(singular);
    // forces decided by the solver: K·x and b differ by the KKT violation (no solve made them equal)
    const relation = text.decided ? 'vs' : '=';
    const equation = free ? 'free dynamics at this knot: no contact rows, K = M' : `K · ${vectorText(xParts)} ${relation} ${vectorText(bParts)}`;
    this.summary.replaceChildren(
      el('span', { class: 'kkt-equation', 'data-testid': 'kkt-equation', text: equation }),
      text.decided
        ? ` · ${text.what} · nv ${nv} · nc ${nc} · rank ${rank ?? '?'}/${nc} · KKT violation ${num(d.residual)} · at the current iterate`
        : ` · ${d.kind ?? '?'} · nv ${nv} · nc ${nc}${free ? '' : ` · rank ${rank ?? '?'}/${nc}`} · residual ${num(d.residual)}${d.ok === false ? ' · the solve failed' : ''} · at the current iterate`,
    );
    this.summary.title = this.summary.textContent;

    const width = Math.max(240, this.body.clientWidth - 16);
    this.renderedWidth = this.body.clientWidth;
    const system = this._system(d, { nv, nc, free, names, xNames, bNames, width, xTitle: vectorText(xParts), bTitle: vectorText(bParts), xParts, bParts, relation });
    const details = this._details(d, { kind, text, nv, nc, free, rank, singular, cNames, width });
    this.body.replaceChildren(system, details);
    this._state('ready');
  }

  // K · x = b as three heatmaps side by side, their rows aligned, the blocks named.
  _system(d, { nv, nc, free, names, xNames, bNames, xTitle, bTitle, xParts, bParts, width, relation = '=' }) {
    const n = nv + nc;
    const K = Array.isArray(d.K) && d.K.length === n ? d.K : [];
    const x = Array.isArray(d.unknown) && d.unknown.length === n ? d.unknown : [];
    const b = Array.isArray(d.rhs) && d.rhs.length === n ? d.rhs : [];
    const wrap = el('div', { class: 'kkt-system', 'data-testid': 'kkt-system', 'data-n': String(n) });
    if (free) wrap.append(el('p', { class: 'kkt-free', 'data-testid': 'kkt-free', text: 'free dynamics at this knot: no contact rows, K = M' }));
    if (!K.length) {
      wrap.append(el('p', { class: 'error', text: `the answer has no ${n}×${n} K` }));
      return wrap;
    }
    const blocks = free ? { rows: [], cols: [] } : { rows: [nv], cols: [nv] };
    const blockOf = (r, c) => (free ? 'M' : r < nv ? (c < nv ? 'M block' : 'Jᵀ block') : c < nv ? 'J block' : '0 block');
    // the vectors' names and values, drawn right of their column (≈ 150 px each)
    const vectorRoom = 2 * 190 + 40;
    const kHeat = matrixHeatmap('K', K, names, names, Math.max(200, width - vectorRoom), { labels: true, blocks, where: blockOf, maxCell: n <= 12 ? 20 : 16 });
    const { cell, top, cellH } = kHeat.layout;
    // rowNames: the server's (v̇:…, −λ:…) in the tooltip; beside the column the coordinate names
    const column = (title, v, rowNames, parts, testid) => {
      const heat = matrixHeatmap(testid, v.map((y) => [y]), rowNames, [title], 200, {
        cell,
        top,
        left: 52,
        bar: false,
        column: true,
        blocks,
        right: v.map((y, i) => `${names[i]} = ${num(y)}`),
      });
      const labels = parts.map((p, i) => {
        const [r0, r1] = i === 0 ? [0, nv] : [nv, n];
        return blockLabel(p, `kkt-block-${testid}-${i === 0 ? 'top' : 'bottom'}`, heat.layout, r0, r1, 0, 1, true);
      });
      return figure(title, `${v.length}`, heat, labels, testid);
    };
    const figure = (title, dims, heat, labels, testid) =>
      el(
        'figure',
        { class: `kkt-part kkt-${testid}`, 'data-testid': `kkt-${testid}`, 'data-rows': String(heat.layout.R), 'data-cols': String(heat.layout.C) },
        el('figcaption', {}, el('b', { text: title }), ` ${dims}`),
        el('div', { class: 'matrix-heat-wrap kkt-heat-wrap' }, heat.canvas, heat.tip, ...labels),
      );
    const kLabels = free
      ? [blockLabel('M', 'kkt-block-M', kHeat.layout, 0, nv, 0, nv)]
      : [
          blockLabel('M', 'kkt-block-M', kHeat.layout, 0, nv, 0, nv),
          blockLabel('Jᵀ', 'kkt-block-JT', kHeat.layout, 0, nv, nv, n),
          blockLabel('J', 'kkt-block-J', kHeat.layout, nv, n, 0, nv),
          blockLabel('0', 'kkt-block-0', kHeat.layout, nv, n, nv, n),
        ];
    const kFig = figure(free ? 'K = M' : 'K = [M Jᵀ; J 0]', `${n}×${n}`, kHeat, kLabels, 'matrix');
    // the operators level with the middle of the grid (below the one-line captions)
    const opTop = `${16 + top + (n * cellH) / 2 - 11}px`;
    const op = (t, testid) => {
      const s = el('span', { class: 'kkt-op', 'data-testid': testid, text: t });
      s.style.marginTop = opTop;
      return s;
    };
    const row = el('div', { class: 'kkt-row' }, kFig, op('·', 'kkt-times'), x.length ? column(xTitle, x, xNames, xParts, 'unknown') : el('p', { class: 'hint', text: 'no unknown' }), op(relation, 'kkt-equals'), b.length ? column(bTitle, b, bNames, bParts, 'rhs') : el('p', { class: 'hint', text: 'no right-hand side' }));
    wrap.append(row);
    if (!kHeat.layout.labels) wrap.append(el('p', { class: 'hint', text: 'cells too small for the names: hover a cell for its row and column' }));
    return wrap;
  }

  // kind, rank, Delassus eigenvalues and matrix, damping, residual, the forces by contact.
  _details(d, { kind, text, nv, nc, free, rank, singular, cNames, width }) {
    const box = el('div', { class: 'kkt-details', 'data-testid': 'kkt-details' });
    const facts = el('dl', { class: 'kkt-facts' });
    const fact = (label, value, testid, attrs = {}) => facts.append(el('dt', { text: label }), el('dd', { 'data-testid': testid, ...attrs, text: value }));
    fact('kind', free ? 'free dynamics at this knot: no contact rows, K = M' : `${text.what}: K · ${vectorText(text.x)} ${text.decided ? 'vs' : '='} ${vectorText(text.b)}`, 'kkt-kind', { 'data-kind': d.kind ?? '' });
    if (!free) {
      const rankText =
        rank == null
          ? `rank of J not sent (${nc} rows)`
          : singular
            ? `rank ${rank} of ${nc} rows: the Delassus matrix is singular`
            : `rank ${rank} of ${nc} rows: J has full row rank, the Delassus matrix is invertible`;
      fact('rank of J', rankText, 'kkt-rank', { class: singular ? 'error' : '', 'data-rank': rank == null ? '' : String(rank), 'data-nc': String(nc), 'data-singular': String(singular) });
      const eig = Array.isArray(d.delassusEigenvalues) ? d.delassusEigenvalues : [];
      const emax = Math.max(0, ...eig.filter(Number.isFinite).map(Math.abs));
      const eigText = eig.length
        ? eig.map((v) => num(v)).join(', ') + (emax > 0 && Number.isFinite(eig[0]) ? ` (λmax/λmin ${eig[0] > 1e-12 * emax ? fmt(eig[eig.length - 1] / eig[0]) : '∞'})` : '')
        : '–';
      fact('Delassus eigenvalues', eigText, 'kkt-eigenvalues', { title: 'eigenvalues of S = J M⁻¹ Jᵀ, ascending', 'data-count': String(eig.length) });
      fact('damping', fmt(d.damping), 'kkt-damping');
      if (kind === 'impulse') fact('restitution e', fmt(d.restitution), 'kkt-restitution');
    }
    if (text.decided) {
      // nothing was solved here: x is the solver's λ and the v̇ it gives, b the knot's own terms
      fact('solve', 'none: λ is decided by the solver (a control), v̇ = M⁻¹(τ − h + Jᵀλ) follows from it', 'kkt-ok', { 'data-ok': String(d.ok !== false), 'data-decided': 'true' });
      fact('residual', `‖K·x − b‖∞ = ${num(d.residual)}: the KKT violation, how far this knot is from the contact's KKT system (0 once λ holds the contact)`, 'kkt-residual', { 'data-value': String(d.residual ?? '') });
    } else {
      fact('solve', d.ok === false ? 'failed (rank-deficient beyond the damping)' : 'ok', 'kkt-ok', { class: d.ok === false ? 'error' : '', 'data-ok': String(d.ok !== false) });
      fact('residual', `‖K·x − b‖∞ = ${num(d.residual)}`, 'kkt-residual', { 'data-value': String(d.residual ?? '') });
    }
    box.append(facts);
    if (!free) {
      box.append(this._forces(d, { text, nc, cNames }));
      if (Array.isArray(d.delassus) && d.delassus.length) {
        const S = matrixView('S', d.delassus, { rows: cNames, cols: cNames, note: 'S = J M⁻¹ Jᵀ (Delassus)', width: Math.min(width, 520) });
        S.dataset.testid = 'kkt-delassus';
        box.append(S);
      }
    }
    return box;
  }

  _forces(d, { text, nc, cNames }) {
    const forces = Array.isArray(d.forces) ? d.forces : [];
    const contacts = Array.isArray(d.contacts) && d.contacts.length ? d.contacts : [{ name: '', type: '', row: 0, dim: nc }];
    const head = el('tr', {}, ...['contact', 'type', 'row', `${text.force} (${text.unit})`].map((t) => el('th', { text: t })));
    const body = el('tbody');
    for (const c of contacts) {
      for (let i = 0; i < (c.dim ?? 0); i++) {
        const r = (c.row ?? 0) + i;
        body.append(
          el(
            'tr',
            { 'data-row': cNames[r] ?? String(r), 'data-contact': c.name ?? '' },
            el('td', { text: i === 0 ? `${c.name ?? ''}${c.loop ? ' (loop: on A, reaction on B)' : ''}` : '' }),
            el('td', { text: i === 0 ? c.type ?? '' : '' }),
            el('td', { class: 'row-name', text: cNames[r] ?? String(r) }),
            el('td', { class: 'value', text: num(forces[r]), title: forces[r] == null ? 'not finite' : String(forces[r]) }),
          ),
        );
      }
    }
    return el(
      'figure',
      { class: 'kkt-forces-box' },
      el('figcaption', {}, el('b', { text: text.force }), ` contact ${text.force === 'Λ' ? 'impulses' : 'forces'}, each in its contact's frame${text.decided ? ' (decided by the solver, not by the KKT system)' : ''}`),
      el('table', { class: 'kkt-forces', 'data-testid': 'kkt-forces' }, el('thead', {}, head), body),
    );
  }

  snapshot() {
    const d = this.data;
    return {
      visible: this.visible,
      knot: this.knot,
      shownKnot: d?.knot ?? null,
      state: this.root.dataset.state ?? '',
      fetches: this.fetches,
      kind: d?.kind ?? null,
      nv: d?.nv ?? null,
      nc: d?.nc ?? null,
      rank: d?.rank ?? null,
      residual: d?.residual ?? null,
    };
  }
}

// A block's name over its middle (rows r0 … r1, columns c0 … c1 of a heatmap's layout), or
// (beside) left of the grid: a vector's parts.
function blockLabel(text, testid, layout, r0, r1, c0, c1, beside = false) {
  const label = el('span', { class: `kkt-block-label${beside ? ' beside' : ''}`, 'data-testid': testid, 'data-block': text, text });
  label.style.left = beside ? `${layout.left - 3}px` : `${layout.left + ((c0 + c1) / 2) * layout.cell}px`;
  label.style.top = `${layout.top + ((r0 + r1) / 2) * layout.cellH}px`;
  const small = Math.min((r1 - r0) * layout.cellH, beside ? Infinity : (c1 - c0) * layout.cell) < 18;
  if (small) label.classList.add('small');
  return label;
}
