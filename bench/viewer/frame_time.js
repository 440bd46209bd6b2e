#!/usr/bin/env node
// Time per frame of the web viewer (docs/viewer.md): opens a folder written by `isoquad view`
// in headless Chromium through a static server and runs, in the page, loops of `frames`
// evaluations at points spread over the parameter box: positions + normals (iq_eval), the
// whole slider update, the per-vertex uncertainty map. Prints the renderer main thread's CPU
// time (Chrome's Performance.getMetrics ThreadTime) and the wall time, per call, twice.
// Usage: node bench/viewer/frame_time.js VIEW_FOLDER [frames=300]
'use strict';
const path = require('path');
const { launch, serve } = require(path.join(__dirname, '..', '..', 'tests', 'browser', 'harness'));

(async () => {
  const [folder, frames = '300'] = process.argv.slice(2);
  if (!folder) {
    console.error('usage: frame_time.js VIEW_FOLDER [frames]');
    process.exit(2);
  }
  const server = await serve({ '/': folder });
  const b = await launch({ width: 1200, height: 760 });
  try {
    await b.page.goto(server.url + '/index.html');
    await b.page.waitForSelector('body[data-ready]', { state: 'attached', timeout: 180000 });
    const info = await b.page.evaluate(() => ({ N: iqViewer.model.N, K: iqViewer.model.K, ua: navigator.userAgent }));
    console.log(`${info.N} vertices, ${info.K} modes; ${info.ua}`);
    const cdp = await b.page.context().newCDPSession(b.page);
    await cdp.send('Performance.enable');
    const threadTime = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'ThreadTime').value;
    const F = Number(frames);
    for (let round = 0; round < 2; ++round) {
      for (const what of ['eval', 'frame', 'uncertainty']) {
        const t0 = await threadTime();
        const wall = await b.page.evaluate(([what, F]) => {
          if (what === 'frame') return iqViewer.benchmark(F).frameMs * F;
          const m = iqViewer.model, v = m.parameters.map((p) => p.centre), t = performance.now();
          for (let f = 0; f < F; ++f) {
            m.parameters.forEach((p, d) => { v[d] = p.min + ((f * 0.618034 * (d + 1)) % 1) * (p.max - p.min); });
            if (what === 'eval') m.eval(v); else m.vertexUncertainty(v);
          }
          return performance.now() - t;
        }, [what, F]);
        const cpu = (await threadTime()) - t0;
        console.log(`${what.padEnd(11)} ${(1000 * cpu / F).toFixed(3)} ms main-thread CPU, ${(wall / F).toFixed(3)} ms wall`);
      }
    }
    if (b.errors.length) console.log('page errors: ' + b.errors.join('; '));
  } finally {
    await b.close();
    await server.close();
  }
})();
