# furrow_io: file formats (CSV, YAML, JSON, demonstrations, plans), processes, safe paths, gnuplot.
file(GLOB FURROW_IO_SOURCES CONFIGURE_DEPENDS src/*.cc)
add_library(furrow_io ${FURROW_IO_SOURCES})
target_include_directories(furrow_io PUBLIC include)
target_link_libraries(furrow_io PUBLIC furrow_sim furrow_planner nlohmann_json::nlohmann_json yaml-cpp
                      PRIVATE furrow_warnings OpenSSL::Crypto)
target_compile_definitions(furrow_io PUBLIC FURROW_MODEL_DIR="${FURROW_MODEL_DIR}")
