# geometry: meshes (own STL/OBJ/PLY readers, assimp for the rest), solids, the collision
# world (FCL), scenes and task constraints.
dp_module(geometry
  DEPENDS core
  LIBS fcl PkgConfig::CCD assimp::assimp
  SOURCES
    mesh.cpp mesh_precheck.cpp mesh_precheck_gltf.cpp mesh_side_files.cpp mesh_read_common.cpp
    mesh_read_stl.cpp mesh_read_obj.cpp mesh_read_ply.cpp mesh_import.cpp mesh_wire.cpp
    mesh_load.cpp fcl_bvh.cpp solid.cpp inside_grid.cpp box_pieces.cpp triangle_pairs.cpp
    collision_world.cpp scene.cpp task_constraints.cpp)
