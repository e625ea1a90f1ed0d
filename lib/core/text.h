// Small text helpers shared by messages and tables.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace tadell {

// True when `s` holds a control character (below 0x20, or 0x7f).
inline bool HasControlCharacter(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f) return true;
  return false;
}

// The length (1 to 4) of the well-formed UTF-8 sequence that starts at
// s[i], or 0 (overlong forms, surrogates and code points above U+10FFFF
// are not well formed).
inline std::size_t Utf8SequenceAt(const std::string& s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  if (c < 0x80) return 1;
  std::size_t n = 0;                   // continuation bytes
  unsigned char lo = 0x80, hi = 0xbf;  // the range of the first of them
  if (c >= 0xc2 && c <= 0xdf) {
    n = 1;
  } else if (c >= 0xe0 && c <= 0xef) {
    n = 2;
    if (c == 0xe0) lo = 0xa0;
    if (c == 0xed) hi = 0x9f;
  } else if (c >= 0xf0 && c <= 0xf4) {
    n = 3;
    if (c == 0xf0) lo = 0x90;
    if (c == 0xf4) hi = 0x8f;
  } else {
    return 0;
  }
  for (std::size_t k = 1; k <= n; ++k) {
    if (i + k >= s.size()) return 0;
    const unsigned char b = static_cast<unsigned char>(s[i + k]);
    if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xbf)) return 0;
  }
  return n + 1;
}

// The offset of the first byte of `s` outside a well-formed UTF-8 sequence,
// or std::string::npos when `s` is valid UTF-8.
inline std::size_t InvalidUtf8At(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = Utf8SequenceAt(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string::npos;
}

// The code point of the well-formed UTF-8 sequence of `n` bytes at s[i].
inline unsigned Utf8CodePoint(const std::string& s, std::size_t i, std::size_t n) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  if (n == 1) return b(0);
  if (n == 2) return ((b(0) & 0x1fu) << 6) | (b(1) & 0x3fu);
  if (n == 3) return ((b(0) & 0x0fu) << 12) | ((b(1) & 0x3fu) << 6) | (b(2) & 0x3fu);
  return ((b(0) & 0x07u) << 18) | ((b(1) & 0x3fu) << 12) | ((b(2) & 0x3fu) << 6) | (b(3) & 0x3fu);
}

// True for the characters a terminal shows as nothing: the byte-order mark
// U+FEFF, the zero-width and direction marks U+200B-U+200F, U+2028-U+202E,
// U+2060-U+2064 and U+00AD (soft hyphen).
inline bool IsInvisibleCodePoint(unsigned cp) {
  return cp == 0xfeff || cp == 0xad || (cp >= 0x200b && cp <= 0x200f) ||
         (cp >= 0x2028 && cp <= 0x202e) || (cp >= 0x2060 && cp <= 0x2064);
}

// The text for a message: control characters, and bytes that are not
// UTF-8, shown as \xNN; invisible characters (a byte-order mark, ...) as
// \uNNNN.
inline std::string Printable(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const std::size_t n = Utf8SequenceAt(s, i);
    char buf[16];
    if (n == 0 || c < 0x20 || c == 0x7f) {
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
      ++i;
    } else if (n > 1 && IsInvisibleCodePoint(Utf8CodePoint(s, i, n))) {
      std::snprintf(buf, sizeof(buf), "\\u%04x", Utf8CodePoint(s, i, n));
      out += buf;
      i += n;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

// Printable(s), cut after about `most` bytes of `s` (at a character
// boundary) with "... (N bytes)" appended, so that a huge bad value does
// not make a huge message.
inline std::string PrintableCut(const std::string& s, std::size_t most = 80) {
  if (s.size() <= most) return Printable(s);
  std::size_t cut = 0;
  while (cut < most) {
    const std::size_t n = Utf8SequenceAt(s, cut);
    if (cut + std::max<std::size_t>(n, 1) > most) break;
    cut += std::max<std::size_t>(n, 1);
  }
  return Printable(s.substr(0, cut)) + "... (" + std::to_string(s.size()) + " bytes)";
}

// The Levenshtein distance of a and b (for "did you mean").
inline std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// A CSV field: as it is, or quoted ("" for a quote) when it holds a comma,
// a quote or a newline.
inline std::string CsvQuote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// At most `most` items joined by ", ", then ", and N more".
inline std::string JoinList(const std::vector<std::string>& items, std::size_t most = 6) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < most; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > most) out += ", and " + std::to_string(items.size() - most) + " more";
  return out;
}

// The rows of a table as text, each cell right-aligned to its column's
// widest and cells separated by two spaces, a line per row.
inline std::string RightAligned(const std::vector<std::vector<std::string>>& table) {
  std::vector<std::size_t> width;
  for (const auto& line : table)
    for (std::size_t c = 0; c < line.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], line[c].size());
    }
  std::string out;
  for (const auto& line : table) {
    for (std::size_t c = 0; c < line.size(); ++c)
      out += (c ? "  " : "") + std::string(width[c] - line[c].size(), ' ') + line[c];
    out += "\n";
  }
  return out;
}

}  // namespace tadell
