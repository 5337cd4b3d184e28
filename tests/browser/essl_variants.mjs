// ESSL 3.00 in a real browser: compiles the sample library to a package,
// loads every essl300 variant into headless Chromium (WebGL2 on SwiftShader
// through ANGLE) with raw WebGL2, and requires every program to compile and
// link with empty logs. Every variant is then drawn and its pixels compared
// with the CPU reference shaded from the browser's own AOV pass
// (glint-webgl-reference compare); the verified set must cover every feature
// axis. The page uses the package's files only: module sources, reflection,
// the manifest's uniform record. A control (one variant with a value 1 % off)
// must fail the comparison. Scene data (mesh, camera, lights, probe,
// environment, textures) comes from glint-webgl-reference scene.
//   node essl_variants.mjs --glint GLINT --reference HELPER --work DIR MATERIAL.glint...
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch } from './launch.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name) => {
  const i = args.indexOf(name);
  if (i < 0 || i + 1 >= args.length) throw new Error(`missing ${name}`);
  const v = args[i + 1];
  args.splice(i, 2);
  return v;
};
const glint = opt('--glint'), reference = opt('--reference'), work = opt('--work');
const materials = args;
if (!materials.length) throw new Error('no material files');
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const run = (exe, argv) => execFileSync(exe, argv, { stdio: ['ignore', 'pipe', 'inherit'] }).toString();

// 1. The package, essl300 only.
const pkg = join(work, 'package');
run(glint, ['compile', ...materials, '-o', pkg, '--targets', 'essl300', '-q']);
const manifest = JSON.parse(readFileSync(join(pkg, 'manifest.json'), 'utf8'));

// 2. The scene, as plain data.
const sceneDir = join(work, 'scene');
run(reference, ['scene', sceneDir]);
const scene = JSON.parse(readFileSync(join(sceneDir, 'scene.json'), 'utf8'));
const blobs = {};
for (const f of [scene.vertices.file, scene.indices.file, scene.environment.file, scene.probe_distance.file,
                 ...Object.values(scene.textures).map((t) => t.file)])
  blobs[f] = readFileSync(join(sceneDir, f)).toString('base64');

// 3. Every variant with its sources, reflection and one material using it.
const variants = [];
for (const v of manifest.variants) {
  const m = manifest.materials.find((mat) => mat.variants.includes(v.key));
  const t = v.targets.essl300;
  if (!t || !t.vert || !t.frag) throw new Error(`variant ${v.name} has no essl300 modules`);
  variants.push({ key: v.key, name: v.name, material: m.name, uniforms: m.uniforms, features: v.features,
                  vertex: readFileSync(join(pkg, t.vert.file), 'utf8'), fragment: readFileSync(join(pkg, t.frag.file), 'utf8'),
                  reflection: JSON.parse(readFileSync(join(pkg, v.reflection.file), 'utf8')), draw: true });
}

// A control: one variant drawn again with its diffuse intensity 1 % too
// high. The comparison must fail it, or it could not see a shading error.
{
  const base = variants.find((v) => v.uniforms.diffuse_intensity && 'value' in v.uniforms.diffuse_intensity &&
                             !v.features.emissive && v.features.reflection === 'off' && v.features.precision === 'full');
  const uniforms = structuredClone(base.uniforms);
  uniforms.diffuse_intensity.value *= 1.01;
  variants.push({ ...base, name: `${base.name}+control`, uniforms, control: true });
}
const controlName = variants[variants.length - 1].name;

