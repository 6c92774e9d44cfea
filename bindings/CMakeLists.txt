find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)

pybind11_add_module(_core module.cpp real_robot.cpp)
target_link_libraries(_core PRIVATE unicycle::unicycle)
target_compile_definitions(_core PRIVATE UNICYCLE_VERSION_INFO="${PROJECT_VERSION}")
install(TARGETS _core LIBRARY DESTINATION unicycle)
