// npm run build: web/src -> web/dist, plus uPlot from node_modules into dist/vendor. No bundler:
// the page is plain ES modules. dist/ is generated and git-ignored; `heave serve --web-root web/dist`
// serves it. uPlot's minified build (51 KB) is an IIFE that defines `var uPlot`; one appended
// `export default uPlot;` makes it an ES module (the unminified ESM build is 145 KB).
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';

const web = join(dirname(fileURLToPath(import.meta.url)), '..');
const src = join(web, 'src');
const dist = join(web, 'dist');
const require = createRequire(join(web, 'package.json'));
const uplotDir = join(dirname(require.resolve('uplot/package.json')), 'dist');
const uplotVersion = JSON.parse(readFileSync(join(uplotDir, '..', 'package.json'), 'utf8')).version;

rmSync(dist, { recursive: true, force: true });
cpSync(src, dist, { recursive: true });
mkdirSync(join(dist, 'vendor'), { recursive: true });

const iife = readFileSync(join(uplotDir, 'uPlot.iife.min.js'), 'utf8');
if (!/^(\/\*[^]*?\*\/\s*)?var uPlot\s*=/.test(iife)) {
  throw new Error('uPlot.iife.min.js no longer starts with "var uPlot =": update web/scripts/build.mjs');
}
writeFileSync(join(dist, 'vendor', 'uplot.js'), `${iife.trimEnd()}\nexport default uPlot;\n`);
cpSync(join(uplotDir, 'uPlot.min.css'), join(dist, 'vendor', 'uplot.css'));
cpSync(join(uplotDir, '..', 'LICENSE'), join(dist, 'vendor', 'uplot.LICENSE.txt'));

let bytes = 0, files = 0;
const walk = (d) => {
  for (const f of readdirSync(d)) {
    const p = join(d, f);
    if (statSync(p).isDirectory()) walk(p);
    else { bytes += statSync(p).size; files += 1; }
  }
};
walk(dist);
console.log(`web: built ${files} files, ${(bytes / 1024).toFixed(0)} KiB, into ${dist} (uPlot ${uplotVersion})`);
