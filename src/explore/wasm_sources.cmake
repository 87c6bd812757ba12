# The explorer's WebAssembly module and page, for cmake/explorer.cmake.
# GLINT_WASM_SOURCES: every C file the module compiles (paths from the
# repository's root): the portable lobe level, the formulas, the analysis
# without the threaded sweep, the tables, the shader export, the scenes,
# the camera, the colours and image metrics, and the page's interface.
set(GLINT_WASM_SOURCES
  src/common/error.c
  src/formula/parse.c
  src/formula/program.c
  src/formula/help.c
  src/formula/block_portable.c
  src/lobe/models.c
  src/lobe/formula_model.c
  src/lobe/dispatch.c
  src/lobe/level_portable.c
  src/analysis/metrics.c
  src/analysis/fit.c
  src/table/table.c
  src/table/builders.c
  src/shader/shader.c
  src/render/scenes.c
  src/render/camera.c
  src/render/mesh_common.c
  src/image/colour.c
  src/image/compare.c
  src/explore/api.c)
# The page's own files, copied as they are beside the module.
set(GLINT_EXPLORER_PAGE_FILES
  explorer/index.html
  explorer/explorer.css
  explorer/explorer.js)
