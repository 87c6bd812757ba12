# The explorer (glint explore): glint's own C code compiled to WebAssembly
# by emscripten (glint-wasm.js, the module embedded in it: -sSINGLE_FILE, so
# that the page loads from file://), and the page's files, all built into
# the glint binary as a table (cmake/embed.cmake) that glint explore and
# glint report write out. Without emcc (or with GLINT_EXPLORER=OFF) the
# table is empty and holds the reason, which glint explore prints; the rest
# of glint builds as ever. Included from CMakeLists.txt with the tools.
#
# In:  GLINT_WERROR. Out: the target glint_explorer_page (link it into the
# command), GLINT_EXPLORER_BUILT (ON when the page is in the table),
# GLINT_EXPLORER_OFF_REASON (the text of a build without it),
# GLINT_EXPLORER_MANIFEST_SCRIPT.

find_program(GLINT_EMCC emcc)
# ON means "when emcc is found": an earlier configure without emscripten
# does not keep the explorer out once it is installed.
option(GLINT_EXPLORER "The explorer page of glint explore, built when emscripten's emcc is found" ON)

# GLINT_WASM_SOURCES and GLINT_EXPLORER_PAGE_FILES: paths from the top.
include(${PROJECT_SOURCE_DIR}/src/explore/wasm_sources.cmake)

set(GLINT_EXPLORER_OFF_REASON "this glint was built with GLINT_EXPLORER=OFF, without the explorer's page: configure with -DGLINT_EXPLORER=ON (emscripten is needed: scripts/deps.sh installs it) and build again")
set(GLINT_EXPLORER_MISSING "")
if(NOT GLINT_EXPLORER)
  set(GLINT_EXPLORER_MISSING "${GLINT_EXPLORER_OFF_REASON}")
elseif(NOT GLINT_EMCC OR NOT EXISTS "${GLINT_EMCC}")
  set(GLINT_EXPLORER_MISSING "this glint was built without emscripten (emcc was not found), so it has no explorer page: install emscripten (scripts/deps.sh does, or Debian's package emscripten) and build glint again")
  message(WARNING "emscripten's emcc not found: glint is built without the explorer's page "
    "(glint explore says so); scripts/deps.sh installs emscripten")
else()
  foreach(f IN LISTS GLINT_WASM_SOURCES GLINT_EXPLORER_PAGE_FILES)
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${f})
      set(GLINT_EXPLORER_MISSING "this glint was built without the explorer's page: its file ${f} was missing from the source tree")
      message(WARNING "${f} is missing: glint is built without the explorer's page")
      break()
    endif()
  endforeach()
endif()

set(GLINT_EXPLORER_DIR ${PROJECT_BINARY_DIR}/explorer)
set(GLINT_WASM_JS ${GLINT_EXPLORER_DIR}/glint-wasm.js)
set(GLINT_EMBED_NAMES)
set(GLINT_EMBED_PATHS)
set(GLINT_EMBED_DEPENDS)

