// uPlot charts: the solver's numbers per iteration (cost, stop, α, regularisation, gaps, the
// physical consistency of a problem with held contact points, the outer rounds of the single
// formulation's augmented Lagrangian), the
// shown trajectory's states and controls over time, and the Box2D replay's deviation (ours − Box2D
// per coordinate), with a cursor line at the playback time. In compare mode the solver and
// trajectory charts carry session B's series beside A's: the same colours, B dashed.
import uPlot from 'uplot';
import { decimationIndices } from './traj.js';

const PALETTE = ['#2563eb', '#dc2626', '#16a34a', '#9333ea', '#ea580c', '#0891b2', '#a16207', '#db2777', '#4b5563', '#65a30d'];
const colour = (i) => PALETTE[i % PALETTE.length];

// Log axes cannot show 0 or negatives: such points become gaps.
const positive = (x) => (Number.isFinite(x) && x > 0 ? x : null);
const finite = (x) => (Number.isFinite(x) ? x : null);

// Compare mode: B's series are A's dashed (their legend markers too), named "… · A" / "… · B".
// A series with a `key` has its legend row marked data-testid="plot-series-KEY" (A's) or
// "compare-series-KEY" (B's).
const B_DASH = [6, 4];
const legendMarkers = { dash: (u, i) => (u.series[i]?.dash ? 'dashed' : 'solid') };
const keyed = (s, prefix) => (s.key ? { ...s, testid: `${prefix}-${s.key}`, class: `series-${prefix}-${s.key}` } : s);
const compareSeries = (base, on) => (on
  ? [...base.map((s) => ({ ...keyed(s, 'plot-series'), label: `${s.label} · A` })), ...base.map((s) => ({ ...keyed(s, 'compare-series'), label: `${s.label} · B`, dash: B_DASH, points: s.points?.show ? { ...s.points, fill: '#ffffff' } : s.points }))]
  : base.map((s) => keyed(s, 'plot-series')));

// One x for two sessions (uPlot wants a single sorted x): both sorted x arrays merged (a time both
// have is one row; a repeated time, e.g. an impulse knot's, stays two), each series null where its
// session has no point. xs: [xA, xB]; cols: [A's columns, B's columns].
function mergeColumns(xs, cols) {
  const [xa, xb] = xs;
  if (xa.length === xb.length && xa.every((v, i) => v === xb[i])) return [xa, ...cols[0], ...cols[1]];
  const x = [];
  const ra = [];
  const rb = [];
  let i = 0;
  let j = 0;
  while (i < xa.length || j < xb.length) {
    if (j >= xb.length || (i < xa.length && xa[i] < xb[j])) {
      x.push(xa[i]);
      ra.push(i++);
      rb.push(-1);
    } else if (i >= xa.length || xb[j] < xa[i]) {
      x.push(xb[j]);
      ra.push(-1);
      rb.push(j++);
    } else {
      x.push(xa[i]);
      ra.push(i++);
      rb.push(j++);
    }
  }
  const pick = (rows) => (col) => rows.map((r) => (r < 0 ? null : col[r]));
  return [x, ...cols[0].map(pick(ra)), ...cols[1].map(pick(rb))];
}

// A number for the eye: 4 significant digits, exponents outside [1e-3, 1e5); NaN as "NaN", ±∞ as
// "inf" / "-inf". `undefined` (not sent) is "–"; `null` is what the server sends for a
// non-finite value in some fields and for "nothing" in others: "–" unless the caller says
// (num() below: a solver scalar, where null can only be a NaN or an infinity).
function fmt(v, nullText = '–') {
  if (v === undefined) return '–';
  if (v === null) return nullText;
  if (typeof v !== 'number') return String(v);
  if (Number.isNaN(v)) return 'NaN';
  if (v === Infinity) return 'inf';
  if (v === -Infinity) return '-inf';
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(2);
  return Number(v.toPrecision(4)).toString();
}

// A solver scalar (cost, stop, d1, d2, gaps, reductions): JSON cannot carry NaN or ±∞, so the
// server's null there stands for a non-finite value.
const num = (v) => fmt(v, 'NaN');

// A length in metres as the learner reads it: in mm below 1 m (4 significant digits), else in m;
// null or undefined (no held contact point) "–".
function lengthText(v) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return fmt(v);
  return Math.abs(v) < 1 ? `${fmt(v * 1000)} mm` : `${fmt(v)} m`;
}

// The same in scientific notation (the iteration table), as Crocoddyl's verbose output prints it.
function sci(v, digits = 4, nullText = 'NaN') {
  if (typeof v !== 'number' || !Number.isFinite(v)) return fmt(v, nullText);
  return v.toExponential(digits);
}

// Log axes: a label at each power of ten only (the minor ticks between stay unlabelled), and on
// an axis spanning more decades than fit (labels ~13 px apart at least) at every k-th decade.
const logAxisValues = (u, splits) => {
  const decades = splits.filter((v) => v > 0 && Math.abs(Math.log10(v) - Math.round(Math.log10(v))) < 1e-9).map((v) => Math.round(Math.log10(v)));
  const height = (u.bbox?.height ?? 0) / (window.devicePixelRatio || 1) || 100;
  const span = decades.length > 1 ? Math.max(...decades) - Math.min(...decades) : 1;
  const every = Math.max(1, Math.ceil((13 * span) / Math.max(height, 1)));
  return splits.map((v) => {
    if (v == null || !(v > 0)) return '';
    const e = Math.log10(v);
    const r = Math.round(e);
    return Math.abs(e - r) < 1e-9 && r % every === 0 ? `1e${r}` : '';
  });
};

