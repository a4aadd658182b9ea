# bench/llvmpipe/: llvmpipe_compare, cavern's rasterizer against OpenGL on Mesa llvmpipe (EGL,
# surfaceless) on the same scenes, matrices and resolutions. Built only where EGL and OpenGL are.

# Preloaded by scripts/bench.sh under valgrind (see the file: libhwy's RDTSCP at load time).
add_library(valgrind_hwy_shim MODULE ValgrindHwyShim.cpp)
target_link_libraries(valgrind_hwy_shim PRIVATE cavern_options)

set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET COMPONENTS EGL OpenGL)
if(NOT (OpenGL_EGL_FOUND AND OpenGL_OpenGL_FOUND))
  message(STATUS "llvmpipe_compare: EGL or OpenGL (GLVND) not found, not built (install libegl-dev libgl-dev)")
  return()
endif()

add_executable(llvmpipe_compare
  llvmpipe_compare.cpp BenchScenes.cpp EglContext.cpp GlSceneRenderer.cpp Agreement.cpp FrameTiming.cpp
  WholeSceneDraws.cpp)
target_link_libraries(llvmpipe_compare PRIVATE cavern_frame cavern_scene cavern_display cavern_raster
  cavern_options OpenGL::EGL OpenGL::OpenGL)
target_compile_definitions(llvmpipe_compare PRIVATE CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
