// The explorer in a real browser: the system's Chromium, headless, driven by
// puppeteer-core. The page is the one `glint explore` writes, opened from
// file://. Every number the page shows is checked against the glint command
// of the same build; the lit object against `glint render`, with the PSNR
// computed here from glint's linear PFM (the sRGB formula written out
// below, not glint's code).
//
//   node test_explorer.mjs --glint GLINT --out DIR [--bench] [--docs-screenshot FILE]
//
// --bench: time many updates and print the medians only (docs/BENCHMARKS.md).
// --docs-screenshot FILE (or GLINT_EXPLORER_SCREENSHOT=FILE): also write
// the 1280x800 screenshot there (docs/explorer.png, the README's).
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import zlib from 'node:zlib';

import { freshFolder, launchBrowser, option, reporter } from './browser.mjs';

// ---- arguments -------------------------------------------------------------
const args = process.argv.slice(2);
const glint = option('--glint') && path.resolve(option('--glint'));
const out = option('--out') && path.resolve(option('--out'));
const bench = args.includes('--bench');
const docsShot = option('--docs-screenshot') || process.env.GLINT_EXPLORER_SCREENSHOT;
const chromium = option('--chromium');
if (!glint || !out) {
    console.error('usage: node test_explorer.mjs --glint GLINT --out DIR [--bench] ' +
        '[--docs-screenshot FILE]');
    process.exit(2);
}
freshFolder(out);

const { fail, note, finish } = reporter();
function check(condition, message) {
    if (!condition)
        fail(message);
    return condition;
}

// ---- glint, the command ------------------------------------------------------
function runGlint(argv, cwd = out) {
    const r = spawnSync(glint, argv, { cwd, encoding: 'utf8' });
    const stderr = r.error ? String(r.error) : r.stderr;
    return { status: r.status, stdout: r.stdout || '', stderr };
}

const explore = runGlint(['explore', '-o', path.join(out, 'page')]);
if (explore.status !== 0) {
    console.log(`FAIL: glint explore: exit ${explore.status}: ${explore.stderr.trim()}`);
    process.exit(1);
}
const indexPath = path.resolve(out, explore.stdout.trim());
const pageURL = pathToFileURL(indexPath).href;

// The metrics of `glint error --format json` for these specs at n, as a
// map "model@n" -> {key: value}; the keys in their order.
function glintError(specs, n) {
    const argv = ['error', '--format', 'json'];
    for (const s of specs)
        argv.push('-m', s);
    argv.push('-n', String(n));
    const r = runGlint(argv);
    if (r.status !== 0)
        throw new Error(`glint ${argv.join(' ')}: exit ${r.status}: ${r.stderr}`);
    return indexRows(JSON.parse(r.stdout), r.stdout);
}

// JSON rows -> {keys, rows: Map("model@n" -> Map(key -> text))}. The texts
// are taken from the JSON source, so that "null" and the digits are compared
// as written, not as JavaScript re-prints them.
function indexRows(rows, text) {
    const keys = rows.length ? Object.keys(rows[0]) : [];
    const map = new Map();
    const lines = text.split('\n').filter((l) => l.trim().startsWith('{'));
    rows.forEach((row, i) => {
        const cells = new Map();
        // "key": value pairs of the line, in order; values are numbers,
        // null, or strings without quotes inside (model names with quotes
        // are not used here)
        const pairs = [...lines[i].matchAll(/"([^"]+)": ("(?:[^"\\]|\\.)*"|[^,}]+)/g)];
        for (const [, key, value] of pairs)
            cells.set(key, value.startsWith('"') ? JSON.parse(value) : value.trim());
        map.set(`${row.model}@${row.n}`, cells);
    });
    return { keys, rows: map };
}

// ---- the browser -------------------------------------------------------------
const browser = await launchBrowser(chromium, ['--enable-unsafe-swiftshader',
    '--use-angle=swiftshader', '--allow-file-access-from-files']);
const page = await browser.newPage();
const problems = [];
page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'assert')
        problems.push(`console ${msg.type()}: ${msg.text()}`);
});
page.on('pageerror', (e) => problems.push(`page exception: ${e.message}`));
page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
page.on('request', (r) => {
    const url = r.url();
    if (!/^(file|data|blob):/.test(url))
        problems.push(`the page fetches ${url}`);
});
page.setDefaultTimeout(30000);
// The text each canvas was last drawn with (since its last clearRect): the
// plots' tick labels as they reach the pixels.
await page.evaluateOnNewDocument(() => {
    const proto = CanvasRenderingContext2D.prototype;
    const fillText = proto.fillText, clearRect = proto.clearRect;
    proto.fillText = function (text, ...rest) {
        (this.canvas.drawnTexts = this.canvas.drawnTexts || []).push(String(text));
        return fillText.call(this, text, ...rest);
    };
    proto.clearRect = function (...rest) {
        this.canvas.drawnTexts = [];
        return clearRect.apply(this, rest);
    };
});
await page.setViewport({ width: 1280, height: 800 });

async function load(fragment = '') {
    await page.goto('about:blank');
    await page.goto(pageURL + fragment);
    await page.waitForFunction(() => document.body.dataset.ready === '1', { timeout: 60000 });
    await settle();
}

