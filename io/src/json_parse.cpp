// parse_json: nlohmann/json driven through our own SAX handler, so that
// duplicate keys, overflowing numbers and absurd sizes are caught with the
// JSON path of the offending value (nlohmann's DOM parser keeps the last of
// duplicate keys silently, and stops at 1e999 with a bare byte offset).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gur/io/json.hpp"
#include "gur/io/task_io.hpp"

namespace gur::io {

using gur::fast::Severity;

namespace {

// ---------------------------------------------------------------------------
// Numbers beyond the range of a double.
//
// nlohmann/json refuses them with out_of_range.406 and stops parsing. Before
// parsing, a linear scan (which tokenizes strings, numbers and `null`
// exactly as JSON does) replaces each such number by `null` padded with
// spaces to the same length, so offsets, lines and columns are unchanged,
// and notes which `null` (by its ordinal among all nulls) stands for which
// number. The SAX handler then reports those nulls as `non_finite`.

struct Overflows {
  std::string text;                  // the patched text, empty when nothing was patched
  std::vector<bool> placeholder;     // per null literal, in order: whether it is a patch
  std::vector<std::string> numbers;  // the replaced tokens, in order
  // The ordinals, among the numbers left in the text, of the tokens "-0":
  // nlohmann/json reads them as the integer 0, but the double they denote
  // (and the one every other gur reader gives, gur::io::parse_number) is
  // -0.0.
  std::vector<std::size_t> negative_zeros;
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The end of a JSON number starting at i, or i when the grammar does not
// match (nlohmann then reports a syntax error itself).
std::size_t number_end(std::string_view s, std::size_t i) {
  std::size_t j = i;
  if (j < s.size() && s[j] == '-') ++j;
  if (j >= s.size() || !is_digit(s[j])) return i;
  if (s[j] == '0') {
    ++j;
  } else {
    while (j < s.size() && is_digit(s[j])) ++j;
  }
  if (j < s.size() && s[j] == '.') {
    std::size_t k = j + 1;
    if (k >= s.size() || !is_digit(s[k])) return i;
    while (k < s.size() && is_digit(s[k])) ++k;
    j = k;
  }
  if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
    std::size_t k = j + 1;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    if (k >= s.size() || !is_digit(s[k])) return i;
    while (k < s.size() && is_digit(s[k])) ++k;
    j = k;
  }
  return j;
}

// Whether a well-formed JSON number overflows a double (as opposed to
// underflowing, which strtod and nlohmann read as 0 or a subnormal).
bool overflows(std::string_view tok) {
  double v = 0.0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (r.ec != std::errc::result_out_of_range) return false;
  // Out of range: overflow iff the leading significant digit has a
  // non-negative decimal exponent.
  std::size_t i = tok[0] == '-' ? 1 : 0;
  long long lead = 0;  // decimal exponent of the first nonzero digit, before the e-part
  bool found = false;
  std::size_t int_digits = 0;
  for (; i < tok.size() && is_digit(tok[i]); ++i) {
    if (!found && tok[i] != '0') found = true;
    if (found) ++int_digits;
  }
  if (found) {
    lead = static_cast<long long>(int_digits) - 1;
  } else if (i < tok.size() && tok[i] == '.') {
    long long pos = 0;
    for (++i; i < tok.size() && is_digit(tok[i]); ++i) {
      --pos;
      if (tok[i] != '0') {
        found = true;
        lead = pos;
        break;
      }
    }
  }
  if (!found) return false;  // zero never overflows
  while (i < tok.size() && tok[i] != 'e' && tok[i] != 'E') ++i;
  long long e = 0;
  if (i < tok.size()) {
    ++i;
    bool neg = false;
    if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) neg = tok[i++] == '-';
    for (; i < tok.size(); ++i) {
      if (e < 1'000'000'000) e = e * 10 + (tok[i] - '0');  // saturates; only the sign matters
    }
    if (neg) e = -e;
  }
  return lead + e >= 0;
}

Overflows find_overflows(std::string_view s) {
  Overflows r;
  std::size_t i = 0;
  std::size_t kept = 0;  // numbers left in the text so far
  while (i < s.size()) {
    const char c = s[i];
    if (c == '"') {
      for (++i; i < s.size() && s[i] != '"'; i += s[i] == '\\' ? 2 : 1) {
      }
      ++i;
    } else if (c == '-' || is_digit(c)) {
      const std::size_t j = number_end(s, i);
      if (j == i) {
        ++i;
        continue;
      }
      const std::string_view tok = s.substr(i, j - i);
      if (overflows(tok)) {
        if (r.text.empty()) r.text.assign(s);
        r.text.replace(i, tok.size(), "null" + std::string(tok.size() - 4, ' '));
        r.placeholder.push_back(true);
        r.numbers.emplace_back(tok);
      } else {
        if (tok == "-0") r.negative_zeros.push_back(kept);
        ++kept;
      }
      i = j;
    } else if (c == 'n' && s.substr(i, 4) == "null") {
      r.placeholder.push_back(false);
      i += 4;
    } else {
      ++i;
    }
  }
  return r;
}

std::string truncate(std::string_view s, std::size_t max) {
  if (s.size() <= max) return std::string(s);
  std::size_t cut = max;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return std::string(s.substr(0, cut)) + "...";
}

// ---------------------------------------------------------------------------
// The SAX handler: builds the DOM like nlohmann's own, and checks as it goes.

class Builder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  Builder(std::string_view text, const Overflows& ovf, std::vector<Diagnostic>& out,
          const std::string& base, const JsonLimits& limits)
      : text_(text), ovf_(ovf), out_(out), base_(base), limits_(limits) {}

