# Toolchain file: bare-metal Cortex-M4F (arm-none-eabi-gcc from Debian's gcc-arm-none-eabi and
# newlib). Hard-float ABI with the single-precision FPU; no exceptions, no RTTI; each function
# and object in its own section so that --gc-sections keeps only what the image uses.
#   cmake -S . -B build-fw-m4 -DCMAKE_TOOLCHAIN_FILE=firmware_api/cmake/arm-none-eabi-cortex-m4.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# The compiler checks cannot link a program without a start-up file and a memory map.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(_auger_m4 "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(_auger_m4_common "${_auger_m4} -ffunction-sections -fdata-sections -fno-common -fstack-usage")
set(CMAKE_C_FLAGS_INIT "${_auger_m4_common}")
set(CMAKE_CXX_FLAGS_INIT
    "${_auger_m4_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
# nano newlib (no heap is linked unless something calls malloc: firmware-check.sh verifies
# with nm that nothing does); no C runtime start files: port/cortex_m4/startup.c starts it.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_auger_m4} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
