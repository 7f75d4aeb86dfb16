# core/: calibration mathematics, no Qt. Each module is a folder with its own library
# target magcal_<module>; magcal_core links them all.
set(MAGCAL_CORE_MODULES common geomag calibration io export simulation heading neural evaluation history)
add_library(magcal_core INTERFACE)
foreach(module ${MAGCAL_CORE_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    target_link_libraries(magcal_core INTERFACE magcal_${module})
  endif()
endforeach()
if(MAGCAL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
