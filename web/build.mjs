// Bundles the dashboard: src/main.js (and the CSS it imports) into one app.js and app.css,
// index.html beside them, and the shipped cases (cases/*.yaml, cases/examples/*.yaml) built in
// as the module "shipped-cases", so the page offers them with no call of its own.
// Usage: node build.mjs --out DIR
import * as esbuild from 'esbuild';
import { copyFile, mkdir, readdir, readFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const outIndex = process.argv.indexOf('--out');
const out = outIndex > 0 ? path.resolve(process.argv[outIndex + 1]) : path.join(here, 'dist');

async function shippedCases() {
  const cases = {};
  for (const dir of ['cases', 'cases/examples']) {
    const abs = path.join(here, '..', dir);
    for (const f of (await readdir(abs)).sort())
      if (f.endsWith('.yaml')) cases[`${dir.replace(/^cases\/?/, '')}${dir === 'cases' ? '' : '/'}${f}`] = await readFile(path.join(abs, f), 'utf8');
  }
  return cases;
}

const shipped = {
  name: 'shipped-cases',
  setup(build) {
    build.onResolve({ filter: /^shipped-cases$/ }, () => ({ path: 'shipped-cases', namespace: 'shipped' }));
    build.onLoad({ filter: /.*/, namespace: 'shipped' }, async () => ({
      contents: JSON.stringify(await shippedCases()),
      loader: 'json',
    }));
  },
};

await mkdir(out, { recursive: true });
await esbuild.build({
  entryPoints: { app: path.join(here, 'src/main.js') },
  bundle: true,
  format: 'esm',
  minify: true,
  sourcemap: true,
  target: ['chrome110', 'firefox110', 'safari16'],
  outdir: out,
  plugins: [shipped],
  logLevel: 'warning',
});
await copyFile(path.join(here, 'index.html'), path.join(out, 'index.html'));
console.log(`dashboard built into ${out}`);
