/* The explorer's bridge to glint's WebAssembly module (glint-wasm.js,
 * src/explore/api.h): the module's functions bound by name, the text and
 * arrays that cross into its heap, and the calls the views share (curves,
 * metrics rows, the epicenter curve, axis ticks, the view's lighting). */
(function (P) {
    'use strict';

    const { EPI_N } = P;
    const api = {};
    const builtinHandles = new Map();
    const epiCache = new Map();
    const metricsCache = new Map();
    P.M = null; /* the module, once it has loaded */

    function readString(p) {
        if (!p)
            return null;
        const s = P.M.UTF8ToString(p);
        api.free(p);
        return s;
    }

    function lastError() {
        return JSON.parse(P.M.UTF8ToString(api.errorJson()));
    }

    function bindApi() {
        const w = (name, ret, args) => P.M.cwrap(name, ret, args);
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
        api.viewLayout = w('gx_view_state_layout_json', 'number', []);
        api.viewJson = w('gx_view_json', 'number', ['number']);
        api.ticks = w('gx_ticks_json', 'number', ['number', 'number', 'number', 'number',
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
                P.M._free(scratch.ptr);
            scratch.ptr = P.M._malloc(bytes);
            scratch.bytes = bytes;
        }
        return scratch.ptr;
    }

    /* values[] of a model (0: phong) at the given angles in degrees */
    function curve(handle, n, angles) {
        const count = angles.length;
        const base = scratchF64(2 * count);
        P.M.HEAPF64.set(angles, base / 8);
        if (api.curve(handle, n, base, base + 8 * count, count) !== 0)
            return null;
        return Float64Array.from(P.M.HEAPF64.subarray(base / 8 + count, base / 8 + 2 * count));
    }

    /* The view's state (gx_view_state) in one block of the module's heap,
     * each field written where the module's layout puts it. */
    const viewState = { ptr: 0, layout: null };
    function viewJson(fields) {
        if (!viewState.ptr) {
            viewState.layout = JSON.parse(readString(api.viewLayout()));
            if (viewState.layout.pointer_size !== 4)
                throw new Error('the module\'s pointers are not 32-bit');
            viewState.ptr = P.M._malloc(viewState.layout.size);
        }
        const { ptr, layout } = viewState;
        P.M.HEAPU8.fill(0, ptr, ptr + layout.size);
        for (const name in layout.fields) {
            const f = layout.fields[name], v = fields[name];
            if (v === undefined)
                throw new Error('the view has no ' + name);
            const values = f.count ? v : [v];
            for (let i = 0; i < values.length; i++) {
                const at = ptr + f.offset;
                if (f.type === 'f64')
                    P.M.HEAPF64[at / 8 + i] = values[i];
                else if (f.type === 'i32')
                    P.M.HEAP32[at / 4 + i] = values[i];
                else
                    P.M.HEAPU32[at / 4 + i] = values[i];
            }
        }
        return readString(api.viewJson(ptr));
    }

    /* An axis's ticks as glint plot chooses and labels them (gx_ticks_json):
     * {values, labels, minor, step}, or null for a range with none. */
    const SCALES = { linear: 0, log: 1 };
    const TICK_FORMATS = { plain: 0, percent: 1, degrees: 2 };
    function ticks(scale, format, lo, hi, maxTicks) {
        const text = readString(api.ticks(SCALES[scale], TICK_FORMATS[format], lo, hi, maxTicks));
        return text ? JSON.parse(text) : null;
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
        const ptrs = P.M._malloc(16);
        P.M.HEAPU32[ptrs / 4] = model.handle;
        P.M.HEAPF64[(ptrs + 8) / 8] = n;
        const text = readString(api.metricsJson(ptrs, 1, ptrs + 8, 1));
        P.M._free(ptrs);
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
        P.M.HEAPF64.set(EPI_N, base / 8);
        api.epiCurve(model.handle, base, base + 8 * count, count);
        const out = Float64Array.from(P.M.HEAPF64.subarray(base / 8 + count, base / 8 + 2 * count));
        if (epiCache.size > 200)
            epiCache.clear();
        epiCache.set(model.key, out);
        return out;
    }

    Object.assign(P, {
        api, readString, lastError, bindApi, scratchF64, curve, viewJson, ticks, hex, builtinHandle,
        paletteColour, parseRows, metricsRow, epiCurve
    });
})(window.glintPage);
