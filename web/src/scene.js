// The 3D view: the robot of the `model` event drawn in a z-up world, posed from a trajectory's
// per-knot placements (the browser computes no kinematics), plus contact-force and impulse arrows
// at a fixed physical scale, the centre of mass (for 3D models also its path, its ground projection
// and the support polygon of the contacts), frame trails, the goals of the problem (targets,
// target placements, CoM targets, posture ghosts), any number of semi-transparent "ghost" robots
// (line-search trials), the previous run's solution (grey), the Box2D replay (fuchsia, with
// Box2D's contact forces) and, in compare mode, session B's robot (teal, see-through) beside ours.
// Trajectories are packed (traj.js): flat typed arrays.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { loadMesh } from './meshes.js';
import { strideIndices } from './traj.js';

// The world is z-up (API.md): every Object3D (cameras, lights, lookAt) takes z as "up".
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

const FRAME_COLOURS = [0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf, 0xbcbd22];
const GHOST_COLOURS = [0x3b82f6, 0xef4444, 0x10b981, 0xf59e0b, 0x8b5cf6, 0xec4899];
// The Box2D replay: a fuchsia robot (the lessons' robots are orange, blue, red and grey), drawn over
// ours where they overlap; its contact forces in purple (ours are orange).
const REPLAY_COLOUR = 0xd946ef;
const REPLAY_OPACITY = 0.55;
const REPLAY_FORCE_COLOUR = 0x7e22ce;
const FORCE_COLOUR = 0xf97316;
// Touch-down impulses (N·s): deep blue arrows with a ring at their foot, on their own scale (the
// friction cones are a pale sky blue).
const IMPULSE_COLOUR = 0x1d4ed8;
// Goals: emerald (targets, CoM targets, posture ghosts); placement triads in x/y/z red/green/blue.
const GOAL_COLOUR = 0x059669;
const COM_GOAL_COLOUR = 0x7c3aed;
// The previous run's solution: grey, faint (not the Box2D fuchsia, not the trials' green/red).
const PREVIOUS_COLOUR = 0x6b7280;
const PREVIOUS_OPACITY = 0.22;
// Compare mode: session B's robot, teal and see-through, over ours where they coincide (A keeps
// the robot's own colours); its frame trails dashed in the same teal.
export const COMPARE_COLOUR = 0x0d9488;
const COMPARE_OPACITY = 0.5;
const G = 9.81;
// Force arrows: the robot's weight m·g is drawn about this fraction of the robot's size.
const WEIGHT_FRACTION = 0.4;
// Impulses: the largest total touch-down impulse of the first trajectory with impulses, drawn so.
const IMPULSE_FRACTION = 0.3;
const MAX_TRAIL_POINTS = 300;
// The support polygon (3D models with contacts): indigo, translucent, with a solid outline, lifted
// this far (m) above the lowest contact point so that it does not fight the floor; the CoM's
// ground projection on it is green inside, red outside (dark, as the CoM, without a polygon).
const SUPPORT_COLOUR = 0x818cf8;
const SUPPORT_EDGE_COLOUR = 0x4338ca;
const SUPPORT_LIFT = 1e-3;
const COM_COLOUR = 0x111827;
const COM_INSIDE_COLOUR = 0x16a34a;
const COM_OUTSIDE_COLOUR = 0xdc2626;

function niceStep(x) {
  const p = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

// The nearest of 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10ⁿ: a round scale close to the wanted one.
function niceScale(x) {
  const p = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / p;
  let best = 1;
  for (const c of [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10]) if (Math.abs(Math.log(m / c)) < Math.abs(Math.log(m / best))) best = c;
  return best * p;
}

// 4 significant digits, no trailing zeros (the legend's numbers).
const short = (v) => (Math.abs(v) >= 1e5 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(1) : String(Number(v.toPrecision(3))));

// Knot lookup on a packed trajectory's time vector: index i and weight w with t in [t_i, t_{i+1}].
// An impulse knot has the time of the next knot: the lookup lands on the later one.
export function knotAt(traj, time) {
  const n = traj?.n ?? 0;
  if (!n) return { i: 0, j: 0, w: 0 };
  const t = traj.t;
  if (!t || t.length !== n) {
    const dt = traj.dt || 1;
    const s = Math.min(Math.max(time / dt, 0), n - 1);
    const i = Math.min(Math.floor(s), n - 1);
    return { i, j: Math.min(i + 1, n - 1), w: s - i };
  }
  if (time <= t[0]) return { i: 0, j: 0, w: 0 };
  if (time >= t[n - 1]) return { i: n - 1, j: n - 1, w: 0 };
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid;
  }
  const span = t[hi] - t[lo];
  return { i: lo, j: hi, w: span > 0 ? (time - t[lo]) / span : 0 };
}

// Whether WebGL runs on a software rasteriser (SwiftShader, llvmpipe): a throwaway context asks.
function softwareWebGL() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2') ?? document.createElement('canvas').getContext('webgl');
    if (!gl) return false;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return /swiftshader|llvmpipe|software|softpipe/i.test(name);
  } catch {
    return false;
  }
}

// The knot shown at a time: the nearer of the two around it (forces, impulses are per knot).
const nearestKnot = (k) => (k.w < 0.5 ? k.i : k.j);

function primitiveGeometry(visual) {
  const [a = 0, b = 0, c = 0] = visual.size ?? [];
  switch (visual.shape) {
    case 'box':
      return new THREE.BoxGeometry(Math.max(a, 1e-4), Math.max(b, 1e-4), Math.max(c, 1e-4));
    case 'sphere':
      return new THREE.SphereGeometry(Math.max(a, 1e-4), 32, 16);
    case 'cylinder': {
      // ours: [radius, length] along local z; three's CylinderGeometry runs along y.
      const g = new THREE.CylinderGeometry(Math.max(a, 1e-4), Math.max(a, 1e-4), Math.max(b, 1e-4), 32);
      g.rotateX(Math.PI / 2);
      return g;
    }
    case 'capsule': {
      // [radius, length of the cylindrical part] along local z; CapsuleGeometry runs along y.
      const g = new THREE.CapsuleGeometry(Math.max(a, 1e-4), Math.max(b, 0), 8, 24);
      g.rotateX(Math.PI / 2);
      return g;
    }
    default:
      return null;
  }
}

function visualMaterial(visual, ghost) {
  const [r = 0.7, g = 0.7, b = 0.7, a = 1] = visual.rgba ?? [];
  const colour = ghost ? new THREE.Color(ghost.colour) : new THREE.Color(r, g, b);
  if (!ghost) colour.setRGB(r, g, b, THREE.SRGBColorSpace);
  const opacity = ghost ? ghost.opacity : a;
  return new THREE.MeshStandardMaterial({
    color: colour,
    roughness: 0.55,
    metalness: 0.05,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
    // In front of a coincident robot (a replay that agrees with ours) instead of z-fighting it.
    polygonOffset: !!ghost?.front,
    polygonOffsetFactor: ghost?.front ? -1 : 0,
    polygonOffsetUnits: ghost?.front ? -4 : 0,
  });
}

// One copy of the robot: one Object3D per visual element, in the order of model.visuals. The
// primitive geometries are shared by every copy (`geometries`, owned by the scene).
class Robot {
  constructor(model, ghost, onChange, geometries) {
    this.group = new THREE.Group();
    this.group.name = ghost ? ghost.name ?? 'ghost' : 'robot';
    this.nodes = [];
    this.pending = 0;
    this.materials = [];
    model.visuals.forEach((visual, index) => {
      const node = new THREE.Group();
      node.name = `visual:${visual.name ?? index}`;
      node.userData.visualIndex = index;
      const material = visualMaterial(visual, ghost);
      this.materials.push(material);
      let geometry = geometries?.get(index);
      if (geometry === undefined) {
        geometry = primitiveGeometry(visual);
        if (geometry) geometry.userData.shared = true;
        geometries?.set(index, geometry);
      }
      if (geometry) {
        node.add(new THREE.Mesh(geometry, material));
      } else if (visual.shape === 'mesh' && visual.meshUrl) {
        const [sx = 1, sy = 1, sz = 1] = visual.size ?? [];
        node.scale.set(sx || 1, sy || 1, sz || 1);
        this.pending++;
        loadMesh(visual.meshUrl, visual.mesh ?? visual.filename)
          .then((object) => {
            const copy = object.clone(true);
            copy.traverse((o) => {
              if (o.isMesh) o.material = material;
            });
            node.add(copy);
          })
          .catch((err) => {
            // A missing mesh is drawn as a small box, and said once.
            node.add(new THREE.Mesh(new THREE.BoxGeometry(0.05, 0.05, 0.05), material));
            node.userData.meshError = String(err.message ?? err);
            if (!ghost) console.warn(`mesh of visual '${visual.name}' not loaded: ${node.userData.meshError}`);
          })
          .finally(() => {
            this.pending--;
            onChange();
          });
      } else {
        node.add(new THREE.Mesh(new THREE.BoxGeometry(0.02, 0.02, 0.02), material));
        node.userData.unknownShape = visual.shape;
      }
      this.nodes.push(node);
      this.group.add(node);
    });
    this._qa = new THREE.Quaternion();
    this._qb = new THREE.Quaternion();
  }

  setColour(colour, opacity) {
    for (const m of this.materials) {
      m.color.setHex(colour);
      m.opacity = opacity;
    }
  }

