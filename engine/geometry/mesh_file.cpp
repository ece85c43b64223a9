#include "geometry/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "common/error.h"

namespace isoemp {
namespace {

// The diffuse colour a material gives the surface, or false when it gives none of its own:
// assimp's stand-in material for files without one, or a black diffuse that only carries a
// texture (we draw no textures; black would hide the shading).
bool material_color(const aiMaterial* material, Eigen::Vector4f& out) {
  if (!material) return false;
  aiString name;
  if (material->Get(AI_MATKEY_NAME, name) == AI_SUCCESS &&
      std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME) {
    return false;
  }
  aiColor4D c;
  if (material->Get(AI_MATKEY_COLOR_DIFFUSE, c) != AI_SUCCESS) return false;
  if (c.r == 0.f && c.g == 0.f && c.b == 0.f &&
      material->GetTextureCount(aiTextureType_DIFFUSE) > 0) {
    return false;
  }
  // Exporters disagree on Collada's transparency convention; a fully clear material is
  // read as an inverted one, opaque.
  float opacity = 1.f;
  if (material->Get(AI_MATKEY_OPACITY, opacity) != AI_SUCCESS || !(opacity > 0.f)) opacity = 1.f;
  out = Eigen::Vector4f(c.r, c.g, c.b, std::min(opacity, 1.f));
  return true;
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// assimp keeps the Collada <unit> as a float (0.001 becomes 0.0010000000475); its decimal
// value, to float precision, makes a millimetre file land on the same floats as a metre one.
double decimal_unit(float unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", static_cast<double>(unit));
  return std::strtod(text, nullptr);
}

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

// assimp's PLY reader loops without end on a header it cannot read (found by fuzzing: an
// element count "/4" and no end_header), and allocates the element count's storage before
// reading it (found by fuzzing: 42949672953 vertices in a 198-byte file, 48 GB, which aborts
// an ASan build and can exhaust a real machine). The header must end, within 64 kB, and every
// element count must be a whole number no larger than the file's size in bytes: an element
// takes at least one byte, in ASCII and in binary.
void check_ply_header(const std::string& path) {
  std::error_code size_error;
  const std::uintmax_t file_size = std::filesystem::file_size(path, size_error);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t read = 0;
  bool first = true;
  while (std::getline(in, line)) {
    read += line.size() + 1;
    if (read > 65536) break;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (first && line != "ply") throw Error(path + ": not a PLY file (expected 'ply' first)");
    first = false;
    if (line == "end_header") return;
    std::istringstream words(line);
    std::string keyword, name, count;
    words >> keyword >> name >> count;
    if (keyword != "element") continue;
    if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos) {
      throw Error(path + ": PLY element '" + name + "': expected a whole count, got '" + count +
                  "'");
    }
    const std::string digits = count.substr(std::min(count.find_first_not_of('0'), count.size()));
    if (!size_error &&
        (digits.size() > 19 || (!digits.empty() && std::stoull(digits) > file_size))) {
      throw Error(path + ": PLY element '" + name + "': " + count + " of them cannot fit in a " +
                  std::to_string(file_size) + "-byte file");
    }
  }
  throw Error(path + ": PLY header without end_header in its first 64 kB");
}

// assimp's COLLADA reader loops, allocating until memory runs out, on an index list it cannot
// read, and reads past an array shorter than its accessor says (both found by fuzzing: a
// triangle list "<p>0 1//</p>"; a float_array of count 0 holding 9 values). Index lists (<p>,
// <v>, <vcount>) must hold whole numbers and white space only, an array as many values as its
// count, and an accessor no more than its array holds.
void check_collada_lists(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto fail = [&](std::size_t at, const std::string& what) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    throw Error(path + ":" + std::to_string(line) + ": COLLADA " + what);
  };
  // An attribute of the tag text, or "" when it has none.
  const auto attribute = [](const std::string& tag, const std::string& name) {
    const std::size_t at = tag.find(" " + name + "=\"");
    if (at == std::string::npos) return std::string();
    const std::size_t from = at + name.size() + 3;
    return tag.substr(from, tag.find('"', from) - from);
  };
  const auto whole = [](const std::string& v) {
    return !v.empty() && v.size() < 10 && v.find_first_not_of("0123456789") == std::string::npos;
  };
  std::map<std::string, long> array_counts;
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    std::size_t end = at + 1;
    while (end < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) {
      ++end;
    }
    const std::string name = text.substr(at + 1, end - at - 1);
    const std::size_t open = text.find('>', end);
    if (open == std::string::npos) break;
    const std::string tag = text.substr(at, open - at);
    const bool empty = text[open - 1] == '/';
    const std::size_t close = std::min(text.find('<', open + 1), text.size());
    const std::string content = empty ? "" : text.substr(open + 1, close - open - 1);
    if (name == "p" || name == "v" || name == "vcount") {
      const std::size_t bad = content.find_first_not_of("0123456789 \t\r\n");
      if (bad != std::string::npos) {
        fail(open + 1 + bad,
             "<" + name + "> index list: expected whole numbers, got '" + content[bad] + "'");
      }
    } else if (name.size() > 6 && name.compare(name.size() - 6, 6, "_array") == 0) {
      const std::string count = attribute(tag, "count");
      if (!whole(count)) fail(at, "<" + name + ">: expected a whole count, got '" + count + "'");
      std::istringstream values(content);
      long n = 0;
      for (std::string v; values >> v;) ++n;
      if (n != std::stol(count)) {
        fail(at, "<" + name + "> holds " + std::to_string(n) + " values, its count says " + count);
      }
      array_counts[attribute(tag, "id")] = n;
    } else if (name == "accessor") {
      const std::string count = attribute(tag, "count");
      const std::string stride = attribute(tag, "stride");
      if (!whole(count) || (!stride.empty() && !whole(stride))) {
        fail(at, "<accessor>: expected whole count and stride");
      }
      const std::string source = attribute(tag, "source");
      const auto it = array_counts.find(source.empty() ? "" : source.substr(1));
      const long needed = std::stol(count) * (stride.empty() ? 1 : std::stol(stride));
      if (it != array_counts.end() && needed > it->second) {
        fail(at, "<accessor> reads " + std::to_string(needed) + " values of '" + source +
                     "', which holds " + std::to_string(it->second));
      }
    }
  }
}

}  // namespace