// Waits until no update is pending: the update count stays put for two
// animation frames.
async function settle() {
    await page.evaluate(() => new Promise((resolve) => {
        let last = window.glintExplorer.updateCount, calm = 0;
        const tick = () => {
            const now = window.glintExplorer.updateCount;
            calm = now === last ? calm + 1 : 0;
            last = now;
            if (calm >= 3)
                resolve();
            else
                requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
    }));
}

// Runs `act`, then waits until the page has updated since and settled.
async function changed(act) {
    const before = await page.evaluate(() => window.glintExplorer.updateCount);
    await act();
    await page.waitForFunction((c) => window.glintExplorer.updateCount > c, { timeout: 20000 },
        before);
    await settle();
}

const state = () => page.evaluate(() => window.glintExplorer.state());

// table#metrics as {keys, rows: Map("model@n" -> Map(key -> data-value))}.
async function readTable() {
    const t = await page.evaluate(() => {
        const table = document.querySelector('table#metrics');
        if (!table)
            return null;
        const keys = [...table.querySelectorAll('thead th')].map((th) => th.textContent.trim());
        const rows = [...table.querySelectorAll('tbody tr')].map((tr) => ({
            model: tr.dataset.model,
            n: tr.dataset.n,
            cells: [...tr.querySelectorAll('td')].map((td) => [td.dataset.key, td.dataset.value]),
        }));
        return { keys, rows };
    });
    if (!t)
        return null;
    const rows = new Map();
    for (const r of t.rows)
        rows.set(`${r.model}@${Number(r.n)}`, new Map(r.cells));
    return { keys: t.keys, rows };
}

// Every cell of the page's table against glint error's: the same columns
// in the same order, the same rows, values within a relative 1e-9 (null
// where glint writes null).
let cellsChecked = 0, cellsIdentical = 0;
function compareTables(what, got, want) {
    if (!check(got, `${what}: no table#metrics`))
        return;
    check(JSON.stringify(got.keys) === JSON.stringify(want.keys),
        `${what}: columns ${JSON.stringify(got.keys)}, glint error's ${JSON.stringify(want.keys)}`);
    const gotRows = [...got.rows.keys()].sort(), wantRows = [...want.rows.keys()].sort();
    check(JSON.stringify(gotRows) === JSON.stringify(wantRows),
        `${what}: rows ${JSON.stringify(gotRows)}, glint error's ${JSON.stringify(wantRows)}`);
    for (const [row, cells] of want.rows) {
        const mine = got.rows.get(row);
        if (!mine)
            continue;
        for (const [key, value] of cells) {
            const v = mine.get(key);
            cellsChecked++;
            if (v === value) {
                cellsIdentical++;
                continue;
            }
            if (key === 'model') {
                fail(`${what}: ${row} model '${v}', glint error's '${value}'`);
                continue;
            }
            const a = Number(v), b = Number(value);
            const close = v !== undefined && v !== 'null' && value !== 'null' &&
                Number.isFinite(a) && Number.isFinite(b) &&
                Math.abs(a - b) <= 1e-9 * Math.max(Math.abs(a), Math.abs(b));
            check(close, `${what}: ${row} ${key} = ${v}, glint error: ${value}`);
        }
    }
}

// The fragment of a state, as the page writes it.
function fragment(parts) {
    return '#' + parts.map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&');
}

const formulaMine = 'mine = c / (0.5 n (1 - c^2) + n - n c + c)';
const formulaKmod = 'kmod = c / (k n (1 - c^2) + n - n c + c) ; k = 0.44';

async function addFormula(text) {
    const count = await page.$$eval('.formula-model', (rows) => rows.length);
    await page.click('#formula-new', { clickCount: 3 });
    await page.type('#formula-new', text);
    await changed(() => page.keyboard.press('Enter'));
    const now = await page.$$eval('.formula-model', (rows) => rows.length);
    check(now === count + 1, `typing '${text}' and Enter: ${now} formula rows, want ${count + 1}`);
}

async function setNText(value) {
    await page.click('#n-input', { clickCount: 3 });
    await page.type('#n-input', String(value));
    await page.keyboard.press('Enter');
    await page.$eval('#n-input', (el) => el.dispatchEvent(new Event('change', { bubbles: true })));
}

// n in the number box at once (one update, where typing gives one a key)
async function setNValue(value) {
    await page.$eval('#n-input', (el, v) => {
        el.value = String(v);
        el.dispatchEvent(new Event('input', { bubbles: true }));
        el.dispatchEvent(new Event('change', { bubbles: true }));
    }, value);
}

async function setChecked(name, on) {
    const is = await page.$eval(`#model-${name}`, (el) => el.checked);
    if (is !== on)
        await changed(() => page.click(`#model-${name}`));
}

// ---- the plots' axes ---------------------------------------------------------
// Each plot's axes (data-axes: the range, scale, format and tick count each
// was ticked with, and the labels drawn) against glint's tick function
// called through the page's module for the same axis: the same labels, in
// order, each drawn on that canvas.
async function checkAxes(what) {
    const plots = await page.evaluate(() => [...document.querySelectorAll('canvas[id^="plot-"]')]
        .map((c) => ({ id: c.id, axes: c.dataset.axes ? JSON.parse(c.dataset.axes) : null,
            texts: c.drawnTexts || [],
            glint: c.dataset.axes ? Object.fromEntries(Object.entries(JSON.parse(c.dataset.axes))
                .map(([k, a]) => [k, window.glintExplorer.ticks(a.scale, a.format, a.lo, a.hi,
                    a.max)])) : null })));
    check(plots.length === 4, `${what}: ${plots.length} plots, want 4`);
    const labels = {};
    for (const p of plots) {
        if (!check(p.axes, `${what}: ${p.id} has no data-axes`))
            continue;
        labels[p.id] = {};
        for (const k of ['x', 'y']) {
            const a = p.axes[k], t = p.glint[k];
            labels[p.id][k] = a.labels;
            if (!check(t, `${what}: ${p.id} ${k}: glint gives no ticks over [${a.lo}, ${a.hi}]`))
                continue;
            check(JSON.stringify(a.labels) === JSON.stringify(t.labels),
                `${what}: ${p.id} ${k} labels ${JSON.stringify(a.labels)}, ` +
                `glint's ${JSON.stringify(t.labels)}`);
            check(a.labels.length >= 2, `${what}: ${p.id} ${k}: ${a.labels.length} labels`);
            for (const l of a.labels)
                check(p.texts.includes(l), `${what}: ${p.id} ${k}: '${l}' was not drawn`);
        }
    }
    return labels;
}

// ---- the PSNR of the 3D view against glint render ---------------------------
function readPFM(file) {
    const buf = fs.readFileSync(file);
    // "PF\nW H\n-1.0\n" then little-endian float RGB, bottom row first
    let at = 0;
    const fields = [];
    while (fields.length < 4) {
        let end = at;
        while (buf[end] !== 0x0a && buf[end] !== 0x20)
            end++;
        if (end > at)
            fields.push(buf.toString('latin1', at, end));
        at = end + 1;
    }
    const [magic, w, h, scale] = fields;
    if (magic !== 'PF' || Number(scale) >= 0)
        throw new Error(`${file}: not a little-endian colour PFM`);
    const width = Number(w), height = Number(h);
    const data = new Float32Array(width * height * 3);
    for (let i = 0; i < data.length; i++)
        data[i] = buf.readFloatLE(at + 4 * i);
    return { width, height, data };
}

// sRGB's transfer function (IEC 61966-2-1), to 8 bits.
function srgbByte(linear) {
    const c = Math.min(1, Math.max(0, linear));
    const s = c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
    return Math.round(255 * s);
}

// A mask less its border: a pixel stays when it and its 8 neighbours are in.
function erode(mask, w, h) {
    const e = new Uint8Array(w * h);
    for (let y = 1; y < h - 1; y++)
        for (let x = 1; x < w - 1; x++) {
            let all = 1;
            for (let dy = -1; dy <= 1 && all; dy++)
                for (let dx = -1; dx <= 1 && all; dx++)
                    all = mask[(y + dy) * w + x + dx];
            e[y * w + x] = all;
        }
    return e;
}

// The canvas's drawing buffer, bottom row first (as readPixels gives it and
// as the PFM stores it), RGBA bytes.
async function readCanvas() {
    const r = await page.evaluate(() => {
        const canvas = document.getElementById('view3d');
        const gl = canvas.getContext('webgl2');
        const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
        const px = new Uint8Array(w * h * 4);
        const fb = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING);
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
        let s = '';
        for (let i = 0; i < px.length; i += 8192)
            s += String.fromCharCode.apply(null, px.subarray(i, i + 8192));
        return { w, h, cssW: canvas.width, cssH: canvas.height, data: btoa(s) };
    });
    return { ...r, data: Buffer.from(r.data, 'base64') };
}

