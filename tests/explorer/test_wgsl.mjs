// `glint shader --lang wgsl` through a real WGSL compiler: Tint in the
// system's Chromium, headless, on SwiftShader (the launcher is browser.mjs,
// the explorer test's). Every model of the table, scaled:schlick and three
// formulas (parameters named fn, let and var) compile with no error message
// (createShaderModule, getCompilationInfo); --full programs for a few also
// make a render pipeline (vs_main, fs_main: entry points and the interface
// between them checked). A broken module must report an error.
//
// Running the functions value by value is glint's own: `glint shader --check
// --lang wgsl` drives Chromium itself (src/gpu/webgpu.c), tested by
// tests/test_shader_check.c and test_shader_check.sh.
//
//   node test_wgsl.mjs --glint GLINT --out DIR [--chromium PATH] [--models a,b,...]
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { freshFolder, launchBrowser, option, reporter } from './browser.mjs';

const glint = option('--glint') && path.resolve(option('--glint'));
const out = option('--out') && path.resolve(option('--out'));
if (!glint || !out) {
    console.error('usage: node test_wgsl.mjs --glint GLINT --out DIR [--chromium PATH] ' +
        '[--models a,b,...]');
    process.exit(2);
}
freshFolder(out);

const { fail, note, finish } = reporter();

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

try {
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

    const uncaptured = await page.evaluate(() => window.glintUncaptured || []);
    for (const u of uncaptured)
        fail(`WebGPU: ${u}`);
} catch (e) {
    fail(`the test stopped: ${e.stack || e}`);
}
await browser.close();

finish('wgsl');
