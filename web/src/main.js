// The viewer: lesson picker and panel, one session at a time, its event stream folded into a
// state, and the views (3D scene, playback, iteration timeline, plots, inspectors) drawn from it.
// Compare mode adds a second session B of the same step (compare.js): its robot beside ours, its
// series in the plots, a summary of both. Everything shown comes from sandbox/API.md: the browser
// computes no kinematics.
import 'katex/dist/katex.min.css';
import 'uplot/dist/uPlot.min.css';
import './style.css';

import { api, sessionPath, withToken } from './api.js';
import { EventStream } from './session.js';
import { SceneView, knotAt } from './scene.js';
import { DeviationPlots, SolverPlots, TrajectoryPlots, chartsToPNG, coordinateNames, fmt, lengthText, num } from './plots.js';
import { IterationTable } from './table.js';
import { BackwardInspector, ForwardInspector, KktInspector } from './inspector.js';
import { LessonPanel } from './lesson.js';
import { CompareSession, CompareView, ENDED, RunClock, describeDiff, stepParams, valueText } from './compare.js';

performance.mark('mcop:modules-evaluated');
const $ = (sel) => document.querySelector(sel);
const perf = { firstModelDrawn: null, modelReceived: null, lessonsLoaded: null, frames: 0, rafTicks: 0, batches: 0, events: 0, maxFlushMs: 0, maxRenderMs: 0, parts: {} };

// ---- state --------------------------------------------------------------------------------
const S = {
  lessons: [],
  lessonErrors: [],
  lesson: null, // GET /api/lessons/{id}
  stepNumber: 1,
  session: null, // POST /api/sessions answer
  model: null,
  initial: null,
  iterations: [], // `iteration` events in order
  backwards: new Map(), // iteration → `backward` event
  trials: new Map(), // iteration → `trial` events
  outers: [], // `outer` events in order (the single formulation's outer rounds), each with stopBefore
  checks: null,
  sessionState: 'none',
  pending: 'backward',
  statusMessage: '',
  connection: 'closed',
  lastEvent: null,
  eventCounts: {},
  selection: 'live', // 'live' | 'initial' | iteration number
  epoch: 0, // bumped by every `initial` (reset, params): the history starts again
  box2d: freshBox2D(), // the Box2D overlay of the session
  queued: null, // {waiting, workers} while the session waits for a solver of the server (`queue` events)
  goals: [], // the model's goals, then the latest `initial` event's (a parameter can move a target)
  previous: null, // the previous run's last iterate: {trajectory, label, params, iterations}
};

// The Box2D overlay: whether the session can have it (its summary's box2dAvailable), whether it is
// on, and the `box2d` events by the iterate they replay ('initial' or an iteration number).
const MAX_BOX2D_REPLAYS = 16;
function freshBox2D() {
  return { available: null, unavailable: '', enabled: false, replays: new Map(), latest: null };
}

// The learner's choice, kept across lesson steps and sessions of the page (and reloads of the tab).
const BOX2D_KEY = 'mcop.box2d';
const box2dPref = { wanted: false, mode: 'closed_loop' };
try {
  Object.assign(box2dPref, JSON.parse(sessionStorage.getItem(BOX2D_KEY) ?? '{}'));
} catch {
  // no storage (or a bad entry): the defaults
}
if (!['closed_loop', 'open_loop'].includes(box2dPref.mode)) box2dPref.mode = 'closed_loop';
box2dPref.wanted = box2dPref.wanted === true;
function saveBox2DPref() {
  try {
    sessionStorage.setItem(BOX2D_KEY, JSON.stringify(box2dPref));
  } catch {
    // remembered for this page only
  }
}
const BOX2D_MODES = { closed_loop: 'closed loop', open_loop: 'open loop' };

// Trial events that still hold a trajectory (the oldest lose theirs first).
const MAX_TRIAL_TRAJECTORIES = 64;
// … and at most this many bytes of them (a 1000-knot humanoid's trajectory is ~1 MB packed)
const MAX_TRIAL_BYTES = 48e6;
// … and the iterations' trajectories at most this many (the server's log keeps 96 MiB of both)
const MAX_ITERATION_BYTES = 160e6;
let iterationBytes = 0;
let trialTrajectories = [];
let trialBytes = 0;
const trajectoryBytes = (tr) => (tr?.packed ? [tr.t, tr.q, tr.v, tr.u, tr.placements, tr.com, tr.momentum, ...Object.values(tr.frames)].reduce((n, a) => n + (a?.byteLength ?? 0), 0) : 0);

function freshSessionState() {
  trialTrajectories = [];
  trialBytes = 0;
  iterationBytes = 0;
  S.model = null;
  S.initial = null;
  S.iterations = [];
  S.backwards = new Map();
  S.trials = new Map();
  S.outers = [];
  S.checks = null;
  S.sessionState = 'none';
  S.pending = 'backward';
  S.statusMessage = '';
  S.lastEvent = null;
  S.eventCounts = {};
  S.selection = 'live';
  S.box2d = freshBox2D();
  S.queued = null;
  S.goals = [];
  S.previous = null;
  clockA.reset();
}
// The solver's time of A's runs (from the `status` events' stamps), for the compare summary.
const clockA = new RunClock();

// ---- views --------------------------------------------------------------------------------
const scene = new SceneView($('#view'));
scene.onFirstModelDrawn = () => {
  if (perf.firstModelDrawn == null) perf.firstModelDrawn = performance.now();
};
performance.mark('mcop:scene-created');
const solverPlots = new SolverPlots($('#plots-solver'));
const playback = { t: 0, playing: false, speed: 1, loop: true, last: null, duration: 0 };
const trajPlots = new TrajectoryPlots($('#plots-trajectory'), () => (S.model ? playback.t : null));
const box2dPlots = new DeviationPlots($('#plots-box2d'), () => (S.model ? playback.t : null));
const iterTable = new IterationTable($('#plots-table'), { onSelect: (key) => select(key) });
const lessonPanel = new LessonPanel(
  { text: $('#lesson-text'), params: $('#params'), checks: $('#checks') },
  { onParams: (params, warm) => patchParams(params, warm) },
);
const backwardInspector = new BackwardInspector($('#backward-inspector'), {
  fetchIteration: (n, k) => api('GET', sessionPath(S.session.id, `iterations/${n}?knot=${k}`)),
  onKnot: (k) => {
    // Show the robot at the inspected knot; the KKT panel follows the selection.
    const traj = shownTrajectory();
    const t = traj?.t?.[k];
    if (Number.isFinite(t)) setTime(t);
    heatmapKnot = null;
    kktInspector.setKnot(k);
  },
});
const forwardInspector = new ForwardInspector($('#forward-inspector'));
// The KKT system of the selected knot (GET …/kkt?knot=K), at the session's current iterate.
const kktInspector = new KktInspector($('#kkt-inspector'), {
  fetchKkt: (k) => api('GET', sessionPath(S.session.id, `kkt?knot=${k}`)),
  onKnot: (k) => selectKnot(k),
});

const dirty = new Set();
const mark = (...what) => what.forEach((w) => dirty.add(w));

// Compare mode: session B of the same lesson step (compare.js), drawn beside A.
const compare = { active: false, b: null, step: null, ready: Promise.resolve(), creating: false, note: '' };
const compareView = new CompareView(
  { panel: $('#compare-panel'), details: $('#compare-details'), form: $('#compare-form'), summary: $('#compare-summary'), legend: $('#compare-legend'), run: $('#compare-run'), close: $('#compare-close') },
  { onParams: (values) => applyB(values), onRun: () => runBoth(), onClose: () => closeCompare() },
);
// The plots' captions in compare mode: which line is which session.
const compareCaptions = ['#plots-solver', '#plots-trajectory'].map((sel) => {
  const p = document.createElement('p');
  p.className = 'plot-caption compare-caption';
  p.dataset.testid = 'compare-plot-legend';
  p.hidden = true;
  $(sel).prepend(p);
  return p;
});

// ---- messages -----------------------------------------------------------------------------
let messageTimer = null;
function showMessage(text, kind = 'info', ms = 6000) {
  const box = $('#message');
  box.textContent = text;
  box.dataset.kind = kind;
  box.hidden = false;
  clearTimeout(messageTimer);
  if (ms) messageTimer = setTimeout(() => (box.hidden = true), ms);
}
$('#message').addEventListener('click', () => ($('#message').hidden = true));

// ---- lessons ------------------------------------------------------------------------------
function parseHash() {
  const h = new URLSearchParams(location.hash.slice(1));
  return { lesson: h.get('lesson'), step: Number(h.get('step')) || 1 };
}

async function loadLessons() {
  // index.html started GET /api/lessons before the bundle ran; use that answer once.
  const early = window.__mcopLessons ?? null;
  window.__mcopLessons = null;
  const data = await api('GET', '/api/lessons', undefined, {}, early);
  S.lessons = data.lessons ?? [];
  S.lessonErrors = data.errors ?? [];
  perf.lessonsLoaded = performance.now();
  const select = $('#lesson-select');
  const own = document.createElement('option');
  own.value = PROBLEM_OPTION;
  own.textContent = '✎ a problem of your own (YAML)…';
  select.replaceChildren(
    ...S.lessons.map((l) => {
      const o = document.createElement('option');
      o.value = l.id;
      o.textContent = `${l.id} — ${l.title}`;
      o.title = l.summary ?? '';
      return o;
    }),
    ...lessonErrorOptions(S.lessonErrors),
    own,
  );
  showLessonErrors(S.lessonErrors);
  if (!S.lessons.length) {
    lessonPanel.clear('No lessons found (is the server started with --lessons DIR?).');
    return;
  }
  const wanted = parseHash();
  const first = S.lessons.find((l) => l.id === wanted.lesson) ?? S.lessons[0];
  select.value = first.id;
  await openLesson(first.id, first.id === wanted.lesson ? wanted.step : 1);
}

// Lessons that failed to load (GET /api/lessons → errors: file, key, line, message): disabled
// entries of the picker and a warning above the lesson text, so that a lecturer sees them here.
function lessonErrorText(e) {
  const parts = String(e.file ?? '').split(/[\\/]/).filter(Boolean);
  const folder = parts.length > 1 ? parts[parts.length - 2] : '';
  const file = parts[parts.length - 1] ?? '';
  const where = [file, e.key].filter(Boolean).join(' ');
  const line = Number.isFinite(e.line) && e.line > 0 ? ` (line ${e.line})` : '';
  return { folder, text: `${folder ? `${folder}: ` : ''}${where}${where ? ': ' : ''}${e.message ?? 'did not load'}${line}` };
}

