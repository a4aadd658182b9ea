# Installs cavern as a CMake package: `cmake --install BUILD --prefix P` puts the headers, the
# module libraries, the `cavern` command and cavernConfig.cmake under P, so another project can
#   find_package(cavern REQUIRED)
#   target_link_libraries(app PRIVATE cavern::engine)
# (cavern::engine links every module; cavern::frame, cavern::trackers, ... link one).
include(CMakePackageConfigHelpers)

set(_cavern_modules cavern_base cavern_math cavern_display cavern_scene cavern_raster cavern_frame
    cavern_present cavern_trackers cavern_cluster cavern_nav cavern_app)
foreach(_m ${_cavern_modules})
  string(REGEX REPLACE "^cavern_" "" _short ${_m})
  set_target_properties(${_m} PROPERTIES EXPORT_NAME ${_short})
endforeach()
set_target_properties(cavern_options PROPERTIES EXPORT_NAME options)

add_library(cavern_engine INTERFACE)
target_link_libraries(cavern_engine INTERFACE cavern_frame cavern_present cavern_trackers cavern_cluster cavern_nav cavern_app)
set_target_properties(cavern_engine PROPERTIES EXPORT_NAME engine)
add_library(cavern::engine ALIAS cavern_engine)

install(TARGETS ${_cavern_modules} cavern_options cavern_engine EXPORT cavernTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cavern RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/cavern ${PROJECT_SOURCE_DIR}/trackers/include/cavern
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/display_configs DESTINATION ${CMAKE_INSTALL_DATADIR}/cavern)
install(FILES ${PROJECT_SOURCE_DIR}/trackers/data/default_track.csv DESTINATION ${CMAKE_INSTALL_DATADIR}/cavern/trackers)

set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cavern)
install(EXPORT cavernTargets NAMESPACE cavern:: DESTINATION ${_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cavernConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cavernConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cavernConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cavernConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cavernConfigVersion.cmake
        DESTINATION ${_cmake_dir})