// The view lit by `model` alone (view mode model) against glint render of
// the same scene, camera, light, geometry and size. light: "X,Y,Z" (a
// directional light, as the address gives it) or undefined (the default).
async function compareRender(scene, model, n, { cam = '30,20,3', light, geom = 'blinn' } = {}) {
    const what = `3D view of the ${scene} (${model}, n = ${n}, camera ${cam}, ` +
        `light ${light || 'default'}, ${geom})`;
    const parts = [['m', model], ['n', n], ['scene', scene], ['cam', cam], ['geom', geom],
        ['view', 'model'], ['vm', model], ['size', '480x360']];
    if (light)
        parts.push(['light', light]);
    await load(fragment(parts));
    const s = await state();
    const view = await readCanvas();
    check(view.w === 480 && view.h === 360 && view.cssW === 480 && view.cssH === 360,
        `${what}: drawing buffer ${view.w}x${view.h} (canvas ${view.cssW}x${view.cssH}), ` +
        'want 480x360');
    const pfm = path.join(out, `ref-${scene}.pfm`), png = path.join(out, `ref-${scene}.png`);
    const argv = ['render', scene, '-m', model, '-n', String(n), '--camera', cam,
        '--geometry', geom, '--size', '480x360', '--pfm', pfm, '-o', png];
    // the light the page lit with, when it is not glint render's default
    const lit = s && s.light ? (Array.isArray(s.light) ? s.light.join(',') : String(s.light)) : '';
    check(!light || lit.split(',').map(Number).join() === light.split(',').map(Number).join(),
        `${what}: the page's light is '${lit}'`);
    if (lit)
        argv.push('--light', `dir:${lit}`);
    const r = runGlint(argv);
    if (!check(r.status === 0, `glint ${argv.join(' ')}: exit ${r.status}: ${r.stderr}`))
        return;
    const ref = readPFM(pfm);
    if (!check(ref.width === view.w && ref.height === view.h, `${what}: sizes differ`))
        return;
    const w = ref.width, h = ref.height;
    // glint's background is exactly GLINT_RENDER_BACKGROUND, 0.012 in every
    // channel; the page's, whatever its corner pixel holds
    const bg = Math.fround(0.012);
    const refMask = new Uint8Array(w * h), viewMask = new Uint8Array(w * h);
    const corner = [view.data[0], view.data[1], view.data[2]];
    for (let i = 0; i < w * h; i++) {
        const d = ref.data;
        refMask[i] = d[3 * i] === bg && d[3 * i + 1] === bg && d[3 * i + 2] === bg ? 0 : 1;
        viewMask[i] = view.data[4 * i] === corner[0] && view.data[4 * i + 1] === corner[1] &&
            view.data[4 * i + 2] === corner[2] ? 0 : 1;
    }
    const a = erode(refMask, w, h), b = erode(viewMask, w, h);
    let count = 0, sum = 0, refCount = 0;
    for (let i = 0; i < w * h; i++) {
        refCount += a[i];
        if (!a[i] || !b[i])
            continue;
        count++;
        for (let c = 0; c < 3; c++) {
            const d = srgbByte(ref.data[3 * i + c]) - view.data[4 * i + c];
            sum += d * d;
        }
    }
    const mse = count ? sum / (3 * count) : NaN;
    const psnr = mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse);
    note(`${what}: PSNR ${psnr.toFixed(2)} dB over ${count} pixels ` +
        `(glint's object: ${refCount} pixels)`);
    check(count > 0.9 * refCount && count > 0.05 * w * h,
        `${what}: the page's object covers ${count} of glint's ${refCount} pixels`);
    check(psnr >= 40, `${what}: PSNR ${psnr.toFixed(2)} dB against glint render, want at least 40`);
}

