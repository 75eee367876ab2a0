// The 3D view: the robot of the `model` event drawn in a z-up world, posed from a trajectory's
// per-knot placements (the browser computes no kinematics), plus contact-force arrows, the centre
// of mass, frame trails, any number of semi-transparent "ghost" robots (line-search trials) and the
// Box2D replay (one more ghost, fuchsia, with Box2D's contact forces).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { loadMesh } from './meshes.js';

// The world is z-up (API.md): every Object3D (cameras, lights, lookAt) takes z as "up".
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

const FRAME_COLOURS = [0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf, 0xbcbd22];
const GHOST_COLOURS = [0x3b82f6, 0xef4444, 0x10b981, 0xf59e0b, 0x8b5cf6, 0xec4899];
// The Box2D replay: a fuchsia robot (the lessons' robots are orange, blue, red and grey), drawn over
// ours where they overlap; its contact forces in purple (ours are orange).
const REPLAY_COLOUR = 0xd946ef;
const REPLAY_OPACITY = 0.55;
const REPLAY_FORCE_COLOUR = 0x7e22ce;

function niceStep(x) {
  const p = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

// Knot lookup on a trajectory's time vector: index i and weight w with t in [t_i, t_{i+1}].
export function knotAt(traj, time) {
  const t = traj?.t;
  const n = traj?.placements?.length ?? 0;
  if (!n) return { i: 0, j: 0, w: 0 };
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

// One copy of the robot: one Object3D per visual element, in the order of model.visuals.
class Robot {
  constructor(model, ghost, onChange) {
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
      const geometry = primitiveGeometry(visual);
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
            console.warn(`mesh of visual '${visual.name}' not loaded: ${node.userData.meshError}`);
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

  pose(traj, k) {
    const A = traj?.placements?.[k.i];
    if (!A) {
      this.group.visible = false;
      return;
    }
    this.group.visible = true;
    const B = traj.placements[k.j] ?? A;
    const w = k.w;
    for (let e = 0; e < this.nodes.length; e++) {
      const a = A[e];
      if (!a) continue;
      const b = B[e] ?? a;
      const node = this.nodes[e];
      node.position.set(a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w);
      this._qa.set(a[3], a[4], a[5], a[6]).normalize();
      if (w > 0 && b !== a) {
        this._qb.set(b[3], b[4], b[5], b[6]).normalize();
        node.quaternion.slerpQuaternions(this._qa, this._qb, w);
      } else {
        node.quaternion.copy(this._qa);
      }
    }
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
    // Loaded mesh geometries are shared through the mesh cache: only primitives are ours.
    this.group.traverse((o) => {
      if (o.isMesh && !o.geometry.userData.shared) o.geometry.dispose();
    });
    for (const m of this.materials) m.dispose();
    this.group.removeFromParent();
  }
}

export class SceneView {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, alpha: false });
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
    this.ghosts = []; // {robot, traj}
    this.replay = null; // the Box2D replay: {robot, traj, forces, anchors}
    this.traj = null;
    this.time = 0;
    this.options = { forces: true, com: true, trails: true, ghosts: true };
    this.forceScale = null;
    this.needsRender = true;
    this.frames = 0;
    this.onFirstModelDrawn = null;
    this._firstDrawPending = false;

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

  // The box of the model's bounds and everything a trajectory draws (placements, frames, CoM).
  contentBox(traj = this.traj) {
    const box = this.modelBox ? this.modelBox.clone() : new THREE.Box3();
    const add = (p) => {
      if (p && Number.isFinite(p[0]) && Number.isFinite(p[1]) && Number.isFinite(p[2])) box.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
    };
    for (const knot of traj?.placements ?? []) for (const p of knot) add(p);
    for (const pts of Object.values(traj?.frames ?? {})) for (const p of pts) add(p);
    for (const p of traj?.com ?? []) add(p);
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
    this.groundZ = model.contacts?.length ? 0 : Math.min(0, bmin.z) - 0.05 * extent;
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

    if (model.planar) {
      // A backdrop grid in the x–z plane behind the robot gives the planar view a scale.
      const back = new THREE.GridHelper(size, divisions, 0xe5e7eb, 0xe5e7eb);
      back.position.set(grid.position.x, box.max.y + extent, this.groundZ + size / 2); // in x–z already
      back.name = 'backdrop';
      this.world.add(back);
      // Seen edge-on the ground grid is a hairline: a slab under z = ground shows the floor.
      const depth = Math.max(0.04 * extent, 0.01);
      const slab = new THREE.Mesh(
        new THREE.BoxGeometry(size, 0.01, depth),
        new THREE.MeshBasicMaterial({ color: 0xcbd5e1 }),
      );
      slab.position.set(grid.position.x, box.max.y + 0.5 * extent, this.groundZ - depth / 2);
      slab.name = 'floor';
      this.world.add(slab);
    }

    this.robot = new Robot(model, null, () => this.requestRender());
    this.world.add(this.robot.group);

    this._buildOverlays(model);
    this._firstDrawPending = true;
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

    // Frame trails: the whole path of each output frame, and a dot at the shown knot.
    this.trails = new Map();
    (model.frames ?? []).forEach((name, i) => {
      const colour = FRAME_COLOURS[i % FRAME_COLOURS.length];
      const line = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: colour }));
      const dot = new THREE.Mesh(new THREE.SphereGeometry(r * 0.6, 12, 6), new THREE.MeshBasicMaterial({ color: colour }));
      line.name = `trail:${name}`;
      this.world.add(line, dot);
      this.trails.set(name, { line, dot });
    });

    this.arrows = [];
    this.arrowGroup = new THREE.Group();
    this.arrowGroup.name = 'forces';
    this.world.add(this.arrowGroup);
    // Friction coefficients by contact frame (model.phases[i].friction): a cone of half-angle
    // atan μ about +z is drawn at each such contact beside its force.
    this.friction = new Map();
    for (const ph of model.phases ?? []) for (const [f, mu] of Object.entries(ph.friction ?? {})) this.friction.set(f, mu);
    this.cones = [];
    this.replayArrows = [];
    this.replayArrowGroup = new THREE.Group();
    this.replayArrowGroup.name = 'box2d-forces';
    this.world.add(this.replayArrowGroup);
  }

  clear() {
    this.robot?.dispose();
    this.robot = null;
    this.setGhosts([]);
    this.setReplay(null);
    for (const child of [...this.world.children]) {
      child.traverse((o) => {
        o.geometry?.dispose?.();
        if (o.material) [].concat(o.material).forEach((m) => m.dispose());
      });
      this.world.remove(child);
    }
    this.trails = new Map();
    this.arrows = [];
    this.cones = [];
    this.replayArrows = [];
    this.friction = new Map();
    this.traj = null;
    this.model = null;
    this.forceScale = null;
    this.modelBox = null;
    this.framedBox = null;
    this.needsRender = true; // draw the empty world, not the last robot
  }

  setTrajectory(traj) {
    this.traj = traj ?? null;
    if (!this.model) return;
    for (const [name, { line }] of this.trails) {
      const pts = traj?.frames?.[name] ?? [];
      const flat = new Float32Array(pts.length * 3);
      pts.forEach((p, i) => flat.set([p[0], p[1], p[2]], 3 * i));
      line.geometry.dispose();
      line.geometry = new THREE.BufferGeometry();
      line.geometry.setAttribute('position', new THREE.BufferAttribute(flat, 3));
    }
    // Arrows scaled per trajectory: its largest contact force is 0.35 of the robot's size.
    let fmax = 0;
    for (const knot of traj?.contacts ?? []) for (const c of knot) fmax = Math.max(fmax, Math.hypot(...c.force));
    this.forceScale = fmax > 0 && Number.isFinite(fmax) ? (0.35 * this.extent) / fmax : null;
    this._autoFit();
    this._apply();
  }

  // ghosts: [{trajectory, colour?, opacity?, label?}]
  setGhosts(list) {
    const wanted = this.model ? list.filter((g) => g?.trajectory?.placements?.length) : [];
    while (this.ghosts.length > wanted.length) this.ghosts.pop().robot.dispose();
    wanted.forEach((g, i) => {
      const colour = g.colour ?? GHOST_COLOURS[i % GHOST_COLOURS.length];
      let slot = this.ghosts[i];
      if (!slot || slot.colour !== colour) {
        slot?.robot.dispose();
        const robot = new Robot(this.model, { colour, opacity: g.opacity ?? 0.28 }, () => this.requestRender());
        slot = { robot, colour };
        this.ghosts[i] = slot;
        this.world.add(robot.group);
      }
      for (const m of slot.robot.materials) m.opacity = g.opacity ?? 0.28;
      slot.traj = g.trajectory;
      slot.label = g.label ?? '';
    });
    this._apply();
  }

  // The Box2D replay (or null): {trajectory, forces, reference}. `trajectory` is Box2D's states at
  // the knots posed by our kinematics; `forces[k]` Box2D's contacts that touched over running knot k
  // ({frame, force}, without a position); `reference` our trajectory of the same iterate, which
  // places a contact frame on a body when the replay's `frames` do not have it.
  setReplay(replay) {
    const traj = this.model && replay?.trajectory?.placements?.length ? replay.trajectory : null;
    if (!traj) {
      this.replay?.robot.dispose();
      this.replay = null;
      this._apply();
      return;
    }
    if (!this.replay) {
      const robot = new Robot(this.model, { colour: REPLAY_COLOUR, opacity: REPLAY_OPACITY, front: true, name: 'box2d' }, () => this.requestRender());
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
    this._apply();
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
      const A = reference?.placements?.[k];
      if (k < 0 || !A) continue;
      const p = new THREE.Vector3(...reference.contacts[k].find((c) => c.frame === name).position);
      let best = -1;
      let bestDistance = Infinity;
      A.forEach((a, e) => {
        const d = p.distanceTo(new THREE.Vector3(a[0], a[1], a[2]));
        if (d < bestDistance) {
          best = e;
          bestDistance = d;
        }
      });
      if (best < 0) continue;
      const a = A[best];
      const q = new THREE.Quaternion(a[3], a[4], a[5], a[6]).normalize();
      const local = p.sub(new THREE.Vector3(a[0], a[1], a[2])).applyQuaternion(q.invert());
      anchors.set(name, { visual: best, local });
    }
    return anchors;
  }

  setTime(t) {
    this.time = t;
    this._apply();
  }

  setOptions(options) {
    Object.assign(this.options, options);
    this._apply();
  }

  _apply() {
    if (!this.model || !this.robot) return;
    const k = knotAt(this.traj, this.time);
    this.robot.pose(this.traj, k);
    for (const g of this.ghosts) {
      g.robot.group.visible = this.options.ghosts;
      if (this.options.ghosts) g.robot.pose(g.traj, knotAt(g.traj, this.time));
    }
    this._poseReplay();
    this._poseCom(k);
    this._poseTrails(k);
    this._poseForces(k);
    this.requestRender();
  }

  _poseCom(k) {
    const com = this.traj?.com;
    const a = com?.[k.i];
    this.com.visible = !!(this.options.com && a);
    if (!this.com.visible) return;
    const b = com[k.j] ?? a;
    const p = new THREE.Vector3(a[0], a[1], a[2]).lerp(new THREE.Vector3(b[0], b[1], b[2]), k.w);
    this.comBall.position.copy(p);
    const pos = this.comLine.geometry.attributes.position;
    pos.setXYZ(0, p.x, p.y, p.z);
    pos.setXYZ(1, p.x, p.y, this.groundZ);
    pos.needsUpdate = true;
    this.comLine.computeLineDistances();
  }

  _poseTrails(k) {
    for (const [name, { line, dot }] of this.trails) {
      const pts = this.traj?.frames?.[name];
      line.visible = !!(this.options.trails && pts?.length);
      const a = pts?.[k.i];
      dot.visible = !!(this.options.trails && a);
      if (!dot.visible) continue;
      const b = pts[k.j] ?? a;
      dot.position.set(a[0] + (b[0] - a[0]) * k.w, a[1] + (b[1] - a[1]) * k.w, a[2] + (b[2] - a[2]) * k.w);
    }
  }

  _poseForces(k) {
    // Forces change at contact switches: show the nearest knot's, no interpolation.
    const knot = this.traj?.contacts?.[k.w < 0.5 ? k.i : k.j] ?? [];
    const show = this.options.forces && this.forceScale;
    let used = 0;
    if (show) {
      for (const c of knot) {
        const f = new THREE.Vector3(...c.force);
        const len = f.length() * this.forceScale;
        if (!(len > 1e-9)) continue;
        let arrow = this.arrows[used];
        if (!arrow) {
          arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, 0xf97316);
          arrow.name = 'force';
          this.arrows.push(arrow);
          this.arrowGroup.add(arrow);
        }
        arrow.position.set(...c.position);
        arrow.setDirection(f.normalize());
        const head = Math.min(0.25 * len, 0.08 * this.extent);
        arrow.setLength(len, head, head * 0.5);
        arrow.visible = true;
        used++;
      }
    }
    for (let i = used; i < this.arrows.length; i++) this.arrows[i].visible = false;
    this.activeArrows = used;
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
    // Box2D's forces, of running knot k (none at the last knot), at its own scale unless ours has one.
    let used = 0;
    const scale = this.forceScale ?? r?.forceScale;
    if (r && this.options.forces && scale) {
      const n = k.w < 0.5 ? k.i : k.j;
      const A = r.traj.placements[n];
      for (const c of r.forces[n] ?? []) {
        const anchor = r.anchors.get(c.frame);
        let at = null;
        if (anchor?.frame) at = r.traj.frames[anchor.frame][n];
        else if (anchor && A?.[anchor.visual]) {
          const a = A[anchor.visual];
          at = anchor.local.clone().applyQuaternion(new THREE.Quaternion(a[3], a[4], a[5], a[6]).normalize()).add(new THREE.Vector3(a[0], a[1], a[2])).toArray();
        }
        const f = new THREE.Vector3(...c.force);
        const len = f.length() * scale;
        if (!at || !(len > 1e-9)) continue;
        let arrow = this.replayArrows[used];
        if (!arrow) {
          arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, REPLAY_FORCE_COLOUR);
          arrow.name = 'box2d-force';
          this.replayArrows.push(arrow);
          this.replayArrowGroup.add(arrow);
        }
        arrow.position.set(at[0], at[1], at[2]);
        arrow.setDirection(f.normalize());
        const head = Math.min(0.25 * len, 0.08 * this.extent);
        arrow.setLength(len, head, head * 0.5);
        arrow.visible = true;
        used++;
      }
    }
    for (let i = used; i < this.replayArrows.length; i++) this.replayArrows[i].visible = false;
    this.activeReplayArrows = used;
  }

  render() {
    if (!this.needsRender) return false;
    this.needsRender = false;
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

  summary() {
    const perVisual = this.robot ? this.robot.drawnPerVisual() : [];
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
        knots: this.replay?.traj?.placements?.length ?? 0,
        forceArrows: this.activeReplayArrows ?? 0,
      },
      forceArrows: this.activeArrows ?? 0,
      frictionCones: this.activeCones ?? 0,
      trails: [...(this.trails?.keys() ?? [])],
      com: !!this.com?.visible,
      planar: !!this.model?.planar,
      camera: this.camera.isOrthographicCamera ? 'orthographic' : 'perspective',
      knots: this.traj?.placements?.length ?? 0,
      frames: this.frames,
    };
  }
}
