// The race: wfc's wasm decoder against Draco's (draco3d) in one headless
// Chromium page, on the corpus meshes with at least 1000 faces and the large
// Loop-subdivided ones, at the same quantization. Writes bench/web/RESULTS.md
// and bench/web/results.csv (repository root). Not part of CI.
//
//   npm run race --prefix web -- --corpus /work/shared/corpus [--bits 11] [--only a.obj,b.ply]
//        [--no-large] [--samples 15] [--out DIR]
//
// Streams: wfc from this tree's CLI (`wfc encode -q BITS --no-attributes`, default level 7),
// Draco from Debian's draco_encoder (`-qp BITS -cl 7`) on the same triangle
// mesh (the file as wfc reads it, through a lossless keep-order round trip to
// PLY, so that OFF files and STL welding reach Draco too). The native tools
// are built under web/build/ (the CLI with the codec's CMake; the large meshes
// with bench/'s wfc_write_subdivided, which needs OpenMesh). Run web/build.sh
// first.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync, statSync, rmSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { basename, join, resolve } from 'node:path';
import { cpus, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';

import { startServer } from '../tools/serve.mjs';
import { launchChromium, openPage } from '../test/browser/chromium.mjs';

const web = fileURLToPath(new URL('..', import.meta.url));
const repo = resolve(web, '..');

function parseArgs(argv) {
  const a = { bits: 11, minFaces: 1000, large: true, samples: 15, out: join(repo, 'bench/web'), only: null };
  for (let i = 0; i < argv.length; ++i) {
    const v = () => { if (i + 1 >= argv.length) throw new Error(`${argv[i]} needs a value`); return argv[++i]; };
    switch (argv[i]) {
      case '--corpus': a.corpus = resolve(v()); break;
      case '--bits': a.bits = Number(v()); break;
      case '--min-faces': a.minFaces = Number(v()); break;
      case '--only': a.only = v().split(','); break;
      case '--no-large': a.large = false; break;
      case '--samples': a.samples = Number(v()); break;
      case '--out': a.out = resolve(v()); break;
      default: throw new Error(`unknown option ${argv[i]}`);
    }
  }
  if (!a.corpus) throw new Error('usage: npm run race --prefix web -- --corpus DIR [--bits 11] [--only a,b] [--no-large] [--samples N] [--out DIR]');
  return a;
}

const log = (s) => process.stderr.write(`race: ${s}\n`);
const run = (cmd, args, opts = {}) => execFileSync(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'], maxBuffer: 1 << 26, ...opts }).toString();

function buildTools(work, wantLarge) {
  const native = join(work, 'native');
  log('building the native wfc CLI');
  run('cmake', ['-S', repo, '-B', native, '-DCMAKE_BUILD_TYPE=Release', '-DWFC_CODEC_ONLY=ON', '-DWFC_BUILD_IO=ON']);
  run('cmake', ['--build', native, '-j2', '--target', 'wfc_cli']);
  const tools = { cli: join(native, 'codec/wfc'), subdivide: null };
  if (wantLarge) {
    const full = join(work, 'native-bench');
    try {
      log('building bench/wfc_write_subdivided');
      run('cmake', ['-S', repo, '-B', full, '-DCMAKE_BUILD_TYPE=Release', '-DWFC_BUILD_TESTS=OFF']);
      run('cmake', ['--build', full, '-j2', '--target', 'wfc_write_subdivided']);
      tools.subdivide = join(full, 'bench/wfc_write_subdivided');
    } catch (e) {
      log(`no large meshes: bench/ does not build here (${String(e.stderr ?? e).split('\n')[0]})`);
    }
  }
  return tools;
}

function corpusMeshes(args) {
  const rows = readFileSync(join(args.corpus, 'STATS.tsv'), 'utf8').trim().split('\n').map((l) => l.split('\t'));
  const head = rows.shift();
  const file = head.indexOf('file'), faces = head.indexOf('F');
  return rows.map((r) => ({ name: r[file], path: join(args.corpus, r[file]), faces: Number(r[faces]), source: 'corpus' }))
    .filter((m) => m.faces >= args.minFaces && (!args.only || args.only.includes(m.name)))
    .sort((a, b) => a.name.localeCompare(b.name));
}

// Both streams of one mesh into dir (kept between runs, keyed by the input's size and mtime and the CLI's).
function encode(mesh, tools, bits, dir) {
  const key = `${statSync(mesh.path).size}-${statSync(mesh.path).mtimeMs}-${statSync(tools.cli).mtimeMs}-q${bits}-bare`;
  const base = join(dir, `${mesh.name}.q${bits}`);
  const wfc = `${base}.wfc`, drc = `${base}.drc`, stamp = `${base}.key`;
  if (!existsSync(stamp) || readFileSync(stamp, 'utf8') !== key || !existsSync(wfc) || !existsSync(drc)) {
    // Positions and faces only, for both (wfc, since format 6, would carry the files' normals, colours and other
    // values, of which draco_encoder's PLY reader keeps some and drops others).
    run(tools.cli, ['encode', '-i', mesh.path, '-o', wfc, '-q', String(bits), '--no-attributes', '--quiet']);
    const lossless = `${base}.lossless.wfc`, ply = `${base}.ply`;
    run(tools.cli, ['encode', '-i', mesh.path, '-o', lossless, '--lossless', '--keep-order', '--no-attributes', '--quiet']);
    run(tools.cli, ['decode', '-i', lossless, '-o', ply]);
    run('draco_encoder', ['-i', ply, '-o', drc, '-qp', String(bits), '-cl', '7']);
    rmSync(lossless); rmSync(ply);
    writeFileSync(stamp, key);
  }
  return { wfc, drc };
}

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); const m = s.length >> 1; return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2; };
const geomean = (xs) => Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);

