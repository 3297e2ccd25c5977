# furrow_sim: everything that touches MuJoCo (and OSMesa for rendering).
file(GLOB FURROW_SIM_SOURCES CONFIGURE_DEPENDS src/*.cc src/goals/*.cc)
if(FURROW_SIM_SOURCES)
  add_library(furrow_sim ${FURROW_SIM_SOURCES})
  target_include_directories(furrow_sim PUBLIC include)
  target_link_libraries(furrow_sim PUBLIC furrow_kinematics furrow_planner mujoco::mujoco
                        PRIVATE PkgConfig::OSMESA PNG::PNG Threads::Threads furrow_warnings)
  target_compile_definitions(furrow_sim PUBLIC FURROW_MODEL_DIR="${FURROW_MODEL_DIR}")
else()
  add_library(furrow_sim INTERFACE)
  target_include_directories(furrow_sim INTERFACE include)
  target_link_libraries(furrow_sim INTERFACE furrow_kinematics furrow_planner mujoco::mujoco)
endif()
add_library(furrow::sim ALIAS furrow_sim)
