# Sources of the geometry module.
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_precheck.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_precheck_gltf.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_side_files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_read_common.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_read_stl.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_read_obj.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_read_ply.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_import.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_wire.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_load.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fcl_bvh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/inside_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/box_pieces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangle_pairs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/collision_world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/task_constraints.cpp)
