# Harmonic balance (issue 11): the freestanding HB library ssi_hb (the
# exact periodic bilinear element, runtime/core/hb_bilinear.c, and the
# harmonic equations of any declared model, runtime/core/hb.c, their
# Newton solve, hb_newton.c, and its LU, hb_lu.c), the host side (`ssi
# solve --harmonics`, the ssi-bench contenders), its tests and its
# micro-benchmark.
# docs/harmonic-balance.md describes the method.
set(SSI_HB_SOURCES runtime/core/hb_bilinear.c runtime/core/hb.c runtime/core/hb_newton.c
                   runtime/core/hb_lu.c runtime/core/hb_tail.c)
add_library(ssi_hb STATIC ${SSI_HB_SOURCES})
target_include_directories(ssi_hb PUBLIC ${CMAKE_SOURCE_DIR}/generated
                           ${CMAKE_SOURCE_DIR}/runtime/core)
target_compile_options(ssi_hb PRIVATE ${SSI_CORE_WARN})
target_link_libraries(ssi_hb PUBLIC ssi_core m)

# Host: one HB point of a declared model and its CSV (ssi solve), the
# declared model behind a built-in variant (ssi-bench, spectrum, verify).
add_library(ssi_hb_host STATIC runtime/host/hb_point.c runtime/host/variant_model.c
            runtime/host/hb_commands.c runtime/host/peak_hb.c)
target_include_directories(ssi_hb_host PUBLIC runtime/host)
target_link_libraries(ssi_hb_host PUBLIC ssi_hb)
target_compile_options(ssi_hb_host PRIVATE ${SSI_WARN})
target_link_libraries(ssi PRIVATE ssi_hb_host)
# HB continuation over Omega (runtime/host/hb_cont.c) through the core's
# pseudo-arclength continuation and the spectrum library (spectrum feature).
get_target_property(_ssi_core_sources ssi_core SOURCES)
if("runtime/core/pac.c" IN_LIST _ssi_core_sources)
  set(SSI_HAVE_HB_CONT 1)
  target_sources(ssi PRIVATE runtime/host/hb_cont.c)
endif()
target_sources(ssi-bench PRIVATE runtime/host/bench_hb.c)
target_link_libraries(ssi-bench PRIVATE ssi_hb_host ssi_th)

# The float build with a small compiled-in order, as firmware would use it,
# is ssi_core_single_h7 (cmake/embedded.cmake: every core file, the strict
# flags, and fuzz_hb's corpus replayed on it).

# tests/test_hb_<name>.c against ssi_hb, the host return mapping
# (runtime/host/hysteresis.c, an independent path) and GSL (testutil.h).
function(ssi_hb_test name)
  add_executable(test_hb_${name} tests/test_hb_${name}.c runtime/host/hysteresis.c)
  target_include_directories(test_hb_${name} PRIVATE runtime/host tests)
  target_link_libraries(test_hb_${name} PRIVATE ssi_hb PkgConfig::GSL m)
  target_compile_options(test_hb_${name} PRIVATE ${SSI_WARN} -Werror)
  add_test(NAME hb_${name} COMMAND test_hb_${name})
endfunction()
ssi_hb_test(bilinear)
ssi_hb_test(bilinear_jac)

# The harmonic equations of every declared model (tests/test_hb.c).
add_executable(test_hb tests/test_hb.c)
target_include_directories(test_hb PRIVATE tests)
target_link_libraries(test_hb PRIVATE ssi_hb PkgConfig::GSL m)
target_compile_options(test_hb PRIVATE ${SSI_WARN} -Werror)
add_test(NAME hb_models COMMAND test_hb)

# The coarse start's lifted residual (tests/test_hb_lift.c).
add_executable(test_hb_lift tests/test_hb_lift.c)
target_include_directories(test_hb_lift PRIVATE tests runtime/core)
target_link_libraries(test_hb_lift PRIVATE ssi_hb PkgConfig::GSL m)
target_compile_options(test_hb_lift PRIVATE ${SSI_WARN} -Werror)
add_test(NAME hb_lift COMMAND test_hb_lift)

# Harmonic balance against the converged time history (tests/verify/).
add_executable(test_verify_hb_th tests/verify/test_hb_th.c runtime/host/options.c)
target_link_libraries(test_verify_hb_th PRIVATE ssi_hb_host ssi_th m)
target_compile_options(test_verify_hb_th PRIVATE ${SSI_WARN} -Werror)
add_test(NAME verify_hb_th COMMAND test_verify_hb_th)

