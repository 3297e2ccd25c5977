#pragma once
/// \file files.h
/// What keeps hostile files harmless: the names allowed in paths, outputs that stay under their
/// folder and never follow a symbolic link, inputs that stay inside their folder, output
/// folders that are furrow's, and no output written over an input. Every refusal is a
/// furrow::Error (exit code 2) naming the path or field and the value.

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace furrow::io {

/// Whether `name` (of a suite, task or method) matches [A-Za-z0-9][A-Za-z0-9._-]{0,63}: safe
/// as a file name, in a plot title and in a CSV cell.
bool is_valid_name(const std::string& name);

/// "expected a name (...), got '<value>'" for a name that is not valid, else "".
std::string name_problem(const std::string& name);

/// `value` for a one-line message: control characters, backslashes and bytes >= 0x80 as
/// \xNN (a UTF-8 byte order mark as "<BOM>").
std::string printable(const std::string& value);

/// `root`/`relative`, after checking that `relative` is made of plain names (no "..", ".", empty
/// or absolute part) and that no part of it that exists is a symbolic link.
/// \throws furrow::Error naming the path.
std::string path_under(const std::string& root, const std::string& relative);

/// Refuses (furrow::Error) a `path` that is a symbolic link: outputs never write through one.
void refuse_symlink(const std::string& path);

/// Opens `path` to append to it (created 0644 if missing), never through a symbolic link, close
/// on exec. \throws furrow::Error naming the path and the reason.
int open_for_append(const std::string& path);

/// fsync of a folder, so that the renames and new files in it survive a power loss.
void sync_folder(const std::string& dir);

/// syncfs of the file system holding `dir`: every file written there is on disk.
void sync_file_system(const std::string& dir);

/// \throws furrow::Error when `out` (given as `option`) is the same file as one of `inputs`.
void refuse_overwriting_input(const std::string& out, const std::vector<std::string>& inputs,
                              const std::string& option);

/// A folder furrow may write its results into: missing, empty (furrow's .lock and temporary
/// files aside), or holding one of `markers` (file name, text it contains) that furrow wrote.
/// \throws furrow::Error otherwise, unless `force`.
void check_output_folder(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& markers,
                         bool force);

/// Whether `path` (existing) resolves to a file inside `folder` (symbolic links resolved).
bool resolves_inside(const std::string& path, const std::string& folder);

/// `path` opened for reading. \throws furrow::Error naming it: "PATH: cannot open file (why)",
/// a folder among the reasons (an ifstream opens one and reads nothing).
std::ifstream open_for_reading(const std::string& path, std::ios::openmode mode = std::ios::in);

/// The bytes of a file. \throws furrow::Error naming it.
std::string read_text(const std::string& path);

/// SHA-256 of `bytes`, as 64 lowercase hex digits.
std::string sha256_hex(const std::string& bytes);

/// A fresh private folder (mode 0700, mkdtemp) under $TMPDIR (else /tmp), removed with all it
/// holds when this goes, even what a program put there unreadable.
class PrivateTempFolder {
 public:
  /// \throws furrow::Error when no folder can be made; `prefix` starts its name.
  explicit PrivateTempFolder(const std::string& prefix);
  ~PrivateTempFolder();
  PrivateTempFolder(const PrivateTempFolder&) = delete;
  PrivateTempFolder& operator=(const PrivateTempFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace furrow::io