function lessonErrorOptions(errors) {
  if (!errors.length) return [];
  const group = document.createElement('optgroup');
  group.label = `did not load (${errors.length})`;
  for (const e of errors) {
    const o = document.createElement('option');
    const { folder, text } = lessonErrorText(e);
    o.value = `__error__${folder}`;
    o.disabled = true;
    o.dataset.error = 'true';
    o.textContent = `⚠ ${text}`;
    o.title = `${e.file ?? ''}${e.line ? `:${e.line}` : ''} — ${e.message ?? ''}`;
    group.append(o);
  }
  return [group];
}

function showLessonErrors(errors) {
  const box = $('#lesson-errors');
  box.hidden = !errors.length;
  box.dataset.count = String(errors.length);
  if (!errors.length) {
    box.replaceChildren();
    return;
  }
  const head = document.createElement('b');
  head.textContent = `⚠ ${errors.length} lesson${errors.length > 1 ? 's' : ''} did not load (the others did):`;
  const list = document.createElement('ul');
  for (const e of errors) {
    const li = document.createElement('li');
    li.textContent = lessonErrorText(e).text;
    li.title = e.file ?? '';
    list.append(li);
  }
  const close = document.createElement('button');
  close.className = 'close';
  close.textContent = '×';
  close.title = 'Hide (the picker still lists them)';
  close.addEventListener('click', () => (box.hidden = true));
  box.replaceChildren(close, head, list);
}

const lessonCache = new Map();
function getLesson(id) {
  if (!lessonCache.has(id)) {
    const p = api('GET', `/api/lessons/${encodeURIComponent(id)}`);
    p.catch(() => lessonCache.delete(id));
    lessonCache.set(id, p);
  }
  return lessonCache.get(id);
}

// A lesson step: its session is opened at once, in parallel with fetching the lesson's text.
let openToken = 0;
async function openLesson(id, stepNumber = 1, params = undefined) {
  const token = ++openToken;
  closeCompare(); // B was of the step before (a step's view may open it again below)
  const listed = S.lessons.find((l) => l.id === id);
  const count = Math.max(1, Number(listed?.steps) || 1);
  stepNumber = Math.min(Math.max(Math.round(stepNumber) || 1, 1), count);
  S.stepNumber = stepNumber;
  $('#lesson-select').value = id;
  history.replaceState(null, '', `#lesson=${encodeURIComponent(id)}&step=${stepNumber}`);
  const lessonP = getLesson(id);
  const sessionP = openSession(params ? { lesson: id, step: stepNumber, params } : { lesson: id, step: stepNumber }, token);
  let lesson;
  try {
    lesson = await lessonP;
  } catch (err) {
    showMessage(`lesson ${id}: ${err.message}`, 'error');
    return;
  }
  if (token !== openToken) return;
  const steps = lesson.steps ?? [];
  const step = steps.find((s) => s.number === stepNumber) ?? steps[stepNumber - 1];
  S.lesson = lesson;
  mark('buttons'); // the Compare button wants the step
  if (!step) {
    lessonPanel.clear(`Lesson ${id} has no step ${stepNumber}.`);
    updateStepNav();
    return;
  }
  lessonPanel.showStep(lesson, step);
  lessonPanel.setValues(S.initial?.params ?? S.session?.params);
  applyStepView(step);
  if (S.checks) lessonPanel.showChecks(S.checks);
  updateStepNav();
  await sessionP;
}

// A problem written in the browser (the schema of `sandbox solve`): no narrative, parameters or checks.
async function openProblem(yaml) {
  const token = ++openToken;
  closeCompare();
  S.lesson = { id: 'inline', title: 'your problem', steps: [] };
  S.stepNumber = 1;
  history.replaceState(null, '', '#problem');
  $('#lesson-select').value = PROBLEM_OPTION;
  lessonPanel.clear('A problem written in the browser: no lesson text, parameters or checks. Run it, step it, inspect it.');
  updateStepNav();
  return openSession({ problem: yaml }, token);
}

// Drag handles between the lesson panel, the 3D view and the plots panel (--left, --right).
for (const [sel, prop, sign] of [['#resize-left', '--left', 1], ['#resize-right', '--right', -1]]) {
  const handle = $(sel);
  handle.addEventListener('pointerdown', (e) => {
    e.preventDefault();
    handle.setPointerCapture(e.pointerId);
    handle.classList.add('dragging');
    const x0 = e.clientX;
    const w0 = parseFloat(getComputedStyle(document.documentElement).getPropertyValue(prop)) || 330;
    const move = (ev) => {
      const w = Math.min(Math.max(w0 + sign * (ev.clientX - x0), 200), window.innerWidth * 0.6);
      document.documentElement.style.setProperty(prop, `${Math.round(w)}px`);
    };
    const up = () => {
      handle.classList.remove('dragging');
      handle.removeEventListener('pointermove', move);
      handle.removeEventListener('pointerup', up);
      mark('plots', 'trajplots');
    };
    handle.addEventListener('pointermove', move);
    handle.addEventListener('pointerup', up);
  });
}
// The inspectors' top edge sets --bottom (150 px to 70 % of the window): room for the matrices.
{
  const handle = $('#resize-bottom');
  handle.addEventListener('pointerdown', (e) => {
    e.preventDefault();
    handle.setPointerCapture(e.pointerId);
    handle.classList.add('dragging');
    const y0 = e.clientY;
    const h0 = $('#inspectors').getBoundingClientRect().height;
    const move = (ev) => {
      const h = Math.min(Math.max(h0 - (ev.clientY - y0), 150), window.innerHeight * 0.7);
      document.documentElement.style.setProperty('--bottom', `${Math.round(h)}px`);
    };
    const up = () => {
      handle.classList.remove('dragging');
      handle.removeEventListener('pointermove', move);
      handle.removeEventListener('pointerup', up);
      bottomBeforeKkt = null; // the dragged height stays, whichever inspector is shown
    };
    handle.addEventListener('pointermove', move);
    handle.addEventListener('pointerup', up);
  });
}
new ResizeObserver(() => {
  solverPlots.refresh();
  trajPlots.refresh();
}).observe($('#plots'));

$('#bw-absolute').addEventListener('change', (e) => backwardInspector.setAbsolute(e.target.checked));

// The inspectors show the passes (backward pass, line search) or the KKT system of a knot. The KKT
// picture wants room: opening it makes the inspectors at least 380 px tall (at most half the
// window); back on the passes they take their height from before (unless dragged meanwhile).
let bottomBeforeKkt = null;
function setInspectorView(view) {
  const kkt = view === 'kkt';
  const style = document.documentElement.style;
  if (kkt && bottomBeforeKkt == null && $('#inspectors').dataset.view !== 'kkt') {
    const want = Math.round(Math.min(380, window.innerHeight * 0.5));
    if ($('#inspectors').getBoundingClientRect().height < want - 1) {
      bottomBeforeKkt = style.getPropertyValue('--bottom');
      style.setProperty('--bottom', `${want}px`);
    }
  } else if (!kkt && bottomBeforeKkt != null) {
    if (bottomBeforeKkt) style.setProperty('--bottom', bottomBeforeKkt);
    else style.removeProperty('--bottom');
    bottomBeforeKkt = null;
  }
  $('#inspectors').dataset.view = kkt ? 'kkt' : 'passes';
  for (const tab of document.querySelectorAll('#inspector-tabs [role=tab]')) tab.setAttribute('aria-selected', String(tab.dataset.view === (kkt ? 'kkt' : 'passes')));
  kktInspector.setVisible(kkt);
  // the heatmap and the line-search chart were drawn hidden: again at their size
  if (!kkt) requestAnimationFrame(() => {
    backwardInspector.draw();
    forwardInspector.draw();
  });
}
for (const tab of document.querySelectorAll('#inspector-tabs [role=tab]')) tab.addEventListener('click', () => setInspectorView(tab.dataset.view));

// A knot picked outside the heatmap (the KKT panel, a lesson step): the heatmap marks it and the
// robot stands there (as a click on the heatmap); before any backward pass, once one arrives.
let heatmapKnot = null;
function selectKnot(k) {
  kktInspector.setKnot(k);
  k = kktInspector.knot ?? k; // within the horizon
  if (backwardInspector.data) {
    backwardInspector.selectKnot(Math.min(k, backwardInspector.data.knots.length - 1));
    return;
  }
  heatmapKnot = k;
  const t = shownTrajectory()?.t?.[k];
  if (Number.isFinite(t)) setTime(t);
}

// A lesson step's view: {panel: 'kkt', knot}: the KKT panel on that knot; {panel: 'compare',
// params}: compare mode, B = the step's defaults overridden by params (A has the defaults).
function applyStepView(step) {
  const view = step?.view;
  if (view?.panel === 'compare') {
    openCompare(stepParams(step, view.params ?? {}), step);
    return;
  }
  if (view?.panel !== 'kkt') return;
  if (Number.isInteger(view.knot) && view.knot >= 0) selectKnot(view.knot);
  setInspectorView('kkt');
}

const PROBLEM_OPTION = '__problem__';
const problemDialog = $('#problem-dialog');
function askProblem() {
  if (!problemDialog.open) problemDialog.showModal();
  $('#problem-text').focus();
  loadProblemMenu();
}

// The shipped problems (GET /api/problems: name, title, YAML whose paths resolve on the server):
// picking one fills the editor.
let problemList = null;
async function loadProblemMenu() {
  if (problemList) return problemList;
  const menu = $('#problem-menu');
  problemList = api('GET', '/api/problems')
    .then((r) => r.problems ?? [])
    .catch((err) => {
      menu.replaceChildren(new Option(`(no shipped problems: ${err.message})`, ''));
      menu.disabled = true;
      return [];
    });
  const list = await problemList;
  if (!list.length) {
    if (!menu.disabled) menu.replaceChildren(new Option('(no shipped problems)', ''));
    return list;
  }
  menu.replaceChildren(new Option('— pick one to load it into the editor —', ''), ...list.map((p, i) => {
    const o = new Option(`${p.name}${p.title ? ` — ${p.title}` : ''}`, String(i));
    o.title = p.title ?? '';
    return o;
  }));
  menu.dataset.count = String(list.length);
  return list;
}
$('#problem-menu').addEventListener('change', async (e) => {
  const list = await loadProblemMenu();
  const p = list[Number(e.target.value)];
  if (!p || e.target.value === '') return;
  $('#problem-text').value = p.yaml;
  $('#problem-error').hidden = true;
  $('#problem-text').scrollTop = 0;
});