class Chart {
  constructor(parent, { title, series, scales, axes, id, height = 96, xValue = (u, v) => fmt(v) }) {
    this.box = document.createElement('div');
    this.box.className = 'plot';
    if (id) this.box.id = id;
    parent.append(this.box);
    this.title = title;
    this.opts = {
      title,
      width: 300,
      height,
      series: [{ label: 'x', value: xValue }, ...series],
      scales,
      axes,
      legend: { show: true, live: true },
      cursor: { drag: { x: true, y: false }, points: { size: 5 } },
      plugins: [],
    };
    this.data = [[], ...series.map(() => [])];
    this.u = null;
  }

  ensure() {
    const w = this.box.clientWidth;
    if (!w) return false;
    if (!this.u) {
      this.u = new uPlot({ ...this.opts, width: w }, this.data, this.box);
      if (this.xRange) this.u.setScale('x', { min: this.xRange[0], max: this.xRange[1] });
      // the legend rows of keyed series, for tests and styles (uPlot puts a series' `class` on its row)
      for (const s of this.opts.series) {
        if (!s.testid || !s.class) continue;
        const row = this.u.root.querySelector(`.u-legend tr.${s.class}`);
        if (row) {
          row.dataset.testid = s.testid;
          row.dataset.series = s.key;
        }
      }
    } else if (Math.abs(this.u.width - w) > 1) {
      this.u.setSize({ width: w, height: this.opts.height });
    }
    return true;
  }

  // xRange: [min, max] to pin the x scale (else it follows the data)
  set(data, xRange = null) {
    this.data = data;
    this.xRange = xRange;
    if (!this.ensure()) return;
    this.u.setData(data);
    if (xRange) this.u.setScale('x', { min: xRange[0], max: xRange[1] });
  }

  rebuild(opts) {
    this.u?.destroy();
    this.u = null;
    Object.assign(this.opts, opts);
    this.data = [[], ...this.opts.series.slice(1).map(() => [])];
    this.ensure();
  }

  canvas() {
    return this.u?.ctx?.canvas ?? null;
  }
}

function cursorLinePlugin(getTime) {
  return {
    hooks: {
      draw: (u) => {
        const t = getTime();
        if (t == null || !u.scales.x || u.scales.x.min == null) return;
        const x = u.valToPos(t, 'x', true);
        const { top, height, left, width } = u.bbox;
        if (x < left || x > left + width) return;
        const ctx = u.ctx;
        ctx.save();
        ctx.strokeStyle = 'rgba(17,24,39,0.55)';
        ctx.lineWidth = 1;
        ctx.setLineDash([4, 3]);
        ctx.beginPath();
        ctx.moveTo(x, top);
        ctx.lineTo(x, top + height);
        ctx.stroke();
        ctx.restore();
      },
    },
  };
}

// The solver's stop threshold: the problem's `solver.stop` (default 1e-9), sent in the `model`
// event as `stopThreshold`; this default until a model says otherwise.
export const STOP_THRESHOLD = 1e-9;

// A log scale spanning whole decades, at least two, so that the axis has ≥ 3 labelled ticks.
function decadeRange(extra = () => []) {
  return (u, min, max) => {
    const vals = [min, max, ...extra()].filter((v) => Number.isFinite(v) && v > 0);
    if (!vals.length) return [1e-3, 1];
    let lo = Math.floor(Math.log10(Math.min(...vals)));
    let hi = Math.ceil(Math.log10(Math.max(...vals)));
    if (hi - lo < 2) {
      lo -= 1;
      hi = Math.max(hi, lo + 2);
    }
    return [10 ** lo, 10 ** hi];
  };
}

// Log axes cannot show 0: where a series is exactly 0 (e.g. the gaps of a feasible iterate) a
// marker "0" sits at the bottom of the axis, in the series' colour, instead of a silent gap.
function zeroMarkerPlugin(chart) {
  return {
    hooks: {
      draw: (u) => {
        const zeros = chart.zeros ?? {};
        const { top, height } = u.bbox;
        const ctx = u.ctx;
        const ratio = window.devicePixelRatio || 1;
        ctx.save();
        ctx.font = `${Math.round(10 * ratio)}px system-ui, sans-serif`;
        ctx.textAlign = 'center';
        for (const [si, mask] of Object.entries(zeros)) {
          const series = u.series[si];
          if (!series?.show) continue;
          ctx.fillStyle = series._stroke ?? series.stroke ?? '#111827';
          if (typeof ctx.fillStyle !== 'string') ctx.fillStyle = '#111827';
          mask.forEach((z, i) => {
            if (!z) return;
            const x = u.valToPos(u.data[0][i], 'x', true);
            const y = top + height - 3 * ratio;
            ctx.beginPath();
            ctx.moveTo(x, y);
            ctx.lineTo(x - 4 * ratio, y - 7 * ratio);
            ctx.lineTo(x + 4 * ratio, y - 7 * ratio);
            ctx.fill();
            ctx.fillText('0', x, y - 9 * ratio);
          });
        }
        ctx.restore();
      },
    },
  };
}

