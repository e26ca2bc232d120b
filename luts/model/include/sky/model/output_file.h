#pragma once
// Output files of every tool (images, LUTs, CSV, stats JSON), written so that
//   - only a regular file is ever replaced: a directory, a device (/dev/null), a FIFO, a socket
//     or a symbolic link at the output path is an error, as is a read-only file;
//   - whether the file can be written is known before the work: a temporary file is created in
//     its directory and removed (access(W_OK) would not do: root passes it on /proc);
//   - the file appears complete or not at all: it is written under a temporary name beside the
//     target, ".sky-tmp-<pid>.<n>-<name>" (the target's extension stays last for writers that pick
//     the format from it), and renamed onto the target. A process killed (SIGKILL) at any moment
//     leaves the target as it was; its temporary stays behind, unlocked, and the next successful
//     write of the same target in that directory removes it (a live writer holds an flock on its
//     temporary, so a concurrent writer's file is never taken for a stale one).
// Errors are std::invalid_argument of one line, "<label> <path>: <why>" (label: the flag).
#include <string>
#include <utility>
#include <vector>

namespace sky::model {

// Throws unless `path` can be written as an output (see above). Creates and removes one
// temporary file in the path's directory.
void checkOutputPath(const std::string& label, const std::string& path);

// Throws when two of the (label, path) pairs name the same file: "--stats x.exr and --out x.exr
// name the same file". Paths are compared after resolving their directories.
void checkDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs);

class OutputFile {
 public:
  // Checks `path` (checkOutputPath) and creates its locked temporary.
  OutputFile(std::string label, std::string path);
  ~OutputFile();  // removes the temporary unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& tempPath() const { return temp_; }
  // Appends to the temporary (through its descriptor); throws naming the label on a write error.
  void write(const std::string& bytes);
  // Gives the temporary the mode of the file it replaces (if any), renames it onto the target and
  // removes stale temporaries of the same target. Throws if the rename fails.
  void commit();

 private:
  std::string label_, path_, dir_, name_, temp_;
  int fd_ = -1;
  bool committed_ = false;
};

// The whole text through an OutputFile.
void writeOutputFile(const std::string& label, const std::string& path, const std::string& text);

}  // namespace sky::model
