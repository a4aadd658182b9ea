# tests/: unit tests mirror engine/<module> (tests/unit/<module>/*_test.cpp -> test_<module>),
# plus the independent ground truth, end-to-end and stress tests.

# The independent long-double ground truth links nothing from engine/ (only the standard library).
file(GLOB _gt_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/groundtruth/*.cpp)
add_library(cavern_groundtruth STATIC ${_gt_src})
target_include_directories(cavern_groundtruth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/groundtruth)
target_link_libraries(cavern_groundtruth PRIVATE cavern_options)

set(CAVERN_TEST_DEFS
  CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CAVERN_CLI="$<TARGET_FILE:cavern>")

# cavern_test_suite(name folder label libs...): label is unit, accuracy or e2e (ctest -L).
function(cavern_test_suite name folder label)
  file(GLOB _src CONFIGURE_DEPENDS ${folder}/*_test.cpp ${folder}/*_support.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(${name} ${_src})
  target_link_libraries(${name} PRIVATE ${ARGN} cavern_options GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${folder})
  target_compile_definitions(${name} PRIVATE ${CAVERN_TEST_DEFS})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${label}")
endfunction()

cavern_test_suite(test_base ${CMAKE_CURRENT_SOURCE_DIR}/unit/base unit cavern_base)
cavern_test_suite(test_math ${CMAKE_CURRENT_SOURCE_DIR}/unit/math unit cavern_math)
cavern_test_suite(test_display ${CMAKE_CURRENT_SOURCE_DIR}/unit/display unit cavern_display cavern_groundtruth)
cavern_test_suite(test_scene ${CMAKE_CURRENT_SOURCE_DIR}/unit/scene unit cavern_scene PkgConfig::OIIO nlohmann_json::nlohmann_json)
cavern_test_suite(test_raster ${CMAKE_CURRENT_SOURCE_DIR}/unit/raster unit cavern_raster cavern_groundtruth)
cavern_test_suite(test_frame ${CMAKE_CURRENT_SOURCE_DIR}/unit/frame unit cavern_frame cavern_groundtruth)
cavern_test_suite(test_present ${CMAKE_CURRENT_SOURCE_DIR}/unit/present unit cavern_present cavern_groundtruth PkgConfig::OIIO)
cavern_test_suite(test_trackers ${CMAKE_CURRENT_SOURCE_DIR}/unit/trackers unit cavern_trackers)
cavern_test_suite(test_trackers_hid ${CMAKE_CURRENT_SOURCE_DIR}/unit/trackers_hid unit cavern_trackers)
cavern_test_suite(test_trackers_net ${CMAKE_CURRENT_SOURCE_DIR}/unit/trackers_net unit cavern_trackers)
cavern_test_suite(test_trackers_filter ${CMAKE_CURRENT_SOURCE_DIR}/unit/trackers_filter unit cavern_trackers)
cavern_test_suite(test_cluster ${CMAKE_CURRENT_SOURCE_DIR}/unit/cluster unit cavern_cluster)
cavern_test_suite(test_nav ${CMAKE_CURRENT_SOURCE_DIR}/unit/nav unit cavern_nav)
cavern_test_suite(test_app ${CMAKE_CURRENT_SOURCE_DIR}/unit/app unit cavern_app)
cavern_test_suite(test_frame_loop ${CMAKE_CURRENT_SOURCE_DIR}/unit/frame_loop unit cavern_frame cavern_trackers)
cavern_test_suite(test_window ${CMAKE_CURRENT_SOURCE_DIR}/window window cavern_present glfw)
cavern_test_suite(test_accuracy ${CMAKE_CURRENT_SOURCE_DIR}/accuracy accuracy cavern_frame cavern_trackers cavern_groundtruth)
cavern_test_suite(test_oracle ${CMAKE_CURRENT_SOURCE_DIR}/oracle accuracy cavern_frame)
cavern_test_suite(test_e2e ${CMAKE_CURRENT_SOURCE_DIR}/e2e e2e cavern_present cavern_trackers cavern_groundtruth PkgConfig::OIIO)
if(TARGET test_e2e)
  add_dependencies(test_e2e cavern demo_cave_animation demo_fishtank_viewer)
  target_compile_definitions(test_e2e PRIVATE CAVERN_DEMO_DIR="$<TARGET_FILE_DIR:demo_cave_animation>")
  target_link_libraries(test_e2e PRIVATE nlohmann_json::nlohmann_json)
endif()

add_subdirectory(mpi)  # cluster tests through mpirun
add_subdirectory(install)  # the installed package, used by a project outside cavern
if(TARGET test_window)
  add_dependencies(test_window cavern)  # run_window_test runs the CLI in a window
endif()