// An open that failed: the dialog again, the server's error (key and line) above the text, and the
// line selected and scrolled to.
function showProblemError(err) {
  const box = $('#problem-error');
  const msg = `${err.message}${err.field ? ` (${err.field})` : ''}`;
  const m = /line (\d+)/i.exec(msg);
  const line = m ? Number(m[1]) : null;
  box.textContent = `The server refused this problem: ${msg}`;
  box.hidden = false;
  box.dataset.line = line == null ? '' : String(line);
  if (!problemDialog.open) problemDialog.showModal();
  const ta = $('#problem-text');
  if (line != null) {
    const lines = ta.value.split('\n');
    const i = Math.min(Math.max(line, 1), lines.length) - 1;
    const start = lines.slice(0, i).reduce((n, l) => n + l.length + 1, 0);
    ta.focus();
    ta.setSelectionRange(start, start + lines[i].length);
    const lh = parseFloat(getComputedStyle(ta).lineHeight) || 16;
    ta.scrollTop = Math.max(0, (i - 3) * lh);
  }
}
$('#problem-open').addEventListener('click', async (e) => {
  e.preventDefault();
  $('#problem-error').hidden = true;
  problemDialog.close();
  await openProblem($('#problem-text').value);
});
function restoreSelect() {
  $('#lesson-select').value = S.lesson && S.lesson.id !== 'inline' ? S.lesson.id : PROBLEM_OPTION;
}
$('#problem-cancel').addEventListener('click', (e) => {
  e.preventDefault();
  problemDialog.close();
  restoreSelect();
});
problemDialog.addEventListener('cancel', () => restoreSelect()); // Escape

function updateStepNav() {
  const steps = S.lesson?.steps ?? [];
  const i = steps.findIndex((s) => s.number === S.stepNumber);
  const step = steps[i];
  $('#step-label').textContent = step ? `step ${step.number}/${steps.length}: ${step.title}` : 'step –';
  $('#step-label').title = step?.title ?? '';
  $('#step-prev').disabled = i <= 0;
  $('#step-next').disabled = i < 0 || i >= steps.length - 1;
}

function goStep(delta) {
  const steps = S.lesson?.steps ?? [];
  const i = steps.findIndex((s) => s.number === S.stepNumber);
  const next = steps[i + delta];
  if (next) openLesson(S.lesson.id, next.number);
}

// ---- sessions -----------------------------------------------------------------------------
let stream = null;

function deleteSession(id, keepalive = false) {
  return api('DELETE', sessionPath(id), undefined, { keepalive }).catch(() => {});
}

// body: {lesson, step, params} or {problem: YAML text}
async function openSession(body, token) {
  const old = S.session;
  $('#message').hidden = true;
  stream?.close();
  stream = null;
  S.session = null;
  freshSessionState();
  if (old || S.model) resetViews();
  if (old) await deleteSession(old.id);
  let created;
  try {
    created = await api('POST', '/api/sessions', body);
  } catch (err) {
    if (token !== openToken) return null;
    // Nothing of the previous session stays drawn beside "no session".
    freshSessionState();
    resetViews();
    mark('scene', 'trajectory', 'inspectors');
    showMessage(`cannot open a session: ${err.message}${err.field ? ` (${err.field})` : ''}`, 'error', 0);
    if (body.problem != null) showProblemError(err);
    return null;
  }
  if (token !== openToken) {
    deleteSession(created.id);
    return null;
  }
  S.session = created;
  S.sessionState = created.state ?? 'idle';
  kktInspector.setSession(created.id);
  lessonPanel.setValues(created.params);
  for (const [sel, file] of [['#export-csv', 'trajectory.csv'], ['#export-json', 'trajectory.json']]) {
    const a = $(sel);
    a.href = withToken(sessionPath(created.id, file));
    a.download = `${created.lesson ?? 'problem'}-step${created.step ?? 1}-${file}`;
    a.removeAttribute('aria-disabled');
  }
  stream = new EventStream(created.id, {
    onEvent: onEvent,
    onBatch: (count) => {
      perf.batches++;
      perf.events += count;
    },
    onState: (state) => {
      S.connection = state;
      mark('badges');
    },
    onGone: () => {
      S.sessionState = 'gone';
      mark('badges', 'buttons', 'box2d');
      showMessage('The session no longer exists (expired or the server restarted): pick the lesson again.', 'error', 0);
    },
  });
  mark('badges', 'buttons', 'box2d');
  checkSummary(created);
  return created;
}

// ---- the run speed ------------------------------------------------------------------------
// Iterations per second of a run (POST /api/sessions/{id}/speed {rate}; 0 = as fast as possible),
// so that a learner can pause in time. The choice is kept across sessions of the tab and posted
// to every new session right after it opens (once its summary says the server knows `rate`).
const RATE_KEY = 'mcop.runRate';
const RATES = [0, 100, 30, 10, 3, 1];
const rate = { wanted: 0, supported: null, applied: null, posts: 0 };
try {
  const r = Number(sessionStorage.getItem(RATE_KEY) ?? '0');
  if (RATES.includes(r)) rate.wanted = r;
} catch {
  // no storage: max
}
$('#run-rate').value = String(rate.wanted);

const RATE_TITLE = $('#run-rate-label').title;
function renderRate() {
  const sel = $('#run-rate');
  sel.value = String(rate.wanted);
  sel.disabled = rate.supported === false;
  const title =
    rate.supported === false
      ? 'This server cannot pace a run (its session summary has no rate): runs go as fast as possible'
      : `${RATE_TITLE}${rate.applied != null ? ` — the server runs at ${rate.applied === 0 ? 'max' : `${rate.applied}/s`}` : ''}`;
  $('#run-rate-label').title = title;
  sel.title = title;
}

let rateRequest = 0;
async function postRate() {
  const session = S.session;
  if (!session || rate.supported !== true) return;
  const request = ++rateRequest;
  try {
    rate.posts++;
    const answer = await api('POST', sessionPath(session.id, 'speed'), { rate: rate.wanted });
    if (S.session !== session || request !== rateRequest) return;
    rate.applied = Number.isFinite(answer?.rate) ? answer.rate : rate.wanted;
  } catch (err) {
    if (S.session !== session || request !== rateRequest) return;
    if (err.status === 404 && /unknown (command|route)/i.test(err.message)) rate.supported = false;
    else showMessage(`speed: ${err.message}`, 'error');
  }
  renderRate();
}

$('#run-rate').addEventListener('change', (e) => {
  const r = Number(e.target.value);
  rate.wanted = RATES.includes(r) ? r : 0;
  try {
    sessionStorage.setItem(RATE_KEY, String(rate.wanted));
  } catch {
    // remembered for this page only
  }
  e.target.blur(); // Space runs/pauses again
  postRate();
  if (compare.active && compare.b?.session && rate.supported === true) postRateB(compare.b);
});

// The new session's summary (beside its event stream): does the server pace runs (`rate`), can
// the model have the Box2D overlay.
async function checkSummary(session) {
  let summary;
  try {
    summary = await api('GET', sessionPath(session.id));
  } catch {
    return;
  }
  if (S.session !== session) return;
  rate.supported = Object.prototype.hasOwnProperty.call(summary, 'rate');
  rate.applied = rate.supported ? summary.rate : null;
  renderRate();
  postRate();
  checkBox2D(session, summary);
}

// ---- the Box2D overlay --------------------------------------------------------------------
// Whether the new session can have it (its summary), and on again when the learner had it on.
async function checkBox2D(session, summary) {
  S.box2d.available = summary.box2dAvailable === true;
  S.box2d.unavailable = summary.box2dUnavailable ?? (S.box2d.available ? '' : 'this server has no Box2D overlay');
  mark('box2d');
  if (summary.box2d) S.box2d.enabled = true;
  else if (S.box2d.available && box2dPref.wanted) await setBox2D(true);
}

let box2dRequest = 0;
async function setBox2D(on) {
  const session = S.session;
  if (!session) return;
  const request = ++box2dRequest;
  // Replays are taken from now on: the first may arrive before the answer.
  S.box2d.enabled = on;
  if (!on) {
    S.box2d.replays.clear();
    S.box2d.latest = null;
  }
  mark('box2d', 'overlay');
  try {
    const answer = await api('POST', sessionPath(session.id, 'box2d'), { enabled: on });
    if (S.session !== session || request !== box2dRequest) return;
    S.box2d.enabled = answer?.box2d === true;
  } catch (err) {
    if (S.session !== session || request !== box2dRequest) return;
    S.box2d.enabled = false;
    showMessage(`Box2D: ${err.message}`, 'error');
  }
  mark('box2d', 'overlay');
}

function toggleBox2D(on) {
  if (!S.session || !S.box2d.available) return;
  box2dPref.wanted = on;
  saveBox2DPref();
  setBox2D(on);
}
$('#opt-box2d').addEventListener('change', (e) => toggleBox2D(e.target.checked));
$('#box2d-mode').addEventListener('change', (e) => {
  box2dPref.mode = BOX2D_MODES[e.target.value] ? e.target.value : 'closed_loop';
  saveBox2DPref();
  mark('box2d', 'overlay');
});

// The replay of the shown iterate: live follows the latest replay; a picked iterate shows its own
// (none for an iterate replayed while the overlay was off, or a rejected iteration's).
function shownBox2D() {
  if (!S.box2d.enabled) return null;
  if (S.selection === 'live') return S.box2d.latest;
  return S.box2d.replays.get(S.selection) ?? null;
}

function iterateName(key) {
  return key === 'initial' ? 'the initial guess' : `the iterate after iteration ${key}`;
}

