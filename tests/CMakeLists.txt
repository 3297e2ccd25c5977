include(${PROJECT_SOURCE_DIR}/cmake/FurrowTesting.cmake)
# one folder per area; each folder's CMakeLists.txt registers its own tests
foreach(area planner kinematics sim experiments)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
