/* The explorer's plots (the lobe, the polar lobe, the signed error, the
 * epicenter error against n) drawn on canvases, and the metrics table.
 * Axes are ticked and labelled by glint's own tick code (src/plot/ticks.h,
 * through the module), as glint plot and the report label theirs. */
(function (P) {
    'use strict';

    const { state, api, $, el, formatNumber, curve, epiCurve, ticks, metricsRow, CURVE_POINTS,
        EPI_N, N_MIN, N_MAX } = P;

    /* ---- plots ---- */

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

        /* The grid, the ticks and their labels of both axes as glint plot
         * chooses and writes them (at most 8 on x, 6 on y); what was drawn
         * is kept on the canvas as data-axes, for whoever checks it. */
        axes() {
            const c = this.ctx, o = this.opt;
            const axis = (lo, hi, scale, format, max) => {
                const t = ticks(scale, format, lo, hi, max);
                return { lo: lo, hi: hi, scale: scale, format: format, max: max,
                    values: t ? t.values : [], labels: t ? t.labels : [], minor: t ? t.minor : [],
                    drawn: [] };
            };
            const xa = axis(o.x[0], o.x[1], o.xlog ? 'log' : 'linear', o.xformat || 'plain', 8);
            const ya = axis(o.y[0], o.y[1], 'linear', o.yformat || 'plain', 6);
            const inX = (x) => x >= this.x0 - 0.5 && x <= this.x1 + 0.5;
            const inY = (y) => y <= this.y0 + 0.5 && y >= this.y1 - 0.5;
            const segment = (xa0, ya0, xa1, ya1) => {
                c.beginPath();
                c.moveTo(xa0, ya0);
                c.lineTo(xa1, ya1);
                c.stroke();
            };
            c.lineWidth = 1;
            /* a log axis's unlabelled ticks between the decades */
            c.strokeStyle = '#f1f2f5';
            for (const v of xa.minor)
                if (inX(this.X(v)))
                    segment(this.X(v), this.y1, this.X(v), this.y0);
            c.strokeStyle = '#e3e6eb';
            c.fillStyle = '#40454f';
            c.font = '11px system-ui, sans-serif';
            /* each major tick: a grid line across the plot and its label, x
             * below the plot, y to its left */
            const marks = (a, onX) => {
                c.textAlign = onX ? 'center' : 'right';
                c.textBaseline = onX ? 'top' : 'middle';
                a.values.forEach((v, i) => {
                    const at = onX ? this.X(v) : this.Y(v);
                    if (!(onX ? inX(at) : inY(at)))
                        return;
                    if (onX) {
                        segment(at, this.y1, at, this.y0);
                        c.fillText(a.labels[i], at, this.y0 + 4);
                    } else {
                        segment(this.x0, at, this.x1, at);
                        c.fillText(a.labels[i], this.x0 - 5, at);
                    }
                    a.drawn.push(a.labels[i]);
                });
            };
            marks(xa, true);
            marks(ya, false);
            const keep = (a) => ({ lo: a.lo, hi: a.hi, scale: a.scale, format: a.format,
                max: a.max, labels: a.drawn });
            this.canvas.dataset.axes = JSON.stringify({ x: keep(xa), y: keep(ya) });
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
        p.begin({ title: 'Lobe f(γ), n = ' + formatNumber(n), x: [0, xmax], xformat: 'degrees',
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
            xformat: 'degrees',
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
        const epis = models.map((m) => Array.from(epiCurve(m)));
        let emax = 0;
        for (const c of epis)
            for (const v of c)
                if (isFinite(v))
                    emax = Math.max(emax, v);
        p.begin({ title: 'Epicenter error against n', x: [N_MIN, N_MAX], xlog: true,
            y: [0, emax > 0 ? emax * 1.08 : 0.01], yformat: 'percent', xlabel: 'n (log scale)',
            ylabel: 'epi_max_rel' });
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
            for (const k of P.header)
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

    Object.assign(P, { Plot, plots, drawPlots, drawTable });
})(window.glintPage);
