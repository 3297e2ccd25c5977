#include "furrow/suite/journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <charconv>
#include <cstring>
#include <filesystem>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/planner/error.h"

namespace furrow::journal {
namespace {

const std::string kMagic = "#furrow-journal ";
constexpr size_t kCheck = 8;  // hex digits of the SHA-256 kept per line

std::string check_of(const std::string& payload) { return io::sha256_hex(payload).substr(0, kCheck); }

/// The line without its check, if the check matches.
std::optional<std::string> checked(const std::string& line) {
  const size_t comma = line.rfind(',');
  if (comma == std::string::npos || line.size() - comma - 1 != kCheck) return std::nullopt;
  std::string payload = line.substr(0, comma);
  if (line.compare(comma + 1, kCheck, check_of(payload)) != 0) return std::nullopt;
  return payload;
}

std::string excerpt(const std::string& line) {
  return "'" + io::printable(line.substr(0, 60)) + (line.size() > 60 ? "...'" : "'");
}

Header parse_header(const std::string& payload, const std::string& where) {
  const auto refuse = [&] {
    throw Error(where + ": not the header of a furrow journal (a journal of another program, or of a furrow "
                        "from before journals had fingerprints): start a new --out");
  };
  if (payload.compare(0, kMagic.size(), kMagic) != 0) refuse();
  const nlohmann::json j = nlohmann::json::parse(payload.substr(kMagic.size()), nullptr, false);
  if (!j.is_object() || !j.contains("fingerprint") || !j["fingerprint"].is_string() || !j.contains("parts") ||
      !j["parts"].is_object() || !j.contains("shard") || !j["shard"].is_string()) {
    refuse();
  }
  const std::string shard = j["shard"];
  int i = 0, n = 0, used = 0;
  if (std::sscanf(shard.c_str(), "%d/%d%n", &i, &n, &used) != 2 || size_t(used) != shard.size() || i < 1 || i > n) {
    refuse();
  }
  return {j["fingerprint"], j["parts"], shard};
}

void write_all(int fd, const std::string& text, const std::string& path) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(path + ": cannot write (" + std::strerror(n < 0 ? errno : ENOSPC) + ")");
    done += size_t(n);
  }
}

}  // namespace

Contents parse(const std::string& text, const std::string& path, const RowCheck& check,
               const HeaderCheck& header_check) {
  Contents c;
  size_t start = 0;
  for (int line_no = 1; start < text.size(); ++line_no) {
    const size_t newline = text.find('\n', start);
    const bool cut = newline == std::string::npos;
    const std::string line = text.substr(start, (cut ? text.size() : newline) - start);
    const std::string where = path + ":" + std::to_string(line_no);
    if (cut && line_no > 1) {  // the last line, cut by a crash: its episode runs again
      c.dropped_line = line_no;
      break;
    }
    if (cut) throw Error(where + ": the header line is cut: not a whole furrow journal; start a new --out");
    const std::optional<std::string> payload = checked(line);
    if (!payload && line_no == 1 && line.compare(0, kMagic.size(), kMagic) != 0) parse_header(line, where);  // whose it is not
    if (!payload) {
      throw Error(where + ": damaged line " + excerpt(line) +
                  " (its check does not match): something other than furrow changed the journal; restore it, or "
                  "start a new --out");
    }
    if (line_no == 1) {
      c.header = parse_header(*payload, where);
      if (header_check) header_check(c.header);
    } else {
      const size_t comma = payload->find(',');
      long index = -1;
      const auto r = std::from_chars(payload->data(), payload->data() + std::min(comma, payload->size()), index);
      if (comma == std::string::npos || r.ec != std::errc() || r.ptr != payload->data() + comma) {
        throw Error(where + ": the episode index of " + excerpt(line) + " is not a number");
      }
      if (c.rows.count(index)) {
        throw Error(where + ": episode " + std::to_string(index) + " is already on line " +
                    std::to_string(c.lines[index]));
      }
      const std::string row = payload->substr(comma + 1);
      check(index, row, where);
      c.rows[index] = row;
      c.lines[index] = line_no;
    }
    start = cut ? text.size() : newline + 1;
    c.whole_bytes = start;
  }
  if (text.empty()) throw Error(path + ": empty: not a furrow journal; start a new --out");
  return c;
}

std::optional<Contents> read(const std::string& path, const RowCheck& check, const HeaderCheck& header_check) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return std::nullopt;
  io::refuse_symlink(path);
  return parse(io::read_text(path), path, check, header_check);
}

std::string header_line(const Header& header) {
  const nlohmann::json j = {{"fingerprint", header.fingerprint}, {"parts", header.parts}, {"shard", header.shard}};
  const std::string payload = kMagic + j.dump();
  return payload + "," + check_of(payload) + "\n";
}

std::string episode_line(long index, const std::string& row) {
  const std::string payload = std::to_string(index) + "," + row;
  return payload + "," + check_of(payload) + "\n";
}

Writer::Writer(const std::string& path, const Header& header) : path_(path) {
  io::write_file_atomically(path, header_line(header));  // fsync'ed, renamed, the folder fsync'ed
  fd_ = io::open_for_append(path);
  start_syncing();
}

Writer::Writer(const std::string& path, const Contents& contents) : path_(path) {
  fd_ = io::open_for_append(path);
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && static_cast<size_t>(st.st_size) > contents.whole_bytes &&
      (::ftruncate(fd_, static_cast<off_t>(contents.whole_bytes)) != 0 || ::fsync(fd_) != 0)) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw Error(path + ": cannot cut off its last, cut line (" + why + ")");
  }
  start_syncing();
}

Writer::~Writer() {
  stop_syncing();
  if (fd_ >= 0) ::close(fd_);
}

void Writer::start_syncing() {
  syncer_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return dirty_ || stop_; });
      if (!dirty_) return;
      dirty_ = false;
      lock.unlock();
      const int rc = ::fdatasync(fd_);
      const int error = errno;
      lock.lock();
      if (rc != 0 && sync_error_ == 0) sync_error_ = error;
    }
  });
}

void Writer::stop_syncing() {
  if (!syncer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  syncer_.join();
}

void Writer::append(long index, const std::string& row) {
  if (fd_ < 0) throw Error(path_ + ": the journal takes no more lines after an error");
  struct stat st {};
  const off_t before = ::fstat(fd_, &st) == 0 ? st.st_size : -1;
  try {
    int error = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      error = sync_error_;
    }
    if (error != 0) throw Error(path_ + ": cannot sync (" + std::strerror(error) + ")");
    write_all(fd_, episode_line(index, row), path_);
  } catch (const Error& e) {
    // never leave a part of a line that later lines would follow: cut it off, take no more
    stop_syncing();
    if (before >= 0 && ::ftruncate(fd_, before) == 0) ::fdatasync(fd_);
    ::close(fd_);
    fd_ = -1;
    throw Error(std::string(e.what()) + " at episode " + std::to_string(index) +
                "; the episodes journaled before it are kept: free the space, then --resume");
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    dirty_ = true;
  }
  wake_.notify_one();
}

void Writer::close() {
  if (fd_ < 0) return;
  stop_syncing();
  const int rc = ::fsync(fd_);
  const int error = rc != 0 ? errno : sync_error_;
  ::close(fd_);
  fd_ = -1;
  if (error != 0) throw Error(path_ + ": cannot sync (" + std::strerror(error) + ")");
}

}  // namespace furrow::journal