  // Pose at knot lookup k ({i, j, w}) of a packed trajectory.
  pose(traj, k) {
    const n = traj?.n ?? 0;
    if (!n || k.i >= n) {
      this.group.visible = false;
      return;
    }
    this.group.visible = true;
    const P = traj.placements;
    const E = traj.E;
    const w = k.w;
    const j = Math.min(k.j, n - 1);
    for (let e = 0; e < this.nodes.length && e < E; e++) {
      const a = (k.i * E + e) * 7;
      const b = (j * E + e) * 7;
      if (!Number.isFinite(P[a])) continue;
      const node = this.nodes[e];
      node.position.set(P[a] + (P[b] - P[a]) * w, P[a + 1] + (P[b + 1] - P[a + 1]) * w, P[a + 2] + (P[b + 2] - P[a + 2]) * w);
      this._qa.set(P[a + 3], P[a + 4], P[a + 5], P[a + 6]).normalize();
      if (w > 0 && b !== a) {
        this._qb.set(P[b + 3], P[b + 4], P[b + 5], P[b + 6]).normalize();
        node.quaternion.slerpQuaternions(this._qa, this._qb, w);
      } else {
        node.quaternion.copy(this._qa);
      }
    }
  }

  // Pose from one placement per visual element ([x, y, z, qx, qy, qz, qw] each): a posture goal.
  poseStatic(placements) {
    this.group.visible = true;
    placements.forEach((p, e) => {
      const node = this.nodes[e];
      if (!node || !Array.isArray(p)) return;
      node.position.set(p[0], p[1], p[2]);
      node.quaternion.set(p[3], p[4], p[5], p[6]).normalize();
    });
  }

  drawnPerVisual() {
    return this.nodes.map((node) => {
      let meshes = 0;
      node.traverse((o) => {
        if (o.isMesh) meshes++;
      });
      return meshes > 0 ? 1 : 0;
    });
  }

  dispose() {
    // Loaded mesh geometries (the mesh cache) and primitives (the scene's) are shared.
    this.group.traverse((o) => {
      if (o.isMesh && !o.geometry.userData.shared) o.geometry.dispose();
    });
    for (const m of this.materials) m.dispose();
    this.group.removeFromParent();
  }
}

