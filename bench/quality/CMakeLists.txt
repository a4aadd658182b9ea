# quality_bench: run time against image error (1/4/16 samples x nearest/bilinear/trilinear)
# against a 256-samples-per-pixel reference of one off-axis cave4 view. Results: docs/bench/quality/.
add_executable(quality_bench quality_bench.cpp QualityScene.cpp SupersampledReference.cpp ImageError.cpp PixelClasses.cpp
  RunInfo.cpp ${PROJECT_SOURCE_DIR}/bench/PlotPng.cpp)
target_link_libraries(quality_bench PRIVATE cavern_frame cavern_scene cavern_display cavern_present cavern_raster
  cavern_options)
target_include_directories(quality_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(quality_bench PRIVATE CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
