// The lesson panel: the step's markdown, its parameter sliders and its checks.
import { fmt } from './plots.js';

// markdown-it and KaTeX come in their own chunk, fetched in parallel with the first session.
let markdownModule = null;
const loadMarkdown = () => (markdownModule ??= import('./markdown.js'));

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('data-') || k === 'for' || k === 'aria-label') e.setAttribute(k, v);
    else e[k] = v;
  }
  e.append(...children.filter((c) => c != null));
  return e;
}

// Sliders of weights and regularisations span decades: a log scale when the range is positive and
// wide, and "zero, then log" when it starts at 0 (its first step is 0, the rest runs from a small
// floor to max). Other ranges (signed, or narrow) are linear.
function scaleOf(p) {
  const N = 1000;
  const linear = {
    kind: 'linear',
    N,
    toSlider: (v) => (p.max > p.min ? (N * (v - p.min)) / (p.max - p.min) : 0),
    fromSlider: (s) => p.min + ((p.max - p.min) * s) / N,
  };
  if (!(p.min >= 0 && p.max > 0)) return linear;
  if (p.min > 0) {
    if (p.max / p.min < 100) return linear;
    const r = Math.log(p.max / p.min);
    return { kind: 'log', N, toSlider: (v) => (N * Math.log(Math.max(v, p.min) / p.min)) / r, fromSlider: (s) => p.min * Math.exp((r * s) / N) };
  }
  const d = p.default;
  if (d > 0 && p.max / d < 100) return linear;
  const floor = d > 0 ? Math.min(d, p.max * 1e-4) : p.max * 1e-6;
  const r = Math.log(p.max / floor);
  return {
    kind: 'zero-log',
    N,
    toSlider: (v) => (v <= 0 ? 0 : v <= floor ? 1 : 1 + ((N - 1) * Math.log(v / floor)) / r),
    fromSlider: (s) => (s <= 0 ? 0 : floor * Math.exp((r * (s - 1)) / (N - 1))),
  };
}

// Round a slider value to 3 significant digits so the requests carry tidy numbers.
const tidy = (v) => (v === 0 ? 0 : Number(v.toPrecision(3)));

export class LessonPanel {
  constructor({ text, params, checks }, { onParams }) {
    this.textBox = text;
    this.paramsBox = params;
    this.checksBox = checks;
    this.onParams = onParams;
    this.inputs = new Map();
    this.pendingParams = {};
    this.timer = null;
    this.step = null;
  }

  showStep(lesson, step) {
    this.step = step;
    // The lesson's introduction (its text before the first step) heads the first step.
    const intro = step.number === 1 && lesson.intro ? `${lesson.intro}\n\n` : '';
    const token = (this.textToken = (this.textToken ?? 0) + 1);
    this.textBox.dataset.rendered = 'false';
    loadMarkdown()
      .then(({ renderMarkdown }) => {
        if (token !== this.textToken) return;
        this.textBox.innerHTML = renderMarkdown(intro + (step.text ?? ''));
        this.textBox.scrollTop = 0;
        this.textBox.dataset.rendered = 'true';
      })
      .catch((err) => {
        this.textBox.textContent = intro + (step.text ?? '');
        console.warn(`markdown renderer not loaded: ${err.message}`);
      });
    this._buildParams(step.parameters ?? []);
    this.showChecks(null);
  }

  clear(message) {
    this.step = null;
    this.textToken = (this.textToken ?? 0) + 1;
    this.textBox.replaceChildren(el('p', { class: 'hint', text: message ?? '' }));
    this.paramsBox.replaceChildren();
    this.warm = null;
    this.checksBox.replaceChildren();
    this.checksBox.dataset.passed = '';
  }

