// The Khronos glTF-Validator as a long-running oracle for tests/oracle.rs.
//
// One request per stdin line: {"id", "uri", "data": base64, "resources": {uri: base64}}.
// One answer per stdout line, in order: {"id", "messages": [{code, severity, pointer}]}
// (severity 0 = error, as in the validator's reports), or {"id", "failed": text}.
// External resources are served from the request only; a URI not in it is a missing file.
//
// The validator runs in a worker thread: on some inputs (an accessor count of 2^32) it works
// through billions of elements, so a verdict that takes longer than SINEW_ORACLE_TIMEOUT_MS
// (default 10000) ends the worker, answers "failed: timeout" and starts a fresh one.
import { createRequire } from 'node:module';
import readline from 'node:readline';
import { Worker, isMainThread, parentPort } from 'node:worker_threads';

if (isMainThread) {
  const timeoutMs = Number(process.env.SINEW_ORACLE_TIMEOUT_MS || 10000);
  let worker = null;
  const start = () => {
    worker = new Worker(new URL(import.meta.url), { env: process.env });
  };
  start();
  const ask = (line) =>
    new Promise((resolve) => {
      const timer = setTimeout(() => {
        worker.removeAllListeners('message');
        worker.terminate();
        start();
        resolve(null);
      }, timeoutMs);
      worker.once('message', (answer) => {
        clearTimeout(timer);
        resolve(answer);
      });
      worker.postMessage(line);
    });
  const rl = readline.createInterface({ input: process.stdin, crlfDelay: Infinity });
  for await (const line of rl) {
    if (!line) continue;
    const answer = await ask(line);
    const out = answer ?? JSON.stringify({ id: JSON.parse(line).id, failed: `timeout after ${timeoutMs} ms` });
    process.stdout.write(out + '\n');
  }
  await worker.terminate();
} else {
  const require = createRequire(process.env.SINEW_ORACLE_MODULES + '/');
  const validator = require('gltf-validator');
  parentPort.on('message', async (line) => {
    const req = JSON.parse(line);
    const resources = req.resources || {};
    if (process.env.SINEW_ORACLE_TRACE) process.stderr.write(`validating ${req.id} ${req.uri}\n`);
    let answer;
    try {
      const report = await validator.validateBytes(new Uint8Array(Buffer.from(req.data, 'base64')), {
        uri: req.uri,
        maxIssues: 0,
        writeTimestamp: false,
        externalResourceFunction: (uri) => {
          const key = decodeURIComponent(uri);
          return key in resources
            ? Promise.resolve(new Uint8Array(Buffer.from(resources[key], 'base64')))
            : Promise.reject(new Error(`${key}: no such file`));
        },
      });
      const messages = report.issues.messages.map((m) => ({ code: m.code, severity: m.severity, pointer: m.pointer || '' }));
      answer = { id: req.id, messages };
    } catch (e) {
      answer = { id: req.id, failed: String(e) };
    }
    parentPort.postMessage(JSON.stringify(answer));
  });
}
