cmake_minimum_required(VERSION 3.22)
project(input_constrained_stt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STT_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(STT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STT_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(STT_BUILD_DDS "Build the IDL types and the Fast DDS services" ON)
option(STT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STT_FUZZ "Also build the libFuzzer targets of tests/fuzz (clang; implies STT_SANITIZE)" OFF)

# Sanitizers for every target of the build (docs/FUZZING.md); a finding aborts (no recovery).
if(STT_SANITIZE OR STT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage instrumentation for libFuzzer
endif()

# Warnings for our own targets only (generated IDL code is compiled without -Werror).
add_library(stt_warnings INTERFACE)
target_compile_options(stt_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion -Wnon-virtual-dtor)
if(STT_WERROR)
  target_compile_options(stt_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(common)
if(STT_BUILD_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(services)

if(STT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
