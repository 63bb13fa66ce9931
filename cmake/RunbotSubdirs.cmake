# Adds every immediate sub-folder of DIR that has a CMakeLists.txt, in name order, so a
# new area (a driver, a tool, a test folder) needs no edit of its parent.
function(runbot_add_subdirs_with_cmakelists dir)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${dir} ${dir}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${dir}/${child} AND EXISTS ${dir}/${child}/CMakeLists.txt)
      add_subdirectory(${dir}/${child})
    endif()
  endforeach()
endfunction()
