// The viewer page's logic: open the ROM in the runtime (WebAssembly), one slider per parameter,
// the surface re-evaluated on every slider move, coloured plain, by the per-vertex kriging
// uncertainty or by the distance to the design centre, the quad wireframe on demand.
// window.iqViewer exposes the state to tests (tests/browser/viewer_test.js) and the console.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/OrbitControls.js';
import { RomModel } from 'isoquad/rom_model';

const $ = (id) => document.getElementById(id);

// Viridis, 5 stops: perceptually ordered and readable by colour-blind people.
const kRamp = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551],
               [0.369, 0.789, 0.383], [0.993, 0.906, 0.144]];
function ramp(t, out, o) {
  const x = Math.min(1, Math.max(0, t)) * (kRamp.length - 1), i = Math.min(kRamp.length - 2, Math.floor(x)), f = x - i;
  for (let c = 0; c < 3; ++c) out[o + c] = kRamp[i][c] + f * (kRamp[i + 1][c] - kRamp[i][c]);
}

function formatValue(v) {
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(3) : String(+v.toPrecision(5));
}

async function romBytes(config) {
  if (window.ISOQUAD_ROM_BASE64) {  // --single-file: the model is inlined
    const s = atob(window.ISOQUAD_ROM_BASE64), bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) bytes[i] = s.charCodeAt(i);
    return bytes;
  }
  const r = await fetch(config.model);
  if (!r.ok) throw new Error(`${config.model}: HTTP ${r.status}`);
  return new Uint8Array(await r.arrayBuffer());
}

// Triangles of the quads (split along the 0-2 diagonal, as the runtime's GLB export does) and
// the unique edges of the quads and triangles, for the wireframe.
function connectivity(faces) {
  const { quads, triangles } = faces;
  const tri = new Uint32Array(6 * (quads.length / 4) + triangles.length);
  let t = 0;
  for (let f = 0; f < quads.length; f += 4) {
    tri.set([quads[f], quads[f + 1], quads[f + 2], quads[f], quads[f + 2], quads[f + 3]], t);
    t += 6;
  }
  tri.set(triangles, t);
  const seen = new Set(), edges = [];
  const add = (a, b) => {
    const key = a < b ? a * 4294967296 + b : b * 4294967296 + a;
    if (!seen.has(key)) { seen.add(key); edges.push(a, b); }
  };
  for (let f = 0; f < quads.length; f += 4)
    for (let j = 0; j < 4; ++j) add(quads[f + j], quads[f + (j + 1) % 4]);
  for (let f = 0; f < triangles.length; f += 3)
    for (let j = 0; j < 3; ++j) add(triangles[f + j], triangles[f + (j + 1) % 3]);
  return { triangles: tri, edges: new Uint32Array(edges) };
}

