# scaling_bench: frame time against triangle count (10k-1M) and pixel count (0.3-8 Mpixels),
# with the stage split and fitted exponents. Results: docs/bench/scaling/. RunInfo (commit,
# load) is shared with bench/quality/.
add_executable(scaling_bench scaling_bench.cpp HeightField.cpp ${PROJECT_SOURCE_DIR}/bench/quality/RunInfo.cpp
  ${PROJECT_SOURCE_DIR}/bench/PlotPng.cpp)
target_link_libraries(scaling_bench PRIVATE cavern_frame cavern_scene cavern_display cavern_present cavern_raster
  cavern_options)
target_include_directories(scaling_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench ${PROJECT_SOURCE_DIR}/bench/quality)
target_compile_definitions(scaling_bench PRIVATE CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
