#pragma once

#include <string>

namespace isoemp {

// Checks, before long work starts, that `path` can become a folder of results: it is created
// when missing, must be a folder, and must take a new file. Throws Error naming the path.
void check_output_folder(const std::string& path);
// The same for the folder that will hold the file `path` (e.g. a --png target); `what` names
// the option in the message. A path that is itself a folder is refused.
void check_output_file(const std::string& path, const std::string& what);

// Exclusive right to write results into a folder, held while the object lives: a second
// writer (another isoemp run on the same --out) is refused at once with an Error instead of
// mixing its files with ours. The lock is an flock() on DIR/.isoemp.lock, released by the
// kernel even when the process is killed; the file is removed again when the lock is let go.
class OutputFolderLock {
 public:
  explicit OutputFolderLock(const std::string& folder);  // check_output_folder, then lock
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace isoemp
