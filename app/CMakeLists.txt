# app/: executables and wiring. magcal (CLI), magcal-sim (simulated devices), magcal-workstation (GUI).
foreach(program magcal magcal-sim magcal-workstation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${program}/CMakeLists.txt)
    if(NOT program STREQUAL "magcal-workstation" OR MAGCAL_BUILD_GUI)
      add_subdirectory(${program})
    endif()
  endif()
endforeach()
