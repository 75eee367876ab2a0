// The event stream of one session (GET /api/sessions/{id}/events, Server-Sent Events), read and
// parsed off the main thread: a large problem's events are megabytes of JSON (a humanoid over 1000
// knots sends 1.6 MB per trajectory, one per line-search trial), which EventSource would hand to
// the main thread as text and JSON.parse would block it on. Here the worker fetches the stream,
// splits it into events, parses them, packs every trajectory into typed arrays (traj.js) and posts
// the events in batches whose buffers are transferred, not copied.
//
// Back-pressure: a batch is posted only once the main thread has acknowledged the previous one
// (it does so after drawing, in its animation frame). Meanwhile events accumulate here, and the
// trajectories of line-search trials superseded by later ones in the same batch are dropped (their
// numbers stay): when the page falls behind it draws only the latest iterate and trials.
//
// Messages in: {cmd: 'open', url, session, lastId}, {cmd: 'ack'}, {cmd: 'close'}.
// Messages out: {kind: 'state', state}, {kind: 'events', events: [{type, id, data}], stats},
// {kind: 'gone'}, {kind: 'warn', text}.
import { buffersOf, packTrajectory } from './traj.js';

const KEEP_TRIAL_TRAJECTORIES = 6; // per batch, the latest trials keep their trajectories

let url = null;
let sessionUrl = null;
let lastId = 0;
let token = ''; // the server's access token off loopback (sent as a header)
let closed = true;
let controller = null;
let retries = 0;
let retryTimer = null;
let queue = [];
let awaitingAck = false;
const stats = { events: 0, bytes: 0, parseMs: 0, droppedTrajectories: 0, batches: 0 };

const auth = () => (token ? { authorization: `Bearer ${token}` } : {});

function post(msg, transfer) {
  self.postMessage(msg, transfer ?? []);
}

function packEvent(type, data) {
  if (data && typeof data === 'object') {
    if (data.trajectory) data.trajectory = packTrajectory(data.trajectory);
    if (type === 'box2d' && data.trajectories) {
      for (const k of Object.keys(data.trajectories)) data.trajectories[k] = packTrajectory(data.trajectories[k]);
    }
  }
  return data;
}

function flush() {
  if (awaitingAck || !queue.length || closed) return;
  // Trials superseded within this batch lose their trajectories (their numbers stay).
  let kept = 0;
  for (let i = queue.length - 1; i >= 0; i--) {
    const e = queue[i];
    if (e.type !== 'trial' || !e.data?.trajectory) continue;
    if (++kept > KEEP_TRIAL_TRAJECTORIES) {
      e.data.trajectory = null;
      e.data.trajectoryDropped = true;
      stats.droppedTrajectories++;
    }
  }
  const transfer = [];
  for (const e of queue) {
    buffersOf(e.data?.trajectory, transfer);
    if (e.type === 'box2d') for (const tr of Object.values(e.data?.trajectories ?? {})) buffersOf(tr, transfer);
  }
  const events = queue;
  queue = [];
  awaitingAck = true;
  stats.batches++;
  post({ kind: 'events', events, stats: { ...stats } }, transfer);
}

function dispatch(type, id, text) {
  if (!type) type = 'message';
  if (Number.isFinite(id) && id > 0) {
    if (id <= lastId) return; // a replay after a reconnection: seen already
    lastId = id;
  }
  const t0 = performance.now();
  let data;
  try {
    data = JSON.parse(text);
  } catch (err) {
    post({ kind: 'warn', text: `event ${type} #${id}: bad JSON (${err.message})` });
    return;
  }
  data = packEvent(type, data);
  stats.parseMs += performance.now() - t0;
  stats.events++;
  queue.push({ type, id, data });
}

// The SSE wire format: lines, `field: value`, a blank line ends an event; `:` starts a comment.
async function read(response, signal) {
  const reader = response.body.getReader();
  const decoder = new TextDecoder();
  let buffer = '';
  let type = '';
  let id = NaN;
  let data = [];
  const onLine = (line) => {
    if (line === '') {
      if (data.length) dispatch(type, id, data.join('\n'));
      type = '';
      id = NaN;
      data = [];
      return;
    }
    if (line[0] === ':') return;
    const colon = line.indexOf(':');
    const field = colon < 0 ? line : line.slice(0, colon);
    let value = colon < 0 ? '' : line.slice(colon + 1);
    if (value[0] === ' ') value = value.slice(1);
    if (field === 'event') type = value;
    else if (field === 'data') data.push(value);
    else if (field === 'id') id = Number(value);
  };
  for (;;) {
    const { value, done } = await reader.read();
    if (done || signal.aborted) break;
    stats.bytes += value.byteLength;
    buffer += decoder.decode(value, { stream: true });
    let start = 0;
    for (;;) {
      const nl = buffer.indexOf('\n', start);
      if (nl < 0) break;
      let line = buffer.slice(start, nl);
      if (line.endsWith('\r')) line = line.slice(0, -1);
      start = nl + 1;
      onLine(line);
    }
    buffer = buffer.slice(start);
    flush();
  }
}

async function open() {
  if (closed) return;
  clearTimeout(retryTimer);
  controller?.abort();
  const ctrl = new AbortController();
  controller = ctrl;
  post({ kind: 'state', state: lastId ? 'reconnecting' : 'connecting' });
  let response;
  try {
    response = await fetch(lastId ? `${url}?lastEventId=${lastId}` : url, {
      headers: { accept: 'text/event-stream', ...auth() },
      cache: 'no-store',
      signal: ctrl.signal,
    });
  } catch {
    if (!ctrl.signal.aborted) retry();
    return;
  }
  if (ctrl !== controller || closed) return;
  if (response.status === 404) {
    closed = true;
    post({ kind: 'state', state: 'closed' });
    post({ kind: 'gone' });
    return;
  }
  if (!response.ok || !response.body) {
    retry();
    return;
  }
  retries = 0;
  post({ kind: 'state', state: 'connected' });
  try {
    await read(response, ctrl.signal);
  } catch {
    // dropped: reconnect below
  }
  if (ctrl !== controller || closed || ctrl.signal.aborted) return;
  retry();
}

// The stream ended or failed: is the session still there? Back off, then resume after lastId.
function retry() {
  if (closed) return;
  clearTimeout(retryTimer);
  retries++;
  if (retries > 8) {
    post({ kind: 'state', state: 'closed' });
    return;
  }
  post({ kind: 'state', state: 'reconnecting' });
  const wait = Math.min(500 * 2 ** (retries - 1), 8000);
  retryTimer = setTimeout(async () => {
    if (closed) return;
    try {
      const r = await fetch(sessionUrl, { cache: 'no-store', headers: auth() });
      if (r.status === 404) {
        closed = true;
        post({ kind: 'state', state: 'closed' });
        post({ kind: 'gone' });
        return;
      }
    } catch {
      // the server is away: try the stream anyway (and back off again)
    }
    open();
  }, wait);
}

self.onmessage = (e) => {
  const m = e.data ?? {};
  if (m.cmd === 'open') {
    url = m.url;
    sessionUrl = m.session;
    lastId = m.lastId ?? 0;
    token = m.token ?? '';
    closed = false;
    retries = 0;
    queue = [];
    awaitingAck = false;
    open();
  } else if (m.cmd === 'ack') {
    awaitingAck = false;
    flush();
  } else if (m.cmd === 'close') {
    closed = true;
    clearTimeout(retryTimer);
    controller?.abort();
    controller = null;
    queue = [];
  }
};