bool is_collada_file(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".dae" || ext == ".zae";
}

TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale) {
  // Only the formats we document reach assimp: its readers of the others crash on malformed
  // files (found by fuzzing: the OFF reader reads out of bounds on a face line "3 0 1 2v").
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".stl" && extension != ".obj" && extension != ".dae" && extension != ".zae" &&
      extension != ".ply") {
    throw Error(path + ": not a supported mesh format (expected .stl, .obj, .dae, .zae or .ply)");
  }
  if (extension == ".ply") check_ply_header(path);
  if (extension == ".dae") check_collada_lists(path);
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
    std::string why = importer.GetErrorString();
    std::replace(why.begin(), why.end(), '\n', ' ');  // one line
    while (!why.empty() && why.back() == ' ') why.pop_back();
    throw Error(path + ": cannot read mesh (" + why + ")");
  }
  // The one Collada rule (see the header): the root keeps scale and translation only.
  // Transforms are composed in double, vertices rounded to float once.
  Eigen::Matrix4d root = to_eigen(scene->mRootNode->mTransformation);
  if (is_collada_file(path)) {
    aiVector3D s, t;
    aiQuaternion r;
    scene->mRootNode->mTransformation.Decompose(s, r, t);
    root.setIdentity();
    root.diagonal().head<3>() =
        Eigen::Vector3d(decimal_unit(s.x), decimal_unit(s.y), decimal_unit(s.z));
    root.topRightCorner<3, 1>() = Eigen::Vector3d(t.x, t.y, t.z);
  }
  TriangleMesh out;
  bool any_color = false;
  std::vector<Eigen::Vector4f> colors;  // per vertex, grey where a mesh has none
  std::function<void(const aiNode*, const Eigen::Matrix4d&, int)> visit =
      [&](const aiNode* node, const Eigen::Matrix4d& world, int depth) {
        if (depth > 1000) throw Error(path + ": the node tree is deeper than 1000 levels");
        const Eigen::Matrix3d normal_matrix = world.topLeftCorner<3, 3>().inverse().transpose();
        for (unsigned k = 0; k < node->mNumMeshes; ++k) {
          if (node->mMeshes[k] >= scene->mNumMeshes)
            throw Error(path + ": a node refers to a mesh the file does not have");
          const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
          Eigen::Vector4f color = TriangleMesh::kNeutralGrey;
          if (mesh->mMaterialIndex < scene->mNumMaterials &&
              material_color(scene->mMaterials[mesh->mMaterialIndex], color)) {
            any_color = true;
          }
          const auto base = static_cast<std::uint32_t>(out.positions.size());
          for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            const Eigen::Vector4d wp = world * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
            out.positions.push_back(wp.head<3>().cwiseProduct(scale).cast<float>());
            Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
            if (mesh->HasNormals())
              n = normal_matrix *
                  Eigen::Vector3d(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
            out.normals.push_back(n.cwiseQuotient(scale).normalized().cast<float>());
            colors.push_back(color);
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
        for (unsigned c = 0; c < node->mNumChildren; ++c) {
          visit(node->mChildren[c], world * to_eigen(node->mChildren[c]->mTransformation),
                depth + 1);
        }
      };
  visit(scene->mRootNode, root, 0);
  if (out.indices.empty()) throw Error(path + ": the mesh has no triangles");
  if (any_color) out.colors = std::move(colors);
  for (const Eigen::Vector3f& p : out.positions) {
    if (!p.allFinite()) throw Error(path + ": a vertex is not finite (or overflows once placed)");
  }
  return out;
}

}  // namespace isoemp
