# What `cmake --install` puts under the prefix, and the Debian package CPack makes of it
# (`cpack -G DEB` in a build folder): the program, its image module, its data, the udev rule for
# tablets, two desktop entries and a man page. The program finds the rest beside itself
# (engine/core/program_files.hpp), so the install can be moved or copied whole.
install(TARGETS sketchstage RUNTIME DESTINATION bin)
# A module, not a library: in a folder of its own below lib/ARCH, where ldconfig does not look
# (so the package needs no ldconfig call, nor any maintainer script).
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(module_destination lib/${CMAKE_LIBRARY_ARCHITECTURE}/sketchstage)
else()
  set(module_destination lib/sketchstage)
endif()
install(TARGETS sketchstage_image_codec LIBRARY DESTINATION ${module_destination})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/ DESTINATION share/sketchstage)
install(FILES ${CMAKE_SOURCE_DIR}/tools/packaging/sketchstage-draw.desktop
              ${CMAKE_SOURCE_DIR}/tools/packaging/sketchstage-present.desktop
        DESTINATION share/applications)

# The udev rule and the man page come from the program itself (its device table, its --help),
# so neither drifts from what it does.
set(generated ${CMAKE_BINARY_DIR}/install-files)
add_custom_command(
  OUTPUT ${generated}/70-sketchstage-tablets.rules
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}
  COMMAND sh -c "\"$1\" hid udev-rules > \"$2\"" sh $<TARGET_FILE:sketchstage> ${generated}/70-sketchstage-tablets.rules
  DEPENDS sketchstage VERBATIM)
find_program(PYTHON3 python3 REQUIRED)
add_custom_command(
  OUTPUT ${generated}/sketchstage.1.gz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}
  COMMAND ${PYTHON3} ${CMAKE_SOURCE_DIR}/tools/make_man_page.py --program $<TARGET_FILE:sketchstage> --out ${generated}/sketchstage.1
  COMMAND gzip -n -9 -f ${generated}/sketchstage.1
  DEPENDS sketchstage ${CMAKE_SOURCE_DIR}/tools/make_man_page.py VERBATIM)
add_custom_target(sketchstage_install_files ALL
  DEPENDS ${generated}/70-sketchstage-tablets.rules ${generated}/sketchstage.1.gz)
install(FILES ${generated}/70-sketchstage-tablets.rules DESTINATION lib/udev/rules.d)
install(FILES ${generated}/sketchstage.1.gz DESTINATION share/man/man1)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sketchstage)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "pen-driven drawing and presentation on a deterministic, replayable engine")
set(CPACK_PACKAGE_DESCRIPTION "Draw with a pen tablet, grow 2D shapes by gestures in the contour studio, and \
present sites of glTF buildings deformed by sketched gestures. Every input is recorded, so any session \
replays bit for bit and `sketchstage verify` checks a journal tick by tick.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "sketchstage developers <sketchstage@users.noreply.invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Opened at run time, so dpkg-shlibdeps cannot see them: OSMesa for headless frames, libGL (GLFW
# loads it) and Mesa's drivers for windows and EGL's software device.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libgl1, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
include(CPack)
