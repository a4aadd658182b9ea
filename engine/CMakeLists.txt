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

cavern_module(cavern_frame ${CMAKE_CURRENT_SOURCE_DIR}/frame)
target_link_libraries(cavern_frame PUBLIC cavern_display cavern_scene cavern_raster)

cavern_module(cavern_present ${CMAKE_CURRENT_SOURCE_DIR}/present)
target_link_libraries(cavern_present PUBLIC cavern_frame cavern_raster PRIVATE PkgConfig::OIIO)
