#include "geometry/mesh_file.h"

#include <cctype>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "common/error.h"

namespace isoemp {
namespace {

// Every face and node index in range, every face with at least one index: what the
// post-processing steps take for granted.
void check_indices(const aiScene& scene, const std::string& path) {
  if (scene.mNumMeshes > 0 && !scene.mMeshes) throw Error(path + ": the mesh list is missing");
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices) ||
        (mesh->mNumFaces > 0 && !mesh->mFaces)) {
      throw Error(path + ": mesh " + std::to_string(m) + " is incomplete");
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices)
        throw Error(path + ": face " + std::to_string(f + 1) + " has no vertex");
      for (unsigned i = 0; i < face.mNumIndices; ++i) {
        if (face.mIndices[i] >= mesh->mNumVertices) {
          throw Error(path + ": face " + std::to_string(f + 1) + " refers to vertex " +
                      std::to_string(face.mIndices[i]) + " of " +
                      std::to_string(mesh->mNumVertices));
        }
      }
    }
  }
}

}  // namespace

TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale) {
  // Only the formats we document reach assimp: its readers of the others crash on malformed
  // files (found by fuzzing: the OFF reader reads out of bounds on a face line "3 0 1 2v").
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".stl" && extension != ".obj" && extension != ".dae" && extension != ".ply") {
    throw Error(path + ": not a supported mesh format (expected .stl, .obj, .dae or .ply)");
  }
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    // First only the import, then our check of what its
    // post-processing steps index: on a malformed file (e.g. an OFF face naming a vertex the
    // file does not have) those steps abort the process instead of failing.
    scene = importer.ReadFile(path, 0);
    if (scene && scene->mRootNode) check_indices(*scene, path);
    if (scene && scene->mRootNode) {
      scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                           aiProcess_JoinIdenticalVertices);
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // assimp's own exceptions, or an allocation it asked for
    throw Error(path + ": cannot read mesh (" + e.what() + ")");
  }
  if (!scene || !scene->mRootNode) {
    throw Error(path + ": cannot read mesh (" + importer.GetErrorString() + ")");
  }
  TriangleMesh out;
  std::function<void(const aiNode*, const Eigen::Matrix4f&, int)> visit =
      [&](const aiNode* node, const Eigen::Matrix4f& parent, int depth) {
        if (depth > 1000) throw Error(path + ": the node tree is deeper than 1000 levels");
        Eigen::Matrix4f local;
        const aiMatrix4x4& m = node->mTransformation;
        local << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2,
            m.d3, m.d4;
        const Eigen::Matrix4f world = parent * local;
        const Eigen::Matrix3f normal_matrix = world.topLeftCorner<3, 3>().inverse().transpose();
        for (unsigned k = 0; k < node->mNumMeshes; ++k) {
          if (node->mMeshes[k] >= scene->mNumMeshes)
            throw Error(path + ": a node refers to a mesh the file does not have");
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
            for (int i = 0; i < 3; ++i) {
              if (face.mIndices[i] >= mesh->mNumVertices)
                throw Error(path + ": a face refers to a vertex the mesh does not have");
              out.indices.push_back(base + face.mIndices[i]);
            }
          }
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c)
          visit(node->mChildren[c], world, depth + 1);
      };
  visit(scene->mRootNode, Eigen::Matrix4f::Identity(), 0);
  if (out.indices.empty()) throw Error(path + ": the mesh has no triangles");
  for (const Eigen::Vector3f& p : out.positions) {
    if (!p.allFinite()) throw Error(path + ": a vertex is not finite (or overflows once placed)");
  }
  return out;
}

}  // namespace isoemp
