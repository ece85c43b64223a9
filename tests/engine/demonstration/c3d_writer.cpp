#include "engine/demonstration/c3d_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace isoemp::test {
namespace {

class Out {
 public:
  explicit Out(int processor) : processor_(processor) {}
  void u8(int v) { bytes.push_back(static_cast<char>(v & 0xff)); }
  void u16(int v) {
    if (processor_ == 86) {
      u8(v >> 8);
      u8(v);
    } else {
      u8(v);
      u8(v >> 8);
    }
  }
  void f32(float f) {
    uint32_t bits;
    if (processor_ == 85) {
      // VAX F-float: 4 times the IEEE value, 16-bit words swapped.
      const float g = f * 4.0f;
      std::memcpy(&bits, &g, 4);
      if (f == 0.0f) bits = 0;
      u8(bits >> 16);
      u8(bits >> 24);
      u8(bits);
      u8(bits >> 8);
      return;
    }
    std::memcpy(&bits, &f, 4);
    if (processor_ == 86) {
      u8(bits >> 24);
      u8(bits >> 16);
      u8(bits >> 8);
      u8(bits);
    } else {
      u8(bits);
      u8(bits >> 8);
      u8(bits >> 16);
      u8(bits >> 24);
    }
  }
  void text(const std::string& s) { bytes += s; }
  void pad_to_block() {
    while (bytes.size() % 512) bytes.push_back('\0');
  }
  std::string bytes;

 private:
  int processor_;
};

// One parameter of group 1 (POINT); `body` holds type, dimensions and data.
void parameter(Out& out, const std::string& name, const std::string& body) {
  out.u8(static_cast<int>(name.size()));
  out.u8(1);
  out.text(name);
  out.u16(static_cast<int>(2 + body.size() + 1));
  out.text(body);
  out.u8(0);  // no description
}

}  // namespace

double c3d_stored(const C3dSpec& spec, double value) {
  if (spec.floats) return static_cast<float>(value);
  return std::lround(value / spec.scale) * static_cast<double>(spec.scale);
}

std::string c3d_bytes(const C3dSpec& spec) {
  const int points = static_cast<int>(spec.labels.size());
  const int frames = static_cast<int>(spec.points.size());
  // Parameter section, built first to know its size.
  Out p(spec.processor);
  p.u8(1);
  p.u8(0x50);
  p.u8(0);  // block count, patched below
  p.u8(spec.processor);
  p.u8(5);
  p.u8(0xff);  // group id -1
  p.text("POINT");
  p.u16(3);
  p.u8(0);
  auto body = [&](auto fill) {
    Out b(spec.processor);
    fill(b);
    return b.bytes;
  };
  parameter(p, "USED", body([&](Out& b) {
              b.u8(2);
              b.u8(0);
              b.u16(points);
            }));
  parameter(p, "SCALE", body([&](Out& b) {
              b.u8(4);
              b.u8(0);
              b.f32(spec.floats ? -spec.scale : spec.scale);
            }));
  parameter(p, "RATE", body([&](Out& b) {
              b.u8(4);
              b.u8(0);
              b.f32(spec.rate);
            }));
  parameter(p, "UNITS", body([&](Out& b) {
              b.u8(0xff);
              b.u8(1);
              b.u8(4);
              std::string u = spec.units;
              u.resize(4, ' ');
              b.text(u);
            }));
  parameter(p, "LABELS", body([&](Out& b) {
              b.u8(0xff);
              b.u8(2);
              size_t width = 4;
              for (const std::string& l : spec.labels) width = std::max(width, l.size());
              b.u8(static_cast<int>(width));
              b.u8(points);
              for (std::string l : spec.labels) {
                l.resize(width, ' ');
                b.text(l);
              }
            }));
  // The last parameter: offset 0 ends the list.
  const std::string frames_body = body([&](Out& b) {
    b.u8(2);
    b.u8(0);
    b.u16(frames);
  });
  p.u8(6);
  p.u8(1);
  p.text("FRAMES");
  p.u16(0);
  p.text(frames_body);
  p.u8(0);
  p.pad_to_block();
  const int param_blocks = static_cast<int>(p.bytes.size() / 512);
  p.bytes[2] = static_cast<char>(param_blocks);

  Out out(spec.processor);
  out.u8(2);
  out.u8(0x50);
  out.u16(points);
  out.u16(spec.analog_words);
  out.u16(1);
  out.u16(frames);
  out.u16(10);
  out.f32(spec.floats ? -spec.scale : spec.scale);
  out.u16(2 + param_blocks);
  out.u16(spec.analog_words > 0 ? 1 : 0);
  out.f32(spec.rate);
  out.pad_to_block();
  out.text(p.bytes);
  for (int f = 0; f < frames; ++f) {
    for (int m = 0; m < points; ++m) {
      const Eigen::Vector3d& x = spec.points[f][m];
      const bool ok = spec.valid.empty() || spec.valid[f][m];
      if (spec.floats) {
        for (int k = 0; k < 3; ++k) out.f32(ok ? static_cast<float>(x[k]) : 0.0f);
        out.f32(ok ? 0.5f : -1.0f);
      } else {
        for (int k = 0; k < 3; ++k) out.u16(ok ? std::lround(x[k] / spec.scale) : 0);
        out.u16(ok ? 3 : -1);
      }
    }
    for (int a = 0; a < spec.analog_words; ++a) {
      if (spec.floats) {
        out.f32(0.0f);
      } else {
        out.u16(0);
      }
    }
  }
  out.pad_to_block();
  return out.bytes;
}

void write_c3d(const std::string& path, const C3dSpec& spec) {
  std::ofstream(path, std::ios::binary) << c3d_bytes(spec);
}

}  // namespace isoemp::test
