# GoogleTest: the installed package, or built here from its sources (UNICYCLE_GTEST_SOURCE_DIR,
# e.g. Debian's /usr/src/googletest) for a target whose libraries are not installed (a cross
# build).
set(UNICYCLE_GTEST_SOURCE_DIR "" CACHE PATH "Build GoogleTest from these sources instead of finding it")
if(UNICYCLE_GTEST_SOURCE_DIR)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(${UNICYCLE_GTEST_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  if(NOT TARGET GTest::gtest)  # googletest 1.11 and later name them itself
    add_library(GTest::gtest ALIAS gtest)
    add_library(GTest::gtest_main ALIAS gtest_main)
  endif()
else()
  find_package(GTest REQUIRED)
endif()

add_executable(unicycle_tests
  cpp/test_so2.cpp
  cpp/test_estimator.cpp
  cpp/test_tracker.cpp
  cpp/test_plant_reference.cpp
  cpp/test_scenarios.cpp
  cpp/test_instantiation.cpp
  cpp/test_controller.cpp
  cpp/test_batch.cpp
  cpp/test_baselines.cpp
  cpp/test_reliability.cpp
  cpp/test_controller_bank.cpp
  cpp/test_trajectory.cpp
  cpp/test_extended.cpp
  cpp/test_direction.cpp
  cpp/test_route.cpp
  cpp/test_progress.cpp
  cpp/test_traction.cpp
  cpp/test_problem.cpp)
target_link_libraries(unicycle_tests PRIVATE unicycle::unicycle GTest::gtest GTest::gtest_main)
# Four test files per translation unit: each unit parses GoogleTest, Eigen and the library once,
# which was most of a small test file's compile time.
set_target_properties(unicycle_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(unicycle_tests PRIVATE -Wall -Wextra
    # GCC 12 reports Eigen's 2-float packet loads as out of bounds (a known false positive).
    -Wno-array-bounds)
endif()
target_compile_definitions(unicycle_tests PRIVATE
  UNICYCLE_SCENARIO_CLAIMS="${CMAKE_CURRENT_SOURCE_DIR}/scenario_claims.txt")
if(UNICYCLE_TEST_DOUBLE_ONLY)
  target_compile_definitions(unicycle_tests PRIVATE UNICYCLE_TEST_DOUBLE_ONLY)
endif()
include(GoogleTest)
gtest_discover_tests(unicycle_tests DISCOVERY_TIMEOUT 60)

# The installed package, consumed by a project outside this tree with find_package.
if(UNICYCLE_INSTALL)
  add_test(NAME installed_package_consumer
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
      -DGENERATOR=${CMAKE_GENERATOR}
      -DCONFIG=$<CONFIG>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check.cmake)
endif()

# The headers as firmware compiles them (-fno-exceptions -fno-rtti, the geometric law alone, the
# compact exponential): the handler instead of a throw. The library's compiled instantiations
# have exceptions and the baselines, so this program uses the headers alone. Not in the
# sanitizer build, which re-checks the main suite's memory.
if(NOT UNICYCLE_SANITIZE)
  add_executable(unicycle_no_exceptions_tests cpp/test_no_exceptions.cpp)
  target_link_libraries(unicycle_no_exceptions_tests PRIVATE unicycle::headers GTest::gtest GTest::gtest_main)
  target_compile_options(unicycle_no_exceptions_tests PRIVATE -fno-exceptions -fno-rtti)
  target_compile_definitions(unicycle_no_exceptions_tests PRIVATE UNICYCLE_NO_BASELINES UNICYCLE_COMPACT_EXPONENTIAL)
  gtest_discover_tests(unicycle_no_exceptions_tests DISCOVERY_TIMEOUT 60)
endif()

# Allocation counting replaces the global allocation functions: a binary of its own.
add_executable(unicycle_allocation_tests cpp/test_allocation.cpp)
target_link_libraries(unicycle_allocation_tests PRIVATE unicycle::unicycle GTest::gtest GTest::gtest_main)
gtest_discover_tests(unicycle_allocation_tests DISCOVERY_TIMEOUT 60)

# The test programs' own code at -O1 in Release (the library they link stays at -O3): the
# simulations the tests run spend their time in the library's instantiations. -O1 compiles the
# four test units in 222 s of CPU against 286 s at -O2, and the suite runs in the same seconds;
# -O0 takes 166 s but the fine RK4 reference of the actuator test then runs for 42 s.
set(UNICYCLE_TEST_OPTIONS "-O1" CACHE STRING "Compile options for the GoogleTest programs' own code in Release")
foreach(target unicycle_tests unicycle_allocation_tests)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:${UNICYCLE_TEST_OPTIONS}>)
endforeach()
if(TARGET unicycle_no_exceptions_tests)
  target_compile_options(unicycle_no_exceptions_tests PRIVATE $<$<CONFIG:Release>:${UNICYCLE_TEST_OPTIONS}>)
endif()
