# demos/: small programs that use cavern as a library through its public headers only, one file each
# (the application demos link cavern_engine, what an installed package's cavern::engine is).
file(GLOB _demo_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_demo_src})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(demo_${_name} ${_src})
  target_link_libraries(demo_${_name} PRIVATE cavern_engine cavern_scene cavern_options)
  target_compile_definitions(demo_${_name} PRIVATE CAVERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
