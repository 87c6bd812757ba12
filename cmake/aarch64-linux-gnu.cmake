# Cross build for AArch64 Linux with Debian's gcc-aarch64-linux-gnu; the
# programs it builds (the tests among them) run under qemu-aarch64 (Debian
# qemu-user), which ctest puts in front of each test's command.
#   cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake \
#     -DGLINT_TOOLS=OFF
# (make test-aarch64 does this). GLINT_AARCH64_SYSROOT names the target's C
# library (Debian libc6-dev-arm64-cross puts it in /usr/aarch64-linux-gnu).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(GLINT_AARCH64_TRIPLE aarch64-linux-gnu CACHE STRING "the cross compiler's prefix")
set(GLINT_AARCH64_SYSROOT /usr/${GLINT_AARCH64_TRIPLE} CACHE PATH "the target's libraries")
set(CMAKE_C_COMPILER ${GLINT_AARCH64_TRIPLE}-gcc)

find_program(GLINT_QEMU_AARCH64 qemu-aarch64)
if(NOT GLINT_QEMU_AARCH64)
  message(FATAL_ERROR "the AArch64 build runs its tests under qemu-aarch64 (Debian qemu-user; "
    "scripts/deps.sh installs it)")
endif()
set(CMAKE_CROSSCOMPILING_EMULATOR ${GLINT_QEMU_AARCH64} -L ${GLINT_AARCH64_SYSROOT})

# Headers and libraries from the target's tree only; programs from the host's.
# pkg-config likewise: the host's modules describe x86-64 libraries.
set(ENV{PKG_CONFIG_LIBDIR} ${GLINT_AARCH64_SYSROOT}/lib/pkgconfig)
set(CMAKE_FIND_ROOT_PATH ${GLINT_AARCH64_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
