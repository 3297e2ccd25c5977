#include "furrow/io/files.h"

#include <fcntl.h>
#include <openssl/evp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "furrow/planner/error.h"

namespace furrow::io {
namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxName = 64;

bool is_symlink(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

}  // namespace

bool is_valid_name(const std::string& name) {
  const auto alnum = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); };
  if (name.empty() || name.size() > kMaxName || !alnum(name[0])) return false;
  for (char c : name) {
    if (!alnum(c) && c != '.' && c != '_' && c != '-') return false;
  }
  return true;
}

std::string name_problem(const std::string& name) {
  if (is_valid_name(name)) return "";
  return "expected a name of 1 to 64 letters, digits, '.', '_' or '-' that starts with a letter or digit, got '" +
         printable(name) + "'";
}

std::string printable(const std::string& value) {
  std::string out;
  for (size_t i = 0; i < value.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(value[i]);
    if (value.compare(i, 3, "\xEF\xBB\xBF") == 0) {
      out += "<BOM>";
      i += 2;
    } else if (c < 0x20 || c >= 0x7f || c == '\\') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string path_under(const std::string& root, const std::string& relative) {
  const fs::path rel(relative);
  if (relative.empty() || rel.is_absolute()) throw Error(root + ": refused output path '" + printable(relative) + "'");
  std::string path = root;
  for (const fs::path& part : rel) {
    const std::string p = part.string();
    if (p.empty() || p == "." || p == "..") {
      throw Error(root + ": refused output path '" + printable(relative) + "': it must stay inside the folder");
    }
    path += "/" + p;
    if (is_symlink(path)) throw Error(path + ": is a symbolic link; furrow never writes through one");
  }
  return path;
}

void refuse_symlink(const std::string& path) {
  if (is_symlink(path)) throw Error(path + ": is a symbolic link; furrow never writes through one");
}

int open_for_append(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ELOOP) throw Error(path + ": is a symbolic link; furrow never writes through one");
    throw Error(path + ": cannot append (" + std::strerror(errno) + ")");
  }
  return fd;
}

void sync_folder(const std::string& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // nothing to make durable there
  ::fsync(fd);
  ::close(fd);
}

void sync_file_system(const std::string& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::syncfs(fd);
  ::close(fd);
}

void refuse_overwriting_input(const std::string& out, const std::vector<std::string>& inputs,
                              const std::string& option) {
  std::error_code ec;
  for (const std::string& in : inputs) {
    if (fs::equivalent(out, in, ec) && !ec) {
      throw Error(option + " " + out + ": is the input " + in + "; furrow never writes over its input");
    }
  }
}

void check_output_folder(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& markers,
                         bool force) {
  std::error_code ec;
  if (force || !fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": is not a folder");
  for (const auto& [file, text] : markers) {
    std::ifstream in(dir + "/" + file, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
    if (head.find(text) != std::string::npos) return;
  }
  std::string found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == ".lock" || name.find(".tmp.") != std::string::npos) continue;
    found = name;
    break;
  }
  if (ec) throw Error(dir + ": cannot read the folder (" + ec.message() + ")");
  if (!found.empty()) {
    throw Error(dir + ": the folder holds '" + printable(found) + "' and no " + markers.front().first +
                " of furrow's; furrow writes only into an empty folder or its own (use another --out, or --force)");
  }
}

bool resolves_inside(const std::string& path, const std::string& folder) {
  std::error_code ec;
  const fs::path p = fs::canonical(path, ec);
  if (ec) return false;
  const fs::path f = fs::canonical(folder, ec);
  if (ec) return false;
  const auto [end, ignored] = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
  return end == f.end();
}

std::ifstream open_for_reading(const std::string& path, std::ios::openmode mode) {
  std::ifstream in(path, mode);
  if (!in) throw Error(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": cannot open file (a folder, not a file)");
  return in;
}

std::string read_text(const std::string& path) {
  std::ifstream in = open_for_reading(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &n, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) out += {hex[md[i] >> 4], hex[md[i] & 15]};
  return out;
}

PrivateTempFolder::PrivateTempFolder(const std::string& prefix) {
  const char* env = std::getenv("TMPDIR");
  std::string base = env && *env ? env : "/tmp";
  std::error_code ec;
  if (!fs::path(base).is_absolute()) base = fs::absolute(base, ec).string();
  std::string name = base + "/" + prefix + "-XXXXXX";
  if (::mkdtemp(name.data()) == nullptr) {
    throw Error("TMPDIR: cannot create a temporary folder under '" + printable(base) + "' (" + std::strerror(errno) + ")");
  }
  path_ = name;
}

PrivateTempFolder::~PrivateTempFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
  if (!ec) return;
  // a folder a program made unreadable or unwritable: open it up, then again
  std::function<void(const fs::path&)> open_up = [&](const fs::path& dir) {
    ::chmod(dir.c_str(), 0700);
    std::error_code e;
    for (fs::directory_iterator it(dir, e), end; !e && it != end; it.increment(e)) {
      if (it->is_directory(e) && !it->is_symlink(e)) open_up(it->path());
    }
  };
  open_up(path_);
  fs::remove_all(path_, ec);
}

}  // namespace furrow::io
