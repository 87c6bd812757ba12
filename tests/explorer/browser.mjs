// The browser tests' launcher: the system's Chromium, headless, driven by
// puppeteer-core from tests/explorer/node_modules (scripts/deps.sh: npm ci).
// test_explorer.mjs (the explorer's page) and test_wgsl.mjs (WGSL on
// WebGPU) both start it here.
import fs from 'node:fs';
import process from 'node:process';

// puppeteer-core, or a FAIL line naming what is missing and exit 1.
export async function loadPuppeteer() {
    try {
        return (await import('puppeteer-core')).default;
    } catch (e) {
        console.log(`FAIL: puppeteer-core cannot be loaded (${e.code || e.message}): ` +
            'scripts/deps.sh installs it (npm ci in tests/explorer)');
        process.exit(1);
    }
}

// The Chromium to run: --chromium PATH, else $GLINT_CHROMIUM, else Debian's.
export function chromiumPath(given) {
    return given || process.env.GLINT_CHROMIUM || '/usr/bin/chromium';
}

// Chromium, headless, with the given switches after --no-sandbox.
export async function launchBrowser(chromium, args = []) {
    const puppeteer = await loadPuppeteer();
    return puppeteer.launch({
        executablePath: chromiumPath(chromium),
        headless: true,
        args: ['--no-sandbox', ...args],
    });
}

// ---- what both tests share besides the browser -----------------------------------

// The value after --NAME on the command line, or undefined.
export function option(name) {
    const args = process.argv.slice(2);
    const i = args.indexOf(name);
    return i >= 0 && i + 1 < args.length ? args[i + 1] : undefined;
}

// A test's findings: fail() counts a FAIL line, note() prints one with the
// seconds since the start, finish(label) exits 1 after any failure.
export function reporter() {
    const started = Date.now();
    const r = {
        failures: 0,
        fail(message) {
            console.log(`FAIL: ${message}`);
            r.failures++;
        },
        note(message) {
            console.log(`[${((Date.now() - started) / 1000).toFixed(1)} s] ${message}`);
        },
        finish(label) {
            if (r.failures) {
                console.log(`${r.failures} failure(s)`);
                process.exit(1);
            }
            console.log(`${label}: all checks passed`);
        },
    };
    return r;
}

// The output folder, emptied.
export function freshFolder(dir) {
    fs.rmSync(dir, { recursive: true, force: true });
    fs.mkdirSync(dir, { recursive: true });
}
