# device/: codecs (pure byte-stream state machines, their own small library so fuzzers build fast),
# then transports, reader threads, recording/replay and the simulator on top of them.
file(GLOB MAGCAL_CODEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/codecs/*.cpp)
if(MAGCAL_CODEC_SOURCES)
  add_library(magcal_codecs STATIC ${MAGCAL_CODEC_SOURCES})
  target_link_libraries(magcal_codecs PUBLIC magcal_common)
endif()

file(GLOB MAGCAL_DEVICE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/transport/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stream/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/writeback/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulator/*.cpp)
if(MAGCAL_DEVICE_SOURCES)
  add_library(magcal_device STATIC ${MAGCAL_DEVICE_SOURCES})
  target_link_libraries(magcal_device PUBLIC magcal_core PkgConfig::SERIALPORT Threads::Threads)
  if(TARGET magcal_codecs)
    target_link_libraries(magcal_device PUBLIC magcal_codecs)
  endif()
endif()

if(MAGCAL_BUILD_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
