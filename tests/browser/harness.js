// Shared pieces of the browser tests: Debian's Chromium driven by playwright-core (never a
// downloaded browser), a static file server on a free port, and the native reference
// geometry read from the CLI's OBJ output (vertices in model order, 9 significant digits:
// float32 values exactly).
'use strict';
const fs = require('fs');
const http = require('http');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');

const tools = path.resolve(__dirname, '..', '..', 'tools', 'node_modules');
const { chromium } = require(path.join(tools, 'playwright-core'));

const kChromium = process.env.ISOQUAD_CHROMIUM || '/usr/bin/chromium';
// Flags that work in a container without a GPU or network: no sandbox (no user namespaces),
// software WebGL, no background traffic.
const kFlags = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync'];

// Launches Chromium headless with a fresh profile; returns {page, errors, close}. Page errors
// and console errors are collected in `errors` so a test can fail on them.
async function launch({ width = 1100, height = 700, allowFileAccess = false } = {}) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'isoquad-chromium-'));
  const args = kFlags.concat(allowFileAccess ? ['--allow-file-access-from-files'] : []);
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: kChromium, headless: true, args, viewport: { width, height } });
  const page = context.pages()[0] || await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push('page error: ' + e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push('console error: ' + m.text()); });
  return {
    page, errors,
    close: async () => { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); },
  };
}

const kTypes = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
  '.png': 'image/png', '.glb': 'model/gltf-binary', '.wasm': 'application/wasm' };

// Serves `mounts` ({'/prefix/': folder, ...}, longest prefix first) on 127.0.0.1 at a free
// port; returns {url, close}.
async function serve(mounts) {
  const prefixes = Object.keys(mounts).sort((a, b) => b.length - a.length);
  const server = http.createServer((req, res) => {
    const url = decodeURIComponent(req.url.split('?')[0]);
    const prefix = prefixes.find((p) => url.startsWith(p));
    const file = prefix && path.join(mounts[prefix], url.slice(prefix.length));
    if (!file || !file.startsWith(path.resolve(mounts[prefix])) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404);
      res.end('not found: ' + url);
      return;
    }
    res.writeHead(200, { 'Content-Type': kTypes[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return { url: `http://127.0.0.1:${server.address().port}`, close: () => new Promise((r) => server.close(r)) };
}

// Native positions (Float64Array of 3N, model frame) of `rom` at `settings` ({name: value
// string}), evaluated by `isoquad eval` into an OBJ.
function nativePositions(isoquad, rom, settings, objPath) {
  const args = ['eval', rom, '--frame', 'model', '-o', objPath];
  for (const [k, v] of Object.entries(settings)) args.push('--set', `${k}=${v}`);
  execFileSync(isoquad, args, { stdio: ['ignore', 'ignore', 'inherit'] });
  const v = [];
  for (const line of fs.readFileSync(objPath, 'utf8').split('\n'))
    if (line.startsWith('v ')) v.push(...line.slice(2).trim().split(/\s+/).map(Number));
  return Float64Array.from(v);
}

// Largest |a_i - b_i|.
function maxDifference(a, b) {
  if (a.length !== b.length) throw new Error(`sizes differ: ${a.length} vs ${b.length}`);
  let m = 0;
  for (let i = 0; i < a.length; ++i) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

function check(condition, message) {
  if (!condition) throw new Error(message);
  console.log('ok: ' + message);
}

module.exports = { launch, serve, nativePositions, maxDifference, check, tools };
