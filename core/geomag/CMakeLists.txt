# magcal_geomag: World Magnetic Model. The coefficient file is compiled in (generated .cpp) so an
# installed binary works without resources/; a file on disk still takes precedence at run time.
set(MAGCAL_WMM_COF ${MAGCAL_RESOURCES_DIR}/wmm/WMM2025.COF)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MAGCAL_WMM_COF})
file(READ ${MAGCAL_WMM_COF} WMM_COF_TEXT)
configure_file(wmm_embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/wmm_embedded.cpp @ONLY)
add_library(magcal_geomag STATIC wmm.cpp ${CMAKE_CURRENT_BINARY_DIR}/wmm_embedded.cpp)
target_link_libraries(magcal_geomag PUBLIC magcal_common)
target_compile_definitions(magcal_geomag PRIVATE MAGCAL_RESOURCES_DIR="${MAGCAL_RESOURCES_DIR}")
