// `glint shader --lang wgsl` through a real WGSL compiler and a real WebGPU:
// Tint in the system's Chromium, headless, on SwiftShader (the launcher is
// browser.mjs, the explorer test's).
//
// 1. Tint: every model of the table, scaled:schlick and three formulas
//    (parameters named fn, let and var) compile with no error message
//    (createShaderModule, getCompilationInfo); --full programs for a few
//    also make a render pipeline (vs_main, fs_main: entry points and the
//    interface between them checked). A broken module must report an error.
// 2. Execution: each function as a compute shader over a dense set of c
//    (every f32 in [0, 1] at a stride, every f32 in [0.999, 1], and the
//    edges: -0, negatives, subnormals, 1, above 1) at n = 1, 10, 100, 1000,
//    read back and compared with glint's f32 (wgsl_ref, the C helper beside
//    this file's directory: tests/wgsl_ref.c) within the bound WGSL's
//    precision rules give (docs/SHADERS.md, "WGSL"): |wgsl - glint f32| <=
//    bound(wgsl vs the formula in double) + |glint f32 - double|. c < 0 must
//    give 0 and c > 1 what c = 1 gives. A shader with a sign flipped must
//    fail that comparison.
//
//   node test_wgsl.mjs --glint GLINT --ref WGSL_REF --out DIR [--chromium PATH]
//        [--stride S] [--models a,b,...]
//
// Prints the worst error per model (ULP of glint's f32, absolute, its c and
// n, its share of the bound) and writes DIR/wgsl-errors.json.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { launchBrowser } from './browser.mjs';

const args = process.argv.slice(2);
function option(name) {
    const i = args.indexOf(name);
    return i >= 0 && i + 1 < args.length ? args[i + 1] : undefined;
}
const glint = option('--glint') && path.resolve(option('--glint'));
const ref = option('--ref') && path.resolve(option('--ref'));
const out = option('--out') && path.resolve(option('--out'));
const stride = Number(option('--stride') || 1021);
if (!glint || !ref || !out || !(stride >= 1)) {
    console.error('usage: node test_wgsl.mjs --glint GLINT --ref WGSL_REF --out DIR ' +
        '[--chromium PATH] [--stride S] [--models a,b,...]');
    process.exit(2);
}
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });

let failures = 0;
function fail(message) {
    console.log(`FAIL: ${message}`);
    failures++;
}
const started = Date.now();
function note(message) {
    console.log(`[${((Date.now() - started) / 1000).toFixed(1)} s] ${message}`);
}

function run(cmd, argv) {
    const r = spawnSync(cmd, argv, { encoding: 'utf8', maxBuffer: 1 << 26 });
    if (r.status !== 0)
        throw new Error(`${path.basename(cmd)} ${argv.join(' ')}: exit ${r.status}: ` +
            `${r.error || r.stderr}`);
    return r.stdout;
}
const shader = (spec, ...more) => run(glint, ['shader', '--lang', 'wgsl', '-m', spec, ...more]);
// the name glint gives the function: the last "fn glint_..." of the text
const functionName = (src) => [...src.matchAll(/^fn (glint_\w+)\(c: f32, n: f32\) -> f32$/gm)]
    .pop()[1];

// ---- the cases -----------------------------------------------------------------
const rows = JSON.parse(run(glint, ['models', '--format', 'json'])).map((r) => r.name);
const formulas = [
    'c^(fn + let + var) ; fn = 2, let = 3, var = n',
    'kfn = c / (fn - fn c + c) ; fn = 0.5 n',
    'sel = (c < 0.5 ? 0 : exp2(-let (1 - c))) + min(c, var) (1 - c)^3 ; let = n, var = 0.25',
];
const only = option('--models') && option('--models').split(',');
const specs = only || [...rows, 'scaled:schlick', ...formulas];
const fullSpecs = only ? [] : ['schlick', 'sg', 'lyon', 'scaled:schlick', formulas[0]];

