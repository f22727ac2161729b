cmake_minimum_required(VERSION 3.18)
project(cogform LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)

option(COGFORM_BUILD_TESTS "Build the tests" ON)
option(COGFORM_BUILD_GUI "Build cogform-gui when Dear ImGui and GLFW are present" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything built here (CI's second build):
# any undefined behaviour ends the test that met it.
option(COGFORM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(COGFORM_SANITIZE)
  # Under AddressSanitizer Eigen switches to its own aligned allocator, which frees by reading a
  # pointer stored just before each block; Debian's Ceres, built without it, hands us matrices
  # from plain malloc (ceres::GradientChecker's results), and freeing them read 8 bytes to the left
  # of the block. glibc's malloc is 16-byte aligned on x86-64, which is all Eigen asks here.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # -O1 (after the build type's -O3, so it wins): the checks are the same, and OpenVDB's templates
  # compile several times faster (fab_grid.cc took over 8 CPU-minutes at -O3 with ASan).
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Ceres REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenVDB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
# lib3mf 1.8 (Debian's lib3mf-dev). Its pkg-config file asks for -lzip, whose development
# package it does not pull in; the shared library brings libzip itself.
find_library(LIB3MF_LIBRARY NAMES 3MF REQUIRED)
find_path(LIB3MF_INCLUDE_DIR lib3mf/Model/COM/NMR_DLLInterfaces.h REQUIRED)
add_library(lib3mf UNKNOWN IMPORTED)
set_target_properties(lib3mf PROPERTIES IMPORTED_LOCATION "${LIB3MF_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${LIB3MF_INCLUDE_DIR}/lib3mf")

add_subdirectory(core)
add_subdirectory(tools)

set(COGFORM_HAVE_GUI OFF)
if(COGFORM_BUILD_GUI)
  add_subdirectory(gui)
endif()

if(COGFORM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
