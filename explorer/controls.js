/* The explorer's controls: the models' boxes, the exponent's slider and
 * box, the fit's metric, the scene's choices and the camera's numbers,
 * dragging and the arrow keys on the 3D view, the copy buttons. */
(function (P) {
    'use strict';

    const { state, api, $, el, formatNumber, lastError, readFragment, applyState, viewModel,
        addFormula, N_MIN, N_MAX, SLIDER_STEPS } = P;
    let lightMode = false;

    /* ---- controls ---- */

    /* Why text is not an n the views take, or '' when it is one. */
    function nProblem(s) {
        const n = Number(s);
        if (s === '' || !/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(s) || !isFinite(n))
            return '"' + s + '" is not a number';
        if (!(n > 0))
            return 'n must be > 0';
        if (api.checkExponent(n) !== 0)
            return lastError().message;
        return '';
    }

    function nToSlider(n) {
        const t = Math.log10(Math.min(N_MAX, Math.max(N_MIN, n))) / Math.log10(N_MAX / N_MIN);
        return String(Math.round(t * SLIDER_STEPS));
    }

    function syncControls() {
        for (const box of document.querySelectorAll('input[data-model]'))
            box.checked = state.models.includes(box.dataset.model);
        $('n-slider').value = nToSlider(state.n);
        if (P.nBad !== null) {
            $('n-input').value = P.nBad;
            $('n-input').classList.add('invalid');
            $('n-error').textContent = nProblem(P.nBad) + ' (the views keep n = ' +
                formatNumber(state.n) + ')';
        } else if (document.activeElement !== $('n-input')) {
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
        for (const row of P.table) {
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
                state.models = P.table.filter((r) => {
                    const b = $('model-' + r.name);
                    return b && b.checked;
                }).map((r) => r.name);
                P.changed();
            });
        }
        for (const name of P.metricNames)
            $('fit-metric').append(el('option', { value: name }, name));
        $('fit-metric').addEventListener('change', () => {
            state.metric = $('fit-metric').value;
            P.changed();
        });

        const add = () => {
            const input = $('formula-new');
            if (!input.value.trim())
                return;
            addFormula(input.value);
            input.value = '';
            P.changed();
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
            P.nBad = null;
            $('n-input').value = formatNumber(n);
            $('n-input').classList.remove('invalid');
            $('n-error').textContent = '';
            P.changed();
        });
        const nInput = () => {
            const s = $('n-input').value.trim();
            const msg = nProblem(s);
            P.nBad = msg ? s : null;
            $('n-input').classList.toggle('invalid', !!msg);
            $('n-error').textContent = msg ? msg + ' (the views keep n = ' + formatNumber(state.n) + ')' : '';
            if (msg)
                return;
            state.n = Number(s);
            $('n-slider').value = nToSlider(state.n);
            P.changed();
        };
        $('n-input').addEventListener('input', nInput);
        $('n-input').addEventListener('change', nInput);

        $('scene').addEventListener('change', () => { state.scene = $('scene').value; P.changed(); });
        $('geometry').addEventListener('change', () => { state.geom = $('geometry').value; P.changed(); });
        $('view-mode').addEventListener('change', () => { state.view = $('view-mode').value; P.changed(); });
        $('view-model').addEventListener('change', () => { state.vm = $('view-model').value; P.changed(); });
        $('size').addEventListener('change', () => {
            const m = /^(\d+)x(\d+)$/.exec($('size').value);
            state.size = [+m[1], +m[2]];
            P.changed();
        });
        const camInput = (i, id, ok) => {
            $(id).addEventListener('change', () => {
                const v = Number($(id).value);
                const good = $(id).value.trim() !== '' && isFinite(v) && ok(v);
                $(id).classList.toggle('invalid', !good);
                if (!good)
                    return;
                state.cam[i] = v;
                P.changed();
            });
        };
        camInput(0, 'cam-az', () => true);
        camInput(1, 'cam-el', (v) => v >= -90 && v <= 90);
        camInput(2, 'cam-dist', (v) => v > 0 && v <= 1000);
        $('light-toggle').addEventListener('click', () => {
            lightMode = !lightMode;
            $('light-toggle').setAttribute('aria-pressed', String(lightMode));
        });
        $('light-reset').addEventListener('click', () => { state.light = null; P.changed(); });

        for (const b of document.querySelectorAll('button.copy'))
            b.addEventListener('click', () => copyCommand($(b.dataset.for), b));

        setupDrag();
        window.addEventListener('hashchange', () => {
            applyState(readFragment());
            P.update();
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
                v = P.view3d && P.view3d.view && P.view3d.view.lights.length ? P.view3d.view.lights[0].vector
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
        P.changed();
    }

    Object.assign(P, { nProblem, syncControls, syncViewModelSelect, buildControls });
})(window.glintPage);
