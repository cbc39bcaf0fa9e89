// The page of `sharplines view` / `detect --html` (viewer/view.html): the cloud, its lines and
// the stages of the method in three.js. The data block is written by src/render/html_view.cpp;
// the report is detect's JSON, read defensively (any key may be missing).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const t0 = performance.now();
const data = JSON.parse(document.getElementById('sharplines-data').textContent);
let report = null;
try { report = JSON.parse(document.getElementById('sharplines-report').textContent); } catch (e) { report = null; }
const get = (obj, ...keys) => keys.reduce((o, k) => (o != null && typeof o === 'object' ? o[k] : undefined), obj);

function bytes(b64) {
  if (!b64) return new Uint8Array(0);
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(b64);  // native where the browser has it
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
  return out;
}
const floats = (b64) => { const b = bytes(b64); return new Float32Array(b.buffer, 0, b.length / 4); };
const uint32s = (b64) => { const b = bytes(b64); return new Uint32Array(b.buffer, 0, b.length / 4); };

// ---- scene -------------------------------------------------------------------------------
const container = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(0xffffff);
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(35, 1, 1e-3, 1e3);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;
controls.screenSpacePanning = true;
controls.zoomToCursor = true;  // the wheel zooms into the place under the mouse (a corner)

const P = data.points || {};
const lo = P.lo || [0, 0, 0], hi = P.hi || [0, 0, 0];
const extent = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;

// Points: 16-bit positions over their bounding box, scaled back by the object's transform.
const shown = P.shown || 0;
const pointGeometry = new THREE.BufferGeometry();
{
  const q = bytes(P.q);
  pointGeometry.setAttribute('position', new THREE.BufferAttribute(new Uint16Array(q.buffer, 0, 3 * shown), 3, true));
  pointGeometry.setAttribute('color', new THREE.BufferAttribute(new Uint8Array(3 * shown), 3, true));
}
const pointMaterial = new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true });
const points = new THREE.Points(pointGeometry, pointMaterial);
points.scale.set(Math.max(hi[0] - lo[0], 1e-30), Math.max(hi[1] - lo[1], 1e-30), Math.max(hi[2] - lo[2], 1e-30));
points.position.set(lo[0], lo[1], lo[2]);
points.frustumCulled = false;
scene.add(points);

let cluster = null;
if (P.cluster) {
  const b = bytes(P.cluster);
  cluster = P.cluster_bytes === 1 ? b : P.cluster_bytes === 2 ? new Uint16Array(b.buffer, 0, shown)
                                                               : new Uint32Array(b.buffer, 0, shown);
}
const smallCluster = P.small_clusters ? bytes(P.small_clusters) : null;
const normals = P.normals ? new Int8Array(bytes(P.normals).buffer) : null;

// The hues of app/labels.cpp (golden-ratio steps over the large clusters in id order, small
// ones dark grey), so the page matches `--labels` and the PNG sheets.
function brightColour(index) {
  const hue = ((0.13 + 0.618033988749895 * index) % 1) * 6, s = 0.85, v = 0.95;
  const sector = Math.floor(hue), f = hue - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  return [[v, t, p], [q, v, p], [p, v, t], [p, q, v], [t, p, v], [v, p, q]][sector % 6];
}
let clusterColour = null;
if (cluster) {
  let top = 0;
  for (let i = 0; i < cluster.length; ++i) if (cluster[i] > top) top = cluster[i];
  clusterColour = new Uint8Array(3 * (top + 1));
  let large = 0;
  for (let c = 0; c <= top; ++c) {
    const rgb = smallCluster && smallCluster[c] ? [60 / 255, 60 / 255, 60 / 255] : brightColour(large++);
    for (let k = 0; k < 3; ++k) clusterColour[3 * c + k] = Math.round(255 * rgb[k]);
  }
}

const state = { pointColour: cluster ? 'cluster' : normals ? 'normal' : 'plain', lineColour: 'kind', selected: -1 };

