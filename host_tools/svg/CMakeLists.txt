# runbot_svg: a small SVG writer, plot axes, time-series plots from plain columns, and the
# simulator's figures (stick diagram, hip-knee phase plot, motor voltages, joint angles).
add_library(runbot_svg STATIC
  svg_writer.cpp
  plot_axes.cpp
  time_series_plot.cpp
  gait_figures.cpp)
# Include root host_tools/: #include "svg/svg_writer.hpp", "sim/trace.hpp".
target_include_directories(runbot_svg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
runbot_strict_warnings(runbot_svg)
set_property(GLOBAL APPEND PROPERTY RUNBOT_HOST_TOOL_LIBS runbot_svg)
