#pragma once
/// \file journal.h
/// journal.csv, the log of a run's finished episodes: appended to, never rewritten.
///
///   line 1:  #furrow-journal {"fingerprint": ..., "parts": {...}, "shard": "I/N"},CHECK
///   then:    INDEX,ROW,CHECK        (ROW: a row of episodes.csv, whatever its columns)
///
/// CHECK is the first 8 hex digits of the SHA-256 of the line before its last comma. Each line
/// is written whole with one write(2), then fdatasync'ed (Writer), and fsync'ed at the end.
/// Reading it back: a last line that a crash cut (no newline) is dropped, and only that one; any
/// other damaged line (a wrong check, an index that is not a number or not the suite's, an episode
/// twice, a row the row check refuses) is an error naming the file and the line.

#include <condition_variable>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

namespace furrow::journal {

struct Header {
  std::string fingerprint;  ///< the run's identity (suite::Fingerprint::hash)
  nlohmann::json parts;     ///< what it hashes, to say what differs
  std::string shard;        ///< "I/N"
};

struct Contents {
  Header header;
  std::map<long, std::string> rows;  ///< by episode index
  std::map<long, int> lines;         ///< the line of each episode
  size_t whole_bytes = 0;            ///< the bytes of the whole lines (a cut last line follows)
  int dropped_line = 0;              ///< the line number of a cut last line that was dropped, or 0
};

/// Checks the row of episode `index` (`where`: "file:line"): throws furrow::Error for an index or
/// a row that is not the suite's.
using RowCheck = std::function<void(long index, const std::string& row, const std::string& where)>;

/// Checks the header before any row is read (a journal of another run is named as such).
using HeaderCheck = std::function<void(const Header& header)>;

/// Parses the bytes of a journal (`path` names it in messages).
Contents parse(const std::string& text, const std::string& path, const RowCheck& check,
               const HeaderCheck& header_check = {});

/// Reads and parses `path`; nullopt if there is no such file.
std::optional<Contents> read(const std::string& path, const RowCheck& check, const HeaderCheck& header_check = {});

/// The lines as written, with their checks and newlines.
std::string header_line(const Header& header);
std::string episode_line(long index, const std::string& row);

/// Appends episodes to a journal. append() is not thread-safe (call it under a lock); a thread
/// of the writer's own fdatasyncs what was appended as soon as it is written, so that no worker
/// waits for the disk (a sync takes milliseconds) and a power loss loses at most the lines of the
/// sync in progress.
class Writer {
 public:
  /// A new journal at `path` holding only `header` (written to a temporary file, fsync'ed and
  /// renamed; the folder fsync'ed). \throws furrow::Error if it cannot be written.
  Writer(const std::string& path, const Header& header);
  /// The journal at `path`, read as `contents`, to append to: a cut last line is cut off.
  Writer(const std::string& path, const Contents& contents);
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  ~Writer();

  /// Appends one line (one write(2)). \throws furrow::Error (a full disk, a failed sync) naming
  /// the file; the journal then holds whole lines only and takes no more.
  void append(long index, const std::string& row);
  /// The last sync (fsync), then closes. \throws furrow::Error.
  void close();

 private:
  void start_syncing();
  void stop_syncing();
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool dirty_ = false, stop_ = false;
  int sync_error_ = 0;
  std::thread syncer_;
};

}  // namespace furrow::journal
