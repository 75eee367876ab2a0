// Compare mode: a second session B of the current lesson step beside the shown session A, with
// parameter values the learner picks (or a lesson step's `view: {panel: "compare", params}`).
// B is an ordinary session of the API (POST /api/sessions, its own event stream, DELETE when
// compare closes); this module folds B's events into what the compare views need (its model,
// initial iterate, iterations with their trajectories, state, checks, solve time), names the
// parameters that differ between A and B, and draws the compare panel: B's form, "Run both", the
// summary of both sessions and the legend over the 3D view.
import { api, sessionPath } from './api.js';
import { EventStream } from './session.js';
import { fmt, num } from './plots.js';

// B keeps the trajectories of its iterations within this budget (the oldest lose theirs first,
// the newest always keeps its own): the compare view shows one of them at a time.
const MAX_B_ITERATION_BYTES = 64e6;
const trajectoryBytes = (tr) => (tr?.packed ? [tr.t, tr.q, tr.v, tr.u, tr.placements, tr.com, tr.momentum, ...Object.values(tr.frames)].reduce((n, a) => n + (a?.byteLength ?? 0), 0) : 0);

export const ENDED = ['converged', 'stopped', 'failed', 'diverged'];

// The solver's time while running, from the server's stamps (µs) of the `status` events: summed
// over the stretches between `running` and the next other state (a pause does not count).
export class RunClock {
  constructor() {
    this.reset();
  }

  reset() {
    this.total = 0;
    this.since = null;
    this.runs = 0;
  }

  status(data) {
    const stamp = Number(data?.stamp);
    if (!Number.isFinite(stamp)) return;
    if (data.state === 'running') {
      if (this.since == null) {
        this.since = stamp;
        this.runs++;
      }
    } else if (this.since != null) {
      this.total += Math.max(0, stamp - this.since);
      this.since = null;
    }
  }

  // seconds, or null before any run
  seconds() {
    return this.runs ? this.total / 1e6 : null;
  }
}

// A value as the learner reads it: a choice's name, a number with 4 significant digits.
export function valueText(p, v) {
  if (Array.isArray(p?.choices)) return String(p.choices[Math.round(v)] ?? v);
  return fmt(v);
}

// A choice named instead of indexed (`{"integrator": "rk4"}`) becomes its index, as the API's
// events report it; anything else must be a finite number.
function paramValue(p, v) {
  if (typeof v === 'string' && Array.isArray(p?.choices)) {
    const i = p.choices.indexOf(v);
    return i >= 0 ? i : null;
  }
  const x = Number(v);
  return Number.isFinite(x) ? x : null;
}

const differs = (x, y) => Number.isFinite(x) && Number.isFinite(y) ? Math.abs(x - y) > 1e-12 * Math.max(1, Math.abs(x), Math.abs(y)) : x !== y;

// The step's defaults overridden by `over` (names → numbers, or a choice's name).
export function stepParams(step, over = {}) {
  const out = {};
  for (const p of step?.parameters ?? []) {
    const v = p.name in (over ?? {}) ? paramValue(p, over[p.name]) : null;
    out[p.name] = v ?? p.default;
  }
  return out;
}

// What tells A and B apart: "integrator = euler" and "integrator = rk4" (every parameter whose
// values differ, in the step's order), or that they have the same values.
export function describeDiff(step, a, b) {
  const params = step?.parameters ?? [];
  const names = params.filter((p) => a && b && differs(Number(a[p.name]), Number(b[p.name]))).map((p) => p.name);
  const text = (values) => names.map((n) => `${n} = ${valueText(params.find((p) => p.name === n), Number(values[n]))}`).join(', ');
  if (!a || !b) return { names: [], a: '', b: '' };
  if (!names.length) return { names, a: 'the same parameters as B', b: 'the same parameters as A' };
  return { names, a: text(a), b: text(b) };
}

