// f64 Monte-Carlo references for the image-based light's choices (#21, see README's threejs_pbr):
//   node scripts/ibl_reference.mjs lobe ROUGHNESS [jobs.json]  — on the metal sphere of that roughness in
//     tests/threejs_pbr.rs's grid (its camera from the jobs.json a run leaves in
//     target/tmp/threejs_pbr/sphere_grid), under its environment written analytically: the split sum
//     read along the mirror, three.js's mix(r, n, α²) and Frostbite's dominant direction against
//     ∫ L f cos (F = 1), and the multiple-scattering lobe (Kulla-Conty) against radiance(R) and E/π;
//   node scripts/ibl_reference.mjs fresnel — a dielectric's single-scattering albedo, exact vs F0·A + B
//     vs the Khronos renderer's roughness-dependent Fresnel;
//   node scripts/ibl_reference.mjs sh — SH9 irradiance vs the exact cosine integral of that environment.
import fs from 'fs';
const mode = process.argv[2];
if (mode === 'fresnel') { fresnel(); } else if (mode === 'sh') { sh(); } else { lobe(); }
function lobe() {
const job = JSON.parse(fs.readFileSync(process.argv[4] || 'target/tmp/threejs_pbr/sphere_grid/jobs.json'))[0];
const eye = job.camera.position;
const norm = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
function env(d) { // tests/common/sphere_grid.rs test_environment, as a function of direction
  const disc = (c, deg) => dot(d, norm(c)) >= Math.cos(deg * Math.PI / 180);
  if (disc([0.6, 0.55, 0.6], 14)) return [9, 8, 6.5];
  if (disc([-0.9, 0.25, 0.2], 18)) return [1.6, 2.2, 3.0];
  if (disc([0.2, 0.4, -0.9], 6)) return [14, 4, 2];
  if (d[1] >= 0) { const t = d[1]; return [0.55 - 0.25 * t, 0.62 - 0.15 * t, 0.75 + 0.1 * t]; }
  const t = -d[1]; return [0.30 - 0.15 * t, 0.26 - 0.13 * t, 0.22 - 0.12 * t];
}
function frame(n) { const up = Math.abs(n[2]) < 0.999 ? [0, 0, 1] : [1, 0, 0]; const tx = norm(cross(up, n)); return [tx, cross(n, tx)]; }
const radinv = (i) => { let b = i >>> 0; b = ((b << 16) | (b >>> 16)) >>> 0; b = (((b & 0x55555555) << 1) | ((b & 0xAAAAAAAA) >>> 1)) >>> 0; b = (((b & 0x33333333) << 2) | ((b & 0xCCCCCCCC) >>> 2)) >>> 0; b = (((b & 0x0F0F0F0F) << 4) | ((b & 0xF0F0F0F0) >>> 4)) >>> 0; b = (((b & 0x00FF00FF) << 8) | ((b & 0xFF00FF00) >>> 8)) >>> 0; return b / 4294967296; };
function ggxH(u, a, n, tx, ty) { const a2 = a * a; const phi = 2 * Math.PI * u[1]; const ct = Math.sqrt((1 - u[0]) / (1 + (a2 - 1) * u[0])); const st = Math.sqrt(Math.max(0, 1 - ct * ct)); return norm([0, 1, 2].map((k) => tx[k] * st * Math.cos(phi) + ty[k] * st * Math.sin(phi) + n[k] * ct)); }
const D = (nh, a) => { const a2 = a * a, f = nh * nh * (a2 - 1) + 1; return a2 / (Math.PI * f * f); };
const Vis = (nl, nv, a) => { const a2 = a * a; return 0.5 / (nl * Math.sqrt(nv * nv * (1 - a2) + a2) + nv * Math.sqrt(nl * nl * (1 - a2) + a2)); };
const N = 4096;
// Single scattering, F = 1: ∫ L f cos dl with l from GGX(h); weight = Vis·4(v·h)(n·l)/(n·h)
function truthSS(n, v, a) { const [tx, ty] = frame(n); const s = [0, 0, 0]; let e = 0; const nv = dot(n, v);
  for (let i = 0; i < N; i++) { const h = ggxH([(i + 0.5) / N, radinv(i)], a, n, tx, ty); const vh = dot(v, h); const l = [0, 1, 2].map((k) => 2 * vh * h[k] - v[k]); const nl = dot(n, l); if (nl <= 0 || vh <= 0) continue;
    const w = Vis(nl, nv, a) * 4 * vh * nl / dot(n, h); const L = env(l); for (let k = 0; k < 3; k++) s[k] += L[k] * w / N; e += w / N; }
  return { s, e }; }
// Karis prefilter with N = V = d
function prefilter(d, a) { const [tx, ty] = frame(d); const s = [0, 0, 0]; let wsum = 0;
  for (let i = 0; i < N; i++) { const h = ggxH([(i + 0.5) / N, radinv(i)], a, d, tx, ty); const nh = dot(d, h); const l = [0, 1, 2].map((k) => 2 * nh * h[k] - d[k]); const nl = dot(d, l); if (nl <= 0) continue; const L = env(l); for (let k = 0; k < 3; k++) s[k] += L[k] * nl; wsum += nl; }
  return s.map((x) => x / wsum); }
// E(mu) for F = 1 (directional albedo) by the same estimator with the uniform environment
const Ecache = new Map();
function E(mu, a) { const key = Math.round(mu * 64); if (Ecache.has(key)) return Ecache.get(key); const m = Math.max(key / 64, 1e-3);
  const v = [Math.sqrt(1 - m * m), 0, m]; const n = [0, 0, 1]; const [tx, ty] = frame(n); let e = 0;
  for (let i = 0; i < N; i++) { const h = ggxH([(i + 0.5) / N, radinv(i)], a, n, tx, ty); const vh = dot(v, h); const nl = 2 * vh * h[2] - v[2]; if (nl <= 0 || vh <= 0) continue; e += Vis(nl, m, a) * 4 * vh * nl / h[2] / N; }
  Ecache.set(key, e); return e; }
// The multiple-scattering lobe's environment integral (Kulla & Conty 2017): ∫ L (1 − E(μl)) μl dl / (π (1 − Eavg))
function truthMS(n, a) { const [tx, ty] = frame(n); const s = [0, 0, 0]; let w = 0; const M = 4096;
  for (let i = 0; i < M; i++) { const u = [(i + 0.5) / M, radinv(i)]; const ct = Math.sqrt(1 - u[0]), st = Math.sqrt(u[0]), phi = 2 * Math.PI * u[1]; // cosine sampling
    const l = [0, 1, 2].map((k) => tx[k] * st * Math.cos(phi) + ty[k] * st * Math.sin(phi) + n[k] * ct); const g = 1 - E(ct, a); const L = env(l); for (let k = 0; k < 3; k++) s[k] += L[k] * g; w += g; }
  return s.map((x) => x / w); }
const irr = (n) => prefilter(n, 1.0); // α = 1, N = V: the cosine-weighted mean = E/π
const mean3 = (x) => (x[0] + x[1] + x[2]) / 3;
const rough = Number(process.argv[3] || 1);
const centre = job.probes[8 + Math.round(rough * 4)];
const a = rough * rough;
const bends = { R: 0, 'a^2 (three/Filament)': a * a, 'frostbite': 1 - (1 - a) * (Math.sqrt(1 - a) + a) };
const err = Object.fromEntries(Object.keys(bends).map((k) => [k, 0])); const aerr = Object.fromEntries(Object.keys(bends).map((k) => [k, 0])); let ms_oa = 0, ms_na = 0; let ms_old = 0, ms_new = 0, tot = 0, cnt = 0;
const vdir = norm(centre.map((c, k) => eye[k] - c));
const [bx, by] = frame(vdir);
for (let i = 0; i < 120; i++) { // normals over the visible cap
  const u = [(i + 0.5) / 120, radinv(i)]; const ct = Math.sqrt(1 - u[0] * 0.97), st = Math.sqrt(1 - ct * ct), phi = 2 * Math.PI * u[1];
  const n = [0, 1, 2].map((k) => bx[k] * st * Math.cos(phi) + by[k] * st * Math.sin(phi) + vdir[k] * ct);
  const p = centre.map((c, k) => c + 0.4 * n[k]); const v = norm(eye.map((e, k) => e - p[k])); const nv = dot(n, v); if (nv <= 0.01) continue;
  const t = truthSS(n, v, a); const tm = mean3(t.s); tot += tm; cnt++;
  const r = [0, 1, 2].map((k) => 2 * nv * n[k] - v[k]);
  for (const [k, b] of Object.entries(bends)) { const d = norm(r.map((x, j) => x * (1 - b) + n[j] * b)); const e1 = mean3(prefilter(d, a)) * t.e - tm; err[k] += e1; aerr[k] += Math.abs(e1); }
  const msT = mean3(truthMS(n, a)); const o1 = mean3(prefilter(r, a)) - msT, n1 = mean3(irr(n)) - msT; ms_old += o1; ms_new += n1; ms_oa += Math.abs(o1) / msT; ms_na += Math.abs(n1) / msT;
}
console.log(`roughness ${rough}: mean single-scatter radiance (F=1) ${ (tot / cnt).toFixed(4) } over ${cnt} normals`);
for (const k of Object.keys(err)) console.log(`  split sum along ${k}: mean signed error ${(err[k] / cnt).toFixed(4)} (${(100 * err[k] / tot).toFixed(1)}%), mean |error| ${(100 * aerr[k] / tot).toFixed(1)}% of the mean`);
console.log(`  multiple-scattering lobe: radiance(R) ${(ms_old / cnt).toFixed(4)}, irradiance/π ${(ms_new / cnt).toFixed(4)} (signed error vs the Kulla-Conty integral); mean |relative error| ${(100*ms_oa/cnt).toFixed(1)}% vs ${(100*ms_na/cnt).toFixed(1)}%`);
}

