# settle_core: geometry, kd-trees, base algorithms, planners. No GL, no ImGui, no CUDA runtime.
find_package(Qhull REQUIRED CONFIG)  # Qhull::qhull_r, the reentrant C library (grasp quality)
add_library(settle_core
  src/mesh.cpp
  src/kdtree.cpp
  src/cpu_backend.cpp
  src/mesh_data.cpp
  src/backend_common.cpp
  src/shapes.cpp
  src/stability.cpp
  src/area_faces.cpp
  src/contact_normals.cpp
  src/static_equilibrium.cpp
  src/initial_poses.cpp
  src/placement_planner.cpp
  src/placement_ranking.cpp
  src/simplify.cpp
  src/trace.cpp
  src/asset_shapes.cpp
  src/grasp_quality.cpp
  src/grasp_approach.cpp
  src/grasp_planner.cpp
  src/back_contacts.cpp
  src/hand_motion.cpp
  src/grouped_queries.cpp
  src/mesh_intersection.cpp
  src/self_collision.cpp
)
target_include_directories(settle_core PUBLIC include)
target_link_libraries(settle_core PUBLIC Eigen3::Eigen TBB::tbb PRIVATE meshoptimizer::meshoptimizer)
# -fno-math-errno: a square root compiles to one instruction, without the branch that would set errno for a negative
# argument (nothing here reads errno; results are unchanged): the rotation search takes square roots in its inner
# loops, 2.6% fewer instructions on W0 of `settle bench base` and 3.2% on `bench grasp`'s finger closing.
target_compile_options(settle_core PRIVATE -Wall -Wextra -fno-math-errno)
target_link_libraries(settle_core PRIVATE Qhull::qhull_r)

# settle_io: files in and out (meshes through assimp, JSON).
add_library(settle_io
  src/io/mesh_io.cpp
  src/io/atomic_write.cpp
  src/io/scene.cpp
  src/io/results_io.cpp
  src/io/grasps_io.cpp
)
target_link_libraries(settle_io PUBLIC settle_core PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
target_link_libraries(settle_io PUBLIC nlohmann_json::nlohmann_json)  # results_io.h uses nlohmann/json_fwd.hpp
target_compile_options(settle_io PRIVATE -Wall -Wextra)

# Grippers: the model and the project's own hand in settle_core; URDF (urdfdom) and hand files in settle_io.
find_package(urdfdom REQUIRED)
target_sources(settle_core PRIVATE src/gripper.cpp src/asset_gripper.cpp)
target_sources(settle_io PRIVATE src/io/gripper_io.cpp src/io/hand_io.cpp)
target_link_libraries(settle_io PRIVATE urdfdom::urdfdom_model)
