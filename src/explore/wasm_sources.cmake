# The C files of the explorer's WebAssembly module (paths from the source
# root): the lobe, formula and analysis layers, the tables, the shader
# export, the built-in scenes, the camera and lighting, the colour code and
# the image metrics and LDR-FLIP, the axes' ticks, and the page's calls
# (src/explore/api.c). Single-threaded and without SIMD levels, NLopt,
# cairo, libspng or assimp: no sweep.c, ulp.c, the rasterizer (raster*.c,
# shade.c), mesh.c or image.c. parallel.c is in for flip.c, which the page
# calls with one thread (no thread is started; the module has no pthreads).
set(GLINT_WASM_SOURCES
  src/common/error.c
  src/common/parallel.c
  src/formula/parse.c
  src/formula/program.c
  src/formula/help.c
  src/formula/block_portable.c
  src/lobe/models.c
  src/lobe/formula_model.c
  src/lobe/resolve.c
  src/lobe/dispatch.c
  src/lobe/level_portable.c
  src/analysis/metrics.c
  src/analysis/fit.c
  src/table/table.c
  src/table/builders.c
  src/shader/shader.c
  src/shader/sink.c
  src/render/scenes.c
  src/render/camera.c
  src/render/mesh_common.c
  src/image/colour.c
  src/image/compare.c
  src/image/flip.c
  src/plot/ticks.c
  src/explore/api.c)

# The page's own files, copied beside the module (glint-wasm.js). The
# scripts are classic ones on one namespace (a page from file:// loads no ES
# modules), loaded by index.html in this order: page.js first, explorer.js
# (which starts the page) last.
set(GLINT_EXPLORER_PAGE_FILES
  explorer/index.html
  explorer/explorer.css
  explorer/page.js
  explorer/bridge.js
  explorer/formulas.js
  explorer/plots.js
  explorer/view3d.js
  explorer/address.js
  explorer/controls.js
  explorer/explorer.js)
