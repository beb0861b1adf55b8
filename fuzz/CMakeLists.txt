# fuzz: libFuzzer harnesses (Debian clang) for the CLI option parser, the
# core's parameter validation, the solver entry points, the declared models
# and harmonic balance, built with ASan + UBSan.  .ci/hardening.sh configures this with CC=clang and runs each.
cmake_minimum_required(VERSION 3.25)
project(ssi_fuzz LANGUAGES C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_EXTENSIONS ON)   # getopt_long, freopen in the harnesses

get_filename_component(SSI_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
file(GLOB SSI_CORE_SRCS CONFIGURE_DEPENDS ${SSI_ROOT}/runtime/core/*.c
     ${SSI_ROOT}/generated/*.c)
set(SSI_FUZZ_FLAGS -g -O1 -fno-omit-frame-pointer
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

# The core twice: as the host builds it, and (_f7) as the Cortex-M4F
# firmware does, ssi_real = float and SSI_HB_H_MAX = 7 (docs/embedded.md),
# for fuzz_hb_f7.  Instrumented for coverage; no main.
foreach(v "" _f7)
  add_library(ssi_fuzz_core${v} STATIC ${SSI_CORE_SRCS}
              ${SSI_ROOT}/runtime/host/options.c)
  target_include_directories(ssi_fuzz_core${v} PUBLIC ${SSI_ROOT}/generated
                             ${SSI_ROOT}/runtime/core ${SSI_ROOT}/runtime/host)
  target_compile_options(ssi_fuzz_core${v} PRIVATE -g -O1 -fno-omit-frame-pointer
      -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
endforeach()
target_compile_definitions(ssi_fuzz_core_f7 PUBLIC SSI_SINGLE=1 SSI_HB_H_MAX=7)

foreach(h options params solver models hb)
  add_executable(fuzz_${h} fuzz_${h}.c)
  target_compile_options(fuzz_${h} PRIVATE ${SSI_FUZZ_FLAGS})
  target_link_options(fuzz_${h} PRIVATE ${SSI_FUZZ_FLAGS})
  target_link_libraries(fuzz_${h} PRIVATE ssi_fuzz_core m)
endforeach()
# fuzz_hb on the firmware's build; same corpus (.ci/hardening.sh: hb_f7).
add_executable(fuzz_hb_f7 fuzz_hb.c)
target_compile_options(fuzz_hb_f7 PRIVATE ${SSI_FUZZ_FLAGS})
target_link_options(fuzz_hb_f7 PRIVATE ${SSI_FUZZ_FLAGS})
target_link_libraries(fuzz_hb_f7 PRIVATE ssi_fuzz_core_f7 m)

# The audit harness (C++, GiNaC): a --printed file in, verdicts checked.
# Built only where GiNaC is installed; the derive/ sources are instrumented,
# libginac and libcln are not.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GINAC IMPORTED_TARGET ginac)
  pkg_check_modules(CLN IMPORTED_TARGET cln)
endif()
if(GINAC_FOUND AND CLN_FOUND)
  enable_language(CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  file(GLOB SSI_AUDIT_SRCS CONFIGURE_DEPENDS ${SSI_ROOT}/derive/audit_*.cpp)
  add_executable(fuzz_audit fuzz_audit.cpp ${SSI_AUDIT_SRCS}
                 ${SSI_ROOT}/derive/printed.cpp ${SSI_ROOT}/derive/model.cpp
                 ${SSI_ROOT}/derive/cse.cpp)
  target_include_directories(fuzz_audit PRIVATE ${SSI_ROOT}/derive)
  target_compile_options(fuzz_audit PRIVATE ${SSI_FUZZ_FLAGS})
  target_link_options(fuzz_audit PRIVATE ${SSI_FUZZ_FLAGS})
  target_link_libraries(fuzz_audit PRIVATE PkgConfig::GINAC PkgConfig::CLN)
endif()
