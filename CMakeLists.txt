cmake_minimum_required(VERSION 3.20)
project(unicycle VERSION 0.1.0 DESCRIPTION "Geometric trajectory tracking with I&I disturbance rejection for unicycle robots" LANGUAGES CXX)

option(UNICYCLE_BUILD_TESTS "Build the GoogleTest suite and the installed-package check" ${PROJECT_IS_TOP_LEVEL})
option(UNICYCLE_BUILD_EXAMPLES "Build the C++ examples" ${PROJECT_IS_TOP_LEVEL})
option(UNICYCLE_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(UNICYCLE_BUILD_PYTHON "Build the pybind11 module unicycle._core" OFF)
option(UNICYCLE_INSTALL "Install headers, library and CMake package" ${PROJECT_IS_TOP_LEVEL})
option(UNICYCLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_EXTENSIONS OFF)
option(UNICYCLE_TEST_DOUBLE_ONLY "Typed GoogleTest cases and the compiled library for double only (the sanitizer build)" OFF)

# ccache, when the machine has it and nobody chose a launcher: rebuilds of an unchanged tree
# (the test command run twice, the module and the tests built from the same sources) take
# seconds instead of minutes.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(UNICYCLE_CCACHE ccache)
  if(UNICYCLE_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${UNICYCLE_CCACHE})
  endif()
endif()
include(GNUInstallDirs)

# UndefinedBehaviorSanitizer without its null and alignment checks, which make up a third of the
# instrumented library's compile time: a null dereference faults under AddressSanitizer, and
# Eigen asserts the alignment of its fixed-size storage itself in a build without NDEBUG.
if(UNICYCLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 CONFIG REQUIRED)
endif()
find_package(Threads REQUIRED)  # the batch simulation

configure_file(include/unicycle/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/unicycle/version.hpp @ONLY)

# The templated headers.
add_library(unicycle_headers INTERFACE)
add_library(unicycle::headers ALIAS unicycle_headers)
set_target_properties(unicycle_headers PROPERTIES EXPORT_NAME headers)
target_include_directories(unicycle_headers INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(unicycle_headers INTERFACE Eigen3::Eigen Threads::Threads)
target_compile_features(unicycle_headers INTERFACE cxx_std_17)
# No fused multiply-add contraction (GCC contracts a*b + c by default wherever the target has an
# FMA: aarch64, the Cortex-M4F): every platform then rounds the law as it is written, so that a
# held heading's error is exactly 0, a batch equals its runs bit for bit, and aarch64 gives
# x86-64's results.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(unicycle_headers INTERFACE -ffp-contract=off)
endif()

# The real-time library: every template instantiated for float and double.
if(UNICYCLE_TEST_DOUBLE_ONLY)
  # A test build for double alone (the sanitizers): the library holds the double instantiations
  # and the few float uses of the tests instantiate what they need.
  add_library(unicycle src/instantiations_double.cpp src/instantiations_double_runs.cpp)
  target_compile_definitions(unicycle PUBLIC UNICYCLE_LIBRARY_DOUBLE_ONLY)
else()
  add_library(unicycle src/instantiations_double.cpp src/instantiations_double_runs.cpp src/instantiations_float.cpp
                       src/instantiations_float_runs.cpp)
endif()
add_library(unicycle::unicycle ALIAS unicycle)
# Extra options for the library's own translation units, after CMAKE_CXX_FLAGS (so that an -O
# here wins): the sanitizer build of the tests compiles its tests at -O0 and the library, where
# the simulations the tests run spend their time, at -O1.
set(UNICYCLE_LIBRARY_OPTIONS "" CACHE STRING "Extra compile options for the compiled library's sources")
if(UNICYCLE_LIBRARY_OPTIONS)
  target_compile_options(unicycle PRIVATE ${UNICYCLE_LIBRARY_OPTIONS})
endif()
set_target_properties(unicycle PROPERTIES EXPORT_NAME unicycle POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(unicycle PUBLIC unicycle_headers)
target_compile_definitions(unicycle INTERFACE UNICYCLE_EXTERN_TEMPLATES)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(unicycle PRIVATE -Wall -Wextra -Wpedantic)
endif()

if(UNICYCLE_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/unicycle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/unicycle/version.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/unicycle)
  install(TARGETS unicycle_headers unicycle EXPORT unicycleTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(UNICYCLE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/unicycle)
  install(EXPORT unicycleTargets NAMESPACE unicycle:: DESTINATION ${UNICYCLE_CMAKE_DIR})
  configure_package_config_file(cmake/unicycleConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/unicycleConfig.cmake INSTALL_DESTINATION ${UNICYCLE_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/unicycleConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/unicycleConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/unicycleConfigVersion.cmake
          DESTINATION ${UNICYCLE_CMAKE_DIR})
endif()

if(UNICYCLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UNICYCLE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(UNICYCLE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(UNICYCLE_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
