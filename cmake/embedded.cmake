# embedded.cmake (issue 6): packaging of ssi_core (install rules, ssi.pc,
# find_package(ssi) config), the single-precision host build, and the
# embedded and hardening ctest tests: Cortex-M cross build + QEMU runs vs
# the host, size/stack budgets, symbol check, consumer, cppcheck,
# clang-tidy and fuzz regressions.  Labels: "cross" (needs the ARM
# toolchain/QEMU), "analysis" (static analysis and packaging).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SSI_EMB_DIR ${CMAKE_SOURCE_DIR}/embedded)
set(SSI_EMB_TESTS ${CMAKE_SOURCE_DIR}/tests/embedded)
# Every core and generated source: a new core module is in the float
# build, host_ref and the fuzz regressions without an edit here.
file(GLOB SSI_EMB_CORE_SRCS CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/runtime/core/*.c ${CMAKE_SOURCE_DIR}/generated/*.c)
file(GLOB SSI_EMB_CORE_HDRS CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/runtime/core/*.h)
list(SORT SSI_EMB_CORE_SRCS)

# ---- install: library, headers, sources, pkg-config, CMake package -------
set(SSI_INSTALL_INCDIR ${CMAKE_INSTALL_INCLUDEDIR}/ssi)
set(SSI_INSTALL_SRCDIR ${CMAKE_INSTALL_DATADIR}/ssi)
set(SSI_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ssi)
# Exported targets may not carry source-tree include paths: the same two
# directories in the build tree, the installed header directory otherwise.
set_property(TARGET ssi_core PROPERTY INTERFACE_INCLUDE_DIRECTORIES
  "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/generated>"
  "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/runtime/core>"
  "$<INSTALL_INTERFACE:${SSI_INSTALL_INCDIR}>")
install(TARGETS ssi_core EXPORT ssiTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${SSI_EMB_CORE_HDRS} ${CMAKE_SOURCE_DIR}/generated/ssi_gen.h
        DESTINATION ${SSI_INSTALL_INCDIR})
# Sources for firmware builds that compile the core with their own flags.
file(GLOB SSI_EMB_GEN_FILES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/generated/*.c ${CMAKE_SOURCE_DIR}/generated/*.h
     ${CMAKE_SOURCE_DIR}/generated/*.md)
install(FILES ${SSI_EMB_GEN_FILES} DESTINATION ${SSI_INSTALL_SRCDIR}/generated)
file(GLOB SSI_EMB_CORE_C CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/core/*.c)
install(FILES ${SSI_EMB_CORE_C} ${SSI_EMB_CORE_HDRS}
        DESTINATION ${SSI_INSTALL_SRCDIR}/core)
install(EXPORT ssiTargets NAMESPACE ssi:: DESTINATION ${SSI_INSTALL_CMAKEDIR})
configure_package_config_file(${SSI_EMB_DIR}/ssiConfig.cmake.in
  ${CMAKE_BINARY_DIR}/ssiConfig.cmake
  INSTALL_DESTINATION ${SSI_INSTALL_CMAKEDIR}
  PATH_VARS SSI_INSTALL_INCDIR SSI_INSTALL_SRCDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ssiConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
configure_file(${SSI_EMB_DIR}/ssi.pc.in ${CMAKE_BINARY_DIR}/ssi.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/ssiConfig.cmake
              ${CMAKE_BINARY_DIR}/ssiConfigVersion.cmake
        DESTINATION ${SSI_INSTALL_CMAKEDIR})
install(FILES ${CMAKE_BINARY_DIR}/ssi.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- host libraries: all of core (double) and the float build ------------
add_library(ssi_emb_core STATIC ${SSI_EMB_CORE_SRCS})
target_include_directories(ssi_emb_core PUBLIC generated runtime/core)
target_compile_options(ssi_emb_core PRIVATE ${SSI_CORE_WARN})
target_link_libraries(ssi_emb_core PUBLIC m)

# The single-precision build: ssi_real = float down to the generated code,
# under the core's strict set including -Wdouble-promotion -Werror.
add_library(ssi_core_single STATIC ${SSI_EMB_CORE_SRCS})
target_include_directories(ssi_core_single PUBLIC generated runtime/core)
target_compile_definitions(ssi_core_single PUBLIC SSI_SINGLE)
target_compile_options(ssi_core_single PRIVATE ${SSI_CORE_WARN})
target_link_libraries(ssi_core_single PUBLIC m)

set(SSI_EMB_SWEEP_SRCS ${SSI_EMB_DIR}/sweep.c ${SSI_EMB_DIR}/cases.c
    ${SSI_EMB_DIR}/report.c)
foreach(v "" _single)
  if(v STREQUAL "")
    set(lib ssi_emb_core)
  else()
    set(lib ssi_core_single)
  endif()
  add_library(ssi_emb_sweep${v} STATIC ${SSI_EMB_SWEEP_SRCS})
  target_include_directories(ssi_emb_sweep${v} PUBLIC ${SSI_EMB_DIR})
  target_link_libraries(ssi_emb_sweep${v} PUBLIC ${lib})
  target_compile_options(ssi_emb_sweep${v} PRIVATE ${SSI_CORE_WARN})
  add_executable(ssi_host_ref${v} tests/embedded/host_ref.c)
  target_link_libraries(ssi_host_ref${v} PRIVATE ssi_emb_sweep${v})
  target_compile_options(ssi_host_ref${v} PRIVATE ${SSI_WARN} -Werror)
endforeach()

# ---- tests ----------------------------------------------------------------
# Float build on the host against the double reference: same bound as the
# Cortex-M4F run (docs/embedded.md, "Accuracy").
add_test(NAME embedded_single_host
  COMMAND bash -c "set -o pipefail; \"$1\" run > embedded_single_host.log && \"$2\" compare embedded_single_host.log --rtol 1e-4"
          _ $<TARGET_FILE:ssi_host_ref_single> $<TARGET_FILE:ssi_host_ref>)

set(SSI_ARM_BIN ${CMAKE_BINARY_DIR}/embedded-arm)
add_test(NAME embedded_cross_build
  COMMAND bash ${SSI_EMB_TESTS}/cross_build.sh ${CMAKE_SOURCE_DIR} ${SSI_ARM_BIN})
set_tests_properties(embedded_cross_build PROPERTIES
  FIXTURES_SETUP ssi_arm SKIP_RETURN_CODE 77 LABELS cross TIMEOUT 600)

# Double on the Cortex-M7 (AN500): same algorithm, same IEEE arithmetic,
# only libm differs (newlib vs glibc, <= 1 ulp), so 1e-12 leaves ~100x room
# over the measured agreement.  Float on the Cortex-M4F (AN386): 1e-4.
foreach(cfg "m7;mps2-an500;1e-12" "m4f;mps2-an386;1e-4")
  list(GET cfg 0 t)
  list(GET cfg 1 board)
  list(GET cfg 2 rtol)
  add_test(NAME embedded_qemu_${t}
    COMMAND bash ${SSI_EMB_TESTS}/qemu_run.sh ${board}
            ${SSI_ARM_BIN}/ssi_sweep_${t}.elf
            ${CMAKE_BINARY_DIR}/embedded_qemu_${t}.log
            $<TARGET_FILE:ssi_host_ref> ${rtol} 2048)
  add_test(NAME embedded_qemu_example_${t}
    COMMAND bash ${SSI_EMB_TESTS}/qemu_run.sh ${board}
            ${SSI_ARM_BIN}/ssi_example_${t}.elf
            ${CMAKE_BINARY_DIR}/embedded_example_${t}.log)
  add_test(NAME embedded_budget_${t}
    COMMAND bash ${SSI_EMB_TESTS}/budget.sh ${CMAKE_SOURCE_DIR} ${SSI_ARM_BIN}
            ${t} 24576 2048)
  set_tests_properties(embedded_qemu_${t} embedded_qemu_example_${t}
                       embedded_budget_${t} PROPERTIES
    FIXTURES_REQUIRED ssi_arm SKIP_RETURN_CODE 77 LABELS cross TIMEOUT 300)
endforeach()

add_test(NAME core_symbols
  COMMAND bash ${SSI_EMB_TESTS}/check_symbols.sh ${CMAKE_NM}
          $<TARGET_FILE:ssi_core> $<TARGET_FILE:ssi_emb_core>
          $<TARGET_FILE:ssi_core_single>)

add_test(NAME install_consumer
  COMMAND bash ${SSI_EMB_TESTS}/consumer_test.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/consumer-test)
set_tests_properties(install_consumer PROPERTIES LABELS analysis TIMEOUT 300)

# Static analysis with the committed configurations.  Scope: everything
# that ships or tests the core, and the host CLI.
set(SSI_ANALYSIS_SRCS runtime/core generated embedded fuzz tests/embedded
    runtime/host)
add_test(NAME cppcheck_core
  COMMAND bash -c "command -v cppcheck >/dev/null || { echo 'FAIL: cppcheck not installed (apt-get install cppcheck)'; exit 1; }; cppcheck --enable=warning,style,performance,portability --std=c99 --error-exitcode=1 --inline-suppr -q --suppressions-list=.cppcheck-suppressions -Igenerated -Iruntime/core -Iruntime/host -Iembedded \"$@\""
          _ ${SSI_ANALYSIS_SRCS}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
file(GLOB SSI_TIDY_SRCS CONFIGURE_DEPENDS runtime/core/*.c generated/*.c
     embedded/sweep.c embedded/cases.c embedded/report.c fuzz/*.c
     tests/embedded/host_ref.c)
add_test(NAME clang_tidy_core
  COMMAND bash -c "command -v clang-tidy >/dev/null || { echo 'FAIL: clang-tidy not installed (apt-get install clang-tidy)'; exit 1; }; clang-tidy --quiet \"$@\" -- -std=c99 -D_GNU_SOURCE -Igenerated -Iruntime/core -Iruntime/host -Iembedded"
          _ ${SSI_TIDY_SRCS}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(cppcheck_core clang_tidy_core PROPERTIES
  LABELS analysis TIMEOUT 600)

# Fuzz regressions: each harness without libFuzzer over its committed
# corpus and every former crash input (fuzz/regressions/<harness>/).
foreach(h options params solver models hb)
  add_executable(fuzz_regress_${h} fuzz/fuzz_${h}.c fuzz/driver.c)
  target_link_libraries(fuzz_regress_${h} PRIVATE ssi_emb_core m)
  target_include_directories(fuzz_regress_${h} PRIVATE runtime/host fuzz)
  target_compile_options(fuzz_regress_${h} PRIVATE ${SSI_WARN})
  set(args ${CMAKE_SOURCE_DIR}/fuzz/corpus/${h})
  file(GLOB reg CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fuzz/regressions/${h}/*)
  if(reg)
    list(APPEND args ${CMAKE_SOURCE_DIR}/fuzz/regressions/${h})
  endif()
  add_test(NAME fuzz_regress_${h} COMMAND fuzz_regress_${h} ${args})
endforeach()
target_sources(fuzz_regress_options PRIVATE runtime/host/options.c)
# fuzz_hb's corpus once more on the core as the M4F firmware compiles it
# (float, SSI_HB_H_MAX = 7), the build .ci/hardening.sh fuzzes as hb_f7.
add_library(ssi_core_single_h7 STATIC ${SSI_EMB_CORE_SRCS})
target_include_directories(ssi_core_single_h7 PUBLIC generated runtime/core)
target_compile_definitions(ssi_core_single_h7 PUBLIC SSI_SINGLE=1 SSI_HB_H_MAX=7)
target_compile_options(ssi_core_single_h7 PRIVATE ${SSI_CORE_WARN})
target_link_libraries(ssi_core_single_h7 PUBLIC m)
add_executable(fuzz_regress_hb_f7 fuzz/fuzz_hb.c fuzz/driver.c)
target_link_libraries(fuzz_regress_hb_f7 PRIVATE ssi_core_single_h7)
target_include_directories(fuzz_regress_hb_f7 PRIVATE runtime/host fuzz)
target_compile_options(fuzz_regress_hb_f7 PRIVATE ${SSI_WARN})
add_test(NAME fuzz_regress_hb_f7 COMMAND fuzz_regress_hb_f7 ${CMAKE_SOURCE_DIR}/fuzz/corpus/hb)
