# tests/mpi/: cluster tests run through mpirun (label mpi, RUN_SERIAL: they oversubscribe the cores).
add_executable(cluster_sync_check cluster_sync_check.cpp)
target_link_libraries(cluster_sync_check PRIVATE cavern_cluster cavern_options)

# Open MPI as root needs --allow-run-as-root; above 2 ranks on 2 cores, --oversubscribe. Shared
# memory and loopback only (no network probing on CI machines).
set(CAVERN_MPIRUN ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe --mca btl self,vader --bind-to none
    CACHE INTERNAL "mpirun command line prefix for the cluster tests")
foreach(_np 1 2 3)
  add_test(NAME mpi_sync_np${_np} COMMAND ${CAVERN_MPIRUN} -np ${_np} $<TARGET_FILE:cluster_sync_check> --frames 60)
  set_tests_properties(mpi_sync_np${_np} PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120)
endforeach()
# A rank that stalls before the swap barrier: rank 0 must name it (and its host) and end the job.
add_test(NAME mpi_stall_named COMMAND ${CAVERN_MPIRUN} -np 3 $<TARGET_FILE:cluster_sync_check>
         --frames 20 --timeout 1.5 --stall-rank 2 --stall-frame 5)
set_tests_properties(mpi_stall_named PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120
  PASS_REGULAR_EXPRESSION "swap barrier of frame 5: rank 2 \\(host [^)]+\\) did not arrive within 1.5 s")
