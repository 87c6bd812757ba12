cmake_minimum_required(VERSION 3.16)
project(glint VERSION 0.2.0 DESCRIPTION "The specular highlight of the Blinn/Phong model and its cheap approximations" LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

# Top level, or inside another project (add_subdirectory, FetchContent)?
# PROJECT_IS_TOP_LEVEL is CMake 3.21's; the comparison works before it.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(GLINT_TOP_LEVEL ON)
else()
  set(GLINT_TOP_LEVEL OFF)
endif()
# The build type is the parent's business when glint is a part of it.
if(GLINT_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLINT_TOOLS "The glint command, its plots, renderer, images, shader export and benchmarks (cairo, libspng, assimp, SLEEF); OFF builds libglint alone" ${GLINT_TOP_LEVEL})
option(GLINT_SIMD "SIMD kernels: SSE2, AVX2, AVX-512 on x86-64 (chosen at run time), NEON on AArch64; OFF builds the portable kernels only" ON)
option(GLINT_WERROR "Treat warnings as errors" OFF)
option(GLINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLINT_TESTS "Build the tests (of the library alone when GLINT_TOOLS is OFF)" ${GLINT_TOP_LEVEL})
option(GLINT_INSTALL "Install rules for the library, its headers, CMake package and pkg-config file" ON)
option(GLINT_MAN "With the tools: the man page glint.1, generated from glint's own help by help2man" ON)
option(GLINT_FUZZ "Build the libFuzzer targets: formulas, options, scene values, the image readers, the mesh import (clang; with ASan and UBSan)" OFF)

include(GNUInstallDirs)
include(CheckCCompilerFlag)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

# The flags of glint's own targets, and of no one else's: glint_own_flags at
# the end of this file gives them to every target defined here or below, so
# that a project that adds glint keeps its own warnings and code generation.
# The project measures floating-point error: the compiler must not fuse or
# reassociate. -ffp-contract=off stops a*b+c becoming an FMA (GCC's GNU modes
# and clang contract by default). No fast-math flags, anywhere.
set(GLINT_COMPILE_FLAGS -ffp-contract=off -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
# Nor from the caller: flags that let the compiler change results are refused.
foreach(glint_flags_var CMAKE_C_FLAGS CMAKE_C_FLAGS_RELEASE CMAKE_C_FLAGS_RELWITHDEBINFO
        CMAKE_C_FLAGS_DEBUG CMAKE_C_FLAGS_MINSIZEREL)
  if("${${glint_flags_var}}" MATCHES "fast-math|-Ofast|unsafe-math|finite-math|no-math-errno|associative-math|reciprocal-math")
    message(FATAL_ERROR "${glint_flags_var} = '${${glint_flags_var}}': glint measures floating-point "
      "error, and that flag lets the compiler change it; build without it")
  endif()
endforeach()
set(GLINT_LINK_FLAGS)
if(GLINT_WERROR)
  list(APPEND GLINT_COMPILE_FLAGS -Werror)
endif()
if(GLINT_SANITIZE)
  list(APPEND GLINT_COMPILE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  list(APPEND GLINT_LINK_FLAGS -fsanitize=address,undefined)
endif()
if(GLINT_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  if(NOT GLINT_TOOLS)
    message(FATAL_ERROR "GLINT_FUZZ needs GLINT_TOOLS=ON (the fuzz target uses the shader export)")
  endif()
  # The sanitizers beside libFuzzer: ASan and UBSan by default. "undefined"
  # alone runs the mesh targets many times faster (ASan gives every large
  # buffer assimp allocates fresh pages; glibc's malloc reuses them), for
  # long runs; CI keeps both.
  set(GLINT_FUZZ_SANITIZERS "address,undefined" CACHE STRING "the -fsanitize= list of the fuzz build")
  list(APPEND GLINT_COMPILE_FLAGS -fsanitize=fuzzer-no-link,${GLINT_FUZZ_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  list(APPEND GLINT_LINK_FLAGS -fsanitize=${GLINT_FUZZ_SANITIZERS})
endif()

set(GLINT_HAVE_X86_SIMD 0)
if(GLINT_SIMD AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  check_c_compiler_flag(-mavx512f GLINT_CC_HAS_AVX512F)
  if(GLINT_CC_HAS_AVX512F)
    set(GLINT_HAVE_X86_SIMD 1)
  endif()
endif()
# NEON (Advanced SIMD) is part of every AArch64 core: no option, no check.
set(GLINT_HAVE_NEON 0)
if(GLINT_SIMD AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  set(GLINT_HAVE_NEON 1)
endif()

configure_file(include/glint/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/glint/version.h @ONLY)

# ---- the library -----------------------------------------------------------
set(GLINT_LIB_SOURCES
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
  src/lobe/fixed.c
  src/lobe/fixed_deprecated.c
  src/lobe/level_portable.c
  src/analysis/metrics.c
  src/analysis/sweep.c
  src/analysis/ulp.c
  src/analysis/fixed_error.c
  src/analysis/fit.c)
if(GLINT_HAVE_X86_SIMD)
  list(APPEND GLINT_LIB_SOURCES src/lobe/level_sse2.c src/lobe/level_avx2.c src/lobe/level_avx512.c
    src/formula/block_sse2.c src/formula/block_avx2.c src/formula/block_avx512.c)
  set_source_files_properties(src/lobe/level_sse2.c PROPERTIES COMPILE_OPTIONS "-msse2")
  set_source_files_properties(src/lobe/level_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/lobe/level_avx512.c PROPERTIES COMPILE_OPTIONS "-mavx512f")
  set_source_files_properties(src/formula/block_sse2.c PROPERTIES COMPILE_OPTIONS "-msse2")
  set_source_files_properties(src/formula/block_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/formula/block_avx512.c PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
if(GLINT_HAVE_NEON)
  list(APPEND GLINT_LIB_SOURCES src/lobe/level_neon.c src/formula/block_neon.c)
endif()

# NLopt, when present, lets glint_fit tune several parameters at once
# (Subplex); without it the library needs libm alone and fits one.
find_package(PkgConfig)
set(GLINT_HAVE_NLOPT 0)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(NLOPT IMPORTED_TARGET nlopt)
  if(NLOPT_FOUND)
    set(GLINT_HAVE_NLOPT 1)
  endif()
endif()

add_library(glint_objects OBJECT ${GLINT_LIB_SOURCES})
set_target_properties(glint_objects PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_compile_definitions(glint_objects PRIVATE GLINT_BUILDING GLINT_HAVE_X86_SIMD=${GLINT_HAVE_X86_SIMD}
  GLINT_HAVE_NEON=${GLINT_HAVE_NEON} GLINT_HAVE_NLOPT=${GLINT_HAVE_NLOPT})
if(GLINT_HAVE_NLOPT)
  target_include_directories(glint_objects PRIVATE ${NLOPT_INCLUDE_DIRS})
endif()
# sysconf (the default thread count).
set_source_files_properties(src/common/parallel.c PROPERTIES COMPILE_DEFINITIONS _POSIX_C_SOURCE=200809L)
target_include_directories(glint_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)

# The soname carries what glint.h promises: while the major version is 0,
# a new minor version may break the interface, so the soname has both.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(GLINT_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(GLINT_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
foreach(kind shared static)
  if(kind STREQUAL "shared")
    add_library(glint SHARED $<TARGET_OBJECTS:glint_objects>)
    set(tgt glint)
    set_target_properties(glint PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${GLINT_SOVERSION})
  else()
    add_library(glint_static STATIC $<TARGET_OBJECTS:glint_objects>)
    set(tgt glint_static)
    set_target_properties(glint_static PROPERTIES OUTPUT_NAME glint)
  endif()
  target_include_directories(${tgt} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${tgt} PUBLIC m Threads::Threads)
endforeach()
set(GLINT_PC_REQUIRES_PRIVATE "")
if(GLINT_HAVE_NLOPT)
  target_link_libraries(glint PRIVATE ${NLOPT_LINK_LIBRARIES})
  target_link_libraries(glint_static PUBLIC $<BUILD_INTERFACE:${NLOPT_LINK_LIBRARIES}> $<INSTALL_INTERFACE:nlopt>)
  set(GLINT_PC_REQUIRES_PRIVATE "Requires.private: nlopt")
endif()
add_library(glint::glint ALIAS glint)
add_library(glint::glint_static ALIAS glint_static)

# What python/setup.py builds the Python module with (python/README.md):
# the headers, the static library (position-independent objects) and what
# it links. The render layer joins it below where the tools are built.
set(GLINT_PY_ARCHIVES "\"$<TARGET_FILE:glint_static>\"")
set(GLINT_PY_LIBRARIES "\"m\", \"pthread\"")
if(GLINT_HAVE_NLOPT)
  set(GLINT_PY_LIBRARIES "\"nlopt\", ${GLINT_PY_LIBRARIES}")
endif()

# ---- the tools (GLINT_TOOLS): everything below up to the install rules -----
# Not installed but for the command and its man page; they need cairo,
# libspng, assimp and SLEEF (OSMesa optional). Not indented, to keep the
# blocks as they were.
if(GLINT_TOOLS)

# ---- plots (internal to the tool: not installed) ---------------------------
find_package(PkgConfig REQUIRED)
if(NOT GLINT_HAVE_NLOPT)
  message(WARNING "NLopt (Debian libnlopt-dev) not found: glint fit tunes one parameter at a time")
endif()
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# ---- io: atomic files, groups of them, folders of outputs ---------------------
add_library(glint_io STATIC src/io/atomic.c src/io/folder.c)
target_link_libraries(glint_io PUBLIC glint_static)

# ---- plots (their PNGs through the image layer's writer) ---------------------
add_library(glint_plot STATIC src/plot/plot.c src/plot/ticks.c src/plot/figures.c)
target_include_directories(glint_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/plot)
target_link_libraries(glint_plot PUBLIC glint_image glint_io glint_static PkgConfig::CAIRO m)

# ---- render (internal to the tool: not installed) --------------------------
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
set(GLINT_RENDER_SOURCES
  src/render/mesh.c
  src/render/mesh_common.c
  src/render/mesh_scan.c
  src/render/scenes.c
  src/render/camera.c
  src/render/raster.c
  src/render/raster_setup.c
  src/render/raster_tile.c
  src/render/shade.c)
add_library(glint_render STATIC ${GLINT_RENDER_SOURCES})
target_include_directories(glint_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/render)
# the image layer's sRGB table: a PNG render resolves straight to bytes
target_link_libraries(glint_render PUBLIC glint_image glint_static PkgConfig::ASSIMP Threads::Threads m)

# ---- images: PNG, PFM, image metrics, the comparison sheet -------------------
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# the PNG writer deflates with zlib itself, in stripes on every core
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
add_library(glint_image STATIC src/image/image.c src/image/image_read.c src/image/colour.c src/image/compare.c
  src/image/flip.c src/image/montage.c)
# flip.c's 32-byte vectors are only passed to inlined functions: no note on their ABI;
# its AVX2 clone only with GLINT_SIMD
set_source_files_properties(src/image/flip.c PROPERTIES COMPILE_OPTIONS -Wno-psabi
  COMPILE_DEFINITIONS GLINT_HAVE_X86_SIMD=${GLINT_HAVE_X86_SIMD})
target_include_directories(glint_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/image)
target_link_libraries(glint_image PUBLIC glint_io PkgConfig::SPNG PkgConfig::ZLIB PkgConfig::CAIRO
  Threads::Threads m)

# glint/render.h's one call: the render and the PNG's sRGB bytes, for the
# Python module (which links it into a shared object: position-independent
# code here and in what it needs; hidden symbols keep calls direct)
add_library(glint_render_image STATIC src/render/image_api.c)
target_link_libraries(glint_render_image PUBLIC glint_render glint_image)
foreach(lib glint_render_image glint_render glint_image glint_io)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
endforeach()
set(GLINT_PY_ARCHIVES "\"$<TARGET_FILE:glint_render_image>\", \"$<TARGET_FILE:glint_render>\", \"$<TARGET_FILE:glint_image>\", \"$<TARGET_FILE:glint_io>\", ${GLINT_PY_ARCHIVES}")
set(GLINT_PY_LIBRARIES "\"assimp\", \"z\", ${GLINT_PY_LIBRARIES}")
set(GLINT_PY_RENDER "true")

# ---- tables: the writer (aligned, CSV, Markdown, JSON, HTML) and the
# metrics' and fits' tables -------------------------------------------------
add_library(glint_table STATIC src/table/table.c src/table/builders.c)
target_include_directories(glint_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/table)
target_link_libraries(glint_table PUBLIC glint_static)

# ---- the comparison study: every model rendered, compared, on one sheet ----
add_library(glint_study STATIC src/study/study.c)
target_include_directories(glint_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/study)
target_link_libraries(glint_study PUBLIC glint_render glint_image glint_table glint_static m)

# ---- the report: its numbers, verdicts, folder, page and files ------------
add_library(glint_report STATIC src/report/report.c src/report/folder.c src/report/hardware.c
  src/report/gpu.c src/report/page.c src/report/files.c)
target_include_directories(glint_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/report)
# glint_gpu is there with or without the GPU compiler: without it the
# section on a GPU says what is missing
target_link_libraries(glint_report PUBLIC glint_study glint_table glint_plot glint_gpu glint_static m)

# ---- shader export ---------------------------------------------------------
add_library(glint_shader STATIC src/shader/shader.c src/shader/fixed_export.c src/shader/sink.c)
target_include_directories(glint_shader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/shader)
target_link_libraries(glint_shader PUBLIC glint_static m)

# ---- the lobe benchmark and its peers (SLEEF) -----------------------------
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
set(GLINT_BENCH_SOURCES src/bench/bench.c src/bench/sleef_purec.c src/bench/naive_purec.c)
if(GLINT_HAVE_X86_SIMD)
  list(APPEND GLINT_BENCH_SOURCES src/bench/sleef_sse2.c src/bench/sleef_avx2.c src/bench/sleef_avx512.c)
  set_source_files_properties(src/bench/sleef_sse2.c PROPERTIES COMPILE_OPTIONS "-msse2")
  set_source_files_properties(src/bench/sleef_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/bench/sleef_avx512.c PROPERTIES COMPILE_OPTIONS "-mavx512f")
  # the naive loops: exactly the instruction sets of the batch levels they meet
  list(APPEND GLINT_BENCH_SOURCES src/bench/naive_sse2.c src/bench/naive_avx2.c src/bench/naive_avx512.c)
  set_source_files_properties(src/bench/naive_sse2.c PROPERTIES COMPILE_OPTIONS "-msse2")
  set_source_files_properties(src/bench/naive_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/bench/naive_avx512.c PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
# The OpenGL peer: Mesa's llvmpipe through OSMesa draws glint's scenes
# with the shaders glint_shader_emit writes (the renderer benchmark, and
# the cross-check in tests/gl). Without OSMesa, glint bench times glint
# alone. Only its headers are used at build time: gl_peer.c opens the
# library when it first draws (its libLLVM would otherwise be mapped into
# every glint process at start-up).
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
set(GLINT_HAVE_GL_PEER 0)
if(OSMESA_FOUND)
  set(GLINT_HAVE_GL_PEER 1)
  add_library(glint_gl_peer STATIC src/bench/gl_peer.c)
  target_include_directories(glint_gl_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/bench)
  target_include_directories(glint_gl_peer PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_options(glint_gl_peer PRIVATE ${OSMESA_CFLAGS_OTHER})
  target_link_libraries(glint_gl_peer PUBLIC glint_render glint_shader glint_image Threads::Threads
    ${CMAKE_DL_LIBS})
endif()
list(APPEND GLINT_BENCH_SOURCES src/bench/bench_render.c src/bench/bench_command.c)
add_library(glint_bench STATIC ${GLINT_BENCH_SOURCES})
target_compile_definitions(glint_bench PRIVATE GLINT_HAVE_X86_SIMD=${GLINT_HAVE_X86_SIMD}
  GLINT_HAVE_GL_PEER=${GLINT_HAVE_GL_PEER})
target_include_directories(glint_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/bench)
target_link_libraries(glint_bench PUBLIC glint_static glint_render glint_image PkgConfig::SLEEF m)
if(GLINT_HAVE_GL_PEER)
  target_link_libraries(glint_bench PUBLIC glint_gl_peer)
endif()

# ---- the explorer: glint's C as WebAssembly, and its page, built into glint ---
include(cmake/explorer.cmake)

# ---- on a GPU: RADV's compiler through Vulkan, GLSL to SPIR-V by glslang ----
# Optional: without the Vulkan loader (libvulkan-dev) and glslang
# (glslang-dev), glint gpu says what is missing. glslang's C interface and
# its static libraries (Debian ships no shared glslang): the reference
# front end, the one glslangValidator (the shader tests) is, and its relaxed
# Vulkan rules take the --full program's plain uniforms as they are.
option(GLINT_GPU "glint gpu: GPU machine code and statistics from Mesa's RADV (Vulkan loader, glslang)" ON)
set(GLINT_HAVE_GPU OFF)
if(GLINT_GPU)
  pkg_check_modules(VULKAN IMPORTED_TARGET vulkan)
  find_path(GLSLANG_INCLUDE glslang/Include/glslang_c_interface.h)
  set(GLINT_GLSLANG_LIBS glslang MachineIndependent OSDependent GenericCodeGen OGLCompiler
    SPIRV SPIRV-Tools-opt SPIRV-Tools glslang-default-resource-limits)
  set(GLINT_GLSLANG_FOUND ON)
  set(GLINT_GLSLANG_PATHS)
  foreach(lib ${GLINT_GLSLANG_LIBS})
    find_library(GLINT_LIB_${lib} NAMES lib${lib}.a ${lib})
    if(NOT GLINT_LIB_${lib})
      set(GLINT_GLSLANG_FOUND OFF)
    endif()
    list(APPEND GLINT_GLSLANG_PATHS ${GLINT_LIB_${lib}})
  endforeach()
  if(VULKAN_FOUND AND GLSLANG_INCLUDE AND GLINT_GLSLANG_FOUND)
    set(GLINT_HAVE_GPU ON)
  else()
    message(STATUS "glint gpu: no Vulkan loader or glslang (libvulkan-dev, glslang-dev): glint gpu will say so")
  endif()
endif()
if(GLINT_HAVE_GPU)
  add_library(glint_gpu STATIC src/gpu/targets.c src/gpu/harness.c src/gpu/measure.c
    src/gpu/spirv.c src/gpu/spirv_count.c src/gpu/child.c src/gpu/radv.c src/gpu/lavapipe.c
    src/gpu/check.c src/gpu/webgpu.c)
  target_compile_definitions(glint_gpu PUBLIC GLINT_HAVE_GPU _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
  # HLSL's entry point: glslang 13's C interface names it; before, a line of
  # C++ on the same TShader (src/gpu/hlsl_entry.cpp)
  include(CheckSymbolExists)
  set(CMAKE_REQUIRED_INCLUDES ${GLSLANG_INCLUDE})
  check_symbol_exists(glslang_shader_set_entry_point "glslang/Include/glslang_c_interface.h"
    GLINT_GLSLANG_ENTRY_POINT)
  unset(CMAKE_REQUIRED_INCLUDES)
  if(GLINT_GLSLANG_ENTRY_POINT)
    target_compile_definitions(glint_gpu PRIVATE GLINT_GLSLANG_ENTRY_POINT)
  else()
    enable_language(CXX)
    if(GLINT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "GLINT_FUZZ needs clang for C++ too (src/gpu/hlsl_entry.cpp): "
        "configure with CC=clang CXX=clang++")
    endif()
    target_sources(glint_gpu PRIVATE src/gpu/hlsl_entry.cpp)
    # glslang is built without RTTI: neither does this line use it, nor may
    # UBSan's vptr check (it would need glslang's typeinfo)
    set_source_files_properties(src/gpu/hlsl_entry.cpp PROPERTIES COMPILE_OPTIONS
      "-w;-fno-rtti;-fno-sanitize=vptr")
  endif()
  target_include_directories(glint_gpu PRIVATE ${GLSLANG_INCLUDE})
  # glslang's libraries refer to one another: one group; C++ underneath
  target_link_libraries(glint_gpu PUBLIC glint_shader glint_static PkgConfig::VULKAN
    -Wl,--start-group ${GLINT_GLSLANG_PATHS} -Wl,--end-group stdc++ Threads::Threads m)
else()
  add_library(glint_gpu STATIC src/gpu/targets.c src/gpu/harness.c src/gpu/measure.c
    src/gpu/spirv_count.c src/gpu/check.c src/gpu/webgpu.c)
  target_compile_definitions(glint_gpu PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
  target_link_libraries(glint_gpu PUBLIC glint_shader glint_static m)
endif()

# ---- the command -----------------------------------------------------------
# The command's sources but main.c, built once: the binary, the fuzz and
# replay targets, the test without the explorer page and test_cli_fixed link
# them. The page's files (glint_explorer_page, cli_explorer_files) are the
# binary's to link: a build without the page links a table of its own.
add_library(glint_cli_lib STATIC
  cli/args.c
  cli/format.c
  cli/exponents.c
  cli/models.c
  cli/fixed.c
  cli/progress.c
  cli/cmd_models.c
  cli/cmd_eval.c
  cli/cmd_error.c
  cli/cmd_fit.c
  cli/cmd_plot.c
  cli/cmd_report.c
  cli/cmd_explore.c
  cli/explorer_page.c
  cli/render_opts.c
  cli/cmd_render.c
  cli/cmd_compare.c
  cli/cmd_diff.c
  cli/cmd_shader.c
  cli/shader_check.c
  cli/cmd_bench.c
  cli/cmd_gpu.c)
target_compile_definitions(glint_cli_lib PUBLIC _POSIX_C_SOURCE=200809L)
target_include_directories(glint_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(glint_cli_lib PUBLIC glint_gpu glint_bench glint_shader glint_image glint_render
  glint_plot glint_study glint_report glint_table glint_static)
add_executable(glint_cli cli/main.c)
set_target_properties(glint_cli PROPERTIES OUTPUT_NAME glint)
target_link_libraries(glint_cli PRIVATE glint_cli_lib glint_explorer_page)

# ---- the man page: glint.1 from glint --help and each glint CMD --help -------
if(GLINT_MAN)
  find_program(GLINT_HELP2MAN help2man)
  if(NOT GLINT_HELP2MAN)
    message(FATAL_ERROR "the man page needs help2man (Debian help2man; scripts/deps.sh installs it), "
      "or configure with -DGLINT_MAN=OFF")
  endif()
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/glint.1
    COMMAND ${CMAKE_COMMAND} -E env HELP2MAN=${GLINT_HELP2MAN}
      ${CMAKE_CURRENT_SOURCE_DIR}/man/generate.sh $<TARGET_FILE:glint_cli> ${CMAKE_CURRENT_BINARY_DIR}/glint.1
    DEPENDS glint_cli man/generate.sh man/help2roff.awk man/glint.h2m
    COMMENT "Generating glint.1 from glint --help" VERBATIM)
  add_custom_target(glint_man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/glint.1)
endif()

endif() # GLINT_TOOLS

if(NOT DEFINED GLINT_PY_RENDER)
  set(GLINT_PY_RENDER "false")
endif()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/python/glint-build.json CONTENT
"{
  \"version\": \"${PROJECT_VERSION}\",
  \"include\": [\"${CMAKE_CURRENT_SOURCE_DIR}/include\", \"${CMAKE_CURRENT_BINARY_DIR}/include\"],
  \"archives\": [${GLINT_PY_ARCHIVES}],
  \"libraries\": [${GLINT_PY_LIBRARIES}],
  \"render\": ${GLINT_PY_RENDER}
}
")

# ---- install ---------------------------------------------------------------
if(GLINT_INSTALL)
install(TARGETS glint glint_static EXPORT glintTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(GLINT_TOOLS)
  install(TARGETS glint_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(GLINT_MAN)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glint.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
endif()
# glint/render.h's call is not in libglint (the render layer is the tools')
install(DIRECTORY include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h"
  PATTERN "render.h" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/glint/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glint)
# The licence (MIT), named by the CMake package and the pkg-config file.
# Not CMAKE_INSTALL_DOCDIR: in another project it names that project's folder.
set(GLINT_DOC_DIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/glint)
set(GLINT_LICENSE_FILE ${GLINT_DOC_DIR}/LICENSE)
install(FILES LICENSE README.md DESTINATION ${GLINT_DOC_DIR})

# pkg-config: relocatable, the prefix found from the .pc file's own place.
file(RELATIVE_PATH GLINT_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(cmake/glint.pc.in ${CMAKE_CURRENT_BINARY_DIR}/glint.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glint.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

include(CMakePackageConfigHelpers)
set(GLINT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/glint)
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION ${GLINT_CMAKE_DIR})
configure_package_config_file(cmake/glintConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/glintConfig.cmake
  INSTALL_DESTINATION ${GLINT_CMAKE_DIR} PATH_VARS GLINT_LICENSE_FILE)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glintConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glintConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/glintConfigVersion.cmake
  DESTINATION ${GLINT_CMAKE_DIR})
endif() # GLINT_INSTALL

# ---- tests -----------------------------------------------------------------
if(GLINT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- the fuzz target (make fuzz) ---------------------------------------------
if(GLINT_FUZZ)
  add_executable(fuzz_formula tests/fuzz/fuzz_formula.c)
  target_link_libraries(fuzz_formula PRIVATE glint_shader glint_static)
  target_link_options(fuzz_formula PRIVATE -fsanitize=fuzzer)
  # The option parser and the scene value parsers: the command's library
  # (libFuzzer has the main), with the page's files.
  foreach(target fuzz_options fuzz_values)
    add_executable(${target} tests/fuzz/${target}.c tests/fuzz/quiet_streams.c)
    target_link_libraries(${target} PRIVATE glint_cli_lib glint_explorer_page)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  # The image readers (PNG and PFM) on bytes in memory.
  add_executable(fuzz_image tests/fuzz/fuzz_image.c)
  target_link_libraries(fuzz_image PRIVATE glint_image)
  target_link_options(fuzz_image PRIVATE -fsanitize=fuzzer)
  # The mesh import, one target per documented format: the extension is
  # assimp's hint (guessing the format makes it about ten times slower).
  foreach(format obj ply stl off gltf glb)
    add_executable(fuzz_mesh_${format} tests/fuzz/fuzz_mesh.c)
    target_compile_definitions(fuzz_mesh_${format} PRIVATE GLINT_FUZZ_FORMAT="${format}")
    target_link_libraries(fuzz_mesh_${format} PRIVATE glint_render)
    target_link_options(fuzz_mesh_${format} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# ---- benchmarks (not run by the tests) --------------------------------------
if(GLINT_TOOLS)
add_executable(bench_lobe_quick bench/lobe_quick.c)
target_include_directories(bench_lobe_quick PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/bench)
target_link_libraries(bench_lobe_quick PRIVATE glint_static)
add_executable(bench_sweep bench/sweep.c)
target_include_directories(bench_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/bench)
target_link_libraries(bench_sweep PRIVATE glint_static)
add_executable(bench_render_frame bench/render_frame.c)
target_link_libraries(bench_render_frame PRIVATE glint_bench glint_render)
add_executable(bench_png_encode bench/png_encode.c)
target_link_libraries(bench_png_encode PRIVATE glint_bench glint_render glint_image PkgConfig::SPNG)
add_executable(bench_flip bench/flip.c)
target_link_libraries(bench_flip PRIVATE glint_bench glint_image)
endif() # GLINT_TOOLS

# ---- glint's own flags on glint's own targets --------------------------------
# Every target defined in this folder or below it (the tests' too) gets
# GLINT_COMPILE_FLAGS and GLINT_LINK_FLAGS, PRIVATE: nothing reaches a
# target of a project that adds glint, nor glint's users through its
# exported targets.
function(glint_own_flags dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      target_compile_options(${t} PRIVATE ${GLINT_COMPILE_FLAGS})
      if(GLINT_LINK_FLAGS AND NOT type MATCHES "^(STATIC_LIBRARY|OBJECT_LIBRARY)$")
        target_link_options(${t} PRIVATE ${GLINT_LINK_FLAGS})
      endif()
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    glint_own_flags(${sub})
  endforeach()
endfunction()
glint_own_flags(${CMAKE_CURRENT_SOURCE_DIR})