function renderBox2D() {
  const input = $('#opt-box2d');
  const label = $('#box2d-label');
  const available = !!S.session && S.box2d.available === true && S.sessionState !== 'gone';
  input.disabled = !available;
  input.checked = available && S.box2d.enabled;
  if (S.box2d.available === false) label.title = S.box2d.unavailable;
  else if (S.box2d.available == null) label.title = S.session ? 'Box2D: asking the session…' : 'Box2D: no session';
  else label.title = 'Replay the iterate in Box2D: open and closed loop, 1 ms steps (X)';
  input.title = label.title;
  const mode = $('#box2d-mode');
  mode.value = box2dPref.mode;
  mode.disabled = !input.checked;

  const shown = shownBox2D();
  const ev = shown?.event;
  const replay = ev && !ev.error ? ev[box2dPref.mode] ?? null : null;
  const traj = replay ? ev.trajectories?.[box2dPref.mode] ?? null : null;
  scene.setReplay(traj ? { trajectory: traj, forces: replay.forces, reference: shownTrajectory() } : null);
  const drawn = !!traj?.n;
  $('#box2d-controls').dataset.drawn = String(drawn);

  let note;
  if (S.box2d.available === false) note = `Box2D cannot replay this model: ${S.box2d.unavailable}`;
  else if (!S.box2d.enabled) note = 'Box2D is off: turn it on below the view to replay the iterate in Box2D (planar models).';
  else if (ev?.error) note = `The Box2D replay of ${iterateName(shown.key)} failed: ${ev.error}`;
  else if (!ev) {
    note = S.selection === 'live'
      ? 'Box2D: waiting for the replay (one after every accepted iteration)…'
      : 'No Box2D replay of this iterate (replays come after accepted iterations while Box2D is on).';
  } else {
    const steps = Number.isFinite(replay?.steps) ? `, ${replay.steps} steps of ${fmt((ev.dt ?? 0.001) * 1000)} ms` : '';
    note = `${BOX2D_MODES[box2dPref.mode]}, ${iterateName(shown.key)}${steps}`;
    if (ev.warnings?.length) note += ` (${ev.warnings.join('; ')})`;
  }
  box2dPlots.update(replay, note);
  const panel = $('#plots-box2d');
  panel.dataset.series = String(box2dPlots.labels.length);
  panel.dataset.points = String(box2dPlots.points);
}

function disableExports() {
  for (const sel of ['#export-csv', '#export-json']) {
    $(sel).removeAttribute('href');
    $(sel).setAttribute('aria-disabled', 'true');
  }
}
disableExports();

function resetViews() {
  disableExports();
  scene.clear();
  backwardInspector.reset();
  forwardInspector.show(null, []);
  kktInspector.reset();
  solverPlots.update(null, []);
  trajPlots.update(null);
  $('#timeline').replaceChildren();
  timelineChips.clear();
  playback.t = 0;
  playback.playing = false;
  rate.applied = null;
  mark('badges', 'buttons', 'playbar', 'overlay', 'plots', 'timeline');
}

window.addEventListener('pagehide', () => {
  if (S.session) deleteSession(S.session.id, true);
  compare.b?.close(true);
});

// ---- events -------------------------------------------------------------------------------
// What the previous run was, against the new one: "previous: control_weight 0.1 → 1e-06".
function previousLabel(before, after, iterations) {
  const was = before?.params ?? {};
  const now = after?.params ?? {};
  const changed = Object.keys({ ...was, ...now }).filter((k) => was[k] !== now[k]);
  if (after?.reason === 'reset') return 'previous: the run before the reset';
  if (changed.length) return `previous: ${changed.map((k) => `${k} ${fmt(was[k])} → ${fmt(now[k])}`).join(', ')}`;
  return 'previous: the run before (same parameters)';
}

function onEvent(type, data, id) {
  S.lastEvent = { type, id, stamp: data.stamp };
  S.eventCounts[type] = (S.eventCounts[type] ?? 0) + 1;
  if (compare.active && type !== 'trial' && type !== 'backward') mark('compareUI');
  switch (type) {
    case 'model':
      S.model = data;
      S.goals = Array.isArray(data.goals) ? data.goals : [];
      solverPlots.setThreshold(data.stopThreshold);
      perf.modelReceived ??= performance.now();
      backwardInspector.setNames(data.stateNames, data.controlNames);
      kktInspector.setKnots(data.T);
      trajPlots.setNames(coordinateNames(data));
      scene.setModel(data);
      scene.setOptions(viewOptions());
      mark('scene', 'trajectory', 'overlay', 'goals', 'previous');
      break;
    case 'initial':
      // A re-solve (a reset, a parameter change) after some iterations: the run so far ends here;
      // its last iterate stays drawn as the "previous" ghost until the next re-solve.
      if (S.initial && S.iterations.length && S.iterations.at(-1).trajectory?.n) {
        S.previous = {
          trajectory: S.iterations.at(-1).trajectory,
          label: previousLabel(S.initial, data, S.iterations),
          detail: `its last iterate, after iteration ${S.iterations.at(-1).iteration} (${S.iterations.length} iteration${S.iterations.length === 1 ? '' : 's'})`,
          params: { ...(S.initial.params ?? {}) },
          iterations: S.iterations.length,
        };
      }
      if (Array.isArray(data.goals)) S.goals = data.goals;
      // The phases again (sandbox/API.md): a parameter can change the gait or the friction
      // coefficients. They replace the model's, which the scene (cones, phase ranges, the goals of a
      // phase), the backward inspector (phase boundaries) and __mcop.modelPhases() read.
      if (S.model && Array.isArray(data.phases)) {
        S.model.phases = data.phases;
        scene.setPhases(data.phases);
      }
      trialTrajectories = []; // the trials of the old history are gone with it
      trialBytes = 0;
      iterationBytes = 0;
      S.initial = data;
      S.epoch++;
      clockA.reset();
      S.iterations = [];
      S.backwards = new Map();
      S.trials = new Map();
      S.outers = [];
      S.checks = null;
      S.pending = 'backward';
      S.selection = 'live';
      backwardInspector.reset();
      timelineChips.clear();
      $('#timeline').replaceChildren();
      lessonPanel.setValues(data.params);
      lessonPanel.showChecks(null);
      // a new iterate (and maybe horizon): the KKT system again
      if (Number.isFinite(data.T)) kktInspector.setKnots(data.T);
      mark('kkt', 'kktIterate');
      // A new history: the replays were of the old one (the next arrives after an accepted iteration).
      S.box2d.replays.clear();
      S.box2d.latest = null;
      mark('trajectory', 'timeline', 'plots', 'inspectors', 'buttons', 'overlay', 'box2d', 'goals', 'previous');
      break;
    case 'backward':
      // after an outer round a second backward pass of the same iteration replaces the first
      S.backwards.set(data.iteration, data);
      backwardInspector.setKept(data.matricesKept);
      S.pending = 'forward';
      mark('inspectors', 'buttons', 'overlay', 'timeline');
      break;
    case 'trial': {
      // Like the server's log, keep the trajectories of the latest trials only.
      if (data.trajectory) {
        trialTrajectories.push(data);
        trialBytes += trajectoryBytes(data.trajectory);
        while (trialTrajectories.length > MAX_TRIAL_TRAJECTORIES || (trialBytes > MAX_TRIAL_BYTES && trialTrajectories.length > 4)) {
          const old = trialTrajectories.shift();
          trialBytes -= trajectoryBytes(old.trajectory);
          old.trajectory = null;
        }
      }
      const list = S.trials.get(data.iteration) ?? [];
      const at = list.findIndex((t) => t.index === data.index);
      if (at >= 0) list[at] = data;
      else list.push(data);
      S.trials.set(data.iteration, list);
      mark('inspectors', 'ghosts');
      break;
    }
    case 'iteration': {
      const at = S.iterations.findIndex((it) => it.iteration === data.iteration);
      if (at >= 0) S.iterations[at] = data;
      else S.iterations.push(data);
      backwardInspector.setKept(data.matricesKept);
      // Like the server's log (--trajectory-budget), iterations keep their trajectories within a
      // budget: the oldest lose theirs first, the newest always keeps its own.
      iterationBytes += trajectoryBytes(data.trajectory);
      for (const old of S.iterations) {
        if (iterationBytes <= MAX_ITERATION_BYTES || old === data) break;
        if (!old.trajectory) continue;
        iterationBytes -= trajectoryBytes(old.trajectory);
        old.trajectory = null;
      }
      S.pending = 'backward';
      mark('trajectory', 'timeline', 'plots', 'inspectors', 'buttons', 'overlay', 'ghosts', 'kkt', 'kktIterate');
      break;
    }
    case 'outer': {
      // The single formulation's augmented Lagrangian moved its multipliers (sandbox/API.md):
      // kept with the stop of the backward pass whose test passed (the next backward pass of the
      // same iteration replaces it in S.backwards); a round seen again replaces its first copy.
      const outer = { ...data, stopBefore: S.backwards.get(data.iteration)?.stop ?? null };
      const at = S.outers.findIndex((o) => o.round === data.round && o.iteration === data.iteration);
      if (at >= 0) S.outers[at] = outer;
      else S.outers.push(outer);
      mark('plots');
      break;
    }
    case 'status':
      S.sessionState = data.state;
      clockA.status(data);
      if (data.pending) S.pending = data.pending;
      S.statusMessage = data.message ?? '';
      if (['converged', 'stopped', 'failed', 'diverged'].includes(data.state)) {
        showMessage(`${data.state}${data.message ? `: ${data.message}` : ''}`, data.state === 'converged' ? 'ok' : data.state === 'stopped' ? 'info' : 'error');
      }
      mark('badges', 'buttons', 'overlay', 'timeline', 'inspectors', 'kkt');
      break;
    case 'checks':
      S.checks = data;
      lessonPanel.showChecks(data);
      break;
    case 'queue':
      // every solver of the server is busy: this session waits for its turn (sandbox/API.md)
      S.queued = data.queued ? { waiting: data.waiting, workers: data.workers } : null;
      mark('badges');
      break;
    case 'box2d': {
      // A replay of the current iterate: the latest iteration's (box2d events follow it), or the
      // initial guess. One sent before the overlay was turned off is dropped.
      if (!S.box2d.enabled) break;
      const key = S.iterations.length ? S.iterations.at(-1).iteration : 'initial';
      const shown = { key, event: data };
      S.box2d.replays.delete(key);
      S.box2d.replays.set(key, shown);
      if (S.box2d.replays.size > MAX_BOX2D_REPLAYS) S.box2d.replays.delete(S.box2d.replays.keys().next().value);
      S.box2d.latest = shown;
      mark('box2d', 'overlay');
      break;
    }
    default:
      break;
  }
}

// ---- what is shown ------------------------------------------------------------------------
function latestIterationNumber() {
  let n = -1;
  for (const k of S.backwards.keys()) n = Math.max(n, k);
  for (const it of S.iterations) n = Math.max(n, it.iteration);
  return n;
}

function shownIteration() {
  if (S.selection === 'initial') return null;
  if (typeof S.selection === 'number') return S.selection;
  const n = latestIterationNumber();
  return n >= 0 ? n : null;
}

