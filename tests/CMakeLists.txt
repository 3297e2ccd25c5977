include(${PROJECT_SOURCE_DIR}/cmake/FurrowTesting.cmake)
# one folder per area; each folder's CMakeLists.txt registers its own tests
set(FURROW_TEST_AREAS "planner;kinematics;sim;experiments" CACHE STRING "Test folders to build")
foreach(area ${FURROW_TEST_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
add_subdirectory(slurm)   # Slurm job array and GNU parallel scale-out (shell tests)
