# Cluster replay determinism (cmake -P): frame_NNNNN_<wall>_<eye>.png and .view of N ranks are
# byte-identical to one process's, for N = 1, 2, 3; each rank rasterized only its own walls; a
# run whose rank 1 moves the head by one ulp of a metre must fail the comparison (the control).
#   -DCAVERN=... -DMPIRUN="mpirun;--allow-run-as-root;..." -DWORK=dir -DNAVIGATION=navigation.csv
# (the navigation moves the scene in frames 1 and 2: rank 0 reads it and broadcasts it)
# With -DSPLIT=front=2x1,... -DSPLIT_TILES=n: sort-first tiles, the reference one process with the
# same split, each rank rasterizing only its tiles (n walls and tiles in all).
include(${CMAKE_CURRENT_LIST_DIR}/ClusterTestSupport.cmake)
set(args replay --frames 3 --images all --view-manifests --threads 1 --quiet --navigation ${NAVIGATION})
set(views_total 24)  # 3 frames x 2 eyes x 4 walls
if(DEFINED SPLIT)
  list(APPEND args --cluster-split ${SPLIT})
  math(EXPR views_total "6 * ${SPLIT_TILES}")
endif()
set(FRAME_PATTERNS frame_*.png frame_*.view)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

run_or_fail("one process" ${CAVERN} ${args} --out ${WORK}/ref)
frame_files(${WORK}/ref ref_files)
list(LENGTH ref_files n_ref)
if(NOT n_ref EQUAL 48)  # 3 frames x 4 walls x 2 eyes x (png + view)
  message(FATAL_ERROR "the reference run wrote ${n_ref} frame files, expected 48")
endif()

foreach(np 1 2 3)
  run_or_fail("${np} ranks" ${MPIRUN} -np ${np} ${CAVERN} ${args} --cluster --out ${WORK}/np${np})
  differing(${WORK}/np${np} bad)
  if(bad)
    message(FATAL_ERROR "${np} ranks: not byte-identical to one process: ${bad}")
  endif()
  # Each rank rasterized exactly its own walls' views: 3 frames x 2 eyes per wall, 24 in all.
  check_views_per_rank(${WORK}/np${np} ${np} 6 ${views_total})
  message(STATUS "${np} ranks: 48 frame files byte-identical to one process; views per rank as assigned")
endforeach()

run_or_fail("perturbed" ${MPIRUN} -np 2 ${CAVERN} ${args} --cluster --cluster-perturb-rank 1 --out ${WORK}/perturbed)
expect_differs(${WORK}/perturbed "rank 1 perturbed by one ulp")