function colourPoints() {
  const colour = pointGeometry.getAttribute('color');
  const out = colour.array;
  const faces = state.selected >= 0 ? (get(data, 'lines', 'curves', state.selected, 'faces') || []) : [];
  const mode = state.pointColour;
  for (let i = 0; i < shown; ++i) {
    let r = 170, g = 170, b = 170;
    if (mode === 'cluster' && cluster) {
      const c = cluster[i];
      r = clusterColour[3 * c]; g = clusterColour[3 * c + 1]; b = clusterColour[3 * c + 2];
    } else if (mode === 'normal' && normals) {
      r = 40 + 1.6 * Math.abs(normals[3 * i]); g = 40 + 1.6 * Math.abs(normals[3 * i + 1]); b = 40 + 1.6 * Math.abs(normals[3 * i + 2]);
    }
    // The faces of the selected curve stand out, the rest fades.
    if (faces.length && cluster && !faces.includes(cluster[i])) { r = 215 + r / 8; g = 215 + g / 8; b = 215 + b / 8; }
    out[3 * i] = r; out[3 * i + 1] = g; out[3 * i + 2] = b;
  }
  colour.needsUpdate = true;
}

// Lines: each segment a screen-facing quad of `width` pixels (WebGL draws 1-pixel lines only),
// drawn a little in front of the points at the same depth.
const lineMaterial = (width) => new THREE.ShaderMaterial({
  uniforms: { resolution: { value: new THREE.Vector2(1, 1) }, width: { value: width } },
  vertexShader: `
    uniform vec2 resolution; uniform float width;
    attribute vec3 other; attribute vec2 corner; attribute vec3 colour;
    varying vec3 vColour;
    void main() {
      vec4 a = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      vec4 b = projectionMatrix * modelViewMatrix * vec4(other, 1.0);
      vec2 sa = a.xy / max(a.w, 1e-6) * resolution, sb = b.xy / max(b.w, 1e-6) * resolution;
      vec2 dir = sb - sa;
      dir = length(dir) > 1e-6 ? normalize(dir) : vec2(1.0, 0.0);
      vec2 offset = (vec2(-dir.y, dir.x) * corner.y - dir * 0.5) * 0.5 * width;
      a.xy += offset / resolution * a.w;
      a.z -= 0.0005 * a.w;
      gl_Position = a;
      vColour = colour;
    }`,
  fragmentShader: `varying vec3 vColour; void main() { gl_FragColor = vec4(vColour, 1.0); }`,
  side: THREE.DoubleSide,  // a quad faces either way, as the segment runs
});
// segs: Float32Array of endpoint pairs. Four vertices a segment (two at each end).
function lineMesh(segs, width) {
  const n = segs.length / 6;
  const pos = new Float32Array(12 * n), other = new Float32Array(12 * n), corner = new Float32Array(8 * n);
  const index = new Uint32Array(6 * n);
  for (let s = 0; s < n; ++s) {
    for (let v = 0; v < 4; ++v) {
      const end = v < 2 ? 0 : 1;
      for (let k = 0; k < 3; ++k) {
        pos[12 * s + 3 * v + k] = segs[6 * s + 3 * end + k];
        other[12 * s + 3 * v + k] = segs[6 * s + 3 * (1 - end) + k];
      }
      corner[8 * s + 2 * v] = end;
      corner[8 * s + 2 * v + 1] = (v % 2 ? 1 : -1) * (end ? -1 : 1);
    }
    index.set([4 * s, 4 * s + 1, 4 * s + 2, 4 * s + 2, 4 * s + 1, 4 * s + 3], 6 * s);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('other', new THREE.BufferAttribute(other, 3));
  g.setAttribute('corner', new THREE.BufferAttribute(corner, 2));
  g.setAttribute('colour', new THREE.BufferAttribute(new Float32Array(12 * n), 3));
  g.setIndex(new THREE.BufferAttribute(index, 1));
  const mesh = new THREE.Mesh(g, lineMaterial(width));
  mesh.frustumCulled = false;
  return mesh;
}
function paint(mesh, colourOfSegment) {
  const c = mesh.geometry.getAttribute('colour');
  const n = c.count / 4;
  for (let s = 0; s < n; ++s) {
    const rgb = colourOfSegment(s);
    for (let v = 0; v < 4; ++v) c.array.set(rgb, 12 * s + 3 * v);
  }
  c.needsUpdate = true;
}

const L = data.lines || null;
const lineSegs = L ? floats(L.segments) : new Float32Array(0);
const segCurve = L ? uint32s(L.curve) : new Uint32Array(0);
const facts = (L && L.curves) || [];
const lines = lineMesh(lineSegs, 3);
scene.add(lines);

const KIND = { sharp: [0.86, 0.08, 0.08], border: [0.1, 0.3, 0.9], ambiguous: [1.0, 0.55, 0.0] };
const SELECTED = [1.0, 0.85, 0.0];
// Angle colour map: 0 degrees blue, 90 green, 180 red (a crease's bend from flat).
function bendColour(deg) {
  if (!(deg >= 0)) return [0.55, 0.55, 0.55];
  const t = Math.min(deg / 180, 1);
  return t < 0.5 ? [0, 2 * t, 1 - 2 * t] : [2 * t - 1, 2 - 2 * t, 0];
}
function colourLines() {
  paint(lines, (s) => {
    const c = segCurve[s];
    if (c === state.selected) return SELECTED;
    const f = facts[c] || {};
    return state.lineColour === 'bend' ? bendColour(f.bend_deg) : (KIND[f.kind] || KIND.sharp);
  });
  const legend = document.getElementById('line-legend');
  legend.textContent = '';
  const entries = state.lineColour === 'bend'
    ? [['0\u00b0', bendColour(0)], ['90\u00b0', bendColour(90)], ['180\u00b0', bendColour(180)], ['unknown', bendColour(NaN)]]
    : Object.entries(KIND).filter(([k]) => facts.some((f) => f.kind === k));
  for (const [name, rgb] of entries) {
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = `rgb(${rgb.map((x) => Math.round(255 * x)).join(',')})`;
    legend.append(sw, name);
  }
}

// Stages of the graph (detect --stages): one toggle each, keys 1-6.
const STAGE_COLOURS = [[0.45, 0.45, 0.45], [0.55, 0.2, 0.75], [0.0, 0.55, 0.35], [0.0, 0.45, 0.85], [0.85, 0.45, 0.0], [0.75, 0.0, 0.45]];
const stages = (data.stages || []).map((s, i) => {
  const mesh = lineMesh(floats(s.segments), 2);
  const rgb = STAGE_COLOURS[i % STAGE_COLOURS.length];
  paint(mesh, () => rgb);
  mesh.visible = false;
  scene.add(mesh);
  return { name: s.name || `stage ${i + 1}`, mesh, rgb, segments: floats(s.segments).length / 6 };
});

// ---- camera ------------------------------------------------------------------------------
const sphere = new THREE.Sphere(new THREE.Vector3(0, 0, 0), extent / 2);
function setView(azimuthDeg, elevationDeg) {
  const az = (azimuthDeg * Math.PI) / 180, el = (elevationDeg * Math.PI) / 180;
  const r = sphere.radius || 1;
  const distance = r / Math.sin(((camera.fov / 2) * Math.PI) / 180) * 1.05;
  const dir = new THREE.Vector3(Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el));
  controls.target.copy(sphere.center);
  camera.position.copy(sphere.center).addScaledVector(dir, distance);
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
  controls.update();
  requestRender();
}
function frame() {
  // Keep the direction the user looks from; fit the whole part again.
  const d = camera.position.clone().sub(controls.target).normalize();
  setView((Math.atan2(d.y, d.x) * 180) / Math.PI, (Math.asin(Math.max(-1, Math.min(1, d.z))) * 180) / Math.PI);
}