// ---- the browser, a page from file:// (WebGPU wants a secure context) ------------
const browser = await launchBrowser(option('--chromium'),
    ['--enable-unsafe-webgpu', '--use-webgpu-adapter=swiftshader']);
const page = await browser.newPage();
const blank = path.join(out, 'wgsl.html');
fs.writeFileSync(blank, '<!doctype html><meta charset="utf-8"><title>glint wgsl</title>\n');
await page.goto(pathToFileURL(blank).href);
page.setDefaultTimeout(120000);

const adapter = await page.evaluate(async () => {
    if (!navigator.gpu)
        return { error: 'no navigator.gpu' };
    const a = await navigator.gpu.requestAdapter();
    if (!a)
        return { error: 'no WebGPU adapter' };
    window.glintDevice = await a.requestDevice();
    window.glintDevice.addEventListener('uncapturederror',
        (e) => (window.glintUncaptured = (window.glintUncaptured || []).concat(e.error.message)));
    const info = a.info || {};
    return { vendor: info.vendor, architecture: info.architecture, description: info.description };
});
if (adapter.error) {
    console.log(`FAIL: WebGPU in Chromium: ${adapter.error}`);
    await browser.close();
    process.exit(1);
}
note(`WebGPU adapter: ${JSON.stringify(adapter)}`);

// Tint's messages for a module, and with full the render pipeline's
// validation error ('' when none).
async function compile(code, full) {
    return page.evaluate(async (code, full) => {
        const device = window.glintDevice;
        device.pushErrorScope('validation');
        const module = device.createShaderModule({ code });
        const info = await module.getCompilationInfo();
        let pipeline = '';
        if (full) {
            const attribute = (location) => ({
                arrayStride: 12, attributes: [{ shaderLocation: location, offset: 0,
                    format: 'float32x3' }],
            });
            device.createRenderPipeline({
                layout: 'auto',
                vertex: { module, entryPoint: 'vs_main', buffers: [attribute(0), attribute(1)] },
                fragment: { module, entryPoint: 'fs_main', targets: [{ format: 'rgba16float' }] },
                primitive: { topology: 'triangle-list' },
            });
        }
        const error = await device.popErrorScope();
        if (error)
            pipeline = error.message;
        return {
            messages: info.messages.map((m) => ({ type: m.type, text: m.message,
                line: m.lineNum })),
            pipeline,
        };
    }, code, full);
}

function checkCompiled(label, code, result) {
    const errors = result.messages.filter((m) => m.type === 'error');
    for (const m of result.messages.filter((m) => m.type !== 'error'))
        note(`${label}: Tint ${m.type}: ${m.text} (line ${m.line})`);
    if (errors.length)
        fail(`${label}: Tint: ${errors.map((m) => `line ${m.line}: ${m.text}`).join('; ')}\n${code}`);
    else if (result.pipeline)
        fail(`${label}: the render pipeline: ${result.pipeline}`);
    return !errors.length && !result.pipeline;
}

// ---- the values of c -------------------------------------------------------------
function cosines() {
    const bits = new Uint32Array(1);
    const f = new Float32Array(bits.buffer);
    const set = [];
    const one = 0x3f800000;
    for (let b = 0; b < one; b += stride) {
        bits[0] = b;
        set.push(f[0]);
    }
    const tail = new Uint32Array(new Float32Array([0.999]).buffer)[0];
    for (let b = tail; b <= one; b++) {
        bits[0] = b;
        set.push(f[0]);
    }
    // the edges: -0, negatives, subnormals, the smallest normal, 1, above 1
    set.push(-0, -1e-30, -1e-45, -0.25, -1, -3e38, 1e-45, 1e-40, 1.1754942e-38, 1.17549435e-38,
        1, 1.0000001, 1.5, 2, 1e30);
    return new Float32Array(set);
}
const cs = cosines();
const csFile = path.join(out, 'c.f32');
fs.writeFileSync(csFile, Buffer.from(cs.buffer));
const oneIndex = cs.indexOf(1);
note(`${cs.length} values of c (stride ${stride} in [0, 1], all of [0.999, 1], edges)`);
await page.evaluate((b64) => {
    const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
    window.glintCs = new Float32Array(bytes.buffer);
}, Buffer.from(cs.buffer).toString('base64'));

