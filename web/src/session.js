// The event stream of one session (GET /api/sessions/{id}/events, Server-Sent Events), read by a
// Web Worker (stream.worker.js): it fetches the stream, parses the JSON and packs trajectories
// into typed arrays off the main thread, resumes after a dropped connection with
// ?lastEventId=N after a back-off (unless the session no longer exists), deduplicates by id, and
// posts the events in batches. The main thread acknowledges a batch once it has drawn it
// (`ack()`, from the animation frame); until then the worker accumulates, so a page that falls
// behind draws only the latest state. Without Worker support, EventSource on the main thread.
import { TOKEN, sessionPath, withToken } from './api.js';
import { packTrajectory } from './traj.js';

// The event types of sandbox/API.md (the EventSource fallback listens to these only; the worker
// passes on every type it reads, and the folds ignore a type they do not know).
export const EVENT_TYPES = ['model', 'initial', 'backward', 'trial', 'iteration', 'outer', 'status', 'checks', 'box2d', 'queue'];

export class EventStream {
  constructor(sessionId, { onEvent, onBatch, onState, onGone }) {
    this.id = sessionId;
    this.onEvent = onEvent;
    this.onBatch = onBatch;
    this.onState = onState;
    this.onGone = onGone;
    this.lastId = 0;
    this.closed = false;
    this.stats = null;
    this.needsAck = false;
    const url = new URL(sessionPath(this.id, 'events'), location.href).href;
    const session = new URL(sessionPath(this.id), location.href).href;
    if (typeof Worker === 'function') {
      this.worker = new Worker(new URL('./stream.worker.js', import.meta.url), { type: 'module' });
      this.worker.onmessage = (e) => this._message(e.data);
      this.worker.onerror = (e) => console.warn(`event stream worker: ${e.message ?? e}`);
      this.worker.postMessage({ cmd: 'open', url, session, lastId: 0, token: TOKEN });
    } else {
      this._openEventSource(withToken(url));
    }
  }

  _message(m) {
    if (this.closed) return;
    if (m.kind === 'events') {
      this.stats = m.stats;
      for (const e of m.events) {
        if (e.id > this.lastId) this.lastId = e.id;
        this.onEvent(e.type, e.data, e.id);
      }
      this.needsAck = true;
      this.onBatch?.(m.events.length);
    } else if (m.kind === 'state') {
      this.onState(m.state);
    } else if (m.kind === 'gone') {
      this.close();
      this.onGone?.();
    } else if (m.kind === 'warn') {
      console.warn(m.text);
    }
  }

  // The main thread has drawn the last batch: the worker may post the next one.
  ack() {
    if (!this.needsAck || this.closed) return;
    this.needsAck = false;
    this.worker?.postMessage({ cmd: 'ack' });
  }

  _openEventSource(url) {
    const es = new EventSource(url);
    this.es = es;
    this.onState('connecting');
    es.onopen = () => this.onState('connected');
    es.onerror = () => {
      if (!this.closed) this.onState(es.readyState === EventSource.CLOSED ? 'closed' : 'reconnecting');
    };
    for (const type of EVENT_TYPES) {
      es.addEventListener(type, (e) => {
        const id = Number(e.lastEventId);
        if (Number.isFinite(id) && id > 0) {
          if (id <= this.lastId) return;
          this.lastId = id;
        }
        let data;
        try {
          data = JSON.parse(e.data);
        } catch (err) {
          console.warn(`event ${type} #${id}: bad JSON (${err.message})`);
          return;
        }
        if (data?.trajectory) data.trajectory = packTrajectory(data.trajectory);
        for (const k of Object.keys(data?.trajectories ?? {})) data.trajectories[k] = packTrajectory(data.trajectories[k]);
        this.onEvent(type, data, id);
        this.onBatch?.(1);
      });
    }
  }

  close() {
    if (this.closed) return;
    this.closed = true;
    if (this.worker) {
      this.worker.postMessage({ cmd: 'close' });
      // let the worker abort its fetch, then end it
      const w = this.worker;
      setTimeout(() => w.terminate(), 200);
    }
    this.es?.close();
    this.onState('closed');
  }
}
