# magcal-workstation: the GUI. `--demo` opens on the built-in simulated AHRS and reference IMU.
add_executable(magcal-workstation main.cpp)
set_target_properties(magcal-workstation PROPERTIES AUTOMOC ON)
target_link_libraries(magcal-workstation PRIVATE magcal_ui ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS magcal-workstation MODULES ${VTK_LIBRARIES})