// The outer rounds of the single formulation's augmented Lagrangian (`outer` events): a thin
// vertical line between the last iterate of a round and the first of the next (x = iteration −
// ½: the multipliers moved at the iterate after iteration − 1, iteration went on from it), with
// the round number and a tooltip. DOM elements in uPlot's overlay (so that they have a tooltip
// and a data-testid: "plot-outer-mark" for A's rounds, "compare-outer-mark" for B's), placed
// again at every redraw (a zoom, a resize, new data).
function outerMarkPlugin(chart) {
  return {
    hooks: {
      draw: (u) => {
        const marks = chart.marks ?? [];
        if (!chart.markLayer || chart.markLayer.parentNode !== u.over) {
          chart.markLayer = document.createElement('div');
          chart.markLayer.className = 'outer-marks';
          u.over.append(chart.markLayer);
          chart.markEls = [];
        }
        const els = chart.markEls;
        while (els.length > marks.length) els.pop().remove();
        while (els.length < marks.length) {
          const d = document.createElement('div');
          d.append(document.createElement('span'));
          chart.markLayer.append(d);
          els.push(d);
        }
        const width = u.over.clientWidth || u.bbox.width / (window.devicePixelRatio || 1);
        marks.forEach((m, i) => {
          const d = els[i];
          const left = u.valToPos(m.x, 'x');
          d.className = `outer-mark session-${m.session.toLowerCase()}`;
          d.dataset.testid = m.session === 'B' ? 'compare-outer-mark' : 'plot-outer-mark';
          d.dataset.session = m.session;
          d.dataset.round = String(m.round);
          d.dataset.iteration = String(m.iteration);
          d.title = m.title;
          d.firstChild.textContent = String(m.round);
          d.style.left = `${left}px`;
          d.hidden = !(Number.isFinite(left) && left >= -1 && left <= width + 1);
        });
      },
    },
  };
}

// The tooltip of an outer round (an `outer` event; stopBefore: the stop of the backward pass whose
// test passed, which the next backward pass of the same iteration replaces).
function outerTitle(o, session = null) {
  const who = session ? `${session}: ` : '';
  const stop = Number.isFinite(o.stopBefore) ? ` (stop ${fmt(o.stopBefore)})` : '';
  return `${who}outer round ${o.round}: ‖h‖∞ = ${fmt(o.violation)} m, ρ = ${fmt(o.penalty)} — ` +
    `the stop test passed${stop} at ${o.iteration > 0 ? `the iterate after iteration ${o.iteration - 1}` : 'the initial iterate'} with the held contact points ` +
    `${lengthText(o.violation)} from their hold: the multipliers moved (y ← y + ρ h) and iteration ${o.iteration} went on from there`;
}

// A horizontal line at `value` on the y scale, labelled.
function thresholdPlugin(valueOf) {
  return {
    hooks: {
      draw: (u) => {
        const value = valueOf();
        const label = `threshold ${fmt(value)}`;
        const y = u.valToPos(value, 'y', true);
        const { top, height, left, width } = u.bbox;
        if (!Number.isFinite(y) || y < top || y > top + height) return;
        const ctx = u.ctx;
        const ratio = window.devicePixelRatio || 1;
        ctx.save();
        ctx.strokeStyle = '#b91c1c';
        ctx.lineWidth = ratio;
        ctx.setLineDash([6 * ratio, 3 * ratio]);
        ctx.beginPath();
        ctx.moveTo(left, y);
        ctx.lineTo(left + width, y);
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = '#b91c1c';
        ctx.font = `${Math.round(10 * ratio)}px system-ui, sans-serif`;
        ctx.textAlign = 'right';
        ctx.fillText(label, left + width - 4 * ratio, y - 3 * ratio);
        ctx.restore();
      },
    },
  };
}

