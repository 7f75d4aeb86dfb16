# The magcal CLI: one file per sub-command in commands/, each registering itself.
file(GLOB MAGCAL_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(magcal main.cpp command_registry.cpp arguments.cpp ${MAGCAL_CLI_COMMANDS})
target_include_directories(magcal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(magcal PRIVATE magcal_core)
if(TARGET magcal_device)
  target_link_libraries(magcal PRIVATE magcal_device)
endif()
target_compile_definitions(magcal PRIVATE
  MAGCAL_VERSION="${PROJECT_VERSION}"
  MAGCAL_RESOURCES_DIR="${MAGCAL_RESOURCES_DIR}")
# `magcal report` renders PDF/HTML with the Qt-only report library when the GUI is built; without
# it the command says so (the rest of the CLI needs no Qt).
if(TARGET magcal_report)
  target_link_libraries(magcal PRIVATE magcal_report)
  target_compile_definitions(magcal PRIVATE MAGCAL_HAVE_REPORT=1)
endif()
