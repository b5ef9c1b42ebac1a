#include "log.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <ctime>

namespace og::server {
namespace {

std::atomic<LogFormat> g_format{LogFormat::kAuto};

bool in_words(std::FILE* stream) {
  const LogFormat f = g_format.load();
  if (f == LogFormat::kAuto) return isatty(fileno(stream)) == 1;
  return f == LogFormat::kText;
}

}  // namespace

bool parse_log_format(const std::string& name, LogFormat& out) {
  if (name == "auto")
    out = LogFormat::kAuto;
  else if (name == "json")
    out = LogFormat::kJson;
  else if (name == "text")
    out = LogFormat::kText;
  else
    return false;
  return true;
}

void set_log_format(LogFormat format) { g_format = format; }

void log_event(std::FILE* stream, const char* level, const char* event, const std::string& message,
               const nlohmann::json& fields) {
  std::string line;
  if (in_words(stream)) {
    line = message;
  } else {
    nlohmann::json j = {
        {"time", utc_now_iso8601()}, {"level", level}, {"event", event}, {"message", message}};
    j.update(fields);
    // Messages may quote a client's or a file's text: replace invalid UTF-8 rather than throw.
    line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  line += '\n';
  std::fputs(line.c_str(), stream);
  std::fflush(stream);
}

std::string utc_now_iso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  const std::size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(text + n, sizeof text - n, ".%03ldZ", ms);
  return text;
}

}  // namespace og::server