export class SolverPlots {
  constructor(parent) {
    // x = the API's 0-based iteration (as the timeline chips and the table), the initial guess at −1
    // ("init"): the point at x = n is the iterate after iteration n, with n's backward-pass numbers.
    const iterAxis = { label: 'iteration', size: 34, labelSize: 14, space: 28, values: (u, s) => s.map((v) => (v === -1 ? 'init' : Number.isInteger(v) && v >= 0 ? v : '')) };
    const iterScale = { time: false };
    const xValue = (u, v) => (v === -1 ? 'init' : fmt(v));
    const logY = (label) => ({ label, size: 56, labelSize: 14, space: 18, values: logAxisValues });
    const H = 150;
    this.cost = new Chart(parent, {
      id: 'plot-cost',
      title: 'cost',
      xValue,
      height: H,
      series: [{ key: 'cost', label: 'cost', stroke: colour(0), width: 1.5, points: { show: true, size: 4 }, value: (u, v) => fmt(v) }],
      scales: { x: iterScale, y: { distr: 3, range: decadeRange() } },
      axes: [iterAxis, logY('')],
    });
    this.stop = new Chart(parent, {
      id: 'plot-stop',
      title: 'stop criterion and gaps (dashed: the stop threshold)',
      xValue,
      height: H,
      series: [
        { key: 'stop', label: 'stop', stroke: colour(1), width: 1.5, points: { show: true, size: 4 }, value: (u, v) => fmt(v) },
        { key: 'gaps', label: 'gaps', stroke: colour(2), width: 1.5, points: { show: true, size: 4 }, value: (u, v) => fmt(v) },
      ],
      scales: { x: iterScale, y: { distr: 3, range: decadeRange(() => [this.stop.threshold]) } },
      axes: [iterAxis, logY('')],
    });
    this.stop.threshold = STOP_THRESHOLD;
    // Shown when an iterate has held contact points (the events' consistency is null otherwise).
    this.consistency = new Chart(parent, {
      id: 'plot-consistency',
      title: 'physical consistency [m]: the largest drift of a held contact point (vertical lines: outer rounds)',
      xValue,
      height: H,
      series: [{ key: 'consistency', label: 'consistency', stroke: colour(5), width: 1.5, points: { show: true, size: 4 }, value: (u, v) => lengthText(v) }],
      scales: { x: iterScale, y: { distr: 3, range: decadeRange() } },
      axes: [iterAxis, logY('')],
    });
    this.consistency.box.hidden = true;
    this.consistency.box.dataset.shown = 'false';
    this.alpha = new Chart(parent, {
      id: 'plot-alpha',
      title: 'step α (0: no trial accepted)',
      xValue,
      height: 120,
      series: [{ key: 'alpha', label: 'α', stroke: colour(3), width: 1.5, points: { show: true, size: 5 }, value: (u, v) => fmt(v) }],
      scales: { x: iterScale, y: { range: [0, 1.05] } },
      axes: [iterAxis, { size: 44, space: 18, splits: () => [0, 0.25, 0.5, 0.75, 1], values: (u, s) => s.map((v) => fmt(v)) }],
    });
    this.reg = new Chart(parent, {
      id: 'plot-reg',
      title: 'regularisation (added to Vxx and Quu)',
      xValue,
      height: 120,
      series: [{ key: 'reg', label: 'reg', stroke: colour(4), width: 1.5, points: { show: true, size: 4 }, value: (u, v) => fmt(v) }],
      scales: { x: iterScale, y: { distr: 3, range: decadeRange() } },
      axes: [iterAxis, logY('')],
    });
    for (const c of [this.cost, this.stop, this.consistency, this.reg]) c.opts.plugins.push(zeroMarkerPlugin(c));
    this.stop.opts.plugins.push(thresholdPlugin(() => this.stop.threshold));
    // the outer rounds where they show: the cost and the stop jump there (new multipliers), the drift falls
    this.marked = [this.cost, this.stop, this.consistency];
    for (const c of this.marked) c.opts.plugins.push(outerMarkPlugin(c));
    this.charts = [this.cost, this.stop, this.consistency, this.alpha, this.reg];
    for (const c of this.charts) {
      c.base = c.opts.series.slice(1);
      c.opts.series = [c.opts.series[0], ...compareSeries(c.base, false)];
      c.opts.legend.markers = legendMarkers;
      c.box.dataset.seriesCount = String(c.base.length);
    }
    this.outerMarks = { A: 0, B: 0 };
    this.consistencyPoints = { A: 0, B: 0 };
    this.consistencyMax = { A: null, B: null };
    this.x = [];
    this.compare = false;
  }

  // Compare mode on or off: every chart gets B's series (dashed) beside A's, or loses them.
  setCompare(on) {
    on = !!on;
    if (on === this.compare) return;
    this.compare = on;
    for (const c of this.charts) {
      c.rebuild({ series: [c.opts.series[0], ...compareSeries(c.base, on)] });
      c.box.dataset.seriesCount = String(c.opts.series.length - 1);
      c.box.dataset.compare = String(on);
    }
  }

  /// The problem's stop threshold (the model event's stopThreshold).
  setThreshold(value) {
    this.stop.threshold = Number.isFinite(value) && value > 0 ? value : STOP_THRESHOLD;
    if (this.stop.u) this.stop.u.redraw(true, true);
  }

