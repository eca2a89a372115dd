# Toolchain file: aarch64 Linux (Debian's g++-aarch64-linux-gnu). Tests run under qemu-aarch64
# with the target's libraries (/usr/aarch64-linux-gnu), through CMAKE_CROSSCOMPILING_EMULATOR,
# so `ctest` and build-time generators work as on the host.
#   cmake -S . -B build-fw-aarch64 -DCMAKE_TOOLCHAIN_FILE=firmware_api/cmake/aarch64-linux-gnu.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

set(AUGER_AARCH64_SYSROOT /usr/aarch64-linux-gnu CACHE PATH "aarch64 libraries for qemu -L")
find_program(AUGER_QEMU_AARCH64 qemu-aarch64)
if(AUGER_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${AUGER_QEMU_AARCH64} -L ${AUGER_AARCH64_SYSROOT})
endif()

set(CMAKE_FIND_ROOT_PATH ${AUGER_AARCH64_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
# Header-only packages (doctest) come from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
