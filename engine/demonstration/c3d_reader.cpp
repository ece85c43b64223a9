#include "demonstration/c3d_reader.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "common/error.h"
#include "demonstration/marker_selection.h"

namespace isoemp {
namespace {

enum class Processor { kIntel = 84, kDec = 85, kMips = 86 };

// The file's bytes with reads that check every offset against the length.
class Bytes {
 public:
  Bytes(std::string data, std::string file) : data_(std::move(data)), file_(std::move(file)) {}

  size_t size() const { return data_.size(); }
  const std::string& file() const { return file_; }
  void set_processor(Processor p) { processor_ = p; }
  Processor processor() const { return processor_; }

  [[noreturn]] void fail(size_t offset, const std::string& what) const {
    throw Error(file_ + ": byte " + std::to_string(offset) + ": " + what);
  }
  void need(size_t offset, size_t n, const std::string& what) const {
    if (offset > size() || n > size() - offset) {
      fail(offset, "truncated " + what + " (needs " + std::to_string(n) + " bytes, the file has " +
                       std::to_string(size()) + ")");
    }
  }
  uint8_t u8(size_t o, const char* what) const {
    need(o, 1, what);
    return static_cast<uint8_t>(data_[o]);
  }
  uint16_t u16(size_t o, const char* what) const {
    need(o, 2, what);
    const uint16_t a = static_cast<uint8_t>(data_[o]), b = static_cast<uint8_t>(data_[o + 1]);
    return processor_ == Processor::kMips ? static_cast<uint16_t>(a << 8 | b)
                                          : static_cast<uint16_t>(b << 8 | a);
  }
  int16_t i16(size_t o, const char* what) const { return static_cast<int16_t>(u16(o, what)); }
  float f32(size_t o, const char* what) const {
    need(o, 4, what);
    uint32_t b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<uint8_t>(data_[o + i]);
    uint32_t bits = 0;
    switch (processor_) {
      case Processor::kIntel:
        bits = b[3] << 24 | b[2] << 16 | b[1] << 8 | b[0];
        break;
      case Processor::kMips:
        bits = b[0] << 24 | b[1] << 16 | b[2] << 8 | b[3];
        break;
      case Processor::kDec: {
        // VAX F-float: the high 16-bit word first; hidden bit 0.1f with bias 128, so the
        // word-swapped bits read as IEEE are 4 times the value.
        bits = b[1] << 24 | b[0] << 16 | b[3] << 8 | b[2];
        if ((bits & 0x7f800000u) == 0) return 0.0f;
        float f;
        std::memcpy(&f, &bits, 4);
        return f / 4.0f;
      }
    }
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  std::string text(size_t o, size_t n, const char* what) const {
    need(o, n, what);
    return data_.substr(o, n);
  }

 private:
  std::string data_;
  std::string file_;
  Processor processor_ = Processor::kIntel;
};

struct Parameter {
  int group = 0;
  int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  size_t data = 0;  // offset of the values in the file
  size_t offset = 0;
  size_t count() const {
    size_t n = 1;
    for (int d : dims) n *= static_cast<size_t>(d);
    return n;
  }
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  std::string out = s.substr(a, b - a + 1);
  // Writers pad with NULs as well as spaces.
  const auto nul = out.find('\0');
  return nul == std::string::npos ? out : trim(out.substr(0, nul));
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// The parsed header and parameters: enough to find any sample.
struct C3d {
  std::string file;
  Processor processor = Processor::kIntel;
  int points = 0;
  int analog_words = 0;  // analog values per 3D frame
  int first_frame = 1;
  long frames = 0;
  float scale = 1;
  double rate = 0;
  size_t data = 0;
  std::string units;
  std::vector<std::string> labels;

