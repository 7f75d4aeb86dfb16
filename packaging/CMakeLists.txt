# Install rules and a Debian package (cpack -G DEB, `./magcal.sh package`). Programs are installed
# when they are built; the man pages are generated from the programs' own help.
include(GNUInstallDirs)
foreach(program magcal magcal-sim magcal-workstation)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/wmm DESTINATION ${CMAKE_INSTALL_DATADIR}/magcal)
# The compiled translations (ui/CMakeLists.txt puts them in bin/translations); the programs look
# in ../share/magcal-workstation/translations when there is no translations folder beside them.
if(TARGET magcal_translations)
  install(DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/translations/
          DESTINATION ${CMAKE_INSTALL_DATADIR}/magcal-workstation/translations
          FILES_MATCHING PATTERN "*.qm")
endif()

# Desktop entry and hicolor icons: the scalable SVG plus PNGs rendered from it at build time.
set(MAGCAL_ICON_SVG ${CMAKE_CURRENT_SOURCE_DIR}/icons/magcal-workstation.svg)
set(MAGCAL_ICON_SIZES 16 24 32 48 64 128 256)
if(TARGET magcal-workstation)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/magcal-workstation.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${MAGCAL_ICON_SVG} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  add_executable(magcal-render-icon icons/render_icon.cpp)
  set_target_properties(magcal-render-icon PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                      ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(magcal-render-icon PRIVATE Qt5::Gui Qt5::Svg)
  set(icon_dir ${CMAKE_CURRENT_BINARY_DIR}/icons)
  set(icon_pngs "")
  foreach(size ${MAGCAL_ICON_SIZES})
    list(APPEND icon_pngs ${icon_dir}/${size}x${size}/apps/magcal-workstation.png)
  endforeach()
  add_custom_command(OUTPUT ${icon_pngs}
                     COMMAND magcal-render-icon ${MAGCAL_ICON_SVG} ${icon_dir} ${MAGCAL_ICON_SIZES}
                     DEPENDS magcal-render-icon ${MAGCAL_ICON_SVG}
                     COMMENT "Rendering the application icon to PNG")
  add_custom_target(magcal_icons ALL DEPENDS ${icon_pngs})
  foreach(size ${MAGCAL_ICON_SIZES})
    install(FILES ${icon_dir}/${size}x${size}/apps/magcal-workstation.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
endif()

# Man pages from `magcal help`, `magcal help COMMAND`, `magcal-sim --help` and
# `magcal-workstation --help` (packaging/man/help_to_man.cmake), gzipped as Debian ships them.
if(TARGET magcal AND TARGET magcal-sim)
  set(man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
  set(man_pages magcal magcal-sim)
  set(man_args -DMAGCAL=$<TARGET_FILE:magcal> -DSIM=$<TARGET_FILE:magcal-sim>)
  set(man_depends magcal magcal-sim)
  if(TARGET magcal-workstation)
    list(APPEND man_pages magcal-workstation)
    list(APPEND man_args -DWORKSTATION=$<TARGET_FILE:magcal-workstation>)
    list(APPEND man_depends magcal-workstation)
  endif()
  set(man_raw "")
  set(man_gz "")
  foreach(page ${man_pages})
    list(APPEND man_raw ${man_dir}/${page}.1)
    list(APPEND man_gz ${man_dir}/${page}.1.gz)
  endforeach()
  add_custom_command(
    OUTPUT ${man_gz}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${man_dir}
    COMMAND ${CMAKE_COMMAND} ${man_args} -DVERSION=${PROJECT_VERSION} -DOUT_DIR=${man_dir} -P
            ${CMAKE_CURRENT_SOURCE_DIR}/man/help_to_man.cmake
    COMMAND gzip -9nf ${man_raw}
    DEPENDS ${man_depends} ${CMAKE_CURRENT_SOURCE_DIR}/man/help_to_man.cmake
    COMMENT "Generating man pages from the programs' help")
  add_custom_target(magcal_man_pages ALL DEPENDS ${man_gz})
  install(FILES ${man_gz} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

set(CPACK_PACKAGE_NAME magcal-workstation)
set(CPACK_PACKAGE_VENDOR "MagCal Workstation developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Magnetometer calibration and heading correction for micro-AHRS units")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "MagCal Workstation developers")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # appended to the run-time plug-ins below, which it cannot see
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt5svg5")  # Qt's SVG icon plug-in: the window and tool icons
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-wqy-microhei")  # CJK glyphs for the Chinese interface
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # magcal-workstation_VERSION_ARCH.deb
include(CPack)

# The installed package, tested from a scratch root (tests/packaging/test_package.sh): registered
# only when a package can be built here; skipped (77) until `cpack -G DEB` has produced it.
if(MAGCAL_BUILD_TESTS AND TARGET magcal-workstation)
  add_test(NAME packaging_installed_deb
           COMMAND ${PROJECT_SOURCE_DIR}/tests/packaging/test_package.sh --find ${CMAKE_BINARY_DIR})
  set_tests_properties(packaging_installed_deb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()
