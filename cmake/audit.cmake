# Audit of the printed algebra (issue 3): builds the auditor into ssi-derive,
# writes audit.json and audit.md into the build directory on every build, and
# registers the audit tests (verdicts pinned, docs/audit.md up to date,
# corrections and mutations checked by tests/audit/test_audit.cpp).
if(TARGET ssi-derive)
  # One concept per file (derive/audit_internal.h ties them together).
  set(SSI_AUDIT_SOURCES expr dimension refs detectors impact report main)
  list(TRANSFORM SSI_AUDIT_SOURCES REPLACE "(.+)" "${CMAKE_SOURCE_DIR}/derive/audit_\\1.cpp")
  target_sources(ssi_derive_objs PRIVATE ${SSI_AUDIT_SOURCES} ${CMAKE_SOURCE_DIR}/derive/printed.cpp)
  target_compile_definitions(ssi-derive PRIVATE SSI_HAVE_AUDIT=1)

  set(SSI_AUDIT_JSON ${CMAKE_BINARY_DIR}/audit.json)
  set(SSI_AUDIT_MD ${CMAKE_BINARY_DIR}/audit.md)
  add_custom_command(
    OUTPUT ${SSI_AUDIT_JSON} ${SSI_AUDIT_MD}
    COMMAND ssi-derive --audit ${SSI_AUDIT_JSON} --audit-md ${SSI_AUDIT_MD}
    DEPENDS ssi-derive
    COMMENT "ssi-derive: auditing the printed algebra"
    VERBATIM)
  add_custom_target(ssi-audit ALL DEPENDS ${SSI_AUDIT_JSON} ${SSI_AUDIT_MD})

  # `cmake --build <dir> --target update-audit-doc` refreshes docs/audit.md.
  add_custom_target(update-audit-doc
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${SSI_AUDIT_MD}
            ${CMAKE_SOURCE_DIR}/docs/audit.md
    DEPENDS ${SSI_AUDIT_MD}
    VERBATIM)

  add_test(NAME audit_doc_up_to_date
    COMMAND ${CMAKE_COMMAND} -E compare_files ${SSI_AUDIT_MD}
            ${CMAKE_SOURCE_DIR}/docs/audit.md)
  add_test(NAME audit_verdicts_pinned
    COMMAND ${CMAKE_COMMAND} -DJSON=${SSI_AUDIT_JSON}
            -DEXPECTED=${CMAKE_SOURCE_DIR}/tests/audit/expected_verdicts.txt
            -P ${CMAKE_SOURCE_DIR}/tests/audit/check_verdicts.cmake)

  # The auditor's own tests: corrections substituted back, and mutations of
  # formulas that are right caught by the right detector.
  # They link the generator's objects (ssi_derive_objs), which hold no main().
  add_executable(test_audit tests/audit/test_audit.cpp)
  target_link_libraries(test_audit PRIVATE ssi_derive_objs)
  target_compile_options(test_audit PRIVATE ${SSI_WARN})
  add_test(NAME audit_corrections COMMAND test_audit corrections)
  add_test(NAME audit_mutations COMMAND test_audit mutations)
  # Issue 12: corrections fed back are equivalent, the probes, and mutated
  # transcriptions of every label (0 crashes, every formula within 10 s).
  add_test(NAME audit_roundtrip COMMAND test_audit roundtrip)
  add_test(NAME audit_probes COMMAND test_audit probes)
  add_test(NAME audit_mutated COMMAND test_audit mutated)
  set_tests_properties(audit_mutated PROPERTIES TIMEOUT 600)

  # The audit fuzz harness without libFuzzer (fuzz/driver.c) over its
  # corpus and former crash inputs: every input gets a verdict, no throw.
  add_executable(fuzz_regress_audit fuzz/fuzz_audit.cpp fuzz/driver.c)
  target_link_libraries(fuzz_regress_audit PRIVATE ssi_derive_objs)
  target_compile_options(fuzz_regress_audit PRIVATE ${SSI_WARN})
  set(args ${CMAKE_SOURCE_DIR}/fuzz/corpus/audit)
  if(EXISTS ${CMAKE_SOURCE_DIR}/fuzz/regressions/audit)
    list(APPEND args ${CMAKE_SOURCE_DIR}/fuzz/regressions/audit)
  endif()
  add_test(NAME fuzz_regress_audit COMMAND fuzz_regress_audit ${args})

  # The entry point as documented: `ssi-derive --audit` alone, with a
  # --printed file holding the probes of issue 12.
  add_test(NAME audit_cli_printed
    COMMAND ${CMAKE_COMMAND} -DDERIVE=$<TARGET_FILE:ssi-derive>
            -DPRINTED=${CMAKE_SOURCE_DIR}/tests/audit/probes.txt
            -DOUT=${CMAKE_BINARY_DIR}/audit-probes.json
            -P ${CMAKE_SOURCE_DIR}/tests/audit/check_printed.cmake)
endif()
