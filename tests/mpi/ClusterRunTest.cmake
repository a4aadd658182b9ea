# Cluster determinism of `cavern run` (cmake -P): the headless images and view manifests of N ranks
# are byte-identical to one process's, for N = 1, 2, 3, with rank 0's scripted keys (navigation,
# head motion, a stereo-packing switch) and the gaze wand replayed on every rank; each rank
# rasterized only its own walls; a run whose rank 1 moves the head by one ulp of a metre must fail
# the comparison (the control).
# With -DSPLIT=... -DSPLIT_TILES=n: the same with sort-first tiles.
# With -DDEMO=<demo_cave_animation>: the same comparison for the animated, wand-grabbing demo
# application (its edits made on every rank from rank 0's inputs), 6 frames, no control.
#   -DCAVERN=... -DMPIRUN="mpirun;--allow-run-as-root;..." -DWORK=dir [-DDEMO=...]
include(${CMAKE_CURRENT_LIST_DIR}/ClusterTestSupport.cmake)
if(DEFINED DEMO)
  set(CAVERN ${DEMO})
  set(args --headless --frame-clock --frames 6 --save-frames --keys "I:0-5,G:2-4")
  set(expected_files 24)  # 6 frames x 4 walls
else()
  set(args run --headless --frame-clock --frames 3 --save-frames --view-manifests --threads 1 --quiet
           --wand gaze --keys "I:0-2,W:1-2,Q:2,P:1")
  set(expected_files 36)  # 3 frames x 4 walls: one image per wall and two view manifests
endif()
set(views_total 24)  # 3 frames x 2 eyes x 4 walls
if(DEFINED SPLIT)  # -DSPLIT=front=2x1,... -DSPLIT_TILES=n: sort-first tiles (the reference split too)
  list(APPEND args --cluster-split ${SPLIT})
  math(EXPR views_total "6 * ${SPLIT_TILES}")
endif()
set(FRAME_SUBDIR frames)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

run_or_fail("one process" ${CAVERN} ${args} --out ${WORK}/ref)
frame_files(${WORK}/ref ref_files)
list(LENGTH ref_files n_ref)
if(NOT n_ref EQUAL expected_files)
  message(FATAL_ERROR "the reference run wrote ${n_ref} frame files, expected ${expected_files}: ${ref_files}")
endif()
if(DEFINED DEMO)
  set(rank_counts 2 3)
else()
  set(rank_counts 1 2 3)
  # The packing switch (P after frame 1) must show: frame 2's images differ in size from frame 0's.
  file(SIZE ${WORK}/ref/frames/front_000000.png s0)
  file(SIZE ${WORK}/ref/frames/front_000002.png s2)
  if(s0 EQUAL s2)
    message(FATAL_ERROR "the P key did not change the stereo packing of frame 2 (test input broken)")
  endif()
endif()

foreach(np ${rank_counts})
  run_or_fail("${np} ranks" ${MPIRUN} -np ${np} ${CAVERN} ${args} --cluster --out ${WORK}/np${np})
  differing(${WORK}/np${np} bad)
  if(bad)
    message(FATAL_ERROR "${np} ranks: not byte-identical to one process: ${bad}")
  endif()
  if(NOT DEFINED DEMO)
    check_views_per_rank(${WORK}/np${np} ${np} 6 ${views_total})  # 3 frames x 2 eyes per wall or tile
  endif()
  message(STATUS "${np} ranks: ${n_ref} frame files byte-identical to one process")
endforeach()

if(NOT DEFINED DEMO)
  run_or_fail("perturbed" ${MPIRUN} -np 2 ${CAVERN} ${args} --cluster --cluster-perturb-rank 1 --out ${WORK}/perturbed)
  expect_differs(${WORK}/perturbed "rank 1 perturbed by one ulp")
endif()
