// The runtime's GLBs as three.js shows them, in headless Chromium: the static GLB at a point
// and the morph-target GLB with its weights for that point both give the native runtime's
// positions turned to +Y up and scaled to metres; the morph GLB with all weights zero gives the
// design centre; targets are named, carry normals, and blended normals are closer to the
// runtime's than the base's; renders are kept for a person (three_static.png, three_morph.png).
// Usage: node three_glb_test.js ISOQUAD ROM OUTDIR [NAME=VALUE ...]   (the point; default centre)
'use strict';
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const { launch, serve, nativePositions, maxDifference, check, tools } = require('./harness');

// Model frame (+Z up, unit u) to glTF's (+Y up, metres): (x, y, z) -> s (x, z, -y).
function toGltf(p, s) {
  const out = new Float64Array(p.length);
  for (let i = 0; i < p.length; i += 3) {
    out[i] = s * p[i];
    out[i + 1] = s * p[i + 2];
    out[i + 2] = -s * p[i + 1];
  }
  return out;
}

function extent(p, axis) {
  let lo = Infinity, hi = -Infinity;
  for (let i = axis; i < p.length; i += 3) { lo = Math.min(lo, p[i]); hi = Math.max(hi, p[i]); }
  return hi - lo;
}

function worstAngle(a, b) {
  let worst = 0;
  for (let i = 0; i < a.length; i += 3) {
    const dot = a[i] * b[i] + a[i + 1] * b[i + 1] + a[i + 2] * b[i + 2];
    worst = Math.max(worst, Math.acos(Math.min(1, dot)) * 180 / Math.PI);
  }
  return worst;
}

(async () => {
  const [isoquad, rom, out, ...settings] = process.argv.slice(2);
  if (!out) {
    console.error('usage: three_glb_test.js ISOQUAD ROM OUTDIR [NAME=VALUE ...]');
    process.exit(2);
  }
  fs.mkdirSync(out, { recursive: true });
  const set = settings.flatMap((s) => ['--set', s]);
  const run = (...args) => execFileSync(isoquad, args, { stdio: ['ignore', 'ignore', 'inherit'] });
  run('eval', rom, ...set, '-o', path.join(out, 'static.glb'));
  run('eval', rom, ...set, '--morph-targets', '-o', path.join(out, 'morph.glb'));
  const point = Object.fromEntries(settings.map((s) => s.split('=')));
  const native = nativePositions(isoquad, rom, point, path.join(out, 'point.obj'));
  const centreNative = nativePositions(isoquad, rom, {}, path.join(out, 'centre.obj'));

  const server = await serve({ '/three/': path.join(tools, 'three'), '/files/': out, '/': __dirname });
  const b = await launch({ width: 900, height: 700 });
  let failed = false;
  try {
    await b.page.goto(server.url + '/gltf_page.html');
    await b.page.waitForSelector('body[data-ready]', { state: 'attached', timeout: 60000 });
    const stat = await b.page.evaluate(() => inspectGlb('/files/static.glb'));
    const s = stat.frame.metresPerUnit;
    check(stat.frame.frame === 'glTF' && s > 0, `static GLB: glTF frame, ${s} m per ${stat.frame.lengthUnit}`);
    const expected = toGltf(native, s);
    // Float32 coordinates summed over many modes: a millionth of the shape's size.
    const size = Math.hypot(extent(expected, 0), extent(expected, 1), extent(expected, 2));
    const tol = 1e-6 * size;
    const dStatic = maxDifference(stat.positions, expected);
    check(dStatic <= tol, `static GLB: three.js world positions = runtime's, +Y up in metres (max |diff| ${dStatic.toExponential(2)} m, size ${size.toPrecision(3)} m)`);
    check(Math.abs(extent(stat.positions, 1) - s * extent(native, 2)) <= tol,
          `static GLB: upright: the model's Z extent is the height on screen (${extent(stat.positions, 1).toPrecision(4)} m)`);
    check(stat.material.type === 'MeshStandardMaterial' && stat.material.doubleSided,
          `static GLB: PBR material (metalness ${stat.material.metalness}, roughness ${stat.material.roughness})`);

    const morph = await b.page.evaluate(() => inspectGlb('/files/morph.glb'));
    const T = morph.names.length;
    check(T > 0 && T % 2 === 0 && morph.names.every((n, t) => n === `mode${(t >> 1) + 1}${t % 2 ? '-' : '+'}`),
          `morph GLB: ${T} targets named ${morph.names.slice(0, 4).join(', ')}${T > 4 ? ', ...' : ''}`);
    check(morph.influences.every((w) => w >= 0 && w <= 1), `morph GLB: every weight in [0, 1]`);
    check(morph.morphNormals === T && morph.relative, `morph GLB: every target has a NORMAL delta (relative targets)`);
    const dMorph = maxDifference(morph.positions, expected);
    check(dMorph <= tol, `morph GLB: three.js morphed positions at the file's weights = runtime's at the point (max |diff| ${dMorph.toExponential(2)} m)`);
    const zero = await b.page.evaluate((t) => inspectGlb('/files/morph.glb', new Array(t).fill(0)), T);
    const dCentre = maxDifference(zero.positions, toGltf(centreNative, s));
    check(dCentre <= tol, `morph GLB: all weights 0 = the design centre (max |diff| ${dCentre.toExponential(2)} m)`);
    const blended = worstAngle(morph.normals, stat.normals), baseOnly = worstAngle(zero.normals, stat.normals);
    check(blended <= baseOnly, `morph GLB: blended normals within ${blended.toFixed(3)} deg of the runtime's (base normals alone: ${baseOnly.toFixed(3)} deg)`);

    for (const [name, file] of [['three_static.png', 'static.glb'], ['three_morph.png', 'morph.glb']]) {
      await b.page.evaluate(() => document.querySelectorAll('canvas').forEach((c) => c.remove()));
      await b.page.evaluate((f) => renderGlb('/files/' + f, 900, 700), file);
      await b.page.locator('canvas').screenshot({ path: path.join(out, name) });
    }
    check(b.errors.length === 0, `no page or console errors ${b.errors.join('; ')}`);
  } catch (e) {
    console.error('FAIL: ' + e.message);
    failed = true;
  } finally {
    await b.close();
    await server.close();
  }
  process.exit(failed ? 1 : 0);
})();
