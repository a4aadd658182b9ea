# trackers/: pose sources (recorded-track replay, HID/USB devices, network trackers, filters and
# prediction). Depends on base, math, hidapi and libusb only; never on the rasterizer, the scene or
# the display modules. Folders: replay/, live/ (clock, live source), filter/, hid/, usb/, net/.
file(GLOB _tracker_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER _tracker_src EXCLUDE REGEX "_test\\.cpp$")
if(NOT _tracker_src)
  set(_tracker_src ${CMAKE_CURRENT_BINARY_DIR}/cavern_trackers_empty.cpp)
  file(WRITE ${_tracker_src} "// cavern_trackers: no sources yet\n")
endif()
add_library(cavern_trackers STATIC ${_tracker_src})
target_include_directories(cavern_trackers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cavern_trackers PUBLIC cavern_base cavern_math
  PRIVATE cavern_options PkgConfig::HIDAPI PkgConfig::LIBUSB)
