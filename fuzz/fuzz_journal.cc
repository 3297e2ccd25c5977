// Fuzzes the journal reader (journal::parse with the episodes.csv row parser: --resume, merge and
// report read journal.csv this way). A journal it accepts must read back the same after being
// written again line by line, and a row it accepts must read back the same once formatted.
#include "furrow/suite/journal.h"
#include "fuzz_input.h"
#include "furrow/episode/episode_row.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const furrow::journal::RowCheck rows = [](long, const std::string& row, const std::string& where) {
    const std::string once = furrow::episode::format_row(furrow::episode::parse_row(row, where));
    if (furrow::episode::format_row(furrow::episode::parse_row(once, where)) != once) {
      std::fprintf(stderr, "fuzz: a row did not read back as formatted\n");
      std::abort();
    }
  };
  furrow::fuzz::expect_only_furrow_errors([&] {
    const furrow::journal::Contents c = furrow::journal::parse(text, "journal.csv", rows);
    std::string again = furrow::journal::header_line(c.header);
    for (const auto& [i, row] : c.rows) again += furrow::journal::episode_line(i, row);
    const furrow::journal::Contents d = furrow::journal::parse(again, "journal.csv", rows);
    if (d.rows != c.rows || d.header.fingerprint != c.header.fingerprint || c.whole_bytes > text.size()) {
      std::fprintf(stderr, "fuzz: a journal did not read back as written\n");
      std::abort();
    }
  });
  return 0;
}