// ---- FLIP of the 3D view against glint diff ----------------------------------------
// PNG, written and read here (8-bit RGB or RGBA, not interlaced): the frames
// the page holds go to glint diff as files, its FLIP map comes back.
const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++)
        c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
});
function crc32(buf) {
    let c = 0xffffffff;
    for (const b of buf)
        c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
}
function pngChunk(type, data) {
    const head = Buffer.alloc(8), tail = Buffer.alloc(4);
    head.writeUInt32BE(data.length, 0);
    head.write(type, 4, 'latin1');
    tail.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
    return Buffer.concat([head, data, tail]);
}
// rgba: 4 bytes a pixel, rows from the top; written as RGB (glint diff
// ignores alpha anyway)
function writePNG(file, width, height, rgba) {
    const raw = Buffer.alloc(height * (1 + 3 * width));
    for (let y = 0; y < height; y++)
        for (let x = 0; x < width; x++)
            for (let c = 0; c < 3; c++)
                raw[y * (1 + 3 * width) + 1 + 3 * x + c] = rgba[4 * (y * width + x) + c];
    const ihdr = Buffer.alloc(13);
    ihdr.writeUInt32BE(width, 0);
    ihdr.writeUInt32BE(height, 4);
    ihdr[8] = 8;
    ihdr[9] = 2;
    fs.writeFileSync(file, Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
        pngChunk('IHDR', ihdr), pngChunk('IDAT', zlib.deflateSync(raw)),
        pngChunk('IEND', Buffer.alloc(0))]));
}
// -> {width, height, rgb: 3 bytes a pixel}
function readPNG(file) {
    const buf = fs.readFileSync(file);
    let at = 8, width = 0, height = 0, type = -1;
    const idat = [];
    while (at < buf.length) {
        const len = buf.readUInt32BE(at), kind = buf.toString('latin1', at + 4, at + 8);
        const data = buf.subarray(at + 8, at + 8 + len);
        if (kind === 'IHDR') {
            width = data.readUInt32BE(0);
            height = data.readUInt32BE(4);
            if (data[8] !== 8 || (data[9] !== 2 && data[9] !== 6) || data[12] !== 0)
                throw new Error(`${file}: not an 8-bit RGB(A) PNG`);
            type = data[9];
        } else if (kind === 'IDAT') {
            idat.push(data);
        }
        at += 12 + len;
    }
    const bpp = type === 6 ? 4 : 3, stride = bpp * width;
    const raw = zlib.inflateSync(Buffer.concat(idat));
    const px = Buffer.alloc(height * stride), rgb = Buffer.alloc(3 * width * height);
    for (let y = 0; y < height; y++) {
        const f = raw[y * (stride + 1)], row = raw.subarray(y * (stride + 1) + 1);
        for (let i = 0; i < stride; i++) {
            const a = i >= bpp ? px[y * stride + i - bpp] : 0;
            const b = y ? px[(y - 1) * stride + i] : 0;
            const c = i >= bpp && y ? px[(y - 1) * stride + i - bpp] : 0;
            const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
            const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][f];
            px[y * stride + i] = (row[i] + pred) & 0xff;
        }
    }
    for (let i = 0; i < width * height; i++)
        for (let c = 0; c < 3; c++)
            rgb[3 * i + c] = px[bpp * i + c];
    return { width, height, rgb };
}

// glint diff's table (the default format) as {column: text}.
function diffTable(stdout) {
    const lines = stdout.trim().split('\n').map((l) => l.trim().split(/\s+/));
    return Object.fromEntries(lines[0].map((k, i) => [k, lines[1][i]]));
}

