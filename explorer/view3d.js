/* The explorer's 3D view: the scene drawn by WebGL 2 with the GLSL that
 * glint exports for each model, lit and seen as glint render would (the
 * module's gx_view_json), read back and encoded, split or compared by the
 * module as glint compare and glint diff do (LDR-FLIP included). */
(function (P) {
    'use strict';

    const { state, stats, api, $, el, readString, lastError, viewJson, viewModel, VIEW_MODES,
        CLOSED_SCENES, METRICS_DELAY_MS } = P;
    let lastRenderKey = '';
    P.view3d = null;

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
        gl.bufferData(gl.ARRAY_BUFFER, P.M.HEAPF32.subarray(vp / 4, vp / 4 + 6 * vc), gl.STATIC_DRAW);
        s.ibo = gl.createBuffer();
        gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, s.ibo);
        gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, P.M.HEAPU32.subarray(ip / 4, ip / 4 + ic), gl.STATIC_DRAW);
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
            P.M._free(heap.ref);
        const pixels = w * h;
        heap.ref = P.M._malloc(2 * 16 * pixels + 4 * pixels);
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
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, P.M.HEAPF32.subarray(dest / 4, dest / 4 + 4 * w * h));
    }

    const FLIP_TIP = 'LDR-FLIP (Andersson et al., HPG 2020): how different the model\'s ' +
        'image looks from the reference\'s when one flips between them, per pixel from 0 ' +
        '(no visible difference) to 1, for a viewer at 67 pixels per degree. Shown: its ' +
        'mean over the whole view and its weighted median, the digits glint diff ' +
        'REFERENCE.png TEST.png prints for these two frames.';

    /* The metrics of the loaded pair: computed by the module once per pair
     * (SSIM and FLIP cost most), the FLIP values shown as the module wrote
     * them, glint diff's "%.5f". */
    function showMetrics(vm) {
        const m0 = performance.now();
        const text = readString(api.framesMetrics());
        stats.metricsMs = performance.now() - m0;
        stats.metricsCount++;
        const status = $('view-metrics');
        status.classList.remove('stale');
        if (!text) {
            status.textContent = lastError().message;
            return;
        }
        const diff = JSON.parse(text);
        const psnr = diff.psnr_db === null ? '∞' : diff.psnr_db.toFixed(2);
        const flipMean = el('span', { id: 'view-flip-mean', 'data-value': diff.flip_mean },
            diff.flip_mean_text);
        const flipMedian = el('span', { id: 'view-flip-median', 'data-value': diff.flip_median },
            diff.flip_median_text);
        const flip = el('span', { class: 'flip' });
        flip.append(el('abbr', { title: FLIP_TIP }, 'FLIP mean'), ' ', flipMean,
            ' (weighted median ', flipMedian, state.view === 'flip' ? '; map from 0 to 1)' : ')');
        status.replaceChildren((vm ? vm.name : 'phong') + ' against cos^n: PSNR ' + psnr +
            ' dB, largest difference ' + diff.max_abs_diff + '/255' +
            (state.view === 'error' ? ' (map from 0 to ' + diff.scale_max + '/255)' : ''),
            el('br'), flip);
    }

    /* The pair the module holds, as the page shows each (the test's way to
     * the pixels the metrics were computed from). */
    P.loadedFrames = function () {
        const v = P.view3d;
        if (!v || v.error || !v.size[0])
            return null;
        const [w, h] = v.size;
        const buf = P.M._malloc(4 * w * h);
        const out = { width: w, height: h };
        try {
            for (const [name, mode] of [['reference', 1], ['model', 0]]) {
                if (api.framesShow(mode, buf) !== 0)
                    return null;
                const px = P.M.HEAPU8.subarray(buf, buf + 4 * w * h);
                let s = '';
                for (let i = 0; i < px.length; i += 8192)
                    s += String.fromCharCode.apply(null, px.subarray(i, i + 8192));
                out[name] = btoa(s);
            }
        } finally {
            P.M._free(buf);
        }
        return out;
    };

    function render3d(models) {
        const status = $('view-metrics');
        if (!P.view3d || P.view3d.error) {
            status.textContent = P.view3d ? P.view3d.error : '';
            return;
        }
        const vm = viewModel(models);
        const key = JSON.stringify([state.scene, state.cam, state.light, state.geom, state.view,
            state.size, state.n, vm ? vm.key : 'phong']);
        if (key === lastRenderKey)
            return;
        const v = P.view3d, gl = v.gl;
        try {
            loadScene(v, state.scene);
            const [w, h] = state.size;
            ensureTargets(v, w, h);
            const viewText = viewJson({ scene: v.scene.handle, model: vm ? vm.handle : 0,
                n: state.n, width: w, height: h, azimuth_deg: state.cam[0],
                elevation_deg: state.cam[1], distance: state.cam[2], light_set: state.light ? 1 : 0,
                light: state.light || [0, 0, 0], geometry: state.geom === 'phong' ? 1 : 0 });
            if (!viewText)
                throw new Error(lastError().message);
            const view = JSON.parse(viewText);
            v.view = view;
            const refProgram = programFor(v, 0, 'b:phong');
            const modelProgram = vm ? programFor(v, vm.handle, vm.key) : refProgram;
            /* What the view shows, at once: the error and FLIP maps need
             * both frames whole; the split view the reference's left half
             * and the model's right half; the others one frame. The image
             * metrics (of the whole frames, drawn again where the view did
             * not need them) follow once the view has been still for a
             * moment, so that dragging does not wait on SSIM and FLIP (the
             * FLIP view, which has computed FLIP already, at once). */
            const g0 = performance.now();
            const mode = VIEW_MODES.indexOf(state.view), half = w >> 1;
            const heap = v.heap;
            let a = heap.ref, b = heap.img;
            if (state.view === 'split') {
                drawScene(v, v.fb[0], refProgram, view, heap.ref, [0, half]);
                drawScene(v, v.fb[1], modelProgram, view, heap.img, [half, w - half]);
            } else if (state.view === 'error' || state.view === 'flip') {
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
                P.M.HEAPU8.subarray(v.heap.out, v.heap.out + 4 * w * h));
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
            const whole = state.view === 'error' || state.view === 'flip';
            status.classList.add('stale');
            v.metricsTimer = setTimeout(() => {
                if (generation !== v.generation)
                    return;
                try {
                    if (!whole) {
                        drawScene(v, v.fb[0], refProgram, view, heap.ref, null);
                        drawScene(v, v.fb[1], modelProgram, view, heap.img, null);
                        if (api.framesLoad(heap.ref, heap.img, w, h) !== 0)
                            throw new Error(lastError().message);
                    }
                    showMetrics(vm);
                } catch (err) {
                    status.classList.remove('stale');
                    status.textContent = String(err.message || err);
                }
            }, state.view === 'flip' ? 0 : METRICS_DELAY_MS);
        } catch (err) {
            /* no image rather than the last one under another model's name */
            gl.bindFramebuffer(gl.FRAMEBUFFER, null);
            gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
            gl.clearColor(0, 0, 0, 1);
            gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
            $('view3d-labels').replaceChildren();
            $('view3d-caption').replaceChildren();
            clearTimeout(v.metricsTimer);
            status.classList.remove('stale');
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
                : state.view === 'error' ? 'error map: ' + name
                    : state.view === 'flip' ? 'FLIP map: ' + name : name);
            a.style.left = '4px';
            spans.push(a);
        }
        cap.replaceChildren(...spans);
    }

    Object.assign(P, { initView3d, render3d });
})(window.glintPage);
