// Loads a local HTML page in headless Chromium and fails on anything a reader
// would see as broken: a console error, an uncaught page error, a request
// that failed (a missing file, an HTTP status >= 400), or an <img> that is not
// decoded (complete && naturalWidth > 0). Prints what it checked.
//   node tests/browser/page_check.mjs PAGE.html
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch } from './launch.mjs';

const page_path = process.argv[2];
if (!page_path) {
  console.error('usage: node page_check.mjs PAGE.html');
  process.exit(2);
}
const url = pathToFileURL(resolve(page_path)).href;
const problems = [];
let requests = 0;

const browser = await launch();
try {
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('request', () => ++requests);
  page.on('requestfailed', (r) => problems.push(`failed request: ${r.url()} (${r.failure()?.errorText ?? 'unknown'})`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`failed request: ${r.url()} (HTTP ${r.status()})`); });
  const response = await page.goto(url, { waitUntil: 'load' });
  if (!response) problems.push(`no response for ${url}`);
  // Lazy images would not load in a headless viewport: make them eager, then
  // wait for every decode to settle.
  const images = await page.evaluate(async () => {
    const imgs = [...document.images];
    for (const img of imgs) img.loading = 'eager';
    await Promise.all(imgs.map((img) => img.decode().catch(() => {})));
    return imgs.map((img) => ({ src: img.getAttribute('src'), complete: img.complete, width: img.naturalWidth,
                                height: img.naturalHeight }));
  });
  for (const img of images)
    if (!img.complete || img.width === 0) problems.push(`image not decoded: ${img.src}`);
  const decoded = images.filter((i) => i.complete && i.width > 0);
  console.log(`page_check: ${page_path}: ${requests} requests, ${images.length} images ` +
              `(${decoded.length} decoded: ${decoded.map((i) => `${i.src} ${i.width}x${i.height}`).join(', ') || 'none'})`);
} finally {
  await browser.close();
}
for (const p of problems) console.log(`page_check: FAIL: ${p}`);
console.log(problems.length ? `page_check: FAIL: ${problems.length} problems` : 'page_check: ok');
process.exit(problems.length ? 1 : 0);
