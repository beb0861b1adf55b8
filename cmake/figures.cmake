# Figures feature: `ssi figures` (Figures 4-8 of the paper plus the G_a,
# alpha and short-structure figures of its conclusions; gnuplot PNG + SVG,
# CSV, index.html) and `ssi findings` (the paper's findings as checks),
# with their tests under tests/figures/.  Needs the spectrum feature.
if(NOT EXISTS ${CMAKE_SOURCE_DIR}/runtime/host/spectrum.c)
  message(STATUS "figures: runtime/host/spectrum.c missing; ssi figures/findings not built")
  return()
endif()

target_sources(ssi PRIVATE runtime/host/figures.c runtime/host/fig_curve.c
                           runtime/host/fig_plot.c runtime/host/dm_figures.c
                           runtime/host/fig_verify.c
                           runtime/host/findings.c runtime/host/findings_checks.c
                           runtime/host/findings_hb.c
                           runtime/host/outdir.c
                           runtime/host/cmd_figures.c)
# fig_verify.c (the --harmonics overlays) uses verify_sweep.c and ssi_th of
# the verification feature (cmake/verify.cmake).
target_compile_definitions(ssi PRIVATE SSI_HAVE_CMD_FIGURES=1
                                       SSI_HAVE_CMD_FINDINGS=1)

set(SSI_FIG_TESTS ${CMAKE_SOURCE_DIR}/tests/figures)
add_test(NAME figures_bad_input
  COMMAND bash ${SSI_FIG_TESTS}/bad_input.sh $<TARGET_FILE:ssi>)
add_test(NAME findings_verdicts
  COMMAND bash ${SSI_FIG_TESTS}/check_findings.sh $<TARGET_FILE:ssi>
               ${SSI_FIG_TESTS}/expected_verdicts.csv)

# Drawing needs gnuplot (Debian gnuplot-nox, scripts/deps.sh); without it
# the test is reported as skipped rather than passing silently.
find_program(SSI_GNUPLOT_EXE gnuplot)
add_test(NAME figures_output
  COMMAND bash ${SSI_FIG_TESTS}/check_figures.sh $<TARGET_FILE:ssi>
               ${SSI_FIG_TESTS}/expected_panels.txt)
# `ssi figures --model NAME`: declared models' panels against ssi solve/peak.
add_test(NAME figures_models
  COMMAND bash ${SSI_FIG_TESTS}/models_figures.sh $<TARGET_FILE:ssi>)
# `ssi figures --harmonics H`: KB/HB/time-history overlays of the twelve
# verification cases against their documented tolerances and ssi solve.
add_test(NAME figures_verify_overlays
  COMMAND bash ${SSI_FIG_TESTS}/verify_overlays.sh $<TARGET_FILE:ssi>)
if(NOT SSI_GNUPLOT_EXE)
  message(STATUS "figures: gnuplot not found; tests figures_output, figures_models, "
                 "figures_verify_overlays will be skipped")
  set_tests_properties(figures_output figures_models figures_verify_overlays
                       PROPERTIES DISABLED TRUE)
endif()
