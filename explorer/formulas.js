/* The explorer's models: the table's checked rows and the formula rows,
 * each parsed by glint, with its parameters' sliders, its fits and the
 * spec (with the parameters' values) that the address and the commands
 * carry. */
(function (P) {
    'use strict';

    const { state, api, $, el, formatNumber, readString, lastError, paletteColour,
        builtinHandle } = P;
    const formulaRows = []; /* {spec, handle, error, model, colour, index, el, fit} */
    let nextFormulaIndex = 0;

    /* The models the views show, in glint error's order: the table's
     * checked rows, then the formulas that parse. */
    function activeModels() {
        const out = [];
        for (const row of P.table)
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
            P.changed();
        });
        remove.addEventListener('click', () => {
            removeFormula(row);
            P.changed();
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
        P.changed();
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

    function viewModel(models) {
        const m = models.find((x) => x.name === state.vm);
        return m || models[0] || null;
    }

    Object.assign(P, {
        formulaRows, activeModels, viewModel, specWithValues, parseRow, addFormula, removeFormula,
        clearFormulas, refreshFormulaRow, setParam, fitParam
    });
})(window.glintPage);