// The compute wrapper around an exported function: glint_out[i] = f(c[i], n).
function computeModule(src, name) {
    return `${src}
@group(0) @binding(0) var<storage, read> glint_cs: array<f32>;
@group(0) @binding(1) var<storage, read_write> glint_out: array<f32>;
@group(0) @binding(2) var<uniform> glint_n: vec4<f32>;

@compute @workgroup_size(64)
fn glint_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x + id.y * 65535u * 64u;
    if (i < arrayLength(&glint_cs)) {
        glint_out[i] = ${name}(glint_cs[i], glint_n.x);
    }
}
`;
}

// The module run at each n: {results: [base64 f32 per n], ms, messages}.
async function execute(code, ns) {
    return page.evaluate(async (code, ns) => {
        const device = window.glintDevice, cs = window.glintCs;
        device.pushErrorScope('validation');
        const module = device.createShaderModule({ code });
        const info = await module.getCompilationInfo();
        const pipeline = device.createComputePipeline({ layout: 'auto',
            compute: { module, entryPoint: 'glint_main' } });
        const S = GPUBufferUsage;
        const input = device.createBuffer({ size: cs.byteLength, usage: S.STORAGE | S.COPY_DST });
        device.queue.writeBuffer(input, 0, cs);
        const output = device.createBuffer({ size: cs.byteLength, usage: S.STORAGE | S.COPY_SRC });
        const readback = device.createBuffer({ size: cs.byteLength,
            usage: S.MAP_READ | S.COPY_DST });
        const uniform = device.createBuffer({ size: 16, usage: S.UNIFORM | S.COPY_DST });
        const bind = device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries: [
            { binding: 0, resource: { buffer: input } },
            { binding: 1, resource: { buffer: output } },
            { binding: 2, resource: { buffer: uniform } }] });
        const groups = Math.ceil(cs.length / 64);
        const results = [];
        let ms = 0;
        for (const n of ns) {
            const t0 = performance.now();
            device.queue.writeBuffer(uniform, 0, new Float32Array([n, 0, 0, 0]));
            const enc = device.createCommandEncoder();
            const pass = enc.beginComputePass();
            pass.setPipeline(pipeline);
            pass.setBindGroup(0, bind);
            pass.dispatchWorkgroups(Math.min(groups, 65535), Math.ceil(groups / 65535));
            pass.end();
            enc.copyBufferToBuffer(output, 0, readback, 0, cs.byteLength);
            device.queue.submit([enc.finish()]);
            await readback.mapAsync(GPUMapMode.READ);
            const bytes = new Uint8Array(readback.getMappedRange().slice(0));
            readback.unmap();
            ms += performance.now() - t0;
            let s = '';
            for (let i = 0; i < bytes.length; i += 0x8000)
                s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
            results.push(btoa(s));
        }
        const error = await device.popErrorScope();
        for (const b of [input, output, readback, uniform])
            b.destroy();
        return { results, ms, error: error ? error.message : '',
            messages: info.messages.filter((m) => m.type === 'error').map((m) => m.message) };
    }, code, ns);
}

// f32 ULP at |x| (2^-149 below the normal range), as glint counts them
function ulp32(x) {
    x = Math.abs(x);
    if (!(x >= 2 ** -126))
        return 2 ** -149;
    let e = Math.floor(Math.log2(x));
    if (2 ** e > x)
        e--;
    else if (2 ** (e + 1) <= x)
        e++;
    return 2 ** (e - 23);
}

