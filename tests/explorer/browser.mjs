// The browser tests' launcher: the system's Chromium, headless, driven by
// puppeteer-core from tests/explorer/node_modules (scripts/deps.sh: npm ci).
// test_explorer.mjs (the explorer's page) and test_wgsl.mjs (WGSL on
// WebGPU) both start it here.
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
