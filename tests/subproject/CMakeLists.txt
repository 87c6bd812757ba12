# A project that adds glint's source tree with add_subdirectory, the way a
# renderer would (FetchContent_MakeAvailable ends in the same call). Built
# by tests/subproject/run.sh, which checks what glint left to it.
cmake_minimum_required(VERSION 3.16)
project(glint_parent LANGUAGES C)
if(NOT GLINT_SOURCE_DIR)
  message(FATAL_ERROR "configure with -DGLINT_SOURCE_DIR=<glint's source tree>")
endif()
# The parent's own install folders first: glint must install into its own.
include(GNUInstallDirs)
option(GLINT_PARENT_FETCHCONTENT "add glint through FetchContent (from the same source tree)" OFF)
if(GLINT_PARENT_FETCHCONTENT)
  include(FetchContent)
  FetchContent_Declare(glint SOURCE_DIR ${GLINT_SOURCE_DIR})
  FetchContent_MakeAvailable(glint)
else()
  add_subdirectory(${GLINT_SOURCE_DIR} glint)
endif()

# glint must leave the parent's build type as the parent left it (unset).
if(CMAKE_BUILD_TYPE)
  message(FATAL_ERROR "glint set the parent's CMAKE_BUILD_TYPE to '${CMAKE_BUILD_TYPE}'")
endif()
# By default a subproject builds the library only: no tools, no tests.
foreach(t glint_cli glint_plot glint_render test_models)
  if(TARGET ${t})
    message(FATAL_ERROR "glint defined ${t} in a project that asked for the library only")
  endif()
endforeach()
if(NOT TARGET glint::glint OR NOT TARGET glint::glint_static)
  message(FATAL_ERROR "glint::glint and glint::glint_static are not defined")
endif()

# parent.c would warn under glint's -Wconversion (and fail under its
# -Werror): it must build with the parent's flags only.
add_executable(parent parent.c)
target_link_libraries(parent PRIVATE glint::glint)
add_executable(parent_static parent.c)
target_link_libraries(parent_static PRIVATE glint::glint_static)