async function main() {
  const config = window.ISOQUAD_CONFIG || { model: 'model.iqrom', title: 'model.iqrom' };
  $('title').textContent = config.title || config.model;
  const model = await RomModel.open(await romBytes(config));
  const N = model.N, unit = model.lengthUnit;
  const unitText = unit ? ' ' + unit : '';
  $('meta').textContent = `${N} vertices, ${model.quadCount} quads, ${model.K} modes, ` +
      (model.hasVariance ? 'kriging' : 'no variance data') + (unit ? `, lengths in ${unit}` : '');
  if (!model.hasVariance) $('colour').querySelector('option[value=uncertainty]').disabled = true;

  // Scene: the model in a group turned so the model's up axis is the screen's +Y.
  const view = $('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d99, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
  const controls = new OrbitControls(camera, renderer.domElement);
  const group = new THREE.Group();
  scene.add(group);

  const values = model.parameters.map((p) => p.centre);
  const centreShape = model.eval(values).positions.slice();
  const geometry = new THREE.BufferGeometry();
  const position = new THREE.BufferAttribute(new Float32Array(3 * N), 3).setUsage(THREE.DynamicDrawUsage);
  const normal = new THREE.BufferAttribute(new Float32Array(3 * N), 3).setUsage(THREE.DynamicDrawUsage);
  const color = new THREE.BufferAttribute(new Float32Array(3 * N).fill(1), 3).setUsage(THREE.DynamicDrawUsage);
  const conn = connectivity(model.faces());
  geometry.setAttribute('position', position);
  geometry.setAttribute('normal', normal);
  geometry.setAttribute('color', color);
  geometry.setIndex(new THREE.BufferAttribute(conn.triangles, 1));
  const material = new THREE.MeshStandardMaterial({ color: 0xcfd2d8, metalness: 0, roughness: 0.5,
    side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.frustumCulled = false;  // the shape changes every frame; the camera frames the centre's
  group.add(mesh);
  const wireGeometry = new THREE.BufferGeometry();
  wireGeometry.setAttribute('position', position);
  wireGeometry.setIndex(new THREE.BufferAttribute(conn.edges, 1));
  const wire = new THREE.LineSegments(wireGeometry, new THREE.LineBasicMaterial({ color: 0x1a1a2e }));
  wire.frustumCulled = false;
  wire.visible = false;
  group.add(wire);

  const state = { evalMs: 0, colourMs: 0, evaluations: 0, colourMax: 0 };
  function update() {
    const t0 = performance.now();
    const r = model.eval(values);
    const t1 = performance.now();
    position.array.set(r.positions);
    normal.array.set(r.normals);
    position.needsUpdate = normal.needsUpdate = true;
    state.evalMs = t1 - t0;
    state.evaluations += 1;
    recolour();
    state.colourMs = performance.now() - t1;
    const rms = model.hasVariance ? model.uncertaintyRms(values) : -1;
    $('status').textContent = `evaluation ${state.evalMs.toFixed(2)} ms (positions + normals)` +
        (rms >= 0 ? `\npredicted uncertainty ${formatValue(rms)}${unitText} RMS` : '');
  }

  function recolour() {
    const mode = $('colour').value;
    material.vertexColors = mode !== 'plain';
    material.color.set(mode === 'plain' ? 0xcfd2d8 : 0xffffff);
    material.needsUpdate = true;
    $('legend').hidden = mode === 'plain';
    if (mode === 'plain') return;
    let field;
    if (mode === 'uncertainty') {
      field = model.vertexUncertainty(values);
    } else {
      field = new Float32Array(N);
      const p = position.array;
      for (let i = 0; i < N; ++i) {
        const dx = p[3 * i] - centreShape[3 * i], dy = p[3 * i + 1] - centreShape[3 * i + 1], dz = p[3 * i + 2] - centreShape[3 * i + 2];
        field[i] = Math.sqrt(dx * dx + dy * dy + dz * dz);
      }
    }
    let hi = 0;
    for (let i = 0; i < N; ++i) hi = Math.max(hi, field[i]);
    state.colourMax = hi;
    const c = color.array;
    for (let i = 0; i < N; ++i) ramp(hi > 0 ? field[i] / hi : 0, c, 3 * i);
    color.needsUpdate = true;
    $('legend-bar').style.background = 'linear-gradient(to right,' +
        kRamp.map((k) => `rgb(${k.map((v) => Math.round(255 * v)).join(',')})`).join(',') + ')';
    $('legend-lo').textContent = '0' + unitText;
    $('legend-hi').textContent = formatValue(hi) + unitText + (mode === 'uncertainty' ? ' (σ)' : '');
  }

  // One slider per parameter: name, unit, range; 1000 steps over the range.
  const sliders = model.parameters.map((p, d) => {
    const div = document.createElement('div');
    div.className = 'param';
    const u = p.unit ? ' ' + p.unit : '';
    div.innerHTML = `<div class="head"><span class="name"></span><span class="value"></span></div>
      <input type="range"><div class="range"><span>${formatValue(p.min)}${u}</span><span>${formatValue(p.max)}${u}</span></div>`;
    div.querySelector('.name').textContent = p.name + (p.unit ? ` [${p.unit}]` : '') + (p.period > 0 ? ' (cyclic)' : '');
    const input = div.querySelector('input');
    Object.assign(input, { min: p.min, max: p.max, step: (p.max - p.min) / 1000, value: p.centre });
    input.setAttribute('aria-label', p.name);
    input.dataset.parameter = p.name;
    const shown = div.querySelector('.value');
    const show = () => { shown.textContent = formatValue(values[d]) + u; };
    show();
    input.addEventListener('input', () => {
      values[d] = Number(input.value);
      show();
      update();
    });
    $('params').appendChild(div);
    return { input, show };
  });
  $('centre').addEventListener('click', () => {
    model.parameters.forEach((p, d) => { values[d] = p.centre; sliders[d].input.value = p.centre; sliders[d].show(); });
    update();
  });
  $('colour').addEventListener('change', recolour);
  $('wireframe').addEventListener('change', () => { wire.visible = $('wireframe').checked; });
  const orient = () => { group.rotation.set($('up').value === 'z' ? -Math.PI / 2 : 0, 0, 0); };
  $('up').addEventListener('change', orient);
  orient();

  // Frame the design centre's shape from the front, a little above.
  const box = new THREE.Box3().setFromBufferAttribute(new THREE.BufferAttribute(centreShape, 3));
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  group.position.set(0, 0, 0);
  group.updateMatrixWorld();
  const centre = sphere.center.clone().applyMatrix4(group.matrixWorld);
  const distance = sphere.radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)) * 1.1;
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.position.copy(centre).add(new THREE.Vector3(0.55, 0.45, 1).normalize().multiplyScalar(distance));
  controls.target.copy(centre);
  camera.updateProjectionMatrix();
  controls.update();

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + 'px';
    renderer.domElement.style.height = h + 'px';
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();
  update();
  renderer.setAnimationLoop(() => {
    sun.position.copy(camera.position).add(new THREE.Vector3(0, distance, 0));
    controls.update();
    renderer.render(scene, camera);
  });

  // Mean time per evaluation (positions + normals) over `frames` points spread over the box,
  // and per full frame update (evaluation, copy into the GPU buffers, colours).
  function benchmark(frames = 200) {
    const saved = values.slice();
    let evalTotal = 0, frameTotal = 0;
    for (let f = 0; f < frames; ++f) {
      model.parameters.forEach((p, d) => { values[d] = p.min + ((f * 0.618034 * (d + 1)) % 1) * (p.max - p.min); });
      const t0 = performance.now();
      update();
      frameTotal += performance.now() - t0;
      evalTotal += state.evalMs;
    }
    saved.forEach((v, d) => { values[d] = v; });
    update();
    return { frames, evalMs: evalTotal / frames, frameMs: frameTotal / frames, vertices: N, modes: model.K };
  }

  window.iqViewer = {
    model, values, state, benchmark,
    positions: () => Array.from(position.array),
    normals: () => Array.from(normal.array),
    colours: () => Array.from(color.array),
    edgeCount: () => conn.edges.length / 2,
    wireframeVisible: () => wire.visible,
  };
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  $('error').textContent = 'error: ' + (e && e.message ? e.message : e);
  document.body.dataset.ready = 'error';
  console.error(e);
});
