# SVG writer, plots and gait figures on synthetic data (no simulator involved).
runbot_add_host_test(NAME unit_svg_figures
  SOURCES test_svg.cpp
  LIBS runbot_svg
  LABELS unit)
