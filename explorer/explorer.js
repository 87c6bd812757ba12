/* glint explorer: the page's updates and its start. Every number it shows
 * comes from glint's C code compiled to WebAssembly (glint-wasm.js,
 * src/explore/api.h): the models, the curves, the zones, the metrics, the
 * fits, the shaders, the scenes, the camera, the lighting, the sRGB
 * encoding, the error and FLIP maps and the image metrics (LDR-FLIP's
 * among them); the page's scripts
 * (page.js first, this one last, on the namespace glintPage) only draw and
 * wire. */
(function (P) {
    'use strict';

    const { state, stats, api, $, readString, bindApi, builtinHandle, parseRows, formulaRows,
        activeModels, refreshFormulaRow, syncControls, syncViewModelSelect, drawPlots, drawTable,
        render3d, drawCommands, writeFragment, readFragment, applyState, buildControls,
        initView3d, Plot, plots } = P;
    let pending = 0;
    let fragmentTimer = 0;

    /* ---- updates ---- */

    function changed() {
        if (pending)
            return;
        pending = requestAnimationFrame(() => {
            pending = 0;
            update();
        });
    }

    function update() {
        if (pending) {
            cancelAnimationFrame(pending);
            pending = 0;
        }
        const t0 = performance.now();
        state.formulas = formulaRows.map((r) => r.spec);
        const models = activeModels();
        for (const row of formulaRows)
            refreshFormulaRow(row, false);
        syncControls();
        syncViewModelSelect(models);
        const t1 = performance.now();
        drawPlots(models);
        const t2 = performance.now();
        drawTable(models);
        const t3 = performance.now();
        render3d(models);
        const t4 = performance.now();
        drawCommands(models);
        /* the address after the views: Chromium makes history calls wait
         * (up to tens of milliseconds) when they come often, as they do
         * while a slider is dragged */
        if (!fragmentTimer)
            fragmentTimer = setTimeout(() => {
                fragmentTimer = 0;
                writeFragment();
            }, 0);
        const t5 = performance.now();
        stats.lastUpdateMs = t5 - t0;
        stats.parts = { controls: t1 - t0, plots: t2 - t1, table: t3 - t2, view3d: t4 - t3,
            rest: t5 - t4, gpu: stats.gpuMs, frames: stats.framesMs };
        stats.updateCount++;
    }

    /* ---- start ---- */

    function start() {
        const status = $('load-status');
        if (typeof GlintModule !== 'function') {
            status.textContent = 'glint-wasm.js did not load: the page needs it beside index.html';
            status.classList.add('bad');
            return;
        }
        GlintModule().then((mod) => {
            P.M = mod;
            bindApi();
            P.table = JSON.parse(readString(api.modelsJson()));
            P.metricNames = JSON.parse(readString(api.metricNames()));
            const phong = { key: 'b:phong', handle: builtinHandle('phong') };
            P.header = parseRows(readString((() => {
                const ptrs = P.M._malloc(16);
                P.M.HEAPU32[ptrs / 4] = phong.handle;
                P.M.HEAPF64[(ptrs + 8) / 8] = 50;
                const p = api.metricsJson(ptrs, 1, ptrs + 8, 1);
                P.M._free(ptrs);
                return p;
            })()))[0].map((c) => c.key);
            for (const name of ['lobe', 'polar', 'error', 'epi'])
                plots[name] = new Plot($('plot-' + name));
            buildControls();
            P.view3d = initView3d();
            applyState(readFragment());
            update();
            status.textContent = '';
            document.body.dataset.ready = '1';
        }, (err) => {
            status.textContent = 'glint could not start: ' + err;
            status.classList.add('bad');
        });
    }

    if (document.readyState === 'loading')
        document.addEventListener('DOMContentLoaded', start);
    else
        start();

    Object.assign(P, { changed, update });
})(window.glintPage);