// Compares one n's results with wgsl_ref's; the worst error and the first
// few values beyond the bound.
function compare(label, n, got, table) {
    // ULP where glint's result and c are normal: a subnormal may be flushed
    // (SwiftShader does), an error under 2^-126 that ULP would count in
    // millions; those are counted apart, their absolute error kept
    const worst = { ulp: 0, abs: 0, c: cs[0], got: got[0], want: table[0], share: 0, beyond: 0,
        first: [], flushed: 0 };
    for (let i = 0; i < cs.length; i++) {
        const c = cs[i], w = got[i], g = table[3 * i], v = table[3 * i + 1], b = table[3 * i + 2];
        const err = Math.abs(w - g), allowed = b + Math.abs(g - v);
        let ok = err <= allowed;
        if (c < 0 || Object.is(c, -0))
            ok = ok && (c < 0 ? w === 0 : true);
        if (c > 1)
            ok = ok && w === got[oneIndex];
        if (Number.isNaN(w) && !Number.isNaN(g))
            ok = false;
        if (!ok) {
            worst.beyond++;
            if (worst.first.length < 3)
                worst.first.push(`c ${c}: wgsl ${w}, glint f32 ${g}, bound ${allowed}`);
        }
        if (Math.abs(g) < 2 ** -126 || (c !== 0 && Math.abs(c) < 2 ** -126)) {
            worst.flushed += w !== g;
            if (err > worst.abs)
                worst.abs = err;
            continue;
        }
        const u = err / ulp32(g);
        if (u > worst.ulp || (Number.isNaN(err) && !Number.isNaN(worst.ulp))) {
            worst.ulp = u;
            worst.c = c;
            worst.got = w;
            worst.want = g;
        }
        if (err > worst.abs)
            worst.abs = err;
        if (allowed > 0 && err / allowed > worst.share)
            worst.share = err / allowed;
    }
    worst.n = n;
    return worst;
}

const ns = [1, 10, 100, 1000];
const report = [];
let computeMs = 0;

async function executeAndCompare(label, spec, src, expectFailure) {
    const name = functionName(src);
    const code = computeModule(src, name);
    const r = await execute(code, ns);
    if (r.messages.length || r.error) {
        fail(`${label}: the compute module: ${[...r.messages, r.error].join('; ')}`);
        return null;
    }
    computeMs += r.ms;
    const rows = [];
    for (let k = 0; k < ns.length; k++) {
        const tableFile = path.join(out, 'ref.f64');
        run(ref, [spec, String(ns[k]), csFile, tableFile]);
        const table = new Float64Array(fs.readFileSync(tableFile).buffer.slice(0));
        const bytes = Buffer.from(r.results[k], 'base64');
        const got = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.length / 4);
        rows.push(compare(label, ns[k], got, table));
    }
    const beyond = rows.reduce((s, w) => s + w.beyond, 0);
    if (expectFailure)
        return beyond;
    for (const w of rows)
        if (w.beyond)
            fail(`${label} at n = ${w.n}: ${w.beyond} values beyond the bound, e.g. ` +
                w.first.join('; '));
    const worst = rows.reduce((a, b) => (b.ulp > a.ulp ? b : a));
    const share = Math.max(...rows.map((w) => w.share));
    const maxAbs = Math.max(...rows.map((w) => w.abs));
    const flushed = rows.reduce((s, w) => s + w.flushed, 0);
    report.push({ model: spec, ulp: worst.ulp, abs: maxAbs, c: worst.c, n: worst.n,
        got: worst.got, want: worst.want, share, ms: r.ms, flushed,
        per_n: rows.map((w) => ({ n: w.n, ulp: w.ulp, abs: w.abs, c: w.c })) });
    note(`${label}: worst ${worst.ulp.toFixed(1)} ULP at c = ${worst.c}, n = ${worst.n} ` +
        `(wgsl ${worst.got}, glint f32 ${worst.want}); largest absolute ${maxAbs.toExponential(2)}; ` +
        `${(share * 100).toFixed(1)}% of the bound at most; ${flushed} subnormal values differ ` +
        `(flushed); ${r.ms.toFixed(0)} ms on the GPU`);
    return beyond;
}

