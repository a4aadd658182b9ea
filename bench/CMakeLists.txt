# bench/: benchmark programs that print tables (run time against error); not run by ctest.
add_executable(projection_bench projection_bench.cpp PlotPng.cpp)
target_link_libraries(projection_bench PRIVATE cavern_display cavern_present cavern_raster cavern_groundtruth cavern_options)
target_include_directories(projection_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/groundtruth)