  // initial: the `initial` event; iterations: `iteration` events in order. x = the iteration
  // (0-based, as the API numbers it): −1 is the starting iterate, n the iterate after iteration n.
  // b: session B's {initial, iterations, outers} in compare mode (its series dashed), else null.
  // outers: the `outer` events of A (each with stopBefore, the stop whose test passed), in order.
  update(initial, iterations, b = null, outers = []) {
    const columns = (init, its) => {
      const x = [-1];
      // the starting iterate's consistency: in the first iteration's event (`consistency`, as its
      // cost is `cost`); null there (and in every event) when no knot holds a contact point
      const raw = { cost: [init?.cost], gaps: [init?.gaps], stop: [undefined], reg: [undefined], consistency: [its[0]?.consistency] };
      const alpha = [null];
      for (const it of its) {
        x.push(it.iteration);
        // costAfter null is a non-finite cost (a gap in the plot), not "use the cost before"
        raw.cost.push('costAfter' in it ? it.costAfter : it.cost);
        raw.gaps.push('gapsAfter' in it ? it.gapsAfter : it.gaps);
        raw.stop.push(it.stop);
        raw.reg.push(it.reg);
        raw.consistency.push('consistencyAfter' in it ? it.consistencyAfter : it.consistency);
        alpha.push(it.accepted === false ? 0 : finite(it.alpha));
      }
      return { x, raw, alpha };
    };
    const sessions = [columns(initial, iterations)];
    if (this.compare && b) sessions.push(columns(b.initial, b.iterations ?? []));
    else if (this.compare) sessions.push({ x: [], raw: { cost: [], gaps: [], stop: [], reg: [], consistency: [] }, alpha: [] });
    // the consistency chart only when an iterate of either session has held contact points
    const counted = sessions.map((S) => S.raw.consistency.filter((v) => Number.isFinite(v)).length);
    const largest = sessions.map((S) => Math.max(-Infinity, ...S.raw.consistency.filter((v) => Number.isFinite(v))));
    this.consistencyPoints = { A: counted[0], B: counted[1] ?? 0 };
    this.consistencyMax = { A: Number.isFinite(largest[0]) ? largest[0] : null, B: Number.isFinite(largest[1]) ? largest[1] : null };
    const withConsistency = counted.some((n) => n > 0);
    this.consistency.box.hidden = !withConsistency;
    this.consistency.box.dataset.shown = String(withConsistency);
    // the outer rounds (A's; B's in compare mode), where the plots mark them
    const marks = [];
    const rounds = (list, session) => {
      for (const o of list ?? []) {
        if (!Number.isFinite(o?.iteration)) continue;
        marks.push({ x: o.iteration - 0.5, iteration: o.iteration, round: o.round, session, title: outerTitle(o, this.compare ? session : null) });
      }
      return (list ?? []).length;
    };
    this.outerMarks = { A: rounds(outers, 'A'), B: this.compare ? rounds(b?.outers, 'B') : 0 };
    for (const c of this.marked) {
      c.marks = marks;
      c.box.dataset.outerMarksA = String(this.outerMarks.A);
      if (this.compare) c.box.dataset.outerMarksB = String(this.outerMarks.B);
      else delete c.box.dataset.outerMarksB;
    }
    const zero = (a) => a.map((v) => v === 0);
    this.x = sessions[0].x;
    this.points = sessions.map((S) => S.x.length);
    // one column per series, in the charts' order (A's series, then B's)
    const merge = (f) => (sessions.length === 1 ? [sessions[0].x, ...f(sessions[0])] : mergeColumns(sessions.map((S) => S.x), sessions.map(f)));
    const cost = merge((S) => [S.raw.cost]);
    const stop = merge((S) => [S.raw.stop, S.raw.gaps]);
    const alpha = merge((S) => [S.alpha]);
    const reg = merge((S) => [S.raw.reg]);
    const consistency = merge((S) => [S.raw.consistency]);
    const zeros = (data) => Object.fromEntries(data.slice(1).map((col, i) => [i + 1, zero(col)]));
    this.cost.zeros = zeros(cost);
    this.stop.zeros = zeros(stop);
    this.consistency.zeros = zeros(consistency);
    this.reg.zeros = zeros(reg);
    const shownZeros = [this.cost, this.stop, this.consistency, this.reg].filter((c) => !c.box.hidden);
    this.zeroMarkers = shownZeros.flatMap((c) => Object.values(c.zeros)).reduce((n, m) => n + m.filter(Boolean).length, 0);
    const last = Math.max(0, ...sessions.map((S) => S.x[S.x.length - 1] ?? 0));
    const range = [-1, last];
    const pos = (data) => [data[0], ...data.slice(1).map((col) => col.map(positive))];
    this.cost.set(pos(cost), range);
    this.stop.set(pos(stop), range);
    this.consistency.set(pos(consistency), range);
    this.alpha.set(alpha, range);
    this.reg.set(pos(reg), range);
    for (const c of this.charts) {
      c.box.dataset.pointsA = String(this.points[0]);
      if (this.compare) c.box.dataset.pointsB = String(this.points[1] ?? 0);
      else delete c.box.dataset.pointsB;
    }
  }

  refresh() {
    for (const c of this.charts) if (c.ensure()) c.u.redraw(false, true);
  }
}