function shownTrajectory() {
  if (S.selection === 'initial') return S.initial?.trajectory ?? null;
  if (typeof S.selection === 'number') {
    const it = S.iterations.find((x) => x.iteration === S.selection);
    if (it?.trajectory) return it.trajectory;
  }
  const last = S.iterations.at(-1);
  return last?.trajectory ?? S.initial?.trajectory ?? null;
}

function trialsOf(n) {
  const seen = S.trials.get(n) ?? [];
  const it = S.iterations.find((x) => x.iteration === n);
  const out = [...seen];
  for (const t of it?.trials ?? []) if (!out.some((x) => x.index === t.index)) out.push(t);
  return out;
}

function ghostList() {
  const n = shownIteration();
  if (n == null) return [];
  const done = S.iterations.some((x) => x.iteration === n);
  // Trials that blew up (non-finite cost) have nothing to show.
  const withTraj = (S.trials.get(n) ?? []).filter((t) => t.trajectory?.n && Number.isFinite(t.cost));
  // Once the iteration is done the accepted trial is the shown iterate itself: no ghost for it.
  const list = withTraj.filter((t) => !(done && t.accepted)).slice(-4);
  // Every trial starts from the same state: stacked ghosts must stay see-through together.
  const opacity = Math.max(0.12, 0.3 / Math.sqrt(Math.max(list.length, 1)));
  return list.map((t) => ({
    trajectory: t.trajectory,
    colour: t.accepted ? 0x16a34a : 0xdc2626,
    opacity,
    label: `α = ${fmt(t.alpha)}`,
  }));
}

function viewOptions() {
  return {
    forces: $('#opt-forces').checked,
    com: $('#opt-com').checked,
    trails: $('#opt-trails').checked,
    ghosts: $('#opt-ghosts').checked,
    goals: $('#opt-goals').checked,
    previous: $('#opt-previous').checked,
  };
}

// ---- timeline -----------------------------------------------------------------------------
const timelineChips = new Map();
function chip(key, label, title) {
  let b = timelineChips.get(key);
  if (!b) {
    b = document.createElement('button');
    b.className = 'chip';
    b.dataset.key = String(key);
    b.addEventListener('click', () => select(key === 'live' || key === 'initial' ? key : Number(key)));
    timelineChips.set(key, b);
  }
  b.textContent = label;
  b.title = title;
  return b;
}

function select(selection) {
  S.selection = selection;
  mark('trajectory', 'timeline', 'inspectors', 'ghosts', 'overlay', 'box2d');
}

function renderTimeline() {
  const box = $('#timeline');
  const items = [];
  const live = chip('live', 'live', 'Follow the latest iteration (L)');
  live.classList.toggle('selected', S.selection === 'live');
  items.push(live);
  // The initial guess, and where this solve started: the step's initial guess, or (a warm start
  // after a parameter change) the previous solution — the `initial` event's `warm`.
  const warm = S.initial?.warm;
  const init = chip(
    'initial',
    warm === true ? 'init · warm' : 'init',
    `the initial guess${S.initial ? `: cost ${num(S.initial.cost)}` : ''}` +
      (warm === true ? ' — warm start: this solve started from the previous solution' : warm === false ? " — cold start: from the step's initial guess" : ''),
  );
  init.dataset.warm = warm === true ? 'true' : warm === false ? 'false' : '';
  init.classList.toggle('warm', warm === true);
  init.classList.toggle('selected', S.selection === 'initial');
  items.push(init);
  for (const it of S.iterations) {
    const c = chip(
      it.iteration,
      String(it.iteration),
      `iteration ${it.iteration}: cost ${num(it.cost)} → ${num(it.costAfter)}, α ${fmt(it.alpha)}, stop ${num(it.stop)}` +
        (Number.isFinite(it.consistencyAfter) ? `, consistency ${lengthText(it.consistencyAfter)}` : '') +
        (it.outerRounds > 0 ? `, outer round ${it.outerRounds}` : ''),
    );
    c.dataset.iteration = String(it.iteration);
    c.classList.toggle('rejected', it.accepted === false);
    c.classList.toggle('selected', S.selection === it.iteration);
    items.push(c);
  }
  const n = latestIterationNumber();
  if (n >= 0 && !S.iterations.some((x) => x.iteration === n)) {
    // A backward pass without its line search: pending, or the one that found convergence.
    const final = ['converged', 'stopped', 'failed'].includes(S.sessionState);
    const c = chip(
      n,
      final ? `${n} bw` : `${n}…`,
      final
        ? `iteration ${n}: backward pass only — the session ${S.sessionState} there (${S.statusMessage})`
        : `iteration ${n}: backward pass done, line search pending`,
    );
    c.dataset.iteration = String(n);
    c.classList.add('pending');
    c.classList.toggle('selected', S.selection === n);
    items.push(c);
  }
  const label = document.createElement('span');
  label.className = 'timeline-label';
  label.textContent = 'iterations';
  box.replaceChildren(label, ...items);
  box.dataset.iterations = String(S.iterations.length);
  if (S.selection === 'live') box.scrollLeft = box.scrollWidth;
  else box.querySelector('.chip.selected')?.scrollIntoView({ block: 'nearest', inline: 'nearest' });
}

// ---- playback -----------------------------------------------------------------------------
function duration(traj) {
  const t = traj?.t;
  if (t?.length) return t[t.length - 1] - t[0];
  const n = traj?.n ?? 0;
  return Math.max(0, n - 1) * (traj?.dt ?? S.model?.dt ?? 0);
}

function setTime(t) {
  playback.t = Math.min(Math.max(t, 0), playback.duration);
  scene.setTime(playback.t);
  mark('playbar', 'cursor');
}

function setPlaying(on) {
  playback.playing = on && playback.duration > 0;
  if (playback.playing && playback.t >= playback.duration) playback.t = 0;
  playback.last = null;
  mark('playbar');
}

function renderPlaybar() {
  const traj = shownTrajectory();
  const scrub = $('#scrub');
  scrub.max = String(playback.duration);
  if (document.activeElement !== scrub) scrub.value = String(playback.t);
  const k = knotAt(traj, playback.t);
  const n = traj?.n ?? 0;
  let label = `t = ${playback.t.toFixed(3)} s · knot ${Math.round(k.i + k.w)}/${Math.max(n - 1, 0)}`;
  const trajB = scene.compare?.traj;
  if (trajB) {
    // B at the same time, clamped to its last knot when its horizon is shorter
    const kb = knotAt(trajB, playback.t);
    label += ` · B ${Math.round(kb.i + kb.w)}/${Math.max(trajB.n - 1, 0)}`;
  }
  $('#time-label').textContent = label;
  $('#btn-play').textContent = playback.playing ? '❚❚' : '▶';
  $('#btn-play').setAttribute('aria-pressed', String(playback.playing));
  backwardInspector.setHighlight(Math.round(k.i + k.w));
}

$('#btn-play').addEventListener('click', () => setPlaying(!playback.playing));
$('#scrub').addEventListener('input', (e) => {
  setPlaying(false);
  setTime(Number(e.target.value));
});
$('#speed').addEventListener('change', (e) => (playback.speed = Number(e.target.value)));
$('#opt-loop').addEventListener('change', (e) => (playback.loop = e.target.checked));
for (const id of ['#opt-forces', '#opt-com', '#opt-trails', '#opt-ghosts', '#opt-goals', '#opt-previous']) {
  $(id).addEventListener('change', () => {
    scene.setOptions(viewOptions());
    mark('overlay');
  });
}
// The learner's choice for the previous run's ghost (on by default; the box is off while there is none).
let previousWanted = true;
$('#opt-previous').addEventListener('change', (e) => {
  if (!e.target.disabled) previousWanted = e.target.checked;
});
function toggleOption(id) {
  const box = $(id);
  if (box.disabled) return;
  box.checked = !box.checked;
  box.dispatchEvent(new Event('change'));
}

function stepKnot(delta) {
  // the KKT panel open: its knot, one by one (an impulse knot shares its time with the next)
  if (kktInspector.visible && kktInspector.knot != null) {
    setPlaying(false);
    kktInspector.pick(kktInspector.knot + delta);
    return;
  }
  const traj = shownTrajectory();
  const t = traj?.t;
  if (!t?.length) return;
  setPlaying(false);
  const k = knotAt(traj, playback.t);
  const i = Math.min(Math.max(Math.round(k.i + k.w) + delta, 0), t.length - 1);
  setTime(t[i]);
}

// ---- commands -----------------------------------------------------------------------------
const COMMANDS = ['run', 'pause', 'iterate', 'backward', 'forward', 'reset'];

async function command(cmd) {
  if (!S.session) return;
  const button = $(`#btn-${cmd}`);
  if (button?.disabled) return;
  try {
    await api('POST', sessionPath(S.session.id, cmd));
  } catch (err) {
    showMessage(`${cmd}: ${err.message}`, 'error');
  }
}

// warm: re-solve from the current iterate (true) or from the step's initial guess (false)
async function patchParams(params, warm) {
  if (!S.session) return;
  try {
    // The answer says "running", but the events may already have told more (a fast re-solve
    // converges before this answer arrives): the state comes from `status` events only.
    await api('PATCH', sessionPath(S.session.id, 'params'), { params, warm_start: warm === true });
  } catch (err) {
    showMessage(`parameters: ${err.message}${err.field ? ` (${err.field})` : ''}`, 'error');
  }
}

for (const cmd of COMMANDS) $(`#btn-${cmd}`).addEventListener('click', () => command(cmd));

function renderButtons() {
  const has = !!S.session && S.model && S.sessionState !== 'gone';
  const running = S.sessionState === 'running';
  const enabled = {
    run: has && !running && S.sessionState !== 'converged',
    pause: has && running,
    iterate: has && !running,
    backward: has && !running && S.pending !== 'forward',
    forward: has && !running && S.pending === 'forward',
    reset: has && !running,
  };
  for (const cmd of COMMANDS) $(`#btn-${cmd}`).disabled = !enabled[cmd];
  const toggle = $('#btn-compare');
  toggle.disabled = !compare.active && !compareAllowed();
  toggle.setAttribute('aria-pressed', String(compare.active));
  toggle.title = compare.active
    ? 'Close compare: delete session B, back to the single view (C)'
    : compareAllowed()
      ? 'Compare: a second session B of this step beside this one, with parameter values you pick (C)'
      : 'Compare needs a lesson step with its session open (not a problem of your own)';
  if (S.sessionState === 'converged') $('#btn-run').title = 'Converged: reset or change a parameter to run again';
  else $('#btn-run').title = 'Run to convergence (Space)';
}

