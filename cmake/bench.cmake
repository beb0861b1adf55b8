# Benchmarks and studies: the ssi-bench program (generated Newton against
# GSL's multiroot solvers, ssi-derive time, op counts), `ssi study` on all
# cores with OpenMP, and their tests under tests/bench/.

# ---- ssi-bench ------------------------------------------------------------
add_executable(ssi-bench runtime/host/bench.c runtime/host/bench_sweep.c
                         runtime/host/bench_derive.c runtime/host/bench_report.c
                         runtime/host/declared_cli.c runtime/host/options.c
                         runtime/host/output.c)
target_include_directories(ssi-bench PRIVATE runtime/host)
target_link_libraries(ssi-bench PRIVATE ssi_core PkgConfig::GSL m)
target_compile_options(ssi-bench PRIVATE ${SSI_WARN})
target_compile_definitions(ssi-bench PRIVATE
  "SSI_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
# The continuation contender needs the core's continuation (spectrum feature).
get_target_property(_ssi_core_sources ssi_core SOURCES)
if("runtime/core/continuation.c" IN_LIST _ssi_core_sources)
  target_compile_definitions(ssi-bench PRIVATE SSI_HAVE_CONTINUATION=1)
endif()
if(TARGET ssi-derive)
  # Found next to ssi-bench (both land in the build directory).
  add_dependencies(ssi-bench ssi-derive)
endif()

# ---- ssi study ------------------------------------------------------------
# Needs the spectrum library (spectrum/peak and the --vary parser).
if(EXISTS ${CMAKE_SOURCE_DIR}/runtime/host/spectrum.c)
  find_package(OpenMP COMPONENTS C)
  target_sources(ssi PRIVATE runtime/host/cmd_study.c runtime/host/study.c
                           runtime/host/study_emit.c runtime/host/study_opts.c
                           runtime/host/dm_study.c)
  target_compile_definitions(ssi PRIVATE SSI_HAVE_CMD_STUDY=1)
  if(OpenMP_C_FOUND)
    target_link_libraries(ssi PRIVATE OpenMP::OpenMP_C)
  else()
    message(STATUS "OpenMP not found: `ssi study` runs on one thread")
  endif()

  # Unit test of the engine: case digits, shards, ordered emission.
  add_executable(test_study tests/bench/test_study.c runtime/host/study.c
                 runtime/host/spectrum.c runtime/host/spectrum_args.c runtime/host/options.c)
  target_include_directories(test_study PRIVATE runtime/host)
  target_link_libraries(test_study PRIVATE ssi_core m)
  if(OpenMP_C_FOUND)
    target_link_libraries(test_study PRIVATE OpenMP::OpenMP_C)
  endif()
  target_compile_options(test_study PRIVATE ${SSI_WARN} -Werror)
  add_test(NAME bench_study_engine COMMAND test_study)

  # Issue 12, "Solves at any scale": every point of the G_a x alpha x chi
  # box converges (spectrum grid, resolve sweep, single solve).
  add_executable(test_any_scale tests/bench/test_any_scale.c
                 runtime/host/spectrum.c runtime/host/spectrum_args.c runtime/host/options.c)
  target_include_directories(test_any_scale PRIVATE runtime/host)
  target_link_libraries(test_any_scale PRIVATE ssi_core m)
  target_compile_options(test_any_scale PRIVATE ${SSI_WARN} -Werror)
  add_test(NAME bench_any_scale COMMAND test_any_scale)

  add_test(NAME bench_study_cli
    COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bench/study_cli.sh $<TARGET_FILE:ssi>)
endif()

add_test(NAME bench_cli
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bench/bench_cli.sh
          $<TARGET_FILE:ssi-bench>)

# ssi-bench --model NAME on declared models, against `ssi solve --model`.
add_test(NAME bench_model_cli
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bench/bench_model_cli.sh
          $<TARGET_FILE:ssi-bench> $<TARGET_FILE:ssi> ${CMAKE_SOURCE_DIR})
