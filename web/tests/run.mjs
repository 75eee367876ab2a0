#!/usr/bin/env node
// Browser test of the viewer in real headless Chromium (Debian's /usr/bin/chromium, WebGL through
// SwiftShader), driven by playwright-core. Plain Node, no test framework:
//
//   node web/tests/run.mjs --sandbox build/bin/sandbox --web build/web --lessons lessons \
//        [--artifacts DIR] [--chromium /usr/bin/chromium] [--lesson ID] [--walks ID,…]
//
// Starts `sandbox serve --port 0`, opens the page and walks through one lesson step: backward half
// (the inspector fills before any line-search trial), forward half (iteration 0 — the API's
// 0-based numbering, as the chips and the table — in the plots, the iteration table),
// reset and run to convergence (every check green); checks the scene holds one drawn object per
// visual element, that the WebGL canvas is not blank, the Box2D overlay of lesson 02 (a second
// robot, the deviation plot, the toggle disabled for a model that is not planar), the run-speed
// control (a paced run of lesson 02 can be paused before it converges), the warm-start checkbox
// (its PATCH carries warm_start), a broken lesson folder listed in the picker (a second server on
// a copy of the lessons), and that the console stayed clean. Issue 13 (the viewer as a student
// uses it): labelled matrices and heatmaps, no request for matrices the server no longer keeps,
// force and impulse arrows at a fixed scale, the floor, goals that move with their parameter, the
// previous solution's ghost, a 1000-knot humanoid that stays responsive (Pause asserted), ticks
// on the trajectory plots, the figures of the text. Lesson 03 walked as its text tells it (pause
// within a run, backward alone, the iterations and matrices the text names, DDP and FDDP from an
// infeasible guess), every number from its figures; lesson 06 the same way (the KKT panel each
// step opens by itself: blocks, size, rank, residual, forces, a loop's rows, its knot field).
// Compare mode: a second session B of a step (the button, B's form, Run both, the legend, both
// sessions' series in the plots, B's robot, the summary against GET /api/sessions/{id}, closing
// deletes B), and a step whose `view` asks for it (the lesson's answer extended by the test).
// Lesson 08 (two formulations): compare opened by the step, both sessions' physical consistency
// in the convergence plot, the single formulation's outer rounds marked, the table's consistency
// column, the KKT panel of forces as decision variables.
// Lesson 10 (a floating base): step 1 drawn without a support polygon; step 2 solved, the support
// polygon of the four feet, the CoM's ground point inside it where the figures put it, its path.
// Lesson 11 (quadruped gaits): the trot knot by knot, cones and force arrows on four feet, then on
// a diagonal pair, the other diagonal the next swing, every force inside its cone, only the swing
// knot's own phase goals drawn (and the global ones); mu = 0.2 through the panel: the `initial`
// event's phases carry it, every cone drawn at μ = 0.2 at once and after the re-solve's first
// iteration; the walk (mu back, one PATCH): its phases from the `initial` event, one foot lifted.
// Lesson 12 (a humanoid walks), step 2: the walk with the L_z cost, checks green, the momentum
// chart (L_G over time, every knot) whose largest |L_z| is the lz figure, each single-support force
// arrow at its sole's centre of pressure (within the sole, in its plane, at its height); with
// --walks also momentum_weight = 0, the chart's largest |L_z| the free_lz figure.
// --walks 11,12 runs only those lessons' walk-throughs (after the page load), to iterate faster.
// Prints the page load time and the playback frame rate. Exit 0 on success,
// 1 on failure, 77 when Chromium is missing (ctest SKIP_RETURN_CODE).
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import readline from 'node:readline';

const started = Date.now();
const TOTAL_BUDGET_MS = 140_000;

function parseArgs(argv) {
  const out = { chromium: '/usr/bin/chromium', artifacts: path.join(os.tmpdir(), 'mcop-browser-artifacts') };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (!a.startsWith('--')) throw new Error(`unexpected argument '${a}'`);
    const key = a.slice(2);
    const value = argv[i + 1];
    if (value === undefined || value.startsWith('--')) throw new Error(`${a} needs a value`);
    out[key] = value;
    i++;
  }
  for (const need of ['sandbox', 'web', 'lessons']) if (!out[need]) throw new Error(`--${need} is required`);
  return out;
}

let args;
try {
  args = parseArgs(process.argv.slice(2));
} catch (err) {
  console.error(`usage error: ${err.message}`);
  console.error('usage: node run.mjs --sandbox EXE --web DIR --lessons DIR [--artifacts DIR] [--chromium PATH] [--lesson ID] [--walks ID,…]');
  process.exit(2);
}

if (!fs.existsSync(args.chromium)) {
  console.log(`SKIP: ${args.chromium} not found (apt-get install chromium)`);
  process.exit(77);
}

let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (err) {
  console.error(`FAIL: playwright-core is not installed (run npm ci in web/): ${err.message}`);
  process.exit(1);
}

fs.mkdirSync(args.artifacts, { recursive: true });
const log = (...a) => console.log(`[${((Date.now() - started) / 1000).toFixed(1).padStart(5)} s]`, ...a);

// ---- cleanup, whatever happens --------------------------------------------------------------
let server = null;
const servers = []; // every server started (the main one, and the one on a broken lessons copy)
const tempDirs = [];
let context = null;
let userDataDir = null;
let cleaning = null;

async function cleanup() {
  if (cleaning) return cleaning;
  cleaning = (async () => {
    if (context) await context.close().catch(() => {});
    await Promise.all(servers.map((proc) => stopServer(proc)));
    if (userDataDir) fs.rmSync(userDataDir, { recursive: true, force: true });
    for (const d of tempDirs) fs.rmSync(d, { recursive: true, force: true });
  })();
  return cleaning;
}

async function stopServer(proc) {
  if (!proc || proc.exitCode !== null || proc.signalCode !== null) return;
  proc.kill('SIGTERM');
  const exited = await Promise.race([
    new Promise((r) => proc.once('exit', () => r(true))),
    new Promise((r) => setTimeout(() => r(false), 3000)),
  ]);
  if (!exited) proc.kill('SIGKILL');
}

async function finish(code, message) {
  if (message) (code ? console.error : console.log)(message);
  await cleanup();
  process.exit(code);
}

const watchdog = setTimeout(() => finish(1, `FAIL: the whole run exceeded ${TOTAL_BUDGET_MS / 1000} s`), TOTAL_BUDGET_MS);
process.on('SIGINT', () => finish(1, 'FAIL: interrupted'));
process.on('SIGTERM', () => finish(1, 'FAIL: terminated'));

class Failure extends Error {}
const check = (cond, message) => {
  if (!cond) throw new Failure(message);
};

// ---- the server -----------------------------------------------------------------------------
const serverLog = [];
// `sandbox serve --help`, once: which flags this server knows.
let helpText = null;
function serverHelp() {
  if (helpText == null) {
    const r = spawnSync(args.sandbox, ['serve', '--help'], { encoding: 'utf8', timeout: 10_000 });
    helpText = `${r.stdout ?? ''}${r.stderr ?? ''}`;
  }
  return helpText;
}

// lessons: the lessons folder (default --lessons), extra: more flags; resolves to the server's base URL.
function startServer(lessons = args.lessons, extra = []) {
  return new Promise((resolve, reject) => {
    // ../shared's robots (the mesh step) lie outside the assets and lessons: a server that opens
    // robot files only under its folders and --allow ones is told about them
    const allow = fs.existsSync(SHARED_SOLO12) && serverHelp().includes('--allow') ? ['--allow', SHARED_DIR] : [];
    const argv = ['serve', '--port', '0', '--web', path.resolve(args.web), '--lessons', path.resolve(lessons), ...allow, ...extra];
    log(`starting ${args.sandbox} ${argv.join(' ')}`);
    // Meshes of ../shared's robots (example-robot-data's package:// URIs), for the mesh step.
    const env = { ...process.env };
    if (fs.existsSync(SHARED_SOLO12)) env.MCOP_PACKAGE_DIRS = `example-robot-data=${SHARED_DIR}`;
    const server = spawn(args.sandbox, argv, { stdio: ['ignore', 'pipe', 'pipe'], env });
    servers.push(server);
    const timer = setTimeout(() => reject(new Failure(`the server did not print 'listening on http://…' within 20 s\n${serverLog.join('\n')}`)), 20_000);
    server.once('error', (err) => {
      clearTimeout(timer);
      reject(new Failure(`cannot start the server: ${err.message}`));
    });
    server.once('exit', (code, signal) => {
      clearTimeout(timer);
      reject(new Failure(`the server exited (code ${code}, signal ${signal})\n${serverLog.join('\n')}`));
    });
    readline.createInterface({ input: server.stderr }).on('line', (line) => {
      serverLog.push(`stderr: ${line}`);
      if (serverLog.length > 200) serverLog.shift();
    });
    readline.createInterface({ input: server.stdout }).on('line', (line) => {
      serverLog.push(`stdout: ${line}`);
      if (serverLog.length > 200) serverLog.shift();
      const m = line.match(/listening on (https?:\/\/\S+)/);
      if (m) {
        clearTimeout(timer);
        resolve(m[1].replace(/\/$/, ''));
      }
    });
  });
}

// ---- helpers in the page --------------------------------------------------------------------
const state = (page) => page.evaluate(() => window.__mcop?.state ?? null);

async function waitState(page, predicateSource, what, timeout = 15_000) {
  try {
    await page.waitForFunction(predicateSource, null, { timeout, polling: 50 });
  } catch {
    const s = await state(page).catch(() => null);
    throw new Failure(`timed out after ${timeout / 1000} s waiting for ${what}; state: ${JSON.stringify(s)}`);
  }
}

async function click(page, selector, what) {
  try {
    await page.waitForSelector(`${selector}:not([disabled])`, { timeout: 10_000 });
  } catch {
    const s = await state(page);
    throw new Failure(`${what}: ${selector} stayed disabled; state: ${JSON.stringify(s)}`);
  }
  await page.click(selector);
}

// The iteration table of the plots panel (its Table tab): rows by kind, the iteration rows' keys,
// the header and the cells.
function iterationTable(page) {
  return page.evaluate(() => {
    const trs = [...document.querySelectorAll('#iter-table tbody tr')];
    const its = trs.filter((t) => t.dataset.kind === 'iteration');
    return {
      initial: trs.filter((t) => t.dataset.kind === 'initial').length,
      iterations: its.length,
      backward: trs.filter((t) => t.dataset.kind === 'backward').length,
      keys: its.map((t) => t.dataset.key),
      firstIter: trs[0]?.children[0]?.textContent ?? null,
      head: [...document.querySelectorAll('#iter-table thead th')].map((th) => th.textContent),
      rows: its.map((t) => [...t.children].map((td) => td.textContent)),
      caption: document.querySelector('#iter-table-caption')?.textContent ?? '',
    };
  });
}

async function shot(page, name, options = {}) {
  const file = path.join(args.artifacts, name);
  await page.screenshot({ path: file, ...options });
  return file;
}

// Pixel variance of a PNG screenshot of the canvas, decoded by the browser itself.
async function canvasVariance(page) {
  const png = await page.locator('#view-canvas').screenshot({ path: path.join(args.artifacts, 'canvas.png') });
  return page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = document.createElement('canvas');
    c.width = bitmap.width;
    c.height = bitmap.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const { data } = ctx.getImageData(0, 0, c.width, c.height);
    let n = 0;
    let sum = 0;
    let sum2 = 0;
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) {
      const y = 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
      sum += y;
      sum2 += y * y;
      n++;
      if (colours.size < 5000) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    }
    const mean = sum / n;
    return { variance: sum2 / n - mean * mean, mean, colours: colours.size, width: c.width, height: c.height };
  }, png.toString('base64'));
}

// Frames drawn per second while the trajectory plays, over ~2 s.
async function measurePlayback(page) {
  await page.evaluate(() => window.__mcop.setPlaying(true));
  const fps = await page.evaluate(
    () =>
      new Promise((resolve) => {
        const perf = window.__mcop.perf;
        const f0 = perf.frames;
        const t0 = performance.now();
        let ticks = 0;
        const tick = (now) => {
          ticks++;
          if (now - t0 < 2000) requestAnimationFrame(tick);
          else resolve({ raf: (ticks * 1000) / (now - t0), drawn: ((perf.frames - f0) * 1000) / (now - t0), playing: window.__mcop.state.playback.playing });
        };
        requestAnimationFrame(tick);
      }),
  );
  await page.evaluate(() => window.__mcop.setPlaying(false));
  return fps;
}

// A 7-joint arm turning about z: not planar, so the Box2D toggle must be disabled with the
// server's reason as its tooltip.
const ARM7_PROBLEM = `robot: {urdf: robots/arm7.urdf, root: fixed}
horizon: {knots: 20, dt: 0.01}
initial_state: {q: neutral, v: zero}
costs:
  - {type: control, weight: 0.001, stage: running}
solver: {name: fddp, max_iterations: 2}
`;

// The Box2D overlay on the pendulum swing-up: after convergence the toggle replays the iterate in
// Box2D, a second robot is drawn over ours and the deviation plot has one series per coordinate
// over the T + 1 knots; the choice is remembered by the next session; off hides the ghost.
const BOX2D_LESSON = '02-backward-pass';

async function box2dWalkThrough(page, options) {
  if (!options.includes(BOX2D_LESSON)) {
    log(`Box2D overlay: skipped (no lesson ${BOX2D_LESSON})`);
    return;
  }
  const box2d = () => page.evaluate(() => window.__mcop.box2d());
  const before = await state(page);
  await page.selectOption('#lesson-select', BOX2D_LESSON);
  await waitState(
    page,
    `(() => { const s = window.__mcop.state; return s.sessionId !== ${JSON.stringify(before.sessionId)} && s.lesson === ${JSON.stringify(BOX2D_LESSON)}
       && s.model && s.initial && s.connection === 'connected' && s.box2d.available != null; })()`,
    `a session of ${BOX2D_LESSON} and its Box2D availability`,
  );
  let b = await box2d();
  check(b.available === true, `${BOX2D_LESSON}: Box2D is not available: ${JSON.stringify(b)}`);
  check(!b.enabled && !b.scene.drawn, `${BOX2D_LESSON}: the Box2D overlay is on before the toggle: ${JSON.stringify(b)}`);
  await click(page, '#btn-run', 'run (Box2D lesson)');
  try {
    await page.waitForFunction(() => ['converged', 'stopped', 'failed', 'diverged'].includes(window.__mcop.state.sessionState) && window.__mcop.state.checks, null, { timeout: 60_000, polling: 100 });
  } catch {
    throw new Failure(`${BOX2D_LESSON}: the run did not end within 60 s; state: ${JSON.stringify(await state(page))}`);
  }
  let s = await state(page);
  check(s.sessionState === 'converged', `${BOX2D_LESSON}: the run ended '${s.sessionState}' (${s.statusMessage})`);
  const box2dEvents = s.eventCounts.box2d ?? 0;

  // On: a box2d event for the converged iterate, the second robot, the deviation plot.
  await page.waitForSelector('#opt-box2d:not([disabled])', { timeout: 10_000 });
  await page.check('#opt-box2d');
  await waitState(
    page,
    `(() => { const s = window.__mcop.state; return (s.eventCounts.box2d ?? 0) > ${box2dEvents} && window.__mcop.box2d().scene.drawn; })()`,
    'the box2d event and the Box2D robot',
  );
  await page.click('#plots [data-tab=plots-box2d]');
  await page.waitForFunction(() => window.__mcop.box2d().deviation.drawn?.points > 0, null, { timeout: 10_000 }).catch(() => {});
  s = await state(page);
  b = await box2d();
  const summary = await page.evaluate(() => window.__mcop.sceneSummary());
  check(b.enabled && b.wanted && b.mode === 'closed_loop' && b.shown && !b.shown.error, `Box2D on: ${JSON.stringify(b)}`);
  check(b.scene.objects === s.model.visuals && b.scene.knots === s.model.T + 1,
    `the Box2D robot is not one drawn object per visual element over T + 1 knots: ${JSON.stringify(b.scene)} (model ${JSON.stringify(s.model)})`);
  check(summary.box2d.drawn && summary.objects === s.model.visuals, `the scene lost our robot beside Box2D's: ${JSON.stringify(summary)}`);
  const dev = b.deviation;
  check(dev.series === s.model.nv && dev.labels.every((l) => /\[(rad|m)\]$/.test(l)),
    `the deviation plot has ${dev.series} series (${dev.labels.join(', ')}), expected ${s.model.nv} with units`);
  check(dev.points === s.model.T + 1 && dev.drawn?.series === dev.series && dev.drawn?.points === dev.points,
    `the deviation plot has ${dev.points} points (drawn ${JSON.stringify(dev.drawn)}), expected ${s.model.T + 1}`);
  const attrs = await page.$eval('#plots-box2d', (e) => ({ series: Number(e.dataset.series), points: Number(e.dataset.points) }));
  check(attrs.series === dev.series && attrs.points === dev.points, `#plots-box2d data attributes ${JSON.stringify(attrs)}`);
  check(/max joint error .*final joint error .*max translation error/.test(b.caption), `the Box2D caption: '${b.caption}'`);
  const legend = await page.$$eval('#plot-box2d .u-legend .u-series', (els) => els.length - 1);
  check(legend === dev.series, `the deviation legend lists ${legend} series, expected ${dev.series}`);
  log(`Box2D on: the second robot drawn (${b.scene.objects} object(s), ${b.scene.knots} knots); ` +
    `deviation plot: ${dev.series} series (${dev.labels.join(', ')}) × ${dev.points} points; ${b.caption}`);
  await page.evaluate(() => window.__mcop.setPlaying(false));
  await page.$eval('#scrub', (e) => {
    e.value = String(Number(e.max) * 0.3);
    e.dispatchEvent(new Event('input'));
  });
  await shot(page, '05b-box2d.png');

  // The open-loop replay: another caption, still drawn; then back to closed loop.
  await page.selectOption('#box2d-mode', 'open_loop');
  await page.waitForFunction(() => /^open loop/.test(window.__mcop.box2d().caption), null, { timeout: 5000 }).catch(() => {});
  b = await box2d();
  check(b.mode === 'open_loop' && b.scene.drawn && /^open loop/.test(b.caption), `open-loop replay: ${JSON.stringify(b)}`);
  await page.selectOption('#box2d-mode', 'closed_loop');

  // A model Box2D cannot mirror: the toggle is disabled, the server's reason is its tooltip.
  const arm = await page.evaluate((yaml) => window.__mcop.openProblem(yaml).then((c) => c?.id ?? null), ARM7_PROBLEM);
  if (arm) {
    await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionId === ${JSON.stringify(arm)} && s.model && s.box2d.available != null; })()`, 'the arm7 problem');
    b = await box2d();
    const toggle = await page.$eval('#opt-box2d', (e) => ({ disabled: e.disabled, checked: e.checked, title: e.closest('label').title }));
    check(b.available === false && b.unavailable && toggle.disabled && !toggle.checked && toggle.title === b.unavailable,
      `arm7: the Box2D toggle is not disabled with the reason: ${JSON.stringify({ b, toggle })}`);
    check(!b.scene.drawn && b.wanted, `arm7: ${JSON.stringify(b)}`);
    log(`Box2D on arm7: toggle disabled — "${toggle.title}"`);
  } else {
    log(`Box2D on arm7: skipped (the problem was refused: ${await page.textContent('#message')})`);
  }

  // The next session of the page turns Box2D on again by itself.
  const previous = (await state(page)).sessionId;
  await page.selectOption('#lesson-select', BOX2D_LESSON);
  await waitState(
    page,
    `(() => { const s = window.__mcop.state; return s.sessionId !== ${JSON.stringify(previous)} && s.lesson === ${JSON.stringify(BOX2D_LESSON)}
       && s.box2d.enabled && window.__mcop.box2d().scene.drawn; })()`,
    'Box2D on again in a new session (the remembered choice)',
  );
  b = await box2d();
  check(b.shown?.key === 'initial', `the new session's replay is not the initial guess's: ${JSON.stringify(b.shown)}`);
  log('Box2D remembered: on again in the next session, replaying its initial guess');

  // Off: the ghost is hidden.
  await page.uncheck('#opt-box2d');
  await waitState(page, () => { const x = window.__mcop.box2d(); return !x.enabled && !x.scene.drawn; }, 'the Box2D robot to be hidden');
  b = await box2d();
  const ghost = await page.evaluate(() => window.__mcop.sceneSummary().box2d);
  check(!b.wanted && !ghost.drawn && ghost.forceArrows === 0 && b.deviation.series === 0, `Box2D off: ${JSON.stringify({ b, ghost })}`);
  await page.click('#plots [data-tab=plots-solver]');
  log('Box2D off: the second robot is hidden, the deviation plot empty');
}

// The run speed: the toolbar's control posts POST …/speed {rate} when it changes and right after a
// session opens (the choice is remembered), the summary's rate follows; a run of lesson 02 at 10/s
// can be paused before it converges; back at max the run goes on to convergence. Skipped (with a
// note) when the server answers POST …/speed with 404.
async function paceWalkThrough(page, options, base) {
  if (!options.includes(BOX2D_LESSON)) {
    log(`run speed: skipped (no lesson ${BOX2D_LESSON})`);
    return;
  }
  let s = await state(page);
  // Asked from Node, not the page: a 404 there would be a console error.
  const probe = await fetch(`${base}/api/sessions/${s.sessionId}/speed`, {
    method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ rate: 0 }),
  });
  if (probe.status === 404) {
    log(`run speed: skipped — this server answers POST …/speed with 404 (${(await probe.text()).slice(0, 120)})`);
    return;
  }
  check(probe.ok, `POST …/speed {rate: 0}: HTTP ${probe.status} ${await probe.text()}`);
  const summary = async (id) => (await fetch(`${base}/api/sessions/${id}`)).json();
  const posts = [];
  const onRequest = (req) => {
    if (req.method() === 'POST' && /\/speed$/.test(req.url())) posts.push({ url: req.url(), body: JSON.parse(req.postData() ?? '{}') });
  };
  page.on('request', onRequest);
  try {
    const title = await page.getAttribute('#run-rate-label', 'title');
    check(/iterations per second while running, so you can pause in time/i.test(title), `the speed control's tooltip: '${title}'`);
    const labels = await page.$$eval('#run-rate option', (os) => os.map((o) => o.textContent));
    check(JSON.stringify(labels) === JSON.stringify(['max', '100/s', '30/s', '10/s', '3/s', '1/s']), `the speed options: ${labels.join(', ')}`);

    // A change posts at once; the summary follows.
    await page.selectOption('#run-rate', '10');
    await waitState(page, () => window.__mcop.state.rate.applied === 10, 'the server to take rate 10', 5000);
    let sum = await summary(s.sessionId);
    check(posts.some((p) => p.body.rate === 10 && p.url.includes(`/${s.sessionId}/`)) && sum.rate === 10,
      `after picking 10/s: posts ${JSON.stringify(posts)}, summary rate ${sum.rate}`);

    // A new session gets the remembered rate right after it opens.
    await page.selectOption('#lesson-select', options.find((o) => o !== BOX2D_LESSON) ?? options[0]);
    await waitState(page, `(() => { const st = window.__mcop.state; return st.sessionId !== ${JSON.stringify(s.sessionId)} && st.model; })()`, 'another lesson');
    const other = await state(page);
    await page.selectOption('#lesson-select', BOX2D_LESSON);
    await waitState(
      page,
      `(() => { const st = window.__mcop.state; return st.sessionId !== ${JSON.stringify(other.sessionId)} && st.lesson === ${JSON.stringify(BOX2D_LESSON)}
         && st.model && st.initial && st.connection === 'connected' && st.rate.applied === 10; })()`,
      `a new session of ${BOX2D_LESSON} at 10/s`,
    );
    s = await state(page);
    sum = await summary(s.sessionId);
    check(sum.rate === 10 && posts.some((p) => p.body.rate === 10 && p.url.includes(`/${s.sessionId}/`)),
      `the new session ${s.sessionId} was not given the remembered rate: summary rate ${sum.rate}, posts ${JSON.stringify(posts)}`);
    log(`run speed: 10/s posted on change and to the new session ${s.sessionId} right after it opened; summary rate ${sum.rate}`);

    // Run at 10/s, Pause after the first iterations: paused, not converged.
    const t0 = Date.now();
    await click(page, '#btn-run', 'run (paced)');
    await waitState(page, () => { const st = window.__mcop.state; return st.sessionState === 'running' && st.iterations >= 2; }, 'two paced iterations', 15_000);
    await click(page, '#btn-pause', 'pause (paced run)');
    await waitState(page, () => ['paused', 'converged', 'stopped', 'failed', 'diverged'].includes(window.__mcop.state.sessionState), 'the run to stop after Pause', 10_000);
    s = await state(page);
    const stamps = await page.evaluate(() => window.__mcop.iterationStamps());
    const gaps = stamps.slice(1).map((t, i) => (t - stamps[i]) / 1e3);
    check(s.sessionState === 'paused' && !s.checks, `Pause during a run at 10/s: the session is '${s.sessionState}' after ${s.iterations} iteration(s) (${s.statusMessage})`);
    // The server paces iteration starts 100 ms apart; the stamps are iteration ends, so a span
    // may be short by one iteration's duration (50 ms allowed: the first one also warms up).
    const span = stamps.length > 1 ? (stamps.at(-1) - stamps[0]) / 1e3 : 0;
    check(span >= 100 * (stamps.length - 1) - 50, `iterations at 10/s came ${gaps.map((g) => g.toFixed(0)).join(', ')} ms apart (expected ≈ 100 ms each)`);
    log(`run at 10/s: paused after ${s.iterations} iteration(s) in ${((Date.now() - t0) / 1000).toFixed(2)} s, ` +
      `iterations ${gaps.map((g) => g.toFixed(0)).join(', ')} ms apart, not converged`);
    await shot(page, '05c-paced-paused.png');

    // Back to max: the summary follows, and the run goes on to convergence quickly.
    await page.selectOption('#run-rate', '0');
    await waitState(page, () => window.__mcop.state.rate.applied === 0, 'the server to take rate 0', 5000);
    sum = await summary(s.sessionId);
    check(sum.rate === 0, `after picking max: summary rate ${sum.rate}`);
    await click(page, '#btn-run', 'run (max)');
    try {
      await page.waitForFunction(() => ['converged', 'stopped', 'failed', 'diverged'].includes(window.__mcop.state.sessionState) && window.__mcop.state.checks, null, { timeout: 30_000, polling: 100 });
    } catch {
      throw new Failure(`${BOX2D_LESSON}: the run at max did not end within 30 s; state: ${JSON.stringify(await state(page))}`);
    }
    s = await state(page);
    check(s.sessionState === 'converged', `${BOX2D_LESSON} at max after the pause: '${s.sessionState}' (${s.statusMessage})`);
    log(`run speed max: summary rate 0, the run went on to convergence (${s.iterations} iterations in all)`);
    // The table after this longer run: "initial" and one row per iteration, 0 … n−1.
    await page.click('#plots [data-tab=plots-table]');
    const table = await iterationTable(page);
    check(table.initial === 1 && table.iterations === s.iterations && table.keys[0] === '0' && table.keys.at(-1) === String(s.iterations - 1),
      `the iteration table after the run of ${BOX2D_LESSON}: initial ${table.initial}, ${table.iterations} rows (${table.keys[0]} … ${table.keys.at(-1)}), expected ${s.iterations}`);
    log(`iteration table of ${BOX2D_LESSON}: initial + ${table.iterations} rows (${table.keys[0]} … ${table.keys.at(-1)})` +
      `${table.backward ? `, and the converging backward pass '${s.iterations} bw'` : ''}`);
    await shot(page, '05d-table-02.png');
    await page.click('#plots [data-tab=plots-solver]');
  } finally {
    page.off('request', onRequest);
  }
}