  Json root;
  bool fatal = false;

  bool null() {
    const std::size_t ordinal = nulls_++;
    if (ordinal < ovf_.placeholder.size() && ovf_.placeholder[ordinal]) {
      const std::string& tok = ovf_.numbers[patches_++];
      error(next_path(), "non_finite",
            "expected a finite number, got " + truncate(tok, 40) + ", which overflows a double");
    }
    return add(nullptr) != nullptr;
  }
  bool boolean(bool v) { return add(v) != nullptr; }
  bool number_integer(number_integer_t v) {
    const std::size_t ordinal = numbers_++;
    if (v == 0 && next_negative_zero_ < ovf_.negative_zeros.size() &&
        ovf_.negative_zeros[next_negative_zero_] == ordinal) {
      ++next_negative_zero_;
      return add(-0.0) != nullptr;
    }
    return add(v) != nullptr;
  }
  bool number_unsigned(number_unsigned_t v) {
    ++numbers_;
    return add(v) != nullptr;
  }
  bool number_float(number_float_t v, const string_t&) {
    ++numbers_;
    return add(v) != nullptr;
  }
  bool string(string_t& v) { return add(std::move(v)) != nullptr; }
  bool binary(binary_t& v) { return add(Json::binary(std::move(v))) != nullptr; }

  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    Frame& top = frames_.back();
    if (top.value->contains(k)) {
      error(path_key(frame_path(frames_.size() - 1), k), "duplicate_key",
            "duplicate key \"" + sanitize_utf8(truncate(k, 60)) +
                "\": a key may appear only once in an object");
    }
    top.key = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) {
    fatal = true;
    if (ex.id == 406) {  // number overflow, should the scan ever miss one
      error(next_path(), "non_finite",
            "expected a finite number, got " + sanitize_utf8(truncate(last_token, 40)) +
                ", which overflows a double");
      return false;
    }
    // nlohmann counts bytes read; the offending byte is the last of them.
    const std::size_t at = std::min(position > 0 ? position - 1 : 0, text_.size());
    const std::string_view before = text_.substr(0, at);
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t nl = before.rfind('\n');
    const std::size_t column = nl == std::string_view::npos ? at + 1 : at - nl;
    std::string what = ex.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: <reason>"
    const std::size_t colon = what.find(": ");
    std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
    error(base_, "syntax",
          "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
              sanitize_utf8(truncate(reason, 200)));
    return false;
  }

 private:
  struct Frame {
    Json* value;
    std::string key;            // the current member, for objects
    bool vertex_array = false;  // moving.vertices or static[k].vertices
  };

  void error(std::string path, const char* code, std::string message) {
    out_.push_back({Severity::error, std::move(path), code, std::move(message)});
  }

  // The path of frame i's value: frames_[0..i) lead to it, each through its
  // current member (objects) or its last element (arrays).
  std::string frame_path(std::size_t i) const {
    std::string p = base_;
    for (std::size_t f = 0; f < i; ++f) {
      const Frame& fr = frames_[f];
      p = fr.value->is_object() ? path_key(p, fr.key) : path_index(p, fr.value->size() - 1);
    }
    return p;
  }

  // The path of the value about to be added.
  std::string next_path() const {
    if (frames_.empty()) return base_;
    const Frame& top = frames_.back();
    const std::string p = frame_path(frames_.size() - 1);
    return top.value->is_object() ? path_key(p, top.key) : path_index(p, top.value->size());
  }

  bool is_vertex_array_position() const {
    if (!limits_.task_vertices) return false;
    const std::size_t n = frames_.size();
    // frames: root{moving}, moving{vertices}  |  root{static}, static[], obj{vertices}
    if (n == 2) {
      return frames_[0].value->is_object() && frames_[0].key == "moving" &&
             frames_[1].value->is_object() && frames_[1].key == "vertices";
    }
    if (n == 3) {
      return frames_[0].value->is_object() && frames_[0].key == "static" &&
             frames_[1].value->is_array() && frames_[2].value->is_object() &&
             frames_[2].key == "vertices";
    }
    return false;
  }

  Json* add(Json&& v) {
    if (++values_ > limits_.max_values) {
      fatal = true;
      error(next_path(), "too_large",
            "the document holds more than " + std::to_string(limits_.max_values) +
                " JSON values; gur refuses it (a task holds at most " +
                std::to_string(gur::fast::kMaxTotalVertices) + " vertices)");
      return nullptr;
    }
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    Frame& top = frames_.back();
    if (top.vertex_array && ++vertices_ > gur::fast::kMaxTotalVertices) {
      fatal = true;
      error(frame_path(frames_.size() - 1), "too_many_vertices",
            "the task has more than " + std::to_string(gur::fast::kMaxTotalVertices) +
                " vertices (the limit, gur::fast::kMaxTotalVertices); gur refuses it");
      return nullptr;
    }
    if (top.value->is_array()) {
      top.value->push_back(std::move(v));
      return &top.value->back();
    }
    Json& slot = (*top.value)[top.key];
    slot = std::move(v);
    return &slot;
  }

