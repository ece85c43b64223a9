#pragma once

#include <string>

#include <Eigen/Core>

#include "geometry/triangle_mesh.h"

namespace isoemp {

// A mesh file (STL, OBJ, DAE, and whatever else assimp reads) as one triangle mesh in the
// file's frame, node transforms applied, scaled per axis, with the colours of the file's own
// materials (none for assimp's default material). Throws Error naming the file.
//
// Collada (.dae, .zae) is read as RViz and MoveIt read it (rviz PR 1689 after issue 1045,
// geometric_shapes PR 52): assimp turns a Z_UP file to Y-up by a rotation in the root node's
// transform; that rotation is dropped, its scale (the <unit>) and translation are kept. So a
// mesh exported with Z up stands up in the URDF link frame. Other formats are as assimp
// gives them. Renderer and collision both load meshes here, so they agree.
TriangleMesh load_mesh_file(const std::string& path,
                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// True for the formats that follow the Collada rule above (by extension, any case).
bool is_collada_file(const std::string& path);

}  // namespace isoemp
