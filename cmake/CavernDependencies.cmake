# Finds cavern's Debian-packaged dependencies (scripts/install-deps.sh installs them all).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# OpenImageIO's CMake config is broken on Debian 12; its pkg-config file works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_package(glfw3 3.3 REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)  # the window presenter draws the CPU framebuffer as a texture
if(CAVERN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(CAVERN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no deprecated C++ bindings
find_package(MPI REQUIRED COMPONENTS CXX)  # Open MPI: walls on several nodes (engine/cluster)
