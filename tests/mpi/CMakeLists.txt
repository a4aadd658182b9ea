# tests/mpi/: cluster tests run through mpirun (label mpi, RUN_SERIAL: they oversubscribe the cores).
add_executable(cluster_sync_check cluster_sync_check.cpp)
target_link_libraries(cluster_sync_check PRIVATE cavern_cluster cavern_options)
add_executable(cluster_app_check cluster_app_check.cpp)
target_link_libraries(cluster_app_check PRIVATE cavern_app cavern_options)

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

# `cavern replay --cluster` through mpirun: bit-identical to one process for 1, 2, 3 ranks, and
# the one-ulp control fails the comparison (tests/mpi/ClusterReplayTest.cmake).
string(REPLACE ";" "\\;" _mpirun_arg "${CAVERN_MPIRUN}")
add_test(NAME mpi_replay_bit_identical
  COMMAND ${CMAKE_COMMAND} -DCAVERN=$<TARGET_FILE:cavern> "-DMPIRUN=${_mpirun_arg}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/replay_work -DNAVIGATION=${PROJECT_SOURCE_DIR}/tests/data/tracks/navigation_small.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/ClusterReplayTest.cmake)
set_tests_properties(mpi_replay_bit_identical PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 600)
# Sort-first: front in two tiles and floor in four, spread over the ranks like walls and put back
# together on each wall's owner: byte-identical to one process with the same split.
add_test(NAME mpi_replay_split_bit_identical
  COMMAND ${CMAKE_COMMAND} -DCAVERN=$<TARGET_FILE:cavern> "-DMPIRUN=${_mpirun_arg}" -DSPLIT=front=2x1,floor=2x2
          -DSPLIT_TILES=8 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/replay_split_work
          -DNAVIGATION=${PROJECT_SOURCE_DIR}/tests/data/tracks/navigation_small.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/ClusterReplayTest.cmake)
set_tests_properties(mpi_replay_split_bit_identical PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 600)
# A rank that stalls in the CLI: rank 0 names it and its host, and the job ends.
add_test(NAME mpi_replay_stall_named COMMAND ${CAVERN_MPIRUN} -np 2 $<TARGET_FILE:cavern> replay --cluster
         --frames 4 --images none --threads 1 --quiet --barrier-timeout 1.5 --cluster-stall 1:2
         --out ${CMAKE_CURRENT_BINARY_DIR}/stall_work)
set_tests_properties(mpi_replay_stall_named PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120
  PASS_REGULAR_EXPRESSION "swap barrier of frame 2: rank 1 \\(host [^)]+\\) did not arrive within 1.5 s")
# A wall assigned to a rank that does not run is reported at start-up.
add_test(NAME mpi_replay_wall_without_rank COMMAND ${CAVERN_MPIRUN} -np 2 $<TARGET_FILE:cavern> replay --cluster
         --frames 1 --images none --quiet --cluster-assign "0:front,left;1:right;2:floor"
         --out ${CMAKE_CURRENT_BINARY_DIR}/norank_work)
set_tests_properties(mpi_replay_wall_without_rank PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120
  PASS_REGULAR_EXPRESSION "wall \"floor\" is assigned to rank 2 .*only 2 rank\\(s\\) run")

# `cavern run --cluster`: rank 0's keys, head, wand and navigation replayed on every rank; images
# and view manifests byte-identical to one process for 1, 2, 3 ranks; the one-ulp control fails.
add_test(NAME mpi_run_bit_identical
  COMMAND ${CMAKE_COMMAND} -DCAVERN=$<TARGET_FILE:cavern> "-DMPIRUN=${_mpirun_arg}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_work -P ${CMAKE_CURRENT_SOURCE_DIR}/ClusterRunTest.cmake)
set_tests_properties(mpi_run_bit_identical PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 600)
add_test(NAME mpi_run_split_bit_identical
  COMMAND ${CMAKE_COMMAND} -DCAVERN=$<TARGET_FILE:cavern> "-DMPIRUN=${_mpirun_arg}" -DSPLIT=front=2x1,floor=2x2
          -DSPLIT_TILES=8 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_split_work -P ${CMAKE_CURRENT_SOURCE_DIR}/ClusterRunTest.cmake)
set_tests_properties(mpi_run_split_bit_identical PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 600)
# The animated demo application on a cluster: its animation and wand grab are identical on every rank.
add_test(NAME mpi_demo_bit_identical
  COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:demo_cave_animation> "-DMPIRUN=${_mpirun_arg}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/demo_work -P ${CMAKE_CURRENT_SOURCE_DIR}/ClusterRunTest.cmake)
set_tests_properties(mpi_demo_bit_identical PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 600)
# Degradation decided by rank 0 and followed by every rank (run and replay --degrade).
add_test(NAME mpi_degrade_rank0_decides
  COMMAND ${CMAKE_COMMAND} -DCAVERN=$<TARGET_FILE:cavern> "-DMPIRUN=${_mpirun_arg}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/degrade_work -P ${CMAKE_CURRENT_SOURCE_DIR}/ClusterDegradeTest.cmake)
set_tests_properties(mpi_degrade_rank0_decides PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 300)
# A stalled rank in `cavern run`: named by rank 0, the job ends.
add_test(NAME mpi_run_stall_named COMMAND ${CAVERN_MPIRUN} -np 2 $<TARGET_FILE:cavern> run --cluster --headless
         --frames 6 --threads 1 --quiet --barrier-timeout 1.5 --cluster-stall 1:3
         --out ${CMAKE_CURRENT_BINARY_DIR}/run_stall_work)
set_tests_properties(mpi_run_stall_named PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120
  PASS_REGULAR_EXPRESSION "swap barrier of frame 3: rank 1 \\(host [^)]+\\) did not arrive within 1.5 s")
# A window that shows walls of two ranks (cave4_windows.json's console) is refused at start-up.
add_test(NAME mpi_run_window_split_refused COMMAND ${CAVERN_MPIRUN} -np 2 $<TARGET_FILE:cavern> run --cluster
         --headless --frames 1 --quiet --display ${PROJECT_SOURCE_DIR}/display_configs/cave4_windows.json
         --out ${CMAKE_CURRENT_BINARY_DIR}/run_split_work)
set_tests_properties(mpi_run_window_split_refused PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120
  PASS_REGULAR_EXPRESSION "cave4_windows.json:[0-9]+: /outputs/windows/4: window \"console\" shows walls on different ranks")
# Application data only rank 0 knows: shared through AppFrame::shareFromRoot the walls agree; not
# shared, rank 0 finds the scenes differ and ends the job naming the rank.
add_test(NAME mpi_app_shared_data COMMAND ${CAVERN_MPIRUN} -np 3 $<TARGET_FILE:cluster_app_check>
         ${PROJECT_SOURCE_DIR}/display_configs/cave4.json ${CMAKE_CURRENT_BINARY_DIR}/app_shared_work)
set_tests_properties(mpi_app_shared_data PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120)
add_test(NAME mpi_app_divergence_named COMMAND ${CAVERN_MPIRUN} -np 3 $<TARGET_FILE:cluster_app_check>
         ${PROJECT_SOURCE_DIR}/display_configs/cave4.json ${CMAKE_CURRENT_BINARY_DIR}/app_diverge_work --diverge)
set_tests_properties(mpi_app_divergence_named PROPERTIES LABELS mpi RUN_SERIAL TRUE TIMEOUT 120
  PASS_REGULAR_EXPRESSION "rank [12] \\(host [^)]+\\) rendered frame 1 with a scene that differs from rank 0's")