  bool is_float() const { return scale < 0; }
  size_t word() const { return is_float() ? 4 : 2; }
  size_t frame_bytes() const { return (4 * static_cast<size_t>(points) + analog_words) * word(); }
};

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open C3D file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

C3d parse(Bytes& b) {
  C3d c;
  c.file = b.file();
  if (b.size() < 512) b.need(0, 512, "header");
  const int param_block = b.u8(0, "header");
  if (b.u8(1, "header") != 0x50) {
    b.fail(1, "not a C3D file (expected the key byte 80, got " + std::to_string(b.u8(1, "header")) +
                  ")");
  }
  if (param_block < 2) b.fail(0, "parameter section at block " + std::to_string(param_block));
  const size_t param = static_cast<size_t>(param_block - 1) * 512;
  b.need(param, 4, "parameter header");
  const int blocks = b.u8(param + 2, "parameter header");
  const int processor = b.u8(param + 3, "parameter header");
  if (processor < 84 || processor > 86) {
    b.fail(param + 3, "unknown processor type " + std::to_string(processor) +
                          " (expected 84 Intel, 85 DEC or 86 SGI/MIPS)");
  }
  b.set_processor(static_cast<Processor>(processor));
  c.processor = static_cast<Processor>(processor);

  c.points = b.u16(2, "header");
  c.analog_words = b.u16(4, "header");
  c.first_frame = b.u16(6, "header");
  const int last_frame = b.u16(8, "header");
  c.scale = b.f32(12, "header");
  const int data_block = b.u16(16, "header");
  c.rate = b.f32(20, "header");

  // Parameters: groups (negative id) and parameters (positive id of their group).
  const size_t param_end = param + static_cast<size_t>(std::max(blocks, 1)) * 512;
  b.need(param, param_end - param, "parameter section");
  std::map<int, std::string> groups;
  std::map<std::pair<int, std::string>, Parameter> params;
  size_t pos = param + 4;
  while (pos + 2 <= param_end) {
    const int nchar = std::abs(static_cast<int8_t>(b.u8(pos, "parameter")));
    const int id = static_cast<int8_t>(b.u8(pos + 1, "parameter"));
    if (nchar == 0 || id == 0) break;
    const std::string name = upper(b.text(pos + 2, nchar, "parameter name"));
    size_t q = pos + 2 + nchar;
    if (q + 2 > param_end) b.fail(q, "parameter '" + name + "' runs past the parameter section");
    const uint16_t next_offset = b.u16(q, "parameter");
    const size_t next = q + next_offset;
    q += 2;
    if (id < 0) {
      groups[-id] = name;
    } else {
      Parameter p;
      p.offset = pos;
      p.group = id;
      p.type = static_cast<int8_t>(b.u8(q, "parameter type"));
      if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4) {
        b.fail(q, "parameter '" + name + "' has data type " + std::to_string(p.type) +
                      " (expected -1, 1, 2 or 4)");
      }
      const int ndim = b.u8(q + 1, "parameter dimensions");
      for (int d = 0; d < ndim; ++d) p.dims.push_back(b.u8(q + 2 + d, "parameter dimensions"));
      p.data = q + 2 + ndim;
      const size_t bytes = p.count() * std::abs(p.type);
      if (p.data > param_end || bytes > param_end - p.data) {
        b.fail(p.data, "parameter '" + name + "' (" + std::to_string(bytes) +
                           " bytes) runs past the parameter section, which ends at byte " +
                           std::to_string(param_end));
      }
      params[{id, name}] = p;
    }
    if (next_offset == 0) break;
    if (next <= pos) b.fail(q - 2, "parameter offset does not advance");
    pos = next;
  }
  int point_group = 0;
  for (const auto& [id, name] : groups) {
    if (name == "POINT") point_group = id;
  }
  auto find = [&](const std::string& name) -> const Parameter* {
    auto it = params.find({point_group, name});
    return point_group == 0 || it == params.end() ? nullptr : &it->second;
  };
  auto number = [&](const Parameter& p) -> double {
    if (p.count() < 1 || p.type == -1) b.fail(p.offset, "parameter is not a number");
    if (p.type == 4) return b.f32(p.data, "parameter");
    if (p.type == 2) return b.i16(p.data, "parameter");
    return b.u8(p.data, "parameter");
  };
  auto strings = [&](const Parameter& p) {
    std::vector<std::string> out;
    if (p.type != -1) b.fail(p.offset, "parameter is not text");
    if (p.dims.empty()) return out;
    const size_t length = p.dims[0];
    const size_t count = p.dims.size() > 1 ? p.count() / std::max<size_t>(length, 1) : 1;
    for (size_t i = 0; i < count; ++i) {
      out.push_back(trim(b.text(p.data + i * length, length, "parameter text")));
    }
    return out;
  };