// The FLIP mean and median the 3D view shows for the pair it holds (the
// frames the module encoded, written here as PNG) against glint diff of
// those two files: the same digits, glint diff's table's. Then the FLIP
// view against glint diff's map, and FLIP's time in the page.
async function compareFlip(scene, model, n, view) {
    const what = `FLIP of the ${scene} (${model}, n = ${n}, view ${view})`;
    await load(fragment([['m', model], ['n', n], ['scene', scene], ['view', view],
        ['vm', model], ['size', '480x360']]));
    await page.waitForFunction(() => !document.getElementById('view-metrics').classList
        .contains('stale') && document.getElementById('view-flip-mean'), { timeout: 20000 });
    const shown = await page.evaluate(() => {
        const mean = document.getElementById('view-flip-mean');
        const label = mean.previousElementSibling;
        return { mean: mean.textContent, median: document.getElementById('view-flip-median')
            .textContent, value: Number(mean.dataset.value), label: label && label.textContent,
            tip: label && label.title, text: document.getElementById('view-metrics').textContent,
            frames: window.glintExplorer.loadedFrames() };
    });
    if (!check(shown.frames, `${what}: loadedFrames gave nothing`))
        return;
    check(shown.label === 'FLIP mean' && /FLIP/.test(shown.tip) && /glint diff/.test(shown.tip),
        `${what}: the value's label '${shown.label}', tooltip '${shown.tip}'`);
    const { width: w, height: h } = shown.frames;
    const refPng = path.join(out, `flip-${scene}-ref.png`);
    const testPng = path.join(out, `flip-${scene}-${model}.png`);
    writePNG(refPng, w, h, Buffer.from(shown.frames.reference, 'base64'));
    writePNG(testPng, w, h, Buffer.from(shown.frames.model, 'base64'));
    const mapPng = path.join(out, `flip-${scene}-map.png`);
    const r = runGlint(['diff', refPng, testPng, '-o', mapPng]);
    if (!check(r.status === 0, `${what}: glint diff: exit ${r.status}: ${r.stderr}`))
        return;
    const t = diffTable(r.stdout);
    check(shown.mean === t.flip_mean && shown.median === t.flip_median,
        `${what}: the page shows FLIP mean ${shown.mean} (median ${shown.median}), ` +
        `glint diff ${t.flip_mean} (${t.flip_median})`);
    const csv = runGlint(['diff', refPng, testPng, '--format', 'csv']).stdout.trim().split('\n');
    const mean9 = Number(csv[1].split(',')[csv[0].split(',').indexOf('flip_mean')]);
    check(Math.abs(shown.value - mean9) <= 1e-7 * mean9,
        `${what}: the page's FLIP mean ${shown.value}, glint diff's ${mean9}`);
    check(Number(t.flip_mean) > 0, `${what}: FLIP mean ${t.flip_mean}: the model is the reference?`);
    note(`${what}: the page's FLIP mean ${shown.mean} (median ${shown.median}), ` +
        `glint diff's ${t.flip_mean} (${t.flip_median}, csv ${mean9}); ${shown.text}`);
    // the FLIP view, pixel for pixel glint diff's map
    if (view === 'flip') {
        const map = readPNG(mapPng), canvas = await readCanvas();
        let off = 0;
        for (let y = 0; y < h; y++)
            for (let x = 0; x < w; x++)
                for (let c = 0; c < 3; c++)
                    off += map.rgb[3 * (y * w + x) + c] !==
                        canvas.data[4 * ((h - 1 - y) * w + x) + c];
        check(map.width === w && off === 0, `${what}: the FLIP view differs from glint diff's ` +
            `map in ${off} channels`);
        const shot = path.join(out, 'explorer-flip.png');
        await page.screenshot({ path: shot });
        note(`screenshot ${shot}`);
    }
    // FLIP's time in the page at this size: a load of the same pair, then
    // the FLIP view (FLIP and its magma), then the metrics (SSIM and the rest)
    const times = await page.evaluate(() => {
        const P = window.glintPage, v = P.view3d, [w, h] = v.size, t = [];
        for (let i = 0; i < 5; i++) {
            const t0 = performance.now();
            P.api.framesLoad(v.heap.ref, v.heap.img, w, h);
            const t1 = performance.now();
            P.api.framesShow(4, v.heap.out);
            const t2 = performance.now();
            P.api.free(P.api.framesMetrics());
            t.push([t1 - t0, t2 - t1, performance.now() - t2]);
        }
        return t;
    });
    const med = (k) => median(times.map((x) => x[k])).toFixed(1);
    note(`${what}: in the page at ${w}x${h}: load ${med(0)} ms, FLIP and its map ${med(1)} ms, ` +
        `the other metrics ${med(2)} ms (median of 5); the page's last metrics call ` +
        `${(await page.evaluate(() => window.glintExplorer.lastMetricsMs)).toFixed(1)} ms`);
}

// ---- the speed of an update -----------------------------------------------------
const median = (v) => {
    const s = [...v].sort((x, y) => x - y);
    return s[Math.floor(s.length / 2)];
};
const ms = (v) => `${median(v).toFixed(1)} ms (max ${Math.max(...v).toFixed(1)} ms)`;

async function timeUpdates(rounds) {
    const five = ['schlick', 'schlick-mod', 'sg', 'schlick2', 'lyon'];
    await load(fragment(five.map((m) => ['m', m]).concat([['n', 50]])));
    const nTimes = [], modelTimes = [], nParts = [], modelParts = [];
    // the page's own split of an update, when it gives one
    const parts = () => page.evaluate(() => window.glintExplorer.lastUpdateParts || null);
    const ns = [20, 35, 60, 90, 140, 210, 320, 480, 700, 950];
    for (let i = 0; i < rounds; i++) {
        await changed(() => setNValue(ns[i % ns.length]));
        nTimes.push(await page.evaluate(() => window.glintExplorer.lastUpdateMs));
        nParts.push(await parts());
        // a model off, then on again: the update that leaves five checked
        await setChecked('lyon', false);
        await setChecked('lyon', true);
        modelTimes.push(await page.evaluate(() => window.glintExplorer.lastUpdateMs));
        modelParts.push(await parts());
    }
    return { n: nTimes, model: modelTimes, nParts, modelParts };
}

