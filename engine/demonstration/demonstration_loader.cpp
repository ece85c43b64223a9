#include "demonstration/demonstration_loader.h"

#include <cctype>
#include <filesystem>
#include <new>
#include <stdexcept>

#include "common/error.h"
#include "demonstration/bvh_reader.h"
#include "demonstration/c3d_reader.h"
#include "demonstration/csv_demonstration_reader.h"
#include "demonstration/demonstration_preparation.h"
#include "demonstration/trc_reader.h"

namespace isoemp {
namespace {

// A reader's own checks throw Error; anything else thrown while reading outside bytes (an
// allocation the file's sizes asked for, a dependency's exception) is still the file's fault.
template <class Read>
auto guarded(const std::string& path, Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Error(path + ": too large to read (its sizes ask for more memory than there is)");
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read (" + e.what() + ")");
  }
}

}  // namespace

std::string demonstration_format(const std::string& path, const std::string& format,
                                 const std::string& where) {
  for (const char* f : {"csv", "trc", "c3d", "bvh"}) {
    if (format == f) return format;
  }
  if (!format.empty()) {
    throw Error(where + ": format '" + format + "' (expected csv, trc, c3d or bvh)");
  }
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* f : {"csv", "trc", "c3d", "bvh"}) {
    if (ext == std::string(".") + f) return f;
  }
  throw Error(where + ": cannot tell the format of '" + path +
              "' from its extension (give the format: csv, trc, c3d or bvh)");
}

CaptureInfo inspect_capture(const std::string& path, const DemonstrationOptions& o) {
  const std::string format = demonstration_format(path, o.format, path);
  return guarded(path, [&] {
    if (format == "c3d") return read_c3d_info(path);
    if (format == "trc") return read_trc_info(path);
    if (format == "bvh") return read_bvh_info(path);
    return read_csv_info(path, o.rate);
  });
}

namespace {

CaptureTrack read_track(const std::string& path, const DemonstrationOptions& o) {
  const std::string format = demonstration_format(path, o.format, path);
  if (format == "bvh") {
    if (!o.markers.empty())
      throw Error(path + ": a BVH file has joints: choose a joint, not a marker");
    return read_bvh_track(path, o.joint);
  }
  if (!o.joint.empty()) {
    throw Error(path + ": joints are for BVH files; choose a marker in a " + format + " file");
  }
  if (format == "c3d") return read_c3d_track(path, o.markers);
  if (format == "trc") return read_trc_track(path, o.markers);
  if (!o.markers.empty()) throw Error(path + ": a CSV file holds one point: no marker to choose");
  return read_csv_track(path, o.rate);
}

}  // namespace

CaptureTrack read_capture_track(const std::string& path, const DemonstrationOptions& o) {
  return guarded(path, [&] { return read_track(path, o); });
}

Demonstration load_demonstration(const std::string& path, const DemonstrationOptions& options) {
  const CaptureTrack track = read_capture_track(path, options);
  return guarded(path, [&] { return prepare_demonstration(track, options); });
}

}  // namespace isoemp
