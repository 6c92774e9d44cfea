add_executable(square_scenario square_scenario.cpp)
target_link_libraries(square_scenario PRIVATE unicycle::unicycle)
