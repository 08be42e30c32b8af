// The Khronos glTF-Validator as a long-running oracle for tests/oracle.rs.
//
// One request per stdin line: {"id", "uri", "data": base64, "resources": {uri: base64}}.
// One answer per stdout line, in order: {"id", "messages": [{code, severity, pointer}]}
// (severity 0 = error, as in the validator's reports), or {"id", "failed": text}.
// External resources are served from the request only; a URI not in it is a missing file.
import { createRequire } from 'node:module';
import readline from 'node:readline';

const require = createRequire(process.env.SINEW_ORACLE_MODULES + '/');
const validator = require('gltf-validator');

const rl = readline.createInterface({ input: process.stdin, crlfDelay: Infinity });
for await (const line of rl) {
  if (!line) continue;
  const req = JSON.parse(line);
  const resources = req.resources || {};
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
  process.stdout.write(JSON.stringify(answer) + '\n');
}
