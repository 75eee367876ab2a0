// HTTP helpers for the sandbox API (sandbox/API.md). Every error body is {error, field?}.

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
  const init = { method, headers: {}, ...options };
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
