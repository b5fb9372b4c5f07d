cmake_minimum_required(VERSION 3.25)
project(greenwater LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# ISO mode (-std=c++20, not gnu++20): also keeps -ffp-contract=off, so results do not
# depend on whether the compiler fused a multiply-add.
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(GW_NATIVE "Compile for this CPU (-march=native)" ON)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic -fno-math-errno)
if(GW_NATIVE)
  add_compile_options(-march=native)
endif()
# Sanitizer build (docs/hardening.md): AddressSanitizer + UndefinedBehaviorSanitizer on every
# target, halting at the first report so that a test cannot pass past one. float-cast-overflow
# is not part of GCC's "undefined" group (it is of clang's); a NaN or huge double cast to an
# integer is undefined behaviour we want reported. _GLIBCXX_ASSERTIONS adds bounds checks to
# std::vector::operator[] and friends, which ASan misses within a vector's capacity.
option(GW_SANITIZE "Build with -fsanitize=address,undefined (docs/hardening.md)" OFF)
if(GW_SANITIZE)
  set(GW_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${GW_SANITIZE_FLAGS} -g1 -D_GLIBCXX_ASSERTIONS)
  add_link_options(${GW_SANITIZE_FLAGS})
endif()
# Fuzzing build (clang only; `make fuzz`): coverage instrumentation for libFuzzer plus ASan and
# UBSan on every library, assertions (Eigen's included) left on so a bad index aborts.
option(GW_FUZZ "Build the libFuzzer targets in fuzz/ (clang; docs/hardening.md)" OFF)
if(GW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GW_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)

# Version from `git describe --dirty`, regenerated at every build (the file is only
# rewritten when the string changes, so nothing relinks needlessly).
add_custom_target(gw_version_gen
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/gw_version.cpp
          -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/gw_version.cpp
  COMMENT "git describe")

include(cmake/stage.cmake)
add_subdirectory(common)
add_subdirectory(motion)
add_subdirectory(relmotion)
add_subdirectory(deckflow)
add_subdirectory(loads)
add_subdirectory(structcheck)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
if(GW_FUZZ)
  add_subdirectory(fuzz)
endif()