function resize() {
  const w = container.clientWidth || 1, h = container.clientHeight || 1;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  const px = renderer.getPixelRatio();
  for (const m of [lines, ...stages.map((s) => s.mesh)]) m.material.uniforms.resolution.value.set((w * px) / 2, (h * px) / 2);
  requestRender();
}

let frames = 0, pending = false;
function requestRender() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => {
    pending = false;
    renderer.render(scene, camera);
    ++frames;
  });
}
// Clipping planes follow the zoom, so that a close look at a corner is not cut by the near plane.
controls.addEventListener('change', () => {
  const d = camera.position.distanceTo(controls.target);
  camera.near = Math.max(d / 100, extent * 1e-6);
  camera.far = d + 4 * extent;
  camera.updateProjectionMatrix();
  requestRender();
});
window.addEventListener('resize', resize);

// ---- picking -----------------------------------------------------------------------------
// In screen space: the segment of the final lines nearest the click, within 8 pixels.
function toScreen(x, y, z) {
  const v = new THREE.Vector3(x, y, z).project(camera);
  return [((v.x + 1) / 2) * container.clientWidth, ((1 - v.y) / 2) * container.clientHeight, v.z];
}
function pick(mx, my) {
  let best = -1, bestD = 8;
  for (let s = 0; s < segCurve.length; ++s) {
    const a = toScreen(lineSegs[6 * s], lineSegs[6 * s + 1], lineSegs[6 * s + 2]);
    const b = toScreen(lineSegs[6 * s + 3], lineSegs[6 * s + 4], lineSegs[6 * s + 5]);
    if (a[2] > 1 || b[2] > 1) continue;
    const dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((mx - a[0]) * dx + (my - a[1]) * dy) / len2)) : 0;
    const d = Math.hypot(a[0] + t * dx - mx, a[1] + t * dy - my);
    if (d < bestD) { bestD = d; best = segCurve[s]; }
  }
  return best;
}
const fmt = (x, digits = 4) => (typeof x === 'number' && isFinite(x) ? Number(x.toPrecision(digits)).toString() : '-');
const spacing = get(report, 'measure', 's') || (L && L.spacing) || 0;
function fillTable(table, rows) {
  table.textContent = '';
  for (const [k, v] of rows) {
    const tr = table.insertRow();
    tr.insertCell().textContent = k;
    tr.insertCell().textContent = v;
  }
}
function select(c) {
  state.selected = c;
  const section = document.getElementById('facts-section');
  section.hidden = c < 0;
  if (c >= 0) {
    const f = facts[c] || {};
    document.getElementById('facts-id').textContent = `#${c}`;
    const rows = [['kind', f.kind || '-'], ['length', fmt(f.length) + (spacing ? ` (${fmt(f.length / spacing, 3)} s)` : '')],
                  ['closed', f.closed ? 'yes (a loop)' : 'no'], ['vertices', String(f.vertices ?? '-')]];
    const faces = f.faces || [];
    rows.push(['faces', faces.length ? faces.map((id, i) => `cluster ${id} (${get(f, 'face_points', i) ?? '?'} points near)`).join(', ')
                                     : cluster ? 'none found' : 'unknown (no --labels)']);
    rows.push(['angle', f.bend_deg >= 0 ? `${fmt(f.bend_deg, 3)}\u00b0 from flat (faces open at ${fmt(180 - f.bend_deg, 3)}\u00b0)` : '-']);
    if (f.fit) rows.push(['fit', String(f.fit)]);
    fillTable(document.getElementById('facts'), rows);
  }
  colourLines();
  if (cluster) colourPoints();
  requestRender();
}
let down = null;
renderer.domElement.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
renderer.domElement.addEventListener('pointerup', (e) => {
  if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
  const r = renderer.domElement.getBoundingClientRect();
  select(lines.visible ? pick(e.clientX - r.left, e.clientY - r.top) : -1);
});

