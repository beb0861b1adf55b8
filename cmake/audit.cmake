# Audit of the printed algebra (issue 3): builds the auditor into ssi-derive,
# writes audit.json and audit.md into the build directory on every build, and
# registers the audit tests (verdicts pinned, docs/audit.md up to date,
# corrections and mutations checked by tests/audit/test_audit.cpp).
if(TARGET ssi-derive)
  # One concept per file (derive/audit_internal.h ties them together).
  set(SSI_AUDIT_SOURCES expr dimension refs detectors impact report main)
  list(TRANSFORM SSI_AUDIT_SOURCES REPLACE "(.+)" "${CMAKE_SOURCE_DIR}/derive/audit_\\1.cpp")
  target_sources(ssi-derive PRIVATE ${SSI_AUDIT_SOURCES} ${CMAKE_SOURCE_DIR}/derive/printed.cpp)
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
  # The generator's own sources (whatever derive/ holds), minus its main().
  get_target_property(ssi_derive_sources ssi-derive SOURCES)
  list(FILTER ssi_derive_sources EXCLUDE REGEX "derive/main\\.cpp$")
  add_executable(test_audit tests/audit/test_audit.cpp ${ssi_derive_sources})
  target_include_directories(test_audit PRIVATE derive)
  target_link_libraries(test_audit PRIVATE PkgConfig::GINAC PkgConfig::CLN)
  target_compile_options(test_audit PRIVATE ${SSI_WARN})
  add_test(NAME audit_corrections COMMAND test_audit corrections)
  add_test(NAME audit_mutations COMMAND test_audit mutations)
endif()