// A dielectric's single-scattering albedo with Schlick F0 = 0.04, exact (MC) vs the two split-sum weightings.
function fresnel() {
const N = 1 << 16;
const radinv = (i) => { let b = i >>> 0; b = ((b << 16) | (b >>> 16)) >>> 0; b = (((b & 0x55555555) << 1) | ((b & 0xAAAAAAAA) >>> 1)) >>> 0; b = (((b & 0x33333333) << 2) | ((b & 0xCCCCCCCC) >>> 2)) >>> 0; b = (((b & 0x0F0F0F0F) << 4) | ((b & 0xF0F0F0F0) >>> 4)) >>> 0; b = (((b & 0x00FF00FF) << 8) | ((b & 0xFF00FF00) >>> 8)) >>> 0; return b / 4294967296; };
const Vis = (nl, nv, a) => { const a2 = a * a; return 0.5 / (nl * Math.sqrt(nv * nv * (1 - a2) + a2) + nv * Math.sqrt(nl * nl * (1 - a2) + a2)); };
const f0 = 0.04;
for (const r of [0.05, 0.25, 0.5, 0.75]) { const a = r * r, a2 = a * a; const row = [];
  for (const nv of [0.1, 0.3, 0.6, 0.9]) { const v = [Math.sqrt(1 - nv * nv), 0, nv]; let A = 0, B = 0, EF = 0;
    for (let i = 0; i < N; i++) { const u0 = (i + 0.5) / N, phi = 2 * Math.PI * radinv(i); const ct = Math.sqrt((1 - u0) / (1 + (a2 - 1) * u0)), st = Math.sqrt(1 - ct * ct);
      const h = [st * Math.cos(phi), st * Math.sin(phi), ct]; const vh = v[0] * h[0] + v[2] * h[2]; const nl = 2 * vh * h[2] - v[2]; if (nl <= 0 || vh <= 0) continue;
      const g = Vis(nl, nv, a) * 4 * vh * nl / h[2] / N; const fc = Math.pow(1 - vh, 5); A += (1 - fc) * g; B += fc * g; EF += (f0 + (1 - f0) * fc) * g; }
    const ks = f0 + (Math.max(1 - r, f0) - f0) * Math.pow(1 - nv, 5);
    row.push(`n·v ${nv}: exact ${EF.toFixed(4)}, F0·A+B ${(f0 * A + B).toFixed(4)}, k_S·A+B ${(ks * A + B).toFixed(4)} (${(100 * ((ks * A + B) / EF - 1)).toFixed(0)}%)`); }
  console.log(`roughness ${r}: ${row.join('; ')}`); }
}