// A lessons folder with a broken lesson (a copy of --lessons plus 09-typo, as tests/server makes
// one) on a second server: the picker lists it as a disabled entry and the lesson panel warns.
async function brokenLessonWalkThrough(problems) {
  const root = fs.mkdtempSync(path.join(os.tmpdir(), 'mcop-lessons-'));
  tempDirs.push(root);
  // The lessons name their robots relative to their folder (../../assets/…): the copy keeps the
  // layout, with the assets beside it linked.
  const dir = path.join(root, path.basename(path.resolve(args.lessons)));
  fs.cpSync(path.resolve(args.lessons), dir, { recursive: true });
  const assets = path.join(path.dirname(path.resolve(args.lessons)), 'assets');
  if (fs.existsSync(assets)) fs.symlinkSync(assets, path.join(root, 'assets'), 'dir');
  fs.mkdirSync(path.join(dir, '09-typo'));
  fs.writeFileSync(path.join(dir, '09-typo', 'lesson.yaml'), 'id: typo\ntitle: T\nsummary: S\nsteps:\n  - {title: x}\n');
  const base = await startServer(dir, fs.existsSync(assets) ? ['--assets', path.join(root, 'assets')] : []);
  const proc = servers.at(-1);
  const listed = await (await fetch(`${base}/api/lessons`)).json();
  check(listed.errors?.length === 1, `the server on the broken copy lists errors ${JSON.stringify(listed.errors)}`);
  const page = await context.newPage();
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console error (broken lessons page): ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`page error (broken lessons page): ${err.stack || err.message}`));
  try {
    await page.goto(`${base}/`, { waitUntil: 'load', timeout: 20_000 });
    await waitState(page, () => window.__mcop?.state?.model != null, 'the first lesson on the broken copy', 20_000);
    const entries = await page.$$eval('#lesson-select option[data-error]', (os) => os.map((o) => ({ text: o.textContent, disabled: o.disabled })));
    check(entries.length === 1 && entries[0].disabled && /^⚠ 09-typo: lesson\.yaml/.test(entries[0].text),
      `the picker does not list the broken lesson as a disabled entry: ${JSON.stringify(entries)}`);
    const panel = await page.$eval('#lesson-errors', (e) => ({ hidden: e.hidden, text: e.textContent }));
    check(!panel.hidden && /09-typo/.test(panel.text) && /did not load/.test(panel.text), `the lesson-errors panel: ${JSON.stringify(panel)}`);
    const s = await state(page);
    check(s.lessons.length === listed.lessons.length && s.sessionState !== 'none', `the other lessons still load: ${JSON.stringify(s.lessons)}`);
    log(`broken lesson: the picker lists '${entries[0].text}' (disabled), the lesson panel warns; ${s.lessons.length} lesson(s) still open`);
    await shot(page, '09-broken-lesson.png');
  } finally {
    await page.close();
    await stopServer(proc);
  }
}

// A humanoid (22 visual elements) for the frame rate: its initial guess falling under gravity is
// enough, nothing is solved. A problem file in the schema of `sandbox solve`, paths relative to the
// assets folder; skipped when the server's assets have no humanoid.
const HUMANOID_PROBLEM = `robot: {urdf: robots/humanoid.urdf, srdf: robots/humanoid.srdf, root: free}
horizon: {knots: 100, dt: 0.01, integrator: euler}
initial_state: {q: half_sitting, v: zero}
phases:
  - {knots: 100, dynamics: free}
costs:
  - {type: state, reference: half_sitting, weight: 1.0, stage: running}
  - {type: control, weight: 0.001, stage: running}
solver: {name: fddp, max_iterations: 5, initial_guess: rollout}
`;

// A quadruped standing on four point contacts with friction-cone costs (μ = 0.7): the initial
// guess (quasi-static torques) already has contact forces; the scene must draw their arrows and
// one friction cone per contact.
const QUADRUPED_PROBLEM = `robot: {urdf: robots/quadruped.urdf, srdf: robots/quadruped.srdf, root: free}
horizon: {knots: 20, dt: 0.02, integrator: euler}
initial_state: {q: standing, v: zero}
phases:
  - knots: 20
    dynamics: contact
    contacts: [{frame: FL_FOOT, type: 3d}, {frame: FR_FOOT, type: 3d},
               {frame: HL_FOOT, type: 3d}, {frame: HR_FOOT, type: 3d}]
costs:
  - {type: state, reference: standing, weight: 1.0, stage: running}
  - {type: control, weight: 0.001, stage: running}
  - {type: friction_cone, frame: FL_FOOT, mu: 0.7, weight: 10.0, stage: running}
  - {type: friction_cone, frame: FR_FOOT, mu: 0.7, weight: 10.0, stage: running}
  - {type: friction_cone, frame: HL_FOOT, mu: 0.7, weight: 10.0, stage: running}
  - {type: friction_cone, frame: HR_FOOT, mu: 0.7, weight: 10.0, stage: running}
  - {type: state, reference: standing, weight: 10.0, stage: terminal}
solver: {name: fddp, max_iterations: 5, initial_guess: quasi_static}
`;

// solo12 of ../shared (beside the repository), drawn from its STL meshes; skipped without it.
const SHARED_DIR = path.resolve(path.dirname(path.resolve(args.lessons)), '..', 'shared');
const SHARED_SOLO12 = path.join(SHARED_DIR, 'robots', 'solo_description', 'robots', 'solo12.urdf');
const SOLO12_PROBLEM = `robot: {urdf: ${SHARED_SOLO12}, root: free}
horizon: {knots: 10, dt: 0.01}
initial_state: {q: neutral, v: zero}
costs:
  - {type: control, weight: 0.001, stage: running}
solver: {name: fddp, max_iterations: 2}
`;

// ---- issue 13: the viewer as a student uses it -------------------------------------------------
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

// The knot's matrices carry the model's names (stateNames, controlNames): Qxx/Vxx state × state,
// Qux/K control × state, Quu control × control; Qx/Vx the state, Qu/k the controls. Tables up to
// 8 × 8, heatmaps beyond; nothing overflows the panel sideways.
async function checkMatrixLabels(page, where) {
  const names = await page.evaluate(() => window.__mcop.modelNames());
  const boxes = await page.$$eval('#bw-matrices .matrix-box', (bs) => bs.map((b) => ({
    name: b.dataset.name, kind: b.dataset.kind, rows: Number(b.dataset.rows), cols: Number(b.dataset.cols),
    colNames: [...b.querySelectorAll('th.col-name')].map((t) => t.textContent),
    rowNames: [...b.querySelectorAll('th.row-name')].map((t) => t.textContent),
  })));
  const overflow = await page.$eval('#bw-matrices', (e) => ({ scroll: e.scrollWidth, client: e.clientWidth }));
  check(overflow.scroll <= overflow.client + 1, `${where}: the matrices overflow the panel sideways (${overflow.scroll} px in ${overflow.client} px)`);
  for (const b of boxes) {
    const large = b.rows > 8 || b.cols > 8;
    check(b.kind === (large ? 'heatmap' : 'table'), `${where}: ${b.name} (${b.rows}×${b.cols}) is drawn as a ${b.kind}`);
  }
  if (!names.state || !names.control) {
    log(`${where}: matrix labels skipped — the model event has no stateNames/controlNames (server without them)`);
    return { boxes, names };
  }
  const S = names.state;
  const U = names.control;
  const want = { Qxx: [S, S], Vxx: [S, S], Qux: [U, S], K: [U, S], Quu: [U, U], Qx: [S], Vx: [S], Qu: [U], k: [U] };
  for (const b of boxes) {
    const w = want[b.name];
    if (!w || b.kind !== 'table') continue;
    if (w.length === 2) {
      check(same(b.rowNames, w[0]) && same(b.colNames, w[1]), `${where}: ${b.name}'s rows/columns are ${JSON.stringify(b.rowNames)} × ${JSON.stringify(b.colNames)}, expected ${JSON.stringify(w[0])} × ${JSON.stringify(w[1])}`);
    } else {
      check(same(b.rowNames, w[0]), `${where}: ${b.name}'s entries are named ${JSON.stringify(b.rowNames)}, expected ${JSON.stringify(w[0])}`);
    }
  }
  return { boxes, names };
}

// A large block (a humanoid's Qxx) is a heatmap: a canvas with its colour bar's range, and the
// pointer over a cell names the value, its row and its column.
async function checkHeatmap(page, names) {
  const canvas = page.locator('#bw-matrices .matrix-box[data-name="Qxx"][data-kind="heatmap"] canvas');
  await canvas.waitFor({ timeout: 10_000 });
  const range = await canvas.getAttribute('data-range');
  check(/…/.test(range ?? ''), `the Qxx heatmap has no colour-bar range (${range})`);
  // its first rows at the top of the (scrolling) matrices panel
  await canvas.evaluate((c) => c.closest('figure').scrollIntoView({ block: 'start' }));
  const bb = await canvas.boundingBox();
  // a cell of the q rows and the v columns (the matrices panel shows the heatmap's first rows)
  const at = await canvas.evaluate((c) => ({ cell: Number(c.dataset.cell), left: Number(c.dataset.left), top: Number(c.dataset.top) }));
  const cols = Number(await page.getAttribute('#bw-matrices .matrix-box[data-name="Qxx"]', 'data-cols'));
  await page.mouse.move(bb.x + at.left + (Math.floor(cols * 0.75) + 0.5) * at.cell, bb.y + at.top + 2.5 * at.cell);
  await page.waitForSelector('#bw-matrices .matrix-box[data-name="Qxx"] .matrix-tip:not([hidden])', { timeout: 5000 });
  const tip = await page.$eval('#bw-matrices .matrix-box[data-name="Qxx"] .matrix-tip', (t) => ({ text: t.textContent, row: t.dataset.row, col: t.dataset.col }));
  check(/^Qxx\[.+, .+\] = /.test(tip.text), `the heatmap's hover text: '${tip.text}'`);
  if (names?.state) check(names.state.includes(tip.row) && names.state.includes(tip.col), `the heatmap's hover names ${tip.row} × ${tip.col}, not state names`);
  return { tip, range };
}

// The 1000-knot humanoid: its events (1.6 MB of JSON per trajectory, one per line-search trial)
// are parsed off the main thread; Pause must register at once while a run streams in.
const HUMANOID_1000 = `robot: {urdf: robots/humanoid.urdf, srdf: robots/humanoid.srdf, root: free}
horizon: {knots: 1000, dt: 0.01, integrator: euler}
initial_state: {q: half_sitting, v: zero}
phases:
  - {knots: 1000, dynamics: free}
costs:
  - {type: state, reference: half_sitting, weight: 1.0, stage: running}
  - {type: control, weight: 0.001, stage: running}
solver: {name: fddp, max_iterations: 60, initial_guess: rollout}
`;
// The Pause click reaches its handler within this of the pointer going down; the page shows the
// session paused within PAUSED_BUDGET_MS of the click (the server ends its half-step first: a
// backward pass or a line search of ~0.2 s on an idle machine, more while CI runs other tests on
// the same two cores); while the run streams in, long tasks take at most LONG_TASK_SHARE of the
// main thread. Before the stream moved to a worker, after 8 iterations on an idle machine:
// 130 ms, 7.3 s and > 100 %; after: 2 ms, 0.17 s and 10 % (2.2 s beside a CI build). The budgets
// keep a margin for a loaded machine and still fail the old viewer.
const PAUSE_BUDGET_MS = 200;
const PAUSED_BUDGET_MS = 4000;
const LONG_TASK_SHARE = 0.5;
const PAUSE_AFTER_ITERATIONS = 5;

async function largeHorizonWalkThrough(page) {
  const created = await page.evaluate((yaml) => window.__mcop.openProblem(yaml).then((c) => c?.id ?? null), HUMANOID_1000);
  check(created, `the 1000-knot humanoid was refused: ${await page.textContent('#message')}`);
  await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionId === ${JSON.stringify(created)} && s.model && s.initial && s.sessionState === 'idle'; })()`, 'the 1000-knot humanoid', 30_000);
  // the trajectory reaches the plots on the next drawn frame
  await page.waitForFunction(() => window.__mcop.plots().knots > 0, null, { timeout: 10_000 }).catch(() => {});
  const knots = await page.evaluate(() => window.__mcop.plots().knots);
  check(knots === 1001, `the 1000-knot humanoid shows ${knots} knots`);
  // In the page: long tasks, and when the pointer went down on Pause vs when its handler ran.
  await page.evaluate(() => {
    const r = (window.__resp = { long: [], pause: null });
    new PerformanceObserver((l) => { for (const e of l.getEntries()) r.long.push(Math.round(e.duration)); }).observe({ type: 'longtask' });
    // the worst frame from here on (the model's first drawing, shaders compiled, is before)
    window.__mcop.perf.maxFlushMs = 0;
    window.__mcop.perf.maxRenderMs = 0;
    const pause = document.querySelector('#btn-pause');
    pause.addEventListener('pointerdown', (e) => { r.down = { stamp: e.timeStamp, handled: performance.now() }; }, true);
    pause.addEventListener('click', () => { r.pause = { handled: performance.now() }; }, true);
  });
  const requests = [];
  const onRequest = (req) => requests.push({ at: Date.now(), method: req.method(), url: req.url() });
  page.on('request', onRequest);
  const t0 = Date.now();
  await click(page, '#btn-run', 'run (1000-knot humanoid)');
  await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionState === 'running' && s.iterations >= ${PAUSE_AFTER_ITERATIONS}; })()`,
    `${PAUSE_AFTER_ITERATIONS} iterations of the 1000-knot humanoid`, 60_000);
  const shown = await state(page);
  const b = await page.locator('#btn-pause').boundingBox();
  const clickAt = Date.now();
  await page.mouse.click(b.x + b.width / 2, b.y + b.height / 2);
  await waitState(page, () => window.__mcop.state.sessionState !== 'running', 'the 1000-knot run to stop after Pause', 20_000);
  const pausedAt = Date.now();
  page.off('request', onRequest);
  const st = await state(page);
  const r = await page.evaluate(() => window.__resp);
  const post = requests.find((q) => q.method === 'POST' && /\/pause$/.test(q.url));
  check(r.down && r.pause, `the Pause click did not reach its handler: ${JSON.stringify(r)}`);
  const inputDelay = r.down.handled - r.down.stamp;
  const toHandler = r.pause.handled - r.down.stamp;
  check(st.sessionState === 'paused', `Pause during the 1000-knot run: the session is '${st.sessionState}' (${st.statusMessage})`);
  check(post, 'Pause sent no POST …/pause');
  check(toHandler <= PAUSE_BUDGET_MS, `the Pause click took ${toHandler.toFixed(0)} ms from the pointer going down to its handler (input delay ${inputDelay.toFixed(0)} ms); budget ${PAUSE_BUDGET_MS} ms`);
  check(pausedAt - clickAt <= PAUSED_BUDGET_MS, `the page showed the 1000-knot session paused ${pausedAt - clickAt} ms after the click; budget ${PAUSED_BUDGET_MS} ms`);
  const longest = Math.max(0, ...r.long);
  const busy = r.long.reduce((a, x) => a + x, 0);
  check(busy <= LONG_TASK_SHARE * (pausedAt - t0), `long tasks took ${busy} ms of the main thread over the ${pausedAt - t0} ms run (budget ${LONG_TASK_SHARE * 100} %)`);
  const perf = await page.evaluate(() => ({ ...window.__mcop.perf, parts: undefined }));
  const stats = await page.evaluate(() => window.__mcop.streamStats());
  log(`1000-knot humanoid: ${shown.iterations} iteration(s) shown ${((clickAt - t0) / 1000).toFixed(1)} s after Run; Pause registered ` +
    `${toHandler.toFixed(0)} ms after the pointer went down (input delay ${inputDelay.toFixed(0)} ms), POST …/pause ${post.at - clickAt} ms after the click was sent, ` +
    `shown paused ${pausedAt - clickAt} ms after it, after ${st.iterations} iteration(s); main thread: ${r.long.length} long task(s), the longest ${longest} ms, ${busy} ms in all (${((100 * busy) / (pausedAt - t0)).toFixed(0)} % of the run); ` +
    `stream: ${stats ? `${stats.events} events, ${(stats.bytes / 1e6).toFixed(1)} MB parsed in the worker in ${stats.parseMs.toFixed(0)} ms, ${stats.batches} batches, ${stats.droppedTrajectories} superseded trial trajectories dropped` : 'n/a'}; ` +
    `worst frame: ${perf.maxFlushMs.toFixed(0)} ms of updates, ${perf.maxRenderMs.toFixed(0)} ms of WebGL`);
  // Long horizons are decimated: plots and trails draw a few hundred points.
  const points = Number(await page.getAttribute('#plots', 'data-points'));
  check(points > 0 && points <= 500, `the trajectory plots of 1001 knots draw ${points} points per series`);
  const sum = await page.evaluate(() => window.__mcop.sceneSummary());
  check(sum.trailPoints.every((n) => n <= 300), `frame trails of ${sum.trailPoints.join(', ')} points`);
  // The heatmap of a 50 × 50 Qxx at one knot of the latest backward pass; the inspectors' top edge
  // dragged up to make room for it (as a learner would).
  const handle = await page.locator('#resize-bottom').boundingBox();
  const bottom0 = (await page.locator('#inspectors').boundingBox()).height;
  await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
  await page.mouse.down();
  await page.mouse.move(handle.x + handle.width / 2, handle.y - 260, { steps: 4 });
  await page.mouse.up();
  const bottom1 = (await page.locator('#inspectors').boundingBox()).height;
  check(bottom1 > bottom0 + 200, `dragging the inspectors' top edge up did not enlarge them (${bottom0} → ${bottom1} px)`);
  const box = await page.locator('#bw-heatmap').boundingBox();
  await page.mouse.click(box.x + 62 + (box.width - 180) * 0.3, box.y + 40);
  await page.waitForSelector('#bw-matrices .matrix-box', { timeout: 15_000 });
  const { names, boxes } = await checkMatrixLabels(page, '1000-knot humanoid');
  const heat = boxes.filter((x) => x.kind === 'heatmap').map((x) => `${x.name} ${x.rows}×${x.cols}`);
  const { tip, range } = await checkHeatmap(page, names);
  await page.locator('#backward-inspector').screenshot({ path: path.join(args.artifacts, '13-heatmap.png') });
  await page.evaluate(() => document.documentElement.style.removeProperty('--bottom'));
  log(`heatmaps: ${heat.join(', ')}; Qxx colour bar |v| ${range}; hover: '${tip.text}' (inspectors dragged from ${bottom0.toFixed(0)} to ${bottom1.toFixed(0)} px)`);
  return { toHandler, longest };
}

// Ours are always 4 feet on the ground at the quadruped's first knot: the arrows (one scale for the
// session, the weight m·g drawn ~0.4 of the robot) are a sizeable fraction of the robot's size.
function checkStanceForces(sum, where, feet) {
  const L = sum.forceLengths;
  const total = L.reduce((a, b) => a + b, 0);
  check(sum.forceArrows === feet && sum.scales?.forcePer > 0, `${where}: ${sum.forceArrows} force arrow(s), scales ${JSON.stringify(sum.scales)}`);
  check(total >= 0.2 * sum.robotSize && L.every((l) => l >= 0.04 * sum.robotSize),
    `${where}: stance force arrows of ${L.map((l) => l.toFixed(3)).join(', ')} m for a robot of ${sum.robotSize.toFixed(3)} m`);
  return total / sum.robotSize;
}

// The figures the lesson text quotes (the checks event's `figures`): listed below the checks with
// the text's value, the measured value and ✓/✗; those measured at other parameter values greyed
// with the values to set. Skipped when the server sends no figures.
async function checkFigures(page, st, where, shotName = '13-figures.png') {
  const figs = st.checks?.figures;
  if (!figs) {
    log(`figures (${where}): skipped — the checks event has no figures (server without them)`);
    return null;
  }
  await page.waitForFunction((n) => document.querySelectorAll('#checks tr.figure').length === n && !document.querySelector('#checks tr.figure.pending'), figs.length, { timeout: 5000 });
  const head = await page.textContent('#checks h3.figures-head');
  check(head === 'Figures of the text', `the figures' heading: '${head}'`);
  const rows = await page.$$eval('#checks tr.figure', (trs) => trs.map((t) => ({
    name: t.dataset.name, applies: t.dataset.applies === 'true', cls: t.className, mark: t.querySelector('.mark').textContent,
    text: t.querySelector('.figure-text').textContent, measured: t.querySelector('.figure-measured').textContent,
  })));
  const notes = [];
  for (const f of figs) {
    const row = rows.find((r) => r.name === f.name);
    check(row, `${where}: the figure ${f.name} is not listed`);
    check(row.text.length > 0, `${where}: the figure ${f.name} has no text value`);
    if (f.applies) {
      check(row.applies && row.mark === (f.passed ? '✓' : '✗') && row.cls.includes(f.passed ? 'pass' : 'fail') && row.measured !== '–' && !/to measure/.test(row.measured),
        `${where}: the figure ${f.name} (passed ${f.passed}, measured ${f.measured}) is shown ${JSON.stringify(row)}`);
    } else {
      check(!row.applies && row.cls.includes('na') && /^set .+ to measure$/.test(row.measured), `${where}: the figure ${f.name} measured at ${JSON.stringify(f.params)} is shown ${JSON.stringify(row)}`);
      if (notes.length < 2) notes.push(`${f.name}: '${row.measured}'`);
    }
  }
  const applicable = figs.filter((f) => f.applies);
  const passing = applicable.filter((f) => f.passed);
  await page.locator('#checks').evaluate((e) => e.querySelector('h3.figures-head')?.scrollIntoView({ block: 'start' }));
  await page.locator('#lesson-panel').screenshot({ path: path.join(args.artifacts, shotName) });
  log(`figures (${where}): ${rows.length} listed, ${applicable.length} measured here (${passing.length} as the text says` +
    `${passing.length < applicable.length ? `; not: ${applicable.filter((f) => !f.passed).map((f) => `${f.name} measured ${f.measured}`).join(', ')}` : ''}), ` +
    `${figs.length - applicable.length} greyed (${notes.join('; ')})`);
  return { applicable: applicable.length, passing: passing.length };
}

// Lesson 01's goals: the target drawn (a posture ghost of the point mass at `target`); changing
// the target parameter moves it, and the run before stays as a grey ghost ("previous").
async function goalsWalkThrough(page) {
  let st = await state(page);
  if (!st.goals) {
    log('goals and the previous solution: skipped — the model event has no goals (server without them)');
    return;
  }
  let sum = await page.evaluate(() => window.__mcop.sceneSummary());
  check(sum.goals.length === st.goals && sum.goals.every((g) => g.drawn), `the goals are not all drawn: ${JSON.stringify(sum.goals)}`);
  const legend = await page.textContent('#view-legend');
  check(/goal: /.test(legend), `the view's legend does not name the goals: '${legend}'`);
  const input = await page.$('#params input.param-value[data-param="target"]');
  if (!input) {
    log('goals: drawn; moving them skipped (no parameter "target" in this lesson step)');
    return;
  }
  const before = sum.goals.map((g) => g.position);
  // the pointer over a goal names it
  const at = await page.evaluate((p) => window.__mcop.project(p), sum.goals[0].position);
  await page.mouse.move(at.x, at.y);
  await page.waitForSelector('#view-tooltip:not([hidden])', { timeout: 3000 });
  const tip = await page.textContent('#view-tooltip');
  check(tip.startsWith(`goal: ${st.goals ? sum.goals[0].name : ''}`), `hovering the goal shows '${tip}'`);
  await shot(page, '13-goals.png');
  const value = Number(await input.inputValue());
  const next = value + 1;
  const epoch = st.epoch;
  await input.fill(String(next));
  await input.dispatchEvent('change');
  // blurred at once: the field's own change on blur (its value differs from the one it had when
  // focused) falls within the same debounced PATCH; blurred after the re-solve, it sent a second
  // PATCH whose re-solve could reset the checks while the figures below were read
  await page.evaluate(() => document.activeElement?.blur());
  await waitState(page, `(() => { const s = window.__mcop.state; return s.epoch > ${epoch} && s.initial?.reason === 'params'; })()`, `the re-solve after target = ${next}`);
  await waitState(page, () => { const s = window.__mcop.state; return ['converged', 'stopped', 'failed', 'diverged'].includes(s.sessionState) && s.checks; }, `the end of the re-solve after target = ${next}`, 30_000);
  await page.waitForFunction((x) => window.__mcop.sceneSummary().goals.some((g) => g.position && Math.abs(g.position[0] - x) < 1e-6), next, { timeout: 5000 });
  sum = await page.evaluate(() => window.__mcop.sceneSummary());
  const after = sum.goals.map((g) => g.position);
  check(!same(before, after) && sum.goals.every((g) => g.drawn), `the goals did not move with the target: ${JSON.stringify(before)} → ${JSON.stringify(after)}`);
  // the previous run: a grey ghost, named in the overlay and the legend, with its own toggle
  st = await state(page);
  check(st.previous && new RegExp(`target ${value} → ${next}`).test(st.previous.label), `the previous run's label: ${JSON.stringify(st.previous)}`);
  check(sum.previous?.drawn && sum.previous.objects === sum.visuals && sum.previous.knots === st.model.T + 1, `the previous solution's ghost: ${JSON.stringify(sum.previous)}`);
  const toggle = await page.$eval('#opt-previous', (e) => ({ disabled: e.disabled, checked: e.checked }));
  check(!toggle.disabled && toggle.checked, `the 'previous' option: ${JSON.stringify(toggle)}`);
  await page.waitForFunction(() => /grey = previous/.test(document.querySelector('#view-overlay').textContent), null, { timeout: 3000 });
  const overlay = await page.textContent('#view-overlay');
  await page.evaluate(() => window.__mcop.showKnot(10));
  await shot(page, '13-ghost.png');
  await page.uncheck('#opt-previous');
  check(!(await page.evaluate(() => window.__mcop.sceneSummary().previous.drawn)), 'unticking "previous" does not hide the ghost');
  await page.check('#opt-previous');
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('g');
  check((await page.evaluate(() => window.__mcop.sceneSummary().goals)).every((g) => !g.drawn) && !(await page.isChecked('#opt-goals')), 'G does not hide the goals');
  await page.keyboard.press('g');
  check((await page.evaluate(() => window.__mcop.sceneSummary().goals)).every((g) => g.drawn), 'G does not show the goals again');
  log(`goals: ${sum.goals.map((g) => `${g.kind} '${g.name}' (${g.stage})`).join(', ')} drawn, hover '${tip}'; target ${value} → ${next} moved them ` +
    `${JSON.stringify(before[0])} → ${JSON.stringify(after[0])}; previous solution drawn grey ('${st.previous.label}'), overlay '${overlay}'; the toggles hide them`);
  await checkFigures(page, st, `target = ${next}`, '13-figures-target.png');
}

