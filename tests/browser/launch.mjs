// Headless Chromium for the browser tests: Debian's /usr/bin/chromium driven
// by playwright-core (pinned, installed by tools/bootstrap.sh into
// .cache/node), WebGL2 on SwiftShader through ANGLE. Never a downloaded
// browser: executablePath is always the system one (GLINT_CHROMIUM overrides).
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const nodeModules = process.env.GLINT_NODE_MODULES || join(here, '..', '..', '.cache', 'node', 'node_modules');

export const chromiumPath = process.env.GLINT_CHROMIUM || '/usr/bin/chromium';
export const chromiumArgs = ['--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
                             '--ignore-gpu-blocklist'];

export async function launch() {
  const entry = join(nodeModules, 'playwright-core', 'index.mjs');
  if (!existsSync(entry)) throw new Error(`playwright-core is not installed at ${entry}: run tools/bootstrap.sh`);
  if (!existsSync(chromiumPath)) throw new Error(`no browser at ${chromiumPath}: run tools/bootstrap.sh (Debian's chromium)`);
  const { chromium } = await import(pathToFileURL(entry).href);
  return chromium.launch({ executablePath: chromiumPath, headless: true, args: chromiumArgs });
}
