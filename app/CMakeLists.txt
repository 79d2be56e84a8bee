# settle_physics: Bullet as an independent check of planned poses and grasps (settle validate, the placement benchmark).
# Debian's BulletConfig.cmake gives paths relative to BULLET_ROOT_DIR and lists libraries it does not ship
# (BulletInverseDynamics), so name the three we use.
find_package(Bullet REQUIRED)
# ODE (Debian's libode-dev, through pkg-config): a second judge of placements (physics/ode_check.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
add_library(settle_physics STATIC physics/bullet_shapes.cpp physics/bullet_area.cpp physics/coulomb_solver.cpp physics/bullet_check.cpp physics/bullet_grasp.cpp
            physics/forked_runs.cpp physics/ode_check.cpp)
target_include_directories(settle_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(settle_physics SYSTEM PUBLIC ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_link_libraries(settle_physics PUBLIC settle_core BulletDynamics BulletCollision LinearMath PRIVATE PkgConfig::ODE)
target_compile_options(settle_physics PRIVATE -Wall -Wextra)

add_executable(settle
  main.cpp
  commands/common.cpp
  commands/cli_checks.cpp
  commands/mesh_command.cpp
  commands/query_command.cpp
  commands/bench_command.cpp
  commands/snapshot_command.cpp
  commands/scene_content.cpp
  commands/bench_render.cpp
  commands/assets_command.cpp
  commands/validate_command.cpp
  commands/place_command.cpp
  commands/demo_report.cpp
  commands/grasp_command.cpp
  commands/grasp_pictures.cpp
  commands/gripper_command.cpp
  commands/placement_pictures.cpp
  commands/trace_pictures.cpp
  commands/trace_command.cpp
  commands/view_command.cpp
  viewer/trace_browser.cpp
  viewer/node_filter.cpp
  viewer/orbit_camera.cpp
  viewer/viewer_document.cpp
  viewer/planner_session.cpp
  viewer/planning_jobs.cpp
  viewer/picture_pick.cpp
  viewer/script_player.cpp
  viewer/widget_map.cpp
  viewer/viewer_actions.cpp
  viewer/viewer_help.cpp
  viewer/viewer_panel.cpp
  viewer/viewer_parameters.cpp
  viewer/viewer_app.cpp
  bench/bench_base.cpp
  bench/bench_place.cpp
  bench/bench_grasp.cpp
  bench/fcl_stepping.cpp
)
target_include_directories(settle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(settle PRIVATE settle_core settle_io settle_physics settle_render CLI11::CLI11 nlohmann_json::nlohmann_json fcl)
# the viewer: Dear ImGui (Debian's libimgui-dev: a static library with its GLFW and OpenGL 3 backends) over GLFW
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 3.3 REQUIRED)
target_link_libraries(settle PRIVATE PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
target_compile_definitions(settle PRIVATE SETTLE_VERSION="${PROJECT_VERSION}" SETTLE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_compile_options(settle PRIVATE -Wall -Wextra)

# --backend auto|cpu|cuda (commands/backend_choice.cpp); the CUDA backend where nvcc was found.
target_sources(settle PRIVATE commands/backend_choice.cpp)
if(TARGET settle_cuda)
  target_link_libraries(settle PRIVATE settle_cuda)
  target_compile_definitions(settle PRIVATE SETTLE_HAVE_CUDA)
endif()
