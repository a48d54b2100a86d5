// Bundles the viewer into one HTML file: src/index.html with the uPlot style
// sheet, src/style.css and the esbuild bundle of src/main.js inlined.
//   node build.mjs --modules DIR/node_modules --out DIR/viewer.html
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';

const here = dirname(fileURLToPath(import.meta.url));
const { values } = parseArgs({ options: { modules: { type: 'string' }, out: { type: 'string' } } });
const modules = resolve(values.modules ?? join(here, 'node_modules'));
if (!values.out) {
  console.error('build.mjs: --out FILE is required');
  process.exit(2);
}
const esbuild = await import(pathToFileURL(join(modules, 'esbuild', 'lib', 'main.js')).href);
const result = await esbuild.build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  format: 'iife',
  minify: true,
  target: 'es2020',
  nodePaths: [modules],
  write: false,
  logLevel: 'warning',
  legalComments: 'eof',
});
// "</script" inside the bundle would end the inline <script> element.
const js = result.outputFiles[0].text.replaceAll('</script', '<\\/script');
const css = readFileSync(join(modules, 'uplot', 'dist', 'uPlot.min.css'), 'utf8') + '\n' +
  readFileSync(join(here, 'src', 'style.css'), 'utf8');
const page = readFileSync(join(here, 'src', 'index.html'), 'utf8')
  .replace('/*PUSHBENCH-STYLE*/', () => css)
  .replace('/*PUSHBENCH-BUNDLE*/', () => js);
writeFileSync(values.out, page);
