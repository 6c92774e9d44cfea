add_executable(square_scenario square_scenario.cpp)
target_link_libraries(square_scenario PRIVATE unicycle::unicycle)
# The guide's real-time loop (docs/guide/realtime-loop.md includes it); its test runs it.
add_executable(realtime_loop realtime_loop.cpp)
target_link_libraries(realtime_loop PRIVATE unicycle::unicycle)
if(UNICYCLE_BUILD_TESTS)
  add_test(NAME guide_realtime_loop COMMAND realtime_loop)
endif()
