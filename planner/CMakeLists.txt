# furrow_planner: pure math. Eigen only; nothing here may include MuJoCo, urdfdom or any I/O library.
add_library(furrow_planner
  src/basis.cc
  src/trajectory.cc
  src/dmp.cc
  src/quaternion.cc
  src/generalize.cc
  src/methods/common.cc
  src/methods/conventional_1.cc
  src/methods/conventional_db.cc
  src/methods/proposed_2.cc
  src/methods/pastor2009_1.cc
  src/methods/interp_n.cc
  src/methods/promp.cc
  src/methods/contextual_dmp.cc
  src/methods/registry.cc
  src/metrics.cc
  src/stats.cc
)
add_library(furrow::planner ALIAS furrow_planner)
target_include_directories(furrow_planner PUBLIC include)
target_link_libraries(furrow_planner PUBLIC Eigen3::Eigen PRIVATE furrow_warnings)  # no mujoco here, ever
if(FURROW_INIT_WITH_NAN)
  target_compile_definitions(furrow_planner PUBLIC EIGEN_INITIALIZE_MATRICES_BY_NAN)
endif()