  if (const Parameter* p = find("SCALE")) c.scale = static_cast<float>(number(*p));
  if (const Parameter* p = find("RATE")) c.rate = number(*p);
  if (const Parameter* p = find("UNITS")) {
    const auto u = strings(*p);
    c.units = u.empty() ? "" : u[0];
  }
  if (c.units.empty()) c.units = "mm";  // the C3D default
  // More than 255 labels continue in LABELS2, LABELS3, ...
  if (const Parameter* p = find("LABELS")) c.labels = strings(*p);
  for (int k = 2; const Parameter* p = find("LABELS" + std::to_string(k)); ++k) {
    const auto more = strings(*p);
    c.labels.insert(c.labels.end(), more.begin(), more.end());
  }
  c.labels.resize(c.points);  // labels beyond the points, or points without labels
  for (int i = 0; i < c.points; ++i) {
    if (c.labels[i].empty()) c.labels[i] = "point" + std::to_string(i + 1);
  }

  c.frames = last_frame >= c.first_frame ? last_frame - c.first_frame + 1 : 0;
  if (const Parameter* p = find("FRAMES")) {
    // Header frame numbers stop at 65535; POINT:FRAMES (int16 read unsigned, or float) goes on.
    const long more = p->type == 2 ? static_cast<long>(b.u16(p->data, "parameter"))
                                   : static_cast<long>(number(*p));
    if (more > c.frames) c.frames = more;
  }
  if (!(c.rate > 0) || !std::isfinite(c.rate)) {
    b.fail(20, "frame rate " + std::to_string(c.rate) + " (expected a positive number)");
  }
  if (!std::isfinite(c.scale) || c.scale == 0) b.fail(12, "point scale must be non-zero");
  if (c.points == 0) b.fail(2, "the file holds no 3D points");
  if (c.frames == 0) b.fail(8, "the file holds no frames");
  if (data_block < 1) b.fail(16, "data section at block 0");
  c.data = static_cast<size_t>(data_block - 1) * 512;
  if (c.data < param_end) {
    b.fail(16, "data block " + std::to_string(data_block) + " overlaps the parameter section");
  }
  b.need(c.data, c.frames * c.frame_bytes(),
         "point data: " + std::to_string(c.frames) + " frames of " +
             std::to_string(c.frame_bytes()) + " bytes from byte " + std::to_string(c.data));
  return c;
}

const char* processor_name(Processor p) {
  switch (p) {
    case Processor::kIntel:
      return "Intel";
    case Processor::kDec:
      return "DEC";
    case Processor::kMips:
      return "SGI/MIPS";
  }
  return "";
}

}  // namespace

CaptureInfo read_c3d_info(const std::string& path) {
  Bytes bytes(read_all(path), path);
  const C3d c = parse(bytes);
  CaptureInfo info;
  info.source = path;
  info.format = "c3d";
  info.units = c.units;
  info.rate = c.rate;
  info.frames = static_cast<int>(c.frames);
  info.points = c.labels;
  info.note = std::string(processor_name(c.processor)) + ", " +
              (c.is_float() ? "float" : "integer") + " data";
  return info;
}

CaptureTrack read_c3d_track(const std::string& path, const std::vector<std::string>& markers) {
  Bytes b(read_all(path), path);
  const C3d c = parse(b);
  const std::vector<int> chosen = select_markers(c.labels, markers, path);
  const int T = static_cast<int>(c.frames);
  CaptureTrack track = CaptureTrack::uniform(path, "c3d", c.units, c.rate, T);
  const size_t w = c.word();
  for (int f = 0; f < T; ++f) {
    for (int m : chosen) {
      const size_t at = c.data + f * c.frame_bytes() + static_cast<size_t>(m) * 4 * w;
      Eigen::Vector3d p;
      double residual;
      if (c.is_float()) {
        for (int k = 0; k < 3; ++k) p[k] = b.f32(at + 4 * k, "point data");
        residual = b.f32(at + 12, "point data");
      } else {
        for (int k = 0; k < 3; ++k) p[k] = b.i16(at + 2 * k, "point data") * double(c.scale);
        residual = b.i16(at + 6, "point data");
      }
      if (residual < 0 || !p.allFinite()) track.valid[f] = false;
      track.position.row(f) += p.transpose() / static_cast<double>(chosen.size());
    }
  }
  return track;
}

}  // namespace isoemp
