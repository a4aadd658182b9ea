# cavern: a stereoscopic, viewer-centred software rendering engine for CAVEs and other tracked displays.
cmake_minimum_required(VERSION 3.25)
project(cavern VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CAVERN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CAVERN_WERROR "Treat warnings as errors" OFF)
option(CAVERN_BUILD_TESTS "Build the tests" ON)
option(CAVERN_BUILD_BENCH "Build the benchmarks" ON)
option(CAVERN_FUZZ "Also build the libFuzzer targets (clang only; scripts/fuzz.sh)" OFF)

include(cmake/CavernOptions.cmake)
include(cmake/CavernDependencies.cmake)

enable_testing()

# Module graph (allowed dependencies, bottom up; a module links only what is listed):
#   cavern_base     : (nothing)                  errors, source locations, JSON reading, number formatting
#   cavern_math     : base, glm                  vectors, poses, quaternions, planes, bounds
#   cavern_display  : base, math                 screens, viewer, per-eye ViewSpec, display configs, importers
#   cavern_scene    : base, math, tinygltf, OIIO glTF scenes, materials, CPU textures, default scene
#   cavern_raster   : math                       the shared software rasterizer (matrices + viewports only)
#   cavern_frame    : display, scene, raster     renders every wall and eye of one frame, frame timing
#   cavern_present  : frame, raster, OIIO        images, AOVs, contact sheets
#   cavern_nav      : math                       navigation transform (room <-> scene), fly/walk/orbit
#   cavern_cluster  : display, math, MPI         wall assignment, frame-state broadcast, swap barrier
#   cavern_trackers : base, math, hidapi, libusb pose sources (replay, devices); never raster or scene
#   cavern_app      : frame, present, nav, trackers, cluster  the application runtime (Application,
#                     runApplication; on a cluster: rank 0's inputs replayed on every rank)
#   cavern (CLI), demos: everything; with cavern_app, the only places trackers meet the engine.
add_subdirectory(engine)
add_subdirectory(trackers)
add_subdirectory(cli)
add_subdirectory(demos)
include(cmake/CavernInstall.cmake)  # cmake --install: headers, libraries, cavernConfig.cmake
if(CAVERN_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(fuzz)  # parser fuzz targets; their regression corpora run in ctest
endif()
if(CAVERN_BUILD_BENCH AND CAVERN_BUILD_TESTS)
  add_subdirectory(bench)  # uses the test ground truth
endif()
