# furrow_sim tests: engine handlers and loading, the Tiago model against its URDF, the task
# scenes, the executor and the tasks' goals, and the OSMesa smoke render.
furrow_add_test(sim_engine_test SOURCES engine_test.cc LIBS furrow_sim)
furrow_add_test(sim_tiago_model_test SOURCES tiago_model_test.cc LIBS furrow_sim ${urdfdom_LIBRARIES})
target_include_directories(sim_tiago_model_test SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
furrow_add_test(sim_scenes_test SOURCES scenes_test.cc LIBS furrow_sim)
furrow_add_test(sim_render_test SOURCES render_test.cc LIBS furrow_sim)
furrow_add_test(sim_kinematics_agreement_test SOURCES kinematics_agreement_test.cc LIBS furrow_sim furrow_kinematics)
furrow_add_test(sim_executor_test SOURCES executor_test.cc LIBS furrow_experiments)
furrow_add_test(sim_goals_test SOURCES goals_test.cc LIBS furrow_experiments)
furrow_add_test(sim_plant_test SOURCES plant_test.cc LIBS furrow_experiments)
furrow_add_test(sim_episode_render_test SOURCES episode_render_test.cc LIBS furrow_sim Threads::Threads)
furrow_add_test(sim_contacts_test SOURCES contacts_test.cc LIBS furrow_sim)
furrow_add_test(sim_collision_test SOURCES collision_test.cc LIBS furrow_experiments)
