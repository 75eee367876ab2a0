// The iteration table (the plots panel's "Table" tab): one row per iteration, as Crocoddyl's
// verbose output prints it, from the `initial`, `backward` and `iteration` events of sandbox/API.md.
// Rows are numbered by the API's 0-based `iteration`, as the timeline chips.
import { el } from './inspector.js';
import { lengthText, sci } from './plots.js';

// The trial whose reductions the row shows: the accepted one, else the last one tried.
function shownTrial(it) {
  const trials = it.trials ?? [];
  return trials.find((t) => t.accepted) ?? trials[trials.length - 1] ?? null;
}

const has = (o, k) => o != null && Object.prototype.hasOwnProperty.call(o, k);
// grad as the library's CallbackVerbose prints it: −d1 (or the trace's own `grad`, if it has one)
const gradOf = (x) => (has(x, 'grad') ? x.grad : has(x, 'd1') ? (typeof x.d1 === 'number' ? -x.d1 : x.d1) : undefined);
// One regularisation `reg` on both the Vxx diagonal (preg) and the Quu diagonal (dreg), unless
// the trace tells them apart.
const pregOf = (x) => (has(x, 'preg') ? x.preg : x?.reg);
const dregOf = (x) => (has(x, 'dreg') ? x.dreg : x?.reg);

// key: what the column shows; text(row) → [shown text, full value for the tooltip]; csv: the
// column's CSV heading when it is not `head` (a unit). consistency and round are shown only when
// the events carry them (held contact points; the single formulation's outer rounds).
const COLUMNS = [
  { key: 'iter', head: 'iter', title: "the API's iteration number (0-based, as the timeline chips)" },
  { key: 'cost', head: 'cost', title: 'cost of the iterate after the accepted step of this iteration' },
  { key: 'stop', head: 'stop', title: 'stop criterion |d1 + ½ d2| of the backward pass that started this iteration' },
  { key: 'grad', head: 'grad', title: '−d1 of the backward pass that started this iteration (minus the slope of the model ΔJ(α) at α = 0)' },
  { key: 'preg', head: 'preg', title: 'regularisation on the Vxx diagonal in the backward pass that started this iteration' },
  { key: 'dreg', head: 'dreg', title: 'regularisation on the Quu diagonal in the backward pass that started this iteration' },
  { key: 'step', head: 'step', title: 'the accepted step α (none: no trial accepted, the iterate stays)' },
  { key: 'ffeas', head: '‖ffeas‖', title: 'the largest gap ‖fs‖∞ of the iterate after the accepted step' },
  { key: 'consistency', head: 'consistency', csv: 'consistency [m]', title: 'physical consistency of the iterate after the accepted step: the largest drift of a held contact point from where its contact phase holds it (the tooltip: in m)' },
  { key: 'round', head: 'round', title: "outer rounds of the single formulation's augmented Lagrangian before this iteration's backward pass (how many times the multipliers have moved)" },
  { key: 'dVexp', head: 'dV-exp', title: 'expected cost reduction of the accepted trial (the last trial when none was accepted)' },
  { key: 'dV', head: 'dV', title: 'actual cost reduction of the accepted trial (the last trial when none was accepted)' },
];

function cells(row) {
  const { kind, data } = row;
  if (kind === 'initial') {
    // as the chip and sandbox's table; the starting iterate's consistency is in the first
    // backward pass (row.extra), the `initial` event does not carry it
    return { iter: 'init', cost: data.cost, ffeas: data.gaps, consistency: row.extra ?? undefined };
  }
  if (kind === 'backward') {
    // A backward pass without its line search: pending, or the one that found convergence.
    return { iter: row.final ? `${data.iteration} bw` : `${data.iteration}…`, stop: data.stop, grad: gradOf(data), preg: pregOf(data), dreg: dregOf(data), round: data.outerRounds };
  }
  const trial = shownTrial(data);
  return {
    iter: String(data.iteration),
    cost: has(data, 'costAfter') ? data.costAfter : data.cost,
    stop: data.stop,
    grad: gradOf(data),
    preg: pregOf(data),
    dreg: dregOf(data),
    step: data.accepted === false ? 'none' : data.alpha,
    ffeas: has(data, 'gapsAfter') ? data.gapsAfter : data.gaps,
    dVexp: trial ? trial.expected : undefined,
    dV: trial ? trial.actual : undefined,
    consistency: has(data, 'consistencyAfter') ? data.consistencyAfter : data.consistency,
    round: data.outerRounds,
  };
}

