# Byte-for-byte comparison of freshly generated sources (GEN) with the
# committed generated/ (SRC).  Fails naming every file that differs.
set(bad "")
foreach(f IN LISTS FILES)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${GEN}/${f}" "${SRC}/${f}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(APPEND bad "${f}")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "generated/ is stale for: ${bad}\n"
    "Run: cmake --build build --target update-generated")
endif()
