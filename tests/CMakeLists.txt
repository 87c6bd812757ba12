# The unit tests are cmocka programs. The tools' tests need cmocka; the
# library's (GLINT_TOOLS=OFF, where nothing but a compiler, CMake and libm
# may be present) run on tests/nocmocka/cmocka.h, the part of cmocka's
# interface they use, when cmocka is not found.
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CMOCKA IMPORTED_TARGET cmocka)
endif()
add_library(glint_test_harness INTERFACE)
if(CMOCKA_FOUND)
  target_link_libraries(glint_test_harness INTERFACE PkgConfig::CMOCKA)
elseif(GLINT_TOOLS)
  message(FATAL_ERROR "the tests need cmocka (Debian libcmocka-dev): scripts/deps.sh installs it")
else()
  message(STATUS "cmocka not found: the library's tests use tests/nocmocka/cmocka.h")
  target_include_directories(glint_test_harness INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/nocmocka)
endif()

# glint_unit_test(NAME LABEL): NAME.c, a cmocka program, as one test.
function(glint_unit_test name label)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE glint_static glint_test_harness)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endfunction()

glint_unit_test(test_formula lobe)
glint_unit_test(test_models lobe)
# Allocation failures, one at a time, through the linker's --wrap (it
# reaches glint's objects, linked statically, and not the harness).
glint_unit_test(test_no_memory lobe)
target_link_options(test_no_memory PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc)
glint_unit_test(test_batch lobe)
# Whether the library has the NEON level (AArch64): then it must be the best.
target_compile_definitions(test_batch PRIVATE GLINT_TEST_NEON=${GLINT_HAVE_NEON})
glint_unit_test(test_batch_fast lobe)
# The integer forms against exact rationals (128-bit), their bounds, tables.
glint_unit_test(test_fixed lobe)
glint_unit_test(test_analysis analysis)
# The integer forms' error over every input against closed forms, a brute
# force and exact rationals (about a second).
glint_unit_test(test_fixed_analysis lobe)
# What the library was built with: the test checks that the library agrees.
# The tools' tests are the complete suite, NLopt's fits among them.
target_compile_definitions(test_analysis PRIVATE GLINT_TEST_NLOPT=${GLINT_HAVE_NLOPT})
if(GLINT_TOOLS AND NOT GLINT_HAVE_NLOPT)
  message(FATAL_ERROR "the tests need NLopt (Debian libnlopt-dev): scripts/deps.sh installs it")
endif()

