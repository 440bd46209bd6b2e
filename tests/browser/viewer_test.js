// The web viewer in headless Chromium: `isoquad view` writes the folder and the single-file
// page; each loads (from a static server, and the single file from disk), its geometry equals
// the native runtime's at the design centre and again after sliders are moved with the
// keyboard, the colour modes and the wireframe work; a screenshot is kept for a person.
// Usage: node viewer_test.js ISOQUAD ROM OUTDIR
'use strict';
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const { launch, serve, nativePositions, maxDifference, check } = require('./harness');

// The brief's bound: WebAssembly and native evaluate the same float operations except for
// fused multiply-adds, so differences are a few float roundings of the coordinates.
const kTolerance = 1e-5;

async function exercise(page, errors, label, isoquad, rom, out) {
  await page.waitForSelector('body[data-ready]', { state: 'attached', timeout: 60000 });
  const ready = await page.evaluate(() => document.body.dataset.ready);
  if (ready !== '1') throw new Error(`${label}: the page failed: ${await page.textContent('#error')} ${errors.join('; ')}`);
  const params = await page.evaluate(() => iqViewer.model.parameters);
  check(params.length > 0 && (await page.locator('input[type=range]').count()) === params.length,
        `${label}: one slider per parameter (${params.map((p) => p.name).join(', ')})`);
  const label0 = await page.textContent('.param .range');
  check(label0.includes(String(+params[0].min.toPrecision(5))), `${label}: the slider shows its range (${label0.trim()})`);

  const centre = {};
  params.forEach((p) => { centre[p.name] = String(p.centre); });
  const atCentre = Float64Array.from(await page.evaluate(() => iqViewer.positions()));
  const d0 = maxDifference(atCentre, nativePositions(isoquad, rom, centre, path.join(out, `${label}_centre.obj`)));
  check(d0 <= kTolerance, `${label}: geometry at the design centre equals the native runtime's (max |diff| ${d0.toExponential(2)})`);

  // Move sliders as a user does: keyboard on the focused slider (PageUp three times on the
  // first, Home on the last: its minimum).
  const sliders = page.locator('input[type=range]');
  await sliders.nth(0).focus();
  for (let i = 0; i < 3; ++i) await page.keyboard.press('PageUp');
  await sliders.nth(params.length - 1).focus();
  await page.keyboard.press('Home');
  const moved = {};
  for (let d = 0; d < params.length; ++d) moved[params[d].name] = await sliders.nth(d).inputValue();
  const values = await page.evaluate(() => iqViewer.values.slice());
  check(Object.values(moved).every((v, d) => Number(v) === values[d]), `${label}: sliders moved to ${JSON.stringify(moved)}`);
  const after = Float64Array.from(await page.evaluate(() => iqViewer.positions()));
  const native = nativePositions(isoquad, rom, moved, path.join(out, `${label}_moved.obj`));
  const d1 = maxDifference(after, native), change = maxDifference(after, atCentre);
  check(change > 1000 * kTolerance, `${label}: the geometry changed (max vertex move ${change.toExponential(2)})`);
  check(d1 <= kTolerance, `${label}: geometry after the move equals the native runtime's (max |diff| ${d1.toExponential(2)})`);

  // Colour modes: a field over the vertices, not a constant; the legend shows its maximum.
  for (const mode of ['distance', 'uncertainty']) {
    await page.selectOption('#colour', mode);
    const s = await page.evaluate(() => ({ max: iqViewer.state.colourMax, colours: iqViewer.colours(), legend: document.querySelector('#legend-hi').textContent }));
    const distinct = new Set(s.colours.map((c) => c.toFixed(3))).size;
    check(s.max > 0 && distinct > 3, `${label}: colour by ${mode}: ${distinct} distinct colour values, legend up to ${s.legend}`);
  }
  await page.click('#wireframe');
  check(await page.evaluate(() => iqViewer.wireframeVisible() && iqViewer.edgeCount() > 0), `${label}: quad wireframe on`);
  await page.waitForTimeout(300);  // a few animation frames
  await page.screenshot({ path: path.join(out, `viewer_${label}.png`) });
  check(errors.length === 0, `${label}: no page or console errors ${errors.join('; ')}`);
}

(async () => {
  const [isoquad, rom, out] = process.argv.slice(2);
  if (!out) {
    console.error('usage: viewer_test.js ISOQUAD ROM OUTDIR');
    process.exit(2);
  }
  fs.mkdirSync(out, { recursive: true });
  const folder = path.join(out, 'folder'), single = path.join(out, 'single');
  execFileSync(isoquad, ['view', rom, '-o', folder], { stdio: 'inherit' });
  execFileSync(isoquad, ['view', rom, '-o', single, '--single-file'], { stdio: 'inherit' });
  const server = await serve({ '/': folder });
  let failed = false;
  for (const [label, url] of [['server', server.url + '/index.html'], ['file', 'file://' + path.resolve(single, 'index.html')]]) {
    const b = await launch();
    try {
      await b.page.goto(url);
      await exercise(b.page, b.errors, label, isoquad, rom, out);
    } catch (e) {
      console.error(`FAIL ${label}: ${e.message}`);
      failed = true;
    } finally {
      await b.close();
    }
  }
  await server.close();
  process.exit(failed ? 1 : 0);
})();
