# bench/cluster: per-frame synchronisation cost of the cluster layer (run by scripts/bench-cluster.sh).
add_executable(sync_bench sync_bench.cpp)
target_link_libraries(sync_bench PRIVATE cavern_cluster cavern_options)
