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
  void u16(long v) {
    if (processor_ == 86) {
      u8(static_cast<int>(v >> 8));
      u8(static_cast<int>(v));
    } else {
      u8(static_cast<int>(v));
      u8(static_cast<int>(v >> 8));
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

// A group (id < 0) or a parameter of group `id`; `body` holds type, dimensions and data.
struct Entry {
  int id;
  std::string name, body;
};

// Writes the entries, each pointing at the next; the last one's offset 0 ends the list.
void write_entries(Out& out, const std::vector<Entry>& entries) {
  for (size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    out.u8(static_cast<int>(e.name.size()));
    out.u8(e.id);
    out.text(e.name);
    out.u16(i + 1 == entries.size() ? 0 : static_cast<long>(2 + e.body.size() + 1));
    out.text(e.body);
    out.u8(0);  // no description
  }
}

}  // namespace

double c3d_stored(const C3dSpec& spec, double value) {
  if (spec.floats) return static_cast<float>(value);
  return std::lround(value / spec.scale) * static_cast<double>(spec.scale);
}

std::string c3d_bytes(const C3dSpec& spec) {
  const int points = static_cast<int>(spec.labels.size());
  const long frames = static_cast<long>(spec.points.size());
  auto body = [&](auto fill) {
    Out b(spec.processor);
    fill(b);
    return b.bytes;
  };
  auto int_body = [&](long v) {
    return body([&](Out& b) {
      b.u8(2);
      b.u8(0);
      b.u16(v);
    });
  };
  auto float_body = [&](double v) {
    return body([&](Out& b) {
      b.u8(4);
      b.u8(0);
      b.f32(static_cast<float>(v));
    });
  };
  auto text_body = [&](const std::string& s) {
    return body([&](Out& b) {
      b.u8(0xff);
      b.u8(1);
      b.u8(static_cast<int>(s.size()));
      b.text(s);
    });
  };
  // NAME, NAME2, ...: at most 255 strings each.
  auto string_lists = [&](int id, const std::string& name, const std::vector<std::string>& all,
                          std::vector<Entry>* entries) {
    size_t width = 4;
    for (const std::string& l : all) width = std::max(width, l.size());
    for (size_t from = 0, k = 1; from < all.size() || k == 1; from += 255, ++k) {
      const size_t n = std::min<size_t>(255, all.size() - from);
      entries->push_back({id, k == 1 ? name : name + std::to_string(k), body([&](Out& b) {
                            b.u8(0xff);
                            b.u8(2);
                            b.u8(static_cast<int>(width));
                            b.u8(static_cast<int>(n));
                            for (size_t i = from; i < from + n; ++i) {
                              std::string l = all[i];
                              l.resize(width, ' ');
                              b.text(l);
                            }
                          })});
    }
  };

  // The parameter section is built twice: the data block it names depends on its size.
  auto parameters = [&](int data_block) {
    std::vector<Entry> e;
    e.push_back({-1, "POINT", ""});
    e.push_back({1, "USED", int_body(spec.used.value_or(points))});
    e.push_back({1, "SCALE", float_body(spec.floats ? -spec.scale : spec.scale)});
    e.push_back({1, "RATE", float_body(spec.rate)});
    std::string u = spec.units;
    u.resize(4, ' ');
    e.push_back({1, "UNITS", text_body(u)});
    string_lists(1, "LABELS", spec.labels, &e);
    if (!spec.descriptions.empty()) string_lists(1, "DESCRIPTIONS", spec.descriptions, &e);
    if (spec.write_data_start) {
      e.push_back({1, "DATA_START", int_body(spec.data_start.value_or(data_block))});
    }
    if (spec.long_frames) e.push_back({1, "LONG_FRAMES", float_body(*spec.long_frames)});
    const double n = spec.frames.value_or(static_cast<double>(frames));
    if (spec.frames_type == C3dSpec::FramesParameter::kInt) {
      e.push_back({1, "FRAMES", int_body(std::min<long>(static_cast<long>(n), 65535))});
    } else if (spec.frames_type == C3dSpec::FramesParameter::kFloat) {
      e.push_back({1, "FRAMES", float_body(n)});
    }
    if (!spec.company.empty() || !spec.software.empty()) {
      e.push_back({-2, "MANUFACTURER", ""});
      if (!spec.company.empty()) e.push_back({2, "COMPANY", text_body(spec.company)});
      if (!spec.software.empty()) e.push_back({2, "SOFTWARE", text_body(spec.software)});
    }
    if (spec.trial_fields) {
      e.push_back({-3, "TRIAL", ""});
      auto field = [&](long v) {
        return body([&](Out& b) {
          b.u8(2);
          b.u8(1);
          b.u8(2);
          b.u16(v & 0xffff);
          b.u16(v >> 16);
        });
      };
      e.push_back({3, "ACTUAL_START_FIELD", field(spec.trial_fields->first)});
      e.push_back({3, "ACTUAL_END_FIELD", field(spec.trial_fields->second)});
    }
    Out p(spec.processor);
    p.u8(1);
    p.u8(0x50);
    p.u8(0);  // block count, patched below
    p.u8(spec.processor);
    write_entries(p, e);
    p.pad_to_block();
    const int blocks = static_cast<int>(p.bytes.size() / 512);
    p.bytes[2] = static_cast<char>(spec.parameter_blocks.value_or(blocks));
    return std::make_pair(p.bytes, blocks);
  };
  const int blocks = parameters(0).second;
  const int data_block = 2 + blocks + spec.padding_blocks;
  const std::string params = parameters(data_block).first;

  Out out(spec.processor);
  out.u8(2);
  out.u8(0x50);
  out.u16(points);
  out.u16(spec.analog_words);
  out.u16(spec.header_first.value_or(1));
  out.u16(spec.header_last.value_or(static_cast<int>(std::min<long>(frames, 65535))));
  out.u16(10);
  out.f32(spec.floats ? -spec.scale : spec.scale);
  out.u16(spec.header_data_block.value_or(data_block));
  out.u16(spec.analog_words > 0 ? 1 : 0);
  out.f32(spec.rate);
  out.pad_to_block();
  out.text(params);
  out.bytes.resize(out.bytes.size() + 512 * static_cast<size_t>(spec.padding_blocks), '\0');
  for (long f = 0; f < frames; ++f) {
    for (int m = 0; m < points; ++m) {
      const Eigen::Vector3d& x = spec.points[f][m];
      const bool ok = spec.valid.empty() || spec.valid[f][m];
      const bool zero = !ok && spec.invalid_as_zero;
      if (spec.floats) {
        for (int k = 0; k < 3; ++k) out.f32(ok ? static_cast<float>(x[k]) : 0.0f);
        out.f32(ok ? 0.5f : zero ? 0.0f : -1.0f);
      } else {
        for (int k = 0; k < 3; ++k) out.u16(ok ? std::lround(x[k] / spec.scale) : 0);
        out.u16(ok ? 3 : zero ? 0 : -1);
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
