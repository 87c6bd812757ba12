/* glint explorer: the page's state, its controls, its plots and its WebGL
 * view. Every number it shows comes from glint's C code compiled to
 * WebAssembly (glint-wasm.js, src/explore/api.h): the models, the curves,
 * the zones, the metrics, the fits, the shaders, the scenes, the camera,
 * the lighting, the sRGB encoding, the error map and the image metrics.
 * This file only draws and wires. */
(function () {
    'use strict';

    const DEFAULTS = {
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
    const SCENES = ['sphere', 'torus', 'teapot', 'chart'];
    const VIEW_MODES = ['model', 'reference', 'split', 'error'];
    const CLOSED_SCENES = ['sphere', 'torus', 'chart'];
    /* the image metrics wait until the 3D view has been still this long */
    const METRICS_DELAY_MS = 250;
    const N_MIN = 1, N_MAX = 1000, SLIDER_STEPS = 3000;
    /* the epicenter view's exponents: 12 a decade over [1, 1000] */
    const EPI_N = [];
    for (let i = 0; i <= 36; i++)
        EPI_N.push(Math.pow(10, i / 12));
    const CURVE_POINTS = 241;

    let M = null;       /* the module */
    const api = {};
    let table = [];     /* gx_models_json */
    let metricNames = [];
    let header = [];    /* the metrics table's keys */
    const state = cloneState(DEFAULTS);
    const formulaRows = []; /* {spec, handle, error, model, colour, index, el, fit} */
    let nextFormulaIndex = 0;
    const builtinHandles = new Map();
    const epiCache = new Map();
    const metricsCache = new Map();
    const stats = { lastUpdateMs: 0, updateCount: 0, renderCount: 0 };
    let lastRenderKey = '';
    let view3d = null;
    let pending = 0;
    let fragmentTimer = 0;
    let lightMode = false;

    window.glintExplorer = {
        get lastUpdateMs() { return stats.lastUpdateMs; },
        get updateCount() { return stats.updateCount; },
        get renderCount() { return stats.renderCount; },
        get lastUpdateParts() { return stats.parts; },
        state: () => cloneState(state),
        update: () => update()
    };

    function cloneState(s) {
        return JSON.parse(JSON.stringify(s));
    }

    const $ = (id) => document.getElementById(id);

    /* ---- the module ---- */

    function readString(p) {
        if (!p)
            return null;
        const s = M.UTF8ToString(p);
        api.free(p);
        return s;
    }

    function lastError() {
        return JSON.parse(M.UTF8ToString(api.errorJson()));
    }

    function bindApi() {
        const w = (name, ret, args) => M.cwrap(name, ret, args);
        api.free = w('gx_free', null, ['number']);
        api.errorJson = w('gx_error_json', 'number', []);
        api.modelsJson = w('gx_models_json', 'number', []);
        api.modelJson = w('gx_model_json', 'number', ['number']);
        api.palette = w('gx_palette', 'number', ['number']);
        api.builtin = w('gx_model_builtin', 'number', ['string']);
        api.parse = w('gx_model_parse', 'number', ['string']);
        api.modelFree = w('gx_model_free', null, ['number']);
        api.curve = w('gx_curve', 'number', ['number', 'number', 'number', 'number', 'number']);
        api.zoneEpi = w('gx_zone_epicenter_deg', 'number', ['number']);
        api.zoneVisible = w('gx_zone_visible_deg', 'number', ['number']);
        api.metricsJson = w('gx_metrics_json', 'number', ['number', 'number', 'number', 'number']);
        api.epiCurve = w('gx_epi_curve', 'number', ['number', 'number', 'number', 'number']);
        api.fitJson = w('gx_fit_json', 'number', ['number', 'string', 'string', 'number']);
        api.metricNames = w('gx_metric_names_json', 'number', []);
        api.checkExponent = w('gx_check_exponent', 'number', ['number']);
        api.paramValues = w('gx_param_values_json', 'number', ['number', 'number']);
        api.shader = w('gx_shader_glsl_es', 'number', ['number']);
        api.sceneNew = w('gx_scene_new', 'number', ['string']);
        api.sceneFree = w('gx_scene_free', null, ['number']);
        api.sceneVertices = w('gx_scene_vertices', 'number', ['number']);
        api.sceneVertexCount = w('gx_scene_vertex_count', 'number', ['number']);
        api.sceneIndices = w('gx_scene_indices', 'number', ['number']);
        api.sceneIndexCount = w('gx_scene_index_count', 'number', ['number']);
        api.sceneGroups = w('gx_scene_groups_json', 'number', ['number']);
        api.viewJson = w('gx_view_json', 'number', ['number', 'number', 'number', 'number',
            'number', 'number', 'number', 'number', 'number', 'number', 'number', 'number',
            'number']);
        api.framesLoad = w('gx_frames_load', 'number', ['number', 'number', 'number', 'number']);
        api.framesShow = w('gx_frames_show', 'number', ['number', 'number']);
        api.framesMetrics = w('gx_frames_metrics', 'number', []);
    }

    /* A scratch block of doubles in the module's heap, grown as needed. */
    const scratch = { ptr: 0, bytes: 0 };
    function scratchF64(count) {
        const bytes = 8 * count;
        if (bytes > scratch.bytes) {
            if (scratch.ptr)
                M._free(scratch.ptr);
            scratch.ptr = M._malloc(bytes);
            scratch.bytes = bytes;
        }
        return scratch.ptr;
    }

    /* values[] of a model (0: phong) at the given angles in degrees */
    function curve(handle, n, angles) {
        const count = angles.length;
        const base = scratchF64(2 * count);
        M.HEAPF64.set(angles, base / 8);
        if (api.curve(handle, n, base, base + 8 * count, count) !== 0)
            return null;
        return Float64Array.from(M.HEAPF64.subarray(base / 8 + count, base / 8 + 2 * count));
    }

    /* ---- models ---- */

    function hex(rgb) {
        return '#' + (rgb >>> 0).toString(16).padStart(6, '0');
    }

    function builtinHandle(name) {
        if (!builtinHandles.has(name))
            builtinHandles.set(name, api.builtin(name));
        return builtinHandles.get(name);
    }

    function paletteColour(i) {
        return hex(api.palette(i));
    }

    /* The models the views show, in glint error's order: the table's
     * checked rows, then the formulas that parse. */
    function activeModels() {
        const out = [];
        for (const row of table)
            if (state.models.includes(row.name))
                out.push({ name: row.name, handle: builtinHandle(row.name), colour: row.colour,
                    spec: row.name, key: 'b:' + row.name });
        for (const f of formulaRows)
            if (f.handle)
                out.push({ name: f.model.name, handle: f.handle, colour: f.colour, spec: f.spec,
                    key: 'f:' + f.spec });
        return out;
    }

    /* ---- the formula rows ---- */

    /* A number as the formula language reads it: no exponent notation. */
    function formatNumber(v) {
        let s = String(Number(v.toPrecision(8)));
        if (/e/i.test(s))
            s = v.toFixed(12).replace(/0+$/, '').replace(/\.$/, '');
        return s;
    }

    /* The spec with the parameters' values: the formula as typed, then
     * "; name = value, ..." as -m takes it. */
    function specWithValues(row) {
        const cut = row.spec.indexOf(';');
        const base = (cut < 0 ? row.spec : row.spec.slice(0, cut)).trim();
        const params = row.model ? row.model.params : [];
        if (!params.length)
            return base;
        const parts = params.map((p) => {
            if (row.values && Object.prototype.hasOwnProperty.call(row.values, p.name))
                return p.name + ' = ' + formatNumber(row.values[p.name]);
            return p.name + ' = ' + (p.expr !== null ? p.expr : formatNumber(p.value));
        });
        return base + ' ; ' + parts.join(', ');
    }

    function parseRow(row) {
        if (row.handle)
            api.modelFree(row.handle);
        row.handle = 0;
        row.model = null;
        row.error = null;
        const h = api.parse(row.spec);
        if (!h) {
            row.error = lastError();
            return;
        }
        row.handle = h;
        row.model = JSON.parse(readString(api.modelJson(h)));
        /* Only a formula's spec carries its parameters ("... ; k = 0.5"):
         * the sliders of a model whose spec cannot (scaled:NAME, a table
         * row's copy) would give an address and commands that do not
         * reproduce the view, so it gets none. */
        row.writable = true;
        if (row.model.params.length) {
            const probe = api.parse(specWithValues(row));
            row.writable = probe !== 0;
            if (probe)
                api.modelFree(probe);
        }
    }

    function addFormula(spec, render) {
        spec = spec.trim();
        if (!spec)
            return null;
        const row = { spec: spec, handle: 0, model: null, error: null, values: null,
            index: nextFormulaIndex++, el: null, ranges: {}, fitText: '' };
        row.colour = paletteColour(row.index);
        parseRow(row);
        formulaRows.push(row);
        if (render !== false)
            buildFormulaRow(row);
        return row;
    }

    function removeFormula(row) {
        const i = formulaRows.indexOf(row);
        if (i < 0)
            return;
        if (row.handle)
            api.modelFree(row.handle);
        formulaRows.splice(i, 1);
        if (row.el)
            row.el.remove();
    }

    function clearFormulas() {
        while (formulaRows.length)
            removeFormula(formulaRows[0]);
        nextFormulaIndex = 0;
    }

    /* A parameter's slider range: its declared [lo, hi] where both are
     * finite, else a span around its value, chosen once per row so that the
     * slider does not move under the pointer. */
    function paramRange(row, p, value) {
        if (row.ranges[p.name])
            return row.ranges[p.name];
        let lo, hi, log = !!p.log_scale;
        if (p.lo !== null && p.hi !== null) {
            lo = p.lo;
            hi = p.hi;
            if (log && !(lo > 0))
                log = false;
        } else if (log && value > 0) {
            lo = p.lo !== null && p.lo > 0 ? p.lo : value / 10;
            hi = p.hi !== null ? p.hi : value * 10;
        } else {
            const span = Math.max(2 * Math.abs(value), 1);
            lo = p.lo !== null ? p.lo : (value >= 0 ? 0 : value - span);
            hi = p.hi !== null ? p.hi : value + span;
            log = false;
        }
        row.ranges[p.name] = { lo: lo, hi: hi, log: log };
        return row.ranges[p.name];
    }

    function toSlider(r, v) {
        const t = r.log ? Math.log(v / r.lo) / Math.log(r.hi / r.lo) : (v - r.lo) / (r.hi - r.lo);
        return Math.round(1000 * Math.min(1, Math.max(0, t)));
    }

    function fromSlider(r, s) {
        const t = s / 1000;
        const v = r.log ? r.lo * Math.pow(r.hi / r.lo, t) : r.lo + t * (r.hi - r.lo);
        return Number(v.toPrecision(4));
    }

    function el(tag, attrs, text) {
        const e = document.createElement(tag);
        for (const k in attrs || {})
            e.setAttribute(k, attrs[k]);
        if (text !== undefined)
            e.textContent = text;
        return e;
    }

    function buildFormulaRow(row) {
        const box = el('div', { class: 'formula-model', 'data-index': String(row.index) });
        const head = el('div', { class: 'formula-head' });
        const sw = el('span', { class: 'swatch' });
        sw.style.background = row.colour;
        const id = 'formula-text-' + row.index;
        const lab = el('label', { for: id, class: 'visually-hidden' }, 'Formula ' + (row.index + 1));
        const input = el('input', { type: 'text', id: id, class: 'formula-text', spellcheck: 'false',
            autocomplete: 'off' });
        input.value = row.spec;
        const remove = el('button', { type: 'button', class: 'remove',
            'aria-label': 'Remove formula ' + (row.index + 1) }, 'Remove');
        head.append(sw, lab, input, remove);
        const err = el('div', { class: 'formula-error', role: 'alert' });
        err.hidden = true;
        const params = el('div', { class: 'params' });
        const fit = el('p', { class: 'fit-result', 'aria-live': 'polite' });
        box.append(head, err, params, fit);
        $('formula-list').append(box);
        row.el = box;

        input.addEventListener('change', () => {
            row.spec = input.value.trim();
            row.values = null;
            row.ranges = {};
            row.fitText = '';
            parseRow(row);
            refreshFormulaRow(row, true);
            changed();
        });
        remove.addEventListener('click', () => {
            removeFormula(row);
            changed();
        });
        refreshFormulaRow(row, true);
    }

    /* The row's error, its parameters' controls (rebuilt only when the
     * parameters are new, so that a dragged slider stays the same
     * element). */
    function refreshFormulaRow(row, rebuild) {
        const box = row.el;
        if (!box)
            return;
        const input = box.querySelector('.formula-text');
        if (document.activeElement !== input)
            input.value = row.spec;
        input.classList.toggle('invalid', !!row.error);
        const err = box.querySelector('.formula-error');
        err.textContent = '';
        if (row.error) {
            err.hidden = false;
            err.append(el('span', { class: 'formula-message' }, row.error.message));
            if (row.error.position >= 0) {
                const caret = ' '.repeat(Math.min(row.error.position, row.spec.length)) + '^';
                err.append(el('pre', {}, row.spec + '\n' + caret));
            }
        } else {
            err.hidden = true;
        }
        box.querySelector('.fit-result').textContent = row.fitText || '';
        const params = box.querySelector('.params');
        if (!row.model || !row.writable) {
            if (rebuild || params.dataset.names) {
                params.textContent = '';
                params.dataset.names = '';
                if (row.model)
                    params.append(el('p', { class: 'hint' }, 'Its parameters (' +
                        row.model.params.map((p) => p.name).join(', ') +
                        ') are set with --param NAME=V in glint; write the lobe as a formula ' +
                        'to tune them here.'));
            }
            return;
        }
        const values = JSON.parse(readString(api.paramValues(row.handle, state.n)));
        const names = row.model.params.map((p) => p.name).join('\n');
        if (rebuild || params.dataset.names !== names) {
            params.textContent = '';
            params.dataset.names = names;
            row.model.params.forEach((p, i) => {
                const line = el('div', { class: 'param' });
                const sid = 'param-' + row.index + '-' + p.name;
                const lab = el('label', { for: sid, title: p.name }, p.name);
                const r = paramRange(row, p, values[i]);
                const slider = el('input', { type: 'range', id: sid, min: '0', max: '1000',
                    step: '1', 'data-param': p.name,
                    'aria-label': p.name + ' of formula ' + (row.index + 1) });
                const num = el('input', { type: 'number', step: 'any', 'data-param': p.name,
                    'aria-label': p.name + ' value' });
                const fitb = el('button', { type: 'button', class: 'fit', 'data-param': p.name,
                    'aria-label': 'Fit ' + p.name }, 'Fit');
                slider.addEventListener('input', () => {
                    setParam(row, p.name, fromSlider(r, Number(slider.value)), slider);
                });
                num.addEventListener('change', () => {
                    const v = Number(num.value);
                    if (num.value.trim() === '' || !isFinite(v)) {
                        num.classList.add('invalid');
                        return;
                    }
                    num.classList.remove('invalid');
                    setParam(row, p.name, v, num);
                });
                fitb.addEventListener('click', () => fitParam(row, p.name));
                line.append(lab, slider, num, fitb);
                params.append(line);
            });
        }
        row.model.params.forEach((p, i) => {
            const r = paramRange(row, p, values[i]);
            const slider = params.querySelector('input[type=range][data-param="' + p.name + '"]');
            const num = params.querySelector('input[type=number][data-param="' + p.name + '"]');
            if (slider && document.activeElement !== slider)
                slider.value = String(toSlider(r, values[i]));
            if (num && document.activeElement !== num)
                num.value = values[i] === null ? '' : String(values[i]);
        });
    }

    function setParam(row, name, value, source) {
        if (!row.model)
            return;
        const cur = {};
        const values = JSON.parse(readString(api.paramValues(row.handle, state.n)));
        row.model.params.forEach((p, i) => {
            if (row.values && Object.prototype.hasOwnProperty.call(row.values, p.name))
                cur[p.name] = row.values[p.name];
            else if (p.expr === null)
                cur[p.name] = values[i];
        });
        cur[name] = value;
        row.values = cur;
        row.spec = specWithValues(row);
        row.fitText = '';
        parseRow(row);
        if (source && source.type === 'number' && row.ranges[name]) {
            /* a typed value outside the slider's span widens it */
            const r = row.ranges[name];
            if (value < r.lo || value > r.hi)
                delete row.ranges[name];
        }
        refreshFormulaRow(row, false);
        changed();
    }

    function fitParam(row, name) {
        if (!row.handle)
            return;
        const out = readString(api.fitJson(row.handle, name, state.metric, state.n));
        if (!out) {
            row.fitText = 'fit: ' + lastError().message;
            refreshFormulaRow(row, false);
            return;
        }
        const r = JSON.parse(out);
        setParam(row, name, r.value, null);
        row.fitText = 'fit ' + name + ' = ' + formatNumber(r.value) + ': ' + r.metric + ' ' +
            Number(r.metric_value).toPrecision(4) + ' (was ' +
            Number(r.published_value).toPrecision(4) + ')' + (r.at_bound ? ', at a bound' : '');
        refreshFormulaRow(row, false);
    }

    /* ---- the metrics' JSON, its cells kept as the C code wrote them ---- */

    /* [{key, raw, value}] per object of glint_table_print's JSON: strings
     * decoded, numbers and null kept as their text. */
    function parseRows(text) {
        const rows = [];
        let i = 0, row = null;
        const n = text.length;
        const readStringToken = () => {
            const start = i;
            i++;
            while (i < n && text[i] !== '"')
                i += text[i] === '\\' ? 2 : 1;
            i++;
            return text.slice(start, i);
        };
        while (i < n) {
            const c = text[i];
            if (c === '{') {
                row = [];
                i++;
            } else if (c === '}') {
                rows.push(row);
                row = null;
                i++;
            } else if (c === '"' && row) {
                const key = JSON.parse(readStringToken());
                while (text[i] === ' ' || text[i] === ':')
                    i++;
                let raw;
                if (text[i] === '"') {
                    raw = readStringToken();
                    row.push({ key: key, raw: raw, value: JSON.parse(raw) });
                } else {
                    const start = i;
                    while (i < n && text[i] !== ',' && text[i] !== '}')
                        i++;
                    raw = text.slice(start, i).trim();
                    row.push({ key: key, raw: raw, value: raw });
                }
            } else {
                i++;
            }
        }
        return rows;
    }

    function metricsRow(model, n) {
        const key = model.key + '@' + n;
        if (metricsCache.has(key))
            return metricsCache.get(key);
        const ptrs = M._malloc(16);
        M.HEAPU32[ptrs / 4] = model.handle;
        M.HEAPF64[(ptrs + 8) / 8] = n;
        const text = readString(api.metricsJson(ptrs, 1, ptrs + 8, 1));
        M._free(ptrs);
        const result = text ? { cells: parseRows(text)[0] } : { error: lastError().message };
        if (metricsCache.size > 400)
            metricsCache.clear();
        metricsCache.set(key, result);
        return result;
    }

    function epiCurve(model) {
        if (epiCache.has(model.key))
            return epiCache.get(model.key);
        const count = EPI_N.length;
        const base = scratchF64(2 * count);
        M.HEAPF64.set(EPI_N, base / 8);
        api.epiCurve(model.handle, base, base + 8 * count, count);
        const out = Float64Array.from(M.HEAPF64.subarray(base / 8 + count, base / 8 + 2 * count));
        if (epiCache.size > 200)
            epiCache.clear();
        epiCache.set(model.key, out);
        return out;
    }

    /* ---- plots ---- */

    function niceStep(span, count) {
        const raw = span / Math.max(1, count);
        const p = Math.pow(10, Math.floor(Math.log10(raw)));
        const f = raw / p;
        return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
    }

    function ticks(lo, hi, count) {
        const step = niceStep(hi - lo, count);
        const out = [];
        for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
            out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
        return { values: out, step: step };
    }

    function tickLabel(v, step) {
        if (v === 0)
            return '0';
        const a = Math.abs(v);
        if (a >= 1e4 || a < 1e-3)
            return v.toExponential(Math.max(0, -Math.floor(Math.log10(step)) +
                Math.floor(Math.log10(a))) > 3 ? 1 : 0).replace('e+', 'e');
        const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
        return v.toFixed(Math.min(digits, 6));
    }

    class Plot {
        constructor(canvas) {
            this.canvas = canvas;
            this.w = canvas.width;
            this.h = canvas.height;
            const dpr = Math.min(window.devicePixelRatio || 1, 2);
            canvas.width = Math.round(this.w * dpr);
            canvas.height = Math.round(this.h * dpr);
            this.ctx = canvas.getContext('2d');
            this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
            this.m = { l: 56, r: 18, t: 22, b: 40 };
        }

        begin(opt) {
            const c = this.ctx;
            this.opt = opt;
            this.pts = [];
            c.clearRect(0, 0, this.w, this.h);
            c.fillStyle = '#fff';
            c.fillRect(0, 0, this.w, this.h);
            this.x0 = this.m.l;
            this.x1 = this.w - this.m.r;
            this.y0 = this.h - this.m.b;
            this.y1 = this.m.t;
            c.font = '11px system-ui, sans-serif';
            c.fillStyle = '#1d1f24';
            c.textAlign = 'left';
            c.textBaseline = 'alphabetic';
            c.font = '600 12px system-ui, sans-serif';
            c.fillText(opt.title, this.x0, 14);
        }

        X(v) {
            const o = this.opt;
            const t = o.xlog ? Math.log(v / o.x[0]) / Math.log(o.x[1] / o.x[0])
                : (v - o.x[0]) / (o.x[1] - o.x[0]);
            return this.x0 + t * (this.x1 - this.x0);
        }

        Y(v) {
            const o = this.opt;
            return this.y0 - (v - o.y[0]) / (o.y[1] - o.y[0]) * (this.y0 - this.y1);
        }

        band(a, b, colour) {
            const c = this.ctx;
            const xa = Math.max(this.x0, this.X(a)), xb = Math.min(this.x1, this.X(b));
            if (!(xb > xa))
                return;
            c.fillStyle = colour;
            c.fillRect(xa, this.y1, xb - xa, this.y0 - this.y1);
        }

        axes() {
            const c = this.ctx, o = this.opt;
            c.strokeStyle = '#e3e6eb';
            c.lineWidth = 1;
            c.fillStyle = '#40454f';
            c.font = '11px system-ui, sans-serif';
            /* x ticks */
            c.textAlign = 'center';
            c.textBaseline = 'top';
            const xt = o.xlog ? logTicks(o.x[0], o.x[1]) : ticks(o.x[0], o.x[1], 6);
            for (const v of xt.values) {
                const x = this.X(v);
                if (x < this.x0 - 0.5 || x > this.x1 + 0.5)
                    continue;
                c.beginPath();
                c.moveTo(x, this.y1);
                c.lineTo(x, this.y0);
                c.stroke();
                c.fillText(o.xlog ? String(v) : tickLabel(v, xt.step), x, this.y0 + 4);
            }
            /* y ticks */
            c.textAlign = 'right';
            c.textBaseline = 'middle';
            const yt = ticks(o.y[0], o.y[1], 5);
            for (const v of yt.values) {
                const y = this.Y(v);
                if (y > this.y0 + 0.5 || y < this.y1 - 0.5)
                    continue;
                c.beginPath();
                c.moveTo(this.x0, y);
                c.lineTo(this.x1, y);
                c.stroke();
                c.fillText(tickLabel(v, yt.step), this.x0 - 5, y);
            }
            c.strokeStyle = '#70757f';
            c.strokeRect(this.x0, this.y1, this.x1 - this.x0, this.y0 - this.y1);
            if (o.y[0] < 0 && o.y[1] > 0) {
                c.strokeStyle = '#9aa0aa';
                c.beginPath();
                c.moveTo(this.x0, this.Y(0));
                c.lineTo(this.x1, this.Y(0));
                c.stroke();
            }
            c.fillStyle = '#1d1f24';
            c.textAlign = 'center';
            c.textBaseline = 'alphabetic';
            c.fillText(o.xlabel, (this.x0 + this.x1) / 2, this.h - 6);
            c.save();
            c.translate(12, (this.y0 + this.y1) / 2);
            c.rotate(-Math.PI / 2);
            c.textBaseline = 'top';
            c.fillText(o.ylabel, 0, -8);
            c.restore();
        }

        line(xs, ys, colour, width, dash) {
            const c = this.ctx;
            c.save();
            c.beginPath();
            c.rect(this.x0, this.y1, this.x1 - this.x0, this.y0 - this.y1);
            c.clip();
            c.strokeStyle = colour;
            c.lineWidth = width || 1.6;
            c.setLineDash(dash || []);
            c.beginPath();
            let pen = false;
            for (let i = 0; i < xs.length; i++) {
                const y = ys[i];
                if (y === null || !isFinite(y)) {
                    pen = false;
                    continue;
                }
                const px = this.X(xs[i]), py = this.Y(Math.max(-1e6, Math.min(1e6, y)));
                this.pts.push(px, py);
                if (pen)
                    c.lineTo(px, py);
                else
                    c.moveTo(px, py);
                pen = true;
            }
            c.stroke();
            c.restore();
        }

        /* In the corner that hides the fewest of the curves' points. */
        legend(items) {
            const c = this.ctx;
            c.font = '11px system-ui, sans-serif';
            const lw = Math.min(190, Math.max(60, ...items.map((it) => c.measureText(it.label).width)) + 30);
            const lh = 14, hgt = items.length * lh + 6;
            let x = this.x1 - lw - 6, y = this.y1 + 6, best = Infinity;
            for (const [cx, cy] of [[this.x1 - lw - 6, this.y1 + 6], [this.x0 + 6, this.y1 + 6],
                [this.x1 - lw - 6, this.y0 - hgt - 6], [this.x0 + 6, this.y0 - hgt - 6]]) {
                let hidden = 0;
                for (let i = 0; i < this.pts.length; i += 2) {
                    const px = this.pts[i], py = this.pts[i + 1];
                    if (px >= cx - 2 && px <= cx + lw + 2 && py >= cy - 2 && py <= cy + hgt + 2)
                        hidden++;
                }
                if (hidden < best) {
                    best = hidden;
                    x = cx;
                    y = cy;
                }
            }
            c.fillStyle = 'rgba(255,255,255,0.88)';
            c.fillRect(x, y, lw, hgt);
            c.strokeStyle = '#c9cdd4';
            c.lineWidth = 1;
            c.strokeRect(x, y, lw, hgt);
            items.forEach((it, i) => {
                const yy = y + 3 + lh * i + lh / 2;
                c.strokeStyle = it.colour;
                c.lineWidth = 2;
                c.setLineDash(it.dash || []);
                c.beginPath();
                c.moveTo(x + 5, yy);
                c.lineTo(x + 21, yy);
                c.stroke();
                c.setLineDash([]);
                c.fillStyle = '#1d1f24';
                c.textAlign = 'left';
                c.textBaseline = 'middle';
                let label = it.label;
                while (c.measureText(label).width > lw - 30 && label.length > 4)
                    label = label.slice(0, -2);
                if (label !== it.label)
                    label = label.slice(0, -1) + '…';
                c.fillText(label, x + 25, yy);
            });
        }

        message(text) {
            const c = this.ctx;
            c.fillStyle = '#b3261e';
            c.font = '12px system-ui, sans-serif';
            c.textAlign = 'center';
            c.textBaseline = 'middle';
            c.fillText(text, (this.x0 + this.x1) / 2, (this.y0 + this.y1) / 2);
        }
    }

    function logTicks(lo, hi) {
        const out = [];
        for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)); e++)
            for (const m of [1, 2, 5]) {
                const v = m * Math.pow(10, e);
                if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9))
                    out.push(v);
            }
        return { values: out, step: 1 };
    }

    const plots = {};
    const REF = { name: 'cos^n (phong)', colour: '#000000', dash: [5, 3] };

    function range(values, pad) {
        let lo = Infinity, hi = -Infinity;
        for (const arr of values)
            for (const v of arr)
                if (v !== null && isFinite(v)) {
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
        if (!isFinite(lo))
            return [0, 1];
        if (hi - lo < 1e-12) {
            lo -= 0.5;
            hi += 0.5;
        }
        const p = (hi - lo) * (pad || 0.05);
        return [lo - p, hi + p];
    }

    function drawPlots(models) {
        const n = state.n;
        const ge = api.zoneEpi(n), gz = api.zoneVisible(n);
        /* the angle axis follows the lobe: up to past the tail's start */
        const xmax = Math.min(90, Math.max(2, gz * 1.8));
        const angles = new Float64Array(CURVE_POINTS);
        for (let i = 0; i < CURVE_POINTS; i++)
            angles[i] = xmax * i / (CURVE_POINTS - 1);
        const ref = curve(0, n, angles);
        const curves = models.map((m) => curve(m.handle, n, angles));
        const legend = [{ label: REF.name, colour: REF.colour, dash: REF.dash }].concat(
            models.map((m) => ({ label: m.name, colour: m.colour })));

        /* the lobe */
        let p = plots.lobe;
        const ly = range([ref].concat(curves.filter(Boolean)), 0);
        /* a lobe that runs off to infinity (a formula's pole) is cut at 3, so
         * that the others stay readable */
        p.begin({ title: 'Lobe f(γ), n = ' + formatNumber(n), x: [0, xmax],
            y: [Math.max(-1, Math.min(0, ly[0] * 1.04)), Math.min(3, Math.max(1.05, ly[1] * 1.04))],
            xlabel: 'γ, angle between N and H (degrees)', ylabel: 'f' });
        p.band(0, ge, 'rgba(255, 196, 0, 0.20)');
        p.band(ge, gz, 'rgba(60, 140, 220, 0.13)');
        p.band(gz, xmax, 'rgba(120, 120, 120, 0.10)');
        p.axes();
        zoneLabels(p, ge, gz, xmax);
        p.line(angles, ref, REF.colour, 1.6, REF.dash);
        curves.forEach((c, i) => c && p.line(angles, c, models[i].colour, 1.8));
        p.legend(legend, 'right');

        /* the polar lobe: (f sin γ, f cos γ) over γ in [-90, 90] */
        p = plots.polar;
        const pa = new Float64Array(CURVE_POINTS);
        for (let i = 0; i < CURVE_POINTS; i++)
            pa[i] = 90 * i / (CURVE_POINTS - 1);
        const pref = curve(0, n, pa);
        const pcs = models.map((m) => curve(m.handle, n, pa));
        let rmax = 1;
        for (const c of [pref].concat(pcs.filter(Boolean)))
            for (const v of c)
                if (isFinite(v))
                    rmax = Math.max(rmax, v);
        rmax = Math.min(rmax, 3);
        const aspect = (p.w - p.m.l - p.m.r) / (p.h - p.m.t - p.m.b);
        const yr = rmax * 1.05;
        p.begin({ title: 'Polar lobe, n = ' + formatNumber(n), x: [-yr * aspect / 2 * 1.0, yr * aspect / 2 * 1.0],
            y: [0, yr], xlabel: 'f sin γ', ylabel: 'f cos γ' });
        p.axes();
        const ctx = p.ctx;
        ctx.save();
        ctx.beginPath();
        ctx.rect(p.x0, p.y1, p.x1 - p.x0, p.y0 - p.y1);
        ctx.clip();
        ctx.strokeStyle = '#d0d4da';
        ctx.lineWidth = 1;
        for (const rr of [0.25, 0.5, 0.75, 1]) {
            ctx.beginPath();
            ctx.ellipse(p.X(0), p.Y(0), p.X(rr * rmax) - p.X(0), p.Y(0) - p.Y(rr * rmax), 0, Math.PI, 2 * Math.PI);
            ctx.stroke();
        }
        ctx.restore();
        const polar = (vals, colour, width, dash) => {
            const xs = [], ys = [];
            for (let i = CURVE_POINTS - 1; i >= 0; i--) {
                const g = -pa[i] * Math.PI / 180;
                xs.push(vals[i] * Math.sin(g));
                ys.push(vals[i] * Math.cos(g));
            }
            for (let i = 1; i < CURVE_POINTS; i++) {
                const g = pa[i] * Math.PI / 180;
                xs.push(vals[i] * Math.sin(g));
                ys.push(vals[i] * Math.cos(g));
            }
            p.line(xs, ys, colour, width, dash);
        };
        polar(pref, REF.colour, 1.6, REF.dash);
        pcs.forEach((c, i) => c && polar(c, models[i].colour, 1.8));
        p.legend(legend, 'right');

        /* the signed error */
        p = plots.error;
        const errs = curves.map((c) => c && Array.from(c, (v, i) => v - ref[i]));
        const ey = range(errs.filter(Boolean).concat([[0]]), 0.08);
        const big = Math.min(2, Math.max(Math.abs(ey[0]), Math.abs(ey[1])));
        p.begin({ title: 'Signed error f − cos^n, n = ' + formatNumber(n), x: [0, xmax], y: [-big, big],
            xlabel: 'γ (degrees)', ylabel: 'f − cos^n' });
        p.band(0, ge, 'rgba(255, 196, 0, 0.20)');
        p.band(ge, gz, 'rgba(60, 140, 220, 0.13)');
        p.band(gz, xmax, 'rgba(120, 120, 120, 0.10)');
        p.axes();
        errs.forEach((c, i) => c && p.line(angles, c, models[i].colour, 1.8));
        if (models.length)
            p.legend(models.map((m) => ({ label: m.name, colour: m.colour })), 'right');
        else
            p.message('no model chosen');

        /* the epicenter error against n */
        p = plots.epi;
        const epis = models.map((m) => Array.from(epiCurve(m), (v) => 100 * v));
        let emax = 0;
        for (const c of epis)
            for (const v of c)
                if (isFinite(v))
                    emax = Math.max(emax, v);
        p.begin({ title: 'Epicenter error against n', x: [N_MIN, N_MAX], xlog: true,
            y: [0, emax > 0 ? emax * 1.08 : 1], xlabel: 'n (log scale)', ylabel: 'epi_max_rel (%)' });
        p.axes();
        if (n >= N_MIN && n <= N_MAX) {
            const c2 = p.ctx;
            c2.save();
            c2.strokeStyle = '#8a8f99';
            c2.setLineDash([3, 3]);
            c2.beginPath();
            c2.moveTo(p.X(n), p.y1);
            c2.lineTo(p.X(n), p.y0);
            c2.stroke();
            c2.restore();
        }
        epis.forEach((c, i) => p.line(EPI_N, c, models[i].colour, 1.8));
        if (models.length)
            p.legend(models.map((m) => ({ label: m.name, colour: m.colour })), 'right');
        else
            p.message('no model chosen');
    }

    function zoneLabels(p, ge, gz, xmax) {
        const c = p.ctx;
        c.font = '10px system-ui, sans-serif';
        c.fillStyle = '#5b6170';
        c.textAlign = 'center';
        c.textBaseline = 'bottom';
        const put = (a, b, text) => {
            const xa = p.X(a), xb = p.X(Math.min(b, xmax));
            if (xb - xa > c.measureText(text).width + 4)
                c.fillText(text, (xa + xb) / 2, p.y0 - 3);
        };
        put(0, ge, 'epicenter');
        put(ge, gz, 'attenuation');
        put(gz, xmax, 'tail');
    }

    /* ---- the table ---- */

    function drawTable(models) {
        const thead = $('metrics').tHead, tbody = $('metrics').tBodies[0];
        if (!thead.rows.length) {
            const tr = document.createElement('tr');
            for (const k of header)
                tr.append(el('th', { scope: 'col' }, k));
            thead.append(tr);
        }
        const errors = [];
        const frag = document.createDocumentFragment();
        for (const m of models) {
            const r = metricsRow(m, state.n);
            if (r.error) {
                errors.push(r.error);
                continue;
            }
            const tr = document.createElement('tr');
            let name = m.name;
            for (const cell of r.cells)
                if (cell.key === 'model')
                    name = cell.value;
            tr.dataset.model = name;
            for (const cell of r.cells)
                if (cell.key === 'n')
                    tr.dataset.n = cell.raw;
            for (const cell of r.cells) {
                const td = document.createElement('td');
                td.dataset.key = cell.key;
                td.dataset.value = cell.key === 'model' ? cell.value : cell.raw;
                if (cell.key === 'model') {
                    td.className = 'name';
                    const sw = el('span', { class: 'swatch' });
                    sw.style.background = m.colour;
                    td.append(sw, document.createTextNode(cell.value));
                } else {
                    td.textContent = cell.raw;
                }
                tr.append(td);
            }
            frag.append(tr);
        }
        tbody.replaceChildren(frag);
        $('metrics-error').textContent = errors.join('; ');
    }

    /* ---- commands ---- */

    function shellQuote(s) {
        s = String(s);
        if (/^[A-Za-z0-9_.,:\/=+@%-]+$/.test(s))
            return s;
        return "'" + s.replace(/'/g, "'\\''") + "'";
    }

    function viewModel(models) {
        const m = models.find((x) => x.name === state.vm);
        return m || models[0] || null;
    }

    function drawCommands(models) {
        const n = formatNumber(state.n);
        const parts = ['glint', 'error'];
        for (const m of models)
            parts.push('-m', shellQuote(m.spec));
        parts.push('-n', n, '--format', 'json');
        $('command-error').textContent = parts.join(' ');
        const vm = viewModel(models);
        const c = ['glint', 'compare', state.scene];
        if (vm)
            c.push('-m', shellQuote(vm.spec));
        else
            c.push('-m', 'phong');
        c.push('-n', n, '--camera', state.cam.map(formatNumber).join(','));
        if (state.light)
            c.push('--light', 'dir:' + state.light.map(formatNumber).join(','));
        c.push('--geometry', state.geom, '--size', state.size[0] + 'x' + state.size[1],
            '-o', 'glint-compare.png');
        $('command-compare').textContent = c.join(' ');
    }

    /* ---- the fragment ---- */

    function writeFragment() {
        const e = encodeURIComponent;
        const parts = [];
        if (!state.models.length && !formulaRows.length)
            parts.push('m=');
        for (const row of table)
            if (state.models.includes(row.name))
                parts.push('m=' + e(row.name));
        for (const f of formulaRows)
            parts.push('f=' + e(f.spec));
        parts.push('n=' + e(formatNumber(state.n)));
        parts.push('scene=' + e(state.scene));
        parts.push('cam=' + e(state.cam.map(formatNumber).join(',')));
        if (state.light)
            parts.push('light=' + e(state.light.map(formatNumber).join(',')));
        parts.push('geom=' + e(state.geom));
        parts.push('view=' + e(state.view));
        const vm = viewModel(activeModels());
        if (vm)
            parts.push('vm=' + e(vm.name));
        parts.push('size=' + e(state.size[0] + 'x' + state.size[1]));
        parts.push('metric=' + e(state.metric));
        const hash = '#' + parts.join('&');
        if (location.hash !== hash)
            history.replaceState(null, '', hash);
    }

    function numbers(s, count) {
        const v = s.split(',').map((x) => (x.trim() === '' ? NaN : Number(x)));
        return v.length === count && v.every(isFinite) ? v : null;
    }

    /* The fragment into the state; what it lacks keeps the defaults, what
     * it gets wrong is left at the default too. */
    function readFragment() {
        const s = cloneState(DEFAULTS);
        const specs = [];
        let sawModels = false;
        const hash = location.hash.replace(/^#/, '');
        for (const part of hash ? hash.split('&') : []) {
            const eq = part.indexOf('=');
            if (eq < 0)
                continue;
            const k = part.slice(0, eq);
            let v;
            try {
                v = decodeURIComponent(part.slice(eq + 1));
            } catch (err) {
                continue;
            }
            switch (k) {
            case 'm':
                if (!sawModels) {
                    s.models = [];
                    sawModels = true;
                }
                if (v && table.some((r) => r.name === v && !r.family && r.name !== 'phong') &&
                    !s.models.includes(v))
                    s.models.push(v);
                break;
            case 'f':
                if (!sawModels) {
                    s.models = [];
                    sawModels = true;
                }
                if (v.trim())
                    specs.push(v);
                break;
            case 'n': {
                const n = Number(v);
                if (v.trim() !== '' && isFinite(n) && api.checkExponent(n) === 0)
                    s.n = n;
                break;
            }
            case 'scene':
                if (SCENES.includes(v))
                    s.scene = v;
                break;
            case 'cam': {
                const c = numbers(v, 3);
                if (c && c[1] >= -90 && c[1] <= 90 && c[2] > 0)
                    s.cam = c;
                break;
            }
            case 'light': {
                const c = numbers(v, 3);
                if (c && (c[0] || c[1] || c[2]))
                    s.light = c;
                break;
            }
            case 'geom':
                if (v === 'blinn' || v === 'phong')
                    s.geom = v;
                break;
            case 'view':
                if (VIEW_MODES.includes(v))
                    s.view = v;
                break;
            case 'vm':
                s.vm = v;
                break;
            case 'size': {
                const m = /^(\d{1,4})x(\d{1,4})$/.exec(v);
                if (m && +m[1] >= 16 && +m[2] >= 16 && +m[1] <= 2048 && +m[2] <= 2048)
                    s.size = [+m[1], +m[2]];
                break;
            }
            case 'metric':
                if (metricNames.includes(v))
                    s.metric = v;
                break;
            }
        }
        s.formulas = specs;
        return s;
    }

    function applyState(s) {
        Object.assign(state, s);
        clearFormulas();
        for (const spec of s.formulas)
            addFormula(spec);
        syncControls();
    }

    /* ---- controls ---- */

    function nToSlider(n) {
        const t = Math.log10(Math.min(N_MAX, Math.max(N_MIN, n))) / Math.log10(N_MAX / N_MIN);
        return String(Math.round(t * SLIDER_STEPS));
    }

    function syncControls() {
        for (const box of document.querySelectorAll('input[data-model]'))
            box.checked = state.models.includes(box.dataset.model);
        $('n-slider').value = nToSlider(state.n);
        if (document.activeElement !== $('n-input')) {
            $('n-input').value = formatNumber(state.n);
            $('n-input').classList.remove('invalid');
            $('n-error').textContent = '';
        }
        $('scene').value = state.scene;
        $('geometry').value = state.geom;
        $('view-mode').value = state.view;
        $('fit-metric').value = state.metric;
        const size = state.size[0] + 'x' + state.size[1];
        if (![...$('size').options].some((o) => o.value === size))
            $('size').append(el('option', { value: size }, size));
        $('size').value = size;
        if (document.activeElement !== $('cam-az'))
            $('cam-az').value = formatNumber(state.cam[0]);
        if (document.activeElement !== $('cam-el'))
            $('cam-el').value = formatNumber(state.cam[1]);
        if (document.activeElement !== $('cam-dist'))
            $('cam-dist').value = formatNumber(state.cam[2]);
        $('light-text').textContent = state.light
            ? 'light from ' + state.light.map(formatNumber).join(', ')
            : 'light: glint render\'s default';
    }

    function syncViewModelSelect(models) {
        const sel = $('view-model');
        const names = models.map((m) => m.name);
        const have = [...sel.options].map((o) => o.value);
        if (have.join('\n') !== names.join('\n')) {
            sel.replaceChildren(...(names.length ? names : ['phong']).map((n) =>
                el('option', { value: n }, n)));
        }
        const vm = viewModel(models);
        sel.value = vm ? vm.name : 'phong';
    }

    function buildControls() {
        const list = $('model-list');
        for (const row of table) {
            if (row.family || row.name === 'phong')
                continue;
            const item = el('div', { class: 'model-item' });
            const box = el('input', { type: 'checkbox', id: 'model-' + row.name, 'data-model': row.name });
            const sw = el('span', { class: 'swatch' });
            sw.style.background = row.colour;
            const lab = el('label', { for: 'model-' + row.name, title: row.formula || '' }, row.name);
            item.append(box, sw, lab);
            list.append(item);
            box.addEventListener('change', () => {
                state.models = table.filter((r) => {
                    const b = $('model-' + r.name);
                    return b && b.checked;
                }).map((r) => r.name);
                changed();
            });
        }
        for (const name of metricNames)
            $('fit-metric').append(el('option', { value: name }, name));
        $('fit-metric').addEventListener('change', () => {
            state.metric = $('fit-metric').value;
            changed();
        });

        const add = () => {
            const input = $('formula-new');
            if (!input.value.trim())
                return;
            addFormula(input.value);
            input.value = '';
            changed();
        };
        $('formula-add').addEventListener('click', add);
        $('formula-new').addEventListener('keydown', (ev) => {
            if (ev.key === 'Enter') {
                ev.preventDefault();
                add();
            }
        });

        $('n-slider').addEventListener('input', () => {
            const t = Number($('n-slider').value) / SLIDER_STEPS;
            const n = Number(Math.pow(N_MAX / N_MIN, t).toPrecision(3)) * N_MIN;
            state.n = n;
            $('n-input').value = formatNumber(n);
            $('n-input').classList.remove('invalid');
            $('n-error').textContent = '';
            changed();
        });
        const nInput = () => {
            const s = $('n-input').value.trim();
            const n = Number(s);
            let msg = '';
            if (s === '' || !/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(s) || !isFinite(n))
                msg = '"' + s + '" is not a number';
            else if (!(n > 0))
                msg = 'n must be > 0';
            else if (api.checkExponent(n) !== 0)
                msg = lastError().message;
            $('n-input').classList.toggle('invalid', !!msg);
            $('n-error').textContent = msg ? msg + ' (the views keep n = ' + formatNumber(state.n) + ')' : '';
            if (msg)
                return;
            state.n = n;
            $('n-slider').value = nToSlider(n);
            changed();
        };
        $('n-input').addEventListener('input', nInput);
        $('n-input').addEventListener('change', nInput);

        $('scene').addEventListener('change', () => { state.scene = $('scene').value; changed(); });
        $('geometry').addEventListener('change', () => { state.geom = $('geometry').value; changed(); });
        $('view-mode').addEventListener('change', () => { state.view = $('view-mode').value; changed(); });
        $('view-model').addEventListener('change', () => { state.vm = $('view-model').value; changed(); });
        $('size').addEventListener('change', () => {
            const m = /^(\d+)x(\d+)$/.exec($('size').value);
            state.size = [+m[1], +m[2]];
            changed();
        });
        const camInput = (i, id, ok) => {
            $(id).addEventListener('change', () => {
                const v = Number($(id).value);
                const good = $(id).value.trim() !== '' && isFinite(v) && ok(v);
                $(id).classList.toggle('invalid', !good);
                if (!good)
                    return;
                state.cam[i] = v;
                changed();
            });
        };
        camInput(0, 'cam-az', () => true);
        camInput(1, 'cam-el', (v) => v >= -90 && v <= 90);
        camInput(2, 'cam-dist', (v) => v > 0 && v <= 1000);
        $('light-toggle').addEventListener('click', () => {
            lightMode = !lightMode;
            $('light-toggle').setAttribute('aria-pressed', String(lightMode));
        });
        $('light-reset').addEventListener('click', () => { state.light = null; changed(); });

        for (const b of document.querySelectorAll('button.copy'))
            b.addEventListener('click', () => copyCommand($(b.dataset.for), b));

        setupDrag();
        window.addEventListener('hashchange', () => {
            applyState(readFragment());
            update();
        });
    }

    function copyCommand(code, button) {
        const text = code.textContent;
        const select = () => {
            const r = document.createRange();
            r.selectNodeContents(code);
            const sel = window.getSelection();
            sel.removeAllRanges();
            sel.addRange(r);
        };
        const done = (ok) => {
            button.textContent = ok ? 'Copied' : 'Selected';
            setTimeout(() => { button.textContent = 'Copy'; }, 1200);
        };
        if (navigator.clipboard && window.isSecureContext) {
            navigator.clipboard.writeText(text).then(() => done(true), () => { select(); done(false); });
        } else {
            select();
            done(false);
        }
    }

    /* Orbit by dragging, the light by shift-drag (or with "Move light" on);
     * arrow keys orbit, shift+arrows move the light. */
    function setupDrag() {
        const canvas = $('view3d');
        let drag = null;
        canvas.addEventListener('pointerdown', (ev) => {
            drag = { x: ev.clientX, y: ev.clientY, light: ev.shiftKey || lightMode };
            canvas.setPointerCapture(ev.pointerId);
            canvas.classList.add('dragging');
        });
        canvas.addEventListener('pointermove', (ev) => {
            if (!drag)
                return;
            const dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
            drag.x = ev.clientX;
            drag.y = ev.clientY;
            turn(dx * 0.5, dy * 0.5, drag.light);
        });
        const end = () => {
            drag = null;
            canvas.classList.remove('dragging');
        };
        canvas.addEventListener('pointerup', end);
        canvas.addEventListener('pointercancel', end);
        canvas.addEventListener('keydown', (ev) => {
            const step = { ArrowLeft: [-5, 0], ArrowRight: [5, 0], ArrowUp: [0, -5], ArrowDown: [0, 5] }[ev.key];
            if (!step)
                return;
            ev.preventDefault();
            turn(step[0], step[1], ev.shiftKey || lightMode);
        });
    }

    function round(v, digits) {
        const f = Math.pow(10, digits);
        return Math.round(v * f) / f;
    }

    function turn(daz, del, light) {
        if (light) {
            let v = state.light;
            if (!v)
                v = view3d && view3d.view && view3d.view.lights.length ? view3d.view.lights[0].vector
                    : [0, 0, 1];
            const len = Math.hypot(v[0], v[1], v[2]) || 1;
            let el = Math.asin(Math.max(-1, Math.min(1, v[1] / len)));
            let az = Math.atan2(v[0], v[2]);
            az += daz * Math.PI / 180;
            el = Math.max(-Math.PI / 2 * 0.98, Math.min(Math.PI / 2 * 0.98, el - del * Math.PI / 180));
            state.light = [round(Math.cos(el) * Math.sin(az), 4), round(Math.sin(el), 4),
                round(Math.cos(el) * Math.cos(az), 4)];
        } else {
            let az = state.cam[0] - daz;
            az = ((az % 360) + 360) % 360;
            state.cam = [round(az, 1), round(Math.max(-89, Math.min(89, state.cam[1] + del)), 1),
                state.cam[2]];
        }
        changed();
    }

    /* ---- the 3D view ---- */

    const QUAD_VS = '#version 300 es\nin vec2 p;\nout vec2 uv;\nvoid main() {\n' +
        '    uv = vec2(p.x * 0.5 + 0.5, 0.5 - p.y * 0.5);\n    gl_Position = vec4(p, 0.0, 1.0);\n}\n';
    const QUAD_FS = '#version 300 es\nprecision highp float;\nin vec2 uv;\nuniform sampler2D image;\n' +
        'out vec4 colour;\nvoid main() {\n    colour = texture(image, uv);\n}\n';

    function compile(gl, type, src) {
        const s = gl.createShader(type);
        gl.shaderSource(s, src);
        gl.compileShader(s);
        if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
            const log = gl.getShaderInfoLog(s);
            gl.deleteShader(s);
            throw new Error('shader: ' + log);
        }
        return s;
    }

    function link(gl, vs, fs) {
        const p = gl.createProgram();
        gl.attachShader(p, compile(gl, gl.VERTEX_SHADER, vs));
        gl.attachShader(p, compile(gl, gl.FRAGMENT_SHADER, fs));
        gl.bindAttribLocation(p, 0, 'position');
        gl.bindAttribLocation(p, 1, 'normal');
        gl.linkProgram(p);
        if (!gl.getProgramParameter(p, gl.LINK_STATUS))
            throw new Error('program: ' + gl.getProgramInfoLog(p));
        return p;
    }

    function initView3d() {
        const canvas = $('view3d');
        const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false,
            alpha: false, premultipliedAlpha: false, depth: false });
        if (!gl)
            return { error: 'WebGL 2 is not available here' };
        if (!gl.getExtension('EXT_color_buffer_float'))
            return { error: 'this WebGL 2 cannot render to float buffers (EXT_color_buffer_float)' };
        const v = { gl: gl, programs: new Map(), scene: null, sceneName: '', size: [0, 0],
            quad: link(gl, QUAD_VS, QUAD_FS), texture: gl.createTexture(), fb: [], view: null, generation: 0, metricsTimer: 0,
            heap: { ref: 0, img: 0, out: 0, bytes: 0 } };
        v.quadBuf = gl.createBuffer();
        gl.bindBuffer(gl.ARRAY_BUFFER, v.quadBuf);
        gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
        v.quadVao = gl.createVertexArray();
        gl.bindVertexArray(v.quadVao);
        gl.enableVertexAttribArray(0);
        gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
        gl.bindVertexArray(null);
        return v;
    }

    function programFor(v, handle, key) {
        if (v.programs.has(key))
            return v.programs.get(key);
        const src = readString(api.shader(handle));
        if (!src)
            throw new Error(lastError().message);
        const cut = src.indexOf('// ---- fragment ----');
        const vs = src.slice(0, cut), fs = src.slice(cut);
        const gl = v.gl;
        const p = link(gl, vs.slice(vs.indexOf('#version')), fs.slice(fs.indexOf('#version')));
        const loc = {};
        for (const name of ['view_projection', 'eye', 'light_count', 'light_kind', 'light_vector',
            'light_color', 'diffuse', 'specular', 'ambient', 'exponent', 'lobe_scale',
            'phong_geometry'])
            loc[name] = gl.getUniformLocation(p, name);
        const entry = { program: p, loc: loc };
        if (v.programs.size > 40) {
            for (const e of v.programs.values())
                gl.deleteProgram(e.program);
            v.programs.clear();
        }
        v.programs.set(key, entry);
        return entry;
    }

    function loadScene(v, name) {
        if (v.sceneName === name)
            return;
        const gl = v.gl;
        if (v.scene) {
            api.sceneFree(v.scene.handle);
            gl.deleteBuffer(v.scene.vbo);
            gl.deleteBuffer(v.scene.ibo);
            gl.deleteVertexArray(v.scene.vao);
        }
        const h = api.sceneNew(name);
        if (!h)
            throw new Error(lastError().message);
        const vc = api.sceneVertexCount(h), ic = api.sceneIndexCount(h);
        const vp = api.sceneVertices(h), ip = api.sceneIndices(h);
        const s = { handle: h, groups: JSON.parse(readString(api.sceneGroups(h))) };
        s.vao = gl.createVertexArray();
        gl.bindVertexArray(s.vao);
        s.vbo = gl.createBuffer();
        gl.bindBuffer(gl.ARRAY_BUFFER, s.vbo);
        gl.bufferData(gl.ARRAY_BUFFER, M.HEAPF32.subarray(vp / 4, vp / 4 + 6 * vc), gl.STATIC_DRAW);
        s.ibo = gl.createBuffer();
        gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, s.ibo);
        gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, M.HEAPU32.subarray(ip / 4, ip / 4 + ic), gl.STATIC_DRAW);
        gl.enableVertexAttribArray(0);
        gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 24, 0);
        gl.enableVertexAttribArray(1);
        gl.vertexAttribPointer(1, 3, gl.FLOAT, false, 24, 12);
        gl.bindVertexArray(null);
        v.scene = s;
        v.sceneName = name;
    }

    function ensureTargets(v, w, h) {
        if (v.size[0] === w && v.size[1] === h)
            return;
        const gl = v.gl;
        for (const t of v.fb) {
            gl.deleteFramebuffer(t.fb);
            gl.deleteTexture(t.tex);
            gl.deleteRenderbuffer(t.depth);
        }
        v.fb = [];
        for (let i = 0; i < 2; i++) {
            const t = { fb: gl.createFramebuffer(), tex: gl.createTexture(), depth: gl.createRenderbuffer() };
            gl.bindTexture(gl.TEXTURE_2D, t.tex);
            gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, w, h);
            gl.bindRenderbuffer(gl.RENDERBUFFER, t.depth);
            gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, w, h);
            gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
            gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, t.tex, 0);
            gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, t.depth);
            if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE)
                throw new Error('float framebuffer incomplete');
            v.fb.push(t);
        }
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.bindTexture(gl.TEXTURE_2D, v.texture);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
        const canvas = $('view3d');
        canvas.width = w;
        canvas.height = h;
        canvas.style.aspectRatio = w + ' / ' + h;
        canvas.style.width = w + 'px';
        const heap = v.heap;
        if (heap.ref)
            M._free(heap.ref);
        const pixels = w * h;
        heap.ref = M._malloc(2 * 16 * pixels + 4 * pixels);
        heap.img = heap.ref + 16 * pixels;
        heap.out = heap.ref + 32 * pixels;
        v.size = [w, h];
    }

    function setUniforms(gl, e, view) {
        const L = e.loc;
        const kind = new Int32Array(8), vec = new Float32Array(24), col = new Float32Array(24);
        view.lights.forEach((l, i) => {
            kind[i] = l.kind;
            vec.set(l.vector, 3 * i);
            col.set(l.colour, 3 * i);
        });
        gl.uniformMatrix4fv(L.view_projection, false, new Float32Array(view.view_projection));
        gl.uniform3fv(L.eye, new Float32Array(view.eye));
        gl.uniform1i(L.light_count, view.lights.length);
        gl.uniform1iv(L.light_kind, kind);
        gl.uniform3fv(L.light_vector, vec);
        gl.uniform3fv(L.light_color, col);
        gl.uniform3fv(L.diffuse, new Float32Array(view.diffuse));
        gl.uniform3fv(L.specular, new Float32Array(view.specular));
        gl.uniform1f(L.ambient, view.ambient);
        gl.uniform1i(L.phong_geometry, view.geometry);
    }

    /* One render into a float framebuffer, read back into the module's heap
     * at dest; columns: [x, width] to shade only those (the split view's
     * halves), else all. */
    function drawScene(v, target, entry, view, dest, columns) {
        const gl = v.gl, s = v.scene;
        gl.bindFramebuffer(gl.FRAMEBUFFER, target.fb);
        gl.viewport(0, 0, v.size[0], v.size[1]);
        gl.enable(gl.DEPTH_TEST);
        gl.depthFunc(gl.LESS);
        /* Back faces of a closed surface seen from outside are always behind
         * its front faces: culling them changes no pixel and halves the
         * triangles the software rasteriser sets up. The teapot is open. */
        if (CLOSED_SCENES.includes(v.sceneName) && state.cam[2] > 1) {
            gl.enable(gl.CULL_FACE);
            gl.cullFace(gl.BACK);
            gl.frontFace(gl.CCW);
        } else {
            gl.disable(gl.CULL_FACE);
        }
        /* the background's value, alpha 0: the composite reads coverage
         * from alpha */
        gl.clearBufferfv(gl.COLOR, 0, new Float32Array([0.012, 0.012, 0.012, 0]));
        gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1.0, 0);
        if (columns) {
            gl.enable(gl.SCISSOR_TEST);
            gl.scissor(columns[0], 0, columns[1], v.size[1]);
        }
        gl.useProgram(entry.program);
        setUniforms(gl, entry, view);
        gl.bindVertexArray(s.vao);
        const pass = () => s.groups.forEach((g, i) => {
            if (!g.count)
                return;
            const vg = view.groups[i] || view.groups[0];
            gl.uniform1f(entry.loc.exponent, vg.n);
            gl.uniform1f(entry.loc.lobe_scale, vg.lobe_scale);
            gl.drawElements(gl.TRIANGLES, g.count, gl.UNSIGNED_INT, 4 * g.first);
        });
        pass();
        gl.bindVertexArray(null);
        gl.disable(gl.SCISSOR_TEST);
        const [w, h] = v.size;
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, M.HEAPF32.subarray(dest / 4, dest / 4 + 4 * w * h));
    }

    function showMetrics(vm) {
        const text = readString(api.framesMetrics());
        if (!text)
            return;
        const diff = JSON.parse(text);
        const psnr = diff.psnr_db === null ? '∞' : diff.psnr_db.toFixed(2);
        const status = $('view-metrics');
        status.classList.remove('stale');
        status.textContent = (vm ? vm.name : 'phong') + ' against cos^n: PSNR ' + psnr +
            ' dB, largest difference ' + diff.max_abs_diff + '/255' +
            (state.view === 'error' ? ' (map from 0 to ' + diff.scale_max + '/255)' : '');
    }

    function render3d(models) {
        const status = $('view-metrics');
        if (!view3d || view3d.error) {
            status.textContent = view3d ? view3d.error : '';
            return;
        }
        const vm = viewModel(models);
        const key = JSON.stringify([state.scene, state.cam, state.light, state.geom, state.view,
            state.size, state.n, vm ? vm.key : 'phong']);
        if (key === lastRenderKey)
            return;
        const v = view3d, gl = v.gl;
        try {
            loadScene(v, state.scene);
            const [w, h] = state.size;
            ensureTargets(v, w, h);
            const handle = vm ? vm.handle : 0;
            const l = state.light;
            const viewText = readString(api.viewJson(v.scene.handle, handle, state.n, w, h,
                state.cam[0], state.cam[1], state.cam[2], l ? 1 : 0, l ? l[0] : 0, l ? l[1] : 0,
                l ? l[2] : 0, state.geom === 'phong' ? 1 : 0));
            if (!viewText)
                throw new Error(lastError().message);
            const view = JSON.parse(viewText);
            v.view = view;
            const refProgram = programFor(v, 0, 'b:phong');
            const modelProgram = vm ? programFor(v, vm.handle, vm.key) : refProgram;
            /* What the view shows, at once: the error map needs both frames
             * whole (its scale is the image metrics'); the split view the
             * reference's left half and the model's right half; the others
             * one frame. The whole frames for the image metrics follow once
             * the view has been still for a moment. */
            const g0 = performance.now();
            const mode = VIEW_MODES.indexOf(state.view), half = w >> 1;
            const heap = v.heap;
            let a = heap.ref, b = heap.img;
            if (state.view === 'split') {
                drawScene(v, v.fb[0], refProgram, view, heap.ref, [0, half]);
                drawScene(v, v.fb[1], modelProgram, view, heap.img, [half, w - half]);
            } else if (state.view === 'error') {
                drawScene(v, v.fb[0], refProgram, view, heap.ref, null);
                drawScene(v, v.fb[1], modelProgram, view, heap.img, null);
            } else if (state.view === 'reference') {
                drawScene(v, v.fb[0], refProgram, view, heap.ref, null);
                b = heap.ref;
            } else {
                drawScene(v, v.fb[1], modelProgram, view, heap.img, null);
                a = heap.img;
            }
            const g1 = performance.now();
            stats.gpuMs = g1 - g0;
            if (api.framesLoad(a, b, w, h) !== 0 || api.framesShow(mode, heap.out) !== 0)
                throw new Error(lastError().message);
            stats.framesMs = performance.now() - g1;
            gl.bindFramebuffer(gl.FRAMEBUFFER, null);
            gl.bindTexture(gl.TEXTURE_2D, v.texture);
            gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
            gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                M.HEAPU8.subarray(v.heap.out, v.heap.out + 4 * w * h));
            gl.viewport(0, 0, w, h);
            gl.disable(gl.DEPTH_TEST);
            gl.useProgram(v.quad);
            gl.bindVertexArray(v.quadVao);
            gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
            gl.bindVertexArray(null);
            stats.renderCount++;
            lastRenderKey = key;
            drawLabels(view, w, h, vm);
            const generation = ++v.generation;
            clearTimeout(v.metricsTimer);
            if (state.view === 'error') {
                showMetrics(vm);
            } else {
                status.classList.add('stale');
                v.metricsTimer = setTimeout(() => {
                    if (generation !== v.generation)
                        return;
                    try {
                        drawScene(v, v.fb[0], refProgram, view, heap.ref, null);
                        drawScene(v, v.fb[1], modelProgram, view, heap.img, null);
                        if (api.framesLoad(heap.ref, heap.img, w, h) === 0)
                            showMetrics(vm);
                    } catch (err) {
                        status.textContent = String(err.message || err);
                    }
                }, METRICS_DELAY_MS);
            }
        } catch (err) {
            status.textContent = String(err.message || err);
            lastRenderKey = key;
        }
    }

    function drawLabels(view, w, h, vm) {
        const box = $('view3d-labels');
        const font = Math.max(9, h / 28);
        box.replaceChildren(...view.labels.map((l) => {
            const s = el('span', {}, l.text);
            s.style.left = (100 * l.x / w) + '%';
            s.style.top = (100 * l.y / h) + '%';
            s.style.fontSize = font + 'px';
            return s;
        }));
        const cap = $('view3d-caption');
        const name = vm ? vm.name : 'phong';
        const spans = [];
        if (state.view === 'split') {
            const a = el('span', {}, 'reference');
            a.style.left = '4px';
            const b = el('span', {}, name);
            b.style.right = '4px';
            spans.push(a, b);
        } else {
            const a = el('span', {}, state.view === 'reference' ? 'reference cos^n'
                : state.view === 'error' ? 'error map: ' + name : name);
            a.style.left = '4px';
            spans.push(a);
        }
        cap.replaceChildren(...spans);
    }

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
            M = mod;
            bindApi();
            table = JSON.parse(readString(api.modelsJson()));
            metricNames = JSON.parse(readString(api.metricNames()));
            const phong = { key: 'b:phong', handle: builtinHandle('phong') };
            header = parseRows(readString((() => {
                const ptrs = M._malloc(16);
                M.HEAPU32[ptrs / 4] = phong.handle;
                M.HEAPF64[(ptrs + 8) / 8] = 50;
                const p = api.metricsJson(ptrs, 1, ptrs + 8, 1);
                M._free(ptrs);
                return p;
            })()))[0].map((c) => c.key);
            for (const name of ['lobe', 'polar', 'error', 'epi'])
                plots[name] = new Plot($('plot-' + name));
            buildControls();
            view3d = initView3d();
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
})();