// ---- panel -------------------------------------------------------------------------------
document.getElementById('title').textContent = data.title || 'sharplines';
{
  const total = P.total || 0;
  const o = data.origin || [0, 0, 0];
  document.getElementById('counts').textContent =
    `${shown.toLocaleString('en')} points shown` + (shown < total ? ` of ${total.toLocaleString('en')} (a subsample)` : '') +
    `, ${facts.length} curves. Coordinates re-centred on (${o.map((x) => fmt(x, 6)).join(', ')}).`;
}
const showPoints = document.getElementById('show-points'), showLines = document.getElementById('show-lines');
const pointColour = document.getElementById('point-colour'), lineColour = document.getElementById('line-colour');
const pointSize = document.getElementById('point-size');
for (const opt of pointColour.options) opt.disabled = (opt.value === 'cluster' && !cluster) || (opt.value === 'normal' && !normals);
lineColour.options[1].disabled = !facts.some((f) => f.bend_deg >= 0);
pointColour.value = state.pointColour;
function setPointSize(v) {
  pointMaterial.size = Math.max(1, Math.min(12, v));
  pointSize.value = pointMaterial.size;
  document.getElementById('point-size-value').textContent = `${pointMaterial.size} px`;
  requestRender();
}
showPoints.addEventListener('change', () => { points.visible = showPoints.checked; requestRender(); });
showLines.addEventListener('change', () => { lines.visible = showLines.checked; requestRender(); });
pointColour.addEventListener('change', () => { state.pointColour = pointColour.value; colourPoints(); requestRender(); });
lineColour.addEventListener('change', () => { state.lineColour = lineColour.value; colourLines(); requestRender(); });
pointSize.addEventListener('input', () => setPointSize(Number(pointSize.value)));

