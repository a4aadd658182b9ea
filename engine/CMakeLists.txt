# engine/: one static library per module; each links only the modules it is allowed to use
# (the graph is written down in the top-level CMakeLists.txt).

cavern_module(cavern_base ${CMAKE_CURRENT_SOURCE_DIR}/base)

cavern_module(cavern_math ${CMAKE_CURRENT_SOURCE_DIR}/math)
target_link_libraries(cavern_math PUBLIC cavern_base glm::glm)

cavern_module(cavern_display ${CMAKE_CURRENT_SOURCE_DIR}/display)
target_link_libraries(cavern_display PUBLIC cavern_base cavern_math)

cavern_module(cavern_scene ${CMAKE_CURRENT_SOURCE_DIR}/scene)
target_link_libraries(cavern_scene PUBLIC cavern_base cavern_math PRIVATE TinyGLTF::TinyGLTF PkgConfig::OIIO nlohmann_json::nlohmann_json)

cavern_module(cavern_raster ${CMAKE_CURRENT_SOURCE_DIR}/raster)
target_link_libraries(cavern_raster PUBLIC cavern_math)
# One SIMD path per build (engine/raster/Simd.h): AVX2 maps eight-lane vectors to ymm registers,
# SSE2 to pairs of xmm registers. Both give bit-identical images (no FMA, exact IEEE operations),
# so nodes of a cluster may differ; AUTO picks AVX2 when the build machine runs it.
set(CAVERN_SIMD "AUTO" CACHE STRING "Rasterizer SIMD path: AUTO, AVX2 or SSE2")
if(CAVERN_SIMD STREQUAL "AUTO")
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" CAVERN_HOST_HAS_AVX2)
  if(CAVERN_HOST_HAS_AVX2)
    set(_simd AVX2)
  else()
    set(_simd SSE2)
  endif()
else()
  set(_simd ${CAVERN_SIMD})
endif()
if(_simd STREQUAL "AVX2")
  target_compile_options(cavern_raster PRIVATE -mavx2)
endif()
message(STATUS "cavern rasterizer SIMD path: ${_simd}")

cavern_module(cavern_frame ${CMAKE_CURRENT_SOURCE_DIR}/frame)
target_link_libraries(cavern_frame PUBLIC cavern_display cavern_scene cavern_raster)

# cavern_nav: the navigation transform between room and scene, and the fly/walk/orbit modes.
cavern_module(cavern_nav ${CMAKE_CURRENT_SOURCE_DIR}/nav)
target_link_libraries(cavern_nav PUBLIC cavern_math)

# cavern_cluster: walls spread over MPI ranks (rank 0's frame state, swap barrier, stats).
cavern_module(cavern_cluster ${CMAKE_CURRENT_SOURCE_DIR}/cluster)
target_link_libraries(cavern_cluster PUBLIC cavern_display cavern_math PRIVATE MPI::MPI_CXX)

cavern_module(cavern_present ${CMAKE_CURRENT_SOURCE_DIR}/present)
target_link_libraries(cavern_present PUBLIC cavern_frame cavern_raster PRIVATE PkgConfig::OIIO glfw OpenGL::GL)

# cavern_app: the application runtime (frame loop, presenters, navigation, wand, scene edits);
# with the CLI and the demos, the only place trackers meet the engine.
cavern_module(cavern_app ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(cavern_app PUBLIC cavern_frame cavern_present cavern_nav cavern_trackers cavern_cluster)
