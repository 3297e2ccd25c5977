# furrow_episode: one episode planned, executed and judged (EpisodeRunner), and its row.
file(GLOB FURROW_EPISODE_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(furrow_episode ${FURROW_EPISODE_SOURCES})
target_include_directories(furrow_episode PUBLIC include)
target_link_libraries(furrow_episode PUBLIC furrow_io PRIVATE furrow_warnings)
