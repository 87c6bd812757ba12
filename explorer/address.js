/* The explorer's state as text: the page's address (#m=...&n=...: the
 * links from glint report use it, so its form stays) read and written,
 * and the glint commands that compute the same in a terminal. */
(function (P) {
    'use strict';

    const { state, $, formatNumber, cloneState, DEFAULTS, SCENES, VIEW_MODES, formulaRows,
        activeModels, viewModel, addFormula, clearFormulas } = P;

    /* ---- commands ---- */

    function shellQuote(s) {
        s = String(s);
        if (/^[A-Za-z0-9_.,:\/=+@%-]+$/.test(s))
            return s;
        return "'" + s.replace(/'/g, "'\\''") + "'";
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
        for (const row of P.table)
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
                if (v && P.table.some((r) => r.name === v && !r.family && r.name !== 'phong') &&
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
            case 'n':
                /* a bad n is shown in the n box as typed, not replaced */
                if (P.nProblem(v.trim()))
                    s.badN = v.trim();
                else
                    s.n = Number(v);
                break;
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
                if (P.metricNames.includes(v))
                    s.metric = v;
                break;
            }
        }
        s.formulas = specs;
        return s;
    }

    function applyState(s) {
        P.nBad = s.badN !== undefined ? s.badN : null;
        delete s.badN;
        Object.assign(state, s);
        clearFormulas();
        for (const spec of s.formulas)
            addFormula(spec);
        P.syncControls();
    }

    Object.assign(P, { drawCommands, writeFragment, readFragment, applyState });
})(window.glintPage);
