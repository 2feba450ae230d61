#include "estimation/recorded/text_fields.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "estimation/recorded/recorded_data_error.hpp"

namespace hero::estimation::text_fields {

void throwReadError(const std::string& source, std::size_t line) {
  throw RecordedDataError(source, line, "read error");
}

namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::string quoted(std::string_view text) {
  return "'" + std::string(text) + "'";
}

// An optional sign and at least one digit: a stamp that can be converted without a double.
bool isWholeNumber(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  if (text.empty()) return false;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

[[noreturn]] void throwStampOutOfRange(std::string_view text, TimeUnit unit, const LineRef& where,
                                       std::string_view column) {
  const bool seconds = unit == TimeUnit::Seconds;
  throw RecordedDataError(
      where.source, where.line,
      "column " + std::string(column) + " is " + quoted(text) +
          ", out of range of the microsecond time base when read as " +
          (seconds ? "seconds (|t| < 9.2e12 s)" : "nanoseconds (|t| < 9.2e21 ns)") +
          ", expected a stamp in " + (seconds ? "seconds" : "nanoseconds") +
          "; if the file's stamps are " + (seconds ? "nanoseconds" : "seconds") +
          ", read it with time_unit " + (seconds ? "ns" : "s") + " or auto");
}

}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitBlanks(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::vector<std::string_view> splitOn(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(trim(line.substr(start, end == std::string_view::npos ? end : end - start)));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

double parseFinite(std::string_view text, const LineRef& where, std::string_view column) {
  // from_chars is locale-independent (a process that set a comma-decimal locale still reads files
  // right) but does not take the leading '+' that some writers emit.
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    throw RecordedDataError(where.source, where.line,
                            "column " + std::string(column) + " is " + quoted(text) +
                                ", out of the range of a double, expected a finite number");
  }
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
    throw RecordedDataError(
        where.source, where.line,
        "column " + std::string(column) + " is " + quoted(text) + ", expected a number");
  }
  if (!std::isfinite(value)) {
    throw RecordedDataError(
        where.source, where.line,
        "column " + std::string(column) + " is " + quoted(text) + ", expected a finite number");
  }
  return value;
}

std::int64_t parseInt64(std::string_view text, const LineRef& where, std::string_view column) {
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw RecordedDataError(where.source, where.line,
                            "column " + std::string(column) + " is " + quoted(text) +
                                ", expected a whole number that fits in 64 bits");
  }
  return value;
}

TimeUs parseStampUs(std::string_view text, TimeUnit unit, const LineRef& where,
                    std::string_view column) {
  if (unit == TimeUnit::Nanoseconds && isWholeNumber(text)) {
    std::string_view digits = text;
    const bool negative = digits.front() == '-';
    if (digits.front() == '+' || negative) digits.remove_prefix(1);
    if (digits.size() <= 3) return 0;
    const std::string us_text =
        (negative ? "-" : "") + std::string(digits.substr(0, digits.size() - 3));
    TimeUs stamp_us = 0;
    const auto [end, ec] =
        std::from_chars(us_text.data(), us_text.data() + us_text.size(), stamp_us);
    if (ec != std::errc() || end != us_text.data() + us_text.size()) {
      throwStampOutOfRange(text, unit, where, column);
    }
    return stamp_us;
  }
  const double value = parseFinite(text, where, column);
  const double stamp_us = unit == TimeUnit::Seconds ? value * 1e6 : value * 1e-3;
  // The time base holds [-2^63, 2^63) us; llround and the cast are undefined outside it.
  const double limit_us = std::ldexp(1.0, 63);
  if (!(stamp_us >= -limit_us && stamp_us < limit_us)) {
    throwStampOutOfRange(text, unit, where, column);
  }
  return unit == TimeUnit::Seconds ? static_cast<TimeUs>(std::llround(stamp_us))
                                   : static_cast<TimeUs>(std::trunc(stamp_us));
}

std::string formatSeconds(TimeUs stamp_us) {
  // Magnitude in unsigned arithmetic so that the most negative stamp does not overflow.
  const std::uint64_t magnitude = stamp_us < 0 ? 0 - static_cast<std::uint64_t>(stamp_us)
                                               : static_cast<std::uint64_t>(stamp_us);
  char text[32];
  std::snprintf(text, sizeof text, "%s%llu.%06llu", stamp_us < 0 ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1000000),
                static_cast<unsigned long long>(magnitude % 1000000));
  return text;
}

std::string formatNanoseconds(TimeUs stamp_us) {
  return stamp_us == 0 ? std::string("0") : std::to_string(stamp_us) + "000";
}

void requireIncreasing(TimeUs previous_us, TimeUs stamp_us, const LineRef& where) {
  if (stamp_us > previous_us) return;
  throw RecordedDataError(where.source, where.line,
                          "time " + formatSeconds(stamp_us) + " s does not come after the " +
                              "previous sample's " + formatSeconds(previous_us) +
                              " s, expected strictly increasing timestamps");
}

}  // namespace hero::estimation::text_fields