// Names of the plotted coordinates: the model's stateNames (tangent: nv position directions, then
// nv velocities) and controlNames. A configuration with more entries than its tangent (a free
// flyer's quaternion, a planar root's cos θ, sin θ) gets the root's names written out.
export function coordinateNames(model) {
  const nq = model?.nq ?? 0;
  const nv = model?.nv ?? 0;
  const nu = model?.nu ?? 0;
  const sn = Array.isArray(model?.stateNames) && model.stateNames.length === 2 * nv ? model.stateNames : null;
  // controlNames should have nu entries; fewer (a server that names the torques only, not the
  // extra controls of lesson 08's single formulation) name the leading controls, u{i} the rest
  let cn = Array.isArray(model?.controlNames) && model.controlNames.length === nu ? model.controlNames : null;
  if (!cn && Array.isArray(model?.controlNames) && model.controlNames.length > 0 && model.controlNames.length < nu) {
    cn = [...model.controlNames, ...Array.from({ length: nu - model.controlNames.length }, (_, i) => `u:u${model.controlNames.length + i}`)];
  }
  const strip = (s) => String(s).replace(/^[qvu]:/, '');
  let q = Array.from({ length: nq }, (_, i) => `q${i}`);
  if (sn) {
    if (nq === nv) q = sn.slice(0, nv).map(strip);
    else if (model.root === 'free' && nq === nv + 1 && nv >= 6) {
      const root = strip(sn[0]).replace(/\.[^.]*$/, '');
      q = [...['x', 'y', 'z', 'qx', 'qy', 'qz', 'qw'].map((c) => `${root}.${c}`), ...sn.slice(6, nv).map(strip)];
    } else if (model.root === 'planar' && nq === nv + 1 && nv >= 3) {
      const root = strip(sn[0]).replace(/\.[^.]*$/, '');
      q = [...['x', 'z', 'cos θ', 'sin θ'].map((c) => `${root}.${c}`), ...sn.slice(3, nv).map(strip)];
    }
  }
  return {
    q,
    v: sn ? sn.slice(nv).map(strip) : Array.from({ length: nv }, (_, i) => `v${i}`),
    u: cn ? cn.map(strip) : Array.from({ length: nu }, (_, i) => `u${i}`),
    state: sn ?? [...Array.from({ length: nv }, (_, i) => `dq${i}`), ...Array.from({ length: nv }, (_, i) => `v${i}`)],
    control: cn ?? Array.from({ length: nu }, (_, i) => `u${i}`),
  };
}

// At most a few hundred points per series (decimationIndices keeps the peaks).
const TRAJECTORY_BUCKETS = 150;

// The momentum chart's two views: the angular momentum about the CoM (the default) or the linear.
const MOMENTUM = {
  angular: { title: 'centroidal momentum: L_G about the CoM (world axes)', axis: 'L_G [N·m·s]', names: ['L_x', 'L_y', 'L_z'] },
  linear: { title: 'centroidal momentum: m·ċ (world axes)', axis: 'm·ċ [N·s]', names: ['m·ċ_x', 'm·ċ_y', 'm·ċ_z'] },
};

export class TrajectoryPlots {
  constructor(parent, getTime) {
    this.parent = parent;
    this.getTime = getTime;
    const mk = (id, title, label) =>
      new Chart(parent, {
        id,
        title,
        series: [],
        height: 150,
        scales: { x: { time: false } },
        axes: [
          { label: 'time t [s]', size: 36, labelSize: 14, space: 44, values: (u, s) => s.map((v) => fmt(v)) },
          { label, size: 60, labelSize: 14, space: 24, values: (u, s) => s.map((v) => fmt(v)) },
        ],
      });
    this.q = mk('plot-q', 'configuration q over time', 'q [m, rad]');
    this.v = mk('plot-v', 'velocity v over time', 'v [m/s, rad/s]');
    this.u = mk('plot-u', 'controls u over time (held over each knot)', 'u [N, N·m]');
    // The centroidal momentum h_G = [m ċ; L_G] of every knot (the trajectory's `momentum`): the
    // angular part L_G about the CoM, or with the toggle the linear part m ċ; shown only for a
    // trajectory that has it.
    this.h = mk('plot-momentum', MOMENTUM.angular.title, MOMENTUM.angular.axis);
    this.h.box.classList.add('with-toggle');
    this.h.box.hidden = true;
    const toggle = document.createElement('label');
    toggle.className = 'plot-toggle';
    toggle.title = 'Plot the linear momentum m·ċ (N·s) instead of the angular momentum L_G about the centre of mass (N·m·s)';
    this.linearBox = document.createElement('input');
    this.linearBox.type = 'checkbox';
    this.linearBox.id = 'momentum-linear';
    this.linearBox.dataset.testid = 'momentum-linear';
    this.linearBox.addEventListener('change', () => this.setMomentumLinear(this.linearBox.checked));
    toggle.append(this.linearBox, document.createTextNode(' m·ċ'));
    this.h.box.append(toggle);
    this.linear = false;
    // the q, v, u charts (what window.__mcop.trajectoryPlots() lists), and all of them
    this.charts = [this.q, this.v, this.u];
    this.all = [this.q, this.v, this.u, this.h];
    this.shape = '';
    this.names = null;
    this.points = 0;
    this.momentum = { shown: false, points: 0, pointsB: 0, lzMax: null, knots: 0 };
    for (const c of this.all) c.opts.plugins = [cursorLinePlugin(getTime)];
  }

  // The momentum chart's linear (m·ċ) or angular (L_G) part; redrawn at once from the last data.
  setMomentumLinear(on) {
    on = !!on;
    this.linearBox.checked = on;
    if (on === this.linear) return;
    this.linear = on;
    this.shape = '';
    if (this.last) this.update(this.last.traj, this.last.trajB);
  }

  // The model's coordinate names (coordinateNames) for the legends.
  setNames(names) {
    this.names = names;
    this.shape = '';
  }

  _series(names, prefix, n) {
    const list = [];
    for (let i = 0; i < n; i++) {
      list.push({ label: names?.[i] ?? `${prefix}${i}`, stroke: colour(i), width: 1.25, value: (u, v) => fmt(v), points: { show: false } });
    }
    return list;
  }

