# furrow_render: an episode's frames, contact sheet and video, and the index of a suite's renders.
file(GLOB FURROW_RENDER_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(furrow_render ${FURROW_RENDER_SOURCES})
target_include_directories(furrow_render PUBLIC include)
target_link_libraries(furrow_render PUBLIC furrow_episode PRIVATE furrow_warnings)
