# ctest suite: generated model code and solver core checked against
# independent numerical paths (GSL complex LU, finite differences), plus the
# CLI's bad-input handling when its script is present.

# ssi_add_test(name): build tests/test_<name>.c against ssi_core and GSL with
# the host warning set as errors, and register it as ctest test <name>.
function(ssi_add_test name)
  add_executable(test_${name} test_${name}.c)
  target_link_libraries(test_${name} PRIVATE ssi_core PkgConfig::GSL m)
  target_compile_options(test_${name} PRIVATE ${SSI_WARN} -Werror)
  add_test(NAME ${name} COMMAND test_${name})
endfunction()

ssi_add_test(core)
ssi_add_test(sigma)
ssi_add_test(jacobian)
ssi_add_test(linear)
ssi_add_test(polar)
ssi_add_test(sweep)
ssi_add_test(linesearch)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh)
  add_test(NAME cli_bad_input
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:ssi>)
endif()
ssi_add_test(df)

# Declared models (derive/models/): one generic test over every model file.
add_executable(test_models test_models.c)
target_link_libraries(test_models PRIVATE ssi_core PkgConfig::GSL m)
target_compile_options(test_models PRIVATE ${SSI_WARN} -Werror)
add_test(NAME models COMMAND test_models)
add_executable(test_models_legacy test_models_legacy.c)
target_link_libraries(test_models_legacy PRIVATE ssi_core PkgConfig::GSL m)
target_compile_options(test_models_legacy PRIVATE ${SSI_WARN} -Werror)
add_test(NAME models_legacy COMMAND test_models_legacy)

# --output and stdout safety (tests/output/): FIFOs, devices, symlinks and
# full devices, and SIGINT/SIGTERM midway.  ssi-bench and `ssi figures`
# come from feature files read later; generator expressions resolve after.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/output/output_nodes.sh)
  add_test(NAME output_nodes
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output/output_nodes.sh
            $<TARGET_FILE:ssi> $<$<TARGET_EXISTS:ssi-bench>:$<TARGET_FILE:ssi-bench>>)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/output/interrupt.sh)
  add_test(NAME output_interrupt
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output/interrupt.sh $<TARGET_FILE:ssi>)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/output/messages.sh)
  add_test(NAME output_messages
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output/messages.sh $<TARGET_FILE:ssi>)
endif()

# Bad model files (exit 2, file:line, nothing written) and a model file with
# moved elements through ssi-derive and the generic suite.
if(TARGET ssi-derive)
  add_test(NAME models_bad_files
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/bad_models.sh
            $<TARGET_FILE:ssi-derive> ${CMAKE_SOURCE_DIR})
  add_test(NAME models_moved_element
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/moved_element.sh
            $<TARGET_FILE:ssi-derive> ${CMAKE_C_COMPILER} ${CMAKE_SOURCE_DIR}
            $<TARGET_FILE:ssi_core> "${CMAKE_C_FLAGS} ${CMAKE_EXE_LINKER_FLAGS}")
endif()

# Foundation coefficients pinned against the published RHW forms (issue 12).
add_executable(test_foundation test_foundation.c)
target_link_libraries(test_foundation PRIVATE ssi_core m)
target_compile_options(test_foundation PRIVATE ${SSI_WARN} -Werror)
add_test(NAME foundation_pinned COMMAND test_foundation)
add_test(NAME models_sigma_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/cli_sigma_models.sh $<TARGET_FILE:ssi>
          ${CMAKE_SOURCE_DIR}/derive/models)
add_test(NAME models_spectrum_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/cli_spectrum_models.sh $<TARGET_FILE:ssi>)
add_test(NAME models_study_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/cli_study_models.sh $<TARGET_FILE:ssi>)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/models/cli_models.sh)
  add_test(NAME models_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/cli_models.sh $<TARGET_FILE:ssi>)
endif()

# Operation counts quoted in docs/ against the banners of generated/.
add_test(NAME docs_op_counts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_counts.sh ${CMAKE_SOURCE_DIR})
# Every cross-reference into the docs (file, "Section", relative link) resolves.
add_test(NAME docs_refs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_refs.sh ${CMAKE_SOURCE_DIR})