// 4. The browser.
const browser = await launch();
let out;
const pageErrors = [];
try {
  const page = await browser.newPage();
  page.on('pageerror', (e) => pageErrors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  await page.setContent('<!doctype html><title>glint essl300</title>');
  await page.addScriptTag({ path: join(here, 'webgl_variants.js') });
  out = await page.evaluate((input) => window.glintRunVariants(input), { scene, blobs, variants });
} finally {
  await browser.close();
}
const failures = [...pageErrors.map((e) => `page: ${e}`)];
let compiled = 0;
const programs = out.results.filter((r) => !r.name.endsWith('+control'));
for (const r of programs) {
  const logs = [r.vertex_log, r.fragment_log, r.program_log].map((l) => l.trim()).filter((l) => l);
  if (r.compiled && r.linked && !logs.length) ++compiled;
  else failures.push(`${r.name}: compiled ${r.compiled}, linked ${r.linked}, logs: ${logs.join(' | ') || '(none)'}`);
  if (r.gl_error) failures.push(`${r.name}: GL error ${r.gl_error} while drawing`);
}
console.log(`essl300 in ${out.version}, ${out.renderer}: ${compiled} of ${programs.length} variants compiled and linked with empty logs`);

// 5. Pixels against the reference, shaded from the browser's AOVs.
const resultsDir = join(work, 'results');
mkdirSync(resultsDir, { recursive: true });
const save = (name, b64) => writeFileSync(join(resultsDir, name), Buffer.from(b64, 'base64'));
for (const k of ['position', 'normal', 'uv']) save(`aov_${k}.f32`, out.aovs[k]);
const drawn = out.results.filter((r) => r.color);
drawn.forEach((r, i) => save(`color_${i}.f32`, r.color));
writeFileSync(join(resultsDir, 'results.json'), JSON.stringify({
  width: scene.width, height: scene.height,
  aov: { position: 'aov_position.f32', normal: 'aov_normal.f32', uv: 'aov_uv.f32' },
  variants: drawn.map((r, i) => ({ key: r.key, name: r.name, material: r.material, color: `color_${i}.f32`,
                                   control: r.name === controlName })),
}));
let compare = '';
let compareOk = true;
try {
  compare = run(reference, ['compare', resultsDir, ...materials]);
} catch (e) {
  compare = e.stdout ? e.stdout.toString() : String(e);
  compareOk = false;
}
process.stdout.write(compare);
const lines = compare.split('\n');
const passed = new Set(lines.filter((l) => l.startsWith('ok  ')).map((l) => l.split(/\s+/)[1]));
const failed = lines.filter((l) => l.startsWith('FAIL')).map((l) => l.split(/\s+/)[1]);
if (passed.has(controlName)) failures.push(`the control ${controlName} (diffuse intensity +1 %) passed: the comparison cannot see a shading error`);
else console.log(`control ${controlName} (diffuse intensity +1 %) failed the comparison, as it must`);
const realFailures = failed.filter((n) => n !== controlName);
if (realFailures.length) failures.push(`pixel comparison failed for ${realFailures.join(', ')}`);
if (!compareOk) failures.push('glint-webgl-reference compare failed (see above)');
passed.delete(controlName);

// 6. The verified set covers every feature axis of the sample library.
const axes = {};
const note = (axis, value) => (axes[axis] ??= new Map()).set(String(value), (axes[axis].get(String(value)) ?? 0) + 0);
const cover = (axis, value) => axes[axis].set(String(value), axes[axis].get(String(value)) + 1);
const axisValues = (f) => [
  ...['ambient', 'diffuse', 'specular', 'emissive'].map((t) => [`term ${t}`, f[t]]),
  ...['ambient', 'diffuse', 'specular', 'emissive'].map((t) => [`textured ${t}`, !!(f.textured && f.textured[t])]),
  ['specular model', f.specular ? f.specular_model : 'n/a'], ['reflection', f.reflection],
  ['correction', f.reflection === 'off' ? 'n/a' : f.correction], ['distance blur', f.distance_blur],
  ['lights', f.lights], ['precision', f.precision]];
for (const v of variants) if (!v.control) for (const [a, x] of axisValues(v.features)) note(a, x);
for (const v of variants) if (passed.has(v.name)) for (const [a, x] of axisValues(v.features)) cover(a, x);
const uncovered = [];
for (const [a, values] of Object.entries(axes))
  for (const [x, n] of values) if (n === 0) uncovered.push(`${a} = ${x}`);
if (uncovered.length) failures.push(`feature values no verified variant covers: ${uncovered.join(', ')}`);
console.log(`feature axes covered by the ${passed.size} variants verified by pixels: ` +
            Object.entries(axes).map(([a, v]) => `${a} {${[...v.keys()].join(', ')}}`).join('; '));

for (const f of failures) console.log(`FAIL: ${f}`);
console.log(failures.length ? `essl_variants: FAIL (${failures.length})` :
  `essl_variants: ok: ${compiled} compiled and linked, ${passed.size} verified by pixels`);
process.exit(failures.length ? 1 : 0);
