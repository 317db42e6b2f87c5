#include "grader/core/file_name.h"

#include <cstdint>

namespace grader {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD
constexpr std::size_t kHashDigits = 12;

/// The length of the well-formed UTF-8 sequence at text[at], or 0 when ill-formed; `maximalSubpart` is set to
/// the bytes of the longest prefix that could have begun a well-formed sequence (at least 1).
std::size_t sequenceAt(std::string_view text, std::size_t at, std::size_t& maximalSubpart) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  maximalSubpart = 1;
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte (Unicode table 3-7)
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  for (std::size_t i = 1; i < length; ++i) {
    if (at + i >= text.size()) return 0;
    const unsigned char b = byte(at + i);
    const bool inRange = i == 1 ? (b >= low && b <= high) : (b >= 0x80 && b <= 0xBF);
    if (!inRange) return 0;
    maximalSubpart = i + 1;
  }
  return length;
}

/// 64-bit FNV-1a: stable across runs, machines and builds (std::hash is none of these).
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

bool isHexDigit(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); }

/// Whether `name` ends the way safeFileName's made names end: '~' and kHashDigits hex digits.
bool endsLikeAMadeName(std::string_view name) {
  if (name.size() < kHashDigits + 1) return false;
  const std::string_view tail = name.substr(name.size() - kHashDigits - 1);
  if (tail.front() != '~') return false;
  for (const char c : tail.substr(1))
    if (!isHexDigit(c)) return false;
  return true;
}

bool unsafeByte(unsigned char c) { return c < 0x20 || c == 0x7F || c == '/' || c == '\\'; }

}  // namespace

bool isValidUtf8(std::string_view text) {
  std::size_t subpart = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = sequenceAt(text, at, subpart);
    if (length == 0) return false;
    at += length;
  }
  return true;
}

std::string validUtf8(std::string_view text) {
  if (isValidUtf8(text)) return std::string(text);
  std::string out;
  out.reserve(text.size() + 8);
  std::size_t subpart = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = sequenceAt(text, at, subpart);
    if (length == 0) {
      out += kReplacement;
      at += subpart;
    } else {
      out.append(text.substr(at, length));
      at += length;
    }
  }
  return out;
}

std::string safeFileName(std::string_view name) {
  bool safe = !name.empty() && name.size() <= kMaxFileNameBytes && name.front() != '.' && isValidUtf8(name) &&
              !endsLikeAMadeName(name);
  for (std::size_t i = 0; safe && i < name.size(); ++i) safe = !unsafeByte(static_cast<unsigned char>(name[i]));
  if (safe) return std::string(name);

  // The safe characters, cut at a character boundary to leave room for the hash.
  std::string made;
  const std::size_t room = kMaxFileNameBytes - kHashDigits - 1;
  std::size_t subpart = 0;
  for (std::size_t at = 0; at < name.size();) {
    const std::size_t length = sequenceAt(name, at, subpart);
    std::string piece;
    if (length == 0) {
      piece = "_";
      at += subpart;
    } else {
      piece = std::string(name.substr(at, length));
      if (length == 1 && unsafeByte(static_cast<unsigned char>(piece[0]))) piece = "_";
      at += length;
    }
    if (made.size() + piece.size() > room) break;
    made += piece;
  }
  if (!made.empty() && made.front() == '.') made.front() = '_';
  static constexpr char kDigits[] = "0123456789abcdef";
  const std::uint64_t hash = fnv1a(name);
  made += '~';
  for (std::size_t i = 0; i < kHashDigits; ++i) made += kDigits[(hash >> (4 * (kHashDigits - 1 - i))) & 0xF];
  return made;
}


}  // namespace grader
