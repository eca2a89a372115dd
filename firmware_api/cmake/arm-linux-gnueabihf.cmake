# Toolchain file: 32-bit ARM Linux, hard float (Debian's g++-arm-linux-gnueabihf). The same
# ARM EABI as the Cortex-M4 build (4-byte pointers and size_t, 8-byte aligned doubles), so the
# tests run against the 32-bit storage layout; they run under qemu-arm with the target's
# libraries, through CMAKE_CROSSCOMPILING_EMULATOR.
#   cmake -S . -B build-fw-arm32 -DCMAKE_TOOLCHAIN_FILE=firmware_api/cmake/arm-linux-gnueabihf.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
# GCC notes that passing some iterators changed ABI in GCC 7.1; everything here is built by one
# compiler, so the note says nothing about this build.
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")

set(AUGER_ARM32_SYSROOT /usr/arm-linux-gnueabihf CACHE PATH "armhf libraries for qemu -L")
find_program(AUGER_QEMU_ARM qemu-arm)
if(AUGER_QEMU_ARM)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${AUGER_QEMU_ARM} -L ${AUGER_ARM32_SYSROOT})
endif()

set(CMAKE_FIND_ROOT_PATH ${AUGER_ARM32_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
# Header-only packages (doctest) come from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
