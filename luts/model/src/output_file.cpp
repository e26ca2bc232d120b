#include "sky/model/output_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace sky::model {
namespace {

constexpr const char* kTempPrefix = ".sky-tmp-";
// A file name is at most NAME_MAX (255) bytes: the temporary keeps the target's last 200 (and
// with them its extension), leaving room for the prefix and the unique part.
constexpr size_t kNameTail = 200;

[[noreturn]] void fail(const std::string& label, const std::string& path, const std::string& why) {
  throw std::invalid_argument((label.empty() ? "" : label + " ") + path + ": " + why);
}

std::string errnoText(int e) { return std::strerror(e); }

struct Parts {
  std::string dir, name;
};

Parts split(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

std::string nameTail(const std::string& name) {
  return name.size() <= kNameTail ? name : name.substr(name.size() - kNameTail);
}

std::string tempPathFor(const Parts& p, const std::string& token) {
  return p.dir + "/" + kTempPrefix + token + "-" + nameTail(p.name);
}

// The target must be absent or a writable regular file, in an existing directory.
void checkTarget(const std::string& label, const std::string& path, const Parts& p) {
  if (path.empty()) fail(label, "''", "needs a file name");
  if (p.name.empty() || p.name == "." || p.name == "..") fail(label, path, "names a directory, not a file");
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) fail(label, path, "is a symbolic link: only regular files are replaced (name its target)");
    if (S_ISDIR(st.st_mode)) fail(label, path, "is a directory, not a file");
    if (!S_ISREG(st.st_mode)) {
      fail(label, path, "is not a regular file (a device, FIFO or socket): only regular files are replaced");
    }
    if ((st.st_mode & 0222) == 0 || ::access(path.c_str(), W_OK) != 0) {
      fail(label, path, "is read-only: not replaced");
    }
  } else if (errno != ENOENT) {
    fail(label, path, "cannot be written (" + errnoText(errno) + ")");
  }
  struct stat dst {};
  if (::stat(p.dir.c_str(), &dst) != 0) {
    if (errno == ENOENT) fail(label, path, "directory " + p.dir + " does not exist");
    fail(label, path, "directory " + p.dir + " cannot be used (" + errnoText(errno) + ")");
  }
  if (!S_ISDIR(dst.st_mode)) fail(label, path, p.dir + " is not a directory");
}

// Creates and locks a new temporary beside the target; returns its descriptor or -1 (errno set).
int createTemp(const Parts& p, std::string& temp) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp = tempPathFor(p, std::to_string(::getpid()) + "." + std::to_string(counter++));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
      if (errno == EEXIST) continue;
      return -1;
    }
    // Locked for as long as this process holds it; a cleaner that removed it in the instant
    // before the lock is detected by the inode check, and the file is made again.
    ::flock(fd, LOCK_EX);
    struct stat a {}, b {};
    if (::fstat(fd, &a) == 0 && ::stat(temp.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) return fd;
    ::close(fd);
  }
  errno = EEXIST;
  return -1;
}

// Removes temporaries of the target that no live process holds: their writer was killed.
void removeStaleTemps(const Parts& p, const std::string& own) {
  std::unique_ptr<DIR, int (*)(DIR*)> d(::opendir(p.dir.c_str()), &::closedir);
  if (!d) return;
  const std::string prefix = kTempPrefix, tail = "-" + nameTail(p.name);
  while (const dirent* e = ::readdir(d.get())) {
    const std::string n = e->d_name;
    if (n.rfind(prefix, 0) != 0 || n.size() <= prefix.size() + tail.size()) continue;
    // ".sky-tmp-<pid>.<n>-<name>": the unique part has no '-'.
    const size_t dash = n.find('-', prefix.size());
    if (dash == std::string::npos || n.compare(dash, std::string::npos, tail) != 0) continue;
    const std::string path = p.dir + "/" + n;
    if (path == own) continue;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat a {}, b {};
    if (::fstat(fd, &a) == 0 && S_ISREG(a.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0 &&
        ::lstat(path.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) {
      ::unlink(path.c_str());
    }
    ::close(fd);
  }
}

std::string resolved(const std::string& path) {
  const Parts p = split(path);
  std::unique_ptr<char, void (*)(void*)> real(::realpath(p.dir.c_str(), nullptr), &std::free);
  return (real ? std::string(real.get()) : p.dir) + "/" + p.name;
}

}  // namespace

void checkOutputPath(const std::string& label, const std::string& path) {
  const Parts p = split(path);
  checkTarget(label, path, p);
  std::string temp;
  const int fd = createTemp(p, temp);
  if (fd < 0) fail(label, path, "cannot create a file in " + p.dir + " (" + errnoText(errno) + ")");
  ::unlink(temp.c_str());
  ::close(fd);
}

void checkDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    for (size_t k = i + 1; k < outputs.size(); ++k) {
      if (resolved(outputs[i].second) == resolved(outputs[k].second)) {
        throw std::invalid_argument(outputs[i].first + " " + outputs[i].second + " and " + outputs[k].first + " " +
                                    outputs[k].second + " name the same file");
      }
    }
  }
}

OutputFile::OutputFile(std::string label, std::string path) : label_(std::move(label)), path_(std::move(path)) {
  const Parts p = split(path_);
  dir_ = p.dir;
  name_ = p.name;
  checkTarget(label_, path_, p);
  fd_ = createTemp(p, temp_);
  if (fd_ < 0) fail(label_, path_, "cannot create a file in " + dir_ + " (" + errnoText(errno) + ")");
}

OutputFile::~OutputFile() {
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(label_, path_, "write failed (" + errnoText(n < 0 ? errno : EIO) + ")");
    done += static_cast<size_t>(n);
  }
}

void OutputFile::commit() {
  const Parts p{dir_, name_};
  // The target is checked again: it may have changed while the work ran.
  checkTarget(label_, path_, p);
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0) ::fchmod(fd_, st.st_mode & 07777);
  if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    fail(label_, path_, "cannot replace the file (" + errnoText(errno) + ")");
  }
  committed_ = true;
  ::close(fd_);
  fd_ = -1;
  removeStaleTemps(p, temp_);
}

void writeOutputFile(const std::string& label, const std::string& path, const std::string& text) {
  OutputFile f(label, path);
  f.write(text);
  f.commit();
}

}  // namespace sky::model
