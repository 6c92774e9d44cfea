find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 3.0 CONFIG REQUIRED)

# No link-time optimisation for the module (pybind11_add_module adds it unless this is set): its
# calls go into the compiled library, which is built without it, and in a fresh build the
# optimising link ran last, after every other target (docs/performance.md).
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()

pybind11_add_module(_core module.cpp
  bind_common.cpp bind_so2.cpp bind_estimator.cpp bind_tracker.cpp bind_plant.cpp bind_reference.cpp
  bind_simulation.cpp bind_limits.cpp bind_baselines.cpp bind_behaviours.cpp bind_controller.cpp bind_controller_state.cpp bind_controller_bank.cpp bind_sampled_simulation.cpp
  bind_batch.cpp bind_trajectory.cpp bind_yaw_rate_filter.cpp)
target_link_libraries(_core PRIVATE unicycle::unicycle)
target_compile_definitions(_core PRIVATE UNICYCLE_VERSION_INFO="${PROJECT_VERSION}")
install(TARGETS _core LIBRARY DESTINATION unicycle COMPONENT python)
# The binding files are one per header for the reader; the compiler gets them as three unity
# translation units of up to eight files, since every file instantiates the same pybind11 and
# Eigen machinery and the library's inline members again (four units of five took 165 s of CPU
# in a fresh build against 135 s).
set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
