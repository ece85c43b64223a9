#pragma once

#include <string>

namespace isoemp::cli {

// The shipped robots, demos, scenes and batches, found relative to the executable:
// PREFIX/share/isoemp beside PREFIX/bin/isoemp once installed, and the same relative place in
// the build tree (build/app/share/isoemp, a link to the sources' assets/). $ISOEMP_ASSETS
// overrides. Empty when none is there.
std::string shipped_assets_dir();

// `path` when it names a file; else the shipped file of that name (e.g. "scenes/golf_lwr4.json"
// from any folder); else `path` unchanged, for the reader to report.
std::string shipped_or_given(const std::string& path);

}  // namespace isoemp::cli