  // Compare mode on or off (the series are rebuilt at the next update).
  setCompare(on) {
    on = !!on;
    if (on === this.compare) return;
    this.compare = on;
    this.shape = '';
  }

  // traj: a packed trajectory (traj.js) or null. Long horizons are decimated to a few hundred points.
  // trajB: session B's trajectory in compare mode (dashed series beside A's; the x axis the union
  // of both sessions' knot times, so different horizons or time steps plot side by side).
  update(traj, trajB = null) {
    this.last = { traj, trajB };
    const n = traj?.n ?? 0;
    const nq = traj?.nq ?? 0;
    const nv = traj?.nv ?? 0;
    const nu = traj?.nu ?? 0;
    const cmp = !!this.compare;
    // B beside A when it is the same robot (nq, nv); its controls may differ in number (lesson 08's
    // single formulation has the contact forces as extra controls after the torques): the
    // controls both have, the leading ones, are drawn
    const nB = cmp && trajB?.nq === nq && trajB?.nv === nv ? trajB.n : 0;
    const nuB = nB ? trajB.nu ?? 0 : 0;
    const shape = `${nq}/${nv}/${nu}/${cmp}/${this.linear}`;
    if (shape !== this.shape) {
      this.shape = shape;
      // both sessions' series in the legend only when it stays short
      const legend = { show: Math.max(nq, nv, nu) <= (cmp ? 4 : 8), live: true, markers: legendMarkers };
      const series = (names, prefix, k) => {
        const base = this._series(names, prefix, k);
        return cmp ? compareSeries(base, true).map((s) => ({ ...s, spanGaps: true })) : base;
      };
      this.q.rebuild({ series: [this.q.opts.series[0], ...series(this.names?.q, 'q', nq)], legend });
      this.v.rebuild({ series: [this.v.opts.series[0], ...series(this.names?.v, 'v', nv)], legend });
      this.u.rebuild({ series: [this.u.opts.series[0], ...series(this.names?.u, 'u', nu)], legend });
      const h = this.linear ? MOMENTUM.linear : MOMENTUM.angular;
      const axes = [this.h.opts.axes[0], { ...this.h.opts.axes[1], label: h.axis }];
      this.h.title = h.title;
      this.h.rebuild({ title: h.title, axes, series: [this.h.opts.series[0], ...series(h.names, '', 3)], legend: { show: true, live: true, markers: legendMarkers } });
      for (const c of this.all) {
        c.box.dataset.seriesCount = String(c.opts.series.length - 1);
        c.box.dataset.compare = String(cmp);
      }
    }
    // width columns of a row-major array of rows of `stride` entries (NaN beyond the stride)
    const columns = (arr, width, rows, stride = width) => Array.from({ length: width }, (_, j) => (i) => (i < rows && j < stride ? arr[i * stride + j] : NaN));
    const sample = (tr, count, arr, width, rows, stride = width) => {
      const getters = columns(arr ?? [], width, rows, stride);
      const idx = decimationIndices(count, getters, TRAJECTORY_BUCKETS);
      return { x: idx.map((i) => tr.t[i]), cols: getters.map((get) => idx.map((i) => finite(get(i)))) };
    };
    const plot = (chart, key, width, last, strideB = width) => {
      const a = sample(traj, n, traj[key], width, n - last);
      chart.box.dataset.pointsA = String(a.x.length);
      if (!cmp) {
        chart.set([a.x, ...a.cols]);
        delete chart.box.dataset.pointsB;
        return [a.x.length, 0];
      }
      const b = nB && strideB > 0 ? sample(trajB, nB, trajB[key], width, nB - last, strideB) : { x: [], cols: a.cols.map(() => []) };
      chart.set(mergeColumns([a.x, b.x], [a.cols, b.cols]));
      chart.box.dataset.pointsB = String(b.x.length);
      return [a.x.length, b.x.length];
    };
    if (!n) {
      for (const c of this.all) c.set([[], ...c.opts.series.slice(1).map(() => [])]);
      this.points = 0;
      this.pointsB = 0;
      this.h.box.hidden = true;
      this.momentum = { shown: false, points: 0, pointsB: 0, lzMax: null, knots: 0 };
      return;
    }
    [this.points, this.pointsB] = plot(this.q, 'q', nq, 0);
    plot(this.v, 'v', nv, 0);
    // T controls for T + 1 knots: the last knot has none (a gap), u_i is held over [t_i, t_{i+1}).
    plot(this.u, 'u', nu, 1, nuB);
    this._momentum(traj, cmp ? trajB : null);
  }

