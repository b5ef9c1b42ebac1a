#include "base64.hpp"

#include "types.hpp"

namespace og::api {

std::string decode_base64(std::string_view text, const std::string& field) {
  const auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  out.reserve(text.size() / 4 * 3);
  unsigned buffer = 0;
  int bits = 0, digits = 0;
  std::size_t padding_at = std::string_view::npos;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r' || c == ' ' || c == '\t') continue;
    if (c == '=') {
      if (padding_at == std::string_view::npos) padding_at = i;
      continue;
    }
    const int v = value(c);
    const std::string at = "character " + std::to_string(i + 1);
    if (v < 0)
      throw RequestError("invalid_value", field,
                         "'" + field + "' is not base64: " + at + " is not one of A-Z a-z 0-9 + /");
    if (padding_at != std::string_view::npos)
      throw RequestError("invalid_value", field,
                         "'" + field + "' is not base64: " + at + " follows the '=' padding");
    buffer = (buffer << 6 | static_cast<unsigned>(v)) & 0xffffff;
    bits += 6;
    ++digits;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>(buffer >> bits & 0xff));
    }
  }
  if (digits % 4 == 1)
    throw RequestError("invalid_value", field,
                       "'" + field + "' is not base64: " + std::to_string(digits) +
                           " digits, one more than a whole number of bytes");
  if (out.empty())
    throw RequestError("invalid_value", field, "'" + field + "' is empty: it holds the file");
  return out;
}

}  // namespace og::api