const stageBoxes = stages.map((s, i) => {
  const label = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.addEventListener('change', () => { s.mesh.visible = box.checked; requestRender(); });
  const sw = document.createElement('span');
  sw.className = 'swatch';
  sw.style.cssText = `display:inline-block;width:18px;height:4px;margin:0 4px 2px;background:rgb(${s.rgb.map((x) => Math.round(255 * x)).join(',')})`;
  const kbd = document.createElement('kbd');
  kbd.textContent = String(i + 1);
  label.append(box, sw, `${s.name} (${s.segments} edges) `, kbd);
  document.getElementById('stages').append(label);
  return box;
});
document.getElementById('stages-section').hidden = stages.length === 0;
function toggleStage(i) {
  if (i >= stages.length) return;
  stageBoxes[i].checked = !stageBoxes[i].checked;
  stages[i].mesh.visible = stageBoxes[i].checked;
  requestRender();
}

if (report && typeof report === 'object') {
  const rows = [];
  const add = (k, v) => { if (v !== undefined && v !== null && v !== '-') rows.push([k, v]); };
  add('input', get(report, 'input', 'file'));
  add('points', get(report, 'input', 'points')?.toLocaleString('en'));
  add('duplicates, outliers', get(report, 'input', 'outliers') !== undefined
    ? `${get(report, 'input', 'duplicates') ?? 0}, ${get(report, 'input', 'outliers')}` : undefined);
  const lr = get(report, 'lines') || {};
  if (lr.curves !== undefined)
    add('curves', `${lr.curves} (${lr.closed_loops ?? '?'} loops, ${lr.endpoints ?? '?'} endpoints, ${lr.junctions ?? '?'} junctions)`);
  add('length', lr.length !== undefined ? fmt(lr.length) : undefined);
  const seg = get(report, 'segmentation') || {};
  if (seg.clusters_large !== undefined) add('clusters', `${seg.clusters_large} large, ${seg.clusters_small} small`);
  const m = get(report, 'measure') || {};
  add('spacing s', m.s !== undefined ? fmt(m.s) : undefined);
  add('noise', m.noise_s !== undefined ? `${fmt(m.noise_s, 3)} s${m.filtered ? ' (normals filtered)' : ''}` : undefined);
  add('alpha', m.alpha_deg !== undefined ? `${fmt(m.alpha_deg, 3)}\u00b0` : undefined);
  for (const s of get(report, 'stages') || [])
    add(s.name, `${s.vertices} vertices, ${s.edges} edges, ${fmt(s.seconds, 3)} s`);
  const t = get(report, 'timings') || {};
  const step1 = ['order', 'neighbours', 'rings', 'normals', 'region_growing'].reduce((a, k) => a + (t[k] || 0), 0);
  if (t.total !== undefined)
    add('seconds', `${fmt(t.total, 3)} (read ${fmt(t.read, 2)}, step 1 ${fmt(step1, 2)}, noise ${fmt(t.noise, 2)}, graph ${fmt(t.graph, 2)}, write ${fmt(t.write, 2)})`);
  fillTable(document.getElementById('summary'), rows);
  document.getElementById('summary-section').hidden = rows.length === 0;
}