// A step that throws (a selector not found, a timeout) ends the test as a
// failure with what was checked until then.
try {
    if (bench) {
        const t = await timeUpdates(21);
        console.log(`explorer update, five models (median of 21, max), headless Chromium:`);
        // "part median" for each part the page names
        const split = (list) => {
            if (!list.length || !list[0])
                return '';
            return ' = ' + Object.keys(list[0]).map((k) =>
                `${k} ${median(list.map((p) => Number(p[k]) || 0)).toFixed(1)}`).join(', ');
        };
        console.log(`  change of n:     ${ms(t.n)}${split(t.nParts)}`);
        console.log(`  change of model: ${ms(t.model)}${split(t.modelParts)}`);
        await browser.close();
        process.exit(problems.length ? 1 : 0);
    }

    // ---- 1. the defaults, from file:// ---------------------------------------------------
    note(`opening ${pageURL}`);
    await load();
    {
        const s = await state();
        for (const name of ['schlick', 'schlick-mod'])
            check(await page.$eval(`#model-${name}`, (el) => el.checked),
                `${name} is not checked by default`);
        check(s && Number(s.n) === 50, `default n: ${s && s.n}`);
        check(!(await page.$('#model-phong')), 'phong, the reference, has a checkbox');
        // every model of glint's table but the families has its checkbox and label
        const table = JSON.parse(runGlint(['models', '--format', 'json']).stdout);
        for (const m of table) {
            if (m.kind === 'family' || m.kind === 'reference')
                continue;
            const ok = await page.evaluate((name) => {
                const box = document.getElementById(`model-${name}`);
                const label = document.querySelector(`label[for="model-${name}"]`);
                return !!box && box.dataset.model === name && !!label;
            }, m.name);
            check(ok, `no checkbox with a label for ${m.name}`);
        }
        compareTables('the defaults', await readTable(),
            glintError(['schlick', 'schlick-mod'], 50));
        // the axes at n = 50, some by hand: the angle axis runs to 1.8 times
        // where cos^n = 1/255, 47.66 degrees, which steps of 10 degrees
        // tick 5 times (5 degrees: 10, more than 8); n over [1, 1000] is
        // its four decades
        const axes = await checkAxes('the defaults');
        const xmax = 1.8 * Math.acos(Math.pow(255, -1 / 50)) * 180 / Math.PI;
        check(Math.abs(xmax - 47.66) < 0.01, `the lobe's angle axis by hand: ${xmax}`);
        const tens = JSON.stringify(['0°', '10°', '20°', '30°', '40°']);
        for (const id of ['plot-lobe', 'plot-error'])
            check(axes[id] && JSON.stringify(axes[id].x) === tens,
                `the defaults: ${id} x labels ${JSON.stringify(axes[id] && axes[id].x)}, ` +
                `want ${tens}`);
        const decades = JSON.stringify(['1', '10', '100', '1000']);
        check(axes['plot-epi'] && JSON.stringify(axes['plot-epi'].x) === decades,
            `the defaults: plot-epi x labels ${JSON.stringify(axes['plot-epi'] &&
                axes['plot-epi'].x)}, want ${decades}`);
        // the signed error's negative labels with glint's minus, U+2212
        check(axes['plot-error'] && axes['plot-error'].y.some((l) => l.startsWith('\u2212')),
            `the defaults: plot-error y labels ${JSON.stringify(axes['plot-error'] &&
                axes['plot-error'].y)} have no U+2212 minus`);
    }

    // ---- 2. the state through the UI: checkboxes, formulas, the number box, the slider ----
    await setChecked('sg', true);
    await setChecked('schlick', false);
    await setChecked('kuijk-blake', true);
    await addFormula(formulaMine);
    await addFormula(formulaKmod);
    const uiModels = ['schlick-mod', 'sg', 'kuijk-blake', formulaMine, formulaKmod];
    await changed(() => setNText(100));
    compareTables('UI, n = 100', await readTable(), glintError(uiModels, 100));
    {
        const hash = decodeURIComponent(await page.evaluate(() => location.hash));
        for (const part of ['m=sg', 'm=kuijk-blake', 'n=100', `f=${formulaMine}`])
            check(hash.includes(part), `the address does not hold '${part}': ${hash}`);
        check(!/(^|[#&])m=schlick(&|$)/.test(hash), `the address still holds schlick: ${hash}`);
    }
    // the slider, set three quarters of the way
    await changed(() => page.$eval('#n-slider', (el) => {
        const min = Number(el.min), max = Number(el.max), step = Number(el.step) || 0;
        let v = min + 0.75 * (max - min);
        if (step)
            v = min + Math.round((v - min) / step) * step;
        el.value = String(v);
        el.dispatchEvent(new Event('input', { bubbles: true }));
        el.dispatchEvent(new Event('change', { bubbles: true }));
    }));
    const sliderN = Number((await state()).n);
    check(sliderN > 1 && sliderN < 1000 && sliderN !== 100, `the slider gave n = ${sliderN}`);
    const boxN = Number(await page.$eval('#n-input', (el) => el.value));
    check(Math.abs(boxN - sliderN) <= 1e-6 * sliderN,
        'the number box does not show the slider\'s n');
    compareTables(`UI, slider n = ${sliderN}`, await readTable(), glintError(uiModels, sliderN));

    // a fit: kmod's k for rms at the slider's n, the metric chosen in the page,
    // against glint fit's; then the table with the fitted value, against
    // glint error of the spec the page now holds
    {
        await changed(() => page.select('#fit-metric', 'rms'));
        const kmodRow = async (fn) => page.$$eval('.formula-model', fn);
        const index = await kmodRow((rows) => rows.findIndex((r) =>
            r.querySelector('input.formula-text').value.trim().startsWith('kmod')));
        const rows = await page.$$('.formula-model');
        if (check(index >= 0, 'no formula row for kmod')) {
            const button = await rows[index].$('button.fit[data-param="k"]');
            if (check(button, 'kmod: no button.fit[data-param=k]')) {
                await changed(() => button.click());
                const k = Number(await rows[index].$eval('input[type=number][data-param="k"]',
                    (el) => el.value));
                const r = runGlint(['fit', '-m', formulaKmod, '-n', String(sliderN),
                    '--metric', 'rms', '--format', 'json']);
                const want = r.status === 0 ? JSON.parse(r.stdout)[0].k : NaN;
                check(Math.abs(k - want) <= 1e-6 * Math.abs(want),
                    `the page's fit of k: ${k}, glint fit's ${want}`);
                note(`fit of kmod's k for rms at n = ${sliderN}: the page's ${k}, ` +
                    `glint fit's ${want}`);
                // (the address's f=, which the page writes on every change)
                const specs = await page.evaluate(() => location.hash.slice(1).split('&')
                    .filter((p) => p.startsWith('f=')).map((p) => decodeURIComponent(p.slice(2))));
                const spec = specs.find((f) => f.trim().startsWith('kmod'));
                check(spec && spec !== formulaKmod, `the fitted kmod in the state: '${spec}'`);
                if (spec)
                    compareTables('after the fit', await readTable(),
                        glintError(['schlick-mod', 'sg', 'kuijk-blake', formulaMine, spec],
                            sliderN));
            }
        }
    }

    // the commands the page gives, run in the shell with this build's glint
    {
        const cmd = (await page.$eval('#command-error', (el) => el.textContent)).trim();
        check(cmd.startsWith('glint error '), `#command-error: '${cmd}'`);
        check(!!(await page.$('#command-error ~ button.copy, #command-error + button.copy')) ||
            (await page.$$('button.copy')).length >= 2, 'no copy button beside the commands');
        const bin = path.join(out, 'bin');
        fs.mkdirSync(bin, { recursive: true });
        fs.rmSync(path.join(bin, 'glint'), { force: true });
        fs.symlinkSync(path.resolve(glint), path.join(bin, 'glint'));
        const env = { ...process.env, PATH: `${bin}:${process.env.PATH}` };
        const r = spawnSync('sh', ['-c', cmd], { cwd: out, env, encoding: 'utf8' });
        if (check(r.status === 0, `#command-error in the shell: exit ${r.status}: ${r.stderr}`))
            compareTables('#command-error run in the shell', await readTable(),
                indexRows(JSON.parse(r.stdout), r.stdout));
        const compare = (await page.$eval('#command-compare', (el) => el.textContent)).trim();
        check(compare.startsWith('glint compare '), `#command-compare: '${compare}'`);
        const c = spawnSync('sh', ['-c', compare], { cwd: out, env, encoding: 'utf8' });
        check(c.status === 0 && fs.existsSync(path.join(out, 'glint-compare.png')),
            `#command-compare in the shell: exit ${c.status}: ${c.stderr}`);
    }

    // ---- 3. a bad formula: the message and the caret, and everything else goes on ----
    {
        const bad = 'bad = c / (n -';
        const cli = runGlint(['eval', '-m', bad, '-n', '10', '--cos', '0.5']);
        const first = cli.stderr.split('\n')[0];
        const message = first.replace(/^glint eval: -m: /, '');
        const position = Number((/at position (\d+)/.exec(first) || [])[1]);
        await page.$$eval('.formula-model input.formula-text', (inputs, text) => {
            const el = inputs[inputs.length - 1];
            el.value = text;
            el.dispatchEvent(new Event('input', { bubbles: true }));
            el.dispatchEvent(new Event('change', { bubbles: true }));
        }, bad);
        await settle();
        const shown = await page.$$eval('.formula-model', (rows) => {
            const err = rows[rows.length - 1].querySelector('.formula-error');
            if (!err)
                return null;
            const pre = err.querySelector('pre');
            return {
                visible: !err.hidden && getComputedStyle(err).display !== 'none' &&
                    err.getClientRects().length > 0,
                text: err.textContent,
                pre: pre ? pre.textContent : null,
            };
        });
        if (check(shown, 'a bad formula: no .formula-error')) {
            check(shown.visible, 'a bad formula: its .formula-error is hidden');
            check(shown.text.includes(message),
                `a bad formula: '${shown.text.trim()}' lacks glint's '${message}'`);
            const lines = (shown.pre || '').split('\n').filter((l) => l.trim() !== '');
            const caretLine = lines.find((l) => /^\s*\^\s*$/.test(l));
            check(lines.length >= 2 && caretLine,
                `a bad formula: no text and caret: ${JSON.stringify(shown.pre)}`);
            // the caret under the place glint names, when the text is shown as typed
            if (caretLine && lines[0].trim() === bad.trim()) {
                const indent = lines[0].length - lines[0].trimStart().length;
                check(caretLine.indexOf('^') - indent === position,
                    `a bad formula: the caret at ${caretLine.indexOf('^') - indent}, ` +
                    `glint's at ${position}`);
            }
        }
        // the other views go on: a new n updates the table of the good models
        const badModels = ['schlick-mod', 'sg', 'kuijk-blake', formulaMine];
        await changed(() => setNText(7.5));
        compareTables('with a bad formula, n = 7.5', await readTable(), glintError(badModels, 7.5));
        // a bad n is shown as such; the views keep the last good one
        await setNText(-3);
        await settle();
        check(await page.$eval('#n-input', (el) => el.classList.contains('invalid')),
            'n = -3: #n-input is not invalid');
        check((await page.$eval('#n-error', (el) => el.textContent)).trim() !== '',
            'n = -3: #n-error is empty');
        const kept = Number((await state()).n);
        check(kept === 7.5, `n = -3: the state's n became ${kept}`);
        compareTables('after a bad n', await readTable(), glintError(badModels, 7.5));
    }

    // ---- 4. the state through the address ------------------------------------------------
    {
        const two = 'two = exp(-(s n + a) (1 - c)) ; s = 1, a = 0.775';
        const f = fragment([['m', 'lyon'], ['m', 'schlick2'], ['m', 'ue4-mobile'],
            ['f', formulaKmod], ['f', two], ['n', 1000]]);
        await load(f);
        for (const [name, on] of [['lyon', true], ['schlick2', true], ['ue4-mobile', true],
            ['schlick', false], ['schlick-mod', false]])
            check(await page.$eval(`#model-${name}`, (el) => el.checked) === on,
                `from the address: ${name} ${on ? 'not ' : ''}checked`);
        compareTables('from the address, n = 1000', await readTable(),
            glintError(['lyon', 'schlick2', 'ue4-mobile', formulaKmod, two], 1000));
        // a bad n in the address: shown in the n box as such, the views at the default n
        await load(fragment([['m', 'sg'], ['n', -5]]));
        check(await page.$eval('#n-input', (el) => el.value.trim() === '-5' &&
            el.classList.contains('invalid')), 'n = -5 from the address: not shown as invalid');
        check((await page.$eval('#n-error', (el) => el.textContent)).trim() !== '',
            'n = -5 from the address: #n-error is empty');
        compareTables('from the address with n = -5', await readTable(), glintError(['sg'], 50));
        // hashchange: a new fragment on the open page
        await changed(() => page.evaluate(() => { location.hash = '#m=sg&m=schlick-mod&n=3'; }));
        compareTables('after hashchange, n = 3', await readTable(),
            glintError(['sg', 'schlick-mod'], 3));
        await checkAxes('after hashchange, n = 3');
    }

    // ---- 5. the 3D view against glint render ------------------------------------------
    await compareRender('sphere', 'schlick-mod', 50);
    await compareRender('teapot', 'schlick-mod', 50);
    await compareRender('teapot', 'sg', 200,
        { cam: '-70,35,2.5', light: '1,2,0.5', geom: 'phong' });
    await compareFlip('sphere', 'schlick-mod', 50, 'split');
    await compareFlip('teapot', 'sg', 200, 'model');
    await compareFlip('torus', 'schlick', 20, 'flip');
    {
        // nothing changes, nothing is drawn: idle frames, and the same n again
        const before = await page.evaluate(() => window.glintExplorer.renderCount);
        await page.evaluate(() => new Promise((r) => setTimeout(r, 500)));
        // (set at once: typed, "5" would come before "50")
        await setNValue((await state()).n);
        await settle();
        const after = await page.evaluate(() => window.glintExplorer.renderCount);
        check(after === before,
            `renderCount went from ${before} to ${after} while nothing changed`);
    }

    // ---- 6. the speed, and the screenshots ------------------------------------------------
    {
        const t = await timeUpdates(5);
        note(`update with five models: change of n ${median(t.n).toFixed(1)} ms, ` +
            `change of model ${median(t.model).toFixed(1)} ms (median of 5; ` +
            `${path.basename(process.argv[1])} --bench for more)`);
    }
    await load(fragment([['m', 'schlick'], ['m', 'schlick-mod'], ['m', 'sg'], ['f', formulaKmod],
        ['n', 50], ['scene', 'teapot'], ['view', 'split'], ['vm', 'schlick-mod']]));
    for (const [w, h] of [[1280, 800], [420, 900]]) {
        await page.setViewport({ width: w, height: h });
        await settle();
        const file = path.join(out, `explorer-${w}x${h}.png`);
        await page.screenshot({ path: file });
        note(`screenshot ${file}`);
        if (w === 1280) {
            // the whole page at that width: the README's picture
            const whole = path.join(out, `explorer-${w}-page.png`);
            await page.screenshot({ path: whole, fullPage: true });
            note(`screenshot ${whole}`);
            if (docsShot) {
                fs.copyFileSync(whole, docsShot);
                note(`screenshot ${docsShot}`);
            }
        }
    }

} catch (e) {
    fail(`the test stopped: ${e.stack || e}`);
}

await browser.close();
for (const p of problems)
    fail(p);
note(`${cellsChecked} table cells compared with glint error (${cellsIdentical} identical text)`);
finish('explorer');
