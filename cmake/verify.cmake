# Verification feature: `ssi verify` (KB steady state against time histories
# of the time-domain equations with exact hysteretic elements, for the
# built-in variants and the declared models), the library behind it
# (ssi_th) and its tests under tests/verify/.
add_library(ssi_th STATIC runtime/host/timehistory.c runtime/host/th_harmonic.c
                          runtime/host/th_kb.c runtime/host/dm_timedomain.c
                          runtime/host/hysteresis.c)
target_include_directories(ssi_th PUBLIC runtime/host)
target_link_libraries(ssi_th PUBLIC ssi_core PkgConfig::GSL m)
target_compile_options(ssi_th PRIVATE ${SSI_WARN})

target_sources(ssi PRIVATE runtime/host/cmd_verify.c runtime/host/verify_sweep.c)
target_link_libraries(ssi PRIVATE ssi_th)
target_compile_definitions(ssi PRIVATE SSI_HAVE_CMD_VERIFY=1)

# ssi_verify_test(name): tests/verify/test_<name>.c against ssi_th, as
# ctest test verify_<name>.
function(ssi_verify_test name)
  add_executable(test_verify_${name} tests/verify/test_${name}.c)
  target_link_libraries(test_verify_${name} PRIVATE ssi_th)
  target_compile_options(test_verify_${name} PRIVATE ${SSI_WARN} -Werror)
  add_test(NAME verify_${name} COMMAND test_verify_${name})
endfunction()

foreach(t hysteresis harmonic linear bilinear declared stability)
  if(EXISTS ${CMAKE_SOURCE_DIR}/tests/verify/test_${t}.c)
    ssi_verify_test(${t})
  endif()
endforeach()
# The stability test uses the independent slow flow of the spectrum tests.
if(TARGET test_verify_stability)
  target_include_directories(test_verify_stability PRIVATE tests/spectrum)
endif()

if(EXISTS ${CMAKE_SOURCE_DIR}/tests/verify/cli_verify.sh)
  add_test(NAME verify_cli
    COMMAND bash ${CMAKE_SOURCE_DIR}/tests/verify/cli_verify.sh $<TARGET_FILE:ssi>)
endif()

# The long runs of verify_declared (every model and check point over an
# Omega grid, linear runs from rest at every point): opt-in, ctest -L long.
option(SSI_LONG_TESTS "register the long verification runs (ctest -L long)" OFF)
if(SSI_LONG_TESTS)
  add_test(NAME verify_declared_long COMMAND test_verify_declared --long)
  set_tests_properties(verify_declared_long PROPERTIES LABELS long TIMEOUT 3600)
endif()