// A backward pass whose matrices the server no longer keeps (matricesKept): a clear message, and
// no request (the 404 would be a console error). A kept one still loads.
async function expiredIterationCheck(page) {
  const st = await state(page);
  if (!st.kept) {
    log('expired matrices: skipped — the backward events have no matricesKept (server without it)');
    return;
  }
  const expired = Array.from({ length: st.iterations }, (_, n) => n).find((n) => !st.kept.includes(n) && n < Math.max(...st.kept));
  if (expired == null) {
    log(`expired matrices: skipped — the server keeps every iteration (${st.kept.join(', ')})`);
    return;
  }
  const asked = [];
  const onRequest = (req) => {
    if (/\/iterations\//.test(req.url())) asked.push(req.url());
  };
  page.on('request', onRequest);
  try {
    const clickKnot = async () => {
      const box = await page.locator('#bw-heatmap').boundingBox();
      await page.mouse.click(box.x + 62 + (box.width - 180) * 0.3, box.y + 40);
    };
    await page.evaluate((n) => window.__mcop.select(n), expired);
    await waitState(page, `document.querySelector('#backward-inspector').dataset.iteration === '${expired}'`, `the backward pass of iteration ${expired}`);
    await clickKnot();
    await page.waitForSelector(`#bw-matrices[data-expired="true"][data-iteration="${expired}"] .expired`, { timeout: 5000 });
    const msg = await page.textContent('#bw-matrices .expired');
    check(new RegExp(`no longer keeps the matrices of iteration ${expired}: it keeps those of iterations .+ only`).test(msg), `the message for an expired iteration: '${msg}'`);
    check(!asked.some((u) => new RegExp(`/iterations/${expired}\\b`).test(u)), `the matrices of iteration ${expired} were asked for: ${asked.join(', ')}`);
    await page.locator('#backward-inspector').screenshot({ path: path.join(args.artifacts, '13-expired.png') });
    const kept = Math.max(...st.kept);
    await page.evaluate((n) => window.__mcop.select(n), kept);
    await waitState(page, `document.querySelector('#backward-inspector').dataset.iteration === '${kept}'`, `the backward pass of iteration ${kept}`);
    await clickKnot();
    await page.waitForSelector(`#bw-matrices[data-iteration="${kept}"][data-expired="false"] .matrix-box`, { timeout: 10_000 });
    log(`expired matrices: iteration ${expired} — '${msg.slice(0, 120)}…', not asked for; iteration ${kept} (kept) loads`);
  } finally {
    page.off('request', onRequest);
    await page.evaluate(() => window.__mcop.select('live'));
  }
}

// The quadruped's touch-down after solving: at the impulse knot the impulses are drawn (blue,
// ringed, their own scale in the legend); a few knots later they are gone.
async function impulseCheck(page) {
  await click(page, '#btn-run', 'run (quadruped touch-down)');
  await waitState(page, () => ['converged', 'stopped', 'failed', 'diverged'].includes(window.__mcop.state.sessionState), 'the touch-down solve', 30_000);
  let sum = await page.evaluate(() => window.__mcop.sceneSummary());
  if (!sum.impulseKnots.length) {
    log('impulses: skipped — no contact entry with `impulse` in the trajectory (server without it)');
    return;
  }
  const k = sum.impulseKnots[0];
  await page.evaluate((j) => window.__mcop.showKnot(j), k);
  await page.waitForFunction(() => window.__mcop.sceneSummary().impulseArrows > 0, null, { timeout: 5000 });
  sum = await page.evaluate(() => window.__mcop.sceneSummary());
  check(sum.impulseLengths.every((l) => l >= 0.02 * sum.robotSize) && sum.scales.impulsePer > 0,
    `impulse arrows of ${sum.impulseLengths.map((l) => l.toFixed(3)).join(', ')} m for a robot of ${sum.robotSize.toFixed(3)} m (scales ${JSON.stringify(sum.scales)})`);
  const legend = await page.textContent('#view-legend');
  check(new RegExp(`impulse: 1 m = ${sum.scales.impulsePer} N·s`).test(legend), `the legend does not give the impulse scale: '${legend}'`);
  await shot(page, '13-impulse.png');
  const last = sum.knots - 1;
  await page.evaluate((j) => window.__mcop.showKnot(j), last);
  await page.waitForFunction(() => window.__mcop.sceneSummary().impulseArrows === 0, null, { timeout: 5000 });
  log(`impulses: knot ${k} of quadruped_touchdown, ${sum.impulseArrows} impulse arrow(s) of ${sum.impulseLengths.map((l) => l.toFixed(3)).join(', ')} m ` +
    `(robot ${sum.robotSize.toFixed(3)} m, weight ${sum.scales.weight.toFixed(1)} N from ${sum.scales.source}), ${sum.forceArrows} force arrow(s) beside them; legend '${legend.trim()}'; none at the last knot`);
}

// A planar problem with contacts (the hopper): a ground band and line in the x–z view, and the
// stance force at the first knot drawn at the session's scale.
async function planarFloorCheck(page) {
  const yaml = await page.evaluate(async () => (await (await fetch('/api/problems')).json()).problems.find((p) => p.name === 'hopper_hop.yaml')?.yaml ?? null);
  if (!yaml) {
    log('planar floor: skipped (no hopper_hop.yaml among the shipped problems)');
    return;
  }
  const created = await page.evaluate((y) => window.__mcop.openProblem(y).then((c) => c?.id ?? null), yaml);
  check(created, `hopper_hop was refused: ${await page.textContent('#message')}`);
  await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionId === ${JSON.stringify(created)} && s.model && s.initial; })()`, 'the hopper', 20_000);
  await page.evaluate(() => window.__mcop.showKnot(0));
  await page.waitForFunction(() => window.__mcop.sceneSummary().forceArrows > 0, null, { timeout: 5000 });
  const sum = await page.evaluate(() => window.__mcop.sceneSummary());
  check(sum.planar && sum.camera === 'orthographic' && sum.floor && sum.groundLine, `the hopper's planar view has no ground band and line: ${JSON.stringify({ floor: sum.floor, line: sum.groundLine })}`);
  const fraction = checkStanceForces(sum, 'hopper', 1);
  await shot(page, '13-floor-planar.png');
  log(`hopper (planar): ground band and line drawn; the stance force is ${fraction.toFixed(2)} × the robot's size (1 m = ${sum.scales.forcePer} N)`);
}

// Every kind of goal: the arm with a CoM target, a target placement of its tool (terminal) and a
// target point (running): a ringed sphere, a triad and a crosshair, with dashed residuals from
// the CoM and from the tool at the shown knot.
const GOAL_KINDS_PROBLEM = `robot: {urdf: robots/arm7.urdf, root: fixed}
horizon: {knots: 20, dt: 0.02}
initial_state: {q: neutral, v: zero}
costs:
  - {type: control, weight: 0.001, stage: running}
  - {type: com_position, target: [0.1, 0.0, 0.35], weight: 1.0, stage: running}
  - {type: frame_placement, frame: tool, target: {translation: [0.4, 0.0, 0.4], rpy: [0, 1.5708, 0]}, weight: 10.0, stage: terminal}
  - {type: frame_translation, frame: tool, target: [0.3, 0.2, 0.5], weight: 1.0, stage: running}
solver: {name: fddp, max_iterations: 2}
output: {frames: [tool]}
`;

async function goalKindsCheck(page) {
  const created = await page.evaluate((y) => window.__mcop.openProblem(y).then((c) => c?.id ?? null), GOAL_KINDS_PROBLEM);
  check(created, `the goal-kinds problem was refused: ${await page.textContent('#message')}`);
  await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionId === ${JSON.stringify(created)} && s.model && s.initial; })()`, 'the goal-kinds problem', 20_000);
  if (!(await state(page)).goals) {
    log('goal kinds: skipped — the model event has no goals (server without them)');
    return;
  }
  await page.evaluate(() => window.__mcop.showKnot(10));
  const goals = await page.evaluate(() => window.__mcop.sceneSummary().goals);
  const by = Object.fromEntries(goals.map((g) => [g.kind, g]));
  check(by.com?.drawn && by.com.residual && same(by.com.position, [0.1, 0, 0.35]), `the CoM goal: ${JSON.stringify(by.com)}`);
  check(by.placement?.drawn && by.placement.strong && same(by.placement.position, [0.4, 0, 0.4]), `the placement goal: ${JSON.stringify(by.placement)}`);
  check(by.point?.drawn && by.point.residual && !by.point.strong, `the point goal: ${JSON.stringify(by.point)}`);
  await shot(page, '13-goal-kinds.png');
  log(`goal kinds: ${goals.map((g) => `${g.kind} '${g.name}' (${g.stage}${g.residual ? ', residual drawn' : ''})`).join(', ')}`);
}

// ---- lesson 03 as its text tells it ---------------------------------------------------------
// lessons/03-forward-pass, step by step, doing what each "Look at" paragraph says and asserting
// what it says the learner sees. The numbers come from the lesson's figures
// (GET /api/lessons/03-forward-pass: value and tolerance), not from this file.
const LESSON03 = '03-forward-pass';
const TOOLBAR = [['btn-run', 'Run'], ['btn-pause', 'Pause'], ['btn-iterate', 'Iterate'], ['btn-backward', 'Backward'], ['btn-forward', 'Forward'], ['btn-reset', 'Reset']];

// The solver commands keep their labels whatever the session does.
async function toolbarLabels(page, when) {
  const labels = await page.$$eval('#topbar .commands button', (bs) => bs.map((b) => [b.id, b.textContent.trim()]));
  check(same(labels, TOOLBAR), `${when}: the toolbar reads ${JSON.stringify(labels)}, expected ${TOOLBAR.map((x) => x[1]).join(', ')}`);
}

// Every row of the iteration table (initial, iterations, a lone backward pass): per column its
// text and its tooltip (the full-precision value).
function tableRows(page) {
  return page.evaluate(() => [...document.querySelectorAll('#iter-table tbody tr')].map((tr) => {
    const cells = {};
    for (const td of tr.children) cells[td.dataset.col] = { text: td.textContent, title: td.title };
    return { kind: tr.dataset.kind, key: tr.dataset.key, rejected: tr.classList.contains('rejected'), cells };
  }));
}
// A cell's value: its tooltip (full precision) when it has one, else its text.
const cellValue = (c) => (c == null ? NaN : Number(c.title !== '' && !c.title.startsWith('not finite') ? c.title : c.text));

// A figure of the text (value, tolerance) and whether x is it.
function figureOf(figs, name, lessonId = LESSON03) {
  const f = figs[name];
  check(f && Number.isFinite(f.value), `${lessonId}: GET /api/lessons/${lessonId} has no figure ${name}: ${JSON.stringify(Object.keys(figs))}`);
  return f;
}
const within = (f, x) => Number.isFinite(x) && Math.abs(x - f.value) <= (f.tolerance ?? 0) + 1e-12 * Math.abs(f.value);
const fig = (f) => `${f.name} = ${f.value} ± ${f.tolerance}`;

// The knot summaries the Backward pass inspector shows for knots ks (its tooltip when the pointer
// is over the knot): {k: {knot, head: 'knot 47', text, rows: {'‖k‖': '1.43e+5', gap: …}}}.
function knotSummaries(page, ks) {
  return page.evaluate((list) => {
    const c = document.querySelector('#bw-heatmap');
    const tip = document.querySelector('#bw-tooltip');
    const r = c.getBoundingClientRect();
    const n = Number(document.querySelector('#backward-inspector').dataset.knots);
    const cellW = (c.clientWidth - 62 - 112 - 4) / n;  // the heatmap's layout: 62 px of labels, 112 of ranges
    const out = {};
    for (const k of list) {
      c.dispatchEvent(new MouseEvent('mousemove', { clientX: r.left + 62 + (k + 0.5) * cellW, clientY: r.top + r.height / 3, bubbles: true }));
      const rows = {};
      for (const d of tip.querySelectorAll('div')) {
        const m = /^(.+?) = (.+)$/.exec(d.textContent);
        if (m) rows[m[1]] = m[2];
      }
      // the heading: everything before the first value line (the <b>knot k</b> and any stray text)
      const nodes = [...tip.childNodes];
      const firstRow = nodes.findIndex((x) => x.nodeName === 'DIV');
      const head = nodes.slice(0, firstRow < 0 ? nodes.length : firstRow).map((x) => x.textContent).join('');
      out[k] = { knot: tip.hidden ? null : Number(tip.dataset.knot), head, text: tip.textContent, rows };
    }
    c.dispatchEvent(new MouseEvent('mouseleave'));
    return out;
  }, ks);
}

// Click knot k of the heatmap (the pointer, as a learner does) and wait for its matrices.
async function openKnot(page, n, k) {
  const r = await page.locator('#bw-heatmap').boundingBox();
  const knots = Number(await page.getAttribute('#backward-inspector', 'data-knots'));
  const cellW = (r.width - 62 - 112 - 4) / knots;
  await page.mouse.click(r.x + 62 + (k + 0.5) * cellW, r.y + r.height / 3);
  try {
    await page.waitForSelector(`#bw-matrices[data-iteration="${n}"][data-knot="${k}"][data-expired="false"] .matrix-box[data-name="Quu"]`, { timeout: 10_000 });
  } catch {
    throw new Failure(`${LESSON03}: the matrices of iteration ${n}, knot ${k} did not load: '${await page.textContent('#bw-matrices')}'`);
  }
  return page.evaluate(() => {
    const box = (name) => {
      const b = document.querySelector(`#bw-matrices .matrix-box[data-name="${name}"]`);
      return b ? { caption: b.querySelector('figcaption').textContent, values: [...b.querySelectorAll('td')].map((td) => Number(td.title)) } : null;
    };
    return { head: document.querySelector('#bw-matrices .matrices-head')?.textContent ?? '', Quu: box('Quu'), k: box('k') };
  });
}

// Pick iteration n (its timeline chip) and wait until both inspectors show it.
async function pickIteration(page, n) {
  await page.click(`#timeline .chip[data-key="${n}"]`);
  await waitState(page, `document.querySelector('#backward-inspector').dataset.iteration === '${n}' && document.querySelector('#forward-inspector').dataset.iteration === '${n}'`,
    `both inspectors on iteration ${n}`, 5000);
}

// The Line search inspector's trials: α, actual reduction (as shown) and the verdict.
function lineSearch(page) {
  return page.evaluate(() => ({
    summary: document.querySelector('#fw-summary').textContent,
    trials: [...document.querySelectorAll('#fw-table tbody tr')].map((tr) => {
      const td = [...tr.children].map((x) => x.textContent);
      return { alpha: Number(td[1]), alphaText: td[1], expected: td[3], actual: td[4], accepted: tr.classList.contains('accepted'), rejected: tr.classList.contains('rejected') };
    }),
  }));
}

async function runToEnd(page, what, timeout = 30_000) {
  try {
    await page.waitForFunction(() => { const st = window.__mcop.state; return ['converged', 'stopped', 'failed', 'diverged'].includes(st.sessionState) && st.checks; }, null, { timeout, polling: 100 });
  } catch {
    throw new Failure(`${what}: the run did not end within ${timeout / 1000} s; state: ${JSON.stringify(await state(page))}`);
  }
  return state(page);
}

// Open a step of a lesson (the picker for step 1, ▶ for the next ones) and wait for its session.
async function openLesson03Step(page, step, lessonId = LESSON03) {
  const before = await state(page);
  if (step === 1) await page.selectOption('#lesson-select', lessonId);
  else await click(page, '#step-next', `the next step (${step}) of ${lessonId}`);
  await waitState(
    page,
    `(() => { const s = window.__mcop.state; return s.sessionId && s.sessionId !== ${JSON.stringify(before.sessionId)} && s.lesson === ${JSON.stringify(lessonId)}
       && s.step === ${step} && s.model && s.initial && s.connection === 'connected' && s.sessionState === 'idle'; })()`,
    `a session of ${lessonId} step ${step}`,
  );
  await page.waitForSelector('#btn-run:not([disabled])', { timeout: 10_000 });
  await page.click('#plots [data-tab=plots-solver]');
  return state(page);
}

