/* The explorer's namespace, glintPage, which the page's classic scripts
 * share (a page opened from file:// loads no ES modules): the defaults,
 * the state the views show, and the helpers every script uses. Loaded
 * first; explorer.js, loaded last, starts the page. */
(function () {
    'use strict';

    const P = window.glintPage = {};

    P.DEFAULTS = {
        models: ['schlick', 'schlick-mod'],
        formulas: [],
        n: 50,
        scene: 'sphere',
        cam: [30, 20, 3],
        light: null,
        geom: 'blinn',
        view: 'split',
        vm: '',
        size: [480, 360],
        metric: 'max_abs'
    };
    P.SCENES = ['sphere', 'torus', 'teapot', 'chart'];
    /* in the order of gx_frames_show's modes (GX_VIEW_MODEL ...) */
    P.VIEW_MODES = ['model', 'reference', 'split', 'error', 'flip'];
    P.CLOSED_SCENES = ['sphere', 'torus', 'chart'];
    /* the image metrics wait until the 3D view has been still this long */
    P.METRICS_DELAY_MS = 250;
    P.N_MIN = 1;
    P.N_MAX = 1000;
    P.SLIDER_STEPS = 3000;
    /* the epicenter view's exponents: 12 a decade over [1, 1000] */
    P.EPI_N = [];
    for (let i = 0; i <= 36; i++)
        P.EPI_N.push(Math.pow(10, i / 12));
    P.CURVE_POINTS = 241;

    P.cloneState = (s) => JSON.parse(JSON.stringify(s));
    P.state = P.cloneState(P.DEFAULTS);
    P.stats = { lastUpdateMs: 0, updateCount: 0, renderCount: 0, metricsMs: 0, metricsCount: 0 };
    P.table = [];       /* gx_models_json */
    P.metricNames = [];
    P.header = [];      /* the metrics table's keys */
    /* The n box's text when it is not an exponent the views take (they keep
     * state.n), or null. */
    P.nBad = null;

    const stats = P.stats;
    window.glintExplorer = {
        get lastUpdateMs() { return stats.lastUpdateMs; },
        get updateCount() { return stats.updateCount; },
        get renderCount() { return stats.renderCount; },
        get lastUpdateParts() { return stats.parts; },
        /* the last call of gx_frames_metrics (SSIM and FLIP of a new pair)
         * and how many were made */
        get lastMetricsMs() { return stats.metricsMs; },
        get metricsCount() { return stats.metricsCount; },
        /* the pair of frames the module holds, as gx_frames_show gives them
         * (8-bit sRGB, 4 bytes a pixel, rows from the top), base64: what
         * the shown metrics were computed from */
        loadedFrames: () => P.loadedFrames(),
        state: () => P.cloneState(P.state),
        update: () => P.update(),
        /* glint's tick choice through the module, as the plots call it */
        ticks: (scale, format, lo, hi, maxTicks) => P.ticks(scale, format, lo, hi, maxTicks)
    };

    P.$ = (id) => document.getElementById(id);

    P.el = function (tag, attrs, text) {
        const e = document.createElement(tag);
        for (const k in attrs || {})
            e.setAttribute(k, attrs[k]);
        if (text !== undefined)
            e.textContent = text;
        return e;
    };

    /* A number as the formula language reads it: no exponent notation. */
    P.formatNumber = function (v) {
        let s = String(Number(v.toPrecision(8)));
        if (/e/i.test(s))
            s = v.toFixed(12).replace(/0+$/, '').replace(/\.$/, '');
        return s;
    };
})();