  _buildParams(parameters) {
    this.inputs.clear();
    clearTimeout(this.timer);
    this.pendingParams = {};
    this.warm = null;
    if (!parameters.length) {
      this.paramsBox.replaceChildren();
      return;
    }
    const rows = parameters.map((p) => {
      const id = `param-${p.name}`;
      if (Array.isArray(p.choices) && p.choices.length) {
        // a choice (e.g. the integrator): a menu; the value sent is the choice's index
        const menu = el('select', { id, class: 'param-choice', 'data-param': p.name, 'aria-label': p.name },
          ...p.choices.map((c, i) => el('option', { value: String(i), text: String(c) })));
        const reset = el('button', { class: 'param-reset', title: `default ${p.choices[p.default] ?? p.default}`, text: '↺' });
        const set = (v, send) => {
          menu.value = String(Math.round(v));
          if (send) this._queue(p.name, Math.round(v));
        };
        menu.addEventListener('change', () => set(Number(menu.value), true));
        reset.addEventListener('click', () => set(p.default, true));
        set(p.default, false);
        this.inputs.set(p.name, { slider: menu, number: menu, set, p });
        return el(
          'div',
          { class: 'param choice', title: `${p.name}: ${p.meaning ?? ''} (one of ${p.choices.join(', ')}; default ${p.choices[p.default] ?? p.default})` },
          el('label', { for: id, title: `${p.name}${p.meaning ? ` — ${p.meaning}` : ''}` }, el('span', { class: 'param-name', text: p.name })),
          menu,
          reset,
        );
      }
      const scale = scaleOf(p);
      const slider = el('input', {
        type: 'range',
        id,
        min: '0',
        max: String(scale.N),
        step: '1',
        'data-param': p.name,
        'aria-label': p.name,
      });
      const number = el('input', {
        type: 'number',
        class: 'param-value',
        min: String(p.min),
        max: String(p.max),
        step: 'any',
        'data-param': p.name,
        'aria-label': `${p.name} value`,
      });
      const reset = el('button', { class: 'param-reset', title: `default ${fmt(p.default)}`, text: '↺' });
      const set = (v, send) => {
        slider.value = String(Math.round(scale.toSlider(v)));
        number.value = String(v);
        if (send) this._queue(p.name, v);
      };
      slider.addEventListener('input', () => set(tidy(scale.fromSlider(Number(slider.value))), true));
      number.addEventListener('change', () => {
        const v = Number(number.value);
        if (!Number.isFinite(v) || v < p.min || v > p.max) {
          number.classList.add('invalid');
          number.title = `${p.name} must lie in [${p.min}, ${p.max}]`;
          return;
        }
        number.classList.remove('invalid');
        number.title = '';
        set(v, true);
      });
      reset.addEventListener('click', () => set(p.default, true));
      set(p.default, false);
      this.inputs.set(p.name, { slider, number, set, p });
      const unit = p.unit ? ` [${p.unit}]` : '';
      return el(
        'div',
        { class: 'param', title: `${p.name}${unit}: ${p.meaning ?? ''} (range ${p.min} … ${p.max}, default ${p.default})` },
        el('label', { for: id, title: `${p.name}${p.meaning ? ` — ${p.meaning}` : ''}` }, el('span', { class: 'param-name', text: p.name }), unit, scale.kind !== 'linear' ? el('small', { text: ' log', title: scale.kind === 'zero-log' ? 'first step 0, then a log scale' : 'log scale' }) : null),
        slider,
        number,
        reset,
      );
    });
    // Where a re-solve after a change starts: the step's default (its `warmStart`), the learner's tick.
    this.warm = el('input', { type: 'checkbox', id: 'warm-start', 'data-testid': 'warm-start', checked: this.step?.warmStart === true });
    const warmBox = el(
      'div',
      { class: 'warm-start', title: `sent as warm_start with every parameter change (this step's default: ${this.step?.warmStart === true ? 'ticked' : 'unticked'})` },
      el('label', { for: 'warm-start' }, this.warm, ' warm start'),
      el('small', { class: 'hint', text: " re-solve from the step's initial guess (unticked) or from the current solution (ticked)" }),
    );
    this.paramsBox.replaceChildren(el('h3', { text: 'Parameters' }), warmBox, ...rows);
  }

  // Whether the next re-solve starts from the current solution (the checkbox; the step's default).
  warmStart() {
    return this.warm ? this.warm.checked : this.step?.warmStart === true;
  }