# ---- the tools' tests (GLINT_TOOLS) ----
if(GLINT_TOOLS)
# The table writer and the metrics' and fits' tables (src/table).
glint_unit_test(test_table cli)
target_link_libraries(test_table PRIVATE glint_table)
target_compile_definitions(test_table PRIVATE _POSIX_C_SOURCE=200809L)
# --fixed and the integer forms of -m (cli/fixed.c), through the option
# parser: the command's option and model sources, without a command.
glint_unit_test(test_cli_fixed cli)
target_link_libraries(test_cli_fixed PRIVATE glint_cli_lib)
# The shared option helpers (cli/args.c): an enumerated value by its name,
# refused with the list; and the suffix tests of src/common/text.h.
glint_unit_test(test_cli_args cli)
target_link_libraries(test_cli_args PRIVATE glint_cli_lib)
# Meshes: files the test writes (OBJ, PLY, STL, bad input), the built-in
# scenes against their formulas and topology, bounds.
glint_unit_test(test_mesh render)
target_link_libraries(test_mesh PRIVATE glint_render)
# The hostile files' bound: each would take minutes or gigabytes unguarded.
set_tests_properties(test_mesh PROPERTIES TIMEOUT 120)
target_compile_definitions(test_mesh PRIVATE GLINT_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
glint_unit_test(test_render render)
target_link_libraries(test_render PRIVATE glint_render glint_image)
target_compile_definitions(test_render PRIVATE GLINT_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The PNG writer against libspng's reader, and the sRGB conversion on
# every core against the formula.
glint_unit_test(test_image render)
target_link_libraries(test_image PRIVATE glint_image)
# LDR-FLIP against the reference implementation's means of three pairs
glint_unit_test(test_flip render)
target_link_libraries(test_flip PRIVATE glint_image)
target_compile_definitions(test_flip PRIVATE GLINT_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Images read as hostile input: every kind of PNG (libspng's encoder) and
# PFM read back exactly; lies, truncation, CRCs, zlib, NaN, non-images.
glint_unit_test(test_image_read render)
target_link_libraries(test_image_read PRIVATE glint_image)
target_compile_definitions(test_image_read PRIVATE GLINT_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The plots: every figure decoded back (libspng), SVG checked by xmllint,
# failures that leave no file, ticks, legend, and the golden image
# tests/golden/plot_lobe.png (GLINT_UPDATE_GOLDEN=1 rewrites it).
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
add_executable(test_plot test_plot.c)
target_link_libraries(test_plot PRIVATE glint_plot PkgConfig::SPNG PkgConfig::CMOCKA)
target_compile_definitions(test_plot PRIVATE
  GLINT_TEST_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  GLINT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME test_plot COMMAND test_plot)
add_test(NAME plot_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(test_plot PROPERTIES LABELS plot)
set_tests_properties(plot_cli PROPERTIES LABELS "plot;cli")
# Every test that draws text: fontconfig's cache outlives the process
# (tests/lsan.supp), which LeakSanitizer would report.
set(GLINT_TEXT_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
set_tests_properties(test_plot plot_cli PROPERTIES ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")
endif() # GLINT_TOOLS

# The exhaustive f32 sweeps, one test per documented exponent. Sampling:
# phong's f32 form is the C library's powf (five calls per input across the
# levels), so CI checks every 16th float of it; GLINT_TEST_STRIDE samples
# every model (the sanitizer build checks every 127th float). test_ulp says
# on stdout what it checked. The scalar f32 function (the portable kernel
# one element at a time) is held to the batch's bits at every 16th input.
if(GLINT_SANITIZE)
  set(GLINT_TEST_STRIDE 127 CACHE STRING "test_ulp: check every K-th float")
else()
  set(GLINT_TEST_STRIDE 1 CACHE STRING "test_ulp: check every K-th float")
endif()
add_executable(test_ulp test_ulp.c)
target_link_libraries(test_ulp PRIVATE glint_static)
foreach(n 1 2 5 10 50 100 1000)
  add_test(NAME ulp_n${n} COMMAND test_ulp ${n})
  set_tests_properties(ulp_n${n} PROPERTIES LABELS "lobe;ulp;sweep" TIMEOUT 1800
    ENVIRONMENT "GLINT_TEST_STRIDE=${GLINT_TEST_STRIDE};GLINT_TEST_PHONG_STRIDE=16;GLINT_TEST_FORMULA_STRIDE=64;GLINT_TEST_SCALAR_STRIDE=16")
endforeach()
# Their sampled twins, for make check (ctest -LE sweep): every 1021st float.
foreach(n 1 2 5 10 50 100 1000)
  add_test(NAME ulp_sampled_n${n} COMMAND test_ulp ${n})
  set_tests_properties(ulp_sampled_n${n} PROPERTIES LABELS "lobe;ulp;sampled"
    ENVIRONMENT "GLINT_TEST_STRIDE=1021;GLINT_TEST_PHONG_STRIDE=1021;GLINT_TEST_FORMULA_STRIDE=1021")
endforeach()

# The fast forms, the same way: every float in [0, 1] at each level with fast
# kernels, for a few exponents (about 30 s each in Release, 2 cores shared).
add_executable(test_ulp_fast test_ulp_fast.c)
target_link_libraries(test_ulp_fast PRIVATE glint_static)
foreach(n 0.5 1 50 1000)
  add_test(NAME ulp_fast_n${n} COMMAND test_ulp_fast ${n})
  set_tests_properties(ulp_fast_n${n} PROPERTIES LABELS "lobe;ulp;sweep" TIMEOUT 1800
    ENVIRONMENT "GLINT_TEST_STRIDE=${GLINT_TEST_STRIDE}")
  add_test(NAME ulp_fast_sampled_n${n} COMMAND test_ulp_fast ${n})
  set_tests_properties(ulp_fast_sampled_n${n} PROPERTIES LABELS "lobe;ulp;sampled"
    ENVIRONMENT "GLINT_TEST_STRIDE=1021")
endforeach()

if(GLINT_TOOLS)
# The report's numbers, verdicts and folder (src/report).
glint_unit_test(test_report report)
target_link_libraries(test_report PRIVATE glint_report)
target_compile_definitions(test_report PRIVATE _POSIX_C_SOURCE=200809L)
add_test(NAME report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_report.sh $<TARGET_FILE:glint_cli>
  $<TARGET_FILE:glint_nopage>)
set_tests_properties(report PROPERTIES LABELS report ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")

add_test(NAME render_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_render_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(render_cli PROPERTIES LABELS "render;cli" ENVIRONMENT "${GLINT_TEXT_TEST_ENV}" TIMEOUT 300)
# glint diff: closed forms, the reference's FLIP means, every kind of file, refusals.
add_test(NAME diff_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_diff_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(diff_cli PROPERTIES LABELS "render;cli" ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")
set_tests_properties(test_render PROPERTIES ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")
# The comparison study (src/study): scale, sheet size, refusals, a known answer.
glint_unit_test(test_study render)
target_link_libraries(test_study PRIVATE glint_study)
target_compile_definitions(test_study PRIVATE _POSIX_C_SOURCE=200809L)
set_tests_properties(test_study PROPERTIES ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")

# Atomic outputs: groups, signals, long names and messages.
glint_unit_test(test_atomic io)
target_link_libraries(test_atomic PRIVATE glint_plot)
add_test(NAME outputs_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_outputs_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(outputs_cli PROPERTIES LABELS "io;cli" ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")

# The CLI fuzz targets' inputs (the seeds, and whatever a fuzzer found,
# under tests/fuzz/corpus_<target>) replayed with the targets' own checks,
# without libFuzzer: the command's library and the page's files.
foreach(target options values)
  add_executable(replay_fuzz_${target} fuzz/fuzz_${target}.c fuzz/quiet_streams.c fuzz/replay.c)
  target_link_libraries(replay_fuzz_${target} PRIVATE glint_cli_lib glint_explorer_page)
  add_test(NAME replay_fuzz_${target}
    COMMAND replay_fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_${target})
  set_tests_properties(replay_fuzz_${target} PROPERTIES LABELS "cli;fuzz"
    ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")
endforeach()

# The image readers' fuzz inputs (tests/fuzz/corpus_image), replayed the same way.
add_executable(replay_fuzz_image fuzz/fuzz_image.c fuzz/replay.c)
target_link_libraries(replay_fuzz_image PRIVATE glint_image)
add_test(NAME replay_fuzz_image COMMAND replay_fuzz_image ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_image)
set_tests_properties(replay_fuzz_image PROPERTIES LABELS "render;fuzz")

# glint explore: the page's files as the build embedded them, refusals,
# atomicity; and a glint built without the page (the table cmake/embed.cmake
# writes for GLINT_EXPLORER=OFF, linked with the command's own objects), so
# that every build checks what a build without emscripten says.
set(GLINT_NOPAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/nopage)
glint_explorer_manifest(${GLINT_NOPAGE_DIR}/manifest.cmake "${GLINT_EXPLORER_OFF_REASON}" "" "")
add_custom_command(OUTPUT ${GLINT_NOPAGE_DIR}/explorer_files.c
  COMMAND ${CMAKE_COMMAND} -DMANIFEST=${GLINT_NOPAGE_DIR}/manifest.cmake
    -DOUTPUT=${GLINT_NOPAGE_DIR}/explorer_files.c -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${GLINT_NOPAGE_DIR}/manifest.cmake ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding no explorer page (the test's glint without it)" VERBATIM)
add_executable(glint_nopage ${PROJECT_SOURCE_DIR}/cli/main.c ${GLINT_NOPAGE_DIR}/explorer_files.c)
target_link_libraries(glint_nopage PRIVATE glint_cli_lib)
string(REPLACE ";" "," GLINT_TEST_PAGE_FILES "${GLINT_EXPLORER_PAGE_FILES}")
add_test(NAME explore_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_explore_cli.sh
  $<TARGET_FILE:glint_cli> $<TARGET_FILE:glint_nopage> ${PROJECT_SOURCE_DIR} ${GLINT_EXPLORER_BUILT}
  ${GLINT_EXPLORER_DIR}/glint-wasm.js ${GLINT_TEST_PAGE_FILES})
set_tests_properties(explore_cli PROPERTIES LABELS "explore;cli")

# The explorer in a real browser (tests/explorer/test_explorer.mjs): the
# page glint explore writes, opened from file:// in the system's Chromium,
# headless, driven by puppeteer-core (scripts/deps.sh installs both); its
# numbers against glint error, its 3D view against glint render. A build
# that should have the page and has not fails it, with the reason.
if(GLINT_EXPLORER)
  find_program(GLINT_NODE node)
  find_program(GLINT_CHROMIUM NAMES chromium chromium-browser)
  if(GLINT_EXPLORER_BUILT AND GLINT_NODE AND GLINT_CHROMIUM)
    add_test(NAME explorer_browser COMMAND ${GLINT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/explorer/test_explorer.mjs
      --glint $<TARGET_FILE:glint_cli> --chromium ${GLINT_CHROMIUM}
      --out ${CMAKE_CURRENT_BINARY_DIR}/explorer-test)
  else()
    if(NOT GLINT_EXPLORER_BUILT)
      set(GLINT_BROWSER_WHY "${GLINT_EXPLORER_MISSING}")
    elseif(NOT GLINT_NODE)
      set(GLINT_BROWSER_WHY "node was not found (scripts/deps.sh installs it)")
    else()
      set(GLINT_BROWSER_WHY "chromium was not found (scripts/deps.sh installs it)")
    endif()
    add_test(NAME explorer_browser COMMAND sh -c "echo \"FAIL: the explorer's browser test cannot run: $1\"; exit 1"
      sh "${GLINT_BROWSER_WHY}")
  endif()
  # Chromium's software renderer takes both cores
  set_tests_properties(explorer_browser PROPERTIES LABELS "explore;browser" TIMEOUT 300 PROCESSORS 2)
endif()

# The Python module (python/): built by pip into a virtual environment
# from this build's libglint, then its pytest suite (tests/test_python.sh)
# (not in the sanitizer build: CPython would have to load ASan's runtime first)
if(NOT GLINT_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME python COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_python.sh ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR} $<TARGET_FILE:glint_cli>)
  set_tests_properties(python PROPERTIES LABELS "python" TIMEOUT 600 PROCESSORS 2)
endif()

glint_unit_test(test_shader shader)
target_link_libraries(test_shader PRIVATE glint_shader)
# WGSL in a real compiler (tests/explorer/test_wgsl.mjs): Tint in the
# system's Chromium, headless, through the explorer test's launcher. The
# functions run value by value in test_shader_check (glint drives Chromium
# itself there).
find_program(GLINT_NODE node)
find_program(GLINT_CHROMIUM NAMES chromium chromium-browser)
if(GLINT_NODE AND GLINT_CHROMIUM)
  add_test(NAME shader_wgsl COMMAND ${GLINT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/explorer/test_wgsl.mjs
    --glint $<TARGET_FILE:glint_cli> --chromium ${GLINT_CHROMIUM}
    --out ${CMAKE_CURRENT_BINARY_DIR}/wgsl-test)
else()
  add_test(NAME shader_wgsl COMMAND sh -c "echo \"FAIL: the WGSL browser test cannot run: node or chromium was not found (scripts/deps.sh installs them)\"; exit 1")
endif()
# SwiftShader takes both cores
set_tests_properties(shader_wgsl PROPERTIES LABELS "shader;browser" TIMEOUT 600 PROCESSORS 2)
# glint gpu: its parts without the driver; then the command on RADV's null
# device, or (a build without the Vulkan loader and glslang) what it says
glint_unit_test(test_gpu gpu)
target_link_libraries(test_gpu PRIVATE glint_gpu)
target_compile_definitions(test_gpu PRIVATE _POSIX_C_SOURCE=200809L) # setenv, strdup
# glint shader --check's library: every model's GLSL and HLSL on lavapipe
# and its WGSL on WebGPU in Chromium within the bound from the language's
# rules, and a sign flipped failing (GLSL and HLSL are left out, saying so,
# in a build without the Vulkan loader and glslang; Chromium must be here)
glint_unit_test(test_shader_check shader)
target_link_libraries(test_shader_check PRIVATE glint_gpu)
# SwiftShader takes both cores
set_tests_properties(test_shader_check PROPERTIES TIMEOUT 300 PROCESSORS 2)
if(GLINT_HAVE_GPU)
  add_test(NAME gpu_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_gpu_cli.sh $<TARGET_FILE:glint_cli>)
  set_tests_properties(gpu_cli PROPERTIES LABELS "gpu;cli" TIMEOUT 300)
  add_test(NAME shader_check_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_shader_check.sh $<TARGET_FILE:glint_cli>)
  set_tests_properties(shader_check_cli PROPERTIES LABELS "shader;cli" TIMEOUT 120)
else()
  add_test(NAME gpu_cli_missing COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_gpu_missing.sh $<TARGET_FILE:glint_cli>)
  set_tests_properties(gpu_cli_missing PROPERTIES LABELS "gpu;cli")
endif()

# The explorer's calls into glint (src/explore/api.c), natively: the page's
# numbers against closed forms and figures computed apart.
glint_unit_test(test_explore_api explore)
target_sources(test_explore_api PRIVATE ${PROJECT_SOURCE_DIR}/src/explore/api.c)
target_link_libraries(test_explore_api PRIVATE glint_table glint_shader glint_render glint_image glint_plot)
add_test(NAME fixed_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fixed_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(fixed_cli PROPERTIES LABELS cli)
add_test(NAME shader_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_shader_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(shader_cli PROPERTIES LABELS "shader;cli")

add_test(NAME bench_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_cli.sh $<TARGET_FILE:glint_cli>)
# LSAN_OPTIONS: the renderer benchmark runs the OpenGL peer (tests/lsan.supp).
set_tests_properties(bench_cli PROPERTIES LABELS "bench;cli" ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")
add_test(NAME bench_command_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_command_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(bench_command_cli PROPERTIES LABELS "bench;cli" ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")

# Nothing under src/ includes or calls anything in cli/.
set(GLINT_LAYERED_LIBS glint_static glint_table glint_study glint_report glint_render glint_image glint_gpu
  glint_plot glint_shader glint_bench)
set(GLINT_LAYERED_FILES)
foreach(lib ${GLINT_LAYERED_LIBS})
  list(APPEND GLINT_LAYERED_FILES $<TARGET_FILE:${lib}>)
endforeach()
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_layering.sh ${PROJECT_SOURCE_DIR}
  $<TARGET_FILE:glint_cli> ${GLINT_LAYERED_FILES})
set_tests_properties(layering PROPERTIES LABELS cli)

add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:glint_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli PROPERTIES LABELS cli)
# No file points at documents or folders outside the repository.
add_test(NAME self_contained COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(self_contained PROPERTIES LABELS docs)
# The man page against the help it was made from (groff renders it).
if(GLINT_MAN)
  add_test(NAME man COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_man.sh $<TARGET_FILE:glint_cli> ${PROJECT_BINARY_DIR}/glint.1)
  set_tests_properties(man PROPERTIES LABELS cli)
endif()
# A user's own lobe in every command (LSAN_OPTIONS: it draws text).
add_test(NAME formula_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_formula_cli.sh $<TARGET_FILE:glint_cli>)
set_tests_properties(formula_cli PROPERTIES LABELS "cli;formula" ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")
endif() # GLINT_TOOLS

# Installs into a scratch prefix and builds a program against the installed
# copy with pkg-config and with find_package. Not under the sanitizers: the
# consumer is built without them and could not load the instrumented library;
# nor in a cross build, whose programs the host cannot run directly.
if(NOT GLINT_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/install ${GLINT_TOOLS})
  set_tests_properties(install PROPERTIES LABELS install)
  # A parent project that adds this source tree with add_subdirectory: the
  # library only, its build type untouched, glint's flags kept to glint.
  add_test(NAME subproject COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/subproject/run.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(subproject PROPERTIES LABELS install ENVIRONMENT "CC=${CMAKE_C_COMPILER}")
endif()

if(GLINT_TOOLS)
# The OpenGL peer (src/bench/gl_peer.c): the test compares llvmpipe's images
# with glint_render's; glint_gl_peer draws one scene to a PNG.
if(NOT TARGET glint_gl_peer)
  message(FATAL_ERROR "the tests need OSMesa (Debian libosmesa6-dev): scripts/deps.sh installs it")
endif()
add_executable(glint_gl_peer_cli gl/main.c)
set_target_properties(glint_gl_peer_cli PROPERTIES OUTPUT_NAME glint_gl_peer)
target_link_libraries(glint_gl_peer_cli PRIVATE glint_gl_peer)
add_executable(test_gl_peer gl/test_gl_peer.c)
target_link_libraries(test_gl_peer PRIVATE glint_gl_peer PkgConfig::CMOCKA m)
add_test(NAME test_gl_peer COMMAND test_gl_peer)
# LSAN_OPTIONS: OSMesa keeps a buffer record per context for the process (tests/lsan.supp).
set_tests_properties(test_gl_peer PROPERTIES LABELS gl ENVIRONMENT "${GLINT_TEXT_TEST_ENV}")
endif() # GLINT_TOOLS

# ---- the integer forms in hardware (label hardware; not in the sanitizer
# pass: these run external tools on generated text) ----
if(GLINT_TOOLS)
  foreach(tool iverilog vvp verilator yosys)
    string(TOUPPER ${tool} tool_var)
    find_program(GLINT_${tool_var} ${tool})
    if(NOT GLINT_${tool_var})
      message(FATAL_ERROR "the hardware tests need ${tool} (Debian iverilog, verilator, yosys): "
        "scripts/deps.sh installs them")
    endif()
  endforeach()
  add_executable(fixed_expect hardware/fixed_expect.c)
  target_link_libraries(fixed_expect PRIVATE glint_static)
  set(GLINT_HW ${CMAKE_CURRENT_SOURCE_DIR}/hardware/test_fixed_hw.sh)
  add_test(NAME hw_fixed_c COMMAND ${GLINT_HW} c $<TARGET_FILE:glint_cli> $<TARGET_FILE:fixed_expect>
    ${CMAKE_C_COMPILER})
  add_test(NAME hw_fixed_lint COMMAND ${GLINT_HW} lint $<TARGET_FILE:glint_cli>)
  add_test(NAME hw_fixed_usage COMMAND ${GLINT_HW} usage $<TARGET_FILE:glint_cli>)
  set(GLINT_HW_TESTS hw_fixed_c hw_fixed_lint hw_fixed_usage)
  foreach(row schlick:q16 schlick:q16-newton schlick-mod:q16 schlick-mod:q16-newton schlick2:q16
      schlick2:q16-newton lyon:q16 lut256:q16 lut256:12:q16)
    string(REGEX REPLACE ":[^:]*$" "" model ${row})
    string(REGEX REPLACE "^.*:" "" divider ${row})
    string(REPLACE ":" "_" tname ${row})
    add_test(NAME hw_fixed_sim_${tname} COMMAND ${GLINT_HW} sim $<TARGET_FILE:glint_cli>
      $<TARGET_FILE:fixed_expect> ${model} ${divider})
    list(APPEND GLINT_HW_TESTS hw_fixed_sim_${tname})
  endforeach()
  # The stored gate counts (src/shader/fixed_gates.h) regenerated and compared.
  add_test(NAME hw_fixed_gates COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hardware/test_fixed_gates.sh
    $<TARGET_FILE:glint_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fixed_gates.h)
  set_tests_properties(hw_fixed_gates PROPERTIES PROCESSORS 2 TIMEOUT 600)
  list(APPEND GLINT_HW_TESTS hw_fixed_gates)
  set_tests_properties(${GLINT_HW_TESTS} PROPERTIES LABELS hardware)
endif()