  bool open(Json&& v) {
    if (frames_.size() >= limits_.max_depth) {
      fatal = true;
      error(next_path(), "too_deep",
            "arrays and objects are nested more than " + std::to_string(limits_.max_depth) +
                " deep; gur refuses the document");
      return false;
    }
    const bool vertex_array = v.is_array() && is_vertex_array_position();
    Json* p = add(std::move(v));
    if (p == nullptr) return false;
    frames_.push_back({p, {}, vertex_array});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string_view text_;
  const Overflows& ovf_;
  std::size_t numbers_ = 0;             // numbers seen, for negative_zeros
  std::size_t next_negative_zero_ = 0;  // the next entry of negative_zeros
  std::vector<Diagnostic>& out_;
  const std::string& base_;
  JsonLimits limits_;
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
  std::size_t vertices_ = 0;
  std::size_t nulls_ = 0;
  std::size_t patches_ = 0;
};

bool is_identifier(std::string_view k) {
  if (k.empty()) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(k[0])) return false;
  return std::all_of(k.begin(), k.end(), [&](char c) { return alpha(c) || is_digit(c); });
}

}  // namespace

std::string sanitize_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  static constexpr char kHex[] = "0123456789ABCDEF";
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      len = 1;
      cp = c;
    } else if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
      cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      cp = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      cp = c & 0x07;
    }
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) ok = false;
      cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points beyond U+10FFFF.
    if (ok && ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
               (cp >= 0xD800 && cp <= 0xDFFF))) {
      ok = false;
    }
    if (ok) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
      ++i;
    }
  }
  return out;
}

std::string path_key(const std::string& base, std::string_view key) {
  if (is_identifier(key)) return base.empty() ? std::string(key) : base + "." + std::string(key);
  return base + "[" + Json(std::string(key)).dump(-1, ' ', false, Json::error_handler_t::replace) +
         "]";
}

std::string path_index(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

std::optional<Json> parse_json(std::string_view text, std::vector<Diagnostic>& out,
                               const std::string& base) {
  return parse_json(text, out, base, JsonLimits{});
}

std::optional<Json> parse_json(std::string_view text, std::vector<Diagnostic>& out,
                               const std::string& base, const JsonLimits& limits) {
  if (text.size() > kMaxFileBytes) {
    out.push_back({Severity::error, base, "file_too_large",
                   "the document is " + std::to_string(text.size()) + " bytes; the limit is " +
                       std::to_string(kMaxFileBytes) + " (64 MiB)"});
    return std::nullopt;
  }
  // nlohmann/json's lexer takes a NUL byte for the end of the input and
  // would accept whatever follows it; JSON text never holds one (not even
  // inside a string, where control characters must be escaped).
  if (const std::size_t at = text.find('\0'); at != std::string_view::npos) {
    const std::string_view before = text.substr(0, at);
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t nl = before.rfind('\n');
    const std::size_t column = nl == std::string_view::npos ? at + 1 : at - nl;
    out.push_back({Severity::error, base, "syntax",
                   "line " + std::to_string(line) + ", column " + std::to_string(column) +
                       ": a NUL byte, which JSON text cannot hold"});
    return std::nullopt;
  }
  const Overflows ovf = find_overflows(text);
  const std::string_view input = ovf.text.empty() ? text : std::string_view(ovf.text);
  Builder b(input, ovf, out, base, limits);
  const bool ok = Json::sax_parse(input.begin(), input.end(), &b, Json::input_format_t::json,
                                  /*strict=*/true, /*ignore_comments=*/false);
  if (!ok || b.fatal) return std::nullopt;
  return std::move(b.root);
}

std::string describe_value(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return j.get<bool>() ? "true" : "false";
    case Json::value_t::string: {
      const auto& s = j.get_ref<const std::string&>();
      // A long string is cut (at a UTF-8 boundary) and ends in "..." inside the quotes.
      return Json(truncate(s, 40)).dump(-1, ' ', false, Json::error_handler_t::replace);
    }
    case Json::value_t::number_float: {
      const double v = j.get<double>();
      if (!std::isfinite(v)) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        return std::string(buf, r.ptr);
      }
      return j.dump();
    }
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
      return j.dump();
    case Json::value_t::array:
      return j.empty() ? "[] (an empty array)"
                       : "[...] (array of " + std::to_string(j.size()) + ")";
    case Json::value_t::object:
      return j.empty() ? "{} (an empty object)"
                       : "{...} (object with " + std::to_string(j.size()) +
                             (j.size() == 1 ? " key)" : " keys)");
    case Json::value_t::binary:
      return "binary data";
    case Json::value_t::discarded:
      return "a discarded value";
  }
  return "a value";
}

}  // namespace gur::io
