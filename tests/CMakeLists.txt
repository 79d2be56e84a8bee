find_package(GTest REQUIRED)
include(GoogleTest)

# Real test data lives beside the project (../shared/data); tests that need it skip when it is absent.
get_filename_component(SETTLE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# settle_add_test(NAME SOURCES... [LIBS ...] [LABELS ...])
function(settle_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    SETTLE_DATA_DIR="${SETTLE_DATA_DIR}"
    SETTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SETTLE_BINARY="$<TARGET_FILE:settle>")
  # one label each: gtest_discover_tests passes properties through a generated script that splits lists
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

settle_add_test(mesh_test SOURCES planner/mesh_test.cpp io/mesh_io_test.cpp LIBS settle_core settle_io LABELS unit)
settle_add_test(geometry_test SOURCES planner/trig_roots_test.cpp planner/primitives_test.cpp LIBS settle_core LABELS unit)
settle_add_test(base_test SOURCES planner/translate_test.cpp planner/rotate_test.cpp planner/contacts_test.cpp LIBS settle_core LABELS unit)
settle_add_test(rotate_dual_test SOURCES planner/rotate_dual_test.cpp LIBS settle_core LABELS unit)
settle_add_test(vertex_cone_test SOURCES planner/vertex_cone_test.cpp ../app/bench/fcl_stepping.cpp LIBS settle_core settle_io fcl LABELS unit)
target_include_directories(vertex_cone_test PRIVATE ${PROJECT_SOURCE_DIR}/app)
settle_add_test(placement_test SOURCES planner/placement_test.cpp LIBS settle_core LABELS unit)
settle_add_test(property_test SOURCES planner/property_test.cpp ../app/bench/fcl_stepping.cpp LIBS settle_core settle_io fcl LABELS property)
target_include_directories(property_test PRIVATE ${PROJECT_SOURCE_DIR}/app)
settle_add_test(cli_test SOURCES app/cli_test.cpp LIBS settle_core settle_io nlohmann_json::nlohmann_json LABELS cli)
settle_add_test(scene_test SOURCES io/scene_test.cpp LIBS settle_core settle_io LABELS unit)
settle_add_test(draw_list_test SOURCES render/draw_list_test.cpp LIBS settle_render_scene settle_io LABELS unit)
settle_add_test(render_test SOURCES render/golden_test.cpp render/snapshot_cli_test.cpp LIBS settle_render settle_io LABELS render)
settle_add_test(results_io_test SOURCES io/results_io_test.cpp LIBS settle_core settle_io LABELS unit)
settle_add_test(asset_shapes_test SOURCES planner/asset_shapes_test.cpp LIBS settle_core LABELS unit)
settle_add_test(grasp_test SOURCES planner/grasp_test.cpp LIBS settle_core LABELS unit)
settle_add_test(grasp_quality_test SOURCES planner/grasp_quality_test.cpp LIBS settle_core LABELS unit)
settle_add_test(bullet_check_test SOURCES app/bullet_check_test.cpp app/validate_cli_test.cpp LIBS settle_physics settle_core settle_io LABELS physics)
settle_add_test(gripper_test SOURCES planner/gripper_test.cpp LIBS settle_core LABELS unit)
settle_add_test(gripper_io_test SOURCES io/gripper_io_test.cpp LIBS settle_core settle_io LABELS unit)
settle_add_test(gripper_cli_test SOURCES app/gripper_cli_test.cpp LABELS cli)
# The CUDA backend against the CPU (label gpu: needs a device, skips without) and its no-device paths (label cli).
if(TARGET settle_cuda)
  settle_add_test(cuda_backend_test SOURCES cuda/cuda_backend_test.cpp ../app/bench/fcl_stepping.cpp LIBS settle_cuda settle_io fcl LABELS gpu)
  target_include_directories(cuda_backend_test PRIVATE ${PROJECT_SOURCE_DIR}/app)
  settle_add_test(cuda_absent_test SOURCES cuda/cuda_absent_test.cpp LIBS settle_cuda settle_io LABELS cli)
endif()

# Integration: every YCB object on every area, checked in Bullet (minutes; label integration)
settle_add_test(placement_integration_test SOURCES integration/placement_integration_test.cpp LIBS settle_physics settle_core settle_io LABELS integration)
settle_add_test(placement_rack_test SOURCES integration/placement_integration_test.cpp LIBS settle_physics settle_core settle_io LABELS slow)
target_compile_definitions(placement_rack_test PRIVATE SETTLE_INTEGRATION_RACK)