  // The momentum chart: three series (x, y, z of L_G, or of m ċ), B's dashed beside A's in
  // compare mode; lzMax the largest |L_z| over A's knots (the lesson figures' measure).
  _momentum(traj, trajB) {
    const shown = !!traj.momentum;
    this.h.box.hidden = !shown;
    this.h.box.dataset.shown = String(shown);
    const off = this.linear ? 0 : 3;
    const getters = (tr) => [0, 1, 2].map((j) => (i) => tr.momentum[6 * i + off + j]);
    const sample = (tr) => {
      if (!tr?.momentum || !tr.n) return { x: [], cols: [[], [], []] };
      const get = getters(tr);
      const idx = decimationIndices(tr.n, get, TRAJECTORY_BUCKETS);
      return { x: idx.map((i) => tr.t[i]), cols: get.map((g) => idx.map((i) => finite(g(i)))) };
    };
    let lzMax = null;
    if (shown) {
      for (let i = 0; i < traj.n; i++) {
        const lz = Math.abs(traj.momentum[6 * i + 5]);
        if (Number.isFinite(lz)) lzMax = Math.max(lzMax ?? 0, lz);
      }
    }
    const a = sample(shown ? traj : null);
    const b = this.compare ? sample(trajB) : null;
    this.h.set(b ? mergeColumns([a.x, b.x], [a.cols, b.cols]) : [a.x, ...a.cols]);
    this.h.box.dataset.pointsA = String(a.x.length);
    if (b) this.h.box.dataset.pointsB = String(b.x.length);
    else delete this.h.box.dataset.pointsB;
    this.momentum = { shown, points: a.x.length, pointsB: b ? b.x.length : 0, lzMax, knots: traj.n, linear: this.linear };
  }

  redrawCursor() {
    for (const c of this.all) if (c.u && c.box.offsetParent) c.u.redraw(false, false);
  }

  refresh() {
    for (const c of this.all) if (c.ensure()) c.u.redraw(false, true);
  }
}

// The deviation of a Box2D replay (the `box2d` event's open_loop or closed_loop): ours − Box2D per
// configuration coordinate over the knot times, one series per coordinate with its unit, and a
// caption with the replay's error summary.
export class DeviationPlots {
  constructor(parent, getTime) {
    this.caption = document.createElement('p');
    this.caption.id = 'box2d-caption';
    this.caption.className = 'plot-caption';
    parent.append(this.caption);
    this.chart = new Chart(parent, {
      id: 'plot-box2d',
      title: 'deviation: ours − Box2D',
      series: [],
      height: 180,
      scales: { x: { time: false } },
      axes: [{ label: 't [s]', size: 30, labelSize: 14 }, { size: 50, space: 20, values: (u, s) => s.map((v) => fmt(v)) }],
    });
    this.chart.opts.plugins = [cursorLinePlugin(getTime)];
    this.charts = [this.chart];
    this.shape = '';
    this.update(null, '');
  }

  // replay: open_loop or closed_loop of a `box2d` event (or null); note: what the caption says
  // when there is none, or a heading before the summary.
  update(replay, note) {
    const dev = replay?.deviation;
    const names = dev?.coordinates ?? [];
    const units = dev?.units ?? [];
    const labels = names.map((n, i) => (units[i] ? `${n} [${units[i]}]` : n));
    const shape = labels.join('|');
    if (shape !== this.shape) {
      this.shape = shape;
      const series = labels.map((label, i) => ({ label, stroke: colour(i), width: 1.25, value: (u, v) => fmt(v), points: { show: false } }));
      this.chart.rebuild({ series: [this.chart.opts.series[0], ...series], legend: { show: labels.length <= 12, live: true } });
    }
    const t = dev?.t ?? [];
    const cols = names.map((_, j) => t.map((_, i) => finite(dev.values?.[i]?.[j])));
    this.chart.set([t, ...cols]);
    this.points = t.length;
    this.labels = labels;
    if (!replay) {
      this.caption.textContent = note;
      this.caption.dataset.state = 'none';
      return;
    }
    // Joint errors are in rad, translation errors in m (null when nothing was compared).
    const parts = [
      `max joint error ${fmt(replay.max_joint_error)} rad`,
      `final joint error ${fmt(replay.final_joint_error)} rad`,
      `max translation error ${fmt(replay.max_translation_error)} m`,
    ];
    if (replay.finite === false) parts.push('the replay left the finite numbers');
    this.caption.textContent = `${note}: ${parts.join(' · ')}`;
    this.caption.dataset.state = replay.finite === false ? 'bad' : 'ok';
  }

  redrawCursor() {
    if (this.chart.u && this.chart.box.offsetParent) this.chart.u.redraw(false, false);
  }

  refresh() {
    if (this.chart.ensure()) this.chart.u.redraw(false, true);
  }
}

// Several charts stacked into one PNG, with their titles.
export function chartsToPNG(charts, heading) {
  const canvases = charts.filter((c) => !c.box.hidden).map((c) => ({ title: c.title, canvas: c.canvas() })).filter((c) => c.canvas);
  const ratio = window.devicePixelRatio || 1;
  const pad = Math.round(22 * ratio);
  const width = Math.max(1, ...canvases.map((c) => c.canvas.width));
  const height = pad + canvases.reduce((h, c) => h + c.canvas.height + pad, 0);
  const out = document.createElement('canvas');
  out.width = width;
  out.height = height;
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = '#111827';
  ctx.font = `${Math.round(13 * ratio)}px sans-serif`;
  ctx.fillText(heading, 8 * ratio, 15 * ratio);
  let y = pad;
  for (const c of canvases) {
    ctx.fillText(c.title, 8 * ratio, y + 15 * ratio);
    y += pad;
    ctx.drawImage(c.canvas, 0, y);
    y += c.canvas.height;
  }
  return out.toDataURL('image/png');
}

export { fmt, lengthText, num, sci };