function renderBadges() {
  const st = $('#session-state');
  st.dataset.state = S.queued ? 'queued' : S.sessionState;
  st.textContent = S.session ? `${S.session.id}: ${S.queued ? 'queued' : S.sessionState}` : 'no session';
  st.title = S.queued
    ? `waiting for a solver: ${S.queued.waiting} session(s) ahead, ${S.queued.workers} solver(s) on the server`
    : S.statusMessage || '';
  const conn = $('#conn');
  conn.dataset.state = S.connection;
  conn.textContent = S.connection;
}

function renderOverlay() {
  const parts = [];
  if (S.model) parts.push(`${S.model.robot} · ${S.model.solver} · T = ${S.model.T}`);
  if (S.selection === 'initial') parts.push('initial guess');
  else if (typeof S.selection === 'number') parts.push(`after iteration ${S.selection}`);
  else if (S.iterations.length) parts.push(`live · after iteration ${S.iterations.at(-1).iteration}`);
  else if (S.initial) parts.push('live · initial guess');
  const it = S.iterations.find((x) => x.iteration === (typeof S.selection === 'number' ? S.selection : S.iterations.at(-1)?.iteration));
  if (typeof S.selection === 'number' && it && !it.trajectory?.n) parts.push('its trajectory is no longer kept (the server\'s and the page\'s budgets): the latest is drawn');
  if (it) parts.push(`cost ${num(it.costAfter)}`);
  else if (S.initial) parts.push(`cost ${num(S.initial.cost)}`);
  // the physical consistency of that iterate (held contact points only), and its outer round
  const drift = S.selection === 'initial' || !it ? S.iterations[0]?.consistency : it.consistencyAfter;
  if (Number.isFinite(drift)) parts.push(`consistency ${lengthText(drift)}`);
  if (it?.outerRounds > 0) parts.push(`outer round ${it.outerRounds}`);
  // Where the current solve started (the `initial` event's warm; only a re-solve after a
  // parameter change can start warm).
  if (S.initial?.warm === true) parts.push('warm start (from the previous solution)');
  else if (S.initial?.warm === false && S.initial.reason === 'params') parts.push("cold start (from the step's initial guess)");
  if (scene.ghosts.length) parts.push(`${scene.ghosts.length} trial ghost(s)`);
  if (scene.replay) parts.push(`Box2D ${BOX2D_MODES[box2dPref.mode]}`);
  if (S.previous && $('#opt-previous').checked) parts.push(`grey = ${S.previous.label}`);
  $('#view-overlay').textContent = parts.join(' · ');
}

// ---- compare mode ------------------------------------------------------------------------
// Session B of the shown lesson step, with the values of B's form (A's to start with, or a step's
// `view: {panel: "compare", params}`): its own session and event stream, drawn beside A (the
// teal robot, dashed series), both on one timeline; "Run both" runs them, closing deletes B.
function currentStep() {
  const steps = S.lesson?.steps ?? [];
  return steps.find((x) => x.number === S.stepNumber) ?? null;
}

function compareAllowed() {
  return !!(S.lesson && S.lesson.id !== 'inline' && currentStep() && S.session && S.sessionState !== 'gone');
}

function paramsA() {
  return S.initial?.params ?? S.session?.params ?? null;
}

function toggleCompare() {
  if (compare.active) closeCompare();
  else if (compareAllowed()) openCompare(null);
}
$('#btn-compare').addEventListener('click', () => toggleCompare());

// values: B's parameter values (null: A's); step: the lesson step (default: the shown one).
function openCompare(values, step = currentStep()) {
  if (!step || !S.lesson || S.lesson.id === 'inline') return false;
  // A's values, overridden by the given ones (a step's view gives all of them)
  const start = { ...stepParams(step), ...(paramsA() ?? lessonPanel.values()), ...(values ?? {}) };
  compare.active = true;
  compare.step = step;
  compare.note = '';
  compareView.show(step, start);
  solverPlots.setCompare(true);
  trajPlots.setCompare(true);
  for (const c of compareCaptions) c.hidden = false;
  $('#view').dataset.compare = 'true';
  applyB(start, true);
  mark('compare', 'compareUI', 'plots', 'trajectory', 'buttons', 'playbar');
  return true;
}

// (Re)creates B with these values (a new idle session: B starts when "Run both" is pressed).
function applyB(values, force = false) {
  if (!compare.active || !values) return compare.ready;
  const b = compare.b;
  const same = b && !b.closed && b.state !== 'error' && b.state !== 'gone' &&
    Object.keys(values).every((k) => Number(b.body.params?.[k]) === Number(values[k]));
  if (same && !force) return compare.ready;
  b?.close();
  shownTrajB = null;
  const body = { lesson: S.lesson.id, step: compare.step.number, params: { ...values } };
  const next = new CompareSession(body, {
    onChange: (type) => {
      if (compare.b !== next) return;
      mark('compareUI');
      if (type === 'initial' || type === 'iteration' || type === 'model') mark('compare', 'plotsB');
      if (type === 'outer') mark('plotsB');
      if (type === 'model' && scene.model && next.model && next.model.visuals?.length !== scene.model.visuals?.length) {
        compare.note = `B's robot has ${next.model.visuals?.length} visual elements, A's ${scene.model.visuals?.length}: not drawn`;
      }
    },
    onGone: () => {
      if (compare.b === next) showMessage('Session B no longer exists (expired or the server restarted): close compare and open it again.', 'error', 0);
    },
  });
  compare.b = next;
  compare.creating = true;
  mark('compare', 'compareUI', 'plotsB');
  compare.ready = next.open()
    .then((created) => {
      // B runs at A's speed (the speed select; max needs no request)
      if (created && compare.b === next && rate.supported === true && rate.wanted !== 0) return postRateB(next);
      return null;
    })
    .catch((err) => {
      if (compare.b === next) showMessage(`cannot open session B: ${err.message}${err.field ? ` (${err.field})` : ''}`, 'error', 0);
    })
    .finally(() => {
      if (compare.b === next) compare.creating = false;
      mark('compareUI');
    });
  return compare.ready;
}

function postRateB(b) {
  return b.setRate(rate.wanted).catch((err) => {
    if (compare.b === b) showMessage(`B: speed: ${err.message}`, 'error');
  });
}

function closeCompare() {
  if (!compare.active && !compare.b) return Promise.resolve();
  const b = compare.b;
  compare.active = false;
  compare.b = null;
  compare.step = null;
  compare.creating = false;
  compare.ready = Promise.resolve();
  compareView.hide();
  solverPlots.setCompare(false);
  trajPlots.setCompare(false);
  for (const c of compareCaptions) c.hidden = true;
  delete $('#view').dataset.compare;
  shownTrajB = null;
  scene.setCompare(null);
  mark('compare', 'plots', 'trajectory', 'buttons', 'playbar');
  return b ? b.close() : Promise.resolve();
}

// Run both (an ended run is reset to its initial guess first, so both start together), or pause
// both while either runs. The form's values are B's first.
async function runBoth() {
  if (!compare.active) return;
  const b0 = compare.b;
  if (S.sessionState === 'running' || b0?.state === 'running') {
    await Promise.all([
      S.session ? api('POST', sessionPath(S.session.id, 'pause')).catch((err) => showMessage(`A: pause: ${err.message}`, 'error')) : null,
      b0?.command('pause').catch((err) => showMessage(`B: pause: ${err.message}`, 'error')),
    ]);
    return;
  }
  const values = compareView.values();
  if (!values) {
    showMessage("B: a parameter is outside its range (see B's form)", 'error');
    return;
  }
  await applyB(values);
  const b = compare.b;
  const a = S.session;
  if (!compare.active || !b?.session || !a) return;
  const go = async (name, state, post) => {
    try {
      if (ENDED.includes(state)) await post('reset');
      await post('run');
    } catch (err) {
      showMessage(`${name}: run: ${err.message}`, 'error');
    }
  };
  await Promise.all([
    S.sessionState === 'gone' ? null : go('A', S.sessionState, (cmd) => api('POST', sessionPath(a.id, cmd))),
    b.state === 'gone' ? null : go('B', b.state, (cmd) => b.command(cmd)),
  ]);
}

function compareTrajectory() {
  const b = compare.active ? compare.b : null;
  if (!b || compare.note) return null;
  return b.trajectory(S.selection);
}

function compareB() {
  const b = compare.active ? compare.b : null;
  return b ? { initial: b.initial, iterations: b.iterations, outers: b.outers } : null;
}

const lastCost = (initial, iterations) => {
  const it = iterations.at(-1);
  if (it) return 'costAfter' in it ? it.costAfter : it.cost;
  return initial?.cost ?? null;
};

function paramsText(step, params) {
  if (!params) return '';
  return (step?.parameters ?? []).filter((p) => p.name in params).map((p) => `${p.name} = ${valueText(p, Number(params[p.name]))}`).join(', ');
}

function compareRows() {
  const b = compare.b;
  const step = compare.step;
  return [
    {
      session: 'A', id: S.session?.id ?? null, state: S.sessionState, iterations: S.iterations.length, cost: lastCost(S.initial, S.iterations),
      converged: S.sessionState === 'converged', seconds: clockA.seconds(), checks: S.checks ? !!S.checks.passed : null, params: paramsText(step, paramsA()), message: S.statusMessage,
    },
    {
      session: 'B', id: b?.id ?? null, state: b?.state ?? 'none', iterations: b?.iterations.length ?? 0, cost: b ? lastCost(b.initial, b.iterations) : null,
      converged: b?.state === 'converged', seconds: b?.clock.seconds() ?? null, checks: b?.checks ? !!b.checks.passed : null, params: paramsText(step, b?.params), message: b?.error ?? b?.message ?? '',
    },
  ];
}

function renderCompare() {
  if (!compare.active) return;
  const diff = describeDiff(compare.step, paramsA(), compare.b?.params ?? null);
  const running = S.sessionState === 'running' || compare.b?.state === 'running';
  compareView.render({ rows: compareRows(), diff, drawnB: !!scene.compare?.robot.group.visible, running, busy: compare.creating });
  const text = `solid: A${diff.a ? ` (${diff.a})` : ''} · dashed: B${diff.b ? ` (${diff.b})` : ''}${compare.note ? ` — ${compare.note}` : ''}`;
  for (const c of compareCaptions) c.textContent = text;
}

