#pragma once
// Parsing of the fields of one line of a recorded text file, shared by the trajectory and EuRoC IMU
// readers so that all report bad input the same way (a RecordedDataError naming file, line and
// column). Internal to hero_recorded.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "estimation/recorded/trajectory_format.hpp"
#include "estimation/time.hpp"

namespace hero::estimation::text_fields {

// Where a field comes from, for error messages.
struct LineRef {
  const std::string& source;
  std::size_t line;
};

[[noreturn]] void throwReadError(const std::string& source, std::size_t line);

// The line without leading/trailing blanks (spaces, tabs, CR of files written on Windows).
std::string_view trim(std::string_view s);

// Fields separated by runs of blanks (TUM).
std::vector<std::string_view> splitBlanks(std::string_view line);

// Fields separated by one `separator`, each trimmed (CSV).
std::vector<std::string_view> splitOn(std::string_view line, char separator);

// A finite double; throws naming the column and the text when it is not a number or not finite.
double parseFinite(std::string_view text, const LineRef& where, std::string_view column);

// A whole int64; throws naming the column and the text otherwise.
std::int64_t parseInt64(std::string_view text, const LineRef& where, std::string_view column);

// A stamp in `unit` on the microsecond time base. Seconds go through a double and round to the
// nearest microsecond; a whole number of nanoseconds is converted exactly (its last three digits
// dropped, truncating toward zero, never through a double, which would lose the microseconds of a
// 19-digit epoch stamp); nanoseconds written with a point or exponent go through a double and
// truncate the same way. Throws naming the column and the text when it is not a finite number or
// its value does not fit the time base (|t| < 2^63 us), with a hint about the time unit.
TimeUs parseStampUs(std::string_view text, TimeUnit unit, const LineRef& where,
                    std::string_view column);

// Exact decimal seconds with 6 digits after the point (no rounding through a double).
std::string formatSeconds(TimeUs stamp_us);

// Exact whole nanoseconds (the microseconds followed by three zeros), for every TimeUs.
std::string formatNanoseconds(TimeUs stamp_us);

// Throws when a stamp does not come strictly after the previous one, giving both.
void requireIncreasing(TimeUs previous_us, TimeUs stamp_us, const LineRef& where);

// Calls on_comment(content, where) for every `#` line of `in` and on_data(content, where) for every
// other line that is not blank, each trimmed; throws a read error naming the source when the
// stream fails.
template <typename CommentFn, typename DataFn>
void forEachLine(std::istream& in, const std::string& source, CommentFn&& on_comment,
                 DataFn&& on_data) {
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      on_comment(content, LineRef{source, line_number});
    } else {
      on_data(content, LineRef{source, line_number});
    }
  }
  if (in.bad()) throwReadError(source, line_number + 1);
}

// forEachLine that skips the `#` comments.
template <typename Fn>
void forEachDataLine(std::istream& in, const std::string& source, Fn&& fn) {
  forEachLine(
      in, source, [](std::string_view, const LineRef&) {}, fn);
}

}  // namespace hero::estimation::text_fields