function show(key, v) {
  if (typeof v === 'string') return [v, ''];
  if (key === 'step' && typeof v === 'number' && Number.isFinite(v)) return [v.toFixed(4), String(v)];
  // a length: mm (m from 1 m on) with its unit, the tooltip in m; null: no held contact point
  if (key === 'consistency') return typeof v === 'number' && Number.isFinite(v) ? [lengthText(v), String(v)] : ['–', ''];
  if (key === 'round') return Number.isInteger(v) ? [String(v), ''] : ['–', ''];
  // null in a solver scalar is a non-finite value (JSON has no NaN); undefined: not sent
  return [sci(v, 3), typeof v === 'number' ? String(v) : v === null ? 'not finite (null from the server)' : ''];
}

export class IterationTable {
  constructor(parent, { onSelect }) {
    this.parent = parent;
    this.onSelect = onSelect;
    this.caption = el('div', { class: 'plot-caption table-caption', id: 'iter-table-caption' });
    this.table = el('table', { class: 'iterations', id: 'iter-table' });
    this.thead = el('thead');
    this.tbody = el('tbody');
    this.table.append(this.thead, this.tbody);
    this.wrap = el('div', { class: 'iter-table-wrap' }, this.table);
    parent.append(this.caption, this.wrap);
    this.rows = new Map(); // key → {tr, data, selected}
    this.columns = null;
    this.tbody.addEventListener('click', (e) => {
      const tr = e.target.closest('tr[data-key]');
      if (!tr) return;
      const key = tr.dataset.key;
      this.onSelect?.(key === 'initial' ? 'initial' : Number(key));
    });
    this.update(null, [], null, 'live');
  }

