#pragma once
// Binary files in a JSON request travel as base64 text (RFC 4648, the standard alphabet).
#include <string>
#include <string_view>

namespace og::api {

// The bytes `text` encodes. Line breaks and spaces are skipped (MIME wraps lines); padding is
// optional. Any other character, or a length no encoder makes, is a RequestError (400) on `field`
// naming the character's position.
std::string decode_base64(std::string_view text, const std::string& field);

// The base64 text of `bytes`, padded (what a client sends; the command line's C3D files).
std::string encode_base64(std::string_view bytes);

}  // namespace og::api
