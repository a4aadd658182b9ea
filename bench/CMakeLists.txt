# bench/: benchmark programs that print tables (run time against error); not run by ctest.
add_executable(projection_bench projection_bench.cpp PlotPng.cpp)
target_link_libraries(projection_bench PRIVATE cavern_display cavern_present cavern_raster cavern_groundtruth cavern_options)
target_include_directories(projection_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/groundtruth)

# Each bench/<name>/ folder with a CMakeLists.txt is one benchmark (owned and documented there).
file(GLOB _bench_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(_f ${_bench_dirs})
  get_filename_component(_d ${_f} DIRECTORY)
  add_subdirectory(${_d})
endforeach()