// Session B: created, streamed and folded like A (without the inspectors' data: no backward
// passes, no trial trajectories, no Box2D; its `outer` rounds are kept for the plots).
export class CompareSession {
  constructor(body, { onChange, onGone }) {
    this.body = body;
    this.onChange = onChange;
    this.onGone = onGone;
    this.session = null;
    this.stream = null;
    this.closed = false;
    this.connection = 'closed';
    this.clock = new RunClock();
    this.fresh();
  }

  fresh() {
    this.model = null;
    this.initial = null;
    this.iterations = [];
    this.outers = [];
    this.iterationBytes = 0;
    this.lastStop = null;
    this.state = 'none';
    this.pending = 'backward';
    this.message = '';
    this.checks = null;
    this.error = null;
    this.lastBackward = -1;
    this.clock.reset();
  }

  get id() {
    return this.session?.id ?? null;
  }

  get params() {
    return this.initial?.params ?? this.session?.params ?? this.body.params ?? {};
  }

  async open() {
    let created;
    try {
      created = await api('POST', '/api/sessions', this.body);
    } catch (err) {
      this.error = `${err.message}${err.field ? ` (${err.field})` : ''}`;
      this.state = 'error';
      this.onChange();
      throw err;
    }
    if (this.closed) {
      api('DELETE', sessionPath(created.id)).catch(() => {});
      return null;
    }
    this.session = created;
    this.state = created.state ?? 'idle';
    this.stream = new EventStream(created.id, {
      onEvent: (type, data) => this.fold(type, data),
      onState: (state) => {
        this.connection = state;
        this.onChange();
      },
      onGone: () => {
        this.state = 'gone';
        this.onChange();
        this.onGone?.();
      },
    });
    this.onChange();
    return created;
  }

  fold(type, data) {
    switch (type) {
      case 'model':
        this.model = data;
        break;
      case 'initial':
        // the phases again (a parameter can change the gait or μ): B's model follows, as A's does
        if (this.model && Array.isArray(data.phases)) this.model.phases = data.phases;
        this.initial = data;
        this.iterations = [];
        this.outers = [];
        this.lastStop = null;
        this.iterationBytes = 0;
        this.checks = null;
        this.pending = 'backward';
        this.lastBackward = -1;
        this.clock.reset();
        break;
      case 'backward':
        this.pending = 'forward';
        this.lastBackward = Math.max(this.lastBackward, data.iteration);
        this.lastStop = { iteration: data.iteration, stop: data.stop }; // for the next `outer`
        return; // nothing else of it is drawn
      case 'outer': {
        // the single formulation's outer round (as A's: with the stop whose test passed)
        const outer = { ...data, stopBefore: this.lastStop?.iteration === data.iteration ? this.lastStop.stop : null };
        const at = this.outers.findIndex((o) => o.round === data.round && o.iteration === data.iteration);
        if (at >= 0) this.outers[at] = outer;
        else this.outers.push(outer);
        break;
      }
      case 'trial':
        data.trajectory = null; // B's trials are not drawn
        return;
      case 'iteration': {
        const at = this.iterations.findIndex((it) => it.iteration === data.iteration);
        if (at >= 0) this.iterations[at] = data;
        else this.iterations.push(data);
        this.iterationBytes += trajectoryBytes(data.trajectory);
        for (const old of this.iterations) {
          if (this.iterationBytes <= MAX_B_ITERATION_BYTES || old === data) break;
          if (!old.trajectory) continue;
          this.iterationBytes -= trajectoryBytes(old.trajectory);
          old.trajectory = null;
        }
        this.pending = 'backward';
        break;
      }
      case 'status':
        this.state = data.state;
        if (data.pending) this.pending = data.pending;
        this.message = data.message ?? '';
        this.clock.status(data);
        break;
      case 'checks':
        this.checks = data;
        break;
      default:
        return;
    }
    this.onChange(type);
  }