function compareSnapshot() {
  const rows = compare.active ? compareRows() : [];
  const row = (r) => (r ? { id: r.id, params: r.session === 'A' ? paramsA() : compare.b?.params ?? null, iterations: r.iterations, state: r.state, converged: r.converged, cost: r.cost, seconds: r.seconds } : null);
  const diff = compare.active ? describeDiff(compare.step, paramsA(), compare.b?.params ?? null) : null;
  const charts = (list) => list.map((c) => ({ id: c.box.id, series: c.u ? c.u.series.length - 1 : c.opts.series.length - 1, labels: c.opts.series.slice(1).map((x) => x.label), pointsA: Number(c.box.dataset.pointsA ?? NaN), pointsB: Number(c.box.dataset.pointsB ?? NaN) }));
  return {
    active: compare.active,
    lesson: compare.active ? S.lesson?.id ?? null : null,
    step: compare.step?.number ?? null,
    a: row(rows[0]),
    b: compare.b ? { ...row(rows[1]), connection: compare.b.connection, error: compare.b.error } : null,
    legend: diff ? { a: diff.a, b: diff.b, differ: diff.names } : null,
    plots: { solver: charts(solverPlots.charts), trajectory: charts(trajPlots.charts) },
    scene: scene.summary().compare,
    note: compare.note,
  };
}

// ---- keyboard -----------------------------------------------------------------------------
document.addEventListener('keydown', (e) => {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  const tag = e.target?.tagName;
  if (tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || e.target?.isContentEditable) {
    if (e.key === 'Escape') e.target.blur();
    return;
  }
  const key = e.key;
  const act = {
    ' ': () => command(S.sessionState === 'running' ? 'pause' : 'run'),
    i: () => command('iterate'),
    b: () => command('backward'),
    f: () => command('forward'),
    r: () => command('reset'),
    p: () => setPlaying(!playback.playing),
    ArrowLeft: () => stepKnot(-1),
    ArrowRight: () => stepKnot(1),
    '[': () => stepIteration(-1),
    ']': () => stepIteration(1),
    l: () => select('live'),
    v: () => scene.resetView(),
    x: () => toggleBox2D(!S.box2d.enabled),
    g: () => toggleOption('#opt-goals'),
    o: () => toggleOption('#opt-previous'),
    k: () => setInspectorView($('#inspectors').dataset.view === 'kkt' ? 'passes' : 'kkt'),
    c: () => toggleCompare(),
    '?': () => toggleHelp(),
    Escape: () => toggleHelp(false),
  }[key.length === 1 ? key.toLowerCase() : key];
  if (act) {
    e.preventDefault();
    act();
  }
});

function stepIteration(delta) {
  const numbers = ['initial', ...S.iterations.map((x) => x.iteration)];
  let i = S.selection === 'live' ? numbers.length - 1 : numbers.indexOf(S.selection);
  i = Math.min(Math.max(i + delta, 0), numbers.length - 1);
  select(numbers[i]);
}

function toggleHelp(force) {
  const help = $('#help');
  const show = force ?? help.hidden;
  help.hidden = !show;
  $('#btn-help').setAttribute('aria-expanded', String(show));
}
$('#btn-help').addEventListener('click', () => toggleHelp());
$('#btn-fit').addEventListener('click', () => scene.resetView());

// ---- top bar ------------------------------------------------------------------------------
$('#lesson-select').addEventListener('change', (e) => {
  if (e.target.value === PROBLEM_OPTION) askProblem();
  else openLesson(e.target.value, 1);
});
$('#step-prev').addEventListener('click', () => goStep(-1));
$('#step-next').addEventListener('click', () => goStep(1));

function download(url, name) {
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
}
const stem = () => `${S.session?.lesson ?? 'mcop'}-step${S.session?.step ?? ''}`;
$('#export-view').addEventListener('click', () => download(scene.toPNG(), `${stem()}-view.png`));

// ---- plot tabs ----------------------------------------------------------------------------
const tabs = [...document.querySelectorAll('#plots [role=tab]')];
for (const tab of tabs) {
  tab.addEventListener('click', () => {
    for (const t of tabs) {
      const on = t === tab;
      t.setAttribute('aria-selected', String(on));
      $(`#${t.dataset.tab}`).hidden = !on;
    }
    const table = tab.dataset.tab === 'plots-table';
    $('#export-plots').textContent = table ? 'CSV' : 'PNG';
    $('#export-plots').title = table ? 'The iteration table as CSV' : 'The shown plots as PNG';
    if (table) iterTable.reveal(S.selection);
    mark('plots', 'trajplots');
  });
}
$('#export-plots').addEventListener('click', () => {
  const shown = tabs.find((t) => t.getAttribute('aria-selected') === 'true')?.dataset.tab;
  if (shown === 'plots-table') {
    download(URL.createObjectURL(new Blob([iterTable.toCSV()], { type: 'text/csv' })), `${stem()}-iterations.csv`);
    return;
  }
  const [charts, name] = {
    'plots-trajectory': [trajPlots.all, 'trajectory'],
    'plots-box2d': [box2dPlots.charts, 'box2d'],
  }[shown] ?? [solverPlots.charts, 'solver'];
  download(chartsToPNG(charts, `${stem()} — ${name}`), `${stem()}-${name}.png`);
});

// ---- the frame loop -----------------------------------------------------------------------
let shownTraj = null;
let shownTrajB = null; // compare mode: B's iterate drawn beside A's
let lastCursorDraw = 0;

// Where a frame's time goes (window.__mcop.perf.parts: the worst and the total per part).
function part(name, fn) {
  const t = performance.now();
  fn();
  const d = performance.now() - t;
  const p = (perf.parts[name] ??= { max: 0, total: 0, n: 0 });
  p.max = Math.max(p.max, d);
  p.total += d;
  p.n++;
}

function flush() {
  if (dirty.has('trajectory') || dirty.has('scene') || dirty.has('compare')) {
    const traj = shownTrajectory();
    const trajB = compareTrajectory();
    const newA = traj !== shownTraj || dirty.has('scene');
    const newB = trajB !== shownTrajB || dirty.has('scene') || dirty.has('compare');
    if (newA) {
      shownTraj = traj;
      part('scene.setTrajectory', () => scene.setTrajectory(traj));
    }
    if (newB) {
      shownTrajB = trajB;
      part('scene.setCompare', () => scene.setCompare(trajB ? { trajectory: trajB, label: 'B' } : null));
      dirty.add('compareUI');
    }
    if (newA || newB) {
      // one timeline for both: the longer horizon's
      playback.duration = Math.max(duration(traj), trajB ? duration(trajB) : 0);
      setTime(Math.min(playback.t, playback.duration));
      part('trajPlots.update', () => trajPlots.update(traj, trajB));
      $('#plots').dataset.knots = String(traj?.n ?? 0);
      $('#plots').dataset.points = String(trajPlots.points);
    }
    if (dirty.has('trajectory') || dirty.has('scene')) mark('ghosts', 'playbar', 'box2d');
  }
  if (dirty.has('ghosts')) {
    part('scene.setGhosts', () => scene.setGhosts(ghostList()));
    dirty.add('overlay');
  }
  if (dirty.has('goals')) scene.setGoals(S.goals);
  if (dirty.has('previous')) {
    scene.setPrevious(S.previous ? { trajectory: S.previous.trajectory, label: `${S.previous.label} (${S.previous.detail})` } : null);
    const box = $('#opt-previous');
    // off (and disabled) while there is no previous run; on when one appears, unless unticked
    box.disabled = !S.previous;
    box.checked = !!S.previous && previousWanted;
    scene.setOptions(viewOptions());
    box.closest('label').title = S.previous ? `${S.previous.label} — ${S.previous.detail}, in grey (O)` : 'No previous run yet: a reset or a parameter change keeps the last solution here (O)';
    dirty.add('overlay');
  }
  if (dirty.has('box2d')) part('renderBox2D', renderBox2D);
  if (dirty.has('timeline')) part('renderTimeline', renderTimeline);
  if (dirty.has('plots') || dirty.has('plotsB')) {
    part('solverPlots.update', () => solverPlots.update(S.initial, S.iterations, compareB(), S.outers));
    $('#plots').dataset.iterations = String(S.iterations.length);
  }
  if (dirty.has('plots') || dirty.has('timeline')) {
    const n = latestIterationNumber();
    const lone = n >= 0 && !S.iterations.some((x) => x.iteration === n) ? S.backwards.get(n) ?? null : null;
    part('iterTable.update', () => iterTable.update(S.initial, S.iterations, lone, S.selection, ['converged', 'stopped', 'failed'].includes(S.sessionState)));
  }
  if (dirty.has('trajplots')) {
    trajPlots.refresh();
    box2dPlots.refresh();
  }
  if (dirty.has('inspectors')) {
    const n = shownIteration();
    const bw = n == null ? null : S.backwards.get(n) ?? S.iterations.find((x) => x.iteration === n);
    part('backwardInspector', () => {
      backwardInspector.setContext(S.model, shownTrajectory() ?? S.initial?.trajectory);
      // while a run streams in, a knot's matrices wait (set before show()); when it has paused or
      // ended, the shown (final) iterate's are fetched (after show(), not the iterate before)
      const running = S.sessionState === 'running';
      if (running) backwardInspector.setRunning(true);
      backwardInspector.show(bw?.knots?.length ? bw : null);
      // a knot picked before there was a backward pass (a lesson step's view): marked now
      if (heatmapKnot != null && backwardInspector.data && backwardInspector.selectedKnot == null) {
        const k = Math.min(heatmapKnot, backwardInspector.data.knots.length - 1);
        heatmapKnot = null;
        backwardInspector.selectKnot(k);
      }
      if (!running) backwardInspector.setRunning(false);
    });
    const done = n != null && S.iterations.some((x) => x.iteration === n);
    const final = !done && n === latestIterationNumber() && ['converged', 'stopped', 'failed'].includes(S.sessionState);
    const it = done ? S.iterations.find((x) => x.iteration === n) : null;
    const note = final
      ? `no line search: the session ${S.sessionState} at this backward pass`
      : it && it.accepted === false
        ? 'none accepted: the iterate stays, the regularisation rises'
        : '';
    part('forwardInspector', () => forwardInspector.show(bw ?? null, n == null ? [] : trialsOf(n), n ?? undefined, note));
  }
  if (dirty.has('kkt')) {
    // the iterate changed (or the run paused, ended): asked for again, at most every 500 ms while running
    kktInspector.setRunning(S.sessionState === 'running');
    if (dirty.has('kktIterate')) kktInspector.invalidate();
    else kktInspector.pump();
  }
  if (dirty.has('compareUI')) renderCompare();
  if (dirty.has('buttons')) renderButtons();
  if (dirty.has('badges')) renderBadges();
  if (dirty.has('overlay')) renderOverlay();
  if (dirty.has('playbar')) renderPlaybar();
  dirty.clear();
}

