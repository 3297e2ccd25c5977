# kinematics tests: chain loading, FK, Jacobians, box QP, IK (furrow_kinematics only, no MuJoCo).
# Suites are named Kinematics*, so `ctest -R Kinematics` runs them all.
furrow_add_test(kinematics_chain_test SOURCES chain_test.cc LIBS furrow_kinematics)
furrow_add_test(kinematics_tiago_test SOURCES tiago_test.cc LIBS furrow_kinematics)
furrow_add_test(kinematics_ik_test SOURCES ik_test.cc LIBS furrow_kinematics)

# the library sources again, compiled with Eigen's runtime allocation check
file(GLOB FURROW_KINEMATICS_ALLOC_TEST_SOURCES
     ${PROJECT_SOURCE_DIR}/planner/kinematics/src/*.cc)
furrow_add_test(kinematics_alloc_test
                SOURCES alloc_test.cc ${FURROW_KINEMATICS_ALLOC_TEST_SOURCES}
                LIBS furrow_planner ${urdfdom_LIBRARIES})
target_include_directories(kinematics_alloc_test PRIVATE
                           ${PROJECT_SOURCE_DIR}/planner/kinematics/include)
target_include_directories(kinematics_alloc_test SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(kinematics_alloc_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(kinematics_alloc_test PRIVATE -UNDEBUG)  # the check is an eigen_assert