function sizes() {
  const gz = (f) => gzipSync(readFileSync(f), { level: 9 }).length;
  const raw = (f) => statSync(f).size;
  const entry = (label, files) => ({ label, files: files.map((f) => basename(f)), raw: files.reduce((s, f) => s + raw(f), 0), gz: files.reduce((s, f) => s + gz(f), 0) });
  const nm = join(web, 'node_modules');
  return [
    entry('wfc (dist/wfc.wasm + dist/wfc.mjs)', [join(web, 'dist/wfc.wasm'), join(web, 'dist/wfc.mjs')]),
    entry('draco3d 1.5.9 (draco_decoder.wasm + draco_decoder_nodejs.js)', [join(nm, 'draco3d/draco_decoder.wasm'), join(nm, 'draco3d/draco_decoder_nodejs.js')]),
    entry('three\'s Draco (libs/draco/draco_decoder.wasm + draco_wasm_wrapper.js)', [join(nm, 'three/examples/jsm/libs/draco/draco_decoder.wasm'), join(nm, 'three/examples/jsm/libs/draco/draco_wasm_wrapper.js')]),
    entry('three\'s glTF-only Draco (libs/draco/gltf/)', [join(nm, 'three/examples/jsm/libs/draco/gltf/draco_decoder.wasm'), join(nm, 'three/examples/jsm/libs/draco/gltf/draco_wasm_wrapper.js')]),
  ];
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  if (!existsSync(join(web, 'dist/wfc.mjs'))) throw new Error('no web/dist/wfc.mjs: run web/build.sh first');
  const work = join(web, 'build/race');
  const streams = join(work, 'streams');
  mkdirSync(streams, { recursive: true });
  const tools = buildTools(join(web, 'build'), args.large);
  const meshes = corpusMeshes(args);
  const notes = [];
  if (args.large && tools.subdivide) {
    const largeDir = join(work, 'large');
    mkdirSync(largeDir, { recursive: true });
    if (!existsSync(join(largeDir, 'arm.obj_loop4.ply'))) {
      log('Loop-subdividing arm.obj (steps 3 and 4)');
      run(tools.subdivide, [args.corpus, 'arm.obj', '3,4', largeDir]);
    }
    for (const step of [3, 4]) {
      const name = `arm.obj_loop${step}`;
      meshes.push({ name, path: join(largeDir, `${name}.ply`), faces: 16618 * 4 ** step, source: 'large' });
    }
    notes.push('Large meshes: arm.obj after 3 and 4 Loop subdivision steps (bench/subdivision.cpp, OpenMesh LoopT), as in wfc_bench --large.');
  } else if (args.large) {
    notes.push('The large meshes were left out: bench/wfc_write_subdivided does not build on this machine (it needs OpenMesh).');
  }
  log(`${meshes.length} meshes: encoding (cached in ${streams})`);
  const failed = [];
  for (const m of meshes) {
    try {
      Object.assign(m, encode(m, tools, args.bits, streams));
    } catch (e) {
      failed.push(`${m.name}: ${String(e.stderr ?? e).trim().split('\n').pop()}`);
      m.skip = true;
    }
  }
  const raceable = meshes.filter((m) => !m.skip);

  const { server, url } = await startServer({ isolated: true, mounts: { '/streams/': streams, '/draco3d/': join(web, 'node_modules/draco3d') } });
  const loadBefore = loadavg()[0];
  const browser = await launchChromium();
  const errors = [];
  const rows = [];
  let setup;
  try {
    const page = await openPage(browser, `${url}/bench/race.html`, errors);
    await page.waitForFunction(() => window.raceReady === true);
    setup = await page.evaluate(() => window.race.setup());
    log(`${setup.agent}; cross-origin isolated: ${setup.isolated}; instantiation wfc ${setup.wfcInstantiateMs.toFixed(1)} ms, Draco ${setup.dracoInstantiateMs.toFixed(1)} ms`);
    for (const [i, m] of raceable.entries()) {
      const r = await page.evaluate((mesh, opts) => window.race.run(mesh, opts),
        { wfc: `/streams/${basename(m.wfc)}`, draco: `/streams/${basename(m.drc)}` },
        { samples: args.samples, budgetMs: m.faces >= 1e6 ? 12000 : 3000 });
      const row = {
        mesh: m.name, source: m.source, faces: m.faces,
        wfc_triangles: r.triangles.wfc, draco_triangles: r.triangles.draco,
        wfc_vertices: r.vertices.wfc, draco_vertices: r.vertices.draco,
        wfc_bytes: r.bytes.wfc, draco_bytes: r.bytes.draco,
        wfc_median_ms: median(r.times.wfc), wfc_min_ms: Math.min(...r.times.wfc),
        draco_median_ms: median(r.times.draco), draco_min_ms: Math.min(...r.times.draco),
        samples: r.times.wfc.length, wfc_batch: r.batch.wfc, draco_batch: r.batch.draco,
      };
      row.ratio = row.wfc_median_ms / row.draco_median_ms;
      row.min_ratio = row.wfc_min_ms / row.draco_min_ms;
      row.wfc_samples_ms = r.times.wfc.map((t) => t.toFixed(4)).join(' ');
      row.draco_samples_ms = r.times.draco.map((t) => t.toFixed(4)).join(' ');
      rows.push(row);
      log(`${i + 1}/${raceable.length} ${m.name}: wfc ${row.wfc_median_ms.toFixed(3)} ms, Draco ${row.draco_median_ms.toFixed(3)} ms, ratio ${row.ratio.toFixed(2)}`);
    }
  } finally {
    await browser.close();
    server.close();
  }
  if (errors.length) throw new Error(`page errors: ${errors.join('; ')}`);
  notes.push(`Machine load (1-minute load average) ${loadBefore.toFixed(1)} at the start of the timing and ${loadavg()[0].toFixed(1)} at its end, on ${cpus().length} cores shared with other builds: single samples are noisy, the alternation of the codecs spreads the drift over both.`);
  report(args, setup, rows, failed, notes);
}

