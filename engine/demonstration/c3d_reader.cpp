#include "demonstration/c3d_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>

#include "common/error.h"
#include "common/text_file.h"
#include "demonstration/marker_selection.h"

namespace isoemp {
namespace {

enum class Processor { kIntel = 84, kDec = 85, kMips = 86 };

// The 16-bit frame numbers of the header and of an integer POINT:FRAMES stop here.
constexpr long kClipped = 65535;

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
  bool zero(size_t offset, size_t n) const {
    for (size_t i = 0; i < n; ++i) {
      if (data_[offset + i] != '\0') return false;
    }
    return true;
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
  std::string name;  // "GROUP:NAME"
  int type = 0;      // -1 char, 1 byte, 2 int16, 4 float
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

// One way the file states its frame count, and what it says.
struct FrameCount {
  std::string what;      // "the header (frames 1..1149)", "POINT:FRAMES", ...
  std::string name;      // "header", "POINT:FRAMES", ...: what claims, in one word
  long frames = 0;       // 0: no usable count
  bool clipped = false;  // at the 16-bit limit: more frames may follow
};

// Where the point data may start: the header's block, or POINT:DATA_START.
struct DataStart {
  std::string what;
  int block = 0;
  size_t offset = 0;
};

// The parsed header and parameters: enough to find any sample.
struct C3d {
  std::string file;
  Processor processor = Processor::kIntel;
  int points = 0;
  int analog_words = 0;  // analog values per 3D frame
  long frames = 0;
  float scale = 1;
  double rate = 0;
  size_t data = 0;
  std::string units;
  std::vector<std::string> labels;  // unique: blank and repeated labels renamed
  std::vector<std::string> descriptions;
  std::vector<std::string> label_notes;
  std::string manufacturer;
  std::vector<std::string> warnings;

  bool is_float() const { return scale < 0; }
  size_t word() const { return is_float() ? 4 : 2; }
  size_t frame_bytes() const { return (4 * static_cast<size_t>(points) + analog_words) * word(); }
  size_t at(long frame, int point) const {
    return data + static_cast<size_t>(frame) * frame_bytes() +
           static_cast<size_t>(point) * 4 * word();
  }
};

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

// The parameter section: groups (negative id) and parameters (positive id of their group).
class Parameters {
 public:
  // Reads from `start` up to `limit`, which may lie past the section's stated blocks
  // (writers that miscount them).
  Parameters(const Bytes& b, size_t start, size_t limit) : b_(b) {
    std::map<int, std::string> groups;
    std::vector<std::pair<int, Parameter>> found;
    size_t pos = start;
    end_ = start;
    while (pos + 2 <= limit) {
      const int nchar = std::abs(static_cast<int8_t>(b.u8(pos, "parameter")));
      const int id = static_cast<int8_t>(b.u8(pos + 1, "parameter"));
      if (nchar == 0 || id == 0) break;
      const std::string name = upper(b.text(pos + 2, nchar, "parameter name"));
      size_t q = pos + 2 + nchar;
      if (q + 2 > limit) b.fail(q, "parameter '" + name + "' runs past the parameter section");
      const uint16_t next_offset = b.u16(q, "parameter");
      const size_t next = q + next_offset;
      q += 2;
      end_ = std::max(end_, q);
      if (id < 0) {
        groups[-id] = name;
      } else {
        Parameter p;
        p.name = name;
        p.offset = pos;
        p.type = static_cast<int8_t>(b.u8(q, "parameter type"));
        if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4) {
          b.fail(q, "parameter '" + name + "' has data type " + std::to_string(p.type) +
                        " (expected -1, 1, 2 or 4)");
        }
        const int ndim = b.u8(q + 1, "parameter dimensions");
        for (int d = 0; d < ndim; ++d) p.dims.push_back(b.u8(q + 2 + d, "parameter dimensions"));
        p.data = q + 2 + ndim;
        const size_t bytes = p.count() * std::abs(p.type);
        if (p.data > limit || bytes > limit - p.data) {
          b.fail(p.data, "parameter '" + name + "' (" + std::to_string(bytes) +
                             " bytes) runs past the parameter section, which ends at byte " +
                             std::to_string(limit));
        }
        end_ = std::max(end_, p.data + bytes);
        found.emplace_back(id, p);
      }
      if (next_offset == 0) break;
      if (next <= pos) b.fail(q - 2, "parameter offset does not advance");
      pos = next;
    }
    for (auto& [id, p] : found) {
      auto g = groups.find(id);
      if (g == groups.end()) continue;  // a parameter of no group: nobody can ask for it
      p.name = g->second + ":" + p.name;
      params_.emplace(p.name, p);
    }
  }

  // Where the last parameter's values end.
  size_t end() const { return end_; }

  const Parameter* find(const std::string& name) const {
    auto it = params_.find(name);
    return it == params_.end() ? nullptr : &it->second;
  }
  double number(const Parameter& p, size_t i = 0) const {
    if (p.count() <= i || p.type == -1) b_.fail(p.offset, p.name + " is not a number");
    if (p.type == 4) return b_.f32(p.data + 4 * i, "parameter");
    if (p.type == 2) return b_.i16(p.data + 2 * i, "parameter");
    return b_.u8(p.data + i, "parameter");
  }
  // Counts and block numbers: 16-bit integers read unsigned (they pass 32767), or floats;
  // NaN when the parameter holds no number there (text, or no values).
  double count(const Parameter& p, size_t i = 0) const {
    if (p.count() <= i || p.type == -1) return std::nan("");
    if (p.type == 2) return b_.u16(p.data + 2 * i, "parameter");
    return number(p, i);
  }
  std::vector<std::string> strings(const Parameter& p) const {
    std::vector<std::string> out;
    if (p.type != -1) b_.fail(p.offset, p.name + " is not text");
    if (p.dims.empty()) return out;
    const size_t length = p.dims[0];
    const size_t count = p.dims.size() > 1 ? p.count() / std::max<size_t>(length, 1) : 1;
    for (size_t i = 0; i < count; ++i) {
      out.push_back(trim(b_.text(p.data + i * length, length, "parameter text")));
    }
    return out;
  }
  std::string text(const std::string& name) const {
    const Parameter* p = find(name);
    if (p == nullptr) return "";
    if (p->type != -1) {  // e.g. MANUFACTURER:VERSION as numbers
      std::string out;
      for (size_t i = 0; i < p->count() && i < 4; ++i) {
        const double v = number(*p, i);
        out += (i ? "." : "") +
               (v == std::floor(v) ? std::to_string(static_cast<long>(v)) : std::to_string(v));
      }
      return out;
    }
    return join(strings(*p), " ");
  }
  // NAME, NAME2, NAME3, ...: lists of more than 255 entries continue in the next.
  std::vector<std::string> list(const std::string& name) const {
    std::vector<std::string> out;
    if (const Parameter* p = find(name)) out = strings(*p);
    for (int k = 2; const Parameter* p = find(name + std::to_string(k)); ++k) {
      const auto more = strings(*p);
      out.insert(out.end(), more.begin(), more.end());
    }
    return out;
  }

 private:
  const Bytes& b_;
  std::map<std::string, Parameter> params_;
  size_t end_ = 0;
};

// A usable frame count: a positive whole number that a file can hold.
long frame_count(double v) {
  if (!std::isfinite(v) || v < 1 || v > 2e9 || v != std::floor(v)) return 0;
  return static_cast<long>(v);
}

// Every way the file states its frame count (c3d.org, "The C3D frame count").
std::vector<FrameCount> frame_counts(const Parameters& ps, int first, int last) {
  std::vector<FrameCount> counts;
  const std::string range = std::to_string(first) + ".." + std::to_string(last);
  counts.push_back({"the header (frames " + range + ")", "header",
                    last >= first ? last - first + 1 : 0, last == kClipped});
  if (const Parameter* p = ps.find("POINT:FRAMES")) {
    const long n = frame_count(ps.count(*p));
    counts.push_back({"POINT:FRAMES", "POINT:FRAMES", n, p->type != 4 && n == kClipped});
  }
  if (const Parameter* p = ps.find("POINT:LONG_FRAMES")) {
    counts.push_back({"POINT:LONG_FRAMES", "POINT:LONG_FRAMES", frame_count(ps.count(*p)), false});
  }
  // Two 16-bit words each, least significant first (Vicon).
  const Parameter* s = ps.find("TRIAL:ACTUAL_START_FIELD");
  const Parameter* e = ps.find("TRIAL:ACTUAL_END_FIELD");
  if (s != nullptr && e != nullptr) {
    auto field = [&](const Parameter& p) {
      const double lo = ps.count(p, 0), hi = p.count() > 1 ? ps.count(p, 1) : 0;
      return lo + 65536.0 * hi;
    };
    const double a = field(*s), b = field(*e);
    const long n = b >= a ? frame_count(b - a + 1) : 0;  // NaN compares false: none
    auto shown = [](double v) {
      return std::isfinite(v) && std::abs(v) < 1e15 ? std::to_string(static_cast<long long>(v))
                                                    : std::string("?");
    };
    counts.push_back(
        {"TRIAL:ACTUAL_START_FIELD..ACTUAL_END_FIELD (frames " + shown(a) + ".." + shown(b) + ")",
         "TRIAL:ACTUAL_START_FIELD..ACTUAL_END_FIELD", n, false});
  }
  return counts;
}

// The frames to read from `start`: the largest stated count that fits the bytes there, so
// that a header overstating the frames or clipped at 65535 gives way to the parameters.
// 0 when none fits (or when every fitting count is clipped below what the file holds).
long fitting_count(const std::vector<FrameCount>& counts, long whole) {
  long best = 0;
  bool more = false;  // a count that goes past the 16-bit limit
  for (const FrameCount& c : counts) {
    if (c.frames > 0 && c.frames <= whole) best = std::max(best, c.frames);
    if (c.frames > kClipped) more = true;
  }
  bool clipped = false;
  for (const FrameCount& c : counts) clipped = clipped || (c.clipped && c.frames == best);
  if (best == kClipped && clipped && !more && whole > kClipped) return 0;
  return best;
}

std::string counts_said(const std::vector<FrameCount>& counts) {
  std::vector<std::string> said;
  for (const FrameCount& c : counts) {
    said.push_back(c.what + (c.frames > 0 ? " says " + std::to_string(c.frames) : " gives none"));
  }
  return join(said, ", ");
}

// Chooses the data start and the frame count (README "Demonstrations from motion capture").
void decide_frames(const Bytes& b, const Parameters& ps, int first, int last, int header_block,
                   C3d& c) {
  const std::vector<FrameCount> counts = frame_counts(ps, first, last);
  const size_t frame_bytes = c.frame_bytes();
  auto whole_from = [&](size_t offset) {
    return static_cast<long>((b.size() - offset) / frame_bytes);
  };

  // Where the data may start: after the parameters, inside the file.
  std::vector<DataStart> starts;
  const size_t after_params = std::max<size_t>(ps.end(), 512);
  auto add_start = [&](const std::string& what, long block) {
    if (block < 2 || block > 65535) return;
    const size_t offset = (static_cast<size_t>(block) - 1) * 512;
    if (offset < after_params || offset > b.size()) return;
    for (const DataStart& s : starts) {
      if (s.offset == offset) return;
    }
    starts.push_back({what, static_cast<int>(block), offset});
  };
  const std::string header_what = "the header's data block " + std::to_string(header_block);
  add_start(header_what, header_block);
  const Parameter* data_start = ps.find("POINT:DATA_START");
  const double stated_block = data_start ? ps.count(*data_start) : 0;
  const long param_block =
      stated_block >= 0 && stated_block <= 65535 ? static_cast<long>(stated_block) : 0;
  const std::string param_what = "POINT:DATA_START " + std::to_string(param_block);
  if (data_start) add_start(param_what, param_block);
  if (starts.empty()) {
    b.fail(16, header_what + (data_start ? " and " + param_what : "") +
                   ": the point data must start after the parameter section (which ends at byte " +
                   std::to_string(ps.end()) + ") and inside the file (" + std::to_string(b.size()) +
                   " bytes)");
  }
  size_t chosen = 0;  // the first start from which a stated frame count fits
  for (size_t i = 0; i < starts.size(); ++i) {
    if (fitting_count(counts, whole_from(starts[i].offset)) > 0) {
      chosen = i;
      break;
    }
  }
  const DataStart& start = starts[chosen];
  if (data_start && param_block != header_block) {
    c.warnings.push_back((start.what == header_what ? param_what : header_what) +
                         " disagrees with " + start.what + ": the data is read from block " +
                         std::to_string(start.block));
  }
  c.data = start.offset;

  const long whole = whole_from(c.data);
  c.frames = fitting_count(counts, whole);
  if (c.frames > 0) {
    // A count clipped at 65535 below the one read is no disagreement: it could say no more.
    std::string from;
    bool disagree = false;
    for (const FrameCount& k : counts) {
      if (k.frames == c.frames) from += (from.empty() ? "" : ", ") + k.what;
      if (k.frames != c.frames && !(k.clipped && k.frames < c.frames)) disagree = true;
    }
    if (disagree) {
      c.warnings.push_back("frames: " + counts_said(counts) + "; the data has room for " +
                           std::to_string(whole) + " frames: " + std::to_string(c.frames) +
                           " read, as " + from + " says");
    }
    return;
  }
  // None fits: the whole frames present, less trailing all-zero frames inside the last block,
  // which are its padding. Counts that agree on more frames than the file holds are a file
  // that lost its end, or a writer that stated the frames it meant to record (Optotrak):
  // either way the whole frames are the data, as ezc3d reads them.
  long n = whole;
  while (n > 0 && c.at(n - 1, 0) + 512 > b.size() && b.zero(c.at(n - 1, 0), frame_bytes)) --n;
  if (n == 0) {
    b.fail(c.data, "truncated point data: no whole frame of " + std::to_string(frame_bytes) +
                       " bytes from byte " + std::to_string(c.data) + " (the file has " +
                       std::to_string(b.size()) + " bytes; " + counts_said(counts) + ")");
  }
  c.frames = n;
  std::set<long> stated;
  std::vector<std::string> claim;
  for (const FrameCount& k : counts) {
    if (k.frames == 0) continue;
    stated.insert(k.frames);
    claim.push_back(k.name);
  }
  if (stated.size() == 1 && *stated.begin() > n) {
    // Bytes after the last whole frame that are not zero padding: a frame cut short.
    const size_t rest = b.size() - c.at(n, 0);
    const bool cut = rest > 0 && !b.zero(c.at(n, 0), rest);
    c.warnings.push_back(join(claim, " and ") + (claim.size() > 1 ? " claim " : " claims ") +
                         std::to_string(*stated.begin()) + " frames, the file holds " +
                         std::to_string(n) +
                         (cut ? " (and " + std::to_string(rest) + " bytes of a cut frame)" : ""));
    return;
  }
  c.warnings.push_back("frames: " + counts_said(counts) + "; the file holds " + std::to_string(n) +
                       " whole frames: those are read");
}

// Blank labels become "pointN", a repeated label gets "_2", "_3"...; both noted.
void unique_labels(C3d& c) {
  std::set<std::string> given(c.labels.begin(), c.labels.end()), used;
  c.label_notes.assign(c.labels.size(), "");
  for (size_t i = 0; i < c.labels.size(); ++i) {
    std::string& label = c.labels[i];
    std::string name = label;
    if (name.empty()) {
      name = "point" + std::to_string(i + 1);
      c.label_notes[i] = "blank label in the file";
    }
    if (used.count(name) || (label.empty() && given.count(name))) {
      std::string base = name;
      for (int k = 2; used.count(name) || given.count(name); ++k) {
        name = base + "_" + std::to_string(k);
      }
      if (!label.empty()) c.label_notes[i] = "a repeat of '" + label + "' in the file, renamed";
    }
    used.insert(name);
    label = name;
  }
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
  const int first_frame = b.u16(6, "header");
  const int last_frame = b.u16(8, "header");
  c.scale = b.f32(12, "header");
  const int data_block = b.u16(16, "header");
  c.rate = b.f32(20, "header");

  const size_t stated_end = param + static_cast<size_t>(std::max(blocks, 1)) * 512;
  b.need(param, stated_end - param, "parameter section");
  // Parameters may run past the stated blocks, up to the data (or the end of the file).
  const size_t header_data = data_block >= 1 ? (static_cast<size_t>(data_block) - 1) * 512 : 0;
  const size_t limit = header_data > stated_end ? std::min(header_data, b.size()) : stated_end;
  const Parameters ps(b, param + 4, limit);

  if (const Parameter* p = ps.find("POINT:SCALE")) c.scale = static_cast<float>(ps.number(*p));
  if (const Parameter* p = ps.find("POINT:RATE")) c.rate = ps.number(*p);
  if (const Parameter* p = ps.find("POINT:UNITS")) {
    const auto u = ps.strings(*p);
    c.units = u.empty() ? "" : u[0];
  }
  if (c.units.empty()) c.units = "mm";  // the C3D default
  if (const Parameter* p = ps.find("POINT:USED")) {
    const double stated = ps.count(*p);
    const long used = stated >= 0 && stated <= 65535 ? static_cast<long>(stated) : -1;
    if (c.points == 0 && used > 0) {
      c.points = static_cast<int>(std::min(used, 65535L));
      c.warnings.push_back("the header holds no points: POINT:USED " + std::to_string(used) +
                           " is read");
    } else if (used != c.points) {
      c.warnings.push_back("POINT:USED " + std::to_string(used) + " disagrees with the header's " +
                           std::to_string(c.points) + " points: the header's count is read");
    }
  }
  c.labels = ps.list("POINT:LABELS");
  c.descriptions = ps.list("POINT:DESCRIPTIONS");
  c.labels.resize(c.points);  // labels beyond the points, or points without labels
  c.descriptions.resize(c.points);
  unique_labels(c);
  std::vector<std::string> maker;
  for (const char* key : {"MANUFACTURER:COMPANY", "MANUFACTURER:SOFTWARE"}) {
    const std::string v = ps.text(key);
    if (!v.empty()) maker.push_back(v);
  }
  std::string version = ps.text("MANUFACTURER:VERSION_LABEL");
  if (version.empty()) version = ps.text("MANUFACTURER:VERSION");
  c.manufacturer = join(maker, ", ");
  if (!version.empty()) c.manufacturer += (c.manufacturer.empty() ? "" : " ") + version;

  if (!(c.rate > 0) || !std::isfinite(c.rate)) {
    b.fail(20, "frame rate " + std::to_string(c.rate) + " (expected a positive number)");
  }
  if (!std::isfinite(c.scale) || c.scale == 0) b.fail(12, "point scale must be non-zero");
  if (c.points == 0) b.fail(2, "the file holds no 3D points");
  decide_frames(b, ps, first_frame, last_frame, data_block, c);
  return c;
}

// One stored sample. Invalid: a negative residual, a value that is not finite, or a point at
// the origin with a zero residual (several writers' "not seen").
bool sample(const Bytes& b, const C3d& c, long frame, int point, Eigen::Vector3d* p) {
  const size_t at = c.at(frame, point);
  double residual;
  if (c.is_float()) {
    for (int k = 0; k < 3; ++k) (*p)[k] = b.f32(at + 4 * k, "point data");
    residual = b.f32(at + 12, "point data");
  } else {
    for (int k = 0; k < 3; ++k) (*p)[k] = b.i16(at + 2 * k, "point data") * double(c.scale);
    residual = b.i16(at + 6, "point data");
  }
  if (residual < 0 || !std::isfinite(residual) || !p->allFinite()) return false;
  return !(residual == 0 && (p->array() == 0.0).all());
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
  Bytes bytes(read_file_text(path, "C3D file"), path);
  const C3d c = parse(bytes);
  CaptureInfo info;
  info.source = path;
  info.format = "c3d";
  info.units = c.units;
  info.rate = c.rate;
  info.frames = static_cast<int>(c.frames);
  info.points = c.labels;
  info.descriptions = c.descriptions;
  info.label_notes = c.label_notes;
  info.manufacturer = c.manufacturer;
  info.warnings = c.warnings;
  info.note = std::string(processor_name(c.processor)) + ", " +
              (c.is_float() ? "float" : "integer") + " data";
  info.valid_fraction.assign(c.points, 0.0);
  Eigen::Vector3d p;
  for (long f = 0; f < c.frames; ++f) {
    for (int m = 0; m < c.points; ++m) info.valid_fraction[m] += sample(bytes, c, f, m, &p);
  }
  for (double& v : info.valid_fraction) v /= static_cast<double>(c.frames);
  return info;
}

CaptureTrack read_c3d_track(const std::string& path, const std::vector<std::string>& markers) {
  Bytes b(read_file_text(path, "C3D file"), path);
  const C3d c = parse(b);
  const std::vector<int> chosen = select_markers(c.labels, markers, path);
  const int T = static_cast<int>(c.frames);
  CaptureTrack track = CaptureTrack::uniform(path, "c3d", c.units, c.rate, T);
  for (int m : chosen) track.points.push_back(c.labels[m]);
  track.warnings = c.warnings;
  for (int f = 0; f < T; ++f) {
    for (int m : chosen) {
      Eigen::Vector3d p;
      if (!sample(b, c, f, m, &p)) track.valid[f] = false;
      track.position.row(f) += p.transpose() / static_cast<double>(chosen.size());
    }
  }
  return track;
}

}  // namespace isoemp