# Timing of one element evaluation (not a test):
#   build/hb_element_bench [repeats]
add_executable(hb_element_bench tests/bench/hb_element_bench.c)
target_link_libraries(hb_element_bench PRIVATE ssi_hb m)
target_compile_options(hb_element_bench PRIVATE ${SSI_WARN} -Werror)
# The factored LU against the unblocked elimination, same run:
#   build-rel/hb_lu_bench [factorisations per batch at n = 96]
add_executable(hb_lu_bench tests/bench/hb_lu_bench.c)
target_link_libraries(hb_lu_bench PRIVATE ssi_hb m)
target_compile_options(hb_lu_bench PRIVATE ${SSI_WARN} -Werror)

# The command line of harmonic balance (tests/hb/cli_hb.sh).
add_test(NAME hb_cli COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hb/cli_hb.sh $<TARGET_FILE:ssi>)

# Floquet stability of HB orbits (host, GSL) against perturbed time histories.
target_sources(ssi_hb_host PRIVATE runtime/host/hb_floquet.c)
target_link_libraries(ssi_hb_host PUBLIC ssi_th PkgConfig::GSL)
add_executable(test_verify_hb_floquet tests/verify/test_hb_floquet.c)
target_link_libraries(test_verify_hb_floquet PRIVATE ssi_hb_host m)
target_compile_options(test_verify_hb_floquet PRIVATE ${SSI_WARN} -Werror)
add_test(NAME verify_hb_floquet COMMAND test_verify_hb_floquet)

# The error-versus-H table of docs/harmonic-balance.md (not a test):
#   build/hb_error_table
add_executable(hb_error_table tests/verify/hb_error_table.c runtime/host/options.c)
target_link_libraries(hb_error_table PRIVATE ssi_hb_host ssi_th m)
target_compile_options(hb_error_table PRIVATE ${SSI_WARN} -Werror)

# --tail, the slaved tail, on solve and spectrum --grid (tests/hb/cli_tail.sh).
add_test(NAME hb_tail_cli COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hb/cli_tail.sh $<TARGET_FILE:ssi>)
# --auto-tail, the tail where truncated only, against the plain and --tail
# rows on every command that takes it (tests/hb/cli_auto_tail.sh).
add_test(NAME hb_auto_tail_cli
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hb/cli_auto_tail.sh $<TARGET_FILE:ssi>)

# --harmonics on spectrum, verify, peak and findings (tests/hb/cli_hb_commands.sh).
add_test(NAME hb_cli_commands
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hb/cli_hb_commands.sh $<TARGET_FILE:ssi>)

# HB continuation over Omega against KB continuation, independent point
# solves and an independent fold measure (tests/hb/test_cont.c).
if(SSI_HAVE_HB_CONT)
  add_executable(test_hb_cont tests/hb/test_cont.c runtime/host/hb_cont.c
                 runtime/host/spectrum.c runtime/host/spectrum_args.c runtime/host/options.c)
  target_include_directories(test_hb_cont PRIVATE runtime/host tests)
  target_link_libraries(test_hb_cont PRIVATE ssi_hb_host ssi_th PkgConfig::GSL m)
  target_compile_options(test_hb_cont PRIVATE ${SSI_WARN} -Werror)
  add_test(NAME hb_cont COMMAND test_hb_cont)
endif()
# `ssi spectrum --model NAME [--harmonics H]` without --grid (tests/hb/cli_cont.sh).
if(SSI_HAVE_HB_CONT)
  add_test(NAME hb_cont_cli
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hb/cli_cont.sh $<TARGET_FILE:ssi>)
  # Opt-in with the long verification runs (cmake/verify.cmake's
  # SSI_LONG_TESTS, ctest -L long): HB continuations of every model at
  # random inputs of the documented box (tests/hb/sweep_random.sh), ~3 min.
  if(SSI_LONG_TESTS)
    add_test(NAME hb_sweep_long
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hb/sweep_random.sh $<TARGET_FILE:ssi>)
    set_tests_properties(hb_sweep_long PROPERTIES LABELS long TIMEOUT 1800)
    # The slaved tail at random inputs against order H and 2H + 1
    # (tests/hb/tail_sweep.sh), ~30 s.
    add_test(NAME hb_tail_sweep_long
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/hb/tail_sweep.sh $<TARGET_FILE:ssi>)
    set_tests_properties(hb_tail_sweep_long PROPERTIES LABELS long TIMEOUT 1800)
  endif()
endif()
