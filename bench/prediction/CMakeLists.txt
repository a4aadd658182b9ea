# prediction_bench: orientation and eye-position error against prediction horizon (0-50 ms) on the
# MMSys'18 real head traces, for no prediction / constant velocity / constant acceleration, with and
# without the One Euro filter; also tunes the filter (--tune). Results: docs/bench/prediction/.
add_executable(prediction_bench prediction_bench.cpp LinePlot.cpp)
target_link_libraries(prediction_bench PRIVATE cavern_trackers cavern_present cavern_options)
target_compile_definitions(prediction_bench PRIVATE CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
