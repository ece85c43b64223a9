#pragma once

#include <string>

#include <Eigen/Core>

#include "geometry/triangle_mesh.h"

namespace isoemp {

// A mesh file (STL, OBJ, DAE, and whatever else assimp reads) as one triangle mesh in the
// file's frame, node transforms applied, scaled per axis. Throws Error naming the file.
TriangleMesh load_mesh_file(const std::string& path,
                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace isoemp