function frame(ts) {
  perf.rafTicks++;
  if (playback.playing) {
    if (playback.last != null) {
      let t = playback.t + ((ts - playback.last) / 1000) * playback.speed;
      if (t > playback.duration) {
        if (playback.loop) t = playback.duration > 0 ? t % playback.duration : 0;
        else {
          t = playback.duration;
          playback.playing = false;
        }
      }
      setTime(t);
      if (ts - lastCursorDraw > 200) {
        lastCursorDraw = ts;
        dirty.add('cursorPlots');
      }
    }
    playback.last = ts;
  }
  const cursorNow = dirty.has('cursorPlots') || (!playback.playing && dirty.has('cursor'));
  const t0 = performance.now();
  if (dirty.size) flush();
  if (cursorNow) {
    trajPlots.redrawCursor();
    box2dPlots.redrawCursor();
  }
  const t1 = performance.now();
  // new data waits up to 150 ms for a render while a run streams in (interaction never waits)
  if (scene.render(S.sessionState === 'running' && !playback.playing ? 150 : 0)) {
    perf.frames++;
    const d = performance.now() - t1;
    const p = (perf.parts['scene.render'] ??= { max: 0, total: 0, n: 0 });
    p.max = Math.max(p.max, d);
    p.total += d;
    p.n++;
  }
  const t2 = performance.now();
  // the main thread's work per animation frame (the browser test reports the worst)
  perf.maxFlushMs = Math.max(perf.maxFlushMs, t1 - t0);
  perf.maxRenderMs = Math.max(perf.maxRenderMs, t2 - t1);
  // the batch of events just drawn: the stream worker may send the next
  stream?.ack();
  compare.b?.ack();
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

// ---- for tests (web/tests/run.mjs) and curious learners -----------------------------------
function snapshot() {
  const trialsSeen = [...S.trials.values()].reduce((a, l) => a + l.length, 0);
  return {
    sessionId: S.session?.id ?? null,
    lesson: S.session?.lesson ?? S.lesson?.id ?? null,
    step: S.session?.step ?? S.stepNumber,
    sessionState: S.sessionState,
    pending: S.pending,
    connection: S.connection,
    statusMessage: S.statusMessage,
    lessons: S.lessons.map((l) => l.id),
    model: S.model ? { robot: S.model.robot, planar: S.model.planar, T: S.model.T, nq: S.model.nq, nv: S.model.nv, visuals: S.model.visuals.length } : null,
    initial: S.initial ? { reason: S.initial.reason, cost: S.initial.cost, warm: S.initial.warm ?? null, params: { ...(S.initial.params ?? {}) } } : null,
    epoch: S.epoch,
    iterations: S.iterations.length,
    lastIteration: S.iterations.at(-1) ? { iteration: S.iterations.at(-1).iteration, costAfter: S.iterations.at(-1).costAfter } : null,
    backwards: S.backwards.size,
    trials: trialsSeen,
    checks: S.checks ? {
      passed: S.checks.passed, iteration: S.checks.iteration, results: S.checks.results.map((r) => ({ kind: r.kind, passed: r.passed })),
      figures: Array.isArray(S.checks.figures) ? S.checks.figures.map((f) => ({ name: f.name, applies: f.applies !== false, passed: !!f.passed, measured: f.measured ?? null, params: f.params ?? {} })) : null,
    } : null,
    selection: S.selection,
    lastEvent: S.lastEvent,
    eventCounts: { ...S.eventCounts },
    lastEventId: stream?.lastId ?? 0,
    params: lessonPanel.values(),
    playback: { t: playback.t, playing: playback.playing, duration: playback.duration },
    box2d: box2dSnapshot(),
    rate: { wanted: rate.wanted, supported: rate.supported, applied: rate.applied, posts: rate.posts },
    warmStart: lessonPanel.warmStart(),
    goals: S.goals.length,
    previous: S.previous ? { label: S.previous.label, iterations: S.previous.iterations } : null,
    kept: backwardInspector.kept ? [...backwardInspector.kept] : null,
    table: { rows: Number($('#plots-table').dataset.rows), initial: $('#plots-table').dataset.initial === 'true' },
  };
}

function box2dSnapshot() {
  const shown = shownBox2D();
  return {
    available: S.box2d.available,
    unavailable: S.box2d.unavailable,
    enabled: S.box2d.enabled,
    wanted: box2dPref.wanted,
    mode: box2dPref.mode,
    replays: S.box2d.replays.size,
    shown: shown ? { key: shown.key, iteration: shown.event.iteration, error: shown.event.error ?? null } : null,
  };
}

window.__mcop = {
  get state() {
    return snapshot();
  },
  sceneSummary: () => scene.summary(),
  // the trajectory charts (q, v, u over time): ticks per axis, axis labels, series, points drawn
  trajectoryPlots: () => trajPlots.charts.map((c) => ({
    id: c.box.id,
    height: c.u?.height ?? 0,
    series: c.u ? c.u.series.length - 1 : 0,
    points: c.u?.data[0]?.length ?? 0,
    ticks: (c.u?.axes ?? []).map((a) => (a._splits ?? []).length),
    labels: (c.u?.axes ?? []).map((a) => a.label ?? ''),
    legend: (c.u?.series ?? []).slice(1).map((x) => x.label),
  })),
  // the centroidal-momentum chart (Trajectory tab): whether it is drawn (shown, with points), its
  // series, points drawn and knots of the shown trajectory, whether it shows m·ċ (linear) or L_G,
  // and the largest |L_z| it draws (N·m·s; null when it shows m·ċ) and over all knots
  momentumPlot: () => {
    const c = trajPlots.h;
    const m = trajPlots.momentum;
    const points = c.u?.data?.[0]?.length ?? 0;
    let lzMax = null;
    if (c.u && !m.linear) for (const v of c.u.data[3] ?? []) if (Number.isFinite(v)) lzMax = Math.max(lzMax ?? 0, Math.abs(v));
    return {
      drawn: !!(c.u && !c.box.hidden && c.box.offsetParent && points > 0),
      shown: !c.box.hidden,
      linear: !!m.linear,
      title: c.title,
      series: (c.u?.series ?? c.opts.series).slice(1).map((x) => x.label),
      labels: (c.u?.axes ?? []).map((a) => a.label ?? ''),
      ticks: (c.u?.axes ?? []).map((a) => (a._splits ?? []).length),
      points,
      knots: m.knots ?? 0,
      lzMax,
      lzMaxKnots: m.lzMax ?? null,
    };
  },
  setMomentumLinear: (on) => trajPlots.setMomentumLinear(on),
  streamStats: () => stream?.stats ?? null,
  modelNames: () => ({ state: S.model?.stateNames ?? null, control: S.model?.controlNames ?? null }),
  // the model's visual elements: name and the link each rides on (in the order of placements)
  modelVisuals: () => (S.model?.visuals ?? []).map((v) => ({ name: v.name, link: v.link })),
  // the model event's phases (knots, dynamics, contacts, friction), as the server sent them
  modelPhases: () => S.model?.phases ?? null,
  // show knot k of the shown trajectory (as a click on the heatmap does)
  showKnot: (k) => {
    setPlaying(false);
    const t = shownTrajectory()?.t?.[k];
    if (Number.isFinite(t)) setTime(t);
    return t ?? null;
  },
  project: (p) => scene.project(p),
  plotsThreshold: () => S.model?.stopThreshold ?? null,  // the problem's solver.stop
  plots: () => ({
    x: [...solverPlots.x],
    knots: shownTraj?.n ?? 0,
    // the shown charts (the consistency chart only with held contact points)
    charts: solverPlots.charts.filter((c) => !c.box.hidden).map((c) => ({ id: c.box.id, height: c.u?.height ?? 0, ticks: (c.u?.axes ?? []).map((a) => (a._splits ?? []).length) })),
    zeroMarkers: solverPlots.zeroMarkers ?? 0,
    // the physical consistency chart: shown, its finite points per session, the outer rounds
    // marked (per session, as the events say) and drawn (marks in its overlay, per session)
    consistency: {
      shown: !solverPlots.consistency.box.hidden,
      points: { ...solverPlots.consistencyPoints },
      max: { ...solverPlots.consistencyMax },
      outerRounds: { ...solverPlots.outerMarks },
      drawn: Object.fromEntries(['A', 'B'].map((k) => [k, [...solverPlots.consistency.box.querySelectorAll(`.outer-mark[data-session="${k}"]:not([hidden])`)].length])),
      legend: [...solverPlots.consistency.box.querySelectorAll('.u-legend tr[data-testid]')].map((r) => r.dataset.testid),
    },
    outers: S.outers.map((o) => ({ iteration: o.iteration, round: o.round, violation: o.violation, penalty: o.penalty })),
    threshold: solverPlots.stop.threshold,
  }),
  box2d: () => ({
    ...box2dSnapshot(),
    scene: scene.summary().box2d,
    deviation: {
      series: box2dPlots.labels.length,
      labels: [...box2dPlots.labels],
      points: box2dPlots.points,
      // what the chart draws (null until its tab has been shown once)
      drawn: box2dPlots.chart.u ? { series: box2dPlots.chart.u.series.length - 1, points: box2dPlots.chart.u.data[0]?.length ?? 0 } : null,
    },
    caption: $('#box2d-caption').textContent,
  }),
  // the server's stamps (µs) of the iteration events so far (the run speed is visible in them)
  iterationStamps: () => S.iterations.map((it) => it.stamp),
  // the KKT panel: what it shows (knot, kind, nv, nc, rank, state, fetches so far), and open it on knot k
  kkt: () => kktInspector.snapshot(),
  showKkt: (k) => {
    if (Number.isInteger(k)) selectKnot(k);
    setInspectorView('kkt');
    return kktInspector.knot;
  },
  setInspectorView,
  // compare mode: what it shows ({active, a, b, legend, plots, scene}); open it (B's values, else A's) or close it
  compare: () => compareSnapshot(),
  openCompare: (values) => openCompare(values ?? null),
  closeCompare: () => closeCompare(),
  perf,
  select,
  setPlaying,
  openProblem,
  askProblem,
  loadProblemMenu,
};

performance.mark('mcop:views-created');
loadLessons().catch((err) => {
  showMessage(`cannot load the lessons: ${err.message}`, 'error', 0);
  lessonPanel.clear('The server did not answer GET /api/lessons.');
});
