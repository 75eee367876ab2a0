// HTTP helpers for the sandbox API (sandbox/API.md). Every error body is {error, field?}.

// A server off loopback wants its access token with every /api/ request (sandbox/API.md,
// Security): it prints the URL to open with `?token=…`; the viewer reads it from its own URL and
// sends it as `Authorization: Bearer …` (and in the URL where no header can be set: downloads).
export const TOKEN = new URLSearchParams(location.search).get('token') ?? '';
export const authHeaders = (headers = {}) => (TOKEN ? { ...headers, authorization: `Bearer ${TOKEN}` } : headers);
export function withToken(url) {
  if (!TOKEN || !url) return url;
  const u = new URL(url, location.href);
  u.searchParams.set('token', TOKEN);
  return `${u.pathname}${u.search}`;
}

export class ApiError extends Error {
  constructor(status, body, path) {
    const text = body && typeof body.error === 'string' ? body.error : `HTTP ${status}`;
    super(text);
    this.status = status;
    this.field = body?.field ?? null;
    this.path = path;
  }
}

// method, path: the request; `started` may pass a fetch already under way (a Promise of a Response).
export async function api(method, path, body, options = {}, started = null) {
  const init = { method, ...options, headers: authHeaders(options.headers ?? {}) };
  if (body !== undefined) {
    init.headers['content-type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  let res;
  try {
    res = await (started ?? fetch(path, init));
  } catch (err) {
    throw new ApiError(0, { error: `the server cannot be reached (${err.message})` }, path);
  }
  const text = await res.text();
  let data = null;
  if (text) {
    try {
      data = JSON.parse(text);
    } catch {
      data = { error: text.slice(0, 200) };
    }
  }
  if (!res.ok) throw new ApiError(res.status, data, path);
  return data;
}

export const sessionPath = (id, rest = '') =>
  `/api/sessions/${encodeURIComponent(id)}${rest ? `/${rest}` : ''}`;
