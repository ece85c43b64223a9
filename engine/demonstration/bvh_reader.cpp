#include "demonstration/bvh_reader.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <string>

#include <assimp/anim.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "common/error.h"
#include "demonstration/marker_selection.h"

namespace isoemp {
namespace {

constexpr const char* kAssumedUnits = "cm";

// Owns the importer that owns the scene.
struct Bvh {
  std::unique_ptr<Assimp::Importer> importer;
  const aiScene* scene = nullptr;
  const aiAnimation* animation = nullptr;
  std::vector<const aiNode*> joints;  // depth first, as in the file
  std::map<const aiNode*, const aiNodeAnim*> channels;
  int frames = 0;
  double rate = 0;
};

// The MOTION header's frame count, before assimp sees it: assimp reads "Frames: -90" as
// about 4e9 frames and works for seconds (minutes under ASan) before it fails on the memory
// (found by fuzzing). The count must be a whole number, and the file must hold a line of
// values for each frame. Tokens split on whitespace, as assimp's reader splits them.
void check_motion_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at = 0;
  long line = 1;
  const auto next = [&](std::string& token) {
    for (; at < text.size() && std::isspace(static_cast<unsigned char>(text[at])); ++at) {
      if (text[at] == '\n') ++line;
    }
    const size_t begin = at;
    while (at < text.size() && !std::isspace(static_cast<unsigned char>(text[at]))) ++at;
    token = text.substr(begin, at - begin);
    return !token.empty();
  };
  std::string token;
  while (next(token) && token != "MOTION") {
  }
  std::string count, frame, time, value;
  if (!next(token) || token != "Frames:") return;  // assimp names what is missing
  const long count_line = line;
  next(count);
  if (count.empty() || count.size() > 9 ||
      count.find_first_not_of("0123456789") != std::string::npos) {
    throw Error(path + ":" + std::to_string(count_line) +
                ": BVH 'Frames:' expects a whole count, got '" + count + "'");
  }
  if (!next(frame) || frame != "Frame" || !next(time) || time != "Time:" || !next(value)) return;
  const long frames = std::stol(count);
  long lines = 0;  // lines holding values after the frame time's
  for (size_t end = text.find('\n', at); end != std::string::npos && lines < frames;
       end = text.find('\n', end + 1)) {
    const size_t from = end + 1, to = std::min(text.find('\n', from), text.size());
    if (text.find_first_not_of(" \t\r", from) < to) ++lines;
  }
  if (lines < frames) {
    throw Error(path + ":" + std::to_string(count_line) + ": BVH 'Frames: " + count +
                "', but the file holds " + std::to_string(lines) + " lines of frame values");
  }
}

Bvh load(const std::string& path) {
  if (!std::ifstream(path)) throw Error(path + ": cannot open BVH file");
  check_motion_header(path);
  Bvh b;
  b.importer = std::make_unique<Assimp::Importer>();
  b.scene = b.importer->ReadFile(path, 0);
  if (!b.scene || !b.scene->mRootNode) {
    std::string why = b.importer->GetErrorString();
    for (char& c : why) c = c == '\n' ? ' ' : c;
    throw Error(path + ": not a readable BVH file (" + why + ")");
  }
  if (b.scene->mNumAnimations < 1) throw Error(path + ": the file holds no motion");
  b.animation = b.scene->mAnimations[0];
  std::function<void(const aiNode*)> walk = [&](const aiNode* n) {
    b.joints.push_back(n);
    for (unsigned i = 0; i < n->mNumChildren; ++i) walk(n->mChildren[i]);
  };
  walk(b.scene->mRootNode);
  for (unsigned c = 0; c < b.animation->mNumChannels; ++c) {
    const aiNodeAnim* ch = b.animation->mChannels[c];
    const aiNode* node = b.scene->mRootNode->FindNode(ch->mNodeName);
    if (node) b.channels[node] = ch;
    b.frames = std::max<int>(b.frames, std::max(ch->mNumPositionKeys, ch->mNumRotationKeys));
  }
  b.rate = b.animation->mTicksPerSecond;
  if (!(b.rate > 0) || b.frames < 1) {
    throw Error(path + ": the motion has no frames or no frame time");
  }
  return b;
}

std::vector<std::string> names(const Bvh& b) {
  std::vector<std::string> out;
  for (const aiNode* n : b.joints) out.push_back(n->mName.C_Str());
  return out;
}

// The node's transform in its parent at `frame`: channels where it has them (a channel with
// a single key holds it for every frame), else its rest transform.
Eigen::Isometry3d local(const Bvh& b, const aiNode* n, int frame) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  auto it = b.channels.find(n);
  if (it == b.channels.end()) {
    const aiMatrix4x4& m = n->mTransformation;
    Eigen::Matrix4d M;
    M << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
        m.d4;
    T.matrix() = M;
    return T;
  }
  const aiNodeAnim* ch = it->second;
  if (ch->mNumPositionKeys > 0) {
    const aiVector3D& p =
        ch->mPositionKeys[std::min<unsigned>(frame, ch->mNumPositionKeys - 1)].mValue;
    T.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  }
  if (ch->mNumRotationKeys > 0) {
    const aiQuaternion& q =
        ch->mRotationKeys[std::min<unsigned>(frame, ch->mNumRotationKeys - 1)].mValue;
    T.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  }
  return T;
}

}  // namespace

CaptureInfo read_bvh_info(const std::string& path) {
  const Bvh b = load(path);
  CaptureInfo info;
  info.source = path;
  info.format = "bvh";
  info.units = kAssumedUnits;
  info.rate = b.rate;
  info.frames = b.frames;
  info.points = names(b);
  for (const aiNode* n : b.joints) {
    const auto parent = std::find(b.joints.begin(), b.joints.end(), n->mParent);
    info.parents.push_back(parent == b.joints.end() ? -1
                                                    : static_cast<int>(parent - b.joints.begin()));
  }
  info.note = "BVH states no unit: cm assumed";
  return info;
}

CaptureTrack read_bvh_track(const std::string& path, const std::string& joint) {
  const Bvh b = load(path);
  const std::vector<std::string> all = names(b);
  if (joint.empty()) {
    throw Error(path + ": choose a joint (the file has: " + label_list(all) + ")");
  }
  const aiNode* node = nullptr;
  for (const aiNode* n : b.joints) {
    if (!node && joint == n->mName.C_Str()) node = n;
  }
  if (!node)
    throw Error(path + ": no joint '" + joint + "' (the file has: " + label_list(all) + ")");
  std::vector<const aiNode*> chain;  // root first
  for (const aiNode* n = node; n; n = n->mParent) chain.insert(chain.begin(), n);

  const int T = b.frames;
  CaptureTrack track = CaptureTrack::uniform(path, "bvh", kAssumedUnits, b.rate, T);
  for (int f = 0; f < T; ++f) {
    Eigen::Isometry3d W = Eigen::Isometry3d::Identity();
    for (const aiNode* n : chain) W = W * local(b, n, f);
    track.position.row(f) = W.translation().transpose();
    track.orientation.emplace_back(W.linear());
  }
  return track;
}

}  // namespace isoemp