  // The iterate to show beside A's: A's selection ('live', 'initial' or an iteration number),
  // B's own iterate of that number when it has it, else its latest.
  trajectory(selection) {
    if (selection === 'initial') return this.initial?.trajectory ?? null;
    if (typeof selection === 'number' && this.iterations.length) {
      const last = this.iterations.at(-1).iteration;
      const it = this.iterations.find((x) => x.iteration === Math.min(selection, last));
      if (it?.trajectory) return it.trajectory;
    }
    for (let i = this.iterations.length - 1; i >= 0; i--) if (this.iterations[i].trajectory) return this.iterations[i].trajectory;
    return this.initial?.trajectory ?? null;
  }

  async command(cmd) {
    if (!this.session || this.closed) return;
    await api('POST', sessionPath(this.session.id, cmd));
  }

  // The run speed (POST …/speed {rate}), A's, so that both run alike.
  async setRate(r) {
    if (!this.session || this.closed) return;
    await api('POST', sessionPath(this.session.id, 'speed'), { rate: r });
  }

  ack() {
    this.stream?.ack();
  }

  // Ends B: its stream, and the session on the server (keepalive: as the page goes away).
  close(keepalive = false) {
    this.closed = true;
    this.stream?.close();
    this.stream = null;
    const id = this.session?.id;
    if (!id) return Promise.resolve();
    return api('DELETE', sessionPath(id), undefined, { keepalive }).catch(() => {});
  }
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v == null) continue;
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('data-') || k === 'for' || k.startsWith('aria-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  e.append(...children.filter((c) => c != null));
  return e;
}

// The compare panel (over the 3D view's top right): B's parameters, Run both / Pause both, Close,
// and the summary of A and B; the legend over the view's top left.
export class CompareView {
  constructor({ panel, details, form, summary, legend, run, close }, { onParams, onRun, onClose }) {
    this.panel = panel;
    this.details = details;
    this.form = form;
    this.summaryBox = summary;
    this.legendBox = legend;
    this.runButton = run;
    this.onParams = onParams;
    this.inputs = new Map();
    this.step = null;
    run.addEventListener('click', () => {
      // the runs are what to look at now: the form folds away (its summary opens it again)
      if (this.details && run.dataset.action === 'run') this.details.open = false;
      onRun();
    });
    close.addEventListener('click', () => onClose());
    form.addEventListener('submit', (e) => e.preventDefault());
  }

  show(step, values) {
    this.step = step;
    this.panel.hidden = false;
    this.legendBox.hidden = false;
    if (this.details) this.details.open = true;
    this._buildForm(step?.parameters ?? [], values);
  }

  hide() {
    this.panel.hidden = true;
    this.legendBox.hidden = true;
    this.legendBox.replaceChildren();
    this.summaryBox.replaceChildren();
    this.form.replaceChildren();
    this.inputs.clear();
    this.step = null;
  }

  _buildForm(parameters, values) {
    this.inputs.clear();
    const rows = parameters.map((p) => {
      const id = `compare-param-${p.name}`;
      const v = values?.[p.name] ?? p.default;
      let input;
      if (Array.isArray(p.choices) && p.choices.length) {
        input = el('select', { id, 'data-param': p.name, 'aria-label': `B: ${p.name}` },
          ...p.choices.map((c, i) => el('option', { value: String(i), text: String(c) })));
        input.value = String(Math.round(v));
      } else {
        input = el('input', { type: 'number', id, min: String(p.min), max: String(p.max), step: 'any', 'data-param': p.name, 'aria-label': `B: ${p.name}` });
        input.value = String(v);
      }
      input.addEventListener('change', () => {
        const parsed = this._read(p, input);
        if (parsed == null) return;
        this.onParams(this.values());
      });
      this.inputs.set(p.name, { input, p });
      const unit = p.unit ? ` [${p.unit}]` : '';
      return el('label', { for: id, class: 'compare-param', title: `${p.name}${unit}${p.meaning ? ` — ${p.meaning}` : ''}${p.choices ? '' : ` (range ${p.min} … ${p.max})`}` },
        el('span', { class: 'param-name', text: p.name }), input);
    });
    this.form.replaceChildren(
      el('legend', { text: rows.length ? "B's parameters (A's values to start with)" : 'This step has no parameters: B is the same problem' }),
      ...rows,
    );
  }

