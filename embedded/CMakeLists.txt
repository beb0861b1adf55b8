# ssi embedded: cross build of runtime/core + generated/ and the semihosting
# sweep firmware for two MPS2 boards: AN386 (Cortex-M4F, float) and AN500
# (Cortex-M7, double FPU).  Configure with -DCMAKE_TOOLCHAIN_FILE=arm-none-eabi.cmake.
cmake_minimum_required(VERSION 3.25)
project(ssi_embedded LANGUAGES C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The size and stack budgets of docs/embedded.md are for -O2.
set(CMAKE_C_FLAGS_RELEASE "-O2")

get_filename_component(SSI_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
# Every core and generated source, so a new core module (continuation.c)
# is cross-compiled, measured and symbol-checked without editing this file.
file(GLOB SSI_CORE_SRCS CONFIGURE_DEPENDS ${SSI_ROOT}/runtime/core/*.c)
file(GLOB SSI_GEN_SRCS CONFIGURE_DEPENDS ${SSI_ROOT}/generated/*.c)
list(SORT SSI_CORE_SRCS)
list(SORT SSI_GEN_SRCS)

# The core's strict warning set (top-level CMakeLists.txt), on the target.
set(SSI_CORE_WARN -pedantic -Wall -Wextra -Werror -Wconversion -Wshadow
    -Wdouble-promotion -Wcast-qual -Wstrict-prototypes -Wmissing-prototypes)
# Freestanding code: own sections for --gc-sections, -fstack-usage and the
# call graph for the stack analysis (tests/embedded/stack_usage.awk), no
# errno from libm so sqrt/sqrtf become one VSQRT instruction.
set(SSI_EMB_COMMON -ffunction-sections -fdata-sections -fstack-usage
    -fcallgraph-info=su -fno-math-errno -g)

set(SSI_CPU_m4f -mthumb -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
set(SSI_CPU_m7 -mthumb -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard)
# The firmware embeds a one-storey model: 4 unknowns size the workspaces.
set(SSI_DEFS_m4f SSI_SINGLE SSI_NZ_MAX=4 SSI_HB_H_MAX=7)
set(SSI_DEFS_m7 SSI_NZ_MAX=4 SSI_HB_H_MAX=7)
set(SSI_BOARD_m4f mps2-an386)
set(SSI_BOARD_m7 mps2-an500)

set(SSI_EMB_FW main.c sweep.c cases.c report.c semihost.c startup.c)

# ssi_embedded_target(t): libssi_core_<t>.a, the test firmware
# ssi_sweep_<t>.elf and the minimal example ssi_example_<t>.elf.
function(ssi_embedded_target t)
  add_library(ssi_core_${t} STATIC ${SSI_CORE_SRCS} ${SSI_GEN_SRCS})
  target_include_directories(ssi_core_${t} PUBLIC ${SSI_ROOT}/generated
                             ${SSI_ROOT}/runtime/core)
  target_compile_options(ssi_core_${t} PRIVATE ${SSI_CPU_${t}}
                         ${SSI_EMB_COMMON} ${SSI_CORE_WARN})
  target_compile_definitions(ssi_core_${t} PUBLIC ${SSI_DEFS_${t}})

  add_executable(ssi_sweep_${t} ${SSI_EMB_FW})
  set_target_properties(ssi_sweep_${t} PROPERTIES SUFFIX .elf)
  target_compile_options(ssi_sweep_${t} PRIVATE ${SSI_CPU_${t}}
                         ${SSI_EMB_COMMON} ${SSI_CORE_WARN}
                         -fno-tree-loop-distribute-patterns)
  target_compile_definitions(ssi_sweep_${t} PRIVATE
                             SSI_EMB_TARGET="${t}-${SSI_BOARD_${t}}")
  target_link_libraries(ssi_sweep_${t} PRIVATE ssi_core_${t})
  target_link_options(ssi_sweep_${t} PRIVATE ${SSI_CPU_${t}} -nostartfiles
    --specs=nano.specs -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld
    -Wl,--gc-sections -Wl,-Map=ssi_sweep_${t}.map)
  # newlib's libm for sin/cos/atan2; libc only for what libm needs (errno
  # storage); libgcc for soft double arithmetic on the M4F.
  target_link_libraries(ssi_sweep_${t} PRIVATE m c gcc)
  set_property(TARGET ssi_sweep_${t} APPEND PROPERTY LINK_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)

  add_executable(ssi_example_${t} example.c report.c semihost.c startup.c)
  set_target_properties(ssi_example_${t} PROPERTIES SUFFIX .elf)
  target_compile_options(ssi_example_${t} PRIVATE ${SSI_CPU_${t}}
                         ${SSI_EMB_COMMON} ${SSI_CORE_WARN}
                         -fno-tree-loop-distribute-patterns)
  target_link_libraries(ssi_example_${t} PRIVATE ssi_core_${t} m c gcc)
  target_link_options(ssi_example_${t} PRIVATE ${SSI_CPU_${t}} -nostartfiles
    --specs=nano.specs -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld
    -Wl,--gc-sections -Wl,-Map=ssi_example_${t}.map)
  set_property(TARGET ssi_example_${t} APPEND PROPERTY LINK_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
endfunction()

ssi_embedded_target(m4f)
ssi_embedded_target(m7)