// The convex hull of points [x, y], counter-clockwise (Andrew's monotone chain, as the
// com_in_support check builds it): repeated and collinear points dropped (collinear ones leave
// the two ends), one or two distinct points returned as they are.
function convexHull(points) {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]).filter((q, i, a) => i === 0 || q[0] !== a[i - 1][0] || q[1] !== a[i - 1][1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const h = [];
  // the lower chain left to right, then the upper one right to left
  for (const pass of [p, [...p].reverse()]) {
    const start = h.length;
    for (const q of pass) {
      while (h.length >= start + 2 && cross(h[h.length - 2], h[h.length - 1], q) <= 0) h.pop();
      h.push(q);
    }
    h.pop(); // each chain's last point starts the other one
  }
  return h;
}

// How far (m) the point (x, y) is inside a counter-clockwise convex polygon: the smallest signed
// distance to its edges' lines, negative outside (com_in_support's margin).
function insideMargin(hull, x, y) {
  let m = Infinity;
  hull.forEach((a, i) => {
    const b = hull[(i + 1) % hull.length];
    const ex = b[0] - a[0];
    const ey = b[1] - a[1];
    m = Math.min(m, (ex * (y - a[1]) - ey * (x - a[0])) / Math.hypot(ex, ey));
  });
  return m;
}

// Write `count` xyz points into an object's position attribute (by `write(array)`), replacing its
// geometry only when the buffer is too small (a knot's polygon is redrawn every frame of playback).
function setPoints(object, count, write) {
  let attr = object.geometry.getAttribute('position');
  if (!attr || attr.count < count) {
    object.geometry.dispose();
    object.geometry = new THREE.BufferGeometry();
    attr = new THREE.BufferAttribute(new Float32Array(3 * Math.max(8, 2 * count)), 3);
    attr.setUsage(THREE.DynamicDrawUsage);
    object.geometry.setAttribute('position', attr);
  }
  write(attr.array);
  attr.needsUpdate = true;
  object.geometry.setDrawRange(0, count);
}

// A trail: a line through at most MAX_TRAIL_POINTS knots of a frame's path.
function trailGeometry(line, pts, n) {
  const idx = strideIndices(n, MAX_TRAIL_POINTS);
  const flat = new Float32Array(idx.length * 3);
  let m = 0;
  for (const i of idx) {
    const x = pts[3 * i];
    if (!Number.isFinite(x)) continue;
    flat[3 * m] = x;
    flat[3 * m + 1] = pts[3 * i + 1];
    flat[3 * m + 2] = pts[3 * i + 2];
    m++;
  }
  line.geometry.dispose();
  line.geometry = new THREE.BufferGeometry();
  line.geometry.setAttribute('position', new THREE.BufferAttribute(flat.subarray(0, 3 * m), 3));
  return m;
}

function lerpPoint(arr, k, out) {
  const a = 3 * k.i;
  const b = 3 * k.j;
  if (!Number.isFinite(arr[a])) return false;
  const w = Number.isFinite(arr[b]) ? k.w : 0;
  out.set(arr[a] + (arr[b] - arr[a]) * w, arr[a + 1] + (arr[b + 1] - arr[a + 1]) * w, arr[a + 2] + (arr[b + 2] - arr[a + 2]) * w);
  return true;
}

// An arrow pool: solid arrows (a shaft and a head), reused knot after knot (none created per knot
// once the pool is full), drawn over the robot (no depth test) so that a force at a foot is not
// hidden inside the leg.
const SHAFT = new THREE.CylinderGeometry(1, 1, 1, 10);
SHAFT.translate(0, 0.5, 0); // from the origin along +y
SHAFT.userData.shared = true;
const HEAD = new THREE.ConeGeometry(1, 1, 14);
HEAD.translate(0, -0.5, 0); // apex at the origin, base below
HEAD.userData.shared = true;
const RING = new THREE.TorusGeometry(1, 0.18, 8, 24);
RING.userData.shared = true;
const UP = new THREE.Vector3(0, 1, 0);

class ArrowPool {
  constructor(parent, colour, name, ring = false) {
    this.parent = parent;
    this.colour = colour;
    this.name = name;
    this.ring = ring;
    this.items = [];
    this.used = 0;
    this.lengths = [];
    this.material = new THREE.MeshBasicMaterial({ color: colour, depthTest: false, transparent: true, opacity: 0.95 });
  }

  begin() {
    this.used = 0;
    this.lengths = [];
  }

  add(position, vector, length, extent) {
    let item = this.items[this.used];
    if (!item) {
      const group = new THREE.Group();
      group.name = this.name;
      const shaft = new THREE.Mesh(SHAFT, this.material);
      const head = new THREE.Mesh(HEAD, this.material);
      for (const m of [shaft, head]) m.renderOrder = 20;
      group.add(shaft, head);
      let ring = null;
      if (this.ring) {
        ring = new THREE.Mesh(RING, this.material);
        ring.renderOrder = 20;
        ring.name = `${this.name}-ring`;
        ring.rotation.x = Math.PI / 2; // across the arrow (the arrow runs along the group's +y)
        group.add(ring);
      }
      this.parent.add(group);
      item = { group, shaft, head, ring };
      this.items.push(item);
    }
    const dir = this._dir ?? (this._dir = new THREE.Vector3());
    dir.set(vector[0], vector[1], vector[2]).normalize();
    const { group, shaft, head, ring } = item;
    group.position.set(position[0], position[1], position[2]);
    group.quaternion.setFromUnitVectors(UP, dir);
    const h = Math.min(0.35 * length, 0.07 * extent);
    const r = Math.max(0.005 * extent, 1e-4);
    shaft.scale.set(r, Math.max(length - h, 1e-6), r);
    head.position.set(0, length, 0);
    head.scale.set(Math.max(0.45 * h, 1.5 * r), h, Math.max(0.45 * h, 1.5 * r));
    if (ring) ring.scale.setScalar(0.035 * extent);
    group.visible = true;
    this.lengths.push(length);
    this.used++;
  }

  end() {
    for (let i = this.used; i < this.items.length; i++) this.items[i].group.visible = false;
  }

  clear() {
    for (const { group } of this.items) group.removeFromParent();
    this.material.dispose();
    this.items = [];
    this.used = 0;
    this.lengths = [];
  }
}

export class SceneView {
  constructor(container) {
    this.container = container;
    // Software WebGL (SwiftShader: no GPU, e.g. a VM or headless Chromium) draws every pixel on
    // the CPU, and the compositor reads each frame back: no multisampling there.
    this.software = softwareWebGL();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software, alpha: false });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    this.renderer.domElement.id = 'view-canvas';
    this.renderer.domElement.dataset.testid = 'view-canvas';
    container.prepend(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf3f4f6);
    const hemi = new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.0);
    hemi.position.set(0, 0, 1);
    this.scene.add(hemi);
    this.sun = new THREE.DirectionalLight(0xffffff, 1.8);
    this.sun.position.set(2, -3, 5);
    this.scene.add(this.sun);

    this.world = new THREE.Group(); // everything that depends on the model
    this.scene.add(this.world);

    this.model = null;
    this.robot = null;
    this.geometries = new Map(); // visual index → shared primitive geometry (or null)
    this.ghosts = []; // {robot, traj, colour}
    this.replay = null; // the Box2D replay: {robot, traj, forces, anchors}
    this.previous = null; // the previous run's solution: {robot, traj, label, trails}
    this.compare = null; // compare mode: session B's robot {robot, traj, label, trails}
    this.goalList = [];
    this.traj = null;
    this.time = 0;
    this.options = { forces: true, com: true, trails: true, ghosts: true, goals: true, previous: true };
    this.scales = null; // fixed per session: {force, impulse, source}
    this.needsRender = true;
    this.frames = 0;
    this.onFirstModelDrawn = null;
    this._firstDrawPending = false;
    this._v = new THREE.Vector3();
    this._w = new THREE.Vector3();

    // The legend (arrow scales, goals, the support polygon, the previous run) and the goals' hover names.
    this.legend = document.createElement('div');
    this.legend.id = 'view-legend';
    this.legend.dataset.testid = 'view-legend';
    this.legend.hidden = true;
    container.append(this.legend);
    this.tooltip = document.createElement('div');
    this.tooltip.id = 'view-tooltip';
    this.tooltip.hidden = true;
    container.append(this.tooltip);
    this._raycaster = new THREE.Raycaster();
    this.renderer.domElement.addEventListener('pointermove', (e) => this._hover(e));
    this.renderer.domElement.addEventListener('pointerleave', () => (this.tooltip.hidden = true));

    this._setCamera(false);
    this._warmUp();
    this._resizeObserver = new ResizeObserver(() => this.resize());
    this._resizeObserver.observe(container);
    this.resize();
  }

  // Compile the shader programs the robot and overlays use while the first model is still on
  // its way (software WebGL compiles slowly); three caches programs by material parameters.
  _warmUp() {
    const warm = new THREE.Scene();
    warm.add(...this.scene.children.filter((o) => o.isLight).map((l) => l.clone()));
    const geo = new THREE.BoxGeometry(0.1, 0.1, 0.1);
    warm.add(
      new THREE.Mesh(geo, new THREE.MeshStandardMaterial({ roughness: 0.55, metalness: 0.05 })),
      new THREE.Mesh(geo, new THREE.MeshStandardMaterial({ transparent: true, opacity: 0.3, depthWrite: false })),
      new THREE.Mesh(geo, new THREE.MeshBasicMaterial()),
      new THREE.GridHelper(1, 2),
      new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial()),
      new THREE.Line(new THREE.BufferGeometry(), new THREE.LineDashedMaterial()),
    );
    const done = () => warm.traverse((o) => o.geometry?.dispose?.());
    const parallel = !!this.renderer.getContext().getExtension('KHR_parallel_shader_compile');
    if (parallel && this.renderer.compileAsync) {
      this.renderer.compileAsync(warm, this.camera, this.scene).then(done, done);
    } else {
      this.renderer.compile(warm, this.camera, this.scene);
      done();
    }
  }

  _setCamera(planar) {
    this.controls?.dispose();
    const aspect = this._aspect();
    this.camera = planar
      ? new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 1000)
      : new THREE.PerspectiveCamera(40, aspect, 0.01, 1000);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.enableRotate = !planar;
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.requestRender());
    this.controls.addEventListener('start', () => (this.userMoved = true));
  }

  // Frame a box: orthographic x–z for planar models, an oblique perspective view otherwise.
  fitView(box) {
    const centre = box.getCenter(new THREE.Vector3());
    const ext = box.getSize(new THREE.Vector3());
    const extent = Math.max(ext.x, ext.y, ext.z, 0.3);
    if (this.camera.isOrthographicCamera) {
      // The camera looks along +y, so x runs right and z up.
      const margin = 0.6;
      this._orthoHalf = { x: Math.max(ext.x, 0.3) * margin + 0.1 * extent, z: Math.max(ext.z, 0.3) * margin + 0.1 * extent };
      this.camera.position.set(centre.x, centre.y - 10 * extent - 5, centre.z);
      this.camera.zoom = 1;
      this.camera.far = 40 * extent + 20;
    } else {
      this._orthoHalf = null;
      const dist = (0.6 * extent) / Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2)) + 0.3 * extent;
      const dir = new THREE.Vector3(0.55, -1.0, 0.5).normalize();
      this.camera.position.copy(centre).addScaledVector(dir, dist);
      this.camera.near = Math.max(extent / 1000, 0.001);
      this.camera.far = dist * 50 + 100;
    }
    this.controls.target.copy(centre);
    this.camera.lookAt(centre);
    this._updateProjection();
    this.controls.update();
    this.sun.position.set(centre.x + 2 * extent, centre.y - 3 * extent, centre.z + 5 * extent);
    this.framedBox = box.clone();
    this.requestRender();
  }

  // The box of the model's bounds and everything a trajectory draws (placements, frames, CoM),
  // and the goals' targets (a target off the screen is no help).
  contentBox(traj = this.traj) {
    const box = this.modelBox ? this.modelBox.clone() : new THREE.Box3();
    const lo = [box.min.x, box.min.y, box.min.z];
    const hi = [box.max.x, box.max.y, box.max.z];
    const add = (arr, o) => {
      const x = arr[o];
      const y = arr[o + 1];
      const z = arr[o + 2];
      if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) return;
      if (x < lo[0]) lo[0] = x;
      if (y < lo[1]) lo[1] = y;
      if (z < lo[2]) lo[2] = z;
      if (x > hi[0]) hi[0] = x;
      if (y > hi[1]) hi[1] = y;
      if (z > hi[2]) hi[2] = z;
    };
    for (const tr of [traj, this.compare?.traj]) {
      if (!tr?.packed) continue;
      const P = tr.placements;
      for (let o = 0; o < P.length; o += 7) add(P, o);
      for (const pts of Object.values(tr.frames)) for (let o = 0; o < pts.length; o += 3) add(pts, o);
      if (tr.com) for (let o = 0; o < tr.com.length; o += 3) add(tr.com, o);
    }
    for (const g of this.goalList ?? []) {
      if (Array.isArray(g.position)) add(g.position, 0);
      for (const p of g.placements ?? []) add(p, 0);
    }
    if (lo[0] > hi[0]) return box;
    box.min.set(lo[0], lo[1], lo[2]);
    box.max.set(hi[0], hi[1], hi[2]);
    return box;
  }

  // Reframe when the shown trajectory leaves the framed box, unless the learner moved the camera.
  _autoFit() {
    if (this.userMoved || !this.framedBox) return;
    const box = this.contentBox();
    const size = Math.max(...this.framedBox.getSize(new THREE.Vector3()).toArray(), 0.3);
    const slack = this.framedBox.clone().expandByScalar(0.05 * size);
    if (!slack.containsBox(box)) this.fitView(box.union(this.framedBox));
  }

  resetView() {
    this.userMoved = false;
    if (this.modelBox) this.fitView(this.contentBox());
  }

  _aspect() {
    const w = this.container.clientWidth || 1;
    const h = this.container.clientHeight || 1;
    return w / h;
  }

  resize() {
    const w = Math.max(this.container.clientWidth, 1);
    const h = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this._updateProjection();
    this.requestRender();
  }

  _updateProjection() {
    const aspect = this._aspect();
    if (this.camera.isOrthographicCamera) {
      const half = this._orthoHalf ?? 1;
      const halfH = Math.max(half.z ?? 1, (half.x ?? 1) / aspect);
      this.camera.left = -halfH * aspect;
      this.camera.right = halfH * aspect;
      this.camera.top = halfH;
      this.camera.bottom = -halfH;
    } else {
      this.camera.aspect = aspect;
    }
    this.camera.updateProjectionMatrix();
  }

  // A render at the next frame (interaction, playback, resizing).
  requestRender() {
    this.needsRender = true;
  }

  setModel(model) {
    this.clear();
    this.model = model;
    const box = new THREE.Box3(
      new THREE.Vector3(...(model.bounds?.min ?? [-1, -1, -1])),
      new THREE.Vector3(...(model.bounds?.max ?? [1, 1, 1])),
    );
    const bmin = box.min;
    const ext = box.getSize(new THREE.Vector3());
    const extent = Math.max(ext.x, ext.y, ext.z, 0.3);
    this.extent = extent;
    this.robotSize = Math.max(ext.x, ext.y, ext.z, 1e-3);
    this.hasContacts = !!(model.contacts?.length || model.phases?.some((ph) => ph.contacts?.length));
    this.groundZ = this.hasContacts ? 0 : Math.min(0, bmin.z) - 0.05 * extent;
    this.modelBox = box;
    this.userMoved = false;
    this._setCamera(!!model.planar);
    this.fitView(box);
    const centre = box.getCenter(new THREE.Vector3());

    // Ground grid in the x–y plane (GridHelper lies in x–z: turn it about x).
    const cell = niceStep(Math.max(extent, 1) / 6);
    const size = Math.max(cell * 40, niceStep(extent * 4));
    const divisions = Math.round(size / cell);
    const grid = new THREE.GridHelper(size, divisions, 0x9ca3af, 0xd1d5db);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(Math.round(centre.x / cell) * cell, Math.round(centre.y / cell) * cell, this.groundZ);
    grid.name = 'ground';
    this.world.add(grid);
    const axes = new THREE.AxesHelper(Math.min(0.15 * extent, 0.3));
    axes.position.set(0, 0, this.groundZ + 1e-4);
    axes.name = 'axes';
    this.world.add(axes);
    if (this.hasContacts && !model.planar) {
      // The floor the contacts stand on: a tinted, slightly transparent plane under the grid.
      const floor = new THREE.Mesh(
        new THREE.PlaneGeometry(size, size),
        new THREE.MeshBasicMaterial({ color: 0x94a3b8, transparent: true, opacity: 0.3, depthWrite: false, side: THREE.DoubleSide }),
      );
      floor.position.set(grid.position.x, grid.position.y, this.groundZ - 1e-3 * extent);
      floor.renderOrder = -1;
      floor.name = 'floor';
      this.world.add(floor);
    }

    if (model.planar) {
      // A backdrop grid in the x–z plane behind the robot gives the planar view a scale.
      const back = new THREE.GridHelper(size, divisions, 0xe5e7eb, 0xe5e7eb);
      back.position.set(grid.position.x, box.max.y + extent, this.groundZ + size / 2); // in x–z already
      back.name = 'backdrop';
      this.world.add(back);
      // Seen edge-on the ground grid is a hairline: a band under z = ground shows the floor (a
      // darker, deeper one with a ground line when the problem has contacts).
      const depth = Math.max((this.hasContacts ? 0.08 : 0.04) * extent, 0.01);
      const slab = new THREE.Mesh(
        new THREE.BoxGeometry(size, 0.01, depth),
        new THREE.MeshBasicMaterial({ color: this.hasContacts ? 0xa8b4c4 : 0xcbd5e1 }),
      );
      slab.position.set(grid.position.x, box.max.y + 0.5 * extent, this.groundZ - depth / 2);
      slab.name = 'floor';
      this.world.add(slab);
      if (this.hasContacts) {
        const y = box.max.y + 0.4 * extent;
        const line = new THREE.Line(
          new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(grid.position.x - size / 2, y, this.groundZ), new THREE.Vector3(grid.position.x + size / 2, y, this.groundZ)]),
          new THREE.LineBasicMaterial({ color: 0x334155 }),
        );
        line.name = 'ground-line';
        this.world.add(line);
      }
    }

    this.robot = new Robot(model, null, () => this.requestRender(), this.geometries);
    this.world.add(this.robot.group);

    this._buildOverlays(model);
    this.scales = { force: null, forcePer: null, impulse: null, impulsePer: null, weight: null, source: null };
    const mass = Number(model.mass ?? model.totalMass);
    if (mass > 0) this._setWeight(mass * G, 'mass');
    this.setGoals(model.goals ?? []);
    this._firstDrawPending = true;
    this._renderLegend();
    this.requestRender();
  }

  _buildOverlays(model) {
    const r = 0.025 * this.extent;
    // Centre of mass: a ball and its drop line to the ground.
    this.com = new THREE.Group();
    this.com.name = 'com';
    const comBall = new THREE.Mesh(
      new THREE.SphereGeometry(r, 16, 8),
      new THREE.MeshBasicMaterial({ color: 0x111827, depthTest: false, transparent: true, opacity: 0.85 }),
    );
    comBall.renderOrder = 10;
    this.comBall = comBall;
    const lineGeo = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
    this.comLine = new THREE.Line(lineGeo, new THREE.LineDashedMaterial({ color: 0x111827, dashSize: r, gapSize: r }));
    this.com.add(comBall, this.comLine);
    this.world.add(this.com);
    // 3D models: the CoM's path through the knots. With contacts also the support polygon of the
    // shown knot, the CoM's ground projection on it and that projection's path. All in the `com`
    // group: the CoM option shows and hides them together. A planar view keeps the ball and its
    // drop line (its ground is a line: no polygon).
    this.drawComPath = !model.planar;
    this.drawSupport = !model.planar && this.hasContacts;
    this.comPath = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: COM_COLOUR, transparent: true, opacity: 0.7 }));
    this.comPath.name = 'com-path';
    this.comGroundPath = new THREE.Line(
      new THREE.BufferGeometry(),
      new THREE.LineDashedMaterial({ color: COM_COLOUR, dashSize: r, gapSize: 0.6 * r, transparent: true, opacity: 0.5 }),
    );
    this.comGroundPath.name = 'com-ground-path';
    this.supportFill = new THREE.Mesh(
      new THREE.BufferGeometry(),
      new THREE.MeshBasicMaterial({ color: SUPPORT_COLOUR, transparent: true, opacity: 0.3, depthWrite: false, side: THREE.DoubleSide }),
    );
    this.supportFill.name = 'support-polygon';
    this.supportEdge = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: SUPPORT_EDGE_COLOUR }));
    this.supportEdge.name = 'support-outline';
    // rewritten at every knot: no bounding sphere to keep up to date
    this.supportFill.frustumCulled = false;
    this.supportEdge.frustumCulled = false;
    this.comGround = new THREE.Mesh(new THREE.CircleGeometry(0.8 * r, 24), new THREE.MeshBasicMaterial({ color: COM_COLOUR, side: THREE.DoubleSide }));
    this.comGround.name = 'com-ground';
    this.comGround.renderOrder = 2;
    for (const o of [this.comPath, this.comGroundPath, this.supportFill, this.supportEdge, this.comGround]) o.visible = false;
    this.com.add(this.comPath, this.comGroundPath, this.supportFill, this.supportEdge, this.comGround);
    this.comPathPoints = 0;
    this.support = null;

    // Frame trails: the path of each output frame (at most MAX_TRAIL_POINTS knots of it), and a
    // dot at the shown knot.
    this.trails = new Map();
    (model.frames ?? []).forEach((name, i) => {
      const colour = FRAME_COLOURS[i % FRAME_COLOURS.length];
      const line = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: colour }));
      const dot = new THREE.Mesh(new THREE.SphereGeometry(r * 0.6, 12, 6), new THREE.MeshBasicMaterial({ color: colour }));
      line.name = `trail:${name}`;
      this.world.add(line, dot);
      this.trails.set(name, { line, dot, points: 0 });
    });

    this.arrowGroup = new THREE.Group();
    this.arrowGroup.name = 'forces';
    this.world.add(this.arrowGroup);
    this.forceArrows = new ArrowPool(this.arrowGroup, FORCE_COLOUR, 'force');
    this.impulseArrows = new ArrowPool(this.arrowGroup, IMPULSE_COLOUR, 'impulse', true);
    this._frictionOf(model.phases);
    this.cones = [];
    this.replayArrowGroup = new THREE.Group();
    this.replayArrowGroup.name = 'box2d-forces';
    this.world.add(this.replayArrowGroup);
    this.replayArrows = new ArrowPool(this.replayArrowGroup, REPLAY_FORCE_COLOUR, 'box2d-force');
    this.goalGroup = new THREE.Group();
    this.goalGroup.name = 'goals';
    this.world.add(this.goalGroup);
  }

  clear() {
    this.robot?.dispose();
    this.robot = null;
    this.setGhosts([]);
    this.setReplay(null);
    this.setPrevious(null);
    this.setCompare(null);
    this._clearGoals();
    this.forceArrows?.clear();
    this.impulseArrows?.clear();
    this.replayArrows?.clear();
    for (const child of [...this.world.children]) {
      child.traverse((o) => {
        if (!o.geometry?.userData?.shared) o.geometry?.dispose?.();
        if (o.material) [].concat(o.material).forEach((m) => m.dispose());
      });
      this.world.remove(child);
    }
    for (const g of this.geometries.values()) g?.dispose();
    this.geometries.clear();
    this.trails = new Map();
    this.cones = [];
    this.friction = new Map();
    this.shownForces = null;
    this.traj = null;
    this.model = null;
    this.scales = null;
    this.modelBox = null;
    this.framedBox = null;
    this.goalList = [];
    this.goalsKey = '';
    this.goalsKnot = null;
    this.impulseKnots = [];
    this.support = null;
    this.comPathPoints = 0;
    this.legend.hidden = true;
    this.tooltip.hidden = true;
    this.needsRender = true; // draw the empty world, not the last robot
  }

  // The arrow scales are fixed for the session: the robot's weight m·g (the model's mass when it
  // has one, else the total contact force of the first trajectory with forces) is drawn
  // WEIGHT_FRACTION of the robot's size, rounded to 1, 2 or 5 × 10ⁿ newtons per metre; impulses
  // at m·(1 m/s) per the same length, in N·s per metre.
  _setWeight(weight, source) {
    if (!(weight > 0) || !Number.isFinite(weight)) return;
    const per = niceScale(weight / (WEIGHT_FRACTION * this.robotSize));
    Object.assign(this.scales, { weight, source, forcePer: per, force: 1 / per });
  }

  // The knots of each phase of model.phases (a knot index range [start, end)), counting the impulse
  // knot a touch-down inserts between two phases (as the backward inspector does).
  _phaseRanges() {
    const impulse = new Set(this.impulseKnots);
    this.phaseRange = [];
    let idx = 0;
    (this.model?.phases ?? []).forEach((ph, p) => {
      if (p > 0 && impulse.has(idx)) idx++;
      this.phaseRange.push([idx, idx + (ph.knots ?? 0)]);
      idx += ph.knots ?? 0;
    });
  }

  // Friction coefficients by contact frame (phases[i].friction): a cone of half-angle atan μ about
  // +z is drawn at each such contact beside its force.
  _frictionOf(phases) {
    this.friction = new Map();
    for (const ph of phases ?? []) for (const [f, mu] of Object.entries(ph.friction ?? {})) this.friction.set(f, mu);
  }

  // The phases of the latest `initial` event (sandbox/API.md: a parameter can change the gait and
  // the friction coefficients): they replace the model's (this.model is the viewer's model object,
  // which main.js updates too), and the cones, the phase ranges and the goals follow.
  setPhases(phases) {
    if (!this.model || !Array.isArray(phases)) return;
    this.model.phases = phases;
    this._frictionOf(phases);
    this._phaseRanges();
    this._apply(false);
  }

  // The robot's weight from a trajectory with contact forces: Newton on the whole robot,
  // Σf = m (a_com − g), at every knot with forces (a_com the CoM's second difference, which is
  // the knot's acceleration for the semi-implicit Euler rollout); the median of the knots' m.
  // Without a CoM, the largest total contact force (≈ m·g when standing).
  _weightOf(traj) {
    const n = traj.n;
    const c = traj.com;
    const t = traj.t;
    const masses = [];
    let largest = 0;
    for (let k = 0; k < n; k++) {
      let fx = 0;
      let fy = 0;
      let fz = 0;
      let any = false;
      for (const e of traj.contacts[k]) {
        if (!e.force) continue;
        fx += e.force[0];
        fy += e.force[1];
        fz += e.force[2];
        any = true;
      }
      if (!any) continue;
      const F = Math.hypot(fx, fy, fz);
      if (Number.isFinite(F)) largest = Math.max(largest, F);
      if (!c || k === 0 || k === n - 1) continue;
      const h1 = t[k] - t[k - 1];
      const h2 = t[k + 1] - t[k];
      if (!(h1 > 0 && h2 > 0)) continue;
      const acc = (j) => (2 * ((c[3 * (k + 1) + j] - c[3 * k + j]) / h2 - (c[3 * k + j] - c[3 * (k - 1) + j]) / h1)) / (h1 + h2);
      const A = Math.hypot(acc(0), acc(1), acc(2) + G);
      if (A > 0.1 * G && Number.isFinite(A) && F > 0) masses.push(F / A);
    }
    if (masses.length >= 3) {
      masses.sort((a, b) => a - b);
      return { weight: masses[masses.length >> 1] * G, source: 'com' };
    }
    return largest > 0 ? { weight: largest, source: 'trajectory' } : null;
  }

  _deriveScales(traj) {
    if (!this.scales || !traj?.hasContacts) return;
    if (!this.scales.force) {
      const w = this._weightOf(traj);
      if (w) this._setWeight(w.weight, w.source);
    }
    // Impulses: the first trajectory whose touch-down impulses are not negligible (above
    // m·(1 cm/s), or any when the weight is unknown) fixes their scale: its largest total impulse
    // at a knot is drawn IMPULSE_FRACTION of the robot's size.
    if (!this.scales.impulse) {
      let jmax = 0;
      for (const knot of traj.contacts) {
        let jx = 0;
        let jy = 0;
        let jz = 0;
        for (const c of knot) {
          if (!c.impulse) continue;
          jx += c.impulse[0];
          jy += c.impulse[1];
          jz += c.impulse[2];
        }
        const J = Math.hypot(jx, jy, jz);
        if (Number.isFinite(J)) jmax = Math.max(jmax, J);
      }
      const floor = this.scales.weight ? (this.scales.weight / G) * 0.01 : 0;
      if (jmax > floor && jmax > 0) {
        const per = niceScale(jmax / (IMPULSE_FRACTION * this.robotSize));
        Object.assign(this.scales, { impulsePer: per, impulse: 1 / per, impulseReference: jmax });
      }
    }
  }

  setTrajectory(traj) {
    this.traj = traj ?? null;
    if (!this.model) return;
    const n = traj?.n ?? 0;
    for (const [name, trail] of this.trails) {
      const pts = traj?.frames?.[name];
      trail.points = pts ? trailGeometry(trail.line, pts, n) : trailGeometry(trail.line, new Float32Array(0), 0);
    }
    // The CoM's path (3D models) and, with contacts, its ground projection on the plane the
    // trajectory's lowest contact point gives (the polygons' plane on flat ground).
    const com = traj?.com ?? null;
    this.comPathPoints = this.drawComPath && com ? trailGeometry(this.comPath, com, n) : 0;
    if (this.drawSupport) {
      let zmin = Infinity;
      for (const knot of traj?.contacts ?? []) for (const c of knot) if (c.force && Number.isFinite(c.position?.[2])) zmin = Math.min(zmin, c.position[2]);
      this.groundPlaneZ = (Number.isFinite(zmin) ? zmin : this.groundZ) + SUPPORT_LIFT;
      const m = com ? trailGeometry(this.comGroundPath, com, n) : trailGeometry(this.comGroundPath, new Float32Array(0), 0);
      const a = this.comGroundPath.geometry.attributes.position.array;
      for (let i = 0; i < m; i++) a[3 * i + 2] = this.groundPlaneZ;
      this.comGroundPath.computeLineDistances();
    }
    // Impulse knots (a contact entry with `impulse`): drawn around their time.
    this.impulseKnots = [];
    if (traj?.hasContacts) {
      traj.contacts.forEach((knot, k) => {
        if (knot.some((c) => c.impulse)) this.impulseKnots.push(k);
      });
    }
    this._phaseRanges();
    this._deriveScales(traj);
    const legendKey = `${this.scales?.forcePer}|${this.scales?.impulsePer}|${this.impulseKnots.length > 0}`;
    if (legendKey !== this.legendKey) {
      this.legendKey = legendKey;
      this._renderLegend();
    }
    this._autoFit();
    this._apply(false);
  }

  // ghosts: [{trajectory, colour?, opacity?, label?}]; robots are kept and recoloured.
  setGhosts(list) {
    const wanted = this.model ? list.filter((g) => g?.trajectory?.n) : [];
    while (this.ghosts.length > wanted.length) this.ghosts.pop().robot.dispose();
    wanted.forEach((g, i) => {
      const colour = g.colour ?? GHOST_COLOURS[i % GHOST_COLOURS.length];
      const opacity = g.opacity ?? 0.28;
      let slot = this.ghosts[i];
      if (!slot) {
        const robot = new Robot(this.model, { colour, opacity }, () => this.requestRender(), this.geometries);
        slot = { robot, colour };
        this.ghosts[i] = slot;
        this.world.add(robot.group);
      }
      slot.robot.setColour(colour, opacity);
      slot.colour = colour;
      slot.traj = g.trajectory;
      slot.label = g.label ?? '';
    });
    this._apply(false);
  }

  // The Box2D replay (or null): {trajectory, forces, reference}. `trajectory` is Box2D's states at
  // the knots posed by our kinematics; `forces[k]` Box2D's contacts that touched over running knot k
  // ({frame, force}, without a position); `reference` our trajectory of the same iterate, which
  // places a contact frame on a body when the replay's `frames` do not have it.
  setReplay(replay) {
    const traj = this.model && replay?.trajectory?.n ? replay.trajectory : null;
    if (!traj) {
      this.replay?.robot.dispose();
      this.replay = null;
      this._apply();
      return;
    }
    if (!this.replay) {
      const robot = new Robot(this.model, { colour: REPLAY_COLOUR, opacity: REPLAY_OPACITY, front: true, name: 'box2d' }, () => this.requestRender(), this.geometries);
      this.replay = { robot };
      this.world.add(robot.group);
    }
    const forces = replay.forces ?? [];
    this.replay.traj = traj;
    this.replay.forces = forces;
    this.replay.anchors = this._contactAnchors(traj, forces, replay.reference);
    let fmax = 0;
    for (const knot of forces) for (const c of knot) fmax = Math.max(fmax, Math.hypot(...c.force));
    this.replay.forceScale = fmax > 0 && Number.isFinite(fmax) ? (0.35 * this.extent) / fmax : null;
    this._apply(false);
  }

  // Where each contact frame of the replay's forces is, per knot: the replay's own output frame
  // when it is one; otherwise the frame rides on the visual element nearest to it in our
  // trajectory (at the first knot our contact forces name it), at that element's constant offset.
  _contactAnchors(traj, forces, reference) {
    const anchors = new Map();
    const names = new Set();
    for (const knot of forces) for (const c of knot) names.add(c.frame);
    for (const name of names) {
      if (traj.frames?.[name]?.length) {
        anchors.set(name, { frame: name });
        continue;
      }
      const k = (reference?.contacts ?? []).findIndex((knot) => knot.some((c) => c.frame === name));
      if (k < 0 || !reference?.placements) continue;
      const P = reference.placements;
      const E = reference.E;
      const p = new THREE.Vector3(...reference.contacts[k].find((c) => c.frame === name).position);
      let best = -1;
      let bestDistance = Infinity;
      for (let e = 0; e < E; e++) {
        const o = (k * E + e) * 7;
        const d = p.distanceTo(this._v.set(P[o], P[o + 1], P[o + 2]));
        if (d < bestDistance) {
          best = e;
          bestDistance = d;
        }
      }
      if (best < 0) continue;
      const o = (k * E + best) * 7;
      const q = new THREE.Quaternion(P[o + 3], P[o + 4], P[o + 5], P[o + 6]).normalize();
      const local = p.sub(new THREE.Vector3(P[o], P[o + 1], P[o + 2])).applyQuaternion(q.invert());
      anchors.set(name, { visual: best, local });
    }
    return anchors;
  }

  // The previous run's solution (or null): {trajectory, label}; a grey ghost at the same time as
  // our robot, and grey trails of its frames.
  setPrevious(prev) {
    const traj = this.model && prev?.trajectory?.n ? prev.trajectory : null;
    if (!traj) {
      if (this.previous) {
        this.previous.robot.dispose();
        for (const line of this.previous.trails) {
          line.removeFromParent();
          line.geometry.dispose();
          line.material.dispose();
        }
      }
      this.previous = null;
      this._renderLegend();
      this._apply();
      return;
    }
    if (!this.previous) {
      const robot = new Robot(this.model, { colour: PREVIOUS_COLOUR, opacity: PREVIOUS_OPACITY, name: 'previous' }, () => this.requestRender(), this.geometries);
      this.world.add(robot.group);
      this.previous = { robot, trails: [] };
    }
    for (const line of this.previous.trails) {
      line.removeFromParent();
      line.geometry.dispose();
      line.material.dispose();
    }
    this.previous.trails = [];
    for (const [name, pts] of Object.entries(traj.frames)) {
      const line = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineDashedMaterial({ color: PREVIOUS_COLOUR, dashSize: 0.02 * this.extent, gapSize: 0.012 * this.extent }));
      line.name = `previous-trail:${name}`;
      trailGeometry(line, pts, traj.n);
      line.computeLineDistances();
      this.world.add(line);
      this.previous.trails.push(line);
    }
    this.previous.traj = traj;
    this.previous.label = prev.label ?? 'previous solution';
    this._renderLegend();
    this._apply();
  }

  // Compare mode: session B's iterate (or null): {trajectory, label}; a teal, see-through robot at
  // the same playback time as ours (clamped to B's last knot when its horizon is shorter), with
  // dashed teal trails of its frames. B is the same lesson step, so it is built from our model.
  setCompare(cmp) {
    const traj = this.model && cmp?.trajectory?.n ? cmp.trajectory : null;
    if (!traj) {
      if (this.compare) {
        this.compare.robot.dispose();
        for (const line of this.compare.trails) {
          line.removeFromParent();
          line.geometry.dispose();
          line.material.dispose();
        }
      }
      this.compare = null;
      this._apply();
      return;
    }
    if (!this.compare) {
      const robot = new Robot(this.model, { colour: COMPARE_COLOUR, opacity: COMPARE_OPACITY, front: true, name: 'compare-b' }, () => this.requestRender(), this.geometries);
      this.world.add(robot.group);
      this.compare = { robot, trails: [], traj: null };
    }
    if (this.compare.traj !== traj) {
      for (const line of this.compare.trails) {
        line.removeFromParent();
        line.geometry.dispose();
        line.material.dispose();
      }
      this.compare.trails = [];
      for (const [name, pts] of Object.entries(traj.frames)) {
        const line = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineDashedMaterial({ color: COMPARE_COLOUR, dashSize: 0.025 * this.extent, gapSize: 0.015 * this.extent }));
        line.name = `compare-trail:${name}`;
        trailGeometry(line, pts, traj.n);
        line.computeLineDistances();
        this.world.add(line);
        this.compare.trails.push(line);
      }
    }
    this.compare.traj = traj;
    this.compare.label = cmp.label ?? 'B';
    this._autoFit();
    this._apply(false);
  }

  _clearGoals() {
    for (const obj of this.goalObjects ?? []) {
      if (obj.robot) obj.robot.dispose();
      obj.group?.traverse((o) => {
        if (o.geometry && !o.geometry.userData.shared) o.geometry.dispose();
        if (o.material) [].concat(o.material).forEach((m) => m.dispose());
      });
      obj.group?.removeFromParent();
    }
    this.goalObjects = [];
    this.goalMeshes = [];
  }

  // goals: the model's or the latest `initial` event's `goals` (sandbox/API.md). point: a target
  // marker (a sphere with a crosshair) and a dashed line from the frame at the shown knot to it;
  // placement: a triad; com: a ringed sphere and a line from the CoM; posture: a translucent ghost
  // of the robot at the reference configuration. Terminal goals are drawn larger and stronger.
  setGoals(goals) {
    if (!this.model) return;
    const list = Array.isArray(goals) ? goals : [];
    const key = JSON.stringify(list);
    if (key === this.goalsKey) return;
    this.goalsKey = key;
    this._clearGoals();
    this.goalList = list;
    const postures = new Map(); // identical reference postures are drawn once (the most prominent)
    list.forEach((goal, index) => {
      const strong = goal.stage === 'terminal';
      const r = (strong ? 0.04 : 0.028) * this.extent;
      const tag = (o) => {
        o.traverse((x) => {
          if (x.isMesh) {
            x.userData.goalIndex = index;
            this.goalMeshes.push(x);
          }
        });
        return o;
      };
      const group = new THREE.Group();
      group.name = `goal:${goal.kind}:${index}`;
      const obj = { goal, index, group, kind: goal.kind, strong };
      if (goal.kind === 'point' || goal.kind === 'com') {
        const colour = goal.kind === 'com' ? COM_GOAL_COLOUR : GOAL_COLOUR;
        const ball = new THREE.Mesh(
          new THREE.SphereGeometry(r, 16, 8),
          new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: strong ? 0.55 : 0.35, depthWrite: false }),
        );
        group.add(tag(ball));
        if (goal.kind === 'point') {
          const c = 2.2 * r;
          const cross = new THREE.LineSegments(
            new THREE.BufferGeometry().setFromPoints([
              new THREE.Vector3(-c, 0, 0), new THREE.Vector3(c, 0, 0),
              new THREE.Vector3(0, -c, 0), new THREE.Vector3(0, c, 0),
              new THREE.Vector3(0, 0, -c), new THREE.Vector3(0, 0, c),
            ]),
            new THREE.LineBasicMaterial({ color: colour }),
          );
          group.add(cross);
        } else {
          // a ringed ("checkered") ball: two rings across it
          for (const axis of ['x', 'y']) {
            const ring = new THREE.Mesh(new THREE.TorusGeometry(1.25 * r, 0.12 * r, 6, 24), new THREE.MeshBasicMaterial({ color: colour }));
            ring.rotation[axis] = Math.PI / 2;
            group.add(tag(ring));
          }
        }
        const p = goal.position ?? [0, 0, 0];
        group.position.set(p[0], p[1], p[2]);
        // the residual: from the frame (or the CoM) at the shown knot to the target
        const line = new THREE.Line(
          new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
          new THREE.LineDashedMaterial({ color: colour, dashSize: 0.6 * r, gapSize: 0.4 * r }),
        );
        line.name = `goal-residual:${index}`;
        line.visible = false;
        this.goalGroup.add(line);
        obj.residual = line;
      } else if (goal.kind === 'placement') {
        const L = 3 * r;
        const axes = [[1, 0, 0, 0xdc2626], [0, 1, 0, 0x16a34a], [0, 0, 1, 0x2563eb]];
        for (const [x, y, z, colour] of axes) {
          const seg = new THREE.Line(
            new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(x * L, y * L, z * L)]),
            new THREE.LineBasicMaterial({ color: colour }),
          );
          group.add(seg);
          const tip = new THREE.Mesh(new THREE.SphereGeometry(0.22 * r, 8, 6), new THREE.MeshBasicMaterial({ color: colour }));
          tip.position.set(x * L, y * L, z * L);
          group.add(tag(tip));
        }
        group.add(tag(new THREE.Mesh(new THREE.SphereGeometry(0.4 * r, 12, 6), new THREE.MeshBasicMaterial({ color: GOAL_COLOUR, transparent: true, opacity: 0.7 }))));
        const p = goal.position ?? [0, 0, 0];
        const q = goal.quaternion ?? [0, 0, 0, 1];
        group.position.set(p[0], p[1], p[2]);
        group.quaternion.set(q[0], q[1], q[2], q[3]).normalize();
      } else if (goal.kind === 'posture' && Array.isArray(goal.placements) && goal.placements.length) {
        const pkey = JSON.stringify(goal.placements);
        const seen = postures.get(pkey);
        if (seen) {
          // the same reference again (e.g. running and terminal state costs): one ghost, the stronger
          if (strong && !seen.strong) {
            seen.strong = true;
            seen.robot.setColour(GOAL_COLOUR, 0.2);
          }
          obj.sameAs = seen.index;
          seen.sharers.push(obj);
          this.goalObjects.push(obj);
          return;
        }
        const robot = new Robot(this.model, { colour: GOAL_COLOUR, opacity: strong ? 0.2 : 0.12, name: 'goal-posture' }, () => this.requestRender(), this.geometries);
        robot.poseStatic(goal.placements);
        tag(robot.group);
        group.add(robot.group);
        obj.robot = robot;
        obj.sharers = [];
        postures.set(pkey, obj);
      }
      this.goalGroup.add(group);
      this.goalObjects.push(obj);
    });
    this._renderLegend();
    this._autoFit();
    this._apply();
  }

  setTime(t) {
    const moved = t !== this.time;
    this.time = t;
    this._apply(moved);
  }

  setOptions(options) {
    Object.assign(this.options, options);
    this._renderLegend();
    this._apply();
  }

  // urgent: render at the next frame; otherwise (new data while a run streams in) the render may
  // wait for render()'s throttle.
  _apply(urgent = true) {
    if (!this.model || !this.robot) return;
    const k = knotAt(this.traj, this.time);
    this.robot.pose(this.traj, k);
    for (const g of this.ghosts) {
      g.robot.group.visible = this.options.ghosts;
      if (this.options.ghosts) g.robot.pose(g.traj, knotAt(g.traj, this.time));
    }
    if (this.previous) {
      const on = this.options.previous !== false;
      if (on) this.previous.robot.pose(this.previous.traj, knotAt(this.previous.traj, this.time));
      else this.previous.robot.group.visible = false;
      for (const line of this.previous.trails) line.visible = on && this.options.trails;
    }
    if (this.compare) {
      this.compare.robot.pose(this.compare.traj, knotAt(this.compare.traj, this.time));
      for (const line of this.compare.trails) line.visible = this.options.trails;
    }
    this._poseReplay();
    this._poseCom(k);
    this._poseTrails(k);
    this._poseForces(k);
    this._poseGoals(k);
    if (urgent) this.requestRender();
    else this.dataChanged = true;
  }

  _poseCom(k) {
    const com = this.traj?.com;
    this.com.visible = !!(this.options.com && com);
    const at = !!com && lerpPoint(com, k, this._v);
    this.comBall.visible = at;
    this.comLine.visible = at;
    this.comPath.visible = this.drawComPath && this.comPathPoints > 1;
    this.comGroundPath.visible = this.drawSupport && this.comPathPoints > 1;
    // worked out even while hidden, so that the summary tells what the option would show
    this._poseSupport(nearestKnot(k), at ? this._v : null);
    if (!at) return;
    const p = this._v;
    this.comBall.position.copy(p);
    const pos = this.comLine.geometry.attributes.position;
    pos.setXYZ(0, p.x, p.y, p.z);
    pos.setXYZ(1, p.x, p.y, this.comGround.visible ? this.comGround.position.z : this.groundZ);
    pos.needsUpdate = true;
    this.comLine.computeLineDistances();
  }

  // The support polygon at knot kk: the convex hull of the ground projections (x, y) of the
  // knot's contact points that carry a force (an impulse holds nothing up), SUPPORT_LIFT above the
  // lowest of them; a segment for two points, nothing for fewer. The CoM's ground projection
  // (c, at the shown time) on that plane: green inside the polygon, red outside or over less than
  // a polygon, dark at a knot without contact. this.support keeps what is drawn, for summary().
  _poseSupport(kk, c) {
    const s = { knot: kk, from: null, vertices: [], z: null, comGround: null, inside: null, margin: null };
    this.support = s;
    this.supportFill.visible = false;
    this.supportEdge.visible = false;
    this.comGround.visible = false;
    const traj = this.traj;
    if (!this.drawSupport || !traj?.n) return;
    // The terminal state has no dynamics, so no contact entries of its own: it stands on the last
    // running knot's contacts (whose dynamics hold them on the ground up to it), their polygon.
    const from = kk === traj.n - 1 && kk > 0 && !traj.contacts[kk]?.length ? kk - 1 : kk;
    const points = [];
    let zmin = Infinity;
    for (const e of traj.contacts[from] ?? []) {
      const [x, y, z] = e.position ?? [];
      if (!e.force || !(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) continue;
      points.push([x, y]);
      zmin = Math.min(zmin, z);
    }
    const hull = convexHull(points);
    const z = points.length ? zmin + SUPPORT_LIFT : this.groundPlaneZ;
    if (points.length) Object.assign(s, { from, vertices: hull, z });
    if (hull.length >= 2) {
      setPoints(this.supportEdge, hull.length, (a) => hull.forEach(([x, y], i) => a.set([x, y, z], 3 * i)));
      this.supportEdge.visible = true;
    }
    if (hull.length >= 3) {
      // a fan from the first vertex (the hull is convex)
      setPoints(this.supportFill, 3 * (hull.length - 2), (a) => {
        for (let i = 1; i + 1 < hull.length; i++) a.set([hull[0][0], hull[0][1], z, hull[i][0], hull[i][1], z, hull[i + 1][0], hull[i + 1][1], z], 9 * (i - 1));
      });
      this.supportFill.visible = true;
    }
    if (!c) return;
    if (hull.length >= 3) {
      s.margin = insideMargin(hull, c.x, c.y);
      s.inside = s.margin >= 0;
    } else if (points.length) {
      s.inside = false;
    }
    // just above the polygon, so that it is drawn over it
    this.comGround.position.set(c.x, c.y, z + SUPPORT_LIFT);
    this.comGround.material.color.setHex(s.inside == null ? COM_COLOUR : s.inside ? COM_INSIDE_COLOUR : COM_OUTSIDE_COLOUR);
    this.comGround.visible = true;
    s.comGround = [c.x, c.y, z];
  }

  _poseTrails(k) {
    for (const [name, { line, dot, points }] of this.trails) {
      const pts = this.traj?.frames?.[name];
      line.visible = !!(this.options.trails && points);
      dot.visible = !!(this.options.trails && pts && lerpPoint(pts, k, dot.position));
    }
  }

  // Whether goal g acts at knot kk (the shown knot): a global goal (phase null) always; a phase's
  // goal on that phase's knots (_phaseRanges, impulse knots counted): a running cost in
  // [start, end), an impulse cost at its touch-down (the impulse knot before start, shown with the
  // knot after it, start), a terminal one at the last knot. A gait writes one goal per swing knot
  // and foot: drawn all at once they would hide the robot.
  _goalActive(g, kk) {
    if (g.phase == null) return true;
    const range = this.phaseRange?.[g.phase];
    if (!range) return true; // no such phase (a layout the scene does not know): drawn
    if (g.stage === 'terminal') return kk === (this.traj?.n ?? 0) - 1;
    if (g.stage === 'impulse') return kk === range[0] || kk === range[0] - 1;
    return kk >= range[0] && kk < range[1];
  }

  _poseGoals(k) {
    this.goalGroup.visible = this.options.goals !== false;
    const kk = nearestKnot(k);
    this.goalsKnot = kk;
    for (const obj of this.goalObjects ?? []) obj.active = this._goalActive(obj.goal, kk);
    // a posture ghost that several goals share is drawn while any of them acts
    for (const obj of this.goalObjects ?? []) obj.group.visible = obj.active || !!obj.sharers?.some((o) => o.active);
    if (!this.goalGroup.visible) return;
    for (const obj of this.goalObjects ?? []) {
      if (!obj.residual) continue;
      // a phase's cost acts on that phase's knots only: its residual is drawn there
      if (!obj.active) {
        obj.residual.visible = false;
        continue;
      }
      let from = false;
      if (obj.kind === 'com') from = !!this.traj?.com && lerpPoint(this.traj.com, k, this._w);
      else if (obj.goal.frame && this.traj?.frames?.[obj.goal.frame]) from = lerpPoint(this.traj.frames[obj.goal.frame], k, this._w);
      obj.residual.visible = from;
      if (!from) continue;
      const p = obj.goal.position ?? [0, 0, 0];
      const pos = obj.residual.geometry.attributes.position;
      pos.setXYZ(0, this._w.x, this._w.y, this._w.z);
      pos.setXYZ(1, p[0], p[1], p[2]);
      pos.needsUpdate = true;
      obj.residual.geometry.computeBoundingSphere();
      obj.residual.computeLineDistances();
    }
  }

  _poseForces(k) {
    // Forces change at contact switches: show the nearest knot's, no interpolation.
    const traj = this.traj;
    const kk = nearestKnot(k);
    const knot = traj?.contacts?.[kk] ?? [];
    const scales = this.scales ?? {};
    // the knot's contacts that carry a drawn force arrow or cone, for summary()
    const shown = { knot: kk, contacts: knot, arrows: new Set(), cones: new Set() };
    this.shownForces = shown;
    this.forceArrows.begin();
    if (this.options.forces && scales.force) {
      for (const c of knot) {
        if (!c.force) continue;
        const len = Math.hypot(c.force[0], c.force[1], c.force[2]) * scales.force;
        if (len > 1e-9) {
          this.forceArrows.add(c.position, c.force, len, this.extent);
          shown.arrows.add(c);
        }
      }
    }
    this.forceArrows.end();
    // Impulses: at an impulse knot (the same time as the next knot) and a little after it, so that
    // a playing trajectory shows them.
    this.impulseArrows.begin();
    if (this.options.forces && scales.impulse && this.impulseKnots.length) {
      const dt = traj.dt > 0 ? traj.dt : 0.01;
      for (const j of this.impulseKnots) {
        const tj = traj.t[j];
        if (!(this.time >= tj - 0.5 * dt && this.time <= tj + Math.max(0.5 * dt, 0.06))) continue;
        for (const c of traj.contacts[j]) {
          if (!c.impulse) continue;
          const len = Math.hypot(c.impulse[0], c.impulse[1], c.impulse[2]) * scales.impulse;
          if (len > 1e-9) this.impulseArrows.add(c.position, c.impulse, len, this.extent);
        }
      }
    }
    this.impulseArrows.end();
    let cones = 0;
    if (this.options.forces) {
      for (const c of knot) {
        const mu = this.friction?.get(c.frame);
        if (!(mu > 0)) continue;
        let cone = this.cones[cones];
        if (!cone) {
          // unit height, apex at the origin, opening along +z
          const g = new THREE.ConeGeometry(1, 1, 24, 1, true);
          g.rotateX(-Math.PI / 2);
          g.translate(0, 0, 0.5);
          cone = new THREE.Mesh(g, new THREE.MeshBasicMaterial({
            color: 0x38bdf8, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false,
          }));
          cone.name = 'friction-cone';
          this.cones.push(cone);
          this.arrowGroup.add(cone);
        }
        const h = 0.15 * this.extent;
        cone.scale.set(mu * h, mu * h, h);
        cone.position.set(...c.position);
        cone.visible = true;
        shown.cones.add(c);
        cones++;
      }
    }
    for (let i = cones; i < this.cones.length; i++) this.cones[i].visible = false;
    this.activeCones = cones;
  }

  _poseReplay() {
    const r = this.replay;
    const k = r ? knotAt(r.traj, this.time) : null;
    if (r) r.robot.pose(r.traj, k);
    // Box2D's forces, of running knot k (none at the last knot), at our scale unless ours has none.
    this.replayArrows.begin();
    const scale = this.scales?.force ?? r?.forceScale;
    if (r && this.options.forces && scale) {
      const n = nearestKnot(k);
      const P = r.traj.placements;
      const E = r.traj.E;
      for (const c of r.forces[n] ?? []) {
        const anchor = r.anchors.get(c.frame);
        let at = null;
        if (anchor?.frame) {
          const f = r.traj.frames[anchor.frame];
          at = [f[3 * n], f[3 * n + 1], f[3 * n + 2]];
        } else if (anchor && n < r.traj.n) {
          const o = (n * E + anchor.visual) * 7;
          at = anchor.local.clone().applyQuaternion(new THREE.Quaternion(P[o + 3], P[o + 4], P[o + 5], P[o + 6]).normalize()).add(new THREE.Vector3(P[o], P[o + 1], P[o + 2])).toArray();
        }
        const len = Math.hypot(...c.force) * scale;
        if (!at || !(len > 1e-9) || !Number.isFinite(at[0])) continue;
        this.replayArrows.add(at, c.force, len, this.extent);
      }
    }
    this.replayArrows.end();
  }

  // The goal under the pointer: its name (and stage, weight) in a tooltip.
  _hover(e) {
    if (!this.goalMeshes?.length || this.options.goals === false || !this.goalGroup?.visible) {
      this.tooltip.hidden = true;
      return;
    }
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
    this._raycaster.setFromCamera(ndc, this.camera);
    // (the raycaster does not look at visibility: a phase's goal hidden at this knot is no hit)
    const shown = (o) => {
      for (let x = o; x; x = x.parent) if (!x.visible) return false;
      return true;
    };
    const hit = this._raycaster.intersectObjects(this.goalMeshes, false).find((h) => shown(h.object));
    if (!hit) {
      this.tooltip.hidden = true;
      return;
    }
    const i = hit.object.userData.goalIndex;
    this.tooltip.textContent = this.goalText(i);
    this.tooltip.dataset.goal = String(i);
    this.tooltip.style.left = `${Math.min(e.clientX - rect.left + 12, rect.width - 220)}px`;
    this.tooltip.style.top = `${e.clientY - rect.top + 12}px`;
    this.tooltip.hidden = false;
  }

  goalText(i) {
    const g = this.goalList[i];
    if (!g) return '';
    const phase = g.phase != null ? `, phase ${g.phase}` : '';
    const frame = g.frame ? `, frame ${g.frame}` : '';
    return `goal: ${g.name ?? g.kind} (${g.kind}, ${g.stage ?? 'running'}${phase}${frame}, weight ${short(Number(g.weight))})`;
  }

  // The legend over the view: the arrows' scales, the goals, the support polygon, the previous run.
  _renderLegend() {
    const rows = [];
    const s = this.scales;
    const row = (cls, swatch, text, title) => {
      const div = document.createElement('div');
      div.className = `legend-row ${cls}`;
      const sw = document.createElement('span');
      sw.className = 'legend-swatch';
      sw.textContent = swatch;
      div.append(sw, document.createTextNode(text));
      if (title) div.title = title;
      rows.push(div);
      return div;
    };
    if (this.model && s?.force && this.options.forces) {
      const how = s.source === 'mass' ? 'the robot\'s weight m·g'
        : s.source === 'com' ? 'the robot\'s weight m·g (m from the first trajectory with forces: Σf = m (a_CoM − g))'
          : 'the total contact force of the first trajectory (≈ m·g)';
      row('legend-force', '➝', ` force: 1 m = ${short(s.forcePer)} N`,
        `Contact forces (orange), one scale for the session: ${how} = ${short(s.weight)} N is drawn ${WEIGHT_FRACTION * 100} % of the robot's size`).dataset.per = String(s.forcePer);
    }
    if (this.model && s?.impulse && this.options.forces && this.impulseKnots?.length) {
      row('legend-impulse', '➝◯', ` impulse: 1 m = ${short(s.impulsePer)} N·s`,
        `Touch-down impulses (blue, with a ring), at the impulse knot and 0.06 s after it; their own scale for the session: the largest total impulse of the first trajectory with impulses (${short(s.impulseReference)} N·s) is drawn ${IMPULSE_FRACTION * 100} % of the robot's size`).dataset.per = String(s.impulsePer);
    }
    if (this.model && this.goalList?.length && this.options.goals !== false) {
      // one line per kind and cost type: "goal: frame_translation FL_FOOT · FR_FOOT (point, running)"
      const groups = new Map();
      this.goalList.forEach((g) => {
        const name = String(g.name ?? g.kind);
        const sp = name.indexOf(' ');
        const type = sp > 0 ? name.slice(0, sp) : name;
        const what = sp > 0 ? name.slice(sp + 1) : '';
        const key = `${g.kind}|${type}`;
        const entry = groups.get(key) ?? { kind: g.kind, type, what: [], stages: new Set(), names: [] };
        if (what && !entry.what.includes(what)) entry.what.push(what);
        entry.stages.add(g.stage ?? 'running');
        entry.names.push(name);
        groups.set(key, entry);
      });
      for (const { kind, type, what, stages, names } of groups.values()) {
        row(`legend-goal goal-${kind}`, kind === 'posture' ? '◌' : kind === 'placement' ? '⊹' : kind === 'com' ? '⊚' : '⊕',
          ` goal: ${type}${what.length ? ` ${what.join(' · ')}` : ''} (${kind}, ${[...stages].join(' + ')})`,
          `${names.join(', ')} — a target of the cost (emerald; terminal goals drawn larger; a phase's goals only at that phase's knots). Hover a marker for its name.`);
      }
    }
    if (this.model && this.drawSupport && this.options.com) {
      row('legend-support', '▱', ' support polygon · CoM ground point',
        'The support polygon at the shown knot (indigo): the convex hull of the contact points (those that carry a force) projected on the ground. ' +
        'The disc is the centre of mass\'s ground projection, green inside the polygon, red outside; the dashed line its path on the ground, the solid one the CoM\'s path in space.');
    }
    if (this.model && this.previous && this.options.previous !== false) {
      row('legend-previous', '▭', ` ${this.previous.label}`, 'The previous run\'s last iterate (grey), at the same time as ours');
    }
    this.legend.replaceChildren(...rows);
    this.legend.hidden = !rows.length;
  }

  // throttleMs: how long new data may wait for a render (0: at once). Interaction, playback and
  // resizing render at the next frame regardless. While a long run streams in, the browser test's
  // software WebGL spends ~40 ms of the main thread per frame (drawing and reading it back).
  render(throttleMs = 0) {
    const now = performance.now();
    if (!this.needsRender && !(this.dataChanged && now - (this.lastRender ?? -Infinity) >= throttleMs)) return false;
    this.needsRender = false;
    this.dataChanged = false;
    this.lastRender = now;
    this.renderer.render(this.scene, this.camera);
    this.frames++;
    if (this._firstDrawPending && this.robot && this.traj) {
      this._firstDrawPending = false;
      this.onFirstModelDrawn?.();
    }
    return true;
  }

  toPNG() {
    this.needsRender = true;
    this.render(); // the drawing buffer is valid until control returns to the browser
    return this.renderer.domElement.toDataURL('image/png');
  }

  // Where a world point is on the canvas (CSS pixels), for tests and tooltips.
  project(p) {
    const v = new THREE.Vector3(p[0], p[1], p[2]).project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height, inside: Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1 };
  }

  summary() {
    const perVisual = this.robot ? this.robot.drawnPerVisual() : [];
    const goals = (this.goalObjects ?? []).map((o) => {
      const g = o.goal;
      const at = g.kind === 'posture' ? g.placements?.[0]?.slice(0, 3) ?? null : g.position ?? null;
      return {
        kind: g.kind,
        name: g.name,
        stage: g.stage,
        position: at,
        phase: g.phase ?? null,
        // drawn at the shown knot (a phase's goal only on that phase's knots: _goalActive)
        drawn: !!(this.goalGroup?.visible && o.active !== false &&
          (o.sameAs != null || (o.group?.visible && (o.robot?.group.visible || o.group?.children.length)))),
        residual: !!o.residual?.visible,
        strong: o.strong,
      };
    });
    const sf = this.shownForces;
    const forces = (sf?.contacts ?? []).filter((c) => sf.arrows.has(c) || sf.cones.has(c)).map((c) => {
      const cone = sf.cones.has(c);
      const mu = cone ? this.friction.get(c.frame) : null;
      const v = c.force ?? c.impulse;
      return {
        frame: c.frame,
        position: [...c.position],
        force: c.force ? [...c.force] : null,
        impulse: c.impulse ? [...c.impulse] : null,
        arrow: sf.arrows.has(c),
        cone,
        mu,
        coneMargin: cone && v ? mu * v[2] - Math.hypot(v[0], v[1]) : null,
      };
    });
    return {
      visuals: this.model?.visuals?.length ?? 0,
      objects: perVisual.reduce((a, b) => a + b, 0),
      objectsPerVisual: perVisual,
      nodes: this.robot?.nodes.length ?? 0,
      meshesPending: this.robot?.pending ?? 0,
      ghosts: this.ghosts.filter((g) => g.robot.group.visible).length,
      box2d: {
        drawn: !!this.replay?.robot.group.visible,
        objects: this.replay ? this.replay.robot.drawnPerVisual().reduce((a, b) => a + b, 0) : 0,
        knots: this.replay?.traj?.n ?? 0,
        forceArrows: this.replayArrows?.used ?? 0,
      },
      forceArrows: this.forceArrows?.used ?? 0,
      forceLengths: [...(this.forceArrows?.lengths ?? [])],
      impulseArrows: this.impulseArrows?.used ?? 0,
      impulseLengths: [...(this.impulseArrows?.lengths ?? [])],
      impulseKnots: [...(this.impulseKnots ?? [])],
      scales: this.scales ? { ...this.scales } : null,
      robotSize: this.robotSize ?? 0,
      frictionCones: this.activeCones ?? 0,
      // the shown knot's contacts with a force arrow or a friction cone: the force (N) or, at an
      // impulse knot, the impulse (N·s), world frame, at the contact point; whether its arrow and
      // cone are drawn, the cone's μ and margin μ v_z − ‖(v_x, v_y)‖ of the force or impulse v
      // (negative outside the round cone about +z that is drawn; null without a cone)
      forces,
      forcesKnot: sf?.knot ?? null,
      floor: this.world.children.some((o) => o.name === 'floor'),
      groundLine: this.world.children.some((o) => o.name === 'ground-line'),
      trails: [...(this.trails?.keys() ?? [])],
      trailPoints: [...(this.trails?.values() ?? [])].map((t) => t.points),
      com: !!(this.com?.visible && this.comBall?.visible),
      // the CoM's path (3D models): its points (one per knot up to MAX_TRAIL_POINTS), and whether
      // its ground projection is drawn (3D models with contacts)
      comPath: {
        drawn: !!(this.com?.visible && this.comPath?.visible),
        points: this.comPathPoints ?? 0,
        ground: !!(this.com?.visible && this.comGroundPath?.visible),
      },
      // the support polygon at the shown knot (`from`: the knot whose contacts make it), its
      // vertices [x, y] counter-clockwise at height z, the CoM's ground point [x, y, z], whether it
      // is inside and by how much (m; com_in_support's margin, null without a polygon)
      support: this.support
        ? {
          drawn: !!(this.com?.visible && (this.supportFill.visible || this.supportEdge.visible)),
          knot: this.support.knot,
          from: this.support.from,
          count: this.support.vertices.length,
          vertices: this.support.vertices.map((v) => [...v]),
          z: this.support.z,
          comGround: this.support.comGround,
          comGroundDrawn: !!(this.com?.visible && this.comGround.visible),
          inside: this.support.inside,
          margin: this.support.margin,
        }
        : null,
      goals,
      // how many of them are drawn at the shown knot (goalsKnot)
      goalsDrawn: goals.filter((g) => g.drawn).length,
      goalsKnot: this.goalsKnot ?? null,
      previous: this.previous
        ? { drawn: !!this.previous.robot.group.visible, label: this.previous.label, knots: this.previous.traj?.n ?? 0, objects: this.previous.robot.drawnPerVisual().reduce((a, b) => a + b, 0) }
        : null,
      compare: this.compare
        ? {
          drawn: !!this.compare.robot.group.visible,
          label: this.compare.label,
          knots: this.compare.traj?.n ?? 0,
          objects: this.compare.robot.drawnPerVisual().reduce((a, b) => a + b, 0),
          trails: this.compare.trails.length,
        }
        : null,
      planar: !!this.model?.planar,
      software: this.software,
      camera: this.camera.isOrthographicCamera ? 'orthographic' : 'perspective',
      knots: this.traj?.n ?? 0,
      frames: this.frames,
    };
  }
}
