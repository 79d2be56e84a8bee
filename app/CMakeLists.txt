add_executable(settle
  main.cpp
  commands/common.cpp
  commands/mesh_command.cpp
  commands/query_command.cpp
  commands/bench_command.cpp
  commands/snapshot_command.cpp
  bench/bench_base.cpp
  bench/fcl_stepping.cpp
)
target_include_directories(settle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(settle PRIVATE settle_core settle_io settle_render CLI11::CLI11 nlohmann_json::nlohmann_json fcl)
target_compile_definitions(settle PRIVATE SETTLE_VERSION="${PROJECT_VERSION}")
target_compile_options(settle PRIVATE -Wall -Wextra)
