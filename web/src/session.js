// The event stream of one session (GET /api/sessions/{id}/events, Server-Sent Events).
// EventSource reconnects by itself after a dropped connection, sending Last-Event-ID; when it gives
// up (the server answered with an error, or was gone for long) we reopen it ourselves with
// ?lastEventId=N after a back-off, unless the session no longer exists. Events are deduplicated by
// id, so a replay never applies twice.
import { api, sessionPath } from './api.js';

export const EVENT_TYPES = ['model', 'initial', 'backward', 'trial', 'iteration', 'status', 'checks', 'box2d', 'queue'];

export class EventStream {
  constructor(sessionId, { onEvent, onState, onGone }) {
    this.id = sessionId;
    this.onEvent = onEvent;
    this.onState = onState;
    this.onGone = onGone;
    this.lastId = 0;
    this.closed = false;
    this.retries = 0;
    this.timer = null;
    this._open();
  }

  _open() {
    if (this.closed) return;
    const query = this.lastId ? `?lastEventId=${this.lastId}` : '';
    const es = new EventSource(sessionPath(this.id, 'events') + query);
    this.es = es;
    this.onState(this.lastId ? 'reconnecting' : 'connecting');
    es.onopen = () => {
      this.retries = 0;
      this.onState('connected');
    };
    es.onerror = () => {
      if (this.closed || es !== this.es) return;
      if (es.readyState === EventSource.CONNECTING) {
        this.onState('reconnecting');
        return;
      }
      // CLOSED: EventSource gave up. Is the session still there?
      this.onState('reconnecting');
      this._retry();
    };
    for (const type of EVENT_TYPES) es.addEventListener(type, (e) => this._dispatch(type, e));
  }

  async _retry() {
    clearTimeout(this.timer);
    this.retries++;
    if (this.retries > 8) {
      this.onState('closed');
      return;
    }
    const wait = Math.min(500 * 2 ** (this.retries - 1), 8000);
    this.timer = setTimeout(async () => {
      if (this.closed) return;
      try {
        await api('GET', sessionPath(this.id));
      } catch (err) {
        if (err.status === 404) {
          this.close();
          this.onGone?.(err);
          return;
        }
      }
      this.es?.close();
      this._open();
    }, wait);
  }

  _dispatch(type, e) {
    if (this.closed) return;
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
    this.onEvent(type, data, id);
  }

  close() {
    this.closed = true;
    clearTimeout(this.timer);
    this.es?.close();
    this.onState('closed');
  }
}