  _read(p, input) {
    const v = Number(input.value);
    const ok = Array.isArray(p.choices) ? Number.isInteger(v) && v >= 0 && v < p.choices.length : Number.isFinite(v) && v >= p.min && v <= p.max;
    input.classList.toggle('invalid', !ok);
    input.title = ok ? '' : `${p.name} must lie in [${p.min}, ${p.max}]`;
    return ok ? v : null;
  }

  // B's values as the form holds them (null when one of them is invalid).
  values() {
    const out = {};
    for (const [name, { input, p }] of this.inputs) {
      const v = this._read(p, input);
      if (v == null) return null;
      out[name] = v;
    }
    return out;
  }

  setValues(values) {
    for (const [name, { input }] of this.inputs) {
      if (document.activeElement === input || !(name in (values ?? {}))) continue;
      input.value = String(values[name]);
      input.classList.remove('invalid');
    }
  }

  // rows: [{session: 'A'|'B', id, state, iterations, cost, converged, seconds, checks (passed or
  // null), params (text), message}]
  render({ rows, diff, drawnB, running, busy }) {
    this.runButton.textContent = running ? 'Pause both' : 'Run both';
    this.runButton.title = running
      ? 'Pause A and B'
      : 'Run A and B (a session whose run has ended is reset to its initial guess first)';
    this.runButton.disabled = !!busy;
    this.runButton.dataset.action = running ? 'pause' : 'run';
    const head = el('tr', {}, ...[['', ''], ['', ''], ['state', ''], ['iter.', 'iterations (the API\'s count: the iteration events of the run)'], ['cost', 'the cost of the latest iterate'], ['time', "the solver's time while running (the server's stamps)"]]
      .map(([h, title]) => el('th', { text: h, title })));
    const body = rows.map((r) => el('tr', {
      class: `compare-row session-${r.session.toLowerCase()}`,
      'data-session': r.session,
      'data-session-id': r.id ?? '',
      'data-state': r.state,
      'data-iterations': String(r.iterations),
      'data-converged': String(r.converged),
      'data-cost': r.cost == null ? '' : String(r.cost),
      'data-seconds': r.seconds == null ? '' : String(r.seconds),
      'data-checks': r.checks == null ? '' : String(r.checks),
      title: `${r.session} = ${r.id ?? 'no session yet'}: ${r.params || 'no parameters'}${r.message ? ` — ${r.message}` : ''}${r.checks == null ? '' : r.checks ? ' — checks passed' : ' — checks not all passed'}`,
    },
    el('td', { class: 'compare-swatch', text: r.session === 'A' ? '━' : '┅' }),
    el('td', { class: 'compare-name', text: r.session }),
    el('td', { class: `compare-state state-${r.state}`, text: r.converged ? 'converged ✓' : r.state }),
    el('td', { text: String(r.iterations) }),
    el('td', { text: r.cost == null ? '–' : num(r.cost) }),
    el('td', { text: r.seconds == null ? '–' : r.seconds < 1 ? `${fmt(r.seconds * 1000)} ms` : `${fmt(r.seconds)} s` })));
    this.summaryBox.replaceChildren(el('thead', {}, head), el('tbody', {}, ...body));
    this.summaryBox.dataset.rows = String(rows.length);

    const line = (session, text, extra) => el('div', { class: `compare-legend-row session-${session.toLowerCase()}`, 'data-session': session, ...extra },
      el('span', { class: 'legend-swatch', text: session === 'A' ? '■' : '▨' }),
      el('span', { text: ` ${session}: ${text || '…'}` }));
    this.legendBox.replaceChildren(
      line('A', diff.a, { title: 'Session A: the robot in its own colours, solid lines in the plots' }),
      line('B', diff.b, { title: "Session B: the teal, see-through robot, dashed lines in the plots", 'data-drawn': String(!!drawnB) }),
    );
    this.legendBox.dataset.differ = diff.names.join(',');
  }
}
