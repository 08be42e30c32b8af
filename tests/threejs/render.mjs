// Drives three.js in headless Chromium for tests/threejs_pbr.rs.
//   node render.mjs --three DIR/node_modules/three --files JOBDIR [--chromium chromium] [--timeout 240]
// JOBDIR holds jobs.json (see page.mjs) and the files it names. For each job this writes
// JOBDIR/NAME.rgba (width*height*4 bytes, rows top-down, sRGB as the canvas holds them) and
// JOBDIR/NAME.json (probes' pixels, WebGL renderer string, MSAA samples). Exit 0 when every job
// finished, 1 on a page error (printed), 2 on a usage error, 3 on timeout.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []));
if (!args.three || !args.files) { console.error('usage: node render.mjs --three THREE_DIR --files JOB_DIR'); process.exit(2); }
const here = path.dirname(fileURLToPath(import.meta.url));
const roots = { '/three/': path.resolve(args.three), '/files/': path.resolve(args.files) };
const types = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.html': 'text/html', '.json': 'application/json' };
let chrome, profile, finished = false;
const finish = (code, msg) => {
  if (finished) return;
  finished = true;
  if (msg) console.error(msg);
  if (chrome) { const c = chrome; chrome = null; c.kill('SIGKILL'); }
  server.close();
  // The browser's profile folder is scratch; the pictures stay.
  if (profile) setTimeout(() => { fs.rmSync(profile, { recursive: true, force: true }); process.exit(code); }, 200);
  else process.exit(code);
};

const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://x');
  if (req.method === 'POST') {
    const chunks = [];
    req.on('data', (c) => chunks.push(c));
    req.on('end', () => {
      const body = Buffer.concat(chunks);
      const name = (url.searchParams.get('name') || '').replace(/[^A-Za-z0-9_-]/g, '_');
      res.end('ok');
      if (url.pathname === '/pixels') fs.writeFileSync(path.join(roots['/files/'], name + '.rgba'), body);
      else if (url.pathname === '/info') { fs.writeFileSync(path.join(roots['/files/'], name + '.json'), body); console.log('three.js rendered ' + name + ': ' + body.toString()); }
      else if (url.pathname === '/done') finish(0);
      else if (url.pathname === '/error') finish(1, 'page error: ' + body.toString());
    });
    return;
  }
  let file;
  if (url.pathname === '/' || url.pathname === '/index.html') file = path.join(here, 'page.html');
  else if (url.pathname === '/page.mjs') file = path.join(here, 'page.mjs');
  else for (const [prefix, root] of Object.entries(roots)) if (url.pathname.startsWith(prefix)) file = path.join(root, decodeURIComponent(url.pathname.slice(prefix.length)));
  if (!file || !fs.existsSync(file) || !fs.statSync(file).isFile()) { res.statusCode = 404; res.end(); return; }
  res.setHeader('Content-Type', types[path.extname(file)] || 'application/octet-stream');
  fs.createReadStream(file).pipe(res);
});

server.listen(0, '127.0.0.1', () => {
  const port = server.address().port;
  profile = fs.mkdtempSync(path.join(args.files, 'chromium-'));
  // Software WebGL 2 (SwiftShader through ANGLE): no GPU and no display needed.
  const flags = ['--headless=new', '--no-sandbox', '--disable-dev-shm-usage', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--ignore-gpu-blocklist', '--no-first-run', '--disable-extensions', `--user-data-dir=${profile}`, '--window-size=800,800',
    `http://127.0.0.1:${port}/index.html`];
  chrome = spawn(args.chromium || 'chromium', flags, { stdio: ['ignore', 'ignore', 'pipe'] });
  let errText = '';
  chrome.stderr.on('data', (d) => { errText += d; });
  chrome.on('error', (e) => finish(1, 'could not start chromium: ' + e.message));
  chrome.on('exit', (code) => { if (!chrome) return; chrome = null; finish(1, `chromium exited (${code}) before the page finished:\n` + errText.slice(-2000)); });
  setTimeout(() => finish(3, 'timed out waiting for the page'), 1000 * Number(args.timeout || 240));
});
