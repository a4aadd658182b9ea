# frame_bench: per-view stage times and frame-time percentiles of a display + scene + track.
# frame_bench_cached: the same without the glTF loader (scenes from --cache), linked --as-needed
# so the image libraries stay out and valgrind can run it.
add_executable(frame_bench frame_bench.cpp SceneCache.cpp)
target_link_libraries(frame_bench PRIVATE cavern_frame cavern_trackers cavern_options)
target_compile_definitions(frame_bench PRIVATE CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(frame_bench_cached frame_bench.cpp SceneCache.cpp)
target_link_libraries(frame_bench_cached PRIVATE cavern_frame cavern_trackers cavern_options)
target_compile_definitions(frame_bench_cached PRIVATE CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CAVERN_NO_GLTF)
target_link_options(frame_bench_cached PRIVATE -Wl,--as-needed)
