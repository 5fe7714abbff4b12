cmake_minimum_required(VERSION 3.22)
project(orangesim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the experiments are long and the benchmarks mean nothing in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

option(ORANGESIM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(ORANGESIM_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ${PROJECT_IS_TOP_LEVEL})
# The checking build of scripts/sanitize.sh: AddressSanitizer and UndefinedBehaviorSanitizer on
# everything built (the first UB report stops the program), and the libFuzzer targets of
# tests/fuzz/ with everything instrumented for their coverage (clang only).
option(ORANGESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ORANGESIM_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(ORANGESIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ORANGESIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ORANGESIM_BUILD_FUZZERS needs clang (libFuzzer): CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TIFF REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Bullet REQUIRED)
find_package(Qhull REQUIRED)  # the grasp wrench hull (trial/grasp_quality.h)
find_package(tinyxml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)  # GL and EGL entry points (render/)
find_package(Torch REQUIRED)  # Debian's libtorch 1.13 (CPU), for orange/
# libtorch's allocations are about 10x slower with glibc's malloc here (shared/DEPS.md): programs
# that train or run networks link tcmalloc.
find_library(TCMALLOC_LIBRARY NAMES tcmalloc REQUIRED)
# oneDNN (libdnnl-dev, the same 2.6 libtorch runs on): orange/'s inference plans.
find_library(DNNL_LIBRARY NAMES dnnl REQUIRED)

add_subdirectory(src)

if(ORANGESIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
