# Spectrum feature: pseudo-arclength continuation in the core
# (runtime/core/continuation.c), the host spectrum library, the `ssi
# spectrum` and `ssi peak` commands, and their tests under tests/spectrum/.
target_sources(ssi_core PRIVATE runtime/core/pac.c runtime/core/continuation.c)
target_sources(ssi PRIVATE runtime/host/cmd_spectrum.c runtime/host/spectrum.c runtime/host/spectrum_args.c
                           runtime/host/dm_spectrum.c)
target_compile_definitions(ssi PRIVATE SSI_HAVE_CMD_SPECTRUM=1 SSI_HAVE_CMD_PEAK=1)

# The continuation must also build as float (embedded targets): compile it
# once more with -DSSI_SINGLE and the strict core flags.
add_library(ssi_continuation_single OBJECT runtime/core/pac.c runtime/core/continuation.c)
target_include_directories(ssi_continuation_single PRIVATE generated runtime/core)
target_compile_options(ssi_continuation_single PRIVATE ${SSI_CORE_WARN})
target_compile_definitions(ssi_continuation_single PRIVATE SSI_SINGLE=1)

# ssi_spectrum_test(name [host]): tests/spectrum/test_<name>.c against
# ssi_core and GSL; with "host" also the host spectrum library sources.
function(ssi_spectrum_test name)
  set(srcs tests/spectrum/test_${name}.c)
  if(ARGN)
    list(APPEND srcs runtime/host/spectrum.c runtime/host/spectrum_args.c runtime/host/options.c)
  endif()
  add_executable(test_spectrum_${name} ${srcs})
  target_include_directories(test_spectrum_${name} PRIVATE runtime/host tests/spectrum)
  target_link_libraries(test_spectrum_${name} PRIVATE ssi_core PkgConfig::GSL m)
  target_compile_options(test_spectrum_${name} PRIVATE ${SSI_WARN} -Werror)
  add_test(NAME spectrum_${name} COMMAND test_spectrum_${name})
endfunction()

ssi_spectrum_test(stability)
ssi_spectrum_test(slow_flow)
ssi_spectrum_test(cont_fold)
ssi_spectrum_test(cont_building host)
ssi_spectrum_test(peak host)

# docs/folds.md: the fold search over the paper's parameter box.  The ctest
# runs a reduced sample; `ssi_fold_search --cases N` runs the full one.
add_executable(ssi_fold_search tests/spectrum/fold_search.c
               runtime/host/spectrum.c runtime/host/spectrum_args.c runtime/host/options.c)
target_include_directories(ssi_fold_search PRIVATE runtime/host tests/spectrum)
target_link_libraries(ssi_fold_search PRIVATE ssi_core PkgConfig::GSL m)
target_compile_options(ssi_fold_search PRIVATE ${SSI_WARN} -Werror)
add_test(NAME spectrum_fold_search COMMAND ssi_fold_search --cases 24 --check)

add_test(NAME spectrum_cli
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/spectrum/cli_spectrum.sh $<TARGET_FILE:ssi>)

# Regression: this elasto-plastic case once stopped with step_underflow on
# the yield kink at Omega = 0.99547 (A3 = 1 + 9e-11); ssi exits 3 if any
# point fails, so the test fails if the kink hop in continuation.c regresses.
add_test(NAME spectrum_kink_regression
  COMMAND ssi spectrum --chi 4.227848101265823 --ebar 0.04615384615384615
          --alpha 0 --output ${CMAKE_BINARY_DIR}/kink_regression.csv)
