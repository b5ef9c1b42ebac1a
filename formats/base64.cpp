#include "base64.hpp"

#include "analysis/types.hpp"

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

std::string encode_base64(std::string_view bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned>(static_cast<unsigned char>(bytes[k])) : 0u;
    };
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += digits[v >> 18 & 63];
    out += digits[v >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

}  // namespace og::api
