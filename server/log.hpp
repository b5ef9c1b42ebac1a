#pragma once
// The service's own log lines (start-up, shutdown, errors): one JSON object per line, as the
// access log's, so that a log shipper reads every line the server writes. On a terminal (or with
// --log-format text) they are written in words for the person reading them instead.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace og::server {

enum class LogFormat { kAuto, kJson, kText };

// --log-format's value ("auto", "json", "text"), or false when it is none of them.
bool parse_log_format(const std::string& name, LogFormat& out);
// The format every later log_event uses; kAuto decides per stream (words on a terminal).
void set_log_format(LogFormat format);

// One line on stream: {"time", "level", "event", "message", ...fields} in JSON, or the message
// alone in words. Written with one call, so concurrent lines never mix.
void log_event(std::FILE* stream, const char* level, const char* event, const std::string& message,
               const nlohmann::json& fields = nlohmann::json::object());

// The time stamp of every log line: UTC, ISO 8601, milliseconds.
std::string utc_now_iso8601();

}  // namespace og::server
