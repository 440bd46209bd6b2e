// The ROM in the page: the isoquad runtime compiled to WebAssembly (the createIsoquad factory
// of isoquad_wasm.js, loaded as a classic script) behind a small class. Every buffer the
// runtime writes lives in the wasm heap; the views returned are fresh on each call because a
// growing heap detaches older ones.

export class RomModel {
  // Opens ROM file bytes (Uint8Array); throws with the runtime's message on a bad file.
  static async open(bytes) {
    if (typeof createIsoquad !== 'function') throw new Error('isoquad_wasm.js is not loaded');
    const wasm = await createIsoquad();
    const p = wasm._malloc(bytes.length);
    wasm.HEAPU8.set(bytes, p);
    const m = wasm._iqw_open(p, bytes.length);
    wasm._free(p);
    if (!m) throw new Error(wasm.UTF8ToString(wasm._iqw_error()));
    return new RomModel(wasm, m);
  }

  constructor(wasm, m) {
    this.wasm = wasm;
    this.m = m;
    this.D = wasm._iq_parameter_count(m);
    this.N = wasm._iq_vertex_count(m);
    this.quadCount = wasm._iq_quad_count(m);
    this.triangleCount = wasm._iq_triangle_count(m);
    this.K = wasm._iq_mode_count(m);
    this.hasVariance = wasm._iq_has_variance(m) !== 0;
    this.lengthUnit = wasm.UTF8ToString(wasm._iq_length_unit(m));
    this.parameters = [];
    for (let d = 0; d < this.D; ++d) {
      this.parameters.push({
        name: wasm.UTF8ToString(wasm._iqw_parameter_name(m, d)),
        unit: wasm.UTF8ToString(wasm._iqw_parameter_unit(m, d)),
        min: wasm._iqw_parameter_min(m, d),
        max: wasm._iqw_parameter_max(m, d),
        centre: wasm._iqw_parameter_default(m, d),
        period: wasm._iqw_parameter_period(m, d),
      });
    }
    const N = this.N;
    this.pParams = wasm._malloc(8 * Math.max(1, this.D));
    this.pPos = wasm._malloc(12 * N);
    this.pNrm = wasm._malloc(12 * N);
    this.pSd = wasm._malloc(4 * N);
  }

  // The quads (4 indices each) and leftover triangles (3 each) as fresh Uint32Arrays.
  faces() {
    const w = this.wasm, q = 4 * this.quadCount, t = 3 * this.triangleCount;
    const p = w._malloc(4 * Math.max(1, q + t));
    w._iq_get_quads(this.m, p, q);
    w._iq_get_triangles(this.m, p + 4 * q, t);
    const all = new Uint32Array(w.HEAPU32.buffer, p, q + t).slice();
    w._free(p);
    return { quads: all.subarray(0, q), triangles: all.subarray(q) };
  }

  setParams(values) {
    this.wasm.HEAPF64.set(values, this.pParams / 8);
  }

  // Evaluates positions and normals at `values` (user units, clamped into the box); returns
  // {positions, normals} (Float32Array views into the heap, valid until the next call).
  eval(values) {
    const w = this.wasm, n3 = 3 * this.N;
    this.setParams(values);
    const s = w._iq_eval(this.m, this.pParams, this.D, 0, this.pPos, n3, this.pNrm, n3, 0);
    if (s !== 0) throw new Error('iq_eval: ' + w.UTF8ToString(w._iq_status_message(s)));
    return {
      positions: new Float32Array(w.HEAPF32.buffer, this.pPos, n3),
      normals: new Float32Array(w.HEAPF32.buffer, this.pNrm, n3),
    };
  }

  // Per-vertex predicted standard deviation (length units) at `values`, or null without variance data.
  vertexUncertainty(values) {
    if (!this.hasVariance) return null;
    const w = this.wasm;
    this.setParams(values);
    const s = w._iq_eval_vertex_uncertainty(this.m, this.pParams, this.D, 0, this.pSd, this.N, 0);
    if (s !== 0) throw new Error('iq_eval_vertex_uncertainty: ' + w.UTF8ToString(w._iq_status_message(s)));
    return new Float32Array(w.HEAPF32.buffer, this.pSd, this.N);
  }

  // RMS predicted uncertainty (kriging and truncation, length units), or -1 without variance data.
  uncertaintyRms(values) {
    this.setParams(values);
    return this.wasm._iqw_uncertainty_rms(this.m, this.pParams, this.D);
  }
}
