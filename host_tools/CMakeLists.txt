# Host tools (hosted C++17, standard library only). Every sub-folder with a CMakeLists.txt
# is a library (sim, link, plot, replay, ...); cli/ links them into the one `runbot` executable.
include(RunbotSubdirs)
file(GLOB _host_tool_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _host_tool_dirs)
foreach(d ${_host_tool_dirs})
  if(NOT d STREQUAL "cli" AND IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${d}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
add_subdirectory(cli)