function report(args, setup, rows, failed, notes) {
  mkdirSync(args.out, { recursive: true });
  const cols = Object.keys(rows[0]);
  const fmt = (v) => (typeof v === 'number' && !Number.isInteger(v) ? v.toFixed(4) : String(v));
  writeFileSync(join(args.out, 'results.csv'), [cols.join(','), ...rows.map((r) => cols.map((c) => fmt(r[c])).join(','))].join('\n') + '\n');
  const rev = (() => { try { return run('git', ['-C', repo, 'rev-parse', '--short', 'HEAD']).trim(); } catch { return 'unknown'; } })();
  // Changes to what was measured, not to this report's own files (written just above).
  const dirty = (() => { try { return run('git', ['-C', repo, 'status', '--porcelain', '--untracked-files=no', '--', '.', ':(exclude)bench/web']).trim() ? ' (with uncommitted changes)' : ''; } catch { return ''; } })();
  let version = '?';
  try { version = run(join(web, 'build/native/codec/wfc'), ['info', '-i', join(web, 'dist/demo.wfc')]).match(/format version (\d+)/)[1]; } catch { /* reported as ? */ }
  const corpus = rows.filter((r) => r.source === 'corpus');
  const large = rows.filter((r) => r.source === 'large');
  const mtri = (r, c) => (r.faces / r[`${c}_median_ms`] / 1000).toFixed(2);
  const s = sizes();
  const lines = [];
  lines.push('# wfc vs Draco: decoding in the browser (headless Chromium)', '');
  lines.push(`Written by \`npm run race --prefix web -- --corpus ${args.corpus}\` (web/bench/race.mjs) at git ${rev}${dirty}, format version ${version}, ${new Date().toISOString().slice(0, 10)}.`);
  lines.push('Until a release is tagged a format change replaces the format: rerun the command after each; these numbers are of the tree named above.', '');
  lines.push(`- Browser: ${setup.agent}, headless, SwiftShader, cross-origin isolated: ${setup.isolated} (fine timers); 2 shared cores.`);
  lines.push(`- Quantization ${args.bits} bits for both: \`wfc encode -q ${args.bits} --no-attributes\` (level 7, the default) and \`draco_encoder -qp ${args.bits} -cl 7\` (Debian's draco 1.5.5) on the same triangle mesh, positions and faces only; decoded by dist/wfc.wasm and by draco3d 1.5.9's draco_decoder.wasm.`);
  lines.push('- Timed span, the same for both: input bytes (a Uint8Array) to JS-owned Float32Array positions and Uint32Array indices (copies out of the wasm heap); Draco as three\'s DRACOLoader does it (a Decoder per decode, DecodeArrayToMesh, GetTrianglesUInt32Array, GetAttributeDataArrayForAllPoints).');
  lines.push('- Warm: each codec decodes each mesh for at least 200 ms first; then samples alternate between the codecs, each sample the mean of a batch of decodes lasting at least 40 ms; median and minimum over the samples (5 to ' + args.samples + ', within a time budget per mesh).');
  lines.push(`- Module instantiation, apart (fetch + compile + instantiate, once): wfc ${setup.wfcInstantiateMs.toFixed(1)} ms, Draco ${setup.dracoInstantiateMs.toFixed(1)} ms.`);
  for (const n of notes) lines.push(`- ${n}`);
  if (failed.length) lines.push(`- Left out (a stream could not be made): ${failed.join('; ')}.`);
  lines.push('', '## Summary', '');
  lines.push('ratio = wfc median decode time / Draco median decode time (below 1: wfc is faster); the ratio of the minimum times is less exposed to the other jobs on the machine.', '');
  lines.push('| meshes | count | geometric mean ratio | lowest | highest | geometric mean ratio of minimum times |', '| --- | ---: | ---: | ---: | ---: | ---: |');
  for (const [label, set] of [[`corpus, at least ${args.minFaces} faces`, corpus], ['large (Loop subdivisions)', large], ['all', rows]]) {
    if (!set.length) continue;
    const rs = set.map((r) => r.ratio);
    lines.push(`| ${label} | ${set.length} | ${geomean(rs).toFixed(2)} | ${Math.min(...rs).toFixed(2)} | ${Math.max(...rs).toFixed(2)} | ${geomean(set.map((r) => r.min_ratio)).toFixed(2)} |`);
  }
  lines.push('', '## Sizes of the decoders', '');
  lines.push('gzip -9 of the files (node zlib, level 9), as a server would send them.', '');
  lines.push('| decoder | files | bytes | gzipped |', '| --- | --- | ---: | ---: |');
  for (const e of s) lines.push(`| ${e.label} | ${e.files.join(' + ')} | ${e.raw} | ${e.gz} |`);
  lines.push('', '## Per mesh', '');
  lines.push('| mesh | faces | wfc bytes | Draco bytes | wfc median ms | wfc min ms | Draco median ms | Draco min ms | ratio | min ratio | wfc Mtri/s | Draco Mtri/s |');
  lines.push('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const r of rows) {
    lines.push(`| ${r.mesh} | ${r.faces} | ${r.wfc_bytes} | ${r.draco_bytes} | ${r.wfc_median_ms.toFixed(3)} | ${r.wfc_min_ms.toFixed(3)} | ${r.draco_median_ms.toFixed(3)} | ${r.draco_min_ms.toFixed(3)} | ${r.ratio.toFixed(2)} | ${r.min_ratio.toFixed(2)} | ${mtri(r, 'wfc')} | ${mtri(r, 'draco')} |`);
  }
  const differ = rows.filter((r) => r.wfc_triangles !== r.draco_triangles);
  if (differ.length) {
    lines.push('', `Triangle counts that differ between the two decodes (Draco drops degenerate faces; wfc keeps every face): ${differ.map((r) => `${r.mesh} (wfc ${r.wfc_triangles}, Draco ${r.draco_triangles})`).join(', ')}.`);
  }
  lines.push('', 'Mtri/s: faces / median time. Every sample (per-decode milliseconds) is in results.csv beside this file.', '');
  writeFileSync(join(args.out, 'RESULTS.md'), lines.join('\n'));
  log(`wrote ${join(args.out, 'RESULTS.md')} and results.csv`);
}

main().catch((e) => { console.error(`race: ${e.stack ?? e}`); process.exit(1); });