  // initial: the `initial` event; iterations: `iteration` events; pendingBackward: the latest
  // `backward` event when its line search has not come (or never will: convergence), else null;
  // selection: 'live' | 'initial' | an iteration number; final: the session ended at that backward
  // pass (converged, stopped, failed) rather than waiting for its line search.
  update(initial, iterations, pendingBackward, selection, final = false) {
    const rows = [];
    const initialConsistency = iterations[0]?.consistency ?? (pendingBackward?.iteration === 0 ? pendingBackward.consistency : undefined);
    if (initial) rows.push({ key: 'initial', kind: 'initial', data: initial, extra: initialConsistency });
    let rounds = 0;
    for (const it of iterations) {
      // the first iteration of an outer round (its backward pass after the multipliers moved)
      const outerStart = it.outerRounds > rounds;
      if (Number.isInteger(it.outerRounds)) rounds = it.outerRounds;
      rows.push({ key: String(it.iteration), kind: 'iteration', data: it, outerStart });
    }
    if (pendingBackward) rows.push({ key: `bw${pendingBackward.iteration}${final ? 'f' : ''}`, kind: 'backward', data: pendingBackward, final });

    // grad only when the trace has it (d1 or grad)
    const withGrad = rows.some((r) => r.kind !== 'initial' && gradOf(r.data) !== undefined);
    // consistency when an iterate holds a contact point, round when an outer round happened
    const withConsistency = rows.some((r) => r.kind !== 'initial' && (Number.isFinite(r.data.consistency) || Number.isFinite(r.data.consistencyAfter)));
    const withRounds = rows.some((r) => r.kind !== 'initial' && r.data.outerRounds > 0);
    const columns = COLUMNS.filter((c) => (c.key !== 'grad' || withGrad) && (c.key !== 'consistency' || withConsistency) && (c.key !== 'round' || withRounds));
    const shape = columns.map((c) => c.key).join('|');
    if (shape !== this.columns) {
      this.columns = shape;
      this.cols = columns;
      this.thead.replaceChildren(el('tr', {}, ...columns.map((c) => el('th', { text: c.head, title: c.title, 'data-col': c.key }))));
      this.rows.clear();
      // Which iterate each column describes (as Crocoddyl's verbose table), then the details.
      const more = el(
        'details',
        {},
        el('summary', { text: 'more' }),
        `"initial" is the starting iterate (its cost and gaps only); a row "N bw" is a backward pass without a line search ` +
          `("N…": its line search is pending; "N bw": the one that found convergence). ‖ffeas‖ is the largest gap ‖fs‖∞` +
          `${withGrad ? '; grad = −d1, minus the slope of the model ΔJ(α) = α d1 + ½ α² d2 at α = 0' : ''}; ` +
          `${withConsistency ? 'consistency is the largest drift of a held contact point from its hold (in mm, the tooltip and the CSV in m); ' : ''}` +
          `${withRounds ? "round counts the outer rounds of the augmented Lagrangian before the row's backward pass (a row whose round grew starts a new round); " : ''}` +
          `this solver has one regularisation reg, on the Vxx (preg) and Quu (dreg) diagonals alike; ` +
          `dV-exp and dV are of the last trial when none was accepted (step "none": the iterate stays). ` +
          `NaN: not finite. A cell's tooltip has the full value; click a row to show that iterate; the CSV button saves the table.`,
      );
      this.caption.replaceChildren(
        `iter: the API's iteration (0-based, as the chips). cost${withConsistency ? ', ‖ffeas‖ and consistency' : ' and ‖ffeas‖'}: after the accepted step of that iteration; ` +
          `stop${withGrad ? ', grad' : ''}, preg, dreg: of the backward pass that started it; step: the accepted α; ` +
          `dV-exp, dV: that step's expected and actual cost reductions. `,
        more,
      );
    }

    const latest = iterations.length ? String(iterations[iterations.length - 1].iteration) : initial ? 'initial' : null;
    const selectedKey = selection === 'live' ? latest : String(selection);
    const trs = [];
    const keep = new Set();
    for (const row of rows) {
      keep.add(row.key);
      const selected = row.key === selectedKey;
      let r = this.rows.get(row.key);
      if (!r || r.data !== row.data || r.extra !== row.extra) {
        const c = cells(row);
        const tr = el('tr', { 'data-kind': row.kind, 'data-key': row.kind === 'backward' ? String(row.data.iteration) : row.key });
        if (row.kind === 'iteration' && row.data.accepted === false) tr.classList.add('rejected');
        if (row.outerStart) {
          tr.classList.add('outer-start');
          tr.title = `outer round ${row.data.outerRounds}: the stop test had passed with the held contact points off their hold, the multipliers moved (y ← y + ρ h) before this iteration's backward pass`;
        }
        if (row.kind === 'backward') tr.title = row.final ? 'the backward pass that ended the run: no line search follows it' : 'backward pass done, line search pending';
        for (const col of this.cols) {
          const [text, title] = show(col.key, c[col.key]);
          tr.append(el('td', { text, title, 'data-col': col.key }));
        }
        r = { tr, data: row.data, extra: row.extra, selected: null };
        this.rows.set(row.key, r);
      }
      if (r.selected !== selected) {
        r.tr.classList.toggle('selected', selected);
        r.selected = selected;
      }
      trs.push(r.tr);
    }
    for (const key of [...this.rows.keys()]) if (!keep.has(key)) this.rows.delete(key);
    const same = trs.length === this.tbody.children.length && trs.every((tr, i) => this.tbody.children[i] === tr);
    if (!same) {
      const atBottom = this.wrap.scrollHeight - this.wrap.scrollTop - this.wrap.clientHeight < 24;
      this.tbody.replaceChildren(...trs);
      if (selection === 'live' && atBottom) this.wrap.scrollTop = this.wrap.scrollHeight;
    }
    if (selection !== this.lastSelection && selection !== 'live' && !this.parent.hidden) {
      // the picked iterate in view, scrolling the table only
      const tr = this.rows.get(selectedKey)?.tr;
      if (tr) {
        const top = tr.offsetTop - this.thead.offsetHeight;
        if (top < this.wrap.scrollTop || tr.offsetTop + tr.offsetHeight > this.wrap.scrollTop + this.wrap.clientHeight) this.wrap.scrollTop = Math.max(0, top);
      }
    }
    this.lastSelection = selection;
    this.parent.dataset.rows = String(iterations.length);
    this.parent.dataset.initial = String(!!initial);
  }

  // The tab was shown: the latest row in view when following the live iterate, else the picked one.
  reveal(selection) {
    if (selection === 'live') {
      this.wrap.scrollTop = this.wrap.scrollHeight;
      return;
    }
    this.lastSelection = null;
    const tr = this.rows.get(String(selection))?.tr;
    if (tr) this.wrap.scrollTop = Math.max(0, tr.offsetTop - this.thead.offsetHeight - this.wrap.clientHeight / 2);
  }

  // The table as CSV (the shown columns, full precision).
  toCSV() {
    const lines = [this.cols.map((c) => c.csv ?? c.head).join(',')];
    for (const tr of this.tbody.children) {
      lines.push([...tr.children].map((td) => (td.title && !td.title.startsWith('not finite') ? td.title : td.textContent === '–' ? '' : td.textContent)).join(','));
    }
    return `${lines.join('\n')}\n`;
  }
}