try {
    // ---- 1. Tint ----------------------------------------------------------------
    let modules = 0;
    for (const spec of specs) {
        const src = shader(spec);
        modules++;
        if (!checkCompiled(`wgsl -m '${spec}'`, src, await compile(src, false)))
            continue;
        if (!src.includes(`fn ${functionName(src)}(c: f32, n: f32) -> f32`))
            fail(`wgsl -m '${spec}': no function`);
    }
    for (const spec of fullSpecs) {
        const src = shader(spec, '--full');
        modules++;
        checkCompiled(`wgsl --full -m '${spec}'`, src, await compile(src, true));
    }
    // the negative control: a broken module reports an error
    {
        const broken = shader('schlick').replace('(glint_c / (', '(glint_c / ;(');
        const r = await compile(broken, false);
        const said = r.messages.filter((m) => m.type === 'error').map((m) => m.text).join('; ');
        if (!/unable to parse right side of \/ expression/.test(said))
            fail(`a broken module (a '/' without its right side) should fail in Tint; it said '${said}'`);
        else
            note(`negative control: a broken module: Tint says '${said}'`);
        const wrongStage = shader('schlick', '--full').replace('@location(0) vec4<f32>',
            '@location(0) vec2<f32>');
        const p = await compile(wrongStage, true);
        if (!p.pipeline && !p.messages.some((m) => m.type === 'error'))
            fail('a --full program whose fragment output is a vec2 should fail the pipeline');
        modules += 2;
    }
    note(`Tint: ${modules} modules compiled (${specs.length} functions, ` +
        `${fullSpecs.length} --full programs, 2 broken ones)`);

    // ---- 2. execution -------------------------------------------------------------
    for (const spec of specs)
        await executeAndCompare(`wgsl -m '${spec}'`, spec, shader(spec), false);
    // the negative control: schlick with a sign flipped must fail the comparison
    {
        const flipped = shader('schlick').replace('(1.0f - glint_c)', '(1.0f + glint_c)');
        if (flipped === shader('schlick'))
            fail('the sign-flip control found nothing to flip in schlick\'s WGSL');
        const beyond = await executeAndCompare('schlick with a sign flipped', 'schlick', flipped,
            true);
        if (!(beyond > 0))
            fail('schlick with a sign flipped passed the comparison');
        else
            note(`negative control: schlick with a sign flipped: ${beyond} values beyond the bound`);
    }
    const uncaptured = await page.evaluate(() => window.glintUncaptured || []);
    for (const u of uncaptured)
        fail(`WebGPU: ${u}`);
} catch (e) {
    fail(`the test stopped: ${e.stack || e}`);
}
await browser.close();

fs.writeFileSync(path.join(out, 'wgsl-errors.json'), JSON.stringify({ adapter, stride,
    values: cs.length, ns, compute_ms: computeMs, models: report }, null, 1) + '\n');
console.log('\nmodel | worst ULP | at c | at n | wgsl | glint f32 | largest abs | of bound | ' +
    'subnormals flushed');
for (const r of report)
    console.log(`${r.model} | ${r.ulp.toFixed(2)} | ${r.c} | ${r.n} | ${r.got} | ${r.want} | ` +
        `${r.abs.toExponential(2)} | ${(r.share * 100).toFixed(1)}% | ${r.flushed}`);
note(`WebGPU compute: ${computeMs.toFixed(0)} ms for ${report.length + 1} functions x ` +
    `${ns.length} n x ${cs.length} values`);
if (failures) {
    console.log(`${failures} failure(s)`);
    process.exit(1);
}
console.log('wgsl: all checks passed');
