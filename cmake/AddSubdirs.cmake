# cosim_add_subdirs(dir ...): add each subdirectory that has a CMakeLists.txt.
function(cosim_add_subdirs)
  foreach(d ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
      add_subdirectory(${d})
    endif()
  endforeach()
endfunction()