  // Debounced PATCH: the worker re-solves once the learner stops dragging.
  _queue(name, value) {
    this.pendingParams[name] = value;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      const params = this.pendingParams;
      this.pendingParams = {};
      this.onParams(params, this.warmStart());
    }, 300);
  }

  // Values the server reports (session created, `initial` after a change); an input being
  // dragged or edited keeps the learner's value.
  setValues(params) {
    for (const [name, value] of Object.entries(params ?? {})) {
      const input = this.inputs.get(name);
      if (!input || name in this.pendingParams) continue;
      if (document.activeElement === input.slider || document.activeElement === input.number) continue;
      if (Number.isFinite(value)) input.set(value, false);
    }
  }

  values() {
    const out = {};
    for (const [name, { number }] of this.inputs) out[name] = Number(number.value);
    return out;
  }

  // checks: a `checks` event, or null for "not run yet" (the step's declared checks)
  showChecks(checks) {
    const declared = this.step?.checks ?? [];
    const head = el('h3', { text: 'Checks' });
    if (!checks) {
      this.checksBox.dataset.passed = '';
      const items = declared.map((c) => {
        const show = (v) =>
          Array.isArray(v) ? `[${v.map(show).join(', ')}]` : v && typeof v === 'object' ? Object.entries(v).map(([k, x]) => `${k} ${show(x)}`).join(' ') : String(v);
        const args = Object.entries(c.args ?? {})
          .map(([k, v]) => `${k} ${show(v)}`)
          .join(', ');
        return el('li', { class: 'check pending', 'data-kind': c.kind }, el('span', { class: 'mark', text: '…' }), el('span', { text: `${c.kind}${args ? ` (${args})` : ''}` }));
      });
      if (!declared.length) {
        this.checksBox.replaceChildren();
        return;
      }
      this.checksBox.replaceChildren(head, el('ul', {}, ...items), el('p', { class: 'hint', text: 'Checked when a run ends.' }), ...this._figures(null));
      return;
    }
    if (!checks.results?.length && !declared.length) {
      this.checksBox.replaceChildren();
      this.checksBox.dataset.passed = '';
      return;
    }
    this.checksBox.dataset.passed = String(!!checks.passed);
    const items = (checks.results ?? []).map((r) =>
      el(
        'li',
        { class: `check ${r.passed ? 'pass' : 'fail'}`, 'data-kind': r.kind, title: r.measured !== undefined ? `measured ${r.measured === null ? 'NaN (not finite)' : r.measured}` : '' },
        el('span', { class: 'mark', text: r.passed ? '✓' : '✗' }),
        el('span', {}, el('b', { text: r.kind }), r.detail ? ` — ${r.detail}` : ''),
      ),
    );
    this.checksBox.replaceChildren(
      head,
      el('ul', {}, ...items),
      el('p', { class: checks.passed ? 'ok' : 'error', text: `${checks.passed ? 'all passed' : 'not all passed'} (at iteration ${checks.iteration})` }),
      ...this._figures(checks.figures),
    );
  }

  // The figures the step's text quotes (GET /api/lessons/{id} steps[].figures) and, once a run has
  // ended, as the `checks` event measured them: name, the text's value, the measured value, ✓/✗.
  // A figure measured at other parameter values than the session's (`applies` false) is listed
  // greyed with the values to set. Nothing when neither the step nor the event has figures.
  _figures(measured) {
    const declared = Array.isArray(this.step?.figures) ? this.step.figures : [];
    const list = Array.isArray(measured) ? measured : null;
    if (!list && !declared.length) return [];
    const byName = new Map(declared.map((f) => [f.name, f]));
    const current = this.values();
    const defaults = Object.fromEntries((this.step?.parameters ?? []).map((p) => [p.name, p.default]));
    // the parameter values a figure is measured at, and which of them differ from the session's
    const needed = (f) => {
      const at = { ...defaults, ...(f.params ?? {}) };
      return Object.entries(at).filter(([k, v]) => Number.isFinite(current[k]) && Math.abs(current[k] - v) > 1e-12 * Math.max(1, Math.abs(v)));
    };
    const rows = (list ?? declared).map((f) => {
      const d = byName.get(f.name) ?? {};
      const applies = list ? f.applies !== false : !needed(f).length;
      return { f, d, applies, measuredValue: list ? f.measured : undefined };
    });
    const row = ({ f, d, applies, measuredValue }) => {
      const state = !list ? 'pending' : !applies ? 'na' : f.passed ? 'pass' : 'fail';
      const textCell = el('td', { class: 'figure-text', title: `the text says ${d.text ?? f.text ?? ''} (${fmt(f.expected ?? d.value)}${(f.tolerance ?? d.tolerance) != null ? ` ± ${fmt(f.tolerance ?? d.tolerance)}` : ''})` });
      const text = d.text ?? f.text ?? (f.expected ?? d.value);
      textCell.textContent = String(text ?? '');
      loadMarkdown().then(({ renderFigureText }) => {
        const html = renderFigureText?.(text);
        if (html) textCell.innerHTML = html;
      }).catch(() => {});
      const named = (k, v) => (this.step?.parameters ?? []).find((q) => q.name === k)?.choices?.[v] ?? fmt(v);
      const set = needed(f).map(([k, v]) => `${k} = ${named(k, v)}`).join(', ');
      const measuredText = !list ? '–' : !applies ? (set ? `set ${set} to measure` : 'measured at other parameter values') : measuredValue === null ? 'NaN' : fmt(measuredValue);
      return el(
        'tr',
        { class: `figure ${state}`, 'data-name': f.name, 'data-applies': String(applies), title: f.detail ?? (d.measure ? `measure: ${d.measure}` : '') },
        el('td', { class: 'mark', text: state === 'pass' ? '✓' : state === 'fail' ? '✗' : state === 'na' ? '·' : '…' }),
        el('td', { class: 'figure-name', text: f.name }),
        textCell,
        el('td', { class: 'figure-measured', text: measuredText }),
      );
    };
    const applicable = rows.filter((r) => r.applies);
    const others = rows.filter((r) => !r.applies);
    const head = el('tr', {}, el('th'), el('th', { text: 'figure' }), el('th', { text: 'text' }), el('th', { text: 'measured' }));
    const out = [el('h3', { class: 'figures-head', text: 'Figures of the text' })];
    out.push(el('table', { class: 'figures', 'data-testid': 'figures' }, el('thead', {}, head), el('tbody', {}, ...applicable.map(row))));
    if (!list) out.push(el('p', { class: 'hint', text: 'Measured when a run ends.' }));
    else {
      const passed = applicable.filter((r) => r.f.passed).length;
      out.push(el('p', { class: passed === applicable.length ? 'ok' : 'error', text: `${passed} of ${applicable.length} figure(s) as the text says` }));
    }
    if (others.length) {
      out.push(el('details', { class: 'figures-other', open: true },
        el('summary', { text: `${others.length} more measured at other parameter values (the text's "try next")` }),
        el('table', { class: 'figures na' }, el('tbody', {}, ...others.map(row)))));
    }
    return out;
  }
}
