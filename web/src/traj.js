// Trajectories as the viewer keeps them: the API's trajectory object (sandbox/API.md, nested JSON
// arrays) packed into flat typed arrays, once, in the event-stream worker (stream.worker.js), so
// that the main thread receives them without copying (their buffers are transferred) and reads
// them without allocating. A humanoid over 1000 knots is 1.6 MB of JSON per trajectory; packed it
// is ~0.9 MB of Float32Array.
//
// A packed trajectory:
//   packed: true, n (knots with a state: T + 1), knots, dt,
//   t: Float64Array(n)                         knot times (an impulse knot has the next one's time)
//   nq, nv, nu; q: Float32Array(n·nq), v: Float32Array(n·nv)
//   u: Float32Array((n−1)·nu), NaN where a knot has no control; uLen: Uint8Array(n−1) (0: none)
//   E (visual elements); placements: Float32Array(n·E·7)  [x, y, z, qx, qy, qz, qw] per element
//   com: Float32Array(n·3) or null
//   momentum: Float32Array(n·6) or null        h_G = [m ċ; L_G] per knot (N·s, N·m·s, world axes)
//   frames: {name: Float32Array(n·3)}
//   contacts: per knot, the API's list ({frame, position, force} or, at an impulse knot, impulse)
// Non-finite values (the server's null) are NaN.

const num = (x) => (typeof x === 'number' ? x : NaN);

function flat(rows, n, width, Type = Float32Array) {
  const out = new Type(n * width);
  for (let i = 0; i < n; i++) {
    const r = rows?.[i];
    const o = i * width;
    for (let j = 0; j < width; j++) out[o + j] = num(r?.[j]);
  }
  return out;
}

export function packTrajectory(tr) {
  if (!tr || typeof tr !== 'object') return null;
  if (tr.packed) return tr;
  const n = Array.isArray(tr.placements) ? tr.placements.length : Array.isArray(tr.t) ? tr.t.length : 0;
  const t = new Float64Array(n);
  const dt = num(tr.dt);
  for (let i = 0; i < n; i++) t[i] = Array.isArray(tr.t) && i < tr.t.length ? num(tr.t[i]) : i * (Number.isFinite(dt) ? dt : 0);
  const width = (rows) => {
    if (!Array.isArray(rows)) return 0;
    let w = 0;
    for (const r of rows) if (Array.isArray(r) && r.length > w) w = r.length;
    return w;
  };
  const nq = width(tr.q);
  const nv = width(tr.v);
  const nu = width(tr.u);
  const nc = Math.max(n - 1, 0);
  const u = flat(tr.u, nc, nu);
  const uLen = new Uint8Array(nc);
  for (let i = 0; i < nc; i++) uLen[i] = Array.isArray(tr.u?.[i]) && tr.u[i].length > 0 ? 1 : 0;
  const E = width(tr.placements);
  const placements = new Float32Array(n * E * 7);
  for (let i = 0; i < n; i++) {
    const knot = tr.placements[i] ?? [];
    for (let e = 0; e < E; e++) {
      const p = knot[e];
      const o = (i * E + e) * 7;
      if (!p) {
        placements.fill(NaN, o, o + 7);
        continue;
      }
      for (let j = 0; j < 7; j++) placements[o + j] = num(p[j]);
    }
  }
  const frames = {};
  for (const [name, pts] of Object.entries(tr.frames ?? {})) frames[name] = flat(pts, n, 3);
  const contacts = new Array(n);
  let hasContacts = false;
  for (let i = 0; i < n; i++) {
    const c = Array.isArray(tr.contacts?.[i]) ? tr.contacts[i] : [];
    contacts[i] = c;
    if (c.length) hasContacts = true;
  }
  return {
    packed: true,
    n,
    knots: tr.knots ?? n,
    dt,
    t,
    nq,
    nv,
    nu,
    q: flat(tr.q, n, nq),
    v: flat(tr.v, n, nv),
    u,
    uLen,
    E,
    placements,
    com: Array.isArray(tr.com) && tr.com.length ? flat(tr.com, n, 3) : null,
    // a knot whose state is not finite has null: NaN in all six
    momentum: Array.isArray(tr.momentum) && tr.momentum.length ? flat(tr.momentum, n, 6) : null,
    frames,
    contacts,
    hasContacts,
  };
}

// The buffers of a packed trajectory, for postMessage's transfer list.
export function buffersOf(tr, out = []) {
  if (!tr?.packed) return out;
  for (const a of [tr.t, tr.q, tr.v, tr.u, tr.uLen, tr.placements, tr.com, tr.momentum]) if (a?.buffer && !out.includes(a.buffer)) out.push(a.buffer);
  for (const a of Object.values(tr.frames)) if (!out.includes(a.buffer)) out.push(a.buffer);
  return out;
}

export const knotCount = (tr) => tr?.n ?? 0;

// Point k of a flat xyz array (frames, com) into out (an array or Vector3-like with set()).
export function point(arr, k) {
  const o = 3 * k;
  return [arr[o], arr[o + 1], arr[o + 2]];
}

// Indices of at most `max` knots, evenly spaced, always with the first and the last: for trails.
export function strideIndices(n, max) {
  if (n <= max) return Array.from({ length: n }, (_, i) => i);
  const step = (n - 1) / (max - 1);
  const out = [];
  for (let i = 0; i < max; i++) out.push(Math.round(i * step));
  return out;
}

// Decimation for plots: the knot indices to draw, at most ~3 per bucket (a few hundred in all),
// shared by every series of a chart (uPlot's series share one x). Per bucket: its first knot, and
// the two knots that are a bucket minimum or maximum of the most series, so that peaks and
// spikes survive. `series` are functions i → value.
export function decimationIndices(n, series, buckets = 150) {
  if (n <= 3 * buckets) return Array.from({ length: n }, (_, i) => i);
  const out = [];
  const size = n / buckets;
  const votes = new Map();
  for (let b = 0; b < buckets; b++) {
    const lo = Math.floor(b * size);
    const hi = Math.min(n, Math.floor((b + 1) * size));
    if (hi <= lo) continue;
    votes.clear();
    for (const get of series) {
      let imin = -1;
      let imax = -1;
      let vmin = Infinity;
      let vmax = -Infinity;
      for (let i = lo; i < hi; i++) {
        const v = get(i);
        if (!Number.isFinite(v)) continue;
        if (v < vmin) {
          vmin = v;
          imin = i;
        }
        if (v > vmax) {
          vmax = v;
          imax = i;
        }
      }
      if (vmax > vmin) {
        votes.set(imin, (votes.get(imin) ?? 0) + 1);
        votes.set(imax, (votes.get(imax) ?? 0) + 1);
      }
    }
    const pick = new Set([lo]);
    for (const [i] of [...votes.entries()].sort((a, c) => c[1] - a[1]).slice(0, 2)) pick.add(i);
    out.push(...[...pick].sort((a, c) => a - c));
  }
  if (out[out.length - 1] !== n - 1) out.push(n - 1);
  return out;
}
