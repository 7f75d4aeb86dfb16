add_library(magcal_common INTERFACE)
target_include_directories(magcal_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(magcal_common INTERFACE Eigen3::Eigen)
