#include "report/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.h"

namespace isoemp {
namespace fs = std::filesystem;

namespace {

// Creates and removes a probe file: access() alone says yes to root on a read-only mount.
void check_writable(const std::string& folder, const std::string& what) {
  const std::string probe =
      (fs::path(folder) / ".isoemp.probe.").string() + std::to_string(getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw Error(what + ": cannot write into folder " + folder + " (" + std::strerror(errno) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void check_output_folder(const std::string& path) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
    throw Error(path + ": expected a results folder, but it is a file");
  }
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path)) {
    throw Error(path + ": cannot create the results folder (" +
                (ec ? ec.message() : std::string("not a folder")) + ")");
  }
  check_writable(path, path);
}

void check_output_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(what + ": " + path + " is a folder, expected a file");
  const fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) {
    throw Error(what + ": " + folder + " is a file, expected a folder");
  }
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) {
    throw Error(what + ": cannot create folder " + folder + " (" +
                (ec ? ec.message() : std::string("not a folder")) + ")");
  }
  check_writable(folder, what);
}

OutputFolderLock::OutputFolderLock(const std::string& folder) {
  check_output_folder(folder);
  lock_path_ = (fs::path(folder) / ".isoemp.lock").string();
  // Retry when the file we locked was removed or replaced by its previous holder meanwhile:
  // a lock on an unlinked file would exclude nobody.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw Error(folder + ": cannot create the lock file " + lock_path_ + " (" +
                  std::strerror(errno) + ")");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      ::close(fd);
      if (why == EWOULDBLOCK) {
        throw Error(folder + ": another isoemp run is writing results here (" + lock_path_ +
                    " is locked); wait for it or choose another --out");
      }
      throw Error(folder + ": cannot lock " + lock_path_ + " (" + std::strerror(why) + ")");
    }
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path_.c_str(), &now) == 0 &&
        held.st_ino == now.st_ino && held.st_dev == now.st_dev) {
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw Error(folder + ": cannot lock " + lock_path_ + " (it keeps being replaced)");
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // while still holding it: see the retry above
  ::close(fd_);
}

}  // namespace isoemp
