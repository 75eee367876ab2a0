// Mesh visuals (STL, COLLADA, OBJ) fetched from the server's meshUrl. The format is taken from
// the file name when the model gives one, else sniffed from the bytes (meshUrl has no extension).
// The loaders are imported on first use so lessons without meshes never download them.
import * as THREE from 'three';
import { authHeaders } from './api.js';

const cache = new Map();

function formatOf(name, bytes) {
  const ext = (name ?? '').split('?')[0].split('.').pop()?.toLowerCase();
  if (['stl', 'dae', 'obj'].includes(ext)) return ext;
  const head = new TextDecoder().decode(bytes.slice(0, 512)).trimStart();
  if (head.startsWith('<?xml') || head.includes('<COLLADA')) return 'dae';
  if (bytes.byteLength >= 84) {
    const count = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
    if (84 + 50 * count === bytes.byteLength) return 'stl'; // binary STL
  }
  if (/^solid\s/.test(head) && head.includes('facet')) return 'stl'; // ASCII STL
  if (/^(#|v\s|o\s|g\s|mtllib\s|vn\s|vt\s)/m.test(head)) return 'obj';
  return 'stl';
}

function markShared(object) {
  object.traverse((o) => {
    if (o.isMesh) o.geometry.userData.shared = true;
  });
  return object;
}

async function parse(url, name) {
  const res = await fetch(url, { headers: authHeaders() });
  if (!res.ok) throw new Error(`GET ${url}: HTTP ${res.status}`);
  const buffer = await res.arrayBuffer();
  const bytes = new Uint8Array(buffer);
  const format = formatOf(name ?? url, bytes);
  if (format === 'stl') {
    const { STLLoader } = await import('three/examples/jsm/loaders/STLLoader.js');
    const geometry = new STLLoader().parse(buffer);
    geometry.computeVertexNormals();
    return markShared(new THREE.Mesh(geometry));
  }
  const text = new TextDecoder().decode(bytes);
  if (format === 'obj') {
    const { OBJLoader } = await import('three/examples/jsm/loaders/OBJLoader.js');
    return markShared(new OBJLoader().parse(text));
  }
  const { ColladaLoader } = await import('three/examples/jsm/loaders/ColladaLoader.js');
  const base = url.slice(0, url.lastIndexOf('/') + 1);
  const collada = new ColladaLoader().parse(text, base);
  // ColladaLoader turns a Z_UP file to three's y-up; our world is z-up, so take the file as is.
  collada.scene.quaternion.identity();
  collada.scene.position.set(0, 0, 0);
  collada.scene.updateMatrix();
  return markShared(collada.scene);
}

export function loadMesh(url, name) {
  const key = url;
  if (!cache.has(key)) {
    const p = parse(url, name);
    p.catch(() => cache.delete(key));
    cache.set(key, p);
  }
  return cache.get(key);
}