if(GLINT_EXPLORER_MISSING STREQUAL "")
  set(GLINT_EXPLORER_BUILT ON)
  # Debian's emcc runs its JavaScript tools with the system's node, which
  # finds their modules only on Debian's NODE_PATH.
  set(GLINT_EMCC_RUN ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs ${GLINT_EMCC})
  # The flags of glint's own C (no fast-math flag; no contraction, though
  # WebAssembly has no fused multiply-add to contract to), and the defines
  # of the library built without SIMD kernels, NLopt or threads.
  set(GLINT_WASM_CFLAGS -O2 -std=c11 -ffp-contract=off -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -D_POSIX_C_SOURCE=200809L -DGLINT_BUILDING -DGLINT_HAVE_X86_SIMD=0 -DGLINT_HAVE_NEON=0
    -DGLINT_HAVE_NLOPT=0
    -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include)
  if(GLINT_WERROR)
    list(APPEND GLINT_WASM_CFLAGS -Werror)
  endif()
  # One object a source, so that an edit recompiles one file and two cores
  # share the first build; each depends on every header of the tree.
  file(GLOB_RECURSE GLINT_WASM_HEADERS CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/include/glint/*.h ${PROJECT_SOURCE_DIR}/src/*.h ${PROJECT_SOURCE_DIR}/src/*.inc)
  set(GLINT_WASM_OBJECTS)
  foreach(src IN LISTS GLINT_WASM_SOURCES)
    string(REGEX REPLACE "[/.]" "_" obj "${src}")
    set(obj ${GLINT_EXPLORER_DIR}/obj/${obj}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${GLINT_EXPLORER_DIR}/obj
      COMMAND ${GLINT_EMCC_RUN} ${GLINT_WASM_CFLAGS} -c ${PROJECT_SOURCE_DIR}/${src} -o ${obj}
      DEPENDS ${PROJECT_SOURCE_DIR}/${src} ${GLINT_WASM_HEADERS} ${PROJECT_BINARY_DIR}/include/glint/version.h
      COMMENT "Compiling ${src} to WebAssembly" VERBATIM)
    list(APPEND GLINT_WASM_OBJECTS ${obj})
  endforeach()
  # The module: single-threaded (a page from file:// has no shared memory),
  # the WebAssembly inside the JavaScript file, a factory GlintModule().
  set(GLINT_WASM_LDFLAGS -O2 -sSINGLE_FILE=1 -sENVIRONMENT=web -sMODULARIZE=1
    -sEXPORT_NAME=GlintModule -sALLOW_MEMORY_GROWTH=1 -sEXPORTED_FUNCTIONS=_malloc,_free
    -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,stringToUTF8,lengthBytesUTF8,HEAPF32,HEAPF64,HEAPU8,HEAP32,HEAPU32)
  add_custom_command(OUTPUT ${GLINT_WASM_JS}
    COMMAND ${GLINT_EMCC_RUN} ${GLINT_WASM_LDFLAGS} ${GLINT_WASM_OBJECTS} -o ${GLINT_WASM_JS}
    DEPENDS ${GLINT_WASM_OBJECTS}
    COMMENT "Linking glint-wasm.js (the explorer's WebAssembly module)" VERBATIM)
  add_custom_target(glint_wasm DEPENDS ${GLINT_WASM_JS})

  foreach(f IN LISTS GLINT_EXPLORER_PAGE_FILES)
    # explorer/index.html is the page's index.html
    string(REGEX REPLACE "^explorer/" "" name "${f}")
    list(APPEND GLINT_EMBED_NAMES ${name})
    list(APPEND GLINT_EMBED_PATHS ${PROJECT_SOURCE_DIR}/${f})
    list(APPEND GLINT_EMBED_DEPENDS ${PROJECT_SOURCE_DIR}/${f})
  endforeach()
  list(APPEND GLINT_EMBED_NAMES glint-wasm.js)
  list(APPEND GLINT_EMBED_PATHS ${GLINT_WASM_JS})
  list(APPEND GLINT_EMBED_DEPENDS ${GLINT_WASM_JS})
else()
  set(GLINT_EXPLORER_BUILT OFF)
endif()

# glint_explorer_manifest(FILE MISSING NAMES PATHS): the manifest that
# cmake/embed.cmake reads, written only when it changes (a configure that
# changes nothing rebuilds nothing).
function(glint_explorer_manifest file missing names paths)
  set(text "set(GLINT_EMBED_MISSING [==[${missing}]==])\n")
  string(APPEND text "set(GLINT_EMBED_NAMES [==[${names}]==])\n")
  string(APPEND text "set(GLINT_EMBED_PATHS [==[${paths}]==])\n")
  file(WRITE ${file}.new "${text}")
  configure_file(${file}.new ${file} COPYONLY)
endfunction()

set(GLINT_EXPLORER_MANIFEST ${GLINT_EXPLORER_DIR}/manifest.cmake)
set(GLINT_EXPLORER_TABLE ${GLINT_EXPLORER_DIR}/explorer_files.c)
glint_explorer_manifest(${GLINT_EXPLORER_MANIFEST} "${GLINT_EXPLORER_MISSING}"
  "${GLINT_EMBED_NAMES}" "${GLINT_EMBED_PATHS}")
add_custom_command(OUTPUT ${GLINT_EXPLORER_TABLE}
  COMMAND ${CMAKE_COMMAND} -DMANIFEST=${GLINT_EXPLORER_MANIFEST} -DOUTPUT=${GLINT_EXPLORER_TABLE}
    -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${GLINT_EXPLORER_MANIFEST} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake ${GLINT_EMBED_DEPENDS}
  COMMENT "Embedding the explorer's page" VERBATIM)
add_library(glint_explorer_page STATIC ${GLINT_EXPLORER_TABLE})
target_include_directories(glint_explorer_page PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(glint_explorer_page PRIVATE glint_static)