async function lesson03WalkThrough(page, options, base, noProblems) {
  if (!options.includes(LESSON03)) {
    log(`lesson ${LESSON03}: skipped (not listed)`);
    return;
  }
  const t0 = Date.now();
  // What the learner sees wrongly but that does not stop the walk: reported at its end.
  const defects = [];
  const lesson = await (await fetch(`${base}/api/lessons/${LESSON03}`)).json();
  const figsOf = (n) => Object.fromEntries((lesson.steps.find((x) => x.number === n)?.figures ?? []).map((f) => [f.name, f]));
  const iterationsResponses = [];
  const onResponse = (res) => {
    if (/\/iterations\/\d+/.test(res.url())) iterationsResponses.push({ url: res.url(), status: res.status() });
  };
  page.on('response', onResponse);
  try {
    // ---- step 1: line search and regularisation -----------------------------------------------
    let figs = figsOf(1);
    let s = await openLesson03Step(page, 1);
    const label = await page.textContent('#step-label');
    check(/step 1\/3: Line search and regularisation/.test(label), `${LESSON03} step 1: the step label reads '${label}'`);
    await toolbarLabels(page, `${LESSON03} step 1, idle`);
    const nIterations = figureOf(figs, 'iterations').value;

    // Pause within a run: slow, Run, Pause while it runs.
    let paused = null;
    if (s.rate.supported !== false) {
      await page.selectOption('#run-rate', '10');
      await waitState(page, () => window.__mcop.state.rate.applied === 10, 'the server to take rate 10 (lesson 03)', 5000);
      await click(page, '#btn-run', `run (${LESSON03} at 10/s)`);
      await waitState(page, () => { const st = window.__mcop.state; return st.sessionState === 'running' && st.iterations >= 2; }, `two paced iterations of ${LESSON03}`, 15_000);
      await toolbarLabels(page, `${LESSON03} step 1, running`);
      await click(page, '#btn-pause', `pause (${LESSON03})`);
      await waitState(page, () => window.__mcop.state.sessionState !== 'running', `the ${LESSON03} run to stop after Pause`, 10_000);
      s = await state(page);
      check(s.sessionState === 'paused' && !s.checks && s.iterations < nIterations,
        `${LESSON03}: Pause during a run at 10/s left the session '${s.sessionState}' after ${s.iterations} iteration(s) (converged run: ${nIterations})`);
      await toolbarLabels(page, `${LESSON03} step 1, paused`);
      paused = s.iterations;
      if (s.pending === 'forward') {
        // Pause landed between the halves of an iteration: its line search first.
        log(`${LESSON03}: paused with a line search pending; Forward first`);
        await click(page, '#btn-forward', `forward (${LESSON03}, after the pause)`);
        await waitState(page, `window.__mcop.state.iterations === ${s.iterations + 1} && window.__mcop.state.pending === 'backward'`, 'the pending line search', 10_000);
        s = await state(page);
      }
      // Backward alone: a backward pass whose line search is pending.
      const n = s.iterations;
      await click(page, '#btn-backward', `backward (${LESSON03}, paused)`);
      await waitState(page, `(() => { const st = window.__mcop.state; return st.pending === 'forward' && st.backwards > ${n} && !!document.querySelector('#timeline .chip.pending[data-key="${n}"]'); })()`,
        `the backward pass of iteration ${n} alone`, 10_000);
      s = await state(page);
      const summary = await (await fetch(`${base}/api/sessions/${s.sessionId}`)).json();
      const chip = await page.textContent(`#timeline .chip.pending[data-key="${n}"]`);
      const fw = await page.textContent('#fw-summary');
      const rows = await tableRows(page);
      check(summary.pending === 'forward' && summary.state === 'paused' && s.iterations === n,
        `${LESSON03}: after Backward alone the session is ${JSON.stringify({ state: summary.state, pending: summary.pending, iteration: summary.iteration })}, ${s.iterations} iteration(s) shown`);
      check(chip === `${n}…` && /line search pending/.test(fw) && rows.at(-1)?.kind === 'backward' && rows.at(-1)?.cells.iter.text === `${n}…`,
        `${LESSON03}: the pending backward pass of iteration ${n} is not shown as such: chip '${chip}', line search '${fw}', last table row ${JSON.stringify(rows.at(-1))}`);
      await toolbarLabels(page, `${LESSON03} step 1, backward pending`);
      log(`${LESSON03} step 1: paused at 10/s after ${paused} iteration(s) (of ${nIterations}); Backward alone → pending 'forward' (API), chip '${chip}', line search '${fw.trim()}'`);
      // Back to max, run to convergence.
      await page.selectOption('#run-rate', '0');
      await waitState(page, () => window.__mcop.state.rate.applied === 0, 'the server to take rate 0 (lesson 03)', 5000);
    } else {
      log(`${LESSON03} step 1: pause within a run skipped (the server has no run speed)`);
    }
    await click(page, '#btn-run', `run (${LESSON03} step 1)`);
    s = await runToEnd(page, `${LESSON03} step 1`);
    check(s.sessionState === 'converged' && s.iterations === nIterations && s.checks.passed,
      `${LESSON03} step 1: the run ended '${s.sessionState}' after ${s.iterations} iteration(s) (the text: ${nIterations}), checks ${JSON.stringify(s.checks?.results)}`);
    await toolbarLabels(page, `${LESSON03} step 1, converged`);

    // The iteration table: rows 0–2 step none, their cost the init row's; reg 1e-9 → 1e-6 over
    // iterations 0–3, flat while α < 1, down after full steps; the stop column of row 0 the promise.
    await page.click('#plots [data-tab=plots-table]');
    let rows = await tableRows(page);
    let its = rows.filter((r) => r.kind === 'iteration');
    let init = rows.find((r) => r.kind === 'initial');
    check(init && its.length === nIterations && its.every((r, i) => r.key === String(i)), `${LESSON03} step 1: the table has rows ${rows.map((r) => r.key).join(' ')}`);
    const initCost = cellValue(init.cells.cost);
    for (let i = 0; i <= 2; i++) {
      const r = its[i];
      check(r.cells.step.text === 'none' && r.rejected, `${LESSON03} step 1: row ${i}'s step is '${r.cells.step.text}' (the text: none)`);
      check(Math.abs(cellValue(r.cells.cost) - initCost) <= 1e-12 * Math.abs(initCost), `${LESSON03} step 1: row ${i}'s cost ${r.cells.cost.title} is not the init row's ${init.cells.cost.title}`);
    }
    const preg = its.map((r) => cellValue(r.cells.preg));
    const near = (a, b) => Math.abs(a - b) <= 1e-9 * Math.abs(b);
    check([1e-9, 1e-8, 1e-7, 1e-6].every((v, i) => near(preg[i], v)), `${LESSON03} step 1: reg of iterations 0–3 is ${preg.slice(0, 4).join(', ')} (the text: 1e-9, 1e-8, 1e-7, 1e-6)`);
    const promise = figureOf(figs, 'promise_first');
    check(within(promise, cellValue(its[0].cells.stop)), `${LESSON03} step 1: row 0's stop ${its[0].cells.stop.title}, the text's ${fig(promise)}`);
    const alphaAt = (i) => cellValue(its[i].cells.step);
    const alphaAccepted = figureOf(figs, 'alpha_accepted');
    check(within(alphaAccepted, alphaAt(3)), `${LESSON03} step 1: row 3's step ${its[3].cells.step.title}, the text's ${fig(alphaAccepted)}`);
    for (const [name, from, to] of [['alpha_4', 4, 4], ['alpha_5', 5, 5], ['alpha_17', 6, 17], ['alpha_18', 18, nIterations - 1]]) {
      const f = figureOf(figs, name);
      for (let i = from; i <= to; i++) check(within(f, alphaAt(i)), `${LESSON03} step 1: row ${i}'s step ${its[i].cells.step.title}, the text's ${fig(f)}`);
    }
    const peak = figureOf(figs, 'reg_peak');
    for (let i = 3; i <= 18; i++) check(within(peak, preg[i]), `${LESSON03} step 1: reg of iteration ${i} is ${preg[i]}; the text: it stays at ${fig(peak)} while α < 1`);
    check(near(preg[19], 1e-7) && near(preg[20], 1e-8), `${LESSON03} step 1: reg of iterations 19, 20 is ${preg[19]}, ${preg[20]} (the text: 1e-7, 1e-8 after full steps)`);
    const last = rows.at(-1);
    const regFinal = figureOf(figs, 'reg_final');
    check(last.kind === 'backward' && last.cells.iter.text === `${nIterations} bw` && within(regFinal, cellValue(last.cells.preg)),
      `${LESSON03} step 1: the converging backward pass row ${JSON.stringify(last)}, the text's ${fig(regFinal)}`);
    log(`${LESSON03} step 1 table: rows 0–2 step none at the init cost ${init.cells.cost.text}; reg ${preg.slice(0, 4).map((v) => v.toExponential(0)).join(' → ')}, ` +
      `flat at ${peak.value} to iteration 18, ${preg[19]} → ${preg[20]} → ${cellValue(last.cells.preg)} ('${last.cells.iter.text}'); row 0 stop ${its[0].cells.stop.text}; steps ${alphaAt(3)}, ${alphaAt(4)}, ${alphaAt(5)}, ½ …, 1`);

    // The Backward pass inspector at iterations 0 and 3 (both kept): ‖k‖ at knot 47, λmin Quu at
    // knot 10, the matrices of knots 47 and 49.
    check(Array.isArray(s.kept) && s.kept.includes(0) && s.kept.includes(3), `${LESSON03} step 1: the server does not keep iterations 0 and 3 (keep_matrices): kept ${JSON.stringify(s.kept)}`);
    await page.click('#plots [data-tab=plots-solver]');
    const seen = {};
    const failures = figureOf(figs, 'backward_failures');
    for (const [n, kName, qName] of [[0, 'k47_first', 'quu_first'], [3, 'k47_accepted', 'quu_accepted']]) {
      await pickIteration(page, n);
      const sums = await knotSummaries(page, [10, 47]);
      check(sums[47].knot === 47 && sums[10].knot === 10, `${LESSON03}: the heatmap's tooltip is not on knots 10 and 47: ${JSON.stringify(sums)}`);
      for (const k of [10, 47]) {
        if (sums[k].head !== `knot ${k}`) defects.push(`the Backward pass heatmap's tooltip over knot ${k} is headed '${sums[k].head}' (expected 'knot ${k}'; whole tooltip: '${sums[k].text}')`);
      }
      // iteration 0 follows the rejected backward pass (Cholesky failed at knot 47); 3 none
      const bwSummary = await page.textContent('#bw-summary');
      const rejected = Number(/(\d+) rejected pass/.exec(bwSummary)?.[1] ?? 0);
      check(n === 0 ? within(failures, rejected) : rejected === 0, `${LESSON03}: iteration ${n}'s backward pass summary '${bwSummary}' (the text: ${failures.value} rejected backward pass before iteration 0's)`);
      const kf = figureOf(figs, kName);
      const kShown = Number(sums[47].rows['‖k‖']);
      check(within(kf, kShown), `${LESSON03}: iteration ${n}, knot 47: the inspector shows ‖k‖ = ${sums[47].rows['‖k‖']}, the text ${fig(kf)}`);
      // "the λmin Quu row shows the same size" as the smallest diagonal entry the text quotes
      const qf = figureOf(figs, qName);
      const lmin = Number(sums[10].rows['λmin Quu']);
      check(lmin > qf.value / 2 && lmin < qf.value * 2, `${LESSON03}: iteration ${n}, knot 10: λmin Quu = ${sums[10].rows['λmin Quu']}, not the size of the text's ${fig(qf)}`);
      const reg = n === 0 ? preg[0] : preg[3];
      // knot 10: Quu is the regularisation plus a little, its smallest diagonal entry the text's figure
      const m10 = await openKnot(page, n, 10);
      const minDiag = Math.min(m10.Quu.values[0], m10.Quu.values[3]);
      check(m10.Quu.values.length === 4 && within(qf, minDiag), `${LESSON03}: iteration ${n}, knot 10: Quu ${JSON.stringify(m10.Quu)}, smallest diagonal entry ${minDiag}; the text's ${fig(qf)}`);
      const m47 = await openKnot(page, n, 47);
      const eig = (m) => (/eig (.+)$/.exec(m.Quu.caption)?.[1] ?? '').split(', ').map(Number);
      const e47 = eig(m47);
      const kNorm = Math.hypot(...m47.k.values);
      check(m47.head.startsWith(`iteration ${n} · knot 47`) && e47.length === 2 && e47.every((v) => v > 0 && v < 10 * reg),
        `${LESSON03}: iteration ${n}, knot 47: Quu ${JSON.stringify(m47.Quu)} is not the regularisation (${reg}) plus a little`);
      check(Math.abs(kNorm - kShown) <= 5e-3 * kShown, `${LESSON03}: iteration ${n}, knot 47: the k shown (${m47.k.values.join(', ')}, ‖k‖ ${kNorm}) is not the summary's ‖k‖ ${kShown}`);
      const m49 = await openKnot(page, n, 49);
      const e49 = eig(m49);
      check(e49.length === 2 && Math.min(...e49) > 100 * reg, `${LESSON03}: iteration ${n}, knot 49: Quu ${JSON.stringify(m49.Quu)} is not positive definite well above the regularisation ${reg}`);
      seen[n] = { k: sums[47].rows['‖k‖'], lmin: sums[10].rows['λmin Quu'], diag: minDiag, e47: m47.Quu.caption.replace(/^.*— /, ''), e49: m49.Quu.caption.replace(/^.*— /, '') };
      if (n === 0) {
        await openKnot(page, n, 47);
        await shot(page, '13-lesson03-step1.png');
      }
    }
    const asked = iterationsResponses.filter((r) => /\/iterations\/(0|3)\?knot=(10|47|49)$/.test(r.url));
    check(asked.length >= 6 && iterationsResponses.every((r) => r.status === 200),
      `${LESSON03}: the matrices of iterations 0 and 3 were not all fetched with 200: ${JSON.stringify(iterationsResponses)}`);
    noProblems(`${LESSON03} step 1: the matrices of iterations 0 and 3`);
    log(`${LESSON03} step 1 inspector: ‖k‖ at knot 47 ${seen[0].k} (iteration 0) → ${seen[3].k} (iteration 3), λmin Quu at knot 10 ${seen[0].lmin} → ${seen[3].lmin} (smallest Quu diagonal ${seen[0].diag.toPrecision(3)} → ${seen[3].diag.toPrecision(3)}); ` +
      `Quu at knot 47 ${seen[0].e47} / ${seen[3].e47}, at knot 49 ${seen[0].e49} / ${seen[3].e49}; ${asked.length} matrix request(s), all 200`);

    // The Line search inspector for iterations 0–2: every trial (α = 1 … 2^-10) rejected, the cost
    // rising (or the rollout overflowing to NaN).
    for (const n of [0, 1, 2]) {
      await pickIteration(page, n);
      const ls = await lineSearch(page);
      const rising = (t) => t.actual === 'NaN' || Number(t.actual) < 0;
      check(ls.trials.length === 11 && ls.trials.every((t) => t.rejected && !t.accepted && rising(t)) && Math.abs(ls.trials.at(-1).alpha - 2 ** -10) < 1e-6 && /none accepted/.test(ls.summary),
        `${LESSON03}: the line search of iteration ${n} is not every trial down to 2^-10 rejected with the cost rising: ${JSON.stringify(ls)}`);
      if (n === 0) log(`${LESSON03} step 1 line search, iteration 0: ${ls.trials.length} trials, all rejected (actual ${ls.trials.map((t) => t.actual).join(', ')}); '${ls.summary}'`);
    }
    await pickIteration(page, 3);
    {
      const ls = await lineSearch(page);
      const acc = ls.trials.filter((t) => t.accepted);
      check(acc.length === 1 && ls.trials.at(-1).accepted && Math.abs(acc[0].alpha - alphaAccepted.value) <= 1e-3 * alphaAccepted.value,
        `${LESSON03}: iteration 3's line search does not accept α = ${alphaAccepted.value}: ${JSON.stringify(ls)}`);
    }
    await page.click('#timeline .chip[data-key=live]');
    let figures = await checkFigures(page, await state(page), `${LESSON03} step 1`, '13-lesson03-figures-1.png');
    if (figures) check(figures.passing === figures.applicable, `${LESSON03} step 1: ${figures.passing} of ${figures.applicable} figures as the text says`);
    noProblems(`${LESSON03} step 1`);

    // ---- step 2: DDP from an infeasible guess -------------------------------------------------
    figs = figsOf(2);
    s = await openLesson03Step(page, 2);
    await toolbarLabels(page, `${LESSON03} step 2, idle`);
    await click(page, '#btn-run', `run (${LESSON03} step 2)`);
    s = await runToEnd(page, `${LESSON03} step 2`);
    const it2 = figureOf(figs, 'iterations').value;
    check(s.sessionState === 'converged' && s.iterations === it2 && s.checks.passed,
      `${LESSON03} step 2: the run ended '${s.sessionState}' after ${s.iterations} iteration(s) (the text: ${it2}), checks ${JSON.stringify(s.checks?.results)}`);
    await toolbarLabels(page, `${LESSON03} step 2, converged`);
    await page.click('#plots [data-tab=plots-table]');
    rows = await tableRows(page);
    its = rows.filter((r) => r.kind === 'iteration');
    init = rows.find((r) => r.kind === 'initial');
    const gap0 = figureOf(figs, 'initial_gap');
    check(within(gap0, cellValue(init?.cells.ffeas)), `${LESSON03} step 2: the init row's ‖ffeas‖ is ${init?.cells.ffeas.title} (shown ${init?.cells.ffeas.text}), the text's ${fig(gap0)}`);
    check(cellValue(its[0].cells.ffeas) === 0 && within(figureOf(figs, 'gap_after_0'), cellValue(its[0].cells.ffeas)),
      `${LESSON03} step 2: row 0's ‖ffeas‖ is ${its[0].cells.ffeas.title} (the text: none)`);
    check(within(figureOf(figs, 'alpha_0'), cellValue(its[0].cells.step)), `${LESSON03} step 2: row 0's step ${its[0].cells.step.title}`);
    // The gaps plot marks where the series reaches 0 (one ▼ "0" per zero value of a log series).
    await page.click('#plots [data-tab=plots-solver]');
    const plotted = rows.filter((r) => r.kind !== 'backward');
    const zeros = ['cost', 'stop', 'ffeas', 'preg'].reduce((a, col) => a + plotted.filter((r) => r.cells[col] && r.cells[col].text !== '–' && cellValue(r.cells[col]) === 0).length, 0);
    const zeroGaps = its.filter((r) => cellValue(r.cells.ffeas) === 0).length;
    const markers = (await page.evaluate(() => window.__mcop.plots())).zeroMarkers;
    check(zeroGaps === it2 && markers === zeros && markers >= zeroGaps,
      `${LESSON03} step 2: the plots mark ${markers} zero(s); the table has ${zeros} zero value(s) in the plotted series (${zeroGaps} zero gaps)`);
    // The line search of iteration 0: the full step rejected (the cost rises), α = ½ accepted.
    await pickIteration(page, 0);
    const ls2 = await lineSearch(page);
    const rise = figureOf(figs, 'full_step_rise');
    check(ls2.trials.length === 2 && ls2.trials[0].alpha === 1 && ls2.trials[0].rejected && within(rise, Number(ls2.trials[0].actual))
      && ls2.trials[1].accepted && within(figureOf(figs, 'alpha_0'), ls2.trials[1].alpha),
      `${LESSON03} step 2: iteration 0's line search is not α = 1 rejected (actual ${fig(rise)}) then α = ½ accepted: ${JSON.stringify(ls2)}`);
    // The gap row of the Backward pass inspector: at iteration 0 a gap at the knots, at 1 none.
    const knots = Array.from({ length: s.model.T }, (_, k) => k);
    const gaps0 = await knotSummaries(page, knots);
    await pickIteration(page, 1);
    const gaps1 = await knotSummaries(page, knots);
    const g = (sums, k) => Number(sums[k].rows.gap);
    check(knots.every((k) => gaps0[k].knot === k && gaps1[k].knot === k), `${LESSON03} step 2: the heatmap's tooltip missed knots: ${JSON.stringify(gaps0)}`);
    const gapless0 = knots.filter((k) => !(g(gaps0, k) > 0));
    // knot 0's gap is x0's own (x̂0 = x0): 0; the gaps of the guess are between the knots, f(x_k, u_k) ⊖ x_{k+1}
    check(same(gapless0, [0]) && knots.slice(1).every((k) => within(gap0, g(gaps0, k))),
      `${LESSON03} step 2: iteration 0's gap row: no gap at knot(s) ${gapless0.join(', ')}; gaps ${knots.map((k) => gaps0[k].rows.gap).join(' ')}`);
    check(knots.every((k) => g(gaps1, k) === 0), `${LESSON03} step 2: iteration 1's gap row is not all 0: ${knots.map((k) => gaps1[k].rows.gap).join(' ')}`);
    await page.click('#timeline .chip[data-key=live]');
    await shot(page, '13-lesson03-step2.png');
    figures = await checkFigures(page, await state(page), `${LESSON03} step 2`, '13-lesson03-figures-2.png');
    if (figures) check(figures.passing === figures.applicable, `${LESSON03} step 2: ${figures.passing} of ${figures.applicable} figures as the text says`);
    log(`${LESSON03} step 2 (DDP): ${s.iterations} iterations; ‖ffeas‖ init ${init.cells.ffeas.text} → row 0 ${its[0].cells.ffeas.text}; ${markers} zero marker(s) on the log plots; ` +
      `iteration 0: α = ${ls2.trials[0].alphaText} rejected (actual ${ls2.trials[0].actual}), α = ${ls2.trials[1].alphaText} accepted; gap row: iteration 0 ${gaps0[1].rows.gap} at knots 1–${s.model.T - 1} (knot 0: ${gaps0[0].rows.gap}), iteration 1 all 0`);
    noProblems(`${LESSON03} step 2`);

    // ---- step 3: FDDP from the same guess ------------------------------------------------------
    figs = figsOf(3);
    s = await openLesson03Step(page, 3);
    await toolbarLabels(page, `${LESSON03} step 3, idle`);
    await click(page, '#btn-run', `run (${LESSON03} step 3)`);
    s = await runToEnd(page, `${LESSON03} step 3`);
    const it3 = figureOf(figs, 'iterations').value;
    check(s.sessionState === 'converged' && s.iterations === it3 && s.checks.passed,
      `${LESSON03} step 3: the run ended '${s.sessionState}' after ${s.iterations} iteration(s) (the text: ${it3}), checks ${JSON.stringify(s.checks?.results)}`);
    await toolbarLabels(page, `${LESSON03} step 3, converged`);
    await page.click('#plots [data-tab=plots-table]');
    rows = await tableRows(page);
    its = rows.filter((r) => r.kind === 'iteration');
    init = rows.find((r) => r.kind === 'initial');
    check(within(figureOf(figs, 'initial_gap'), cellValue(init?.cells.ffeas)), `${LESSON03} step 3: the init row's ‖ffeas‖ is ${init?.cells.ffeas.title}`);
    for (let i = 0; i <= 5; i++) {
      const fg = figureOf(figs, `gap_${i}`);
      const fa = figureOf(figs, `alpha_${i}`);
      check(within(fg, cellValue(its[i].cells.ffeas)), `${LESSON03} step 3: row ${i}'s ‖ffeas‖ ${its[i].cells.ffeas.title} (shown ${its[i].cells.ffeas.text}), the text's ${fig(fg)}`);
      check(within(fa, cellValue(its[i].cells.step)), `${LESSON03} step 3: row ${i}'s step ${its[i].cells.step.title}, the text's ${fig(fa)}`);
    }
    check(cellValue(its[6].cells.step) === 1 && cellValue(its[6].cells.ffeas) === 0, `${LESSON03} step 3: row 6 has step ${its[6].cells.step.title} and ‖ffeas‖ ${its[6].cells.ffeas.title} (the text: the first full step closes the gaps)`);
    await page.click('#plots [data-tab=plots-solver]');
    // The line search: the full step rejected in iterations 0–5, accepted in 6; the gap row fading
    // from iteration 0 to 6 (knot 25 of the heatmap), none at 7.
    const fade = [];
    for (let n = 0; n <= 7; n++) {
      await pickIteration(page, n);
      if (n <= 6) {
        const ls = await lineSearch(page);
        check(ls.trials[0]?.alpha === 1 && (n < 6 ? ls.trials[0].rejected : ls.trials[0].accepted),
          `${LESSON03} step 3: iteration ${n}'s full step is ${ls.trials[0]?.accepted ? 'accepted' : 'rejected'} (the text: rejected in 0 to 5, the first full step at 6): ${JSON.stringify(ls.trials)}`);
      }
      fade.push(Number((await knotSummaries(page, [25]))[25].rows.gap));
    }
    check(fade.slice(0, 7).every((v, i) => v > 0 && (i === 0 || v < fade[i - 1])) && fade[7] === 0,
      `${LESSON03} step 3: the gap row at knot 25 does not fade from iteration 0 to 6 and vanish at 7: ${fade.join(', ')}`);
    await page.click('#plots [data-tab=plots-table]');
    await page.click('#timeline .chip[data-key=live]');
    await page.$eval('#iter-table thead th[data-col=ffeas]', (th) => th.scrollIntoView({ block: 'nearest', inline: 'center' }));
    await shot(page, '13-lesson03-step3.png');
    figures = await checkFigures(page, await state(page), `${LESSON03} step 3`, '13-lesson03-figures-3.png');
    if (figures) check(figures.passing === figures.applicable, `${LESSON03} step 3: ${figures.passing} of ${figures.applicable} figures as the text says`);
    await page.click('#plots [data-tab=plots-solver]');
    log(`${LESSON03} step 3 (FDDP): ${s.iterations} iterations; ‖ffeas‖ ${[init, ...its.slice(0, 7)].map((r) => r.cells.ffeas.text).join(' → ')}; steps ${its.slice(0, 7).map((r) => r.cells.step.text).join(', ')}; ` +
      `full step rejected in iterations 0–5, accepted at 6; gap at knot 25 over iterations 0–7: ${fade.map((v) => fmtShort(v)).join(', ')}`);
    noProblems(`${LESSON03} step 3`);
    log(`${LESSON03}: walked through its three steps in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
    check(!defects.length, `${LESSON03}: the viewer shows\n  ${[...new Set(defects)].join('\n  ')}`);
  } finally {
    page.off('response', onResponse);
  }
}
const fmtShort = (v) => (Number.isFinite(v) ? Number(v.toPrecision(3)).toString() : String(v));

// ---- lesson 06 as its text tells it ---------------------------------------------------------
// lessons/06-gauss-kkt: every step opens the KKT panel by itself (the step's view {panel: kkt,
// knot}); the walk asserts what each "Look at" paragraph says the panel shows. The numbers come
// from the step's figures (GET /api/lessons/06-gauss-kkt: value and tolerance), not from this file.
const LESSON06 = '06-gauss-kkt';
const KKT_PANEL = '[data-testid="kkt-panel"]';

// What the KKT panel shows: its data attributes, the matrix's size, the kind, the rank, the
// residual, the Delassus eigenvalues and every row of the forces table (text as shown, title the
// full-precision value).
function kktView(page) {
  return page.evaluate(() => {
    const q = (sel) => document.querySelector(sel);
    const panel = q('[data-testid="kkt-panel"]');
    const matrix = q('[data-testid="kkt-matrix"]');
    const rank = q('[data-testid="kkt-rank"]');
    const kind = q('[data-testid="kkt-kind"]');
    const residual = q('[data-testid="kkt-residual"]');
    const eig = q('[data-testid="kkt-eigenvalues"]');
    return {
      panel: { ...panel.dataset },
      view: q('#inspectors').dataset.view,
      blocks: ['M', 'JT', 'J', '0'].filter((b) => q(`[data-testid="kkt-block-${b}"]`)),
      matrix: matrix ? { rows: Number(matrix.dataset.rows), cols: Number(matrix.dataset.cols) } : null,
      kind: kind ? { text: kind.textContent, kind: kind.dataset.kind } : null,
      rank: rank ? { text: rank.textContent, rank: Number(rank.dataset.rank), nc: Number(rank.dataset.nc), singular: rank.dataset.singular } : null,
      residual: residual ? { text: residual.textContent, value: Number(residual.dataset.value) } : null,
      eigenvalues: eig ? { text: eig.textContent, count: Number(eig.dataset.count) } : null,
      forces: [...document.querySelectorAll('[data-testid="kkt-forces"] tbody tr')].map((tr) => ({
        row: tr.dataset.row, contact: tr.dataset.contact, first: tr.children[0].textContent,
        text: tr.querySelector('td.value')?.textContent ?? '', title: tr.querySelector('td.value')?.title ?? '',
      })),
    };
  });
}

// The KKT panel ready on knot k at the session's final iterate: the step's view selector, then no
// new fetch for 600 ms (the panel asks at most every 500 ms while a run streams in and once more
// when it ends: a quiet 600 ms with the run over means no request is pending).
async function kktSettled(page, k, what, timeout = 15_000) {
  const selector = `${KKT_PANEL}[data-state="ready"][data-shown-knot="${k}"]`;
  try {
    await page.waitForSelector(selector, { timeout, state: 'attached' });
    await page.waitForSelector('#inspectors[data-view="kkt"]', { timeout: 2000, state: 'attached' });
  } catch {
    const p = await page.evaluate(() => ({ panel: { ...document.querySelector('[data-testid="kkt-panel"]').dataset }, view: document.querySelector('#inspectors').dataset.view, text: document.querySelector('#kkt-body').textContent.slice(0, 200) }));
    throw new Failure(`${what}: the KKT panel is not ready on knot ${k} (${selector}, #inspectors[data-view="kkt"]): ${JSON.stringify(p)}`);
  }
  const t0 = Date.now();
  let last = null;
  let since = Date.now();
  for (;;) {
    const p = await page.evaluate(() => {
      const e = document.querySelector('[data-testid="kkt-panel"]');
      return { state: e.dataset.state, shown: e.dataset.shownKnot, fetches: e.dataset.fetches, running: window.__mcop.state.sessionState === 'running' };
    });
    const key = p.state === 'ready' && p.shown === String(k) && !p.running ? p.fetches : null;
    if (key !== null && key === last) {
      if (Date.now() - since >= 600) return Number(p.fetches);
    } else {
      last = key;
      since = Date.now();
    }
    if (Date.now() - t0 > timeout) throw new Failure(`${what}: the KKT panel did not settle on knot ${k} within ${timeout / 1000} s: ${JSON.stringify(p)}`);
    await page.waitForTimeout(100);
  }
}

// A number as the panel shows it and what its digits resolve: half a unit of the last digit
// shown ("76.52" → 0.005, "-9.08e-4" → 5e-7).
function shownNumber(text) {
  const m = /^\s*([-+]?)(\d+)(?:\.(\d+))?(?:e([-+]?\d+))?\s*$/.exec(text);
  if (!m) return { value: NaN, resolution: NaN };
  return { value: Number(text), resolution: 0.5 * 10 ** (Number(m[4] ?? 0) - (m[3]?.length ?? 0)) };
}

// The force of row `row` of the forces table is the figure f: the number shown, within the
// figure's tolerance — or, where the display (4 significant digits) rounds more coarsely than
// that tolerance, within what its digits resolve — and the full-precision value of its tooltip
// within the tolerance itself.
function checkShownForce(kv, row, f, where) {
  const r = kv.forces.find((x) => x.row === row);
  check(r, `${where}: the forces table has no row ${row}: ${JSON.stringify(kv.forces.map((x) => x.row))}`);
  const shown = shownNumber(r.text);
  const tol = Math.max(f.tolerance ?? 0, shown.resolution);
  check(Number.isFinite(shown.value) && Math.abs(shown.value - f.value) <= tol + 1e-12 * Math.abs(f.value),
    `${where}: ${row} shows ${r.text} (the text's ${fig(f)}${tol > (f.tolerance ?? 0) ? `, the display resolves ±${tol}` : ''})`);
  check(within(f, Number(r.title)), `${where}: ${row}'s full value ${r.title} (shown ${r.text}) is not the text's ${fig(f)}`);
  return `${row} ${r.text}${tol > (f.tolerance ?? 0) ? ` (display ±${tol})` : ''}`;
}

// Hover cell (r, c) of the K heatmap: the tooltip's text and the row and column it names.
async function hoverKktCell(page, r, c) {
  const canvas = page.locator('[data-testid="kkt-matrix"] canvas[data-testid="matrix-heatmap"]');
  await canvas.scrollIntoViewIfNeeded();
  const bb = await canvas.boundingBox();
  const at = await canvas.evaluate((e) => ({ cell: Number(e.dataset.cell), left: Number(e.dataset.left), top: Number(e.dataset.top) }));
  await page.mouse.move(bb.x + at.left + (c + 0.5) * at.cell, bb.y + at.top + (r + 0.5) * at.cell);
  const tip = '[data-testid="kkt-matrix"] .matrix-tip';
  try {
    await page.waitForSelector(`${tip}:not([hidden])`, { timeout: 5000 });
  } catch {
    throw new Failure(`${LESSON06}: no tooltip over cell (${r}, ${c}) of K (layout ${JSON.stringify(at)}, canvas ${JSON.stringify(bb)})`);
  }
  const out = await page.$eval(tip, (e) => ({ text: e.textContent, row: e.dataset.row, col: e.dataset.col }));
  await page.mouse.move(0, 0);
  return out;
}

// Run the step to its end (converged, every check green) and the panel settled on knot k.
async function runLesson06Step(page, n, k, figs, noProblems) {
  const where = `${LESSON06} step ${n}`;
  const before = Number(await page.getAttribute(KKT_PANEL, 'data-fetches'));
  await click(page, '#btn-run', `run (${where})`);
  const s = await runToEnd(page, where);
  const it = figs.iterations ? figureOf(figs, 'iterations', LESSON06).value : null;
  check(s.sessionState === 'converged' && s.checks.passed && (it == null || s.iterations === it),
    `${where}: the run ended '${s.sessionState}' after ${s.iterations} iteration(s)${it == null ? '' : ` (the text: ${it})`}, checks ${JSON.stringify(s.checks?.results)}`);
  const fetches = await kktSettled(page, k, where);
  check(fetches > before, `${where}: the KKT panel was not asked again for the solved iterate (fetches ${before} → ${fetches})`);
  noProblems(where);
  return s;
}

async function lesson06WalkThrough(page, options, base, noProblems) {
  if (!options.includes(LESSON06)) {
    log(`lesson ${LESSON06}: skipped (not listed)`);
    return;
  }
  const t0 = Date.now();
  const lesson = await (await fetch(`${base}/api/lessons/${LESSON06}`)).json();
  const stepOf = (n) => lesson.steps.find((x) => x.number === n);
  const figsOf = (n) => Object.fromEntries((stepOf(n)?.figures ?? []).map((f) => [f.name, f]));
  const fig06 = (figs, name) => figureOf(figs, name, LESSON06);
  const stepLabel = async (n) => {
    const label = await page.textContent('#step-label');
    const want = `step ${n}/${lesson.steps.length}: ${stepOf(n).title}`;
    check(label.includes(want), `${LESSON06} step ${n}: the step label reads '${label}', expected '${want}'`);
  };
  // the panel must open by itself: start from the Passes tab
  await page.evaluate(() => window.__mcop.setInspectorView('passes'));

  // ---- step 1: the hopper on one point --------------------------------------------------------
  let figs = figsOf(1);
  let view = stepOf(1).view;
  check(view?.panel === 'kkt' && Number.isInteger(view.knot), `${LESSON06} step 1: GET /api/lessons/${LESSON06} gives the view ${JSON.stringify(view)}`);
  let s = await openLesson03Step(page, 1, LESSON06);
  await stepLabel(1);
  await runLesson06Step(page, 1, view.knot, figs, noProblems);
  const nv = fig06(figs, 'nv').value;
  const rows1 = fig06(figs, 'rows').value;
  let kv = await kktView(page);
  check(kv.view === 'kkt' && kv.panel.knot === String(view.knot), `${LESSON06} step 1: the KKT panel did not open by itself on knot ${view.knot}: ${JSON.stringify({ view: kv.view, panel: kv.panel })}`);
  check(same(kv.blocks, ['M', 'JT', 'J', '0']), `${LESSON06} step 1: the block labels shown are ${JSON.stringify(kv.blocks)} (expected M, Jᵀ, J, 0)`);
  check(kv.matrix?.rows === nv + rows1 && kv.matrix.cols === nv + rows1 && kv.panel.nv === String(nv) && kv.panel.nc === String(rows1),
    `${LESSON06} step 1: K is ${JSON.stringify(kv.matrix)} (panel nv ${kv.panel.nv}, nc ${kv.panel.nc}), the text's (${nv} + ${rows1})²`);
  check(kv.kind?.kind === 'contact' && kv.panel.kind === 'contact' && /contact/.test(kv.kind.text), `${LESSON06} step 1: the kind is ${JSON.stringify(kv.kind)}`);
  check(kv.rank?.rank === rows1 && kv.rank.nc === rows1 && kv.rank.singular === 'false' && kv.panel.singular === 'false' && !/singular/.test(kv.rank.text),
    `${LESSON06} step 1: the rank reads ${JSON.stringify(kv.rank)} (the text: full rank ${rows1})`);
  const residual = fig06(figs, 'residual');
  check(Number.isFinite(kv.residual?.value) && kv.residual.value <= residual.value,
    `${LESSON06} step 1: the residual is ${JSON.stringify(kv.residual)}, the text: below ${residual.value}`);
  const fz = checkShownForce(kv, 'foot_contact.z', fig06(figs, 'fz'), `${LESSON06} step 1`);
  const fx = checkShownForce(kv, 'foot_contact.x', fig06(figs, 'fx'), `${LESSON06} step 1`);
  // a cell of the Jᵀ block (rows 0 … nv − 1, columns nv …): its tooltip names the block
  const tip = await hoverKktCell(page, Math.floor(nv / 2), nv + rows1 - 1);
  check(/Jᵀ/.test(tip.text) && tip.col === kv.forces.at(-1)?.row, `${LESSON06} step 1: the tooltip over a cell of Jᵀ reads '${tip.text}' (column ${tip.col})`);
  await page.locator(KKT_PANEL).screenshot({ path: path.join(args.artifacts, '13-lesson06-step1.png') });
  let figures = await checkFigures(page, await state(page), `${LESSON06} step 1`, '13-lesson06-figures-1.png');
  if (figures) check(figures.passing === figures.applicable, `${LESSON06} step 1: ${figures.passing} of ${figures.applicable} figures as the text says`);
  log(`${LESSON06} step 1: the KKT panel opened by itself on knot ${view.knot}: K ${kv.matrix.rows}×${kv.matrix.cols} (nv ${nv} + ${rows1} rows), blocks ${kv.blocks.join(' ')}, ` +
    `'${kv.rank.text}', ${kv.residual.text}; forces ${fz}, ${fx}; tooltip '${tip.text}'`);
  noProblems(`${LESSON06} step 1`);

  // ---- step 2: heel and toe, a singular Delassus matrix ----------------------------------------
  figs = figsOf(2);
  view = stepOf(2).view;
  s = await openLesson03Step(page, 2, LESSON06);
  await stepLabel(2);
  await runLesson06Step(page, 2, view.knot, figs, noProblems);
  const rows2 = fig06(figs, 'rows').value;
  const rank2 = fig06(figs, 'rank').value;
  kv = await kktView(page);
  check(kv.view === 'kkt' && kv.panel.nc === String(rows2) && kv.panel.rank === String(rank2) && kv.panel.singular === 'true',
    `${LESSON06} step 2: the panel says ${JSON.stringify(kv.panel)} (the text: ${rows2} rows of rank ${rank2}, singular)`);
  check(kv.rank?.rank === rank2 && kv.rank.nc === rows2 && kv.rank.singular === 'true' && /singular/.test(kv.rank.text),
    `${LESSON06} step 2: the rank reads ${JSON.stringify(kv.rank)}`);
  // one Delassus eigenvalue at zero: the smallest shown is below the text's bound
  const minEig = fig06(figs, 'min_eig');
  const eig0 = shownNumber(kv.eigenvalues?.text.split(',')[0] ?? '').value;
  check(kv.eigenvalues?.count === rows2 && Math.abs(eig0) <= minEig.value, `${LESSON06} step 2: the Delassus eigenvalues read '${kv.eigenvalues?.text}' (the text: the smallest below ${minEig.value})`);
  const forces2 = ['heel.x', 'toe.x', 'heel.z', 'toe.z'].map((row) => checkShownForce(kv, row, fig06(figs, row.replace('.', '_')), `${LESSON06} step 2`));
  await page.locator(KKT_PANEL).screenshot({ path: path.join(args.artifacts, '13-lesson06-step2.png') });
  figures = await checkFigures(page, await state(page), `${LESSON06} step 2`, '13-lesson06-figures-2.png');
  if (figures) check(figures.passing === figures.applicable, `${LESSON06} step 2: ${figures.passing} of ${figures.applicable} figures as the text says`);
  log(`${LESSON06} step 2: knot ${view.knot}: '${kv.rank.text}', eigenvalues ${kv.eigenvalues.text}; forces ${forces2.join(', ')}`);
  noProblems(`${LESSON06} step 2`);

  // ---- step 3: the four-bar linkage, a loop closed by robot.loops -----------------------------
  figs = figsOf(3);
  view = stepOf(3).view;
  s = await openLesson03Step(page, 3, LESSON06);
  await stepLabel(3);
  await runLesson06Step(page, 3, view.knot, figs, noProblems);
  const rows3 = fig06(figs, 'rows').value;
  const rank3 = fig06(figs, 'rank').value;
  kv = await kktView(page);
  check(kv.view === 'kkt' && kv.panel.nc === String(rows3) && kv.panel.rank === String(rank3) && kv.panel.singular === 'false' && kv.rank?.rank === rank3,
    `${LESSON06} step 3: the panel says ${JSON.stringify(kv.panel)}, rank ${JSON.stringify(kv.rank)} (the text: ${rows3} loop rows of rank ${rank3})`);
  // the J_e rows are named after both frames (an en dash between them)
  const loop = 'coupler_end\u2013rocker_end';
  const loopRows = kv.forces.filter((r) => r.contact === loop);
  check(loopRows.length === rows3 && loopRows.every((r) => r.row.startsWith(`${loop}.`)) && /loop/.test(loopRows[0].first),
    `${LESSON06} step 3: the forces table has no ${rows3} rows of the loop ${loop}: ${JSON.stringify(kv.forces)}`);
  await page.locator(KKT_PANEL).screenshot({ path: path.join(args.artifacts, '13-lesson06-step3.png') });
  // the panel's own knot field: 10, Enter
  await page.fill('[data-testid="kkt-knot"]', '10');
  await page.press('[data-testid="kkt-knot"]', 'Enter');
  try {
    await page.waitForSelector(`${KKT_PANEL}[data-state="ready"][data-shown-knot="10"]`, { timeout: 10_000, state: 'attached' });
  } catch {
    throw new Failure(`${LESSON06} step 3: the knot field (10, Enter) did not show knot 10: ${JSON.stringify(await page.evaluate(() => window.__mcop.kkt()))}`);
  }
  const k10 = await page.evaluate(() => window.__mcop.kkt());
  check(k10.knot === 10 && k10.shownKnot === 10 && k10.nc === rows3, `${LESSON06} step 3: after the knot field, the panel is ${JSON.stringify(k10)}`);
  figures = await checkFigures(page, await state(page), `${LESSON06} step 3`, '13-lesson06-figures-3.png');
  if (figures) check(figures.passing === figures.applicable, `${LESSON06} step 3: ${figures.passing} of ${figures.applicable} figures as the text says`);
  await shot(page, '13-lesson06.png');
  log(`${LESSON06} step 3: knot ${view.knot}: ${s.model?.nv ?? '?'} velocities, '${kv.rank.text}', loop rows ${loopRows.map((r) => `${r.row} ${r.text}`).join(', ')}; ` +
    `the knot field → knot ${k10.shownKnot}`);
  noProblems(`${LESSON06} step 3`);
  log(`${LESSON06}: walked through its three steps in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

// ---- compare mode: two sessions in one view --------------------------------------------------
const LESSON05 = '05-smooth-dynamics';
const COMPARE = {
  toggle: '[data-testid="compare-toggle"]',
  form: '[data-testid="compare-form"]',
  run: '[data-testid="compare-run"]',
  close: '[data-testid="compare-close"]',
  legend: '[data-testid="compare-legend"]',
  summary: '[data-testid="compare-summary"]',
};
const ENDED_STATES = ['converged', 'stopped', 'failed', 'diverged'];

const compareState = (page) => page.evaluate(() => window.__mcop.compare());

// Open step n of a lesson as a learner does: the picker (step 1), then ▶ step by step.
async function openLessonStep(page, lessonId, n) {
  for (let k = 1; k <= n; k++) {
    const before = await state(page);
    if (k === 1) {
      if (before.lesson === lessonId && before.step === 1 && before.sessionId) continue;
      await page.selectOption('#lesson-select', lessonId);
    } else {
      await click(page, '#step-next', `the next step (${k}) of ${lessonId}`);
    }
    await waitState(
      page,
      `(() => { const s = window.__mcop.state; return s.sessionId && s.sessionId !== ${JSON.stringify(before.sessionId)} && s.lesson === ${JSON.stringify(lessonId)}
         && s.step === ${k} && s.model && s.initial && s.connection === 'connected' && s.sessionState === 'idle'; })()`,
      `a session of ${lessonId} step ${k}`,
    );
  }
}

// What the compare views show: the legend's rows, the summary's rows, the solver and trajectory
// charts' series and points.
function compareDom(page) {
  return page.evaluate((sel) => ({
    legend: Object.fromEntries([...document.querySelectorAll(`${sel.legend} [data-session]`)].map((r) => [r.dataset.session, { text: r.textContent.trim(), drawn: r.dataset.drawn ?? null }])),
    legendHidden: document.querySelector(sel.legend)?.hidden ?? true,
    rows: Object.fromEntries([...document.querySelectorAll(`${sel.summary} tr[data-session]`)].map((r) => [r.dataset.session, {
      id: r.dataset.sessionId, iterations: Number(r.dataset.iterations), converged: r.dataset.converged === 'true', state: r.dataset.state, seconds: r.dataset.seconds,
    }])),
    solver: [...document.querySelectorAll('#plots-solver .plot')].map((c) => ({ id: c.id, series: Number(c.dataset.seriesCount), a: Number(c.dataset.pointsA), b: Number(c.dataset.pointsB) })),
    trajectory: [...document.querySelectorAll('#plots-trajectory .plot:not(#plot-momentum)')].map((c) => ({ id: c.id, series: Number(c.dataset.seriesCount), a: Number(c.dataset.pointsA), b: Number(c.dataset.pointsB) })),
    momentum: [...document.querySelectorAll('#plots-trajectory #plot-momentum:not([hidden])')].map((c) => ({ id: c.id, series: Number(c.dataset.seriesCount), a: Number(c.dataset.pointsA), b: Number(c.dataset.pointsB) }))[0] ?? null,
    caption: document.querySelector('#plots-solver .compare-caption')?.textContent ?? '',
    panelHidden: document.querySelector('[data-testid="compare-panel"]')?.hidden ?? true,
    pressed: document.querySelector(sel.toggle)?.getAttribute('aria-pressed'),
  }), COMPARE);
}

const summaryOf = async (base, id) => {
  const r = await fetch(`${base}/api/sessions/${encodeURIComponent(id)}`);
  return { status: r.status, body: r.status === 200 ? await r.json() : null };
};

// The text's way to write a value: a choice's name, else the number as the viewer prints it.
const valueName = (p, v) => (Array.isArray(p.choices) ? String(p.choices[Math.round(v)]) : String(Number(Number(v).toPrecision(4))));

// Run both, wait for both ends, and check the summary, the legend, the plots and B's robot
// against the API (GET /api/sessions/{id} of each session, the lesson's parameters).
async function compareRunAndCheck(page, base, where, step, expectA, expectB) {
  await click(page, COMPARE.run, `Run both (${where})`);
  try {
    await page.waitForFunction((ended) => {
      const c = window.__mcop.compare();
      return c.active && c.a && c.b && ended.includes(c.a.state) && ended.includes(c.b.state);
    }, ENDED_STATES, { timeout: 30_000, polling: 100 });
  } catch {
    throw new Failure(`${where}: A and B did not both end within 30 s: ${JSON.stringify(await compareState(page))}`);
  }
  const c = await compareState(page);
  check(c.a.converged && c.b.converged, `${where}: A ended '${c.a.state}', B '${c.b.state}', not both converged`);
  // the summary: per session its id, iterations and convergence, as GET /api/sessions/{id} says
  await page.waitForFunction((sel) => [...document.querySelectorAll(`${sel} tr[data-session]`)].every((r) => r.dataset.converged === 'true'), COMPARE.summary, { timeout: 5000 }).catch(() => {});
  const dom = await compareDom(page);
  const api = {};
  for (const [name, want] of [['A', c.a], ['B', c.b]]) {
    const row = dom.rows[name];
    check(row && row.id === want.id, `${where}: the summary has no row ${name} for session ${want.id}: ${JSON.stringify(dom.rows)}`);
    const sum = await summaryOf(base, row.id);
    check(sum.status === 200, `${where}: GET /api/sessions/${row.id} (${name}) answered ${sum.status}`);
    api[name] = sum.body;
    check(row.iterations === sum.body.iteration && row.converged === (sum.body.state === 'converged') && row.state === sum.body.state,
      `${where}: the summary's row ${name} says ${row.iterations} iteration(s), converged ${row.converged}, state ${row.state}; the server: iteration ${sum.body.iteration}, state ${sum.body.state}`);
    const want2 = name === 'A' ? expectA : expectB;
    for (const [k, v] of Object.entries(want2)) {
      check(Number(sum.body.params?.[k]) === Number(v), `${where}: session ${name}'s ${k} is ${sum.body.params?.[k]} on the server, expected ${v}`);
    }
  }
  check(dom.rows.A.seconds !== '' && dom.rows.B.seconds !== '', `${where}: the summary has no solve time: ${JSON.stringify(dom.rows)}`);
  // the legend names the parameters that differ, by the lesson's names for their values
  const differ = (step.parameters ?? []).filter((p) => Number(expectA[p.name]) !== Number(expectB[p.name]));
  check(differ.length > 0, `${where}: A and B have the same parameters`);
  for (const p of differ) {
    const a = `A: ${p.name} = ${valueName(p, expectA[p.name])}`;
    const b = `B: ${p.name} = ${valueName(p, expectB[p.name])}`;
    check(!dom.legendHidden && dom.legend.A?.text.includes(a) && dom.legend.B?.text.includes(b), `${where}: the legend reads ${JSON.stringify(dom.legend)}, expected '${a}' and '${b}'`);
    check(dom.caption.includes(`${p.name} = ${valueName(p, expectA[p.name])}`) && dom.caption.includes(`${p.name} = ${valueName(p, expectB[p.name])}`),
      `${where}: the plots' caption reads '${dom.caption}'`);
  }
  // the solver charts: twice the series of one session, A's and B's points = their iterations + 1
  // (the initial iterate at x = −1, then one per iteration)
  check(dom.solver.length >= 4 && dom.solver.every((ch) => ch.series >= 2 && ch.series % 2 === 0 && ch.a === api.A.iteration + 1 && ch.b === api.B.iteration + 1),
    `${where}: the solver charts do not carry both series (A ${api.A.iteration + 1} points, B ${api.B.iteration + 1}): ${JSON.stringify(dom.solver)}`);
  // the trajectory charts: both sessions' series over time (q, v: nq / nv each, u: nu each)
  await page.click('#plots [data-tab=plots-trajectory]');
  await page.waitForFunction(() => window.__mcop.trajectoryPlots().every((c) => c.points > 0), null, { timeout: 5000 }).catch(() => {});
  const tdom = await compareDom(page);
  const model = (await state(page)).model;
  const drawn = await page.evaluate(() => window.__mcop.trajectoryPlots());
  check(tdom.trajectory.length === 3 && tdom.trajectory.every((ch) => ch.a > 0 && ch.b > 0) &&
    tdom.trajectory[0].series === 2 * model.nq && tdom.trajectory[1].series === 2 * model.nv && drawn.every((ch, i) => ch.series === tdom.trajectory[i].series),
    `${where}: the trajectory charts do not carry both sessions (nq ${model.nq}, nv ${model.nv}): ${JSON.stringify(tdom.trajectory)} drawn ${JSON.stringify(drawn.map((d) => d.series))}`);
  // the centroidal momentum (every trajectory has it): L_G's three components of both sessions
  check(tdom.momentum && tdom.momentum.series === 6 && tdom.momentum.a > 0 && tdom.momentum.b > 0,
    `${where}: the momentum chart does not carry both sessions' L_x, L_y, L_z: ${JSON.stringify(tdom.momentum)}`);
  await page.click('#plots [data-tab=plots-solver]');
  // B's robot: drawn beside A's, one object per visual element, posed from B's trajectory
  const sc = c.scene;
  check(sc && sc.drawn && sc.objects === model.visuals && sc.knots > 0 && dom.legend.B?.drawn === 'true',
    `${where}: B's robot is not drawn (${model.visuals} visual(s)): ${JSON.stringify(sc)}, legend ${JSON.stringify(dom.legend.B)}`);
  return { c, api, dom };
}

// Close compare (by `how`) and check session B is gone from the server, A still there.
async function closeCompareAndCheck(page, base, where, how) {
  const c = await compareState(page);
  await how();
  const t0 = Date.now();
  let gone = null;
  while (Date.now() - t0 < 5000) {
    gone = await summaryOf(base, c.b.id);
    if (gone.status === 404) break;
    await new Promise((r) => setTimeout(r, 50));
  }
  check(gone?.status === 404, `${where}: after closing compare, GET /api/sessions/${c.b.id} answers ${gone?.status}, not 404`);
  check((await summaryOf(base, c.a.id)).status === 200, `${where}: closing compare ended session A (${c.a.id}) too`);
  await page.waitForFunction(() => !window.__mcop.compare().active && !window.__mcop.compare().scene, null, { timeout: 5000 }).catch(() => {});
  const after = await compareState(page);
  const dom = await compareDom(page);
  check(!after.active && !after.scene && dom.panelHidden && dom.legendHidden && dom.pressed === 'false' && dom.solver.every((ch) => !Number.isFinite(ch.b)) && dom.solver[0].series === 1,
    `${where}: compare did not close back to the single view: ${JSON.stringify({ after, dom })}`);
  return c.b.id;
}

async function compareWalkThrough(page, options, base, noProblems) {
  if (!options.includes(LESSON05)) {
    log(`compare: skipped (${LESSON05} not listed)`);
    return;
  }
  const t0 = Date.now();
  const lesson = await (await fetch(`${base}/api/lessons/${LESSON05}`)).json();
  const hasChoice = (st) => (st.parameters ?? []).some((p) => Array.isArray(p.choices) && p.choices.length > 1);
  // The compare button on a step that does not open compare by itself (lesson 06's four-bar, RK4
  // against Euler, when listed; else a step of lesson 05 without a compare view).
  const manualLessonId = options.includes(LESSON06) ? LESSON06 : LESSON05;
  const manualLesson = manualLessonId === LESSON05 ? lesson : await (await fetch(`${base}/api/lessons/${manualLessonId}`)).json();
  const step = [...manualLesson.steps].reverse().find((st) => hasChoice(st) && st.view?.panel !== 'compare');
  check(step, `${manualLessonId} has no step with a choice parameter and without a compare view`);
  const choice = step.parameters.find((p) => Array.isArray(p.choices) && p.choices.length > 1);
  const other = (Math.round(choice.default) + 1) % choice.choices.length;
  const defaults = Object.fromEntries(step.parameters.map((p) => [p.name, p.default]));
  const where = `compare (${manualLessonId} step ${step.number}, ${choice.name} ${choice.choices[choice.default]} | ${choice.choices[other]})`;

  await page.evaluate(() => window.__mcop.setInspectorView('passes'));
  await openLessonStep(page, manualLessonId, step.number);
  const help = await page.$$eval('#help dt', (dts) => dts.map((dt) => [dt.textContent.trim(), dt.nextElementSibling?.textContent ?? '']));
  check(help.some(([k, what]) => k === 'C' && /compare/i.test(what)), `the help does not list C for compare: ${JSON.stringify(help)}`);
  check(!(await compareState(page)).active, `${where}: compare is open before the button`);
  await click(page, COMPARE.toggle, `the Compare button (${where})`);
  await waitState(page, () => { const c = window.__mcop.compare(); return c.active && c.b?.state === 'idle' && c.b.connection === 'connected'; }, `${where}: session B to open`);
  // B's form: one field per parameter of the step, a menu for a choice (its names), A's values
  const fields = await page.$$eval(`${COMPARE.form} [data-param]`, (els) => els.map((e) => ({ name: e.dataset.param, tag: e.tagName, value: e.value, options: e.tagName === 'SELECT' ? [...e.options].map((o) => o.textContent) : null })));
  const valuesA = (await state(page)).params;
  for (const p of step.parameters) {
    const f = fields.find((x) => x.name === p.name);
    check(f, `${where}: B's form has no field ${p.name}: ${JSON.stringify(fields)}`);
    if (p.choices) check(f.tag === 'SELECT' && JSON.stringify(f.options) === JSON.stringify(p.choices.map(String)), `${where}: ${p.name} is not a menu of ${p.choices.join(', ')}: ${JSON.stringify(f)}`);
    check(Number(f.value) === Number(valuesA[p.name]), `${where}: B's ${p.name} starts at ${f.value}, A has ${valuesA[p.name]}`);
  }
  const first = await compareState(page);
  check(first.b.id !== first.a.id && (await summaryOf(base, first.b.id)).status === 200, `${where}: session B is not a second session on the server: ${JSON.stringify(first)}`);
  // B = the other choice: B is opened again with it (a new idle session)
  await page.selectOption(`${COMPARE.form} select[data-param="${choice.name}"]`, String(other));
  await waitState(page, `(() => { const c = window.__mcop.compare(); return c.b && c.b.id !== ${JSON.stringify(first.b.id)} && c.b.state === 'idle' && c.b.params?.[${JSON.stringify(choice.name)}] === ${other}; })()`,
    `${where}: session B with ${choice.name} = ${choice.choices[other]}`);
  const replaced = await summaryOf(base, first.b.id);
  check(replaced.status === 404, `${where}: the first session B (${first.b.id}) still exists after B's parameters changed (${replaced.status})`);
  const expectA = { ...defaults };
  const expectB = { ...defaults, [choice.name]: other };
  const r1 = await compareRunAndCheck(page, base, where, step, expectA, expectB);
  await shot(page, '14-compare.png');
  log(`${where}: A ${r1.c.a.id} ${r1.c.a.state} after ${r1.api.A.iteration} iteration(s), B ${r1.c.b.id} ${r1.c.b.state} after ${r1.api.B.iteration}; ` +
    `legend '${r1.dom.legend.A.text}' / '${r1.dom.legend.B.text}', solver series ${r1.dom.solver.map((ch) => ch.series).join('/')}, B drawn with ${r1.c.scene.objects} object(s)`);
  const goneId = await closeCompareAndCheck(page, base, where, () => page.click(COMPARE.close));
  log(`${where}: closed, session B ${goneId} → 404`);
  noProblems(where);

  // A step whose view asks for compare (GET /api/lessons/{id} → steps[].view: {panel: "compare",
  // params}): lesson 05's integrators step (euler against rk4) has one; were it gone, the lesson's
  // answer would be extended here with one. The page opens compare by itself, A = the step's
  // defaults, B = them overridden by view.params.
  const viewLessonId = LESSON05;
  const viewLesson = lesson;
  const vstep = viewLesson.steps.find((st) => st.view?.panel === 'compare') ?? [...viewLesson.steps].reverse().find(hasChoice);
  check(vstep, `${viewLessonId} has no step with a choice parameter`);
  const vchoice = vstep.parameters.find((p) => Array.isArray(p.choices) && p.choices.length > 1);
  const vother = (Math.round(vchoice.default) + 1) % vchoice.choices.length;
  const vwhere = `compare by the step's view (${viewLessonId} step ${vstep.number}, ${vchoice.name} = ${vchoice.choices[vother]} for B)`;
  const pattern = `${base}/api/lessons/${viewLessonId}`;
  const served = vstep.view?.panel === 'compare' ? null : { panel: 'compare', params: { [vchoice.name]: vother } };
  if (served) {
    await page.route(pattern, async (route) => {
      const res = await route.fetch();
      const json = await res.json();
      json.steps.find((x) => x.number === vstep.number).view = served;
      await route.fulfill({ response: res, json });
    });
  }
  const view = served ?? vstep.view;
  try {
    await page.evaluate((h) => { location.hash = h; }, `#lesson=${encodeURIComponent(viewLessonId)}&step=${vstep.number}`);
    await page.reload({ waitUntil: 'load', timeout: 20_000 });
    await waitState(page, `(() => { const c = window.__mcop?.compare?.(); const s = window.__mcop?.state; return c?.active && c.b?.state === 'idle' && c.b.connection === 'connected'
        && s?.lesson === ${JSON.stringify(viewLessonId)} && s.step === ${vstep.number} && s.sessionState === 'idle' && s.model && c.a?.id; })()`, `${vwhere}: compare to open by itself`);
  } finally {
    if (served) await page.unroute(pattern);
  }
  const vdefaults = Object.fromEntries(vstep.parameters.map((p) => [p.name, p.default]));
  const vB = { ...vdefaults };
  for (const [k, v] of Object.entries(view.params ?? {})) {
    const p = vstep.parameters.find((x) => x.name === k);
    vB[k] = typeof v === 'string' && p?.choices ? p.choices.indexOf(v) : v;
  }
  const formB = await page.$$eval(`${COMPARE.form} [data-param]`, (els) => Object.fromEntries(els.map((e) => [e.dataset.param, Number(e.value)])));
  check(Object.entries(vB).every(([k, v]) => formB[k] === Number(v)), `${vwhere}: B's form holds ${JSON.stringify(formB)}, expected ${JSON.stringify(vB)}`);
  const r2 = await compareRunAndCheck(page, base, vwhere, vstep, vdefaults, vB);
  await shot(page, '14-compare-view.png');
  log(`${vwhere}: opened by itself; A ${r2.api.A.iteration} iteration(s), B ${r2.api.B.iteration}, both converged; legend '${r2.dom.legend.A.text}' / '${r2.dom.legend.B.text}'`);
  // C closes it (the keyboard shortcut; the focus is on a button, not in a field)
  const goneId2 = await closeCompareAndCheck(page, base, vwhere, () => page.keyboard.press('c'));
  log(`${vwhere}: C closed it, session B ${goneId2} → 404`);
  noProblems(vwhere);
  log(`compare: walked in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

// ---- lesson 08: two formulations, physical consistency, outer rounds --------------------------
// Step 1 opens compare by itself (A hierarchical, B = the view's formulation: single); both run
// to convergence, and the convergence plot draws the physical consistency of every iterate for
// both sessions and B's outer rounds of the augmented Lagrangian (as many as the step's figure
// single_rounds). Step 2 (A single, B hierarchical): A's rounds marked, the iteration table's
// consistency column (mm) against the step's figures, and the KKT panel of a knot whose forces
// are decision variables (`kind: "forces"`). Every number from GET /api/lessons/08-formulations.
const LESSON08 = '08-formulations';

// The consistency chart as drawn: shown, its legend rows, the outer marks (per session: round,
// iteration, tooltip), and the page's account of it (window.__mcop.plots().consistency).
function consistencyView(page) {
  return page.evaluate(() => {
    const box = document.querySelector('#plot-consistency');
    const marks = (sel) => [...document.querySelectorAll(`#plot-consistency [data-testid="${sel}"]`)].filter((m) => !m.hidden)
      .map((m) => ({ round: Number(m.dataset.round), iteration: Number(m.dataset.iteration), title: m.title, left: parseFloat(m.style.left) }));
    return {
      hidden: box?.hidden ?? true,
      height: box?.getBoundingClientRect().height ?? 0,
      seriesA: !!box?.querySelector('[data-testid="plot-series-consistency"]'),
      seriesB: !!box?.querySelector('[data-testid="compare-series-consistency"]'),
      marksA: marks('plot-outer-mark'),
      marksB: marks('compare-outer-mark'),
      stopMarks: document.querySelectorAll('#plot-stop .outer-mark:not([hidden])').length,
      plots: window.__mcop.plots().consistency,
    };
  });
}

// Waits until the consistency chart has every iterate of A (and of B when compare is on) and the
// rounds wanted, then returns what it shows.
async function consistencySettled(page, where, want) {
  try {
    await page.waitForFunction((w) => {
      const c = window.__mcop.plots().consistency;
      return c.shown && c.points.A === w.pointsA && c.points.B === w.pointsB && c.drawn.A === w.marksA && c.drawn.B === w.marksB;
    }, want, { timeout: 5000, polling: 100 });
  } catch {
    throw new Failure(`${where}: the consistency chart does not show ${JSON.stringify(want)}: ${JSON.stringify(await consistencyView(page))}`);
  }
  return consistencyView(page);
}

const OUTER_TITLE = /^(?:[AB]: )?outer round (\d+): ‖h‖∞ = ([-0-9.e+]+) m, ρ = ([-0-9.e+]+) /;

// The marks of one session: rounds 1 … n in order, at strictly increasing iterations, each with
// its tooltip ("outer round r: ‖h‖∞ = … m, ρ = …"); the violations fall, the penalties never do.
function checkOuterMarks(marks, n, where) {
  check(marks.length === n, `${where}: ${marks.length} outer-round mark(s) drawn, the lesson says ${n}: ${JSON.stringify(marks)}`);
  let last = null;
  for (const [i, m] of marks.entries()) {
    const t = OUTER_TITLE.exec(m.title);
    check(t && Number(t[1]) === i + 1 && m.round === i + 1, `${where}: mark ${i} reads '${m.title}' (round ${m.round}), expected round ${i + 1}`);
    const v = Number(t[2]);
    const rho = Number(t[3]);
    check(Number.isFinite(v) && v > 0 && Number.isFinite(rho) && rho > 0, `${where}: round ${i + 1}'s tooltip has no ‖h‖∞ or ρ: '${m.title}'`);
    if (last) {
      check(m.iteration > last.iteration && m.left > last.left, `${where}: round ${i + 1} (iteration ${m.iteration}, x ${m.left} px) is not after round ${i} (iteration ${last.iteration}, x ${last.left} px)`);
      check(v < last.v && rho >= last.rho, `${where}: round ${i + 1}: ‖h‖∞ ${v} after ${last.v}, ρ ${rho} after ${last.rho}`);
    }
    last = { ...m, v, rho };
  }
}

async function lesson08WalkThrough(page, options, base, noProblems) {
  if (!options.includes(LESSON08)) {
    log(`lesson ${LESSON08}: skipped (not listed)`);
    return;
  }
  const t0 = Date.now();
  const lesson = await (await fetch(`${base}/api/lessons/${LESSON08}`)).json();
  const stepOf = (n) => lesson.steps.find((x) => x.number === n);
  const figsOf = (n) => Object.fromEntries((stepOf(n)?.figures ?? []).map((f) => [f.name, f]));
  const fig08 = (figs, name) => figureOf(figs, name, LESSON08);
  const formulationOf = (st, v) => st.parameters.find((p) => p.name === 'formulation').choices[Math.round(v)];
  const valuesOf = (st) => {
    const a = Object.fromEntries(st.parameters.map((p) => [p.name, p.default]));
    const b = { ...a };
    for (const [k, v] of Object.entries(st.view?.params ?? {})) {
      const p = st.parameters.find((x) => x.name === k);
      b[k] = typeof v === 'string' && p?.choices ? p.choices.indexOf(v) : v;
    }
    return { a, b };
  };
  const openedByView = async (st, where) => {
    await waitState(page, `(() => { const c = window.__mcop.compare(); const s = window.__mcop.state; return c.active && c.step === ${st.number} && c.b?.state === 'idle'
        && c.b.connection === 'connected' && s.lesson === ${JSON.stringify(LESSON08)} && s.step === ${st.number} && s.sessionState === 'idle' && c.a?.id; })()`, `${where}: compare to open by itself`);
    const dom = await compareDom(page);
    check(!dom.panelHidden && !dom.legendHidden && dom.pressed === 'true', `${where}: compare is not drawn: ${JSON.stringify(dom)}`);
  };
  await page.evaluate(() => window.__mcop.setInspectorView('passes'));

  // ---- step 1: A hierarchical, B single --------------------------------------------------------
  const st1 = stepOf(1);
  check(st1?.view?.panel === 'compare', `${LESSON08} step 1: GET /api/lessons/${LESSON08} gives the view ${JSON.stringify(st1?.view)}`);
  const v1 = valuesOf(st1);
  check(formulationOf(st1, v1.a.formulation) === 'hierarchical' && formulationOf(st1, v1.b.formulation) === 'single',
    `${LESSON08} step 1: A is ${formulationOf(st1, v1.a.formulation)}, B ${formulationOf(st1, v1.b.formulation)} (expected hierarchical | single)`);
  const where1 = `${LESSON08} step 1 (compare: hierarchical | single)`;
  await openLessonStep(page, LESSON08, 1);
  await openedByView(st1, where1);
  const r1 = await compareRunAndCheck(page, base, where1, st1, v1.a, v1.b);
  const figs1 = figsOf(1);
  const rounds1 = fig08(figs1, 'single_rounds').value;
  check(within(fig08(figs1, 'iterations'), r1.api.A.iteration) && within(fig08(figs1, 'single_iterations'), r1.api.B.iteration),
    `${where1}: A converged after ${r1.api.A.iteration} iteration(s), B after ${r1.api.B.iteration}; the text: ${fig(fig08(figs1, 'iterations'))}, ${fig(fig08(figs1, 'single_iterations'))}`);
  // the consistency of every iterate of both sessions (init + one per iteration), B's rounds marked
  const c1 = await consistencySettled(page, where1, { pointsA: r1.api.A.iteration + 1, pointsB: r1.api.B.iteration + 1, marksA: 0, marksB: rounds1 });
  check(!c1.hidden && c1.height >= 110 && c1.seriesA && c1.seriesB && same(c1.plots.legend, ['plot-series-consistency', 'compare-series-consistency']),
    `${where1}: the consistency series are not both drawn: ${JSON.stringify(c1)}`);
  check(c1.plots.outerRounds.A === 0 && c1.plots.outerRounds.B === rounds1 && c1.marksA.length === 0, `${where1}: the hierarchical session A has outer rounds: ${JSON.stringify(c1.plots)}`);
  checkOuterMarks(c1.marksB, rounds1, `${where1}: B's rounds`);
  check(c1.stopMarks === rounds1, `${where1}: the stop chart marks ${c1.stopMarks} round(s), B has ${rounds1}`);
  // the largest drift plotted: A's (hierarchical: RK4's drift only), B's on its way
  const driftA = fig08(figs1, 'drift');
  const driftB = fig08(figs1, 'single_drift');
  check(within(driftA, c1.plots.max.A) && within(driftB, c1.plots.max.B),
    `${where1}: the largest consistency plotted is ${c1.plots.max.A} m for A, ${c1.plots.max.B} m for B; the text's ${fig(driftA)}, ${fig(driftB)}`);
  await shot(page, '15-lesson08-compare.png');
  await page.locator('#plots').screenshot({ path: path.join(args.artifacts, '15-lesson08-plots.png') });
  await page.locator('#plot-consistency').screenshot({ path: path.join(args.artifacts, '15-lesson08-consistency.png') });
  log(`${where1}: A ${r1.api.A.iteration} iteration(s), B ${r1.api.B.iteration}; consistency points ${c1.plots.points.A}/${c1.plots.points.B}, ` +
    `B's outer rounds at iterations ${c1.marksB.map((m) => m.iteration).join(', ')} ('${c1.marksB[0].title.slice(0, 60)}…')`);
  noProblems(where1);

  // ---- step 2: A single, B hierarchical --------------------------------------------------------
  const st2 = stepOf(2);
  if (!st2 || st2.view?.panel !== 'compare') {
    log(`${LESSON08} step 2: skipped (no compare view)`);
  } else {
    const v2 = valuesOf(st2);
    const where2 = `${LESSON08} step 2 (compare: ${formulationOf(st2, v2.a.formulation)} | ${formulationOf(st2, v2.b.formulation)})`;
    check(formulationOf(st2, v2.a.formulation) === 'single', `${where2}: A is not the single formulation`);
    await openLessonStep(page, LESSON08, 2);
    await openedByView(st2, where2);
    const r2 = await compareRunAndCheck(page, base, where2, st2, v2.a, v2.b);
    const figs2 = figsOf(2);
    const rounds2 = fig08(figs2, 'rounds').value;
    const c2 = await consistencySettled(page, where2, { pointsA: r2.api.A.iteration + 1, pointsB: r2.api.B.iteration + 1, marksA: rounds2, marksB: 0 });
    checkOuterMarks(c2.marksA, rounds2, `${where2}: A's rounds`);
    await page.locator('#plot-consistency').screenshot({ path: path.join(args.artifacts, '15-lesson08-consistency-2.png') });
    check(c2.seriesA && c2.seriesB, `${where2}: the consistency series are not both drawn: ${JSON.stringify(c2)}`);
    // the table (A's): a consistency column in mm, the text's first and final iterates, the
    // inconsistent iterates (farther than 1 mm), a round column
    await page.click('#plots [data-tab=plots-table]');
    const rows = await tableRows(page);
    const its = rows.filter((r) => r.kind === 'iteration');
    const head = (await iterationTable(page)).head;
    check(head.includes('consistency') && head.includes('round') && its.length === r2.api.A.iteration && its.every((r) => / mm$/.test(r.cells.consistency?.text ?? '')),
      `${where2}: the table has no consistency column in mm (head ${head.join(' | ')}): ${JSON.stringify(its.slice(0, 2).map((r) => r.cells.consistency))}`);
    const first = fig08(figs2, 'first');
    const final = fig08(figs2, 'final');
    const inconsistent = fig08(figs2, 'inconsistent');
    check(within(first, Number(cellValue(its[0].cells.consistency).toPrecision(2))), `${where2}: row 0's consistency ${its[0].cells.consistency.title} m, the text's ${fig(first)}`);
    check(cellValue(its.at(-1).cells.consistency) <= final.value + final.tolerance, `${where2}: the last row's consistency ${its.at(-1).cells.consistency.title} m, the text: at most ${final.value}`);
    const far = its.filter((r) => cellValue(r.cells.consistency) > 1e-3).length;
    check(within(inconsistent, far), `${where2}: ${far} row(s) farther than 1 mm, the text's ${fig(inconsistent)}`);
    const starts = await page.$$eval('#iter-table tbody tr.outer-start', (trs) => trs.map((t) => Number(t.dataset.key)));
    check(same(starts, c2.marksA.map((m) => m.iteration)), `${where2}: the table starts rounds at ${JSON.stringify(starts)}, the plot at ${JSON.stringify(c2.marksA.map((m) => m.iteration))}`);
    await page.click('#plots [data-tab=plots-solver]');
    // the KKT panel of a contact knot of the single formulation: the forces are the solver's
    const knot = Math.floor((await state(page)).model.T / 2);
    await page.evaluate((k) => window.__mcop.showKkt(k), knot);
    await kktSettled(page, knot, `${where2}: KKT panel`);
    const kv = await kktView(page);
    check(kv.panel.kind === 'forces' && kv.kind?.kind === 'forces' && /forces as decision variables/.test(kv.kind.text) && /KKT violation/.test(kv.residual?.text ?? '')
      && Number.isFinite(kv.residual.value) && kv.residual.value >= 0 && kv.forces.length === Number(kv.panel.nc) && kv.forces.length > 0,
      `${where2}: the KKT panel of knot ${knot} does not show forces as decision variables: ${JSON.stringify({ panel: kv.panel, kind: kv.kind, residual: kv.residual, forces: kv.forces.length })}`);
    await page.locator(KKT_PANEL).screenshot({ path: path.join(args.artifacts, '15-lesson08-kkt.png') });
    await page.evaluate(() => window.__mcop.setInspectorView('passes'));
    log(`${where2}: A ${r2.api.A.iteration} iteration(s) in ${rounds2} outer round(s) (rows starting them: ${starts.join(', ')}), ${far} iterate(s) beyond 1 mm; ` +
      `KKT of knot ${knot}: ${kv.kind.text.slice(0, 60)}…, ${kv.residual.text.slice(0, 40)}`);
    noProblems(where2);
  }
  log(`lesson ${LESSON08}: walked in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

// ---- lesson 10: a floating base, the centre of mass over four feet -----------------------------
// Step 1 (the base turned in the air, no contact): the robot and the CoM's path drawn, no support
// polygon. Step 2 solved: what the text says the viewer draws — the support polygon (the convex
// hull of the four feet on the ground), the CoM's path and its ground projection — read from the
// scene (window.__mcop.sceneSummary(): support, comPath): at the last knot the polygon is the four
// feet and the CoM's ground point inside it, where the step's figures put the CoM, at least the
// text's margin inside; the path has a point per state; the CoM option hides and shows it all.
// Numbers from GET /api/lessons/10-floating-base, but the feet's positions.
const LESSON10 = '10-floating-base';
// The quadruped's feet at its standing posture (assets/robots/quadruped.urdf): x = ±0.19 m (the
// hips; thigh and shank, at 0.7 and −0.7 rad, cancel along x), y = ±(0.1 + 0.055 + 0.03) m.
const QUADRUPED_FEET = { x: 0.19, y: 0.185, within: 0.01 };

// The scene once it shows knot k of the current iterate (and, when given, `count` vertices).
async function sceneAtKnot(page, k, where, count = null) {
  await page.evaluate((j) => window.__mcop.showKnot(j), k);
  try {
    await page.waitForFunction(([j, c]) => {
      const x = window.__mcop.sceneSummary();
      return x.support?.knot === j && (c == null || x.support.count === c);
    }, [k, count], { timeout: 5000, polling: 100 });
  } catch {
    throw new Failure(`${where}: the scene does not show knot ${k}${count == null ? '' : ` with a ${count}-vertex support polygon`}: ${JSON.stringify((await page.evaluate(() => window.__mcop.sceneSummary())).support)}`);
  }
  return page.evaluate(() => window.__mcop.sceneSummary());
}

async function lesson10WalkThrough(page, options, base, noProblems) {
  if (!options.includes(LESSON10)) {
    log(`lesson ${LESSON10}: skipped (not listed)`);
    return;
  }
  const t0 = Date.now();
  const lesson = await (await fetch(`${base}/api/lessons/${LESSON10}`)).json();
  const stepOf = (n) => lesson.steps.find((x) => x.number === n);
  const figsOf = (n) => Object.fromEntries((stepOf(n)?.figures ?? []).map((f) => [f.name, f]));
  const fig10 = (figs, name) => figureOf(figs, name, LESSON10);
  // a figure against the scene's float32 copy of the trajectory
  const near = (f, x) => Number.isFinite(x) && Math.abs(x - f.value) <= (f.tolerance ?? 0) + 1e-6;

  // ---- step 1: turning on SE(3) — no contact, no polygon ---------------------------------------
  const st1 = stepOf(1);
  const where1 = `${LESSON10} step 1 (${st1?.title})`;
  await openLessonStep(page, LESSON10, 1);
  const knots1 = st1?.knots ?? (await state(page)).model.T;
  await page.waitForFunction(() => window.__mcop.sceneSummary().meshesPending === 0, null, { timeout: 10_000 }).catch(() => {});
  // The scene may show knot 0 before the initial trajectory's CoM path is built (on a loaded
  // machine it came after the first summary): wait for it, then check what is drawn.
  await page.waitForFunction((n) => window.__mcop.sceneSummary().comPath?.points === n, knots1 + 1,
    { timeout: 10_000, polling: 100 }).catch(() => {});
  const s1 = await sceneAtKnot(page, 0, where1);
  check(!s1.planar && s1.visuals > 0 && s1.objects === s1.visuals, `${where1}: the robot is not drawn (one object per visual element): ${JSON.stringify(s1)}`);
  check(s1.com && s1.comPath.drawn && s1.comPath.points === knots1 + 1 && !s1.comPath.ground,
    `${where1}: the CoM's path has ${s1.comPath.points} point(s) (drawn ${s1.comPath.drawn}, ground ${s1.comPath.ground}), expected ${knots1 + 1} and no ground path`);
  check(!s1.support.drawn && s1.support.count === 0 && s1.support.inside === null && !s1.support.comGroundDrawn,
    `${where1}: a support polygon is drawn without contacts: ${JSON.stringify(s1.support)}`);
  const legend1 = await page.textContent('#view-legend');
  check(!/support polygon/.test(legend1), `${where1}: the legend names a support polygon without contacts: '${legend1}'`);
  await shot(page, '16-lesson10-step1.png');
  log(`${where1}: ${s1.objects}/${s1.visuals} visual(s) drawn, CoM path of ${s1.comPath.points} points, no support polygon`);
  noProblems(where1);

  // ---- step 2: the centre of mass over four feet -----------------------------------------------
  const st2 = stepOf(2);
  const figs2 = figsOf(2);
  const where2 = `${LESSON10} step 2 (${st2?.title})`;
  await openLessonStep(page, LESSON10, 2);
  await click(page, '#btn-run', `run (${where2})`);
  const s = await runToEnd(page, where2, 60_000);
  const it = fig10(figs2, 'iterations');
  check(s.sessionState === 'converged' && s.checks.passed && within(it, s.iterations),
    `${where2}: the run ended '${s.sessionState}' after ${s.iterations} iteration(s) (the text: ${fig(it)}), checks ${JSON.stringify(s.checks?.results)}`);
  const T = st2?.knots ?? s.model.T;
  // The last knot (the terminal state, which stands on the last running knot's contacts).
  const sum = await sceneAtKnot(page, T, where2, 4);
  const sp = sum.support;
  check(sp.drawn && sp.count === 4 && sp.from === T - 1 && Number.isFinite(sp.z),
    `${where2}: the support polygon at the last knot ${T}: ${JSON.stringify(sp)} (expected 4 vertices, from knot ${T - 1})`);
  const feet = sp.vertices.every(([x, y]) => Math.abs(Math.abs(x) - QUADRUPED_FEET.x) <= QUADRUPED_FEET.within && Math.abs(Math.abs(y) - QUADRUPED_FEET.y) <= QUADRUPED_FEET.within);
  const corners = new Set(sp.vertices.map(([x, y]) => `${Math.sign(x)}${Math.sign(y)}`)).size;
  check(feet && corners === 4, `${where2}: the polygon's vertices ${JSON.stringify(sp.vertices)} are not the four feet (±${QUADRUPED_FEET.x}, ±${QUADRUPED_FEET.y}) m`);
  const comX = fig10(figs2, 'com_x');
  const comY = fig10(figs2, 'com_y');
  const margin = fig10(figs2, 'margin');
  check(sp.comGroundDrawn && sp.inside === true && near(comX, sp.comGround?.[0]) && near(comY, sp.comGround?.[1]) && sp.comGround[2] === sp.z,
    `${where2}: the CoM's ground point at the last knot is ${JSON.stringify(sp.comGround)} (inside ${sp.inside}), the text: (${fig(comX)}, ${fig(comY)}) inside`);
  check(Number.isFinite(sp.margin) && sp.margin >= margin.value - (margin.tolerance ?? 0) - 1e-6,
    `${where2}: the CoM's ground point is ${sp.margin} m inside the polygon at the last knot, the text: at least ${fig(margin)} at every knot`);
  check(sum.comPath.drawn && sum.comPath.ground && sum.comPath.points === T + 1,
    `${where2}: the CoM's path has ${sum.comPath.points} point(s) (drawn ${sum.comPath.drawn}, ground ${sum.comPath.ground}), expected ${T + 1} (knots + 1)`);
  const legend = await page.textContent('#view-legend');
  check(/support polygon/.test(legend), `${where2}: the legend does not name the support polygon: '${legend}'`);
  await shot(page, '16-lesson10-support.png');
  // The first knot: the same feet, the CoM where it starts.
  const first = await sceneAtKnot(page, 0, where2, 4);
  const comX0 = fig10(figs2, 'com_x0');
  check(first.support.drawn && first.support.from === 0 && first.support.inside === true && near(comX0, first.support.comGround?.[0]),
    `${where2}: at knot 0 the support is ${JSON.stringify(first.support)}, the text: the CoM at x = ${fig(comX0)}, inside`);
  // The CoM option hides the polygon, the ground point and the paths, and shows them again.
  await page.uncheck('#opt-com');
  const off = await page.evaluate(() => window.__mcop.sceneSummary());
  const legendOff = await page.textContent('#view-legend');
  check(!off.com && !off.support.drawn && !off.support.comGroundDrawn && !off.comPath.drawn && !off.comPath.ground && off.support.count === 4 && !/support polygon/.test(legendOff),
    `${where2}: unticking CoM leaves drawn ${JSON.stringify({ com: off.com, support: off.support, comPath: off.comPath })}, legend '${legendOff}'`);
  await page.check('#opt-com');
  const on = await page.evaluate(() => window.__mcop.sceneSummary());
  check(on.com && on.support.drawn && on.support.comGroundDrawn && on.comPath.drawn && on.comPath.ground, `${where2}: ticking CoM again does not draw ${JSON.stringify({ support: on.support, comPath: on.comPath })}`);
  log(`${where2}: converged after ${s.iterations} iteration(s); at knot ${T} a support polygon of ${sp.count} feet ` +
    `${sp.vertices.map(([x, y]) => `(${x.toFixed(3)}, ${y.toFixed(3)})`).join(' ')} at z = ${sp.z.toFixed(4)} m, the CoM's ground point ` +
    `(${sp.comGround[0].toFixed(4)}, ${sp.comGround[1].toFixed(4)}) inside by ${sp.margin.toFixed(4)} m; CoM path of ${sum.comPath.points} points`);
  noProblems(where2);
  log(`lesson ${LESSON10}: walked in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

// Lesson 11 (quadruped gaits), step 1: the trot at its defaults, run to convergence in the text's
// iterations, every check green; then knot by knot what the text tells the student to watch, read
// from the scene (window.__mcop.sceneSummary(): frictionCones, forceArrows, forces): the phases of
// the model event (with the impulse knot each touch-down inserts) say which feet stand — four
// cones and four force arrows on four-foot support, two in a swing, on a diagonal pair (by their
// positions about the CoM's ground point: front-left with hind-right or front-right with
// hind-left), the other diagonal at the next swing, an impulse arrow per foot at each touch-down —
// and every drawn force inside its cone within the forces_unilateral check's tolerance, the
// largest violation no more than the check measured. Then gait = walk (the re-solve's first iterate,
// not solved again): one foot lifted per swing,
// each foot once. Numbers from GET /api/lessons/11-quadruped-gaits.
const LESSON11 = '11-quadruped-gaits';

// The knots of the model event's phases (window.__mcop.modelPhases()): each phase's [start, end)
// and contacts, with the impulse knot that `impulse: auto` puts before a phase that adds a contact
// (a touch-down).
function phaseKnots(modelPhases) {
  const phases = [];
  const impulses = [];
  let k = 0;
  let before = null;
  for (const ph of modelPhases ?? []) {
    if (before && ph.contacts.some((c) => !before.includes(c))) impulses.push(k++);
    phases.push({ start: k, end: k + ph.knots, contacts: [...ph.contacts].sort(), friction: ph.friction ?? {} });
    k += ph.knots;
    before = ph.contacts;
  }
  return { phases, impulses, knots: k };
}

// The scene's forces at each of knots ks, one knot after the other in one evaluation (showKnot
// poses the scene at once; no frame is drawn between them): per knot what sceneSummary() says of
// its cones and arrows, and the CoM's ground point.
async function forcesAtKnots(page, ks, where) {
  const out = await page.evaluate((list) => list.map((k) => {
    window.__mcop.showKnot(k);
    const x = window.__mcop.sceneSummary();
    return { k, knot: x.support?.knot, forcesKnot: x.forcesKnot, frictionCones: x.frictionCones, forceArrows: x.forceArrows,
      impulseArrows: x.impulseArrows, impulseKnots: x.impulseKnots, forces: x.forces, comGround: x.support?.comGround ?? null };
  }), ks);
  const off = out.find((x) => x.knot !== x.k || x.forcesKnot !== x.k);
  check(!off, `${where}: the scene does not show knot ${off?.k} (its support polygon is of knot ${off?.knot}, its forces of knot ${off?.forcesKnot})`);
  return out;
}

// The goals a scene summary (at knot k) draws, against the phases' layout (phaseKnots): drawn
// exactly the global ones (phase null) and those of the phase k lies in.
function goalsAtKnot(sum, layout, k) {
  const phase = layout.phases.findIndex((ph) => k >= ph.start && k < ph.end);
  const want = (g) => g.phase == null || g.phase === phase;
  const drawn = sum.goals.filter((g) => g.drawn);
  return {
    phase,
    total: sum.goals.length,
    drawn: drawn.length,
    expected: sum.goals.filter(want).length,
    global: sum.goals.filter((g) => g.phase == null).length,
    drawnPhases: [...new Set(drawn.map((g) => g.phase))],
    ok: sum.goalsKnot === k && sum.goalsDrawn === drawn.length && drawn.length === sum.goals.filter(want).length && drawn.every(want) && drawn.length < sum.goals.length,
  };
}

// A number parameter of the lesson panel set as a student types it (the field, then blurred: its
// own change on blur falls within the same debounced PATCH).
async function setNumberParam(page, name, value) {
  const input = await page.$(`#params input.param-value[data-param="${name}"]`);
  check(input, `the lesson panel has no field for ${name}`);
  await input.fill(String(value));
  await input.dispatchEvent('change');
  await page.evaluate(() => document.activeElement?.blur());
}

async function lesson11WalkThrough(page, options, base, noProblems) {
  if (!options.includes(LESSON11)) {
    log(`lesson ${LESSON11}: skipped (not listed)`);
    return;
  }
  const t0 = Date.now();
  const lesson = await (await fetch(`${base}/api/lessons/${LESSON11}`)).json();
  const st1 = lesson.steps.find((x) => x.number === 1);
  const figs = Object.fromEntries((st1?.figures ?? []).map((f) => [f.name, f]));
  const fig11 = (name) => figureOf(figs, name, LESSON11);
  const where = `${LESSON11} step 1 (${st1?.title})`;
  const coneCheck = (st1?.checks ?? []).find((c) => c.kind === 'forces_unilateral');
  const slack = coneCheck?.args?.tolerance;
  check(Number.isFinite(slack), `${where}: GET /api/lessons/${LESSON11} has no forces_unilateral check with a tolerance: ${JSON.stringify(st1?.checks)}`);
  const muParam = (st1?.parameters ?? []).find((p) => p.name === 'mu');
  const gaitParam = (st1?.parameters ?? []).find((p) => p.name === 'gait');
  check(muParam && gaitParam?.choices?.includes('walk'), `${where}: no parameters mu and gait (with walk): ${JSON.stringify(st1?.parameters)}`);

  // ---- the trot: run to the end ----------------------------------------------------------------
  await openLessonStep(page, LESSON11, 1);
  await click(page, '#btn-run', `run (${where})`);
  const s = await runToEnd(page, where, 60_000);
  const it = fig11('iterations');
  check(s.sessionState === 'converged' && s.checks.passed && within(it, s.iterations),
    `${where}: the run ended '${s.sessionState}' after ${s.iterations} iteration(s) (the text: ${fig(it)}), checks ${JSON.stringify(s.checks?.results)}`);
  // the largest violation of the true cone, as the checks event's figure `cone` measured it
  const cone = fig11('cone');
  const measured = s.checks.figures?.find((f) => f.name === 'cone')?.measured;
  check(Number.isFinite(measured) && measured <= cone.value + (cone.tolerance ?? 0), `${where}: the cone figure measured ${measured} N, the text: at most ${fig(cone)}`);
  // (the step's `knots` is the horizon's, without the impulse knots: the model's T counts them)
  const T = s.model.T;
  const layout = phaseKnots(await page.evaluate(() => window.__mcop.modelPhases()));
  check(layout.knots === T && layout.impulses.length > 0, `${where}: the model's phases and impulse knots make ${layout.knots} knots (impulses at ${layout.impulses.join(', ')}), the model has T = ${T}`);

  // ---- knot by knot: cones and arrows on the standing feet ---------------------------------------
  // An impulse knot has the time of the knot after it, which the scene shows there (its contacts'
  // forces, with the impulses' arrows): the impulse knots are seen through the knot after them.
  const feet = [...new Set(layout.phases.flatMap((p) => p.contacts))].sort();
  const swings = []; // per swing (a run of phases on fewer feet): its knots, standing feet, diagonal
  let worst = -Infinity;
  let worstAt = null;
  const knots = await forcesAtKnots(page, layout.phases.flatMap((ph) => Array.from({ length: ph.end - ph.start }, (_, i) => ph.start + i)), where);
  const scenes = new Map(knots.map((x) => [x.k, x]));
  for (const ph of layout.phases) {
    for (let k = ph.start; k < ph.end; k++) {
      const sum = scenes.get(k);
      const at = `${where}, knot ${k}`;
      if (k === 0) check(same(sum.impulseKnots, layout.impulses), `${where}: the scene's impulse knots ${JSON.stringify(sum.impulseKnots)}, the model's touch-downs ${JSON.stringify(layout.impulses)}`);
      const drawn = (key) => sum.forces.filter((f) => f[key]).map((f) => f.frame).sort();
      check(sum.forcesKnot === k && sum.frictionCones === ph.contacts.length && sum.forceArrows === ph.contacts.length &&
        same(drawn('arrow'), ph.contacts) && same(drawn('cone'), ph.contacts),
      `${at}: ${sum.frictionCones} cone(s) and ${sum.forceArrows} force arrow(s) on ${JSON.stringify(sum.forces.map((f) => [f.frame, f.arrow, f.cone]))}, the phase stands on ${ph.contacts.join(', ')}`);
      for (const f of sum.forces) {
        check(f.mu === ph.friction[f.frame] && f.mu === muParam.default, `${at}: the cone at ${f.frame} has μ = ${f.mu}, the phase ${ph.friction[f.frame]}, the text's mu ${muParam.default}`);
        const violation = Math.max(-f.force[2], -f.coneMargin);
        check(violation <= slack, `${at}: the force ${JSON.stringify(f.force)} N at ${f.frame} is outside its cone (μ = ${f.mu}) by ${violation} N (tolerance ${slack} N)`);
        if (violation > worst) [worst, worstAt] = [violation, `${f.frame} at knot ${k}`];
      }
      if (layout.impulses.includes(k - 1)) {
        check(sum.impulseArrows === ph.contacts.length && sum.impulseKnots.includes(k - 1),
          `${at}: after the touch-down at knot ${k - 1}, ${sum.impulseArrows} impulse arrow(s) (impulse knots ${sum.impulseKnots.join(', ')}), expected ${ph.contacts.length}`);
      }
      if (ph.contacts.length < feet.length) {
        const last = swings[swings.length - 1];
        if (last?.end === k) {
          last.end = k + 1;
          continue;
        }
        // the quadrants of the standing feet about the CoM's ground point (x forward, y left)
        const [cx, cy] = sum.comGround;
        const quadrant = sum.forces.map((f) => [Math.sign(f.position[0] - cx), Math.sign(f.position[1] - cy)]);
        swings.push({ start: k, end: k + 1, contacts: ph.contacts, quadrant });
      }
    }
  }
  // diagonal: the two feet in opposite quadrants (front-left and hind-right: x·y > 0, or
  // front-right and hind-left: x·y < 0); each swing the other diagonal from the last
  check(swings.length >= 2, `${where}: ${swings.length} swing(s) in the phases ${JSON.stringify(layout.phases.map((p) => [p.start, p.contacts.length]))}`);
  swings.forEach((w, i) => {
    const [a, b] = w.quadrant;
    check(w.contacts.length === 2 && a[0] === -b[0] && a[1] === -b[1] && a[0] !== 0 && a[1] !== 0,
      `${where}: the swing of knots ${w.start}–${w.end - 1} stands on ${w.contacts.join(' + ')} at quadrants ${JSON.stringify(w.quadrant)} (about the CoM): not a diagonal pair`);
    w.diagonal = a[0] * a[1] > 0 ? 'LF+RH' : 'RF+LH';
    check(i === 0 || (w.diagonal !== swings[i - 1].diagonal && !w.contacts.some((c) => swings[i - 1].contacts.includes(c))),
      `${where}: the swing of knots ${w.start}–${w.end - 1} stands on ${w.contacts.join(' + ')} (${w.diagonal}), as the swing before it (${swings[i - 1]?.contacts.join(' + ')})`);
  });
  check(worst <= measured + 1e-4, `${where}: the drawn forces leave their cones by up to ${worst} N (${worstAt}), more than the check measured (${measured} N)`);
  // the screenshot: the middle of the second swing (the other diagonal than the first)
  const w2 = swings[1];
  const mid = Math.floor((w2.start + w2.end) / 2);
  const sMid = await sceneAtKnot(page, mid, where);
  // the goals there: the gait writes one per swing knot and foot (each swing knot is a phase of
  // its own), drawn only at their phase's knots — the global ones and those of knot mid's phase
  const goals = goalsAtKnot(sMid, layout, mid);
  check(goals.ok, `${where}, knot ${mid}: ${goals.drawn} of ${goals.total} goal(s) drawn (phases ${JSON.stringify(goals.drawnPhases)}; goalsDrawn ${sMid.goalsDrawn}), expected the ${goals.expected} of phase ${goals.phase} and the global ones`);
  await page.waitForFunction(() => window.__mcop.sceneSummary().meshesPending === 0, null, { timeout: 10_000 }).catch(() => {});
  await page.$eval('#message', (m) => { if (!m.hidden) m.click(); }); // dismiss the convergence message, over the view
  await shot(page, '17-lesson11-trot.png');
  log(`${where}: converged after ${s.iterations} iteration(s); ${knots.length} knot(s) shown (impulses at ${layout.impulses.join(', ')}): cones and force arrows on ` +
    `the standing feet, swings ${swings.map((w) => `${w.start}–${w.end - 1} on ${w.diagonal}`).join(', ')}; every force inside its cone ` +
    `(largest violation ${worst.toExponential(2)} N at ${worstAt}, the check ${Number(measured).toExponential(2)} N); knot ${mid}: ${sMid.frictionCones} cones, ${sMid.forceArrows} arrows on ${sMid.forces.filter((f) => f.arrow).map((f) => f.frame).join(' + ')}; ` +
    `goals drawn ${sMid.goalsDrawn} of ${goals.total} (phase ${goals.phase}'s ${goals.expected - goals.global} and ${goals.global} global)`);
  noProblems(where);

  // ---- mu = 0.2: the cones narrow ----------------------------------------------------------------
  // The `initial` event of the re-solve repeats the phases with the new friction coefficients:
  // its iterate's cones are drawn at μ = 0.2 at once, and so are those of the re-solve's first
  // accepted iteration, at every knot on the standing feet only. (Its convergence, 115 iterations,
  // is not waited for: the walk's change below stops it.)
  const muWhere = `${where}, mu = 0.2`;
  const lowMu = 0.2;
  let epoch = (await state(page)).epoch;
  await setNumberParam(page, 'mu', lowMu);
  await waitState(page, `(() => { const st = window.__mcop.state; return st.epoch > ${epoch} && st.initial?.reason === 'params' && st.initial.params?.mu === ${lowMu}; })()`, `the re-solve of ${muWhere}`);
  const lowPhases = phaseKnots(await page.evaluate(() => window.__mcop.modelPhases()));
  const frictions = lowPhases.phases.flatMap((ph) => ph.contacts.map((c) => ph.friction[c]));
  check(frictions.length > 0 && frictions.every((m) => m === lowMu), `${muWhere}: the phases after the initial event have μ ${JSON.stringify([...new Set(frictions)])}, expected ${lowMu} at every contact`);
  const stance = layout.phases.find((ph) => ph.contacts.length === feet.length);
  const [atInitial] = await forcesAtKnots(page, [stance.start], `${muWhere} (as the re-solve starts)`);
  check(atInitial.frictionCones === feet.length && atInitial.forces.every((f) => f.cone && f.mu === lowMu),
    `${muWhere}: as the re-solve starts, the cones at knot ${stance.start}: ${JSON.stringify(atInitial.forces.map((f) => [f.frame, f.cone, f.mu]))}, expected ${feet.length} at μ = ${lowMu}`);
  await waitState(page, `(() => { const st = window.__mcop.state; return st.epoch === ${epoch + 1} && st.lastIteration != null; })()`, `the first iteration of ${muWhere}`, 30_000);
  const lowKnots = await forcesAtKnots(page, layout.phases.flatMap((ph) => Array.from({ length: ph.end - ph.start }, (_, i) => ph.start + i)), muWhere);
  const lowIteration = (await state(page)).lastIteration?.iteration;
  for (const sum of lowKnots) {
    const ph = lowPhases.phases.find((x) => sum.k >= x.start && sum.k < x.end);
    const coned = sum.forces.filter((f) => f.cone).map((f) => f.frame).sort();
    check(sum.frictionCones === ph.contacts.length && same(coned, ph.contacts) && sum.forces.every((f) => !f.cone || f.mu === lowMu),
      `${muWhere}, knot ${sum.k} (iteration ${lowIteration}): ${sum.frictionCones} cone(s) ${JSON.stringify(sum.forces.map((f) => [f.frame, f.cone, f.mu]))}, expected ${ph.contacts.length} on ${ph.contacts.join(', ')} at μ = ${lowMu}`);
  }
  log(`${muWhere}: the initial event's phases have μ = ${lowMu} at every contact; the cones drawn at μ = ${lowMu} as the re-solve starts and after its iteration ${lowIteration}, ` +
    `${lowKnots.length} knot(s), on the standing feet only`);
  noProblems(muWhere);

  // ---- gait = walk: one foot in the air at a time ----------------------------------------------
  // mu back to its default and gait = walk in one change (the panel sends them in one PATCH, which
  // stops the μ = 0.2 re-solve). The
  // `initial` event's phases are the walk's: one-foot swings where the trot swung two (the timing,
  // steps, swing and support knots, is not a parameter: the same knots).
  const walkWhere = `${where}, gait = walk`;
  epoch = (await state(page)).epoch;
  await page.click('#params .param:has([data-param="mu"]) .param-reset');
  await page.selectOption('#param-gait', String(gaitParam.choices.indexOf('walk')));
  const walkIndex = gaitParam.choices.indexOf('walk');
  await waitState(page, `(() => { const st = window.__mcop.state; return st.epoch > ${epoch} && st.initial?.reason === 'params' && st.initial.params?.gait === ${walkIndex} && st.initial.params?.mu === ${muParam.default}; })()`, `the re-solve of ${walkWhere}`);
  const walkLayout = phaseKnots(await page.evaluate(() => window.__mcop.modelPhases()));
  const walkSwings = walkLayout.phases.filter((ph) => ph.contacts.length < feet.length);
  check(walkLayout.knots === T && walkSwings.length > 0 && walkSwings.every((ph) => ph.contacts.length === feet.length - 1) &&
    walkLayout.phases.every((ph) => ph.contacts.every((c) => ph.friction[c] === muParam.default)),
  `${walkWhere}: the initial event's phases are not a walk's (every swing on ${feet.length - 1} feet, μ = ${muParam.default}, ${T} knots): ${JSON.stringify(walkLayout.phases.map((p) => [p.start, p.contacts.length, Object.values(p.friction)]))}`);
  // The re-solve's starting iterate is drawn at once: its contacts are the walk's (the trot's
  // solve already showed the forces inside their cones; a second solve does not fit the budget).
  const lifted = [];
  for (const sum of await forcesAtKnots(page, swings.map((w) => Math.floor((w.start + w.end) / 2)), walkWhere)) {
    const k = sum.k;
    const standing = sum.forces.filter((f) => f.arrow && f.cone).map((f) => f.frame);
    const ph = walkLayout.phases.find((x) => k >= x.start && k < x.end);
    check(sum.frictionCones === feet.length - 1 && sum.forceArrows === feet.length - 1 && standing.length === feet.length - 1 && same([...standing].sort(), ph?.contacts),
      `${walkWhere}, knot ${k}: ${sum.frictionCones} cone(s) and ${sum.forceArrows} force arrow(s) on ${JSON.stringify(sum.forces.map((f) => [f.frame, f.arrow, f.cone]))}, expected ${feet.length - 1} (one foot lifted: the phase stands on ${ph?.contacts.join(', ')})`);
    for (const f of sum.forces)
      check(f.mu === muParam.default, `${walkWhere}, knot ${k}: the cone at ${f.frame} is drawn with μ = ${f.mu}, not ${muParam.default}`);
    lifted.push(...feet.filter((x) => !standing.includes(x)));
  }
  check(same([...lifted].sort(), feet), `${walkWhere}: the feet lifted in the swings are ${lifted.join(', ')}: not each of ${feet.join(', ')} once`);
  log(`${walkWhere}: the initial event's phases swing one foot at a time (${walkSwings.length} swing knot(s)); three cones and arrows at each swing's middle knot of the re-solve's first iterate, lifted ${lifted.join(', ')}`);
  noProblems(walkWhere);
  log(`lesson ${LESSON11}: walked in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

// Lesson 12 (a humanoid walks), step 2 (angular momentum): run to convergence with the L_z cost
// (checks green, within the converged check's iterations); the momentum chart (Trajectory tab,
// window.__mcop.momentumPlot()) draws L_x, L_y, L_z at every knot of the solution, its largest
// |L_z| the `lz` figure (the figure's measure: the largest |L_z| over the states); at every
// single-support knot the one force arrow (sceneSummary().forces) stands on the stance sole at its
// centre of pressure: within the sole's half lengths (the sole_wrench_inside check's) of the sole
// frame (the trajectory's output frames, GET …/trajectory.json) in the sole's plane, at its height,
// and off the frame's origin somewhere. Then (with --walks only: a second humanoid solve does not
// fit the full test's budget) momentum_weight = 0: the chart's largest |L_z| is the `free_lz`
// figure (the momentum_peak_below check fails there, as the text says it must).
const LESSON12 = '12-humanoid-walk';
// The humanoid's soles (assets/robots/humanoid.urdf): the frame left_sole rides on the link
// left_foot, whose visual box has the sole's axes (right_* the same).
const SOLE_LINK = { left_sole: 'left_foot', right_sole: 'right_foot' };

// v rotated by the inverse of the unit quaternion [x, y, z, w] (world → the quaternion's frame).
function rotateInverse([qx, qy, qz, qw], [vx, vy, vz]) {
  const n = Math.hypot(qx, qy, qz, qw) || 1;
  const [x, y, z, w] = [-qx / n, -qy / n, -qz / n, qw / n];
  // t = 2 q × v, v' = v + w t + q × t
  const tx = 2 * (y * vz - z * vy);
  const ty = 2 * (z * vx - x * vz);
  const tz = 2 * (x * vy - y * vx);
  return [vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx)];
}

// The momentum chart once it is drawn for a trajectory of `knots` knots.
async function momentumPlotDrawn(page, knots, where) {
  await page.click('#plots [data-tab=plots-trajectory]');
  await page.locator('#plot-momentum').scrollIntoViewIfNeeded().catch(() => {});
  try {
    await page.waitForFunction((n) => { const m = window.__mcop.momentumPlot(); return m.drawn && m.knots === n; }, knots, { timeout: 5000, polling: 100 });
  } catch {
    throw new Failure(`${where}: the momentum chart is not drawn for ${knots} knots: ${JSON.stringify(await page.evaluate(() => window.__mcop.momentumPlot()))}`);
  }
  return page.evaluate(() => window.__mcop.momentumPlot());
}

async function lesson12WalkThrough(page, options, base, noProblems) {
  if (!options.includes(LESSON12)) {
    log(`lesson ${LESSON12}: skipped (not listed)`);
    return;
  }
  const t0 = Date.now();
  const lesson = await (await fetch(`${base}/api/lessons/${LESSON12}`)).json();
  const st2 = lesson.steps.find((x) => x.number === 2);
  const figs = Object.fromEntries((st2?.figures ?? []).map((f) => [f.name, f]));
  const fig12 = (name) => figureOf(figs, name, LESSON12);
  const where = `${LESSON12} step 2 (${st2?.title})`;
  check(/\*\*centroidal momentum\*\* plot/.test(st2?.text ?? '') && /L_z/.test(st2.text), `${where}: the text does not send the student to the momentum plot: ${JSON.stringify(st2?.text?.slice(-300))}`);
  const converged = (st2.checks ?? []).find((c) => c.kind === 'converged');
  const soleCheck = (st2.checks ?? []).find((c) => c.kind === 'sole_wrench_inside');
  const [lx, ly] = soleCheck?.args?.half_lengths ?? [];
  check(Number.isFinite(converged?.args?.within) && lx > 0 && ly > 0, `${where}: no converged check with 'within' or sole_wrench_inside check with half_lengths: ${JSON.stringify(st2.checks)}`);
  const lz = fig12('lz');
  const freeLz = fig12('free_lz');
  check(same(freeLz.params, { momentum_weight: 0 }), `${where}: free_lz is not measured at momentum_weight = 0: ${JSON.stringify(freeLz.params)}`);

  // ---- the walk with the L_z cost: run to the end ------------------------------------------------
  await openLessonStep(page, LESSON12, 2);
  await page.click('#plots [data-tab=plots-solver]');
  const tRun = Date.now();
  await click(page, '#btn-run', `run (${where})`);
  const s = await runToEnd(page, where, 40_000);
  const runSeconds = (Date.now() - tRun) / 1000;
  const lzMeasured = s.checks?.figures?.find((f) => f.name === 'lz');
  check(s.sessionState === 'converged' && s.checks.passed && s.iterations <= converged.args.within && lzMeasured?.applies && lzMeasured.passed && within(lz, lzMeasured.measured),
    `${where}: the run ended '${s.sessionState}' after ${s.iterations} iteration(s) (within ${converged.args.within}), figure lz ${JSON.stringify(lzMeasured)} (the text: ${fig(lz)}), checks ${JSON.stringify(s.checks?.results)}`);
  const knots = s.model.T + 1;

  // ---- the momentum chart: L_G at every knot, its peak |L_z| the figure ---------------------------
  const mp = await momentumPlotDrawn(page, knots, where);
  check(mp.points === knots && !mp.linear && same(mp.series, ['L_x', 'L_y', 'L_z']) && /N·m·s/.test(mp.labels[1] ?? '') && /t \[s\]/.test(mp.labels[0] ?? '') && mp.ticks.every((n) => n >= 3),
    `${where}: the momentum chart draws ${mp.points} point(s) of ${knots} knots, series ${JSON.stringify(mp.series)}, axes ${JSON.stringify(mp.labels)} (ticks ${JSON.stringify(mp.ticks)})`);
  check(within(lz, mp.lzMax) && Math.abs(mp.lzMax - lzMeasured.measured) <= 1e-6 + 1e-5 * lzMeasured.measured && mp.lzMax === mp.lzMaxKnots,
    `${where}: the momentum chart's largest |L_z| is ${mp.lzMax} N·m·s (over all knots ${mp.lzMaxKnots}), the figure measured ${lzMeasured.measured} (the text: ${fig(lz)})`);

  // the toggle: m·ċ (N·s) instead of L_G, and back
  await page.check('#momentum-linear');
  const ml = await page.evaluate(() => window.__mcop.momentumPlot());
  await page.uncheck('#momentum-linear');
  const mb = await page.evaluate(() => window.__mcop.momentumPlot());
  check(ml.drawn && ml.linear && ml.points === knots && same(ml.series, ['m·ċ_x', 'm·ċ_y', 'm·ċ_z']) && /N·s/.test(ml.labels[1] ?? '') && ml.lzMax === null && !mb.linear && mb.lzMax === mp.lzMax,
    `${where}: the momentum chart's m·ċ toggle: ${JSON.stringify(ml)}, then back: ${JSON.stringify(mb)}`);

  // ---- single support: the force arrow at the sole's centre of pressure ---------------------------
  const layout = phaseKnots(await page.evaluate(() => window.__mcop.modelPhases()));
  check(layout.knots === s.model.T, `${where}: the phases make ${layout.knots} knots, the model has T = ${s.model.T}`);
  const singles = layout.phases.filter((ph) => ph.contacts.length === 1).flatMap((ph) => Array.from({ length: ph.end - ph.start }, (_, i) => ph.start + i));
  check(singles.length > 0, `${where}: no single-support knot in the phases ${JSON.stringify(layout.phases.map((p) => [p.start, p.contacts]))}`);
  const tr = await (await fetch(`${base}/api/sessions/${s.sessionId}/trajectory.json`)).json();
  const visuals = await page.evaluate(() => window.__mcop.modelVisuals());
  check(tr.placements?.length === knots && tr.frames?.left_sole && tr.frames?.right_sole, `${where}: GET …/trajectory.json has ${tr.placements?.length} knots (the chart ${knots}), frames ${JSON.stringify(Object.keys(tr.frames ?? {}))}`);
  const offsets = [];
  for (const sum of await forcesAtKnots(page, singles, where)) {
    const k = sum.k;
    const ph = layout.phases.find((x) => k >= x.start && k < x.end);
    const arrows = sum.forces.filter((f) => f.arrow);
    const f = arrows[0];
    check(arrows.length === 1 && sum.forceArrows === 1 && f.frame === ph.contacts[0], `${where}, knot ${k}: force arrows ${JSON.stringify(arrows.map((a) => a.frame))} (${sum.forceArrows} drawn), the phase stands on ${ph.contacts[0]}`);
    const entry = (tr.contacts[k] ?? []).find((c) => c.frame === f.frame);
    check(entry?.force && entry.position.every((x, i) => Math.abs(x - f.position[i]) <= 1e-6), `${where}, knot ${k}: the arrow at ${JSON.stringify(f.position)}, the trajectory's ${f.frame} contact at ${JSON.stringify(entry?.position)}`);
    const vi = visuals.findIndex((v) => v.link === SOLE_LINK[f.frame]);
    check(vi >= 0, `${where}: no visual element on ${SOLE_LINK[f.frame]} (the link of ${f.frame}): ${JSON.stringify(visuals.map((v) => v.link))}`);
    const origin = tr.frames[f.frame][k];
    const quat = tr.placements[k][vi].slice(3, 7);
    const local = rotateInverse(quat, f.position.map((x, i) => x - origin[i]));
    check(Math.abs(local[0]) <= lx + 1e-6 && Math.abs(local[1]) <= ly + 1e-6 && Math.abs(local[2]) <= 1e-4,
      `${where}, knot ${k}: the force arrow of ${f.frame} at ${JSON.stringify(f.position)} is (${local.map((x) => x.toFixed(4)).join(', ')}) m from the sole's frame at ${JSON.stringify(origin)} in its axes: off the ±${lx} × ±${ly} m sole or its plane`);
    // the sole's tilt: the angle of its z axis from the world's (R₂₂ = 1 − 2 (qx² + qy²))
    const [qx, qy] = quat;
    const tilt = (Math.acos(Math.min(1, Math.max(-1, 1 - 2 * (qx * qx + qy * qy)))) * 180) / Math.PI;
    offsets.push({ k, frame: f.frame, x: local[0], y: local[1], dz: f.position[2] - origin[2], tilt });
  }
  // at the sole frame's height: checked after the rest of the walk (a tilted stance sole puts its
  // centre of pressure above or below its frame), so that one finding does not hide the others
  const offHeight = offsets.filter((o) => Math.abs(o.dz) > 1e-3);
  const moved = offsets.filter((o) => Math.hypot(o.x, o.y) > 1e-3).length;
  check(moved > 0, `${where}: every single-support force arrow is at its sole frame's origin (±1 mm): not at the centre of pressure`);
  const xs = offsets.map((o) => o.x);
  // the screenshot: the middle of the first single support, the momentum chart in view
  const mid = singles[Math.floor(singles.findIndex((k, i) => singles[i + 1] !== k + 1) / 2)];
  await sceneAtKnot(page, mid, where);
  await page.waitForFunction(() => window.__mcop.sceneSummary().meshesPending === 0, null, { timeout: 10_000 }).catch(() => {});
  await page.$eval('#message', (m) => { if (!m.hidden) m.click(); });
  await page.locator('#plot-momentum').scrollIntoViewIfNeeded().catch(() => {});
  await shot(page, '18-lesson12-momentum.png');
  log(`${where}: converged after ${s.iterations} iteration(s) in ${runSeconds.toFixed(1)} s, checks green; momentum chart ${mp.points} point(s) (${mp.series.join(', ')}), ` +
    `largest |L_z| ${mp.lzMax.toFixed(4)} N·m·s (figure lz measured ${Number(lzMeasured.measured).toFixed(4)}, the text ${lz.value} ± ${lz.tolerance}); ` +
    `${offsets.length} single-support knot(s): one arrow each, at the centre of pressure on the sole (x ${Math.min(...xs).toFixed(3)} … ${Math.max(...xs).toFixed(3)} m, |y| ≤ ${Math.max(...offsets.map((o) => Math.abs(o.y))).toFixed(3)} m from the sole frame; ${moved} off its origin)`);
  noProblems(where);

  // ---- momentum_weight = 0: L_z free ---------------------------------------------------------------
  // A second humanoid solve (100 iterations): only with --walks, the full test has no time for it.
  if (!args.walks) {
    log(`${where}, momentum_weight = 0: skipped (a second humanoid solve: run with --walks 12)`);
  } else {
    const freeWhere = `${where}, momentum_weight = 0`;
    const epoch = (await state(page)).epoch;
    await setNumberParam(page, 'momentum_weight', 0);
    await waitState(page, `(() => { const st = window.__mcop.state; return st.epoch > ${epoch} && st.initial?.reason === 'params' && st.initial.params?.momentum_weight === 0; })()`, `the re-solve of ${freeWhere}`);
    const tFree = Date.now();
    const sf = await runToEnd(page, freeWhere, 40_000);
    const freeSeconds = (Date.now() - tFree) / 1000;
    const freeMeasured = sf.checks?.figures?.find((f) => f.name === 'free_lz');
    // the peak check is the cost's: without it L_z leaves the bound, the others hold
    const failed = sf.checks.results.filter((r) => !r.passed).map((r) => r.kind);
    check(sf.sessionState === 'converged' && same(failed, ['momentum_peak_below']) && freeMeasured?.applies && freeMeasured.passed && within(freeLz, freeMeasured.measured),
      `${freeWhere}: the run ended '${sf.sessionState}' after ${sf.iterations} iteration(s), failed checks ${JSON.stringify(failed)} (expected momentum_peak_below only), figure free_lz ${JSON.stringify(freeMeasured)} (the text: ${fig(freeLz)})`);
    const mf = await momentumPlotDrawn(page, knots, freeWhere);
    check(mf.points === knots && within(freeLz, mf.lzMax) && Math.abs(mf.lzMax - freeMeasured.measured) <= 1e-6 + 1e-5 * freeMeasured.measured,
      `${freeWhere}: the momentum chart draws ${mf.points} point(s) of ${knots}, its largest |L_z| ${mf.lzMax} N·m·s, the figure measured ${freeMeasured.measured} (the text: ${fig(freeLz)})`);
    await page.$eval('#message', (m) => { if (!m.hidden) m.click(); });
    await page.locator('#plot-momentum').scrollIntoViewIfNeeded().catch(() => {});
    await shot(page, '18b-lesson12-momentum-free.png');
    log(`${freeWhere}: converged after ${sf.iterations} iteration(s) in ${freeSeconds.toFixed(1)} s (the L_z check fails, as the text says); the chart's largest |L_z| ${mf.lzMax.toFixed(4)} N·m·s ` +
      `(figure free_lz measured ${Number(freeMeasured.measured).toFixed(4)}, the text ${freeLz.value} ± ${freeLz.tolerance}): ${(mf.lzMax / mp.lzMax).toFixed(1)} × the cost's`);
    noProblems(freeWhere);
  }
  await page.click('#plots [data-tab=plots-solver]');
  log(`lesson ${LESSON12}: walked in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  const worstDz = offHeight.reduce((a, o) => (Math.abs(o.dz) > Math.abs(a.dz) ? o : a), offHeight[0] ?? {});
  check(!offHeight.length, `${where}: at ${offHeight.length} of ${offsets.length} single-support knot(s) the force arrow (the centre of pressure, in the sole's plane) is not at its sole frame's height: ` +
    `up to ${(worstDz.dz * 1000).toFixed(1)} mm at knot ${worstDz.k} (${worstDz.frame}, the sole tilted ${worstDz.tilt?.toFixed(1)}° from the floor; tilts at the off knots ${[...new Set(offHeight.map((o) => `${o.frame} ${o.tilt.toFixed(1)}°`))].join(', ')}): ` +
    'the stance sole does not lie flat on the floor');
}

// ---- the walk-through -----------------------------------------------------------------------
async function main() {
  const base = await startServer();
  server = servers[0];
  log(`server at ${base}`);

  userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcop-chromium-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: args.chromium,
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: [
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
    ],
    timeout: 30_000,
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const problems = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console error: ${msg.text()} ${JSON.stringify(msg.location())}`);
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.stack || err.message}`));
  page.on('requestfailed', (req) => {
    // An EventSource closed on purpose (session switch) reports net::ERR_ABORTED: not a problem.
    const failure = req.failure()?.errorText ?? '';
    if (!/ERR_ABORTED/.test(failure)) problems.push(`request failed: ${req.method()} ${req.url()} ${failure}`);
  });
  const noProblems = (when) => check(!problems.length, `${when}:\n  ${problems.join('\n  ')}`);

  // 1. Load: navigation → first model drawn (the page opens the first lesson by itself).
  await page.goto(`${base}/`, { waitUntil: 'load', timeout: 20_000 });
  await waitState(page, () => window.__mcop?.perf?.firstModelDrawn != null, 'the first model to be drawn', 20_000);
  const perf = await page.evaluate(() => ({ ...window.__mcop.perf }));
  const loadMs = perf.firstModelDrawn;
  log(`page load: ${loadMs.toFixed(0)} ms from navigation to the first model drawn` +
    ` (lessons listed at ${perf.lessonsLoaded?.toFixed(0)} ms, model event at ${perf.modelReceived?.toFixed(0)} ms)`);
  noProblems('after loading the page');
  // The same page again (browser caches warm): what a learner sees on a reload.
  await page.reload({ waitUntil: 'load', timeout: 20_000 });
  await waitState(page, () => window.__mcop?.perf?.firstModelDrawn != null, 'the first model to be drawn after a reload', 20_000);
  const reloadMs = await page.evaluate(() => window.__mcop.perf.firstModelDrawn);
  log(`page reload: ${reloadMs.toFixed(0)} ms from navigation to the first model drawn`);
  noProblems('after reloading the page');

  // --walks ID,…: only the lesson walk-throughs of these lessons (an id or its start: 11,12), for
  // iterating on one of them; the rest of the test is skipped.
  if (args.walks) {
    const wanted = args.walks.split(',').map((w) => w.trim()).filter(Boolean);
    const listed = await page.$$eval('#lesson-select option', (os) => os.map((o) => o.value));
    const picked = listed.filter((id) => wanted.some((w) => id.startsWith(w)));
    check(picked.length > 0, `--walks ${args.walks}: no such lesson (listed: ${listed.join(', ')})`);
    log(`--walks: only the walk-throughs of ${picked.join(', ')}`);
    await lesson03WalkThrough(page, picked, base, noProblems);
    await lesson06WalkThrough(page, picked, base, noProblems);
    await compareWalkThrough(page, picked, base, noProblems);
    await lesson08WalkThrough(page, picked, base, noProblems);
    await lesson10WalkThrough(page, picked, base, noProblems);
    await lesson11WalkThrough(page, picked, base, noProblems);
    await lesson12WalkThrough(page, picked, base, noProblems);
    noProblems('during the walks');
    return { loadMs, reloadMs, fps: NaN, humanoidFps: null, iterations: 0, walks: picked };
  }

  // 2. Pick the first lesson (a fresh session).
  const options = await page.$$eval('#lesson-select option', (os) => os.map((o) => o.value));
  check(options.length > 0, 'the lesson picker lists no lesson');
  const lessonId = args.lesson ?? options[0];
  check(options.includes(lessonId), `lesson '${lessonId}' is not listed (listed: ${options.join(', ')})`);
  const before = await state(page);
  await page.selectOption('#lesson-select', lessonId);
  await waitState(
    page,
    `(() => { const s = window.__mcop.state; return s.sessionId && s.sessionId !== ${JSON.stringify(before.sessionId)}
       && s.lesson === ${JSON.stringify(lessonId)} && s.model && s.initial && s.connection === 'connected'
       && s.sessionState !== 'running'; })()`,
    `a new session of ${lessonId}`,
  );
  await page.waitForSelector('#btn-backward:not([disabled])', { timeout: 10_000 });
  let s = await state(page);
  log(`lesson ${lessonId}: session ${s.sessionId}, robot ${s.model.robot}, ${s.model.visuals} visual(s), T = ${s.model.T}, state ${s.sessionState}`);
  const mathCount = await page.locator('#lesson-text .katex').count();
  log(`lesson text: ${mathCount} KaTeX formula(s)`);
  await shot(page, '01-lesson.png');

  // 3. Backward half: the inspector fills before any line-search trial.
  await click(page, '#btn-backward', 'step backward');
  await waitState(page, () => Number(document.querySelector('#backward-inspector')?.dataset.knots) > 0, 'the backward-pass inspector to fill');
  s = await state(page);
  const fwTrials = await page.getAttribute('#forward-inspector', 'data-trials');
  check(s.trials === 0 && (s.eventCounts.trial ?? 0) === 0, `a line-search trial arrived before/with the backward pass: ${JSON.stringify(s.eventCounts)}`);
  check(fwTrials === '0', `the forward inspector shows ${fwTrials} trial(s) after the backward half alone`);
  check(s.pending === 'forward', `after backward, pending is '${s.pending}', expected 'forward'`);
  const bwKnots = Number(await page.getAttribute('#backward-inspector', 'data-knots'));
  log(`backward half: inspector shows ${bwKnots} knots, no trial yet`);
  // Click a knot: its Q-function blocks and gains are fetched and shown.
  const box = await page.locator('#bw-heatmap').boundingBox();
  await page.mouse.click(box.x + 62 + (box.width - 66) * 0.25, box.y + box.height / 2);
  await page.waitForSelector('#bw-matrices .matrix-box', { timeout: 10_000 }).catch(() => {});
  const blocks = await page.$$eval('#bw-matrices .matrix-box', (bs) => bs.map((b) => b.dataset.name));
  for (const name of ['Qx', 'Qu', 'Qxx', 'Qux', 'Quu', 'k', 'K', 'Vx', 'Vxx']) {
    check(blocks.includes(name), `the knot's matrices lack ${name} (shown: ${blocks.join(', ') || 'none'})`);
  }
  log(`knot inspector: ${blocks.join(', ')}`);
  {
    const { boxes, names } = await checkMatrixLabels(page, lessonId);
    const qxx = boxes.find((b) => b.name === 'Qxx');
    log(`matrix labels: Qxx ${qxx?.kind} ${qxx?.rows}×${qxx?.cols} rows ${JSON.stringify(qxx?.rowNames)} × columns ${JSON.stringify(qxx?.colNames)}` +
      `${names.control ? `, controls ${JSON.stringify(names.control)}` : ''}; no sideways overflow`);
  }
  await shot(page, '02-backward.png');
  // The heatmap: per-row log ranges with a colour bar, or one absolute scale for all rows.
  check((await page.getAttribute('#backward-inspector', 'data-scale')) === 'row', 'the heatmap does not start on per-row scales');
  await page.check('#bw-absolute');
  const bar = await page.getAttribute('#backward-inspector', 'data-colorbar');
  check((await page.getAttribute('#backward-inspector', 'data-scale')) === 'absolute' && /…/.test(bar ?? ''), `the absolute scale did not apply (colour bar ${bar})`);
  await page.locator('#backward-inspector').screenshot({ path: path.join(args.artifacts, '02b-heatmap-absolute.png') });
  await page.uncheck('#bw-absolute');
  log(`heatmap: per-row and absolute log scales (absolute colour bar ${bar}), ${await page.getAttribute('#backward-inspector', 'data-roundoff')} cell(s) below round-off`);
  noProblems('after the backward half');

  // The iteration table: the initial row and the pending backward pass ("0 bw"), no iteration yet.
  let table = await iterationTable(page);
  check(table.initial === 1 && table.iterations === 0 && table.backward === 1 && table.firstIter === 'init',
    `the iteration table after the backward half: ${JSON.stringify(table)}`);

  // 4. Forward half: iteration 0 (the API's numbering, as the chips and the table) in the plots.
  await click(page, '#btn-forward', 'step forward');
  await waitState(
    page,
    () => window.__mcop.state.iterations >= 1 && window.__mcop.plots().x.includes(0) &&
      Number(document.querySelector('#plots')?.dataset.iterations) >= 1,
    'iteration 0 in the plots',
  );
  s = await state(page);
  const trialRows = await page.locator('#fw-table tr.accepted, #fw-table tr.rejected').count();
  check(trialRows >= 1, 'the forward inspector lists no trial after the forward half');
  await page.waitForFunction(() => [...document.querySelectorAll('#timeline .chip')].some((c) => c.textContent === '0'),
    null, { timeout: 5000 }).catch(() => {});  // the timeline renders on the next frame
  const chips = await page.$$eval('#timeline .chip', (cs) => cs.map((c) => c.textContent));
  check(chips.includes('0') && chips.includes('init') && !chips.includes('1'), `the timeline chips are not 0-based: ${chips.join(' ')}`);
  table = await iterationTable(page);
  check(table.initial === 1 && table.iterations === 1 && table.keys[0] === '0', `the iteration table after the forward half: ${JSON.stringify(table)}`);
  log(`forward half: iteration 0 plotted, ${trialRows} trial(s) listed, chips ${chips.join(' ')}, state ${s.sessionState}`);
  await shot(page, '03-forward.png');
  noProblems('after the forward half');

  // 5. Reset, then run to convergence: every check green.
  await click(page, '#btn-reset', 'reset');
  await waitState(
    page,
    () => { const st = window.__mcop.state; return st.initial?.reason === 'reset' && st.iterations === 0 && st.sessionState !== 'running'; },
    'the reset (initial event, reason reset)',
  );
  await click(page, '#btn-run', 'run');
  try {
    await page.waitForFunction(() => {
      const st = window.__mcop.state;
      return ['converged', 'stopped', 'failed', 'diverged'].includes(st.sessionState) && st.checks && st.iterations > 0;
    }, null, { timeout: 60_000, polling: 100 });
  } catch {
    throw new Failure(`the run did not end with checks within 60 s; state: ${JSON.stringify(await state(page))}`);
  }
  s = await state(page);
  check(s.sessionState === 'converged', `the run ended '${s.sessionState}' (${s.statusMessage}), not converged`);
  await page.waitForFunction(() => document.querySelector('#checks')?.dataset.passed !== '', null, { timeout: 5000 }).catch(() => {});
  const checkItems = await page.$$eval('#checks .check', (els) => els.map((e) => ({ kind: e.dataset.kind, pass: e.classList.contains('pass'), text: e.textContent })));
  const failed = checkItems.filter((c) => !c.pass);
  check(checkItems.length > 0, 'no check is shown');
  check(s.checks.passed && !failed.length, `checks not all green: ${failed.map((c) => c.text).join('; ')}`);
  log(`run: converged after ${s.iterations} iteration(s); checks green: ${checkItems.map((c) => c.kind).join(', ')}`);
  await checkFigures(page, s, 'after the run');
  // The trajectory plots (q, v, u over time): ticks on both axes, axis labels, the model's names.
  {
    await page.click('#plots [data-tab=plots-trajectory]');
    await page.waitForFunction(() => window.__mcop.trajectoryPlots().every((c) => c.points > 0 && c.ticks.length === 2), null, { timeout: 5000 });
    const tp = await page.evaluate(() => window.__mcop.trajectoryPlots());
    const names = await page.evaluate(() => window.__mcop.modelNames());
    for (const c of tp) {
      check(c.ticks.every((n) => n >= 3), `trajectory chart ${c.id} has too few ticks per axis: ${JSON.stringify(c.ticks)}`);
      check(c.labels.length === 2 && c.labels.every((l) => l.length > 0) && /t \[s\]/.test(c.labels[0]), `trajectory chart ${c.id}'s axis labels: ${JSON.stringify(c.labels)}`);
      check(c.height >= 110, `trajectory chart ${c.id} is only ${c.height} px high`);
    }
    if (names.state) {
      const v = tp.find((c) => c.id === 'plot-v');
      const want = names.state.slice(names.state.length / 2).map((n) => n.replace(/^v:/, ''));
      check(same(v.legend, want), `the velocity chart's series are ${JSON.stringify(v.legend)}, expected the model's ${JSON.stringify(want)}`);
    }
    await page.locator('#plots').screenshot({ path: path.join(args.artifacts, '13-trajectory-plots.png') });
    log(`trajectory plots: ${tp.map((c) => `${c.id} ticks ${c.ticks.join('/')} axes ${c.labels.join(' | ')} series ${c.legend.join(', ')}`).join('; ')}`);
    await page.click('#plots [data-tab=plots-solver]');
  }
  // The solver plots: separate charts for α and the regularisation, ≥ 3 ticks per axis, the stop threshold.
  {
    await page.waitForTimeout(100);
    const pl = await page.evaluate(() => window.__mcop.plots());
    const ids = pl.charts.map((c) => c.id);
    for (const id of ['plot-cost', 'plot-stop', 'plot-alpha', 'plot-reg']) check(ids.includes(id), `no solver chart ${id}: ${ids.join(', ')}`);
    // the consistency chart only when an iterate holds a contact point (consistency not null)
    check(pl.consistency.shown === (pl.consistency.points.A > 0) && ids.includes('plot-consistency') === pl.consistency.shown,
      `the consistency chart is ${pl.consistency.shown ? 'shown' : 'hidden'} with ${pl.consistency.points.A} consistency value(s): ${JSON.stringify(pl.consistency)}`);
    for (const c of pl.charts) {
      check(c.height >= 110, `chart ${c.id} is only ${c.height} px high`);
      check(c.ticks.length === 2 && c.ticks.every((n) => n >= 3), `chart ${c.id} has too few ticks per axis: ${JSON.stringify(c.ticks)}`);
    }
    const wanted = await page.evaluate(() => window.__mcop.plotsThreshold?.() ?? null);
    check(Number.isFinite(pl.threshold) && pl.threshold > 0, `the stop plot has no threshold line (${pl.threshold})`);
    if (wanted !== null) check(pl.threshold === wanted, `the threshold line ${pl.threshold} is not the model's ${wanted}`);
    await page.locator('#plots').screenshot({ path: path.join(args.artifacts, '04b-solver-plots.png') });
    log(`solver plots: ${ids.join(', ')}; ticks ${pl.charts.map((c) => c.ticks.join('/')).join(' ')}; ${pl.zeroMarkers} zero marker(s); threshold ${pl.threshold}`);
  }

  // 5a. The iteration table: "initial", then one row per iteration numbered 0…n−1 (as the
  // chips), the columns of Crocoddyl's verbose table, the caption saying which iterate each describes.
  await page.click('#plots [data-tab=plots-table]');
  table = await iterationTable(page);
  const wantKeys = Array.from({ length: s.iterations }, (_, i) => String(i));
  check(table.initial === 1 && table.firstIter === 'init' && table.iterations === s.iterations && JSON.stringify(table.keys) === JSON.stringify(wantKeys),
    `the iteration table after the run: ${JSON.stringify(table)} (expected ${s.iterations} iteration rows)`);
  for (const col of ['iter', 'cost', 'stop', 'preg', 'dreg', 'step', '‖ffeas‖', 'dV-exp', 'dV']) {
    check(table.head.includes(col), `the iteration table lacks the column ${col} (has ${table.head.join(', ')})`);
  }
  check(/after the accepted step/.test(table.caption) && /backward pass that started/.test(table.caption) && /accepted α/.test(table.caption),
    `the table's caption does not say which iterate each column describes: '${table.caption}'`);
  check(!table.rows.flat().some((c) => c === 'undefined' || c === 'null' || c === ''),
    `the table shows raw undefined/null: ${JSON.stringify(table.rows)}`);
  // the last iteration's cost is the converged cost (the session's lastIteration.costAfter)
  const lastCost = Number(table.rows.at(-1)[table.head.indexOf('cost')]);
  check(Math.abs(lastCost - s.lastIteration.costAfter) <= 1e-3 * Math.max(1, Math.abs(s.lastIteration.costAfter)),
    `the table's last cost ${lastCost} is not the iterate's ${s.lastIteration.costAfter}`);
  // a click on a row shows that iterate
  await page.click('#iter-table tbody tr[data-key="0"]');
  await waitState(page, () => window.__mcop.state.selection === 0, 'the table row to select iteration 0', 5000);
  await page.click('#timeline .chip[data-key=live]');
  log(`iteration table: initial + ${table.iterations} row(s), columns ${table.head.join(' | ')}`);
  await shot(page, '04b-table.png');
  await page.click('#plots [data-tab=plots-solver]');

  // 5b. A parameter change (the first slider's number box, set to its default) re-solves, from the
  // step's initial guess unless the warm-start checkbox (default: the step's warmStart) is ticked;
  // the PATCH carries warm_start.
  const param = await page.$('#params input.param-value');
  if (param) {
    const name = await param.getAttribute('data-param');
    const lessonJson = await page.evaluate((id) => fetch(`/api/lessons/${encodeURIComponent(id)}`).then((r) => r.json()), lessonId);
    const stepDefault = lessonJson.steps?.[0]?.warmStart;
    const warmBox = await page.$('#warm-start');
    check(warmBox, 'no warm-start checkbox beside the parameter sliders');
    const ticked = await warmBox.isChecked();
    check(ticked === (stepDefault === true), `the warm-start checkbox is ${ticked ? '' : 'un'}ticked, the step's warmStart is ${stepDefault}`);
    const warmText = await page.textContent('#params .warm-start');
    check(/initial guess \(unticked\).*current solution \(ticked\)/.test(warmText), `the warm-start text: '${warmText}'`);
    const patches = [];
    const onRequest = (req) => {
      if (req.method() === 'PATCH' && /\/params$/.test(req.url())) patches.push(JSON.parse(req.postData() ?? '{}'));
    };
    page.on('request', onRequest);
    const change = async (warm) => {
      if ((await warmBox.isChecked()) !== warm) await warmBox.click();
      const epoch = (await state(page)).epoch;
      const value = await param.inputValue();
      await param.fill(value);
      await param.dispatchEvent('change');
      await waitState(
        page,
        `(() => { const st = window.__mcop.state; return st.epoch > ${epoch} && st.initial?.reason === 'params'; })()`,
        `the re-solve after changing ${name} (warm start ${warm})`,
      );
      try {
        await page.waitForFunction(
          () => { const st = window.__mcop.state; return ['converged', 'stopped', 'failed', 'diverged'].includes(st.sessionState) && st.checks; },
          null, { timeout: 60_000, polling: 100 });
      } catch {
        throw new Failure(`the re-solve after changing ${name} did not end within 60 s; state: ${JSON.stringify(await state(page))}`);
      }
      return value;
    };
    // warm: a converged iterate re-solved from itself takes (almost) no iteration
    const value = await change(true);
    s = await state(page);
    check(patches.length >= 1 && patches.at(-1).warm_start === true && patches.at(-1).params?.[name] !== undefined,
      `the PATCH after ticking warm start: ${JSON.stringify(patches)}`);
    // the timeline re-renders on the next frame after the re-solve's events: wait for its chip
    await page.waitForSelector('#timeline .chip[data-key=initial][data-warm=true]', { timeout: 5000 }).catch(() => {});
    const warmChip = await page.$eval('#timeline .chip[data-key=initial]', (c) => ({ text: c.textContent, warm: c.dataset.warm }));
    const overlay = await page.textContent('#view-overlay');
    check(s.initial.warm === true && warmChip.warm === 'true' && /warm/.test(warmChip.text) && /warm start/.test(overlay),
      `a warm re-solve is not shown as one: initial ${JSON.stringify(s.initial)}, chip ${JSON.stringify(warmChip)}, overlay '${overlay}'`);
    check(s.sessionState === 'converged' && s.checks.passed, `after changing ${name} = ${value} (warm): ${s.sessionState}, checks ${JSON.stringify(s.checks)}`);
    log(`parameter ${name} = ${value}, warm start: PATCH warm_start true, initial warm, chip '${warmChip.text}', converged after ${s.iterations} iteration(s)`);
    // cold (unticked): from the step's initial guess again
    await change(false);  // waits for the re-solve's end, as change(true) did
    page.off('request', onRequest);
    s = await state(page);
    check(patches.at(-1).warm_start === false, `the PATCH after unticking warm start: ${JSON.stringify(patches.at(-1))}`);
    check(s.initial.warm !== true, `a cold re-solve is shown warm: ${JSON.stringify(s.initial)}`);
    check(s.sessionState === 'converged' && s.checks.passed, `after changing ${name} = ${value}: ${s.sessionState}, checks ${JSON.stringify(s.checks)}`);
    log(`parameter ${name} = ${value}, cold start: PATCH warm_start false, re-solved from the initial guess (initial warm ${s.initial.warm}), converged after ${s.iterations} iteration(s), checks green`);
  }

  // 5c. Goals and the previous solution: the lesson's target drawn; a new target moves it and keeps
  // the run before as a grey ghost.
  await goalsWalkThrough(page);

  // 6. The scene: one drawn object per visual element; the canvas is not blank.
  await page.waitForFunction(() => window.__mcop.sceneSummary().meshesPending === 0, null, { timeout: 10_000 }).catch(() => {});
  const summary = await page.evaluate(() => window.__mcop.sceneSummary());
  check(summary.visuals > 0, `the model has no visual element: ${JSON.stringify(summary)}`);
  check(
    summary.objects === summary.visuals && summary.objectsPerVisual.every((n) => n === 1),
    `the scene does not hold one drawn object per visual element: ${JSON.stringify(summary)}`,
  );
  const pixels = await canvasVariance(page);
  log(`scene: ${summary.objects}/${summary.visuals} visual(s) drawn, ${summary.camera} camera; canvas ${pixels.width}×${pixels.height}, ` +
    `luminance variance ${pixels.variance.toFixed(1)}, ${pixels.colours} colour(s)`);
  check(pixels.variance > 4 && pixels.colours > 8, `the WebGL canvas looks blank (variance ${pixels.variance.toFixed(2)}, ${pixels.colours} colours)`);
  await shot(page, '04-converged.png');

  // 6b. Exports: the trajectory links answer, the PNG buttons download pictures.
  const exportsOk = await page.evaluate(async () => {
    const out = {};
    for (const id of ['export-csv', 'export-json']) {
      const href = document.getElementById(id).getAttribute('href');
      const res = await fetch(href);
      const text = await res.text();
      out[id] = { status: res.status, head: text.slice(0, 40) };
    }
    return out;
  });
  check(exportsOk['export-csv'].status === 200 && /^t,/.test(exportsOk['export-csv'].head), `CSV export: ${JSON.stringify(exportsOk['export-csv'])}`);
  check(exportsOk['export-json'].status === 200 && exportsOk['export-json'].head.startsWith('{'), `JSON export: ${JSON.stringify(exportsOk['export-json'])}`);
  for (const id of ['#export-plots', '#export-view']) {
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 10_000 }), page.click(id)]);
    const file = path.join(args.artifacts, download.suggestedFilename());
    await download.saveAs(file);
    const size = fs.statSync(file).size;
    check(file.endsWith('.png') && size > 1000, `${id}: downloaded ${download.suggestedFilename()} (${size} bytes)`);
  }
  log('exports: trajectory CSV and JSON answer; plots and view PNGs downloaded');

  // 7. Playback frame rate: frames drawn over ~2 s while playing.
  const fps = await measurePlayback(page);
  log(`playback: ${fps.drawn.toFixed(1)} frames drawn per second (${fps.raf.toFixed(1)} animation frames/s) over 2 s, software WebGL (SwiftShader)`);
  check(fps.drawn > 0, 'no frame was drawn while playing');
  await shot(page, '05-final.png');
  noProblems('during the lesson');

  // 7b. The Box2D overlay of a planar lesson.
  await box2dWalkThrough(page, options);
  noProblems('during the Box2D overlay');

  // 7c. The run speed: a paced run of lesson 02 paused before it converges.
  await paceWalkThrough(page, options, base);
  noProblems('during the paced run');
  await expiredIterationCheck(page);
  noProblems('selecting an iteration whose matrices the server no longer keeps');

  // 8. The same for a humanoid (when the assets have one): a problem opened from the browser.
  let humanoidFps = null;
  if (fs.existsSync(path.join(path.dirname(path.resolve(args.lessons)), 'assets', 'robots', 'humanoid.urdf')) || args.humanoid === 'on') {
    const created = await page.evaluate((yaml) => window.__mcop.openProblem(yaml).then((c) => c?.id ?? null), HUMANOID_PROBLEM);
    check(created, `the humanoid problem was refused: ${await page.textContent('#message')}`);
    await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionId === ${JSON.stringify(created)} && s.model && s.initial; })()`, 'the humanoid model', 20_000);
    await page.waitForFunction(() => window.__mcop.sceneSummary().meshesPending === 0, null, { timeout: 10_000 }).catch(() => {});
    const hs = await page.evaluate(() => window.__mcop.sceneSummary());
    check(hs.objects === hs.visuals && hs.visuals > 0, `humanoid: not one drawn object per visual element: ${JSON.stringify(hs)}`);
    const hf = await measurePlayback(page);
    humanoidFps = hf.drawn;
    log(`humanoid playback: ${hs.visuals} visual elements, ${hf.drawn.toFixed(1)} frames drawn per second (${hf.raf.toFixed(1)} animation frames/s)`);
    await shot(page, '06-humanoid.png');
    // 8b. The same humanoid over 1000 knots: the page stays responsive while it runs.
    await largeHorizonWalkThrough(page);
    noProblems('during the 1000-knot humanoid');
  } else {
    log('humanoid playback: skipped (no assets/robots/humanoid.urdf beside the lessons folder)');
  }

  // 9. Contact forces and friction cones of a quadruped standing on four feet.
  if (fs.existsSync(path.join(path.dirname(path.resolve(args.lessons)), 'assets', 'robots', 'quadruped.urdf'))) {
    const created = await page.evaluate((yaml) => window.__mcop.openProblem(yaml).then((c) => c?.id ?? null), QUADRUPED_PROBLEM);
    check(created, `the quadruped problem was refused: ${await page.textContent('#message')}`);
    await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionId === ${JSON.stringify(created)} && s.model && s.initial; })()`, 'the quadruped model', 20_000);
    await page.evaluate(() => window.__mcop.setPlaying(false));
    await page.waitForFunction(() => window.__mcop.sceneSummary().frictionCones > 0, null, { timeout: 10_000 }).catch(() => {});
    const qs = await page.evaluate(() => window.__mcop.sceneSummary());
    check(qs.forceArrows === 4, `quadruped: expected 4 contact-force arrows, got ${JSON.stringify(qs)}`);
    check(qs.frictionCones === 4, `quadruped: expected 4 friction cones, got ${JSON.stringify(qs)}`);
    const fraction = checkStanceForces(qs, 'quadruped', 4);
    check(qs.floor, 'quadruped: no floor plane drawn for a problem with contacts');
    const legend = await page.textContent('#view-legend');
    check(new RegExp(`force: 1 m = ${qs.scales.forcePer} N`).test(legend), `the view's legend does not give the force scale: '${legend}'`);
    log(`quadruped: stance forces drawn ${fraction.toFixed(2)} × the robot's size in all (${qs.forceLengths.map((l) => l.toFixed(3)).join(', ')} m), legend '${legend.trim()}', floor plane drawn`);
    log(`quadruped: ${qs.forceArrows} contact-force arrows and ${qs.frictionCones} friction cones drawn`);
    await shot(page, '07-quadruped.png');
  }

  // 10. Meshes: solo12's visual elements are STL files served by the server; every one is drawn.
  if (fs.existsSync(SHARED_SOLO12)) {
    const created = await page.evaluate((yaml) => window.__mcop.openProblem(yaml).then((c) => c?.id ?? null), SOLO12_PROBLEM);
    check(created, `the solo12 problem was refused: ${await page.textContent('#message')}`);
    await waitState(page, `(() => { const s = window.__mcop.state; return s.sessionId === ${JSON.stringify(created)} && s.model && s.initial; })()`, 'the solo12 model', 20_000);
    await page.waitForFunction(() => window.__mcop.sceneSummary().meshesPending === 0, null, { timeout: 20_000 });
    const ms = await page.evaluate(() => window.__mcop.sceneSummary());
    check(ms.visuals > 0 && ms.objects === ms.visuals, `solo12: not one drawn object per mesh: ${JSON.stringify(ms)}`);
    log(`solo12: ${ms.visuals} STL meshes loaded and drawn`);
    await shot(page, '08-solo12-meshes.png');
  } else {
    log('meshes: skipped (no ../shared/robots/solo_description beside the repository)');
  }

  // 10b. The problem editor: the shipped problems (GET /api/problems) fill it; the quadruped's
  // touch-down has an impulse knot, shown as such (not red) in the heatmap, with its phase start.
  {
    await page.evaluate(() => window.__mcop.askProblem());
    await page.waitForFunction(() => Number(document.querySelector('#problem-menu')?.dataset.count) > 0, null, { timeout: 10_000 });
    const names = await page.$$eval('#problem-menu option', (os) => os.map((o) => o.textContent));
    const i = names.findIndex((n) => n.startsWith('quadruped_touchdown'));
    check(i > 0, `the problem menu lacks quadruped_touchdown: ${names.join(' | ')}`);
    await page.selectOption('#problem-menu', String(i - 1));
    const text = await page.inputValue('#problem-text');
    check(/impulse/.test(text) && /robots\//.test(text), 'picking a shipped problem did not fill the editor');
    await shot(page, '09-problem-menu.png');
    await page.click('#problem-open');
    await waitState(page, `(() => { const s = window.__mcop.state; return s.model && s.initial && s.sessionState === 'idle'; })()`, 'the shipped quadruped problem', 20_000);
    await click(page, '#btn-backward', 'backward on the quadruped');
    await waitState(page, () => Number(document.querySelector('#backward-inspector')?.dataset.knots) > 0, 'the quadruped backward pass', 20_000);
    const ds = await page.evaluate(() => ({ ...document.querySelector('#backward-inspector').dataset }));
    check(Number(ds.impulses) >= 1 && Number(ds.controlless) >= 1 && Number(ds.phaseBoundaries) >= 1, `the impulse knot is not marked: ${JSON.stringify(ds)}`);
    await page.locator('#backward-inspector').screenshot({ path: path.join(args.artifacts, '09b-heatmap-impulse.png') });
    log(`problem menu: ${names.length - 1} shipped problem(s); quadruped_touchdown: ${ds.impulses} impulse knot(s), ${ds.phaseBoundaries} phase boundar(ies) marked`);
    await impulseCheck(page);
    await planarFloorCheck(page);
    await goalKindsCheck(page);
    // A problem the server refuses: the scene is cleared, the error (with its line) shows in the dialog.
    await page.evaluate(() => window.__mcop.askProblem());
    await page.fill('#problem-text', 'robot: {urdf: robots/pendulum.urdf, root: fixed}\nhorizon: {knots: 10, dt: 0.01}\nbogus_key: 3\n');
    await page.click('#problem-open');
    await page.waitForSelector('#problem-error:not([hidden])', { timeout: 10_000 });
    const err = await page.textContent('#problem-error');
    const sc = await page.evaluate(() => window.__mcop.sceneSummary());
    const st = await state(page);
    check(sc.objects === 0 && sc.visuals === 0 && !st.model, `the previous robot stays drawn after a failed open: ${JSON.stringify(sc)}`);
    await shot(page, '10-problem-error.png');
    log(`bad problem: scene cleared, error shown: ${err} (line ${await page.getAttribute('#problem-error', 'data-line')})`);
    await page.click('#problem-cancel');
    // the failed POST is a 400: the browser logs it as a failed resource
    for (let k = problems.length - 1; k >= 0; k--) if (/status of 400/.test(problems[k])) problems.splice(k, 1);
  }

  // 11. A broken lesson folder: listed in the picker, with a warning.
  await brokenLessonWalkThrough(problems);

  // 12. Lesson 03 as its text tells it: pause within a run, backward alone, the iterations the
  // text names with their matrices, the infeasible start with DDP and FDDP.
  await lesson03WalkThrough(page, options, base, noProblems);

  // 13. Lesson 06 as its text tells it: the KKT panel each step opens, its blocks, rank and forces.
  await lesson06WalkThrough(page, options, base, noProblems);

  // 14. Compare mode: two sessions of a step in one view (the button, then a step's view).
  await compareWalkThrough(page, options, base, noProblems);

  // 15. Lesson 08: two formulations in compare mode, the physical consistency of every iterate of
  // both, the single formulation's outer rounds, the KKT panel of forces as decision variables.
  await lesson08WalkThrough(page, options, base, noProblems);

  // 16. Lesson 10: a floating base; the support polygon of four feet, the CoM's path and its
  // ground projection inside the polygon.
  await lesson10WalkThrough(page, options, base, noProblems);

  // 17. Lesson 11: a trot, knot by knot: friction cones and force arrows on the standing feet,
  // diagonal pairs in the swings, every force inside its cone; then a walk.
  await lesson11WalkThrough(page, options, base, noProblems);

  // 18. Lesson 12: a humanoid's walk, its angular momentum in the momentum chart with the cost on
  // and off, each sole's force at its centre of pressure.
  await lesson12WalkThrough(page, options, base, noProblems);

  noProblems('during the run');
  return { loadMs, reloadMs, fps: fps.drawn, humanoidFps, iterations: s.iterations };
}

try {
  const result = await main();
  clearTimeout(watchdog);
  await finish(0, `PASS: browser test of ${result.walks ? `the walks of ${result.walks.join(', ')} only (--walks)` : args.lesson ?? 'the first lesson'} — load ${result.loadMs.toFixed(0)} ms (reload ${result.reloadMs.toFixed(0)} ms), playback ${result.fps.toFixed(1)} fps` +
    `${result.humanoidFps != null ? ` (humanoid ${result.humanoidFps.toFixed(1)} fps)` : ''}, ` +
    `artifacts in ${args.artifacts} (${((Date.now() - started) / 1000).toFixed(1)} s)\n1 passed, 0 failed`);
} catch (err) {
  clearTimeout(watchdog);
  if (context) {
    const page = context.pages()[0];
    if (page) await page.screenshot({ path: path.join(args.artifacts, 'failure.png') }).catch(() => {});
  }
  const msg = err instanceof Failure ? err.message : err.stack || String(err);
  await finish(1, `FAIL: ${msg}\n(screenshots in ${args.artifacts})\n0 passed, 1 failed`);
}
