#include "geometry/mesh_file.h"

#include <functional>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "common/error.h"

namespace isoemp {

TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) {
    throw Error(path + ": cannot read mesh (" + importer.GetErrorString() + ")");
  }
  TriangleMesh out;
  std::function<void(const aiNode*, const Eigen::Matrix4f&)> visit =
      [&](const aiNode* node, const Eigen::Matrix4f& parent) {
        Eigen::Matrix4f local;
        const aiMatrix4x4& m = node->mTransformation;
        local << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2,
            m.d3, m.d4;
        const Eigen::Matrix4f world = parent * local;
        const Eigen::Matrix3f normal_matrix = world.topLeftCorner<3, 3>().inverse().transpose();
        for (unsigned k = 0; k < node->mNumMeshes; ++k) {
          const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
          const auto base = static_cast<std::uint32_t>(out.positions.size());
          for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            const Eigen::Vector4f wp = world * Eigen::Vector4f(p.x, p.y, p.z, 1.f);
            out.positions.push_back(wp.head<3>().cwiseProduct(scale.cast<float>()));
            Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
            if (mesh->HasNormals())
              n = normal_matrix *
                  Eigen::Vector3f(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
            out.normals.push_back(n.cwiseQuotient(scale.cast<float>()).normalized());
          }
          for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines
            for (int i = 0; i < 3; ++i) out.indices.push_back(base + face.mIndices[i]);
          }
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], world);
      };
  visit(scene->mRootNode, Eigen::Matrix4f::Identity());
  if (out.indices.empty()) throw Error(path + ": the mesh has no triangles");
  return out;
}

}  // namespace isoemp
