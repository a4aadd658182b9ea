# Compiler flags shared by every cavern target: warnings, reproducible floating point, sanitizers.
include(GNUInstallDirs)
add_library(cavern_options INTERFACE)
target_compile_options(cavern_options INTERFACE
  -Wall -Wextra
  # Results must be bit-identical across machines and processes: no fused multiply-add contraction.
  -ffp-contract=off
  # GCC 12 at -O3 warns -Wrestrict inside libstdc++'s std::string concatenation (a known false
  # positive, GCC PR 105329, fixed in GCC 13); it fires in no cavern code.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
  $<$<BOOL:${CAVERN_WERROR}>:-Werror>)
if(CAVERN_SANITIZE)
  target_compile_options(cavern_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(cavern_options INTERFACE -fsanitize=address,undefined)
endif()
if(CAVERN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CAVERN_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++); see scripts/fuzz.sh")
  endif()
  target_compile_options(cavern_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
find_package(Threads REQUIRED)
target_link_libraries(cavern_options INTERFACE Threads::Threads)

# cavern_module(name SOURCES... ) : one static library per module, sources globbed from its folder.
function(cavern_module name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER _src EXCLUDE REGEX "_test\\.cpp$")
  if(NOT _src)
    # A module whose sources have not landed yet still configures (keeps main building).
    set(_src ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp)
    file(WRITE ${_src} "// ${name}: no sources yet\n")
  endif()
  add_library(${name} STATIC ${_src})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${dir})
  target_link_libraries(${name} PRIVATE cavern_options)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