// SH9 irradiance vs the exact cosine integral for the three.js test environment (analytic).
function sh() {
const norm = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
function env(d) { const disc = (c, deg) => dot(d, norm(c)) >= Math.cos(deg * Math.PI / 180);
  if (disc([0.6, 0.55, 0.6], 14)) return [9, 8, 6.5]; if (disc([-0.9, 0.25, 0.2], 18)) return [1.6, 2.2, 3.0]; if (disc([0.2, 0.4, -0.9], 6)) return [14, 4, 2];
  if (d[1] >= 0) { const t = d[1]; return [0.55 - 0.25 * t, 0.62 - 0.15 * t, 0.75 + 0.1 * t]; } const t = -d[1]; return [0.30 - 0.15 * t, 0.26 - 0.13 * t, 0.22 - 0.12 * t]; }
const W = 1024, H = 512; const dirs = []; 
for (let y = 0; y < H; y++) { const lat = (0.5 - (y + 0.5) / H) * Math.PI; const dO = (2 * Math.PI / W) * (Math.PI / H) * Math.cos(lat);
  for (let x = 0; x < W; x++) { const phi = ((x + 0.5) / W - 0.5) * 2 * Math.PI; const d = [Math.cos(lat) * Math.cos(phi), Math.sin(lat), Math.cos(lat) * Math.sin(phi)]; dirs.push([d, env(d), dO]); } }
const Y = (d) => [0.282095, 0.488603 * d[1], 0.488603 * d[2], 0.488603 * d[0], 1.092548 * d[0] * d[1], 1.092548 * d[1] * d[2], 0.315392 * (3 * d[2] * d[2] - 1), 1.092548 * d[0] * d[2], 0.546274 * (d[0] * d[0] - d[1] * d[1])];
const A = [1, 2 / 3, 2 / 3, 2 / 3, 1 / 4, 1 / 4, 1 / 4, 1 / 4, 1 / 4];
const c = Array.from({ length: 9 }, () => [0, 0, 0]);
for (const [d, L, dO] of dirs) { const y = Y(d); for (let k = 0; k < 9; k++) for (let ch = 0; ch < 3; ch++) c[k][ch] += L[ch] * y[k] * dO * A[k]; }
let errs = [], rel = [];
for (let i = 0; i < 400; i++) { const u = (i + 0.5) / 400, ph = i * 2.39996; const z = 1 - 2 * u, r = Math.sqrt(1 - z * z); const n = [r * Math.cos(ph), z, r * Math.sin(ph)];
  const e = [0, 0, 0]; for (const [d, L, dO] of dirs) { const cs = dot(n, d); if (cs > 0) for (let ch = 0; ch < 3; ch++) e[ch] += L[ch] * cs * dO / Math.PI; }
  const y = Y(n); const s = [0, 1, 2].map((ch) => Math.max(0, c.reduce((a, ck, k) => a + ck[ch] * y[k], 0)));
  const m = (v) => (v[0] + v[1] + v[2]) / 3; errs.push(m(s) - m(e)); rel.push(Math.abs(m(s) - m(e)) / m(e)); }
const mean = (a) => a.reduce((x, y) => x + y, 0) / a.length;
console.log(`SH9 vs exact E/π over 400 normals: mean |rel| ${(100 * mean(rel)).toFixed(1)}%, max ${(100 * Math.max(...rel)).toFixed(1)}%`);
}