// ---- keys --------------------------------------------------------------------------------
const pointModes = ['cluster', 'normal', 'plain'].filter((m) => (m !== 'cluster' || cluster) && (m !== 'normal' || normals));
window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement && e.target.type === 'range') return;
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  const k = e.key;
  if (k === 'f') frame();
  else if (k === 'p') { showPoints.checked = !showPoints.checked; showPoints.dispatchEvent(new Event('change')); }
  else if (k === 'l' || k === '0') { showLines.checked = !showLines.checked; showLines.dispatchEvent(new Event('change')); }
  else if (k >= '1' && k <= '9') toggleStage(Number(k) - 1);
  else if (k === 'c') {
    state.pointColour = pointModes[(pointModes.indexOf(state.pointColour) + 1) % pointModes.length];
    pointColour.value = state.pointColour; colourPoints(); requestRender();
  } else if (k === 'k' && !lineColour.options[1].disabled) {
    state.lineColour = state.lineColour === 'kind' ? 'bend' : 'kind';
    lineColour.value = state.lineColour; colourLines(); requestRender();
  } else if (k === '[') setPointSize(pointMaterial.size - 0.5);
  else if (k === ']') setPointSize(pointMaterial.size + 0.5);
  else if (k === 'Escape') select(-1);
  else return;
  e.preventDefault();
});

const tBuilt = performance.now();
// ---- start -------------------------------------------------------------------------------
colourPoints();
colourLines();
setPointSize(shown > 1e6 ? 1 : shown > 2e5 ? 1.5 : 2);
resize();
setView(30, 25);
// For the browser tests (tests/browser/test_view.mjs): projection of input coordinates to
// page pixels, and when the page had drawn its first frame.
const origin = data.origin || [0, 0, 0];
window.sharplines = {
  project: (x, y, z) => toScreen(x - origin[0], y - origin[1], z - origin[2]).slice(0, 2),
  setView, frame, select, toggleStage,
  canvasRect: () => { const r = renderer.domElement.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; },
  frames: () => frames,
  ready: false,
};
requestAnimationFrame(() => requestAnimationFrame(() => {
  window.sharplines.ready = frames > 0;
  window.sharplines.secondsToReady = (performance.now() - t0) / 1000;
  window.sharplines.secondsSinceNavigation = performance.now() / 1000;
  // Where the time went, in seconds since navigation: the HTML parsed, three.js loaded and
  // this script started, the scene built (data decoded), the first frame drawn.
  const nav = performance.getEntriesByType('navigation')[0];
  window.sharplines.timings = { htmlParsed: nav ? nav.domInteractive / 1000 : null, scriptStart: t0 / 1000, sceneBuilt: tBuilt / 1000, firstFrame: performance.now() / 1000 };
}));
