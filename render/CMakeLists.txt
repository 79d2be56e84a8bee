# settle_render_scene: draw lists, cameras, images. No GL, so it is tested without a context.
add_library(settle_render_scene
  src/scene/draw_list.cpp
  src/scene/camera.cpp
  src/scene/scene_builder.cpp
  src/scene/mesh_geometry.cpp
  src/scene/image.cpp
)
target_include_directories(settle_render_scene PUBLIC include)
target_link_libraries(settle_render_scene PUBLIC settle_core PRIVATE stb)
target_compile_options(settle_render_scene PRIVATE -Wall -Wextra)

# Shaders are embedded at build time (shaders/embed_shaders.cmake), so the binary runs from anywhere.
get_filename_component(SETTLE_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shaders" ABSOLUTE)
file(GLOB SETTLE_SHADERS CONFIGURE_DEPENDS ${SETTLE_SHADER_DIR}/*.vert ${SETTLE_SHADER_DIR}/*.geom
     ${SETTLE_SHADER_DIR}/*.frag)
set(SETTLE_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${SETTLE_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${SETTLE_SHADERS}" -DOUTPUT=${SETTLE_SHADERS_CPP}
          -P ${SETTLE_SHADER_DIR}/embed_shaders.cmake
  DEPENDS ${SETTLE_SHADERS} ${SETTLE_SHADER_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

# settle_render: the OpenGL 3.3 core renderer and its contexts (osmesa, glfw). GL functions are loaded at run time
# through the context's get-proc-address, so libGL itself is never linked.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 REQUIRED)
add_library(settle_render
  src/gl/gl_api.cpp
  src/gl/context.cpp
  src/gl/osmesa_context.cpp
  src/gl/glfw_context.cpp
  src/gl/renderer.cpp
  src/gl/offscreen.cpp
  src/gl/overlay.cpp
  src/gl/primitives.cpp
  ${SETTLE_SHADERS_CPP}
)
target_include_directories(settle_render PUBLIC include PRIVATE src/gl /usr/include/stb)
target_link_libraries(settle_render PUBLIC settle_render_scene PRIVATE PkgConfig::OSMESA glfw)
target_compile_options(settle_render PRIVATE -Wall -Wextra)
