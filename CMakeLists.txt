# ssi: symbolic derivation (derive/, C++17 + GiNaC) -> generated C99 (generated/)
# -> freestanding solver core (runtime/core) and host tools (runtime/host).
cmake_minimum_required(VERSION 3.25)
project(ssi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(GINAC IMPORTED_TARGET ginac)
pkg_check_modules(CLN IMPORTED_TARGET cln)

enable_testing()

# Warnings for host code; the core and generated code get the strict set.
set(SSI_WARN -Wall -Wextra -Wpedantic)
set(SSI_CORE_WARN -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion
    -Wshadow -Wdouble-promotion -Wcast-qual -Wstrict-prototypes
    -Wmissing-prototypes)

set(SSI_GENERATED_FILES
  ssi_gen.h ssi_gen_df.c ssi_gen_paper.c ssi_gen_rotary.c ssi_gen_rigid.c
  ssi_gen_registry.c ssi_gen_duffing.c sigma.md)

# Declared models: every derive/models/*.model is a model; its generated
# source is generated/ssi_dm_<name>.c with '-' in the file name as '_'.
# Adding a model file needs no edit here (CONFIGURE_DEPENDS re-globs).
file(GLOB SSI_MODEL_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}
     ${CMAKE_SOURCE_DIR}/derive/models/*.model)
list(SORT SSI_MODEL_FILES)
file(GLOB SSI_MODEL_INCLUDES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/derive/models/*.inc)
set(SSI_MODEL_GENERATED ssi_models.h ssi_models_registry.c)
set(SSI_MODEL_ARGS)
foreach(mf ${SSI_MODEL_FILES})
  get_filename_component(stem ${mf} NAME_WE)
  string(REPLACE "-" "_" stem ${stem})
  list(APPEND SSI_MODEL_GENERATED ssi_dm_${stem}.c)
  list(APPEND SSI_MODEL_ARGS --model ${mf})
endforeach()

# ---- derive/: ssi-derive, run at build time when GiNaC is present --------
if(GINAC_FOUND AND CLN_FOUND)
  # The generator's sources but main(), compiled once for ssi-derive and
  # the programs that test it (cmake/audit.cmake).
  add_library(ssi_derive_objs OBJECT derive/model.cpp derive/cse.cpp
                            derive/emit.cpp derive/modelfile.cpp derive/modelfile_text.cpp
                            derive/reduce.cpp derive/emit_model.cpp derive/run_models.cpp)
  target_include_directories(ssi_derive_objs PUBLIC derive)
  target_link_libraries(ssi_derive_objs PUBLIC PkgConfig::GINAC PkgConfig::CLN)
  target_compile_options(ssi_derive_objs PRIVATE ${SSI_WARN})
  add_executable(ssi-derive derive/main.cpp)
  target_link_libraries(ssi-derive PRIVATE ssi_derive_objs)
  target_compile_options(ssi-derive PRIVATE ${SSI_WARN})

  set(SSI_GEN_DIR ${CMAKE_BINARY_DIR}/generated)
  list(TRANSFORM SSI_GENERATED_FILES PREPEND ${SSI_GEN_DIR}/
       OUTPUT_VARIABLE SSI_GEN_OUTPUTS)
  add_custom_command(
    OUTPUT ${SSI_GEN_OUTPUTS}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SSI_GEN_DIR}
    COMMAND ssi-derive --out ${SSI_GEN_DIR} --variants
    DEPENDS ssi-derive
    COMMENT "ssi-derive: deriving sigma, residuals and Jacobians"
    VERBATIM)
  list(TRANSFORM SSI_MODEL_GENERATED PREPEND ${SSI_GEN_DIR}/
       OUTPUT_VARIABLE SSI_MODEL_OUTPUTS)
  add_custom_command(
    OUTPUT ${SSI_MODEL_OUTPUTS}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SSI_GEN_DIR}
    COMMAND ssi-derive --out ${SSI_GEN_DIR} ${SSI_MODEL_ARGS}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    DEPENDS ssi-derive ${SSI_MODEL_FILES} ${SSI_MODEL_INCLUDES}
    COMMENT "ssi-derive: deriving the declared models in derive/models/"
    VERBATIM)
  add_custom_target(ssi-generate ALL DEPENDS ${SSI_GEN_OUTPUTS} ${SSI_MODEL_OUTPUTS})

  # `cmake --build build --target update-generated` refreshes generated/.
  add_custom_target(update-generated
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${SSI_GEN_OUTPUTS}
            ${SSI_MODEL_OUTPUTS} ${CMAKE_SOURCE_DIR}/generated
    DEPENDS ${SSI_GEN_OUTPUTS} ${SSI_MODEL_OUTPUTS}
    COMMENT "Copying regenerated sources into generated/"
    VERBATIM)

  add_test(NAME generated_up_to_date
    COMMAND ${CMAKE_COMMAND} -DGEN=${SSI_GEN_DIR}
            -DSRC=${CMAKE_SOURCE_DIR}/generated
            "-DFILES=${SSI_GENERATED_FILES};${SSI_MODEL_GENERATED}"
            -P ${CMAKE_SOURCE_DIR}/tests/compare_generated.cmake)
else()
  message(STATUS "GiNaC/CLN not found: building runtime from committed generated/")
endif()

# ---- runtime/core + generated/: the freestanding library -----------------
# Always compiled from the committed generated/ so that the shipped sources
# are the ones tested; generated_up_to_date guards that they match derive/.
# Absolute paths: a relative "generated/x.c" would resolve to the custom
# command's output of the same name in the build tree instead.
set(G ${CMAKE_SOURCE_DIR}/generated)
# The declared models, built from the committed generated/ like the rest.
# A model file that generated/ does not have yet (a new model before
# `update-generated`) switches the whole model set to the copy ssi-derive
# writes into the build tree, so that the new model builds and runs at once;
# generated_up_to_date fails until generated/ is updated.
set(SSI_MODEL_DIR ${G})
foreach(f ${SSI_MODEL_GENERATED})
  if(NOT EXISTS ${G}/${f})
    if(TARGET ssi-derive)
      set(SSI_MODEL_DIR ${SSI_GEN_DIR})
    else()
      message(FATAL_ERROR "generated/${f} is missing and GiNaC is not installed to derive it")
    endif()
  endif()
endforeach()
if(NOT SSI_MODEL_DIR STREQUAL G)
  message(STATUS "A model file is not in generated/ yet: building the models from ${SSI_MODEL_DIR} "
                 "(cmake --build build --target update-generated, then commit generated/)")
endif()
list(TRANSFORM SSI_MODEL_GENERATED PREPEND ${SSI_MODEL_DIR}/ OUTPUT_VARIABLE SSI_MODEL_SOURCES)
list(FILTER SSI_MODEL_SOURCES INCLUDE REGEX "\\.c$")
# One library: the built-in variants take their constants from the model
# files (m->source), so the core and the declared models link together.
add_library(ssi_core STATIC
  ${G}/ssi_gen_df.c ${G}/ssi_gen_paper.c ${G}/ssi_gen_rotary.c
  ${G}/ssi_gen_rigid.c ${G}/ssi_gen_registry.c ${G}/ssi_gen_duffing.c
  runtime/core/status.c runtime/core/params.c
  runtime/core/response.c runtime/core/newton.c
  ${SSI_MODEL_SOURCES} runtime/core/declared.c)
if(NOT SSI_MODEL_DIR STREQUAL G)
  add_dependencies(ssi_core ssi-generate)
endif()
target_include_directories(ssi_core BEFORE PUBLIC ${SSI_MODEL_DIR})
target_include_directories(ssi_core PUBLIC ${G} runtime/core)
target_compile_options(ssi_core PRIVATE ${SSI_CORE_WARN})
target_link_libraries(ssi_core PUBLIC m)

# ---- runtime/host: the ssi command ---------------------------------------
add_executable(ssi runtime/host/ssi.c runtime/host/options.c runtime/host/output.c
                   runtime/host/declared_cli.c runtime/host/dm_solve.c runtime/host/dm_sigma.c
                   runtime/host/dm_models.c)
target_include_directories(ssi PRIVATE runtime/host)
target_link_libraries(ssi PRIVATE ssi_core PkgConfig::GSL)
target_compile_options(ssi PRIVATE ${SSI_WARN})
target_compile_definitions(ssi PRIVATE SSI_VERSION="${PROJECT_VERSION}")

add_subdirectory(tests)

# Feature modules: each owns one file under cmake/ (audit, spectrum,
# verification, embedded targets and hardening, benchmarks).
foreach(feature audit spectrum figures verify embedded bench hb)
  include(${CMAKE_SOURCE_DIR}/cmake/${feature}.cmake OPTIONAL)
endforeach()
